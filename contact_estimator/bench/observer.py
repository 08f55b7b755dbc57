"""Benchmark of the online observer and of the dynamics models' training integrator.

- update cost: microseconds per ContactEKF.update (python floats, one thread) for the classical
  LuGre EKF, the learned EKF with one adapted parameter and with two (a learned effect: nonlinear
  damping and residual; also with the damping's full measurement update, for the partial update's
  cost as a ratio in the same run), and the UKF, at 100 Hz and 1 kHz, on the stiffest table material
  (material_5: the most RK4 substeps) and the softest (material_1); median and minimum of 5 runs.
  Baseline in the same run: the same loop over a trivial estimator (raw k * delta_meas), so the
  ratio shows the cost beyond the loop itself. Goal (issue #10, node items): <= 50 us per sample
  at 1 kHz.
- EKF vs UKF: accuracy (F_n / F_t MAE as ratios to raw, damping error from 2 s) on the paper push
  after 0.5 s without contact and on the paper push starting at t = 0 (a 150 N step at the first
  sample, c 30 % high), every table material.
- integrators: forward + backward time and max error (vs RK4 with 64 substeps, normalised by the
  channel std) of plain RK4 and torchode Tsit5 (fixed and adaptive) over 256 training windows of
  the exact LuGre model; the faster at equal accuracy is the trainer's.
quick=True: fewer updates and windows (a smoke run, not for reporting).
"""
import math
import time
from dataclasses import replace

import numpy as np
import torch

from contact_estimator.config import load_config
from contact_estimator.data.synthetic import noise_scale, synthetic_contact_data
from contact_estimator.models.dynamics import DynamicsModel, lugre_coefficients
from contact_estimator.observer.baselines import truth_process_model
from contact_estimator.observer.ekf import ContactEKF, run_filter
from contact_estimator.observer.process import ProcessModel
from contact_estimator.observer.ukf import ContactUKF
from contact_estimator.physics.forcing import Forcing
from contact_estimator.physics.lugre import Unmodelled
from contact_estimator.physics.materials import load_materials, lookup
from contact_estimator.physics.pushes import Onset, simulate_rows
from contact_estimator.training.dynamics import build_windows, rk4_windows, training_series

GOAL_US = 50.0


class _Raw:
    """The baseline: the same update interface, k * delta_meas."""

    def __init__(self, k):
        self.k, self.idx = k, (0, 1)

    def reset(self, y=None):
        pass

    def update(self, dt, f0, f1, y):
        return self.k * y[0]


def _stream(mat, dt, t_end, onset=0.5, sigma=0.01, seed=0):
    t = dt * np.arange(int(round(t_end / dt)) + 1)
    push = Onset(Forcing(), onset) if onset else Forcing()
    truth = simulate_rows([(mat, push, Unmodelled())], t, substeps=max(1, int(round(dt / 0.001))))[0]
    std = noise_scale(truth, sigma, 'relative')
    meas = truth + np.random.default_rng(seed).standard_normal(truth.shape) * std
    return t, np.asarray(push(t), float), truth, meas, std


def effect_model(m) -> ProcessModel:
    """The bench's learned effect, both parts: quadratic damping and a Hunt-Crossley residual,
    two adapted parameters (the true coefficients of material m)."""
    hc = truth_process_model(m, Unmodelled('hunt_crossley'))
    return replace(hc, b2=float(Unmodelled('quadratic').coefficient(m.k, m.c_n)), n_params=2)


def _us_per_update(make, t, F, meas, n, reps=5):
    cols, Fl, dt = meas[:, :2].tolist(), F.tolist(), float(t[1] - t[0])
    n = min(n, len(cols) - 1)
    runs = []
    for _ in range(reps):
        f = make()
        f.reset(cols[0])
        t0 = time.perf_counter()
        for i in range(1, n + 1):
            f.update(dt, Fl[i - 1], Fl[i], cols[i])
        runs.append((time.perf_counter() - t0) / n * 1e6)
    return float(np.median(runs)), float(np.min(runs))


