"""Helpers of the observer tests: short ground-truth streams and one tiny trained dynamics model
per test session (cached), so that the observer, evaluation and CLI tests share it."""
import functools

import numpy as np

from contact_estimator.config import load_config
from contact_estimator.data.series import MaterialSeries
from contact_estimator.data.synthetic import noise_scale, synthetic_contact_data
from contact_estimator.physics.forcing import Forcing
from contact_estimator.physics.lugre import Unmodelled
from contact_estimator.physics.materials import Material, load_materials, lookup
from contact_estimator.physics.pushes import Onset, simulate_rows

PAPER_PUSH = Forcing()
ONSET_PUSH = Onset(PAPER_PUSH, 0.5)      # the paper push after 0.5 s without contact
OUTSIDE = {'outside_1': Material('outside_1', 500.0, 25.0, 50.0, 0.25, 0.02, 'zero_shot'),
           'outside_3': Material('outside_3', 30000.0, 300.0, 1000.0, 0.85, 0.0015, 'zero_shot')}


def material(name) -> Material:
    """A material by name (the table or OUTSIDE), or a Material as it is."""
    if isinstance(name, Material):
        return name
    return OUTSIDE[name] if name in OUTSIDE else lookup(load_materials(), name)


def stream(name='material_5', sigma=0.01, seed=3, t_end=5.0, dt=0.01, forcing=PAPER_PUSH,
           effect=Unmodelled(), t=None):
    """(MaterialSeries with truth, per-channel noise std) of one material."""
    m = material(name)
    t = dt * np.arange(int(round(t_end / dt)) + 1) if t is None else np.asarray(t, float)
    truth = simulate_rows([(m, forcing, effect)], t, substeps=10)[0]
    std = noise_scale(truth, sigma, 'relative')
    meas = truth + np.random.default_rng(seed).standard_normal(truth.shape) * std
    return MaterialSeries(m, t, meas, np.asarray(forcing(t), float), truth), std


def ratios(s: MaterialSeries, out: dict):
    """(F_n MAE / raw, F_t MAE / raw) of an observer output on a stream."""
    m = s.material
    fn, ft = m.k * s.true_state[:, 0], m.sigma0 * s.true_state[:, 2]
    raw_n = np.mean(np.abs(m.k * s.measured[:, 0] - fn))
    raw_t = np.mean(np.abs(m.sigma0 * s.measured[:, 2] - ft))
    return np.mean(np.abs(out['f_n'] - fn)) / raw_n, np.mean(np.abs(out['f_t'] - ft)) / raw_t


@functools.lru_cache(maxsize=None)
def tiny_dynamics(damping='linear', residual=False, unmodelled='none', stride=None, refit_iters=None):
    """(model, history, training series): a small dynamics model trained on three training
    materials' paper push (sigma 0.01), seconds on one thread; stride: one shooting window every
    `stride` samples, refit_iters: of the pruning (default: the quick preset's)."""
    from contact_estimator.training.dynamics import dynamics_config, train_dynamics, training_series
    dcfg = load_config('dataset', None if unmodelled == 'none' else f'dataset.{unmodelled}')
    mats = [m for m in load_materials() if m.name in ('material_1', 'material_4', 'material_5')]
    data = synthetic_contact_data(mats, dcfg)
    series = training_series(data, 0.01, 'relative', 1)
    cfg = dynamics_config('quick', overrides={'architecture': {'damping': damping, 'residual': residual},
                                              'optimiser': {'iters': 120},
                                              **({'shooting': {'stride': stride}} if stride else {}),
                                              **({'prune': {'refit_iters': refit_iters}} if refit_iters else {})})
    model, hist = train_dynamics(series, cfg, seed=0, progress=False)
    return model, hist, series, cfg
