"""report.md of a study: tables laid out like the paper's Tables 1, 2, 3, 6, 7 and the verdict.

Everything here is computed from results.json records (study_runner); nothing is hard-coded but the
paper's published numbers, which come from the `paper` section of the study config (as far as the
issues state them; other paper cells read 'n/a (not in issue)'). Every number is mean ± std over
seeds (sample std, ddof = 1; n = number of seeds shown where it is not the full grid).
"""
from pathlib import Path
from typing import Sequence

from contact_estimator.study.format import (
    NA,
    band_text,
    cond_name,
    fmt,
    fmt_pct,
    md_table,
    paper_value,
    variant_name,
)
from contact_estimator.study.results import (
    Results,
    material_rows,
    physics_gain,
    ude_conditions,
    zero_shot_names,
)
from contact_estimator.study.verdicts import diagnostics, verdict_section

TABLE_TITLES = {
    'table1': 'Table 1 — Ablation grid: test-set accuracy, physics residual and violations',
    'table1b': 'Table 1b — Physics gain over data-only (relative test δ-MAE reduction)',
    'table2': 'Table 2 — Friction-cone penalty: Coulomb violations and accuracy cost',
    'table3': 'Table 3 — Zero-shot materials 3, 6, 9 against the regular (training) materials',
    'table6': 'Table 6 — Temporal extrapolation (train t ≤ split time, test t > split time)',
    'table7': 'Table 7 — UDE recovery of the normal damping c_n',
    'weights': 'Adaptive residual weights at convergence',
}


# ----------------------------------------------------------------------------- tables
def table1(R: Results) -> str:
    full_n = len(R.seeds)
    header = ['condition', 'model', 'MAE δ [m]', 'MAE v [m/s]', 'MAE F_n [N]', 'MAE F_t [N]',
              'RMS residual (R1,R2,R3)', 'violations', 'paper']
    rows = []
    for cond in R.conditions:
        for method, coll in R.variants():
            if not R.has(cond, method, coll):
                continue
            cells = [fmt(*R.ms(cond, method, coll, m), full_n=full_n)
                     for m in ('mae_delta', 'mae_v', 'mae_f_n', 'mae_f_t', 'rms_residual')]
            cells.append(fmt_pct(*R.ms(cond, method, coll, 'violation_rate', scale=100),
                                 full_n=full_n, digits=2))
            rows.append([cond_name(cond), variant_name(method, coll)] + cells + [NA])
    return md_table(header, rows)


def table1b(R: Results) -> str:
    variants = [v for v in R.variants() if v[0] != 'data']
    header = ['condition'] + [variant_name(*v) for v in variants] + ['paper']
    rows = []
    for cond in R.conditions:
        if not R.has(cond, 'data', 'none'):
            continue
        cells = []
        for v in variants:
            m, s, n = physics_gain(R, cond, v)
            cells.append(fmt_pct(100 * m, 100 * s, n))
        rows.append([cond_name(cond)] + cells + [NA])
    return md_table(header, rows)


def table2(R: Results) -> str:
    paper = band_text(paper_value(R.cfg, 'penalty_violation_reduction_pct')) + ' % reduction'
    full_n = len(R.seeds)
    header = ['condition', 'collocation', 'ground truth (floor)', 'PINN', 'PINN+penalty',
              'reduction', 'δ-MAE cost of the penalty', 'paper']
    rows = []
    for cond in R.conditions:
        for coll in ('paper', 'dense'):
            a, b = ('pinn', coll), ('pinn_penalty', coll)
            if not (R.has(cond, *a) and R.has(cond, *b)):
                continue
            floor = R.ms(cond, *a, 'violation_rate_truth', scale=100)
            red = R.paired(cond, a, b, 'violation_rate',
                           lambda x, y: 100 * (x - y) / x if x else float('nan'))
            cost = R.paired(cond, a, b, 'mae_delta', lambda x, y: 100 * (y - x) / x)
            rows.append([cond_name(cond), coll, fmt_pct(*floor, digits=2),
                         fmt_pct(*R.ms(cond, *a, 'violation_rate', scale=100), full_n=full_n,
                                 digits=2),
                         fmt_pct(*R.ms(cond, *b, 'violation_rate', scale=100), full_n=full_n,
                                 digits=2),
                         fmt_pct(*red, full_n=full_n),
                         fmt_pct(*cost, full_n=full_n), paper])
    return md_table(header, rows)


def table3(R: Results) -> str:
    zs = zero_shot_names(R)
    within = paper_value(R.cfg, 'zero_shot_within_pct')
    paper = f'within {within:g} % of regular' if within is not None else NA
    header = (['condition', 'model', 'regular: MAE δ [m]', 'regular: nMAE δ']
              + [f'{n}: MAE δ [m]' for n in zs]
              + ['zero-shot: nMAE δ', 'gap (nMAE zero-shot / regular − 1)', 'paper'])
    rows = []
    for cond in R.conditions:
        for method, coll in R.variants():
            if not R.has(cond, method, coll):
                continue
            row = [cond_name(cond), variant_name(method, coll),
                   fmt(*R.ms(cond, method, coll, 'mae_delta')),
                   fmt(*R.ms(cond, method, coll, 'nmae_delta'))]
            row += [fmt(*R.ms(cond, method, coll, 'zs_mae_delta', n)) for n in zs]
            row.append(fmt(*R.ms(cond, method, coll, 'zs_nmae_delta')))
            gap = R.ms(cond, method, coll, 'zs_gap_nmae_delta', scale=100)
            row += [fmt_pct(*gap), paper]
            rows.append(row)
    return md_table(header, rows)


