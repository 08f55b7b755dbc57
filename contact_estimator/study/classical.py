"""The classical estimators of the report (Tables 1 and 3, the summary) as study cells of kind
`classical`: one per (density, noise, scope, seed, estimator), on the same test and zero-shot
samples as the learned models, with the same noise draw and the same metrics (study.evaluate).

The estimators are those of observer.baselines (their one home); this module runs them on a
cell's measured streams and looks their estimates up at the sample times. Per material the
stream is every time stamp of the dataset (its collocation rows: t, the measured δ, v, z of the
cell's noise draw, F_ext). What each estimator is given:
- raw: the measurement at the sample (F_n = k δ_meas, F_t = σ0 z_meas);
- savgol: the causal Savitzky–Golay filter (window, order) of the measured δ, v, z up to it;
- lsq_sim: c_n by least squares from the measured stream of the training window (interp: the
  whole stream; extrap: t ≤ split time, as the learned models), then the LuGre simulation with
  it from the measured initial state (z0 = 0), over the whole stream;
- known_sim: the same simulation with the true c_n: the floor of a perfect model started from
  a noisy measurement;
- observer: the classical LuGre EKF on (δ, v) (z unmeasured), its damping adapted online from a
  prior `c0_factor` c_n (default 1.3: 30 % off, as the observer's own evaluation), told the
  sensor's noise std (the cell's σ times each channel's spread, as drawn). It estimates forces,
  not v: its v columns are '—'.
None of them is trained, so the held-out materials are treated like the others (lsq_sim fits
their own stream): a learned model's zero-shot prediction sees no data of those materials.
"""
from types import SimpleNamespace
from typing import Dict

import numpy as np

CLASSICAL_METHODS = ('raw', 'savgol', 'lsq_sim', 'known_sim', 'observer')
DEFAULTS = {'savgol_window': 15, 'savgol_order': 2, 'observer_c0_factor': 1.3,
            'observer_c_prior_std': 0.3, 'observer_channels': ['delta', 'v']}
_GRID_TOL = 1e-6


def settings(cfg: dict) -> dict:
    """The `classical` section of a study config over DEFAULTS; unknown keys and methods refused."""
    sec = dict((cfg or {}).get('classical') or {})
    methods = list(sec.pop('methods', []) or [])
    bad = sorted(set(methods) - set(CLASSICAL_METHODS))
    if bad:
        raise ValueError(f'study config classical.methods: unknown {bad} '
                         f'({", ".join(CLASSICAL_METHODS)})')
    unknown = sorted(set(sec) - set(DEFAULTS))
    if unknown:
        raise ValueError(f'study config classical: unknown keys {unknown} ({", ".join(DEFAULTS)})')
    return dict(DEFAULTS, **sec, methods=methods)


class StreamEstimate:
    """Per-stamp estimates of every material, answered like ContactModel.predict(material, t):
    delta, v, z, f_n, f_t at the stamps of `t`. Before the first or after the last stamp (the
    evaluation residual's t ± dt at the ends) the two end stamps are extrapolated linearly, so
    the residual's central difference becomes one-sided there."""
    method = 'classical'
    history = None

    def __init__(self, streams: Dict[str, tuple]):
        self.streams = streams            # {material name: (t, {channel: (T,) array})}

    def predict(self, material, t):
        grid, est = self.streams[material.name]
        t = np.atleast_1d(np.asarray(t, dtype=np.float64))
        idx = np.clip(np.searchsorted(grid, t - _GRID_TOL), 0, len(grid) - 1)
        inside = (t >= grid[0] - _GRID_TOL) & (t <= grid[-1] + _GRID_TOL)
        off = inside & (np.abs(grid[idx] - t) > _GRID_TOL)
        if np.any(off):
            raise ValueError(f'{material.name}: classical estimates exist at the stream\'s time '
                             f'stamps only; t={t[off][0]:g} is not one')
        out = {k: v[idx] for k, v in est.items()}
        for end, sel in ((0, t < grid[0] - _GRID_TOL), (-1, t > grid[-1] + _GRID_TOL)):
            if np.any(sel) and len(grid) > 1:
                i, j = (0, 1) if end == 0 else (-1, -2)
                w = (t[sel] - grid[i]) / (grid[j] - grid[i])
                for k, v in est.items():
                    out[k][sel] = v[i] + w * (v[j] - v[i])
        return SimpleNamespace(**out)


