"""PNG figures of a study (matplotlib, Agg backend), from results.json and the cells/*.npz arrays.

- fig1_ablation.png          paper Fig. 1: test δ-MAE (and F_t-MAE) per condition and model, mean ± std
- fig2_zero_shot_<m3>.png    paper Figs. 2, 4, 5: zero-shot trajectories of the held-out materials
  fig4_zero_shot_<m6>.png    (δ and v over time: ground truth, the noisy test samples, and the
  fig5_zero_shot_<m9>.png    predictions of data-only, PINN, PINN+penalty of the figure condition)
- fig3_ude_g.png             paper Fig. 3: learned g(v) against c_n v for materials 1-5
"""
from pathlib import Path
from typing import List

import numpy as np

from contact_estimator.study.cells import cell_id
from contact_estimator.study.format import cond_name, variant_name
from contact_estimator.study.results import Results

COLORS = {'data': '#7f7f7f', 'pinn': '#1f77b4', 'pinn_penalty': '#d62728', 'ude': '#2ca02c'}


def _plt():
    import matplotlib
    matplotlib.use('Agg', force=True)
    import matplotlib.pyplot as plt
    return plt


def fig_ablation(R: Results, path: Path, dpi: int) -> Path:
    plt = _plt()
    variants = R.variants()
    conds = [c for c in R.conditions if any(R.has(c, *v) for v in variants)]
    fig, axes = plt.subplots(2, 1, figsize=(max(7, 1.3 * len(conds) + 3), 7), sharex=True)
    width = 0.8 / max(1, len(variants))
    x = np.arange(len(conds))
    for ax, metric, label in ((axes[0], 'mae_delta', 'test MAE δ [m]'),
                              (axes[1], 'mae_f_t', 'test MAE F_t [N]')):
        for j, var in enumerate(variants):
            ms = [R.ms(c, *var, metric) for c in conds]
            mean = np.array([m[0] for m in ms])
            std = np.array([m[1] for m in ms])
            hatch = '//' if var[1] == 'dense' else None
            ax.bar(x + (j - (len(variants) - 1) / 2) * width, mean, width, yerr=std, capsize=2,
                   color=COLORS.get(var[0], 'k'), alpha=0.6 if var[1] == 'dense' else 0.9,
                   hatch=hatch, label=variant_name(*var), edgecolor='black', linewidth=0.4)
        ax.set_ylabel(label)
        ax.set_yscale('log')
        ax.grid(axis='y', alpha=0.3)
    axes[1].set_xticks(x)
    axes[1].set_xticklabels([cond_name(c).replace(', ', '\n') for c in conds], fontsize=8)
    lo, hi = axes[0].get_ylim()
    axes[0].set_ylim(lo, hi * 4)          # head room for the legend (log axis)
    axes[0].legend(fontsize=7, ncol=min(5, len(variants)), loc='upper left')
    axes[0].set_title(f'Ablation (paper Fig. 1): mean ± std over seeds {R.seeds}')
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path


def _figure_cells(R: Results, out_dir: Path):
    fcfg = R.cfg.get('figures') or {}
    cond = fcfg.get('condition') or {}
    seed = int(fcfg.get('seed', R.seeds[0] if R.seeds else 0))
    coll = fcfg.get('collocation', 'paper')
    found = {}
    for method in ('data', 'pinn', 'pinn_penalty'):
        for c_opt in (['none'] if method == 'data' else [coll] + [x for x in ('paper', 'dense')
                                                                 if x != coll]):
            c = {'density': cond.get('density'), 'noise': float(cond.get('noise', 0)),
                 'scope': cond.get('scope'), 'method': method, 'collocation': c_opt, 'seed': seed}
            path = out_dir / 'cells' / f'{cell_id(c)}.npz'
            if path.exists():
                found[(method, c_opt)] = (c, np.load(path))
    return found, cond, seed, coll


