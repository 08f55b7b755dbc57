"""Metrics of the study (issue 5), as pure numpy functions on arrays (ROS-free, torch-free).

Definitions (every one is checked against hand-computed values in test/test_metrics.py):

- `mae(pred, true)`: mean absolute error, mean(|pred - true|).
- `state_force_mae`: test-set MAE of delta [m], v [m/s], F_n [N], F_t [N] against the ground truth.
- `normalized_mae`: MAE / std(ground-truth channel of that material over its whole trajectory); a
  scale-free error used to compare materials of very different stiffness (zero-shot vs regular).
- `fd_residuals`: the unscaled physics residuals of a trajectory by second-order central differences
  (the models' own definition, issue 4):
      R1 = d delta/dt - v,  R2 = m dv/dt + c_n v + k delta - F_ext,  R3 = dz/dt - v + |v| z / v_s.
  The study evaluates them with the models helper's `residuals` module when it exists (same formulas);
  this numpy version is the reference implementation and the fallback.
- `rms_residuals`: RMS of each residual and the pooled RMS over R1, R2, R3,
      rms = sqrt((sum R1^2 + sum R2^2 + sum R3^2) / (3 N))  (unscaled: no adaptive weights).
- `violation_rate`: fraction of samples with |F_t| > mu |F_n| + eps (eps = 0.01 N).
- `relative_gap(a, b)`: a / b - 1 (zero-shot error relative to the regular materials' error).
- `percent_reduction(before, after)`: 100 (before - after) / before.
- `ude_recovery(v, g, c_n)`: UDE parameter recovery from a learned damping curve g(v):
      c_n_hat   least-squares slope of g against v through the origin, sum(v g) / sum(v^2)
                (as ContactModel.recover_c_n; g(0) = 0 for a damping force),
      rel_err   |c_n_hat - c_n| / c_n,
      a, b, c   least-squares cubic g ~ a v + b v^2 + c v^3 (no intercept): b, c measure non-linearity,
      cv_g      coefficient of variation std/|mean| of the local slope g(v)/v over |v| >= 10% of
                max|v| (0 for a perfectly linear g), population std,
      corr      Pearson correlation of g(v) with c_n v over the grid.
- `mean_std(values)`: mean and sample standard deviation (ddof = 1; 0.0 for a single value) over
  seeds; NaN values are ignored.
"""
from typing import Dict, Iterable, Optional, Tuple

import numpy as np

CONE_EPSILON = 0.01


def _arr(x) -> np.ndarray:
    return np.asarray(x, dtype=np.float64)


def mae(pred, true) -> float:
    pred, true = _arr(pred), _arr(true)
    if pred.shape != true.shape:
        raise ValueError(f'mae: shape mismatch pred{pred.shape} vs true{true.shape}')
    if pred.size == 0:
        return float('nan')
    return float(np.mean(np.abs(pred - true)))


def rms(x) -> float:
    x = _arr(x)
    return float(np.sqrt(np.mean(x ** 2))) if x.size else float('nan')


def state_force_mae(pred_delta, pred_v, pred_f_n, pred_f_t, true_state, k, sigma0) -> Dict[str, float]:
    """MAE of delta, v, F_n, F_t against the ground truth state (N, 3) with per-row k, sigma0."""
    true_state = _arr(true_state)
    f_n_true = _arr(k) * true_state[:, 0]
    f_t_true = _arr(sigma0) * true_state[:, 2]
    return {'mae_delta': mae(pred_delta, true_state[:, 0]),
            'mae_v': mae(pred_v, true_state[:, 1]),
            'mae_f_n': mae(pred_f_n, f_n_true),
            'mae_f_t': mae(pred_f_t, f_t_true)}


def normalized_mae(pred, true, scale) -> float:
    scale = float(scale)
    if not np.isfinite(scale) or scale <= 0:
        raise ValueError(f'normalized_mae: scale must be finite and > 0, got {scale}')
    return mae(pred, true) / scale


def fd_derivative(x_minus, x_plus, dt) -> np.ndarray:
    """Second-order central difference (x(t+dt) - x(t-dt)) / (2 dt)."""
    return (_arr(x_plus) - _arr(x_minus)) / (2.0 * float(dt))


