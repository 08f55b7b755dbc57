"""Evaluation of one trained model on a cell's dataset: metric records and figure arrays."""
from typing import Dict, List, Optional, Tuple

import numpy as np

from contact_estimator.models.recovery import ude_recovery
from contact_estimator.physics.lugre import lugre_residuals
from contact_estimator.physics.materials import ZERO_SHOT
from contact_estimator.study.cells import is_figure_cell

STATE_CHANNELS = ('delta', 'v', 'z', 'f_n', 'f_t')


# ----------------------------------------------------------------------------- evaluation
def predict_channels(model, material, t):
    p = model.predict(material, np.asarray(t, dtype=np.float64))
    return {name: np.asarray(getattr(p, name), dtype=np.float64) for name in STATE_CHANNELS}


def _state(pred):
    return np.stack([pred['delta'], pred['v'], pred['z']], axis=1)


def _groups(samples):
    for idx in np.unique(samples.material_index):
        yield int(idx), samples.material_index == idx


class MetricLog:
    """The metric records of one cell, in order: (metric, value, material or None)."""

    def __init__(self):
        self.records: List[Tuple[str, float, Optional[str]]] = []

    def add(self, metric: str, value, material: Optional[str] = None) -> None:
        self.records.append((metric, float(value), material))

    def pooled(self, metric: str) -> float:
        return next(v for m, v, mat in self.records if m == metric and mat is None)


class _Columns:
    """Per-material arrays of one split, concatenated for the pooled metrics."""
    KEYS = ('pd', 'pv', 'pfn', 'pft', 'truth', 'k', 's0', 'mu', 'r1', 'r2', 'r3')

    def __init__(self):
        self.cols = {k: [] for k in self.KEYS}

    def append(self, mat, pred, truth, residuals) -> None:
        n = len(truth)
        for name, arr in zip(('r1', 'r2', 'r3'), residuals):
            self.cols[name].append(arr)
        for key, ch in (('pd', 'delta'), ('pv', 'v'), ('pfn', 'f_n'), ('pft', 'f_t')):
            self.cols[key].append(pred[ch])
        self.cols['truth'].append(truth)
        for key, val in (('k', mat.k), ('s0', mat.sigma0), ('mu', mat.mu)):
            self.cols[key].append(np.full(n, val))

    def concatenated(self) -> Dict[str, np.ndarray]:
        return {k: np.concatenate(v) if v else np.zeros(0) for k, v in self.cols.items()}


class SplitEvaluator:
    """Pooled + per-material metrics of one model's predictions on a split (ground truth y_true)."""

    def __init__(self, model, ds, phys, log: MetricLog, dt: float):
        from contact_estimator.study import metrics
        self.model, self.ds, self.phys, self.log, self.dt = model, ds, phys, log, dt
        self.truth_std = metrics.truth_scales(ds)

    def residuals(self, mat, t, pred):
        pm = predict_channels(self.model, mat, t - self.dt)
        pp = predict_channels(self.model, mat, t + self.dt)
        return lugre_residuals(_state(pm), _state(pred), _state(pp), self.dt, mat.k, mat.c_n,
                               mat.v_s, self.ds.mass,
                               np.asarray(self.phys.forcing(t), dtype=np.float64))

    def material(self, mat, t, truth, prefix, cols: _Columns) -> float:
        """Metrics of one material; returns its nMAE of delta."""
        from contact_estimator.study import metrics
        pred = predict_channels(self.model, mat, t)
        cols.append(mat, pred, truth, self.residuals(mat, t, pred))
        m = metrics.state_force_mae(pred['delta'], pred['v'], pred['f_n'], pred['f_t'], truth,
                                    mat.k, mat.sigma0)
        for key, val in m.items():
            self.log.add(f'{prefix}{key}', val, mat.name)
        nmae = metrics.normalized_mae(pred['delta'], truth[:, 0], self.truth_std[mat.name][0])
        self.log.add(f'{prefix}nmae_delta', nmae, mat.name)
        self.log.add(f'{prefix}violation_rate',
                     metrics.violation_rate(pred['f_n'], pred['f_t'], mat.mu, self.ds.cone_epsilon),
                     mat.name)
        return nmae

    def pooled(self, cat: Dict[str, np.ndarray], prefix: str, per_mat_nmae: dict) -> None:
        from contact_estimator.study import metrics
        eps, add = self.ds.cone_epsilon, self.log.add
        m = metrics.state_force_mae(cat['pd'], cat['pv'], cat['pfn'], cat['pft'], cat['truth'],
                                    cat['k'], cat['s0'])
        for key, val in m.items():
            add(f'{prefix}{key}', val)
        for key, val in metrics.rms_residuals(cat['r1'], cat['r2'], cat['r3']).items():
            add(f'{prefix}{key}', val)
        add(f'{prefix}violation_rate', metrics.violation_rate(cat['pfn'], cat['pft'], cat['mu'], eps))
        fn_true, ft_true = cat['k'] * cat['truth'][:, 0], cat['s0'] * cat['truth'][:, 2]
        add(f'{prefix}violation_rate_truth', metrics.violation_rate(fn_true, ft_true, cat['mu'], eps))
        add(f'{prefix}nmae_delta', float(np.mean(list(per_mat_nmae.values()))))

    def split(self, samples, prefix: str) -> Dict[str, float]:
        """Every metric of `samples`; returns {material: nMAE of delta}."""
        cols, per_mat_nmae = _Columns(), {}
        for idx, mask in _groups(samples):
            mat = self.ds.materials[idx]
            per_mat_nmae[mat.name] = self.material(mat, samples.t[mask], samples.y_true[mask],
                                                   prefix, cols)
        cat = cols.concatenated()
        if len(cat['pd']):
            self.pooled(cat, prefix, per_mat_nmae)
        return per_mat_nmae


