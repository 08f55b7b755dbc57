"""PNG figures of a study (matplotlib, Agg backend), from results.json and the cells/*.npz arrays;
every figure shows all seeds (median and spread), not one.

- fig1_ablation.png          paper Fig. 1: test MAE of δ, v, F_n, F_t, the RMS residual and the
                             violation rate per condition and model (bar: median over seeds;
                             whisker: min–max; dots: each seed; ×: the paper's value)
- fig2_zero_shot_<m3>.png    paper Figs. 2, 4, 5: zero-shot trajectories of the held-out materials
  fig4_zero_shot_<m6>.png    (δ, v, F_n, F_t and the F_n error over time: ground truth, the noisy
  fig5_zero_shot_<m9>.png    samples, each model's median over seeds with its min–max band)
- fig3_ude_g.png             paper Fig. 3: learned g(v) against c_n v for all 10 materials
"""
from pathlib import Path
from typing import List

import numpy as np

from contact_estimator.study.figures_curves import COLORS, fig_ude, fig_zero_shot, plt_agg, seed_stats
from contact_estimator.study.format import cond_name, variant_name
from contact_estimator.study.paper import Paper
from contact_estimator.study.results import Results

PANELS = (('mae_delta', 'MAE δ [m]', 1.0, True), ('mae_v', 'MAE v [m/s]', 1.0, True),
          ('mae_f_n', 'MAE F_n [N]', 1.0, True), ('mae_f_t', 'MAE F_t [N]', 1.0, True),
          ('rms_residual', 'RMS residual', 1.0, True),
          ('violation_rate', 'violations [%]', 100.0, False))
PAPER_METRIC = {'violation_rate': 'violation_pct'}


def _bars(ax, R: Results, P: Paper, conds, variants, metric, scale):
    """One panel: median bar, min–max whisker, a dot per seed, × for the paper's value."""
    width = 0.8 / max(1, len(variants))
    x = np.arange(len(conds))
    labelled = set()
    for j, var in enumerate(variants):
        xs = x + (j - (len(variants) - 1) / 2) * width
        for xi, cond in zip(xs, conds):
            vals = [v * scale for v in R.values(cond, *var, metric).values()]
            med, lo, hi = seed_stats(vals)
            if not np.isfinite(med):
                continue
            ax.bar(xi, med, width, color=COLORS.get(var[0], 'k'), edgecolor='black',
                   linewidth=0.4, alpha=0.55 if var[1] == 'dense' else 0.9,
                   hatch='//' if var[1] == 'dense' else None,
                   label=None if var in labelled else variant_name(*var))
            labelled.add(var)
            ax.plot([xi, xi], [lo, hi], color='black', lw=0.8)
            ax.scatter(np.full(len(vals), xi), vals, s=5, color='black', zorder=3)
            pv = P.ablation(cond, var[0], var[1], PAPER_METRIC.get(metric, metric))
            if pv is not None:
                ax.scatter([xi], [pv], marker='x', s=28, color='black', zorder=4,
                           label=None if 'paper' in labelled else 'paper')
                labelled.add('paper')
    return x


def fig_ablation(R: Results, path: Path, dpi: int) -> Path:
    plt = plt_agg()
    P = Paper(R.cfg)
    variants = R.variants()
    conds = [c for c in R.conditions if any(R.has(c, *v) for v in variants)]
    fig, axes = plt.subplots(3, 2, figsize=(max(9, 1.5 * len(conds) + 4), 10), sharex=True)
    for ax, (metric, label, scale, log) in zip(axes.ravel(), PANELS):
        x = _bars(ax, R, P, conds, variants, metric, scale)
        ax.set_ylabel(label)
        if log:
            ax.set_yscale('log')
        ax.grid(axis='y', alpha=0.3)
        ax.set_xticks(x)
        ax.set_xticklabels([cond_name(c).replace(', ', '\n') for c in conds], fontsize=7)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    seen = {}
    for h, lab in zip(handles, labels):
        seen.setdefault(lab, h)
    fig.legend(list(seen.values()), list(seen.keys()), loc='upper center',
               ncol=min(8, len(seen)), fontsize=8, frameon=False)
    fig.suptitle(f'Fig. 1 — ablation: bar = median over seeds {R.seeds}, whisker = min–max, '
                 'dot = one seed, × = the paper', fontsize=10, y=0.955)
    fig.tight_layout(rect=(0, 0, 1, 0.93))
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path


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
