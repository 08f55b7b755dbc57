"""Evaluation of one trained model on a cell's dataset: metric records and figure arrays."""
from typing import Dict, Optional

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


def evaluate_model(model, ds, data, phys, cell: dict, cfg: dict):
    """Metric records [(metric, value, material)] and figure arrays of one trained model."""
    from contact_estimator.study import metrics
    ev = cfg['evaluation']
    dt, eps = float(ev.get('residual_dt', 0.01)), ds.cone_epsilon
    mats = ds.materials
    truth_std = metrics.truth_scales(ds)
    recs = []

    def add(metric, value, material=None):
        recs.append((metric, float(value), material))

    def split_metrics(samples, prefix):
        """Pooled + per-material metrics of predictions on `samples` (ground truth y_true)."""
        cols = {k: [] for k in ('pd', 'pv', 'pfn', 'pft', 'truth', 'k', 's0', 'mu', 'r1', 'r2', 'r3')}
        per_mat_nmae = {}
        for idx, mask in _groups(samples):
            mat = mats[idx]
            t, truth = samples.t[mask], samples.y_true[mask]
            pred = predict_channels(model, mat, t)
            pm, pp = predict_channels(model, mat, t - dt), predict_channels(model, mat, t + dt)
            r = lugre_residuals(_state(pm), _state(pred), _state(pp), dt, mat.k, mat.c_n, mat.v_s,
                                ds.mass, np.asarray(phys.forcing(t), dtype=np.float64))
            for name, arr in zip(('r1', 'r2', 'r3'), r):
                cols[name].append(arr)
            n = len(t)
            cols['pd'].append(pred['delta'])
            cols['pv'].append(pred['v'])
            cols['pfn'].append(pred['f_n'])
            cols['pft'].append(pred['f_t'])
            cols['truth'].append(truth)
            for key, val in (('k', mat.k), ('s0', mat.sigma0), ('mu', mat.mu)):
                cols[key].append(np.full(n, val))
            m = metrics.state_force_mae(pred['delta'], pred['v'], pred['f_n'], pred['f_t'], truth,
                                        mat.k, mat.sigma0)
            for key, val in m.items():
                add(f'{prefix}{key}', val, mat.name)
            nmae = metrics.normalized_mae(pred['delta'], truth[:, 0], truth_std[mat.name][0])
            per_mat_nmae[mat.name] = nmae
            add(f'{prefix}nmae_delta', nmae, mat.name)
            add(f'{prefix}violation_rate', metrics.violation_rate(pred['f_n'], pred['f_t'], mat.mu, eps),
                mat.name)
        cat = {k: np.concatenate(v) if v else np.zeros(0) for k, v in cols.items()}
        if len(cat['pd']) == 0:
            return per_mat_nmae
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
        return per_mat_nmae

    reg = split_metrics(ds.test, '')
    if cell['scope'] == 'extrap':     # the temporal-extrapolation metric of Table 6, named as such
        add('extrap_mae_delta', next(v for m, v, mat in recs if m == 'mae_delta' and mat is None))
    zs = split_metrics(ds.zero_shot, 'zs_') if len(ds.zero_shot) else {}
    if reg and zs:
        add('zs_gap_nmae_delta', metrics.relative_gap(np.mean(list(zs.values())),
                                                      np.mean(list(reg.values()))))
    hist = getattr(model, 'history', None) or {}
    for name, val in (final_residual_weights(hist) or {}).items():
        add(f'residual_weight_{name}', val)

    arrays = {}
    if is_figure_cell(cfg, cell):
        t_grid = data.series[0].t
        show = [i for i, m in enumerate(mats) if m.split == ZERO_SHOT]
        arrays['t'] = t_grid.astype(np.float32)
        arrays['zs_names'] = np.array([mats[i].name for i in show])
        arrays['zs_truth'] = np.stack([data.series[i].true_state for i in show]).astype(np.float32)
        arrays['zs_pred'] = np.stack([np.stack([predict_channels(model, mats[i], t_grid)[c] for c in
                                                STATE_CHANNELS], axis=1) for i in show]
                                     ).astype(np.float32)
        arrays['zs_sample_mat'] = np.array([mats[i].name for i in ds.zero_shot.material_index])
        arrays['zs_sample_t'] = ds.zero_shot.t.astype(np.float32)
        arrays['zs_sample_y'] = ds.zero_shot.y.astype(np.float32)
    if cell['method'] == 'ude':
        ude = cfg.get('ude') or {}
        lo, hi = ude.get('v_range', [-0.3, 0.3])
        v = np.linspace(float(lo), float(hi), int(ude.get('v_points', 61)))
        g_all = []
        for mat in mats:
            g = np.asarray(model.ude_g(mat, v), dtype=np.float64).ravel()
            g_all.append(g)
            for key, val in ude_recovery(v, g, mat.c_n).items():
                add(f'ude_{key}', val, mat.name)
        arrays['ude_v'] = v.astype(np.float32)
        arrays['ude_g'] = np.stack(g_all).astype(np.float32)
        arrays['ude_names'] = np.array([m.name for m in mats])
        arrays['ude_c_n'] = np.array([m.c_n for m in mats], dtype=np.float32)
    return recs, arrays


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