def fig_zero_shot(R: Results, out_dir: Path, dpi: int) -> List[Path]:
    plt = _plt()
    found, cond, seed, coll = _figure_cells(R, out_dir)
    if not found:
        return []
    any_arr = next(iter(found.values()))[1]
    names = [str(n) for n in any_arr['zs_names']]
    t = any_arr['t']
    fig_numbers = [2, 4, 5] + list(range(6, 6 + max(0, len(names) - 3)))
    paths = []
    for k, name in enumerate(names):
        fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
        truth = any_arr['zs_truth'][k]
        sel = any_arr['zs_sample_mat'] == name
        st, sy = any_arr['zs_sample_t'][sel], any_arr['zs_sample_y'][sel]
        for ch, (ax, label) in enumerate(zip(axes, ('δ [m]', 'v [m/s]'))):
            ax.plot(t, truth[:, ch], color='black', lw=2.0, label='ground truth')
            ax.scatter(st, sy[:, ch], s=4, color='orange', alpha=0.6, label='test samples (noisy)',
                       zorder=1)
            for (method, c_opt), (c, arr) in found.items():
                ax.plot(arr['t'], arr['zs_pred'][k][:, ch], color=COLORS[method], lw=1.2,
                        ls='--' if c_opt == 'dense' else '-', label=variant_name(method, c_opt))
            ax.set_ylabel(label)
            ax.grid(alpha=0.3)
        axes[0].legend(fontsize=7, ncol=3)
        axes[1].set_xlabel('t [s]')
        number = fig_numbers[k]
        axes[0].set_title(f'Zero-shot {name} (paper Fig. {number}); '
                          f'{cond.get("density")}, σ={cond.get("noise")}, {cond.get("scope")}, '
                          f'seed {seed}')
        fig.tight_layout()
        path = out_dir / f'fig{number}_zero_shot_{name}.png'
        fig.savefig(path, dpi=dpi)
        plt.close(fig)
        paths.append(path)
    return paths


def fig_ude(R: Results, out_dir: Path, dpi: int, n_materials: int = 5) -> List[Path]:
    plt = _plt()
    fcfg = R.cfg.get('figures') or {}
    seed = int(fcfg.get('seed', 0))
    coll = fcfg.get('collocation', 'paper')
    cands = sorted(out_dir.glob('cells/*_ude_*.npz'))
    if not cands:
        return []
    pick = [p for p in cands if f'_ude_{coll}_s{seed}' in p.name] or cands
    arr = np.load(pick[0])
    v, g, names, c_n = arr['ude_v'], arr['ude_g'], [str(n) for n in arr['ude_names']], arr['ude_c_n']
    mats = R.cfg.get('materials') or []
    order = [m['name'] for m in mats][:n_materials] or names[:n_materials]
    fig, ax = plt.subplots(figsize=(7, 5))
    cmap = plt.get_cmap('viridis')
    for j, name in enumerate(order):
        if name not in names:
            continue
        i = names.index(name)
        col = cmap(j / max(1, len(order) - 1))
        ax.plot(v, g[i], color=col, lw=2, label=f'{name}: learned g(v)')
        ax.plot(v, c_n[i] * v, color=col, lw=1, ls='--', label=f'{name}: c_n v (c_n={c_n[i]:g})')
    ax.set_xlabel('v [m/s]')
    ax.set_ylabel('damping force [N]')
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    ax.set_title(f'UDE g(v) vs c_n v (paper Fig. 3)\n{pick[0].stem}', fontsize=9)
    fig.tight_layout()
    path = out_dir / 'fig3_ude_g.png'
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return [path]


def make_figures(results: dict, out_dir) -> List[Path]:
    out_dir = Path(out_dir)
    R = Results(results)
    dpi = int((R.cfg.get('figures') or {}).get('dpi', 120))
    paths = []
    if R.conditions:
        paths.append(fig_ablation(R, out_dir / 'fig1_ablation.png', dpi))
    paths += fig_ude(R, out_dir, dpi)
    paths += fig_zero_shot(R, out_dir, dpi)
    return sorted(paths, key=lambda p: int(p.name[3:p.name.index('_')]))
