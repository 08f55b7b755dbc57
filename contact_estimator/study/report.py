"""report.md of a study: a one-page summary (Fig. 1, the verdicts, the classical comparison), the
method (with the paper's ambiguities that change a number), the verdicts in detail, the tables
laid out like the paper's Tables 1, 2, 3, 6, 7 with the paper's value beside each of ours, the
figures and the run.

Everything is computed from results.json (study.runner); the paper's numbers come from the
`paper` section of the study config (study.paper). Every number of ours is mean ± std over seeds
(sample std, ddof = 1; n = number of seeds shown where it is not the full grid).
"""
from pathlib import Path
from typing import Optional, Sequence

from contact_estimator.study.format import md_table
from contact_estimator.study.method import method_lines
from contact_estimator.study.paper import Paper
from contact_estimator.study.results import Results
from contact_estimator.study.run_log import CellCounts, run_lines
from contact_estimator.study.tables import per_seed_table, table1, table1b, table1c, truth_outside_cone
from contact_estimator.study.tables_classical import (
    CLASSICAL_NOTE,
    classical_summary,
    classical_text,
    versus_table,
)
from contact_estimator.study.tables_transfer import table2, table3, table6, table_weights
from contact_estimator.study.verdicts import diagnostics, verdict_section, verdict_summary

TABLE_TITLES = {
    'table1': 'Table 1 — Ablation grid: test-set accuracy, physics residual and violations '
              '(paper Tables 1 and 7)',
    'table1b': 'Table 1b — Physics gain over data-only (relative test δ-MAE reduction)',
    'table1c': 'Table 1c — Friction cone: soft penalty and hard cone against the PINN',
    'table2': 'Table 2 — Zero-shot materials 3, 6, 9 against the regular materials (paper Table 2)',
    'table3': 'Table 3 — Material transfer against temporal extrapolation (paper Table 3)',
    'table6': 'Table 6 — UDE recovery of the normal damping c_n (paper Table 6)',
    'weights': 'Adaptive residual weights at convergence',
}
FIG1 = 'fig1_ablation.png'
TABLE1C_NOTE = ('Violation rates on the test split; "ground truth (floor)" applies the same rule '
                'to the exact forces at those samples. Reduction and costs are computed per seed '
                '(cost: relative δ-MAE increase over the PINN of the same collocation).')
TABLE3_NOTE = ('Zero-shot = every sample of the held-out materials 3, 6, 9, from the regime\'s '
               'interpolation models; temporal extrapolation = the test window t > split time of '
               'its extrapolation models (train t ≤ split time). "vs data-only" is per seed, '
               'relative to data-only of the same regime (negative: lower error). The gap uses '
               'the mean nMAE of each group. The last rows average over every extrapolation '
               'condition, as the paper\'s "Extrap. avg.".')
TABLE6_NOTE = ('ĉ_n = least-squares slope of the learned g(v) over v ∈ {v_range} m/s; b, c from '
               'the fit a v + b v² + c v³; c_n is never an input nor a target. (The UDE is linear in '
               'v by construction, so b, c ≈ 0 are expected; the slope is what is learned.)')


def table_lines(R: Results, P: Paper) -> list:
    """Every table, each under its title (and note)."""
    v_range = (R.cfg.get('ude') or {}).get('v_range', [-0.3, 0.3])
    sections = [('table1', None, table1), ('table1b', None, table1b),
                ('table1c', TABLE1C_NOTE, table1c), ('table2', None, table2),
                ('table3', TABLE3_NOTE, table3),
                ('table6', TABLE6_NOTE.format(v_range=v_range), table6),
                ('weights', None, table_weights)]
    parts = []
    for key, note, table in sections:
        parts += [f'## {TABLE_TITLES[key]}', '']
        if note:
            parts += [note, '']
        parts += [table(R, P), '']
        if key == 'table1c':
            parts += [truth_outside_cone(R), '']
    return parts


def title_lines(cfg: dict, counts: CellCounts) -> list:
    parts = ['# Contact-estimator study report', '']
    if cfg.get('label'):
        parts += [f'> **{cfg["label"]}**', '']
    if counts.missing:
        parts += [f'> **Incomplete run: {len(counts.ok)} of {len(counts.grid)} cells of its grid '
                  'are in these results** (the tables show what was measured; `(n=k)` marks fewer '
                  'seeds).', '']
    return parts


