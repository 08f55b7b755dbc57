"""The generalisation tables of the report: zero-shot materials (paper Table 2), material transfer
against temporal extrapolation (paper Table 3), UDE recovery of c_n (paper Table 6) and the
adaptive residual weights, each cell beside the paper's value."""
import math
from typing import Dict, List, Optional

import numpy as np

from contact_estimator.study.format import (
    CLASSICAL,
    DASH,
    band_text,
    cond_name,
    fmt,
    fmt_paper,
    fmt_pct,
    md_table,
    variant_name,
)
from contact_estimator.study.metrics import mean_std
from contact_estimator.study.paper import Paper, regime_key
from contact_estimator.study.results import Results, material_rows, ude_conditions, zero_shot_names


# ----------------------------------------------------------------------------- Table 2
def table2(R: Results, P: Paper) -> str:
    cell = P.table2_cell()
    cond = (cell.get('density'), float(cell.get('noise', 0)), cell.get('scope'))
    header = ['material', 'model', 'MAE δ [m]', 'paper', 'MAE v [m/s]', 'paper', 'MAE F_n [N]',
              'paper']
    groups = [(n, 'zs_', n) for n in zero_shot_names(R)]
    groups += [('zero_shot_avg', 'zs_', None), ('regular_avg', '', None)]
    rows = []
    for key, prefix, material in groups:
        for var in R.variants():
            if not R.has(cond, *var):
                continue
            mapped = var == (cell.get('method'), 'paper')
            pv = P.table2(key) if mapped else None
            row = [key.replace('_avg', ' avg.').replace('_', '-') if material is None else key,
                   variant_name(*var)]
            for metric in ('mae_delta', 'mae_v', 'mae_f_n'):
                row += [fmt(*R.ms(cond, *var, prefix + metric, material)),
                        fmt_paper(None if pv is None else pv.get(metric))]
            rows.append(row)
    title = (f'Condition {cond_name(cond)}; the paper\'s values stand beside '
             f'{variant_name(cell.get("method"), "paper")} (the paper does not say which model and '
             'condition its Table 2 is; see the method section).')
    return title + '\n\n' + md_table(header, rows)


# ----------------------------------------------------------------------------- Table 3
def per_seed_mean(R: Results, conds, var, metric) -> Dict[int, float]:
    """{seed: mean of `metric` over `conds`} for the seeds present in every condition."""
    vals = [R.values(c, *var, metric) for c in conds]
    seeds = set.intersection(*[set(v) for v in vals]) if vals else set()
    return {s: float(np.mean([v[s] for v in vals])) for s in sorted(seeds)}


def change_vs(base: Dict[int, float], cand: Dict[int, float]):
    """mean ± std over seeds of 100 (cand / base - 1) [%] (negative: lower error)."""
    return mean_std([100 * (cand[s] / base[s] - 1) for s in sorted(set(base) & set(cand))
                     if base[s]])


def _t3_cells(R: Results, zs_conds, ex_conds, var) -> Optional[list]:
    zs = per_seed_mean(R, zs_conds, var, 'zs_mae_delta')
    ex = per_seed_mean(R, ex_conds, var, 'mae_delta')
    if not zs and not ex:
        return None
    zs0 = per_seed_mean(R, zs_conds, ('data', 'none'), 'zs_mae_delta')
    ex0 = per_seed_mean(R, ex_conds, ('data', 'none'), 'mae_delta')
    first = var[0] == 'data'
    return [fmt(*mean_std(zs.values())), fmt_pct(*change_vs(zs0, zs)) if not first else DASH,
            fmt(*mean_std(ex.values())), fmt_pct(*change_vs(ex0, ex)) if not first else DASH]


def _paper_t3(P: Paper, regime: str, var) -> list:
    row = P.table3(regime, var[0]) if var[1] in ('none', 'paper') else None
    row = row or {}
    return [fmt_paper(row.get('zs_mae_delta')), fmt_paper(row.get('zs_change_pct'), pct=True),
            fmt_paper(row.get('extrap_mae_delta')), fmt_paper(row.get('extrap_change_pct'), pct=True)]


def table3(R: Results, P: Paper) -> str:
    header = ['regime', 'model', 'zero-shot MAE δ [m]', 'paper', 'vs data-only', 'paper',
              'zero-shot gap (nMAE zs / regular − 1)', 'temporal extrap. MAE δ [m]', 'paper',
              'vs data-only', 'paper']
    regimes = []
    for c in R.conditions:
        if (c[0], c[1]) not in regimes:
            regimes.append((c[0], c[1]))
    rows = []
    for density, noise in regimes:
        zs_c, ex_c = [(density, noise, 'interp')], [(density, noise, 'extrap')]
        zs_c = [c for c in zs_c if c in R.conditions]
        ex_c = [c for c in ex_c if c in R.conditions]
        for var in R.variants() + R.variants(CLASSICAL):    # learned, then classical rows
            cells = _t3_cells(R, zs_c, ex_c, var)
            if cells is None:
                continue
            p = _paper_t3(P, regime_key(density, noise), var)
            gap = (fmt_pct(*R.ms(zs_c[0], *var, 'zs_gap_nmae_delta', scale=100)) if zs_c
                   else DASH)
            rows.append([f'{density}, σ={noise:g}', variant_name(*var), cells[0], p[0], cells[1],
                         p[1], gap, cells[2], p[2], cells[3], p[3]])
    extrap = [c for c in R.conditions if c[2] == 'extrap']
    for var in (R.variants() + R.variants(CLASSICAL)) if extrap else []:
        cells = _t3_cells(R, extrap, extrap, var)
        if cells is not None:
            p = _paper_t3(P, 'extrap_avg', var)
            rows.append(['extrap. avg. (all extrap conditions)', variant_name(*var), cells[0],
                         p[0], cells[1], p[1], DASH, cells[2], p[2], cells[3], p[3]])
    return md_table(header, rows)