def fd_residuals(state_minus, state, state_plus, dt, f_ext, k, c_n, v_s, mass=1.0):
    """(R1, R2, R3) of states (N, 3) at t with neighbours at t -/+ dt; parameters per row or scalar."""
    sm, s, sp = _arr(state_minus), _arr(state), _arr(state_plus)
    d_dot = fd_derivative(sm[:, 0], sp[:, 0], dt)
    v_dot = fd_derivative(sm[:, 1], sp[:, 1], dt)
    z_dot = fd_derivative(sm[:, 2], sp[:, 2], dt)
    delta, v, z = s[:, 0], s[:, 1], s[:, 2]
    r1 = d_dot - v
    r2 = float(mass) * v_dot + _arr(c_n) * v + _arr(k) * delta - _arr(f_ext)
    r3 = z_dot - v + np.abs(v) * z / _arr(v_s)
    return r1, r2, r3


def rms_residuals(r1, r2, r3) -> Dict[str, float]:
    r1, r2, r3 = _arr(r1), _arr(r2), _arr(r3)
    pooled = np.concatenate([r1.ravel(), r2.ravel(), r3.ravel()])
    return {'rms_r1': rms(r1), 'rms_r2': rms(r2), 'rms_r3': rms(r3), 'rms_residual': rms(pooled)}


def violations(f_n, f_t, mu, epsilon: float = CONE_EPSILON) -> np.ndarray:
    return np.abs(_arr(f_t)) > _arr(mu) * np.abs(_arr(f_n)) + float(epsilon)


def violation_rate(f_n, f_t, mu, epsilon: float = CONE_EPSILON) -> float:
    v = violations(f_n, f_t, mu, epsilon)
    return float(np.mean(v)) if v.size else float('nan')


def relative_gap(value, reference) -> float:
    value, reference = float(value), float(reference)
    if reference == 0 or not np.isfinite(reference):
        return float('nan')
    return value / reference - 1.0


def percent_reduction(before, after) -> float:
    before, after = float(before), float(after)
    if before == 0 or not np.isfinite(before):
        return float('nan')
    return 100.0 * (before - after) / before


def relative_improvement(baseline, candidate) -> float:
    """Fractional error reduction of `candidate` against `baseline` (> 0: candidate better)."""
    return percent_reduction(baseline, candidate) / 100.0


def ude_recovery(v, g, c_n: Optional[float] = None, linear_floor: float = 0.1) -> Dict[str, float]:
    v, g = _arr(v).ravel(), _arr(g).ravel()
    if v.shape != g.shape or v.size < 4:
        raise ValueError(f'ude_recovery: need matching v, g with >= 4 points, got {v.shape}, {g.shape}')
    slope = float(np.dot(v, g) / np.dot(v, v))
    design = np.stack([v, v ** 2, v ** 3], axis=1)
    (a, b, c), *_ = np.linalg.lstsq(design, g, rcond=None)
    keep = np.abs(v) >= linear_floor * np.max(np.abs(v))
    local = g[keep] / v[keep]
    mean_local = float(np.mean(local))
    cv = float(np.std(local) / abs(mean_local)) if mean_local != 0 else float('nan')
    out = {'c_n_hat': float(slope), 'a': float(a), 'b': float(b), 'c': float(c), 'cv_g': cv}
    if c_n is not None:
        c_n = float(c_n)
        out['rel_err'] = abs(float(slope) - c_n) / c_n
        ref = c_n * v
        out['corr'] = float(np.corrcoef(g, ref)[0, 1]) if np.std(g) > 0 else float('nan')
    return out


def mean_std(values: Iterable[float]) -> Tuple[float, float, int]:
    """(mean, sample std with ddof=1 (0 for one value), count) of the finite values."""
    arr = _arr(list(values))
    arr = arr[np.isfinite(arr)]
    if arr.size == 0:
        return float('nan'), float('nan'), 0
    std = float(np.std(arr, ddof=1)) if arr.size > 1 else 0.0
    return float(np.mean(arr)), std, int(arr.size)