def figure_arrays(model, ds, data) -> Dict[str, np.ndarray]:
    """Zero-shot trajectories (truth, prediction, the noisy samples) for figures 2, 4, 5."""
    mats = ds.materials
    t_grid = data.series[0].t
    show = [i for i, m in enumerate(mats) if m.split == ZERO_SHOT]
    pred = [np.stack([predict_channels(model, mats[i], t_grid)[c] for c in STATE_CHANNELS], axis=1)
            for i in show]
    return {'t': t_grid.astype(np.float32),
            'zs_names': np.array([mats[i].name for i in show]),
            'zs_truth': np.stack([data.series[i].true_state for i in show]).astype(np.float32),
            'zs_pred': np.stack(pred).astype(np.float32),
            'zs_sample_mat': np.array([mats[i].name for i in ds.zero_shot.material_index]),
            'zs_sample_t': ds.zero_shot.t.astype(np.float32),
            'zs_sample_y': ds.zero_shot.y.astype(np.float32)}


def ude_arrays(model, mats, ude_cfg: dict, log: MetricLog) -> Dict[str, np.ndarray]:
    """The UDE's learned g(v) of every material, and its c_n recovery records (Table 7, Fig. 3)."""
    lo, hi = ude_cfg.get('v_range', [-0.3, 0.3])
    v = np.linspace(float(lo), float(hi), int(ude_cfg.get('v_points', 61)))
    g_all = []
    for mat in mats:
        g = np.asarray(model.ude_g(mat, v), dtype=np.float64).ravel()
        g_all.append(g)
        for key, val in ude_recovery(v, g, mat.c_n).items():
            log.add(f'ude_{key}', val, mat.name)
    return {'ude_v': v.astype(np.float32), 'ude_g': np.stack(g_all).astype(np.float32),
            'ude_names': np.array([m.name for m in mats]),
            'ude_c_n': np.array([m.c_n for m in mats], dtype=np.float32)}


def evaluate_model(model, ds, data, phys, cell: dict, cfg: dict):
    """Metric records [(metric, value, material)] and figure arrays of one trained model."""
    from contact_estimator.study import metrics
    log = MetricLog()
    evaluator = SplitEvaluator(model, ds, phys, log, float(cfg['evaluation'].get('residual_dt', 0.01)))
    reg = evaluator.split(ds.test, '')
    if cell['scope'] == 'extrap':     # the temporal-extrapolation metric of Table 6, named as such
        log.add('extrap_mae_delta', log.pooled('mae_delta'))
    zs = evaluator.split(ds.zero_shot, 'zs_') if len(ds.zero_shot) else {}
    if reg and zs:
        log.add('zs_gap_nmae_delta', metrics.relative_gap(np.mean(list(zs.values())),
                                                          np.mean(list(reg.values()))))
    for name, val in (final_residual_weights(getattr(model, 'history', None) or {}) or {}).items():
        log.add(f'residual_weight_{name}', val)
    arrays = figure_arrays(model, ds, data) if is_figure_cell(cfg, cell) else {}
    if cell['method'] == 'ude':
        arrays.update(ude_arrays(model, ds.materials, cfg.get('ude') or {}, log))
    return log.records, arrays


def final_residual_weights(history) -> Optional[Dict[str, float]]:
    """The adaptive residual weights at the end of training, if the model's history logs them."""
    if not isinstance(history, dict):
        return None
    for key in ('residual_weights', 'final_residual_weights', 'weights'):
        val = history.get(key)
        if isinstance(val, list) and val:
            val = val[-1]
        if isinstance(val, dict) and val:
            try:
                return {str(k): float(v) for k, v in val.items() if k in ('r1', 'r2', 'r3')}
            except (TypeError, ValueError):
                return None
    return None
