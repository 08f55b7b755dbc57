"""The curve figures of a study: zero-shot trajectories (paper Figs. 2, 4, 5) and the UDE's g(v)
(paper Fig. 3), each model as the median over every seed with its min–max band."""
from pathlib import Path
from typing import Dict, List, Tuple

import numpy as np

from contact_estimator.study.cells import cell_id
from contact_estimator.study.format import LEARNED, variant_name
from contact_estimator.study.results import Results

COLORS = {'data': '#7f7f7f', 'pinn': '#1f77b4', 'pinn_penalty': '#d62728', 'pinn_hard': '#9467bd',
          'ude': '#2ca02c'}
ZS_PANELS = (('δ [m]', 0), ('v [m/s]', 1), ('F_n [N]', 3), ('F_t [N]', 4))


def plt_agg():
    import matplotlib
    matplotlib.use('Agg', force=True)
    import matplotlib.pyplot as plt
    return plt


def seed_stats(values):
    """(median, min, max) of the finite values (NaN for none)."""
    arr = np.asarray([v for v in values if np.isfinite(v)], dtype=np.float64)
    if not arr.size:
        return float('nan'), float('nan'), float('nan')
    return float(np.median(arr)), float(arr.min()), float(arr.max())


def seed_arrays(R: Results, out_dir: Path, cond: dict, method: str, coll: str) -> list:
    """The cells/<id>.npz arrays of every seed of one model in one condition (those present)."""
    out = []
    for seed in R.seeds:
        c = {'density': cond.get('density'), 'noise': float(cond.get('noise', 0)),
             'scope': cond.get('scope'), 'method': method, 'collocation': coll, 'seed': seed}
        path = out_dir / 'cells' / f'{cell_id(c)}.npz'
        if path.exists():
            out.append(np.load(path))
    return out


def band(ax, x, curves, color, label, ls='-'):
    """Median over seeds as a line, min–max as a band."""
    stack = np.stack(curves)
    ax.fill_between(x, stack.min(axis=0), stack.max(axis=0), color=color, alpha=0.18, lw=0)
    ax.plot(x, np.median(stack, axis=0), color=color, lw=1.2, ls=ls,
            label=f'{label} (median of {len(curves)} seeds)')


def _zs_models(R: Results, out_dir: Path, cond: dict) -> Dict[Tuple[str, str], list]:
    found = {}
    for method in LEARNED:
        for coll in (['none'] if method == 'data' else ['paper', 'dense']):
            arrs = seed_arrays(R, out_dir, cond, method, coll)
            if arrs and 'zs_pred' in arrs[0]:
                found[(method, coll)] = arrs
    return found


def _material_forces(R: Results, name: str) -> Tuple[float, float]:
    mat = next((m for m in R.cfg.get('materials') or [] if m['name'] == name), {})
    return float(mat.get('k', np.nan)), float(mat.get('sigma0', np.nan))