def _state(mat, delta, v, z) -> dict:
    return {'delta': delta, 'v': v, 'z': z, 'f_n': mat.k * delta, 'f_t': mat.sigma0 * z}


def _from_forces(mat, out: dict, v) -> dict:
    return _state(mat, out['f_n'] / mat.k, v, out['f_t'] / mat.sigma0)


def estimate(method: str, mat, stream, ctx: dict) -> dict:
    """The estimator `method` on one material's stream (t, y (T, 3), f_ext, window mask,
    noise std (3,)): {delta, v, z, f_n, f_t: (T,)}."""
    from contact_estimator.observer import baselines as bl
    from contact_estimator.observer.ekf import CHANNELS, ContactEKF, run_filter
    from contact_estimator.observer.process import ProcessModel, ProcessNoise
    t, y, f, window, std = stream
    s, mass = ctx['settings'], ctx['mass']
    if method == 'raw':
        return _from_forces(mat, bl.raw(mat, y), y[:, 1])
    if method == 'savgol':
        w, p = int(s['savgol_window']), int(s['savgol_order'])
        return _from_forces(mat, bl.savgol(mat, y, w, p), bl.savgol_causal(y[:, 1], w, p))
    x0 = [y[0, 0], y[0, 1], 0.0]
    if method in ('lsq_sim', 'known_sim'):
        if method == 'lsq_sim':
            c_fit = bl.fit_damping_ls(t[window], y[window, 0], y[window, 1], f[window], mat.k, mass)
            pm = ProcessModel.lugre(mat, max(c_fit, 1e-3), mass=mass)
        else:
            pm = bl.truth_process_model(mat, ctx.get('effect'), mass)
        sim = bl.simulate_model(pm, t, f, x0)
        return _state(mat, sim[:, 0], sim[:, 1], sim[:, 2])
    if method == 'observer':
        channels = tuple(s['observer_channels'])
        pm = ProcessModel.lugre(mat, float(s['observer_c0_factor']) * mat.c_n,
                                float(s['observer_c_prior_std']), mass=mass)
        filt = ContactEKF(pm, channels, noise_std=std[[CHANNELS.index(c) for c in channels]],
                          noise=ProcessNoise())
        return _from_forces(mat, run_filter(filt, t, f, y, 0), np.full(len(t), np.nan))
    raise ValueError(f'unknown classical estimator {method!r} ({", ".join(CLASSICAL_METHODS)})')


def streams_of(ds, cell: dict, cfg: dict) -> Dict[str, tuple]:
    """Every material's measured stream of a dataset, with its fit window and noise std."""
    from contact_estimator.data.synthetic import noise_scale
    coll, cond = ds.collocation, ds.condition
    split = float(cond.get('split_time', np.inf))
    sigma, mode = cond.get('noise_sigma'), cond.get('noise_mode', 'relative')
    out = {}
    for idx, mat in enumerate(ds.materials):
        sel = coll.material_index == idx
        order = np.argsort(coll.t[sel], kind='stable')
        t, y, f = coll.t[sel][order], coll.y[sel][order], coll.f_ext[sel][order]
        truth = coll.y_true[sel][order]
        window = t <= split + 1e-9 if cell['scope'] == 'extrap' else np.ones(len(t), bool)
        std = (noise_scale(truth, float(sigma), mode) if sigma else np.zeros(3))
        out[mat.name] = (t, y, f, window, np.maximum(std, 1e-12))
    return out


def classical_model(ds, cell: dict, cfg: dict, phys) -> StreamEstimate:
    ctx = {'settings': settings(cfg), 'mass': float(ds.mass),
           'effect': getattr(phys, 'unmodelled', None)}
    streams = streams_of(ds, cell, cfg)
    by_name = {m.name: m for m in ds.materials}
    return StreamEstimate({name: (st[0], estimate(cell['method'], by_name[name], st, ctx))
                           for name, st in streams.items()})