def table6(R: Results) -> str:
    variants = R.variants()
    header = (['condition (extrap)'] + [f'{variant_name(*v)}: MAE δ [m]' for v in variants]
              + ['PINN [paper] gain vs data-only', 'same gain in interp', 'paper'])
    rows = []
    for cond in R.conditions:
        if cond[2] != 'extrap':
            continue
        row = [cond_name(cond)] + [fmt(*R.ms(cond, *v, 'mae_delta')) for v in variants]
        g = physics_gain(R, cond, ('pinn', 'paper'))
        gi = physics_gain(R, (cond[0], cond[1], 'interp'), ('pinn', 'paper'))
        row += [fmt_pct(100 * g[0], 100 * g[1], g[2]), fmt_pct(100 * gi[0], 100 * gi[1], gi[2]),
                NA + '; claim: no gain']
        rows.append(row)
    return md_table(header, rows)


def table7(R: Results) -> str:
    band = band_text(paper_value(R.cfg, 'ude_c_n_rel_err_pct'))
    out = []
    for cond, coll in ude_conditions(R):
        header = ['material', 'split', 'c_n true [N s/m]', 'ĉ_n [N s/m]', 'relative error',
                  'b (v²)', 'c (v³)', 'CV(g)', 'corr(g, c_n v)', 'paper']
        rows = []
        for name, c_n, split in material_rows(R):
            rows.append([name, split, fmt(c_n), fmt(*R.ms(cond, 'ude', coll, 'ude_c_n_hat', name)),
                         fmt_pct(*R.ms(cond, 'ude', coll, 'ude_rel_err', name, scale=100)),
                         fmt(*R.ms(cond, 'ude', coll, 'ude_b', name)),
                         fmt(*R.ms(cond, 'ude', coll, 'ude_c', name)),
                         fmt(*R.ms(cond, 'ude', coll, 'ude_cv_g', name)),
                         fmt(*R.ms(cond, 'ude', coll, 'ude_corr', name), digits=4),
                         f'rel. error {band} % (range over materials)'])
        out.append(f'**UDE, {cond_name(cond)}, collocation {coll}** '
                   f'(test MAE δ {fmt(*R.ms(cond, "ude", coll, "mae_delta"))} m)\n\n'
                   + md_table(header, rows))
    return '\n\n'.join(out) if out else '_no UDE cells in these results_'


def table_weights(R: Results) -> str:
    paper = paper_value(R.cfg, 'residual_weights') or {}
    header = ['condition', 'model', 'w_R1', 'w_R2', 'w_R3', 'paper (w_R1, w_R2, w_R3)']
    ptext = ', '.join(f'{paper[k]:g}' for k in ('r1', 'r2', 'r3') if k in paper) or NA
    rows = []
    for cond in R.conditions:
        for method, coll in R.variants(('pinn', 'pinn_penalty', 'ude')):
            vals = [R.ms(cond, method, coll, f'residual_weight_{r}') for r in ('r1', 'r2', 'r3')]
            if all(v[2] == 0 for v in vals):
                continue
            rows.append([cond_name(cond), variant_name(method, coll)]
                        + [fmt(*v) for v in vals] + [f'≈ {ptext}'])
    return md_table(header, rows) if rows else '_the models\' history logs no residual weights_'


# ----------------------------------------------------------------------------- the report
METRICS_NOTE = (
    '- Metrics: MAE against the noise-free ground truth on the test split (training materials; '
    'in extrapolation the window t > split time); RMS residual = unscaled RMS over R1, R2, R3 of '
    'the predictions at the test timestamps (central differences, Δt = {dt} s, true c_n); '
    'violations = share of test samples with |F_t| > μ|F_n| + 0.01 N; nMAE = MAE / std of the '
    'material\'s ground-truth δ (scale-free, to compare materials); the paper column gives the '
    'published value where the issues state it, else "{na}".')
TABLE2_NOTE = ('Violation rates on the test split; "ground truth (floor)" applies the same rule to '
               'the exact forces at those samples. Reduction and cost are computed per seed.')
TABLE3_NOTE = ('Regular = training materials on the test split; zero-shot = every sample of the '
               'held-out materials (in extrapolation: those in the test window). The gap uses the '
               'mean nMAE of each group.')
TABLE7_NOTE = ('ĉ_n = least-squares slope of the learned g(v) over v ∈ {v_range} m/s; b, c from '
               'the fit a v + b v² + c v³; CV(g) = coefficient of variation of g(v)/v; c_n is never '
               'an input nor a target. (The UDE of issue 4 is linear in v by construction, so b, '
               'c ≈ 0 and CV(g) ≈ 0 are expected; the slope is what is learned.)')