def _zs_figure(R: Results, found, name: str, k: int, number: int, cond: dict, path: Path, dpi):
    plt = plt_agg()
    ref = next(iter(found.values()))[0]
    kk, s0 = _material_forces(R, name)
    t, truth = ref['t'], ref['zs_truth'][k].astype(np.float64)
    true_ch = np.stack([truth[:, 0], truth[:, 1], truth[:, 2], kk * truth[:, 0], s0 * truth[:, 2]], 1)
    sel = ref['zs_sample_mat'] == name
    st, sy = ref['zs_sample_t'][sel], ref['zs_sample_y'][sel]
    samples = {0: sy[:, 0], 1: sy[:, 1], 3: kk * sy[:, 0], 4: s0 * sy[:, 2]}
    fig, axes = plt.subplots(5, 1, figsize=(9, 11), sharex=True)
    for ax, (label, ch) in zip(axes, ZS_PANELS):
        ax.plot(t, true_ch[:, ch], color='black', lw=2.0, label='ground truth')
        ax.scatter(st, samples[ch], s=3, color='orange', alpha=0.5, label='samples (noisy)', zorder=1)
        for (method, coll), arrs in found.items():
            band(ax, t, [a['zs_pred'][k][:, ch] for a in arrs], COLORS[method],
                 variant_name(method, coll), '--' if coll == 'dense' else '-')
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    ax = axes[-1]
    for (method, coll), arrs in found.items():
        band(ax, t, [np.abs(a['zs_pred'][k][:, 3] - true_ch[:, 3]) + 1e-6 for a in arrs],
             COLORS[method], variant_name(method, coll), '--' if coll == 'dense' else '-')
    ax.set_yscale('log')
    ax.set_ylabel('|F_n error| [N]')
    ax.grid(alpha=0.3)
    ax.set_xlabel('t [s]')
    axes[0].legend(fontsize=6, ncol=3, loc='upper right')
    axes[0].set_title(f'Fig. {number} — zero-shot {name} (never trained on); {cond.get("density")}, '
                      f'σ={cond.get("noise")}, {cond.get("scope")}: median over seeds, band = '
                      'min–max', fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path


def fig_zero_shot(R: Results, out_dir: Path, dpi: int) -> List[Path]:
    cond = ((R.cfg.get('figures') or {}).get('condition')) or {}
    found = _zs_models(R, out_dir, cond)
    if not found:
        return []
    names = [str(n) for n in next(iter(found.values()))[0]['zs_names']]
    numbers = [2, 4, 5] + list(range(6, 6 + max(0, len(names) - 3)))
    return [_zs_figure(R, found, name, k, numbers[k], cond, out_dir /
                       f'fig{numbers[k]}_zero_shot_{name}.png', dpi)
            for k, name in enumerate(names)]


def _ude_cells(R: Results, out_dir: Path):
    """{collocation: [arrays of every seed]} of the first UDE condition with arrays."""
    for cond in (R.cfg.get('ude') or {}).get('conditions') or []:
        found = {coll: seed_arrays(R, out_dir, cond, 'ude', coll) for coll in ('paper', 'dense')}
        found = {k: v for k, v in found.items() if v and 'ude_g' in v[0]}
        if found:
            return cond, found
    return None, {}


def fig_ude(R: Results, out_dir: Path, dpi: int) -> List[Path]:
    plt = plt_agg()
    cond, found = _ude_cells(R, out_dir)
    if not found:
        return []
    ref = next(iter(found.values()))[0]
    names, c_n, v = [str(n) for n in ref['ude_names']], ref['ude_c_n'], ref['ude_v']
    splits = {m['name']: m.get('split') for m in R.cfg.get('materials') or []}
    cols = 5
    rows = int(np.ceil(len(names) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 3.0 * rows), sharex=True,
                             squeeze=False)
    for i, name in enumerate(names):
        ax = axes.ravel()[i]
        ax.plot(v, c_n[i] * v, color='black', lw=2.0, label='c_n v (truth)')
        slopes = []
        for coll, arrs in found.items():
            curves = [a['ude_g'][i] for a in arrs]
            band(ax, v, curves, COLORS['ude'] if coll == 'paper' else '#8c564b', f'g(v) [{coll}]',
                 '--' if coll == 'dense' else '-')
            slopes += [float(np.polyfit(v, g, 1)[0]) for g in curves]
        med, lo, hi = seed_stats(slopes)
        ax.set_title(f'{name} ({splits.get(name, "?")}): c_n {c_n[i]:g}\n'
                     f'ĉ_n median {med:.1f} (range {lo:.1f}–{hi:.1f})', fontsize=8)
        ax.grid(alpha=0.3)
        ax.tick_params(labelsize=7)
    for ax in axes.ravel()[len(names):]:
        ax.set_visible(False)
    axes[0, 0].legend(fontsize=6)
    fig.supxlabel('v [m/s]', fontsize=9)
    fig.supylabel('damping force g(v) [N]', fontsize=9)
    fig.suptitle(f'Fig. 3 — UDE g(v) against c_n v, all {len(names)} materials; '
                 f'{cond.get("density")}, σ={cond.get("noise")}, {cond.get("scope")}: median over '
                 'seeds, band = min–max', fontsize=10)
    fig.tight_layout()
    path = out_dir / 'fig3_ude_g.png'
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return [path]