def update_cost(quick: bool) -> dict:
    out = {}
    table = load_materials()
    n = 300 if quick else 3000
    for name in ('material_5', 'material_1'):
        m = lookup(table, name)
        effect = effect_model(m)
        for rate, dt in (('100Hz', 0.01), ('1kHz', 0.001)):
            t, F, _, meas, std = _stream(m, dt, 3.5 if quick else 31.0 * dt / 0.01)
            makers = {'raw_baseline': lambda: _Raw(m.k),
                      'ekf_lugre': lambda: ContactEKF(ProcessModel.lugre(m, 1.3 * m.c_n), noise_std=std[:2]),
                      'ekf_learned_effect': lambda: ContactEKF(effect, noise_std=std[:2]),
                      # the same with the damping's full measurement update (the cost of the
                      # partial update: ratio of the two in the same run)
                      'ekf_learned_effect_full_update': lambda: ContactEKF(effect, noise_std=std[:2],
                                                                           excitation_update=False),
                      'ukf_lugre': lambda: ContactUKF(ProcessModel.lugre(m, 1.3 * m.c_n), noise_std=std[:2])}
            row = {}
            for key, make in makers.items():
                med, best = _us_per_update(make, t, F, meas, n // 6 if key.startswith('ukf') else n)
                row[key] = {'median_us': round(med, 2), 'min_us': round(best, 2)}
            base = row['raw_baseline']['median_us']
            for key in makers:
                row[key]['ratio_vs_raw_loop'] = round(row[key]['median_us'] / base, 1)
            row['partial_vs_full_update'] = round(row['ekf_learned_effect']['median_us']
                                                  / row['ekf_learned_effect_full_update']['median_us'], 3)
            row['goal_us'] = GOAL_US
            row['goal_met'] = bool(row['ekf_learned_effect']['median_us'] <= GOAL_US
                                   and row['ekf_lugre']['median_us'] <= GOAL_US)
            out[f'{name}@{rate}'] = row
    return out


def ekf_vs_ukf(quick: bool) -> dict:
    table = load_materials()[:3] if quick else load_materials()
    out = {}
    for start, onset in (('smooth_onset', 0.5), ('step_at_t0', 0.0)):
        rows = []
        for i, m in enumerate(table):
            t, F, truth, meas, std = _stream(m, 0.01, 5.0 + onset, onset or None, seed=77 + i)
            fn, ft = m.k * truth[:, 0], m.sigma0 * truth[:, 2]
            raw_n, raw_t = np.mean(np.abs(m.k * meas[:, 0] - fn)), np.mean(np.abs(m.sigma0 * meas[:, 2] - ft))
            i2 = int(np.searchsorted(t, onset + 2.0))
            row = {'material': m.name}
            for key, cls in (('ekf', ContactEKF), ('ukf', ContactUKF)):
                o = run_filter(cls(ProcessModel.lugre(m, 1.3 * m.c_n), noise_std=std[:2]), t, F, meas)
                row[f'{key}_fn'] = round(float(np.mean(np.abs(o['f_n'] - fn)) / raw_n), 4)
                row[f'{key}_ft'] = round(float(np.mean(np.abs(o['f_t'] - ft)) / raw_t), 4)
                row[f'{key}_c_err'] = round(float(np.max(np.abs(o['c'][i2:] / m.c_n - 1))), 4)
            rows.append(row)
        out[start] = {'rows': rows, **{f'{k}_worst': max(r[k] for r in rows) for k in rows[0] if k != 'material'}}
    return out


def _timed(fn, reps):
    best, out = math.inf, None
    for _ in range(reps):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def integrators(quick: bool) -> dict:
    """RK4 vs torchode on the exact LuGre model over training windows (forward + backward)."""
    mats = [m for m in load_materials() if m.split == 'train']
    data = synthetic_contact_data(mats, load_config('dataset'))
    series = training_series(data, 0.01, 'relative', 1)
    win = build_windows(series, ('delta', 'v'), 20, 4)
    idx = torch.randperm(win.y0.shape[0], generator=torch.Generator().manual_seed(0))[:64 if quick else 256]
    model = DynamicsModel({'damping': 'linear', 'residual': False})
    base = lugre_coefficients(win.materials)
    y0, f0, fm, f1, dt = win.y0[idx], win.f0[idx], win.fm[idx], win.f1[idx], win.dt[idx]
    scale, mi = win.scale[idx][:, None, :], win.mat[idx]
    with torch.no_grad():
        ref = rk4_windows(model, {k: v[mi] for k, v in base.items()}, y0, f0, fm, f1, dt, 64)

    def run(integrate):
        c = dict(base)
        c['c_hat'] = base['c_hat'].clone().requires_grad_(True)
        pred = integrate({k: v[mi] for k, v in c.items()})
        pred.square().sum().backward()
        return pred.detach()

    rows = []
    reps = 2 if quick else 5
    for n_sub in (1, 2, 4):
        sec, pred = _timed(lambda: run(lambda c: rk4_windows(model, c, y0, f0, fm, f1, dt, n_sub)), reps)
        rows.append({'integrator': f'rk4 h=dt/{n_sub}', 'seconds': round(sec, 4),
                     'max_err': float(((pred - ref).abs() / scale).max())})
    try:
        rows += _torchode_rows(model, run, y0, f0, fm, f1, float(dt[0]), ref, scale, reps)
    except ImportError:
        rows.append({'integrator': 'torchode', 'error': 'torchode not installed (requirements/test.txt)'})
    return {'n_windows': int(len(idx)), 'window': 20, 'rows': rows}


def _torchode_rows(model, run, y0, f0, fm, f1, dt, ref, scale, reps):
    import torchode as to
    B, W = f0.shape
    q1, q2 = 4.0 * fm - 3.0 * f0 - f1, 2.0 * (f0 + f1 - 2.0 * fm)
    rows_idx = torch.arange(B)

    def solve(c, step=None, tol=None):
        def force(t):
            s = t / dt
            k = torch.clamp(torch.floor(s).long(), 0, W - 1)
            u = s - k
            return f0[rows_idx, k] + u * (q1[rows_idx, k] + u * q2[rows_idx, k])
        term = to.ODETerm(lambda t, y: model.rhs_coeff(y, force(t), c))
        ctl = to.FixedStepController() if tol is None else to.IntegralController(atol=tol, rtol=tol, term=term)
        solver = to.AutoDiffAdjoint(to.Tsit5(term=term), ctl)
        t_eval = (dt * torch.arange(W + 1, dtype=torch.float64)).expand(B, W + 1)
        dt0 = torch.full((B,), step if step else dt / 4, dtype=torch.float64)
        return solver.solve(to.InitialValueProblem(y0=y0, t_eval=t_eval), dt0=dt0).ys[:, 1:]

    out = []
    for label, kw in (('tsit5 fixed h=dt', {'step': dt}), ('tsit5 fixed h=dt/2', {'step': dt / 2}),
                      ('tsit5 adaptive tol=1e-4', {'tol': 1e-4}), ('tsit5 adaptive tol=1e-6', {'tol': 1e-6})):
        sec, pred = _timed(lambda: run(lambda c: solve(c, **kw)), reps)
        out.append({'integrator': f'torchode {label}', 'seconds': round(sec, 4),
                    'max_err': float(((pred - ref).abs() / scale).max())})
    return out


def run(quick: bool = False) -> dict:
    torch.set_num_threads(1)
    t0 = time.perf_counter()
    res = {'update_cost': update_cost(quick), 'ekf_vs_ukf': ekf_vs_ukf(quick),
           'integrators': integrators(quick)}
    res['goal_met'] = all(r['goal_met'] for k, r in res['update_cost'].items() if k.endswith('1kHz'))
    res['wall_s'] = round(time.perf_counter() - t0, 1)
    return res