class CellCounts:
    """The cells of a results.json: done, and missing from its grid."""

    def __init__(self, results: dict):
        cells = results.get('cells') or {}
        self.ok = [c for c in cells.values() if c.get('status') == 'ok']
        self.grid = results.get('grid_cells') or []
        self.missing = [c for c in self.grid if (cells.get(c) or {}).get('status') != 'ok']

    def provenance(self) -> str:
        """'commit, code hash (n cells)' of the cells, sorted."""
        keys = {(x.get('git_commit'), x.get('code_hash')) for x in self.ok}
        counts = {k: sum(1 for x in self.ok if (x.get('git_commit'), x.get('code_hash')) == k)
                  for k in keys}
        return ', '.join(f'{c} ({n} cells)' for c, n in sorted(counts.items(),
                                                                key=lambda kv: str(kv[0])))


def run_log_text(runs) -> str:
    return ''.join(f'; run {i + 1}: {r["ok"]} cells in {r["wall_s"] / 60:.1f} min on {r["workers"]} '
                   f'worker(s) ({r["ok"] / max(r["wall_s"] / 60, 1e-9):.1f} cells/min)'
                   for i, r in enumerate(runs or []))


def title_lines(cfg: dict, counts: CellCounts) -> list:
    parts = ['# Contact-estimator study report', '']
    if cfg.get('label'):
        parts += [f'> **{cfg["label"]}**', '']
    if counts.missing:
        parts += [f'> **Incomplete run: {len(counts.ok)} of {len(counts.grid)} cells of its grid '
                  'are in these results** (the tables show what was measured; `(n=k)` marks fewer '
                  'seeds).', '']
    return parts


def summary_lines(results: dict, R: Results, counts: CellCounts) -> list:
    cfg, grid = R.cfg, R.cfg.get('grid') or {}
    missing = counts.missing
    wall = sum(c.get('wall_s', 0) for c in counts.ok)
    vers = results.get('versions') or {}
    return [
        f'- Study config hash `{results.get("config_hash")}`'
        + (' — **quick preset (smoke run, not for conclusions)**' if cfg.get('quick') else ''),
        f'- Grid: densities {grid.get("densities")}, noise σ {grid.get("noise")}, scopes '
        f'{grid.get("scopes")}, methods {grid.get("methods")}, collocation '
        f'{grid.get("collocation")}, seeds {grid.get("seeds")}; UDE conditions '
        f'{(cfg.get("ude") or {}).get("conditions")}',
        '- Single-seed numbers are shown without ± (no spread to report).' if len(R.seeds) < 2 else
        '- Spread: ± is the sample std over the seeds of a cell.',
        f'- Seeds in these results: {R.seeds} (every number is mean ± std over seeds, sample std; '
        '`(n=k)` marks a cell with fewer seeds)',
        f'- Cells: {len(counts.ok)} done, {len(missing)} of this grid missing or failed'
        + (f' ({", ".join(missing[:10])}{"…" if len(missing) > 10 else ""})' if missing else '')
        + f'; summed cell wall time {wall / 60:.1f} min' + run_log_text(results.get('runs')),
        '- Cells trained at (git commit, models-code hash): ' + counts.provenance(),
        f'- Training preset: {(cfg.get("training") or {}).get("preset")}; versions: '
        + ', '.join(f'{k} {v}' for k, v in vers.items()),
        METRICS_NOTE.format(dt=(cfg.get('evaluation') or {}).get('residual_dt', 0.01), na=NA),
        '',
    ]


def verdict_lines(R: Results) -> list:
    return ['## Verdict', '', verdict_section(R), '', '### Fit diagnostics', '', diagnostics(R), '']


def table_lines(R: Results) -> list:
    """Every table, each under its title (and note)."""
    v_range = (R.cfg.get('ude') or {}).get('v_range', [-0.3, 0.3])
    sections = [('table1', None, table1), ('table1b', None, table1b),
                ('table2', TABLE2_NOTE, table2), ('table3', TABLE3_NOTE, table3),
                ('table6', None, table6), ('table7', TABLE7_NOTE.format(v_range=v_range), table7),
                ('weights', None, table_weights)]
    parts = []
    for key, note, table in sections:
        parts += [f'## {TABLE_TITLES[key]}', '']
        if note:
            parts += [note, '']
        parts += [table(R), '']
    return parts


def figure_lines(figures: Sequence) -> list:
    if not figures:
        return []
    parts = ['## Figures', '']
    for fig in figures:
        fig = Path(fig)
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
    counts = CellCounts(results)
    parts = (title_lines(R.cfg, counts) + summary_lines(results, R, counts) + verdict_lines(R)
             + table_lines(R) + figure_lines(figures) + failure_lines(results))
    return '\n'.join(parts)


def write_report(results: dict, out_dir, figures: Sequence = ()) -> Path:
    out_dir = Path(out_dir)
    path = out_dir / 'report.md'
    path.write_text(build_report(results, figures))
    return path