# ----------------------------------------------------------------------------- Table 6
def quality(R: Results, cond, coll, names: List[str]):
    """Recovery quality over `names` per seed: CV of ĉ_n over the materials (sample std / mean) and
    the correlation of g(v) with c_n v pooled over them — for g = ĉ_n v on a v grid symmetric
    about 0 that is the cosine of the vectors ĉ_n and c_n (exact; the UDE's g is linear in v)."""
    true = {n: c for n, c, _s in material_rows(R)}
    per = {n: R.values(cond, 'ude', coll, 'ude_c_n_hat', n) for n in names}
    seeds = set.intersection(*[set(v) for v in per.values()]) if per else set()
    cvs, cors = [], []
    for s in sorted(seeds):
        hat = np.array([per[n][s] for n in names])
        c = np.array([float(true[n]) for n in names])
        cvs.append(float(np.std(hat, ddof=1) / np.mean(hat)))
        cors.append(float(hat @ c / math.sqrt((hat @ hat) * (c @ c))))
    return mean_std(cvs), mean_std(cors)


def table6(R: Results, P: Paper) -> str:
    band = band_text(P.text('ude_c_n_rel_err_pct'))
    q = P.quality()
    out = []
    for cond, coll in ude_conditions(R):
        header = ['material', 'split', 'c_n true [N s/m]', 'ĉ_n [N s/m]', 'paper',
                  'relative error', 'paper', 'b (v²)', 'c (v³)', 'corr(g, c_n v)']
        rows = []
        for name, c_n, split in material_rows(R):
            pv = P.table6(name) or {}
            rows.append([name, split, fmt(c_n), fmt(*R.ms(cond, 'ude', coll, 'ude_c_n_hat', name)),
                         fmt_paper(pv.get('c_n_hat')),
                         fmt_pct(*R.ms(cond, 'ude', coll, 'ude_rel_err', name, scale=100)),
                         fmt_paper(pv.get('rel_err_pct'), pct=True),
                         fmt(*R.ms(cond, 'ude', coll, 'ude_b', name)),
                         fmt(*R.ms(cond, 'ude', coll, 'ude_c', name)),
                         fmt(*R.ms(cond, 'ude', coll, 'ude_corr', name), digits=4)])
        names = [n for n in q.get('materials') or [] if n in {r[0] for r in material_rows(R)}]
        cv, cor = quality(R, cond, coll, names) if names else ((float('nan'),) * 3,) * 2
        out.append(f'**UDE, {cond_name(cond)}, collocation {coll}** '
                   f'(test MAE δ {fmt(*R.ms(cond, "ude", coll, "mae_delta"))} m)\n\n'
                   + md_table(header, rows) + '\n\n'
                   f'Recovery quality over {", ".join(names)}: CV of ĉ_n over these materials '
                   f'{fmt(*cv)} (paper {fmt_paper(q.get("cv_c_n_hat"))}); corr(g, c_n v) pooled '
                   f'over them {fmt(*cor, digits=4)} (paper {fmt_paper(q.get("corr_g"))}). '
                   f'Paper: relative error {band} % over materials 1–5.')
    return '\n\n'.join(out) if out else '_no UDE cells in these results_'


# ----------------------------------------------------------------------------- weights
def table_weights(R: Results, P: Paper) -> str:
    paper = P.text('residual_weights') or {}
    header = ['condition', 'model', 'w_R1', 'w_R2', 'w_R3', 'paper (w_R1, w_R2, w_R3)']
    ptext = ', '.join(f'{paper[k]:g}' for k in ('r1', 'r2', 'r3') if k in paper)
    rows = []
    for cond in R.conditions:
        for method, coll in R.variants(('pinn', 'pinn_penalty', 'pinn_hard', 'ude')):
            vals = [R.ms(cond, method, coll, f'residual_weight_{r}') for r in ('r1', 'r2', 'r3')]
            if all(v[2] == 0 for v in vals):
                continue
            rows.append([cond_name(cond), variant_name(method, coll)]
                        + [fmt(*v) for v in vals] + [f'≈ {ptext}' if ptext else DASH])
    return md_table(header, rows) if rows else '_the models\' history logs no residual weights_'