def schedule_text(training: Optional[dict]) -> str:
    """The default training schedule in words, with where it departs from the paper's Table 5."""
    sched = (training or {}).get('schedule') or {}
    lr1 = (sched.get('stage1') or {}).get('lr')
    iters = (sched.get('stage3') or {}).get('max_iter')
    if lr1 is None or iters is None:
        return "the default of config/training.yaml"
    if float(lr1) == 1e-4 and int(iters) == 300:
        return "the paper's (Table 5)"
    return (f"the default of config/training.yaml (Table 5 sizes and epochs; stage-1 lr {lr1:g} and "
            f"{iters} L-BFGS iterations, the paper: 1e-4 and 300)")


def summary_lines(R: Results, counts: CellCounts, figures: Sequence) -> list:
    """The first page: what was run, Fig. 1, the verdicts, the classical comparison."""
    grid = R.cfg.get('grid') or {}
    preset = (R.cfg.get('training') or {}).get('preset') or schedule_text(R.cfg.get('training_resolved'))
    learned = [c for c in counts.ok if (c.get('cell') or {}).get('kind') != 'classical']
    classical = len(counts.ok) - len(learned)
    parts = ['## Summary', '',
             f'{len(learned)} trained models'
             + (f' and {classical} classical estimator cells' if classical else '')
             + f': {len(R.conditions)} conditions (density × noise × '
             f'scope), methods {grid.get("methods")}, collocation {grid.get("collocation")}, seeds '
             f'{R.seeds}, training schedule: {preset}'
             + (' — **quick preset (smoke run, not for conclusions)**' if R.cfg.get('quick') else '')
             + '. Every number of ours is mean ± std over seeds; "paper" columns hold the '
             'paper\'s published value ("—": the paper gives none; "*": derived from its table '
             'values the paper\'s way).', '']
    if any(Path(f).name == FIG1 for f in figures):
        parts += [f'![Fig. 1: ablation, median and spread over seeds]({FIG1})', '']
    parts += ['### Verdicts', '', verdict_summary(R), '',
              'Details, measured numbers and rules: [Verdicts in detail](#verdicts-in-detail).', '']
    classical = classical_summary(R)
    if classical:
        parts += ['### Classical estimators on the same test samples', '', classical_text(R), '',
                  classical, '', versus_table(R), '', CLASSICAL_NOTE, '']
    return parts


def verdict_lines(R: Results) -> list:
    return ['## Verdicts in detail', '', verdict_section(R), '', '### Fit diagnostics', '',
            diagnostics(R), '', '### Every seed in the sparse conditions', '',
            'Test MAE δ and, in brackets, nMAE δ (1 ≈ predicting each material\'s mean δ).', '',
            per_seed_table(R), '']


def figure_lines(figures: Sequence) -> list:
    rest = [Path(f) for f in figures if Path(f).name != FIG1]
    if not rest:
        return []
    parts = ['## Figures', '']
    for fig in rest:
        parts += [f'![{fig.stem}]({fig.name})', '']
    return parts


def failure_lines(results: dict) -> list:
    failures = results.get('failures') or {}
    if not failures:
        return []
    return ['## Failed cells', '', md_table(['cell', 'error'],
                                            [[k, v] for k, v in sorted(failures.items())]), '']


def build_report(results: dict, figures: Sequence = ()) -> str:
    R = Results(results)
    P = Paper(R.cfg)
    counts = CellCounts(results)
    parts = (title_lines(R.cfg, counts) + summary_lines(R, counts, figures)
             + method_lines(results, R, P) + verdict_lines(R) + table_lines(R, P)
             + figure_lines(figures) + run_lines(results, R, counts) + failure_lines(results))
    return '\n'.join(parts)


def write_report(results: dict, out_dir, figures: Sequence = ()) -> Path:
    out_dir = Path(out_dir)
    path = out_dir / 'report.md'
    path.write_text(build_report(results, figures))
    return path
