"""Metrics of the study (issue 5), as pure numpy functions on arrays (ROS-free, torch-free).

Definitions (every one is checked against hand-computed values in test/test_metrics.py):

- `mae(pred, true)`: mean absolute error, mean(|pred - true|).
- `state_force_mae`: test-set MAE of delta [m], v [m/s], F_n [N], F_t [N] against the ground truth.
- `normalized_mae` (nMAE): MAE / std(ground-truth channel of that material over its whole
  trajectory); a scale-free error used to compare materials of very different stiffness (zero-shot
  vs regular). The package's one meaning of nMAE (`truth_scales` gives the stds).
- residuals: `physics.lugre.lugre_residuals` (R1, R2, R3 by central differences; the one
  implementation, numpy or torch).
- `rms_residuals`: RMS of each residual and the pooled RMS over R1, R2, R3,
      rms = sqrt((sum R1^2 + sum R2^2 + sum R3^2) / (3 N))  (unscaled: no adaptive weights).
- `violation_rate`: fraction of samples with |F_t| > mu |F_n| + eps (eps = 0.01 N).
- `relative_gap(a, b)`: a / b - 1 (zero-shot error relative to the regular materials' error).
- UDE recovery of c_n from g(v): `models.recovery.ude_recovery`.
- `state_nmae(model, materials, samples, scales)`: per-channel nMAE of a model's predicted state.
- `mean_std(values)`: mean and sample standard deviation (ddof = 1; 0.0 for a single value) over
  seeds; NaN values are ignored.
"""
from typing import Dict, Iterable, Optional, Sequence, Tuple

import numpy as np

from contact_estimator.physics.lugre import CONE_EPSILON, cone_violation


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


def truth_scales(dataset) -> Dict[str, np.ndarray]:
    """{material: (3,) std of its ground-truth delta, v, z over the whole trajectory}: the nMAE
    scales of a Dataset (its collocation rows are every sample of every material)."""
    coll = dataset.collocation
    return {m.name: np.std(coll.y_true[coll.material_index == i], axis=0)
            for i, m in enumerate(dataset.materials) if np.any(coll.material_index == i)}


def state_nmae(model, materials: Sequence, samples, scales: Dict[str, np.ndarray]
               ) -> Optional[np.ndarray]:
    """Per-channel (delta, v, z) nMAE of `model.predict_state` on `samples` (with y_true;
    material_index into `materials`): MAE / scales[material] per material, averaged over the
    materials present. None when `samples` is empty."""
    errs = []
    for i, mat in enumerate(materials):
        sel = samples.material_index == i
        if np.any(sel):
            pred = model.predict_state(mat, samples.t[sel])
            errs.append(np.mean(np.abs(pred - samples.y_true[sel]), axis=0) / scales[mat.name])
    return np.mean(errs, axis=0) if errs else None


def rms_residuals(r1, r2, r3) -> Dict[str, float]:
    r1, r2, r3 = _arr(r1), _arr(r2), _arr(r3)
    pooled = np.concatenate([r1.ravel(), r2.ravel(), r3.ravel()])
    return {'rms_r1': rms(r1), 'rms_r2': rms(r2), 'rms_r3': rms(r3), 'rms_residual': rms(pooled)}


def violation_rate(f_n, f_t, mu, epsilon: float = CONE_EPSILON) -> float:
    v = cone_violation(_arr(f_n), _arr(f_t), _arr(mu), float(epsilon))
    return float(np.mean(v)) if v.size else float('nan')


def relative_gap(value, reference) -> float:
    value, reference = float(value), float(reference)
    if reference == 0 or not np.isfinite(reference):
        return float('nan')
    return value / reference - 1.0


def mean_std(values: Iterable[float]) -> Tuple[float, float, int]:
    """(mean, sample std with ddof=1 (0 for one value), count) of the finite values."""
    arr = _arr(list(values))
    arr = arr[np.isfinite(arr)]
    if arr.size == 0:
        return float('nan'), float('nan'), 0
    std = float(np.std(arr, ddof=1)) if arr.size > 1 else 0.0
    return float(np.mean(arr)), std, int(arr.size)
