"""report.md of a study: tables laid out like the paper's Tables 1, 2, 3, 6, 7 and the verdict.

Everything here is computed from results.json records (study_runner); nothing is hard-coded but the
paper's published numbers, which come from the `paper` section of the study config (as far as the
issues state them; other paper cells read 'n/a (not in issue)'). Every number is mean ± std over
seeds (sample std, ddof = 1; n = number of seeds shown where it is not the full grid).
"""
import math
from collections import defaultdict
from pathlib import Path
from typing import Dict, List, Sequence

import numpy as np

from .metrics import mean_std

NA = 'n/a (not in issue)'
DASH = '—'
TABLE_TITLES = {
    'table1': 'Table 1 — Ablation grid: test-set accuracy, physics residual and violations',
    'table1b': 'Table 1b — Physics gain over data-only (relative test δ-MAE reduction)',
    'table2': 'Table 2 — Friction-cone penalty: Coulomb violations and accuracy cost',
    'table3': 'Table 3 — Zero-shot materials 3, 6, 9 against the regular (training) materials',
    'table6': 'Table 6 — Temporal extrapolation (train t ≤ split time, test t > split time)',
    'table7': 'Table 7 — UDE recovery of the normal damping c_n',
    'weights': 'Adaptive residual weights at convergence',
}


# ----------------------------------------------------------------------------- aggregation
class Results:
    """Index of results.json records by (condition, method, collocation, metric, material)."""

    def __init__(self, results: dict):
        self.raw = results
        self.cfg = results.get('config') or {}
        chash = results.get('config_hash')
        self.index = defaultdict(dict)
        for r in results.get('records', []):
            if chash is not None and r.get('config_hash') != chash:
                continue
            key = (r['density'], float(r['noise']), r['scope'], r['method'], r['collocation'],
                   r['metric'], r.get('material'))
            self.index[key][int(r['seed'])] = (float('nan') if r['value'] is None
                                                else float(r['value']))
        self.conditions = sorted({(k[0], k[1], k[2]) for k in self.index},
                                 key=lambda c: (_order(c[2], ('interp', 'extrap')),
                                                _order(c[0], ('dense', 'sparse')), c[1]))
        self.seeds = sorted({s for v in self.index.values() for s in v})

    def values(self, cond, method, coll, metric, material=None) -> Dict[int, float]:
        return self.index.get((cond[0], float(cond[1]), cond[2], method, coll, metric, material), {})

    def ms(self, cond, method, coll, metric, material=None, scale=1.0):
        vals = self.values(cond, method, coll, metric, material)
        m, s, n = mean_std([v * scale for v in vals.values()])
        return m, s, n

    def has(self, cond, method, coll) -> bool:
        return bool(self.values(cond, method, coll, 'mae_delta'))

    def variants(self, methods=('data', 'pinn', 'pinn_penalty')):
        """(method, collocation) pairs present in the records, in table order."""
        present = {(k[3], k[4]) for k in self.index}
        out = []
        for m in methods:
            for c in ('none', 'paper', 'dense'):
                if (m, c) in present:
                    out.append((m, c))
        return out

    def paired(self, cond, a, b, metric, fn, material=None):
        """mean ± std over seeds of fn(value_a, value_b) for seeds present in both variants."""
        va, vb = self.values(cond, *a, metric, material), self.values(cond, *b, metric, material)
        vals = [fn(va[s], vb[s]) for s in sorted(set(va) & set(vb))]
        return mean_std(vals)


def _order(value, order):
    return order.index(value) if value in order else len(order)


# ----------------------------------------------------------------------------- formatting
def fmt(m, s=None, n=None, digits=3, full_n=None) -> str:
    if m is None or not math.isfinite(m):
        return DASH
    text = f'{m:.{digits}g}'
    if s is not None and math.isfinite(s) and (n is None or n > 1):
        text += f' ± {s:.2g}'
    if n is not None and full_n is not None and n < full_n:
        text += f' (n={n})'
    return text


def fmt_pct(m, s=None, n=None, full_n=None, digits=1) -> str:
    if m is None or not math.isfinite(m):
        return DASH
    text = f'{m:.{digits}f}'
    if s is not None and math.isfinite(s) and (n is None or n > 1):
        text += f' ± {s:.{digits}f}'
    text += ' %'
    if n is not None and full_n is not None and n < full_n:
        text += f' (n={n})'
    return text


def variant_name(method, coll) -> str:
    names = {'data': 'data-only', 'pinn': 'PINN', 'pinn_penalty': 'PINN+penalty', 'ude': 'UDE'}
    return names.get(method, method) + ('' if coll == 'none' else f' [{coll}]')


def cond_name(cond) -> str:
    return f'{cond[0]}, σ={cond[1]:g}, {cond[2]}'


def md_table(header: Sequence[str], rows: List[Sequence[str]]) -> str:
    if not rows:
        return '_no cells of this kind in these results_'
    lines = ['| ' + ' | '.join(header) + ' |', '|' + '|'.join('---' for _ in header) + '|']
    lines += ['| ' + ' | '.join(str(c) for c in row) + ' |' for row in rows]
    return '\n'.join(lines)


def _paper(cfg, key, default=None):
    return (cfg.get('paper') or {}).get(key, default)


def _band(values) -> str:
    if isinstance(values, (list, tuple)) and len(values) == 2:
        return f'{values[0]:g}–{values[1]:g}'
    return NA if values is None else f'{values}'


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


def physics_gain(R: Results, cond, variant, metric='mae_delta'):
    """Relative δ-MAE reduction of `variant` against data-only (per seed, mean ± std)."""
    return R.paired(cond, ('data', 'none'), variant, metric,
                    lambda a, b: (a - b) / a if a else float('nan'))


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
    paper = _band(_paper(R.cfg, 'penalty_violation_reduction_pct')) + ' % reduction'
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


def zero_shot_names(R: Results) -> List[str]:
    mats = R.cfg.get('materials') or []
    names = [m['name'] for m in mats if m.get('split') == 'zero_shot']
    if names:
        return names
    return sorted({k[6] for k in R.index if k[5] == 'zs_mae_delta' and k[6]})


def table3(R: Results) -> str:
    zs = zero_shot_names(R)
    within = _paper(R.cfg, 'zero_shot_within_pct')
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


def ude_conditions(R: Results):
    return [(c, coll) for c in R.conditions for coll in ('paper', 'dense')
            if R.values(c, 'ude', coll, 'mae_delta')]


def material_rows(R: Results):
    mats = R.cfg.get('materials') or []
    return [(m['name'], m.get('c_n'), m.get('split')) for m in mats]


def table7(R: Results) -> str:
    band = _band(_paper(R.cfg, 'ude_c_n_rel_err_pct'))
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
    paper = _paper(R.cfg, 'residual_weights') or {}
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


# ----------------------------------------------------------------------------- verdict
def _mean(xs):
    xs = [x for x in xs if x is not None and math.isfinite(x)]
    return float(np.mean(xs)) if xs else float('nan')


def _ratio_gain(R, cond, base, cand, metric='mae_delta'):
    a, b = R.ms(cond, *base, metric)[0], R.ms(cond, *cand, metric)[0]
    return (a - b) / a if a and math.isfinite(a) and math.isfinite(b) else float('nan')


def _grade_at_most(value, reproduced: float, partly: float) -> str:
    """Status of a claim whose measure must be small: reproduced if value <= `reproduced`, partly
    if <= `partly`, refuted above; 'not measured' for NaN."""
    if not math.isfinite(value):
        return 'not measured'
    if value <= reproduced:
        return 'reproduced'
    return 'partly' if value <= partly else 'refuted'


def _median_gain(R, cond, base, cand, metric='mae_delta'):
    """Gain of the seed medians: robust to one seed whose model did not fit."""
    a = [x for x in R.values(cond, *base, metric).values() if math.isfinite(x)]
    b = [x for x in R.values(cond, *cand, metric).values() if math.isfinite(x)]
    if not a or not b:
        return float('nan')
    ma, mb = float(np.median(a)), float(np.median(b))
    return (ma - mb) / ma if ma else float('nan')


def verdicts(R: Results) -> List[dict]:
    v = R.cfg.get('verdict') or {}
    out = []
    interp = [c for c in R.conditions if c[2] == 'interp'] or list(R.conditions)
    pinn, pen, data = ('pinn', 'paper'), ('pinn_penalty', 'paper'), ('data', 'none')

    # 1. physics helps most when sparse
    gains = {d: _mean([_ratio_gain(R, c, data, pinn) for c in interp if c[0] == d])
             for d in ('dense', 'sparse')}
    gs, gd = gains['sparse'], gains['dense']
    thr = float(v.get('sparse_gain_min', 0.0))
    if not (math.isfinite(gs) and math.isfinite(gd)):
        status = 'not measured'
    elif gs > gd and gs > thr:
        status = 'reproduced'
    elif gs > gd or gs > thr:
        status = 'partly'
    else:
        status = 'refuted'
    def density_gains(variant):
        return {d: _mean([_ratio_gain(R, c, data, variant) for c in interp if c[0] == d])
                for d in ('dense', 'sparse')}

    def by_density(variant):
        g = density_gains(variant)
        return f'sparse {fmt_pct(100 * g["sparse"])}, dense {fmt_pct(100 * g["dense"])}'
    others = [var for var in R.variants() if var[0] != 'data' and var != pinn]
    extra = '; '.join(f'{variant_name(*var)}: {by_density(var)}' for var in others)
    if status == 'refuted':
        for var in others:
            g = density_gains(var)
            if g['sparse'] > g['dense'] and g['sparse'] > thr:
                status = 'partly'
                extra += (f' — holds for {variant_name(*var)}, not for PINN with the paper\'s '
                          'collocation')
                break
    med = {d: _mean([_median_gain(R, c, data, pinn) for c in interp if c[0] == d])
           for d in ('dense', 'sparse')}
    out.append({'claim': 'sparse', 'status': status,
                'measured': f'PINN [paper] δ-MAE gain over data-only (interp conditions): sparse '
                            f'{fmt_pct(100 * gs)}, dense {fmt_pct(100 * gd)}'
                            + (f' (gain of the seed medians: sparse {fmt_pct(100 * med["sparse"])}, '
                               f'dense {fmt_pct(100 * med["dense"])})' if len(R.seeds) > 2 else '')
                            + (f'; other models: {extra}' if extra else ''),
                'rule': f'judged on PINN with the paper\'s collocation: reproduced if gain(sparse) '
                        f'> gain(dense) and gain(sparse) > {thr:g}; partly if only one holds, or '
                        'if it holds only for another physics model'})

    # 2. penalty cuts violations 58-68 % at a small accuracy cost
    reds, costs, pinn_v, floor_v = [], [], [], []
    for c in R.conditions:
        vp, vq = R.ms(c, *pinn, 'violation_rate')[0], R.ms(c, *pen, 'violation_rate')[0]
        if math.isfinite(vp) and math.isfinite(vq):
            reds.append(100 * (vp - vq) / vp if vp > 0 else float('nan'))
            costs.append(-100 * _ratio_gain(R, c, pinn, pen))
            pinn_v.append(vp)
            floor_v.append(R.ms(c, *pinn, 'violation_rate_truth')[0])
    red, cost = _mean(reds), _mean(costs)
    r_ok, r_part = float(v.get('penalty_reduction_reproduced', 50)), float(
        v.get('penalty_reduction_partly', 20))
    max_cost = float(v.get('penalty_max_cost_pct', 10))
    if not math.isfinite(red):
        status = 'not measured' if not reds else 'refuted'
    elif red >= r_ok and cost <= max_cost:
        status = 'reproduced'
    elif red >= r_part:
        status = 'partly'
    else:
        status = 'refuted'
    out.append({'claim': 'penalty', 'status': status,
                'measured': f'violation reduction PINN → PINN+penalty [paper collocation], mean over '
                            f'{len(reds)} conditions: {fmt_pct(red)} (paper '
                            f'{_band(_paper(R.cfg, "penalty_violation_reduction_pct"))} %); δ-MAE '
                            f'cost {fmt_pct(cost)}; PINN violation rate {fmt_pct(100 * _mean(pinn_v), digits=2)}'
                            f' vs ground-truth floor {fmt_pct(100 * _mean(floor_v), digits=2)}'
                            + ('; note: the PINN\'s violations are at most 1.5 × the '
                               'ground-truth floor, so there is little for the penalty to cut and the '
                               'reduction is dominated by a handful of test samples'
                               if math.isfinite(_mean(pinn_v)) and _mean(pinn_v) <= 1.5 * _mean(floor_v)
                               else ''),
                'rule': f'reproduced if reduction ≥ {r_ok:g} % and cost ≤ {max_cost:g} %; partly if '
                        f'reduction ≥ {r_part:g} %'})

    # 3. zero-shot within 5 % of regular
    gaps = {var: _mean([R.ms(c, *var, 'zs_gap_nmae_delta')[0] for c in interp])
            for var in R.variants()}
    phys = _mean([gaps.get(pinn, float('nan')), gaps.get(pen, float('nan'))])
    g_ok, g_part = float(v.get('zero_shot_gap_reproduced', 0.05)), float(
        v.get('zero_shot_gap_partly', 0.25))
    status = _grade_at_most(phys, g_ok, g_part)
    out.append({'claim': 'zero_shot', 'status': status,
                'measured': 'normalized δ-MAE gap zero-shot vs regular (interp conditions): '
                            + '; '.join(f'{variant_name(*k)} {fmt_pct(100 * g)}'
                                        for k, g in gaps.items())
                            + f'; physics models [paper] mean {fmt_pct(100 * phys)}',
                'rule': f'gap of PINN and PINN+penalty [paper]: reproduced if ≤ {100 * g_ok:g} %, '
                        f'partly if ≤ {100 * g_part:g} %'})

    # 4. physics does not help temporal extrapolation
    extrap = [c for c in R.conditions if c[2] == 'extrap']
    ge = _mean([_ratio_gain(R, c, data, pinn) for c in extrap])
    gpe = _mean([_ratio_gain(R, c, data, pen) for c in extrap])
    gi = _mean([_ratio_gain(R, c, data, pinn) for c in interp])
    e_ok, e_part = float(v.get('extrap_gain_reproduced', 0.05)), float(
        v.get('extrap_gain_partly', 0.20))
    best = max([g for g in (ge, gpe) if math.isfinite(g)], default=float('nan'))
    status = _grade_at_most(best, e_ok, e_part)
    dense_g = {var: _mean([_ratio_gain(R, c, data, var) for c in extrap])
               for var in R.variants() if var[1] == 'dense'}
    extra = '; '.join(f'{variant_name(*var)} {fmt_pct(100 * g)}' for var, g in dense_g.items())
    if status == 'reproduced' and any(math.isfinite(g) and g > e_part for g in dense_g.values()):
        status = 'partly'
        extra += ' — physics does help extrapolation with dense collocation'
    out.append({'claim': 'extrap', 'status': status,
                'measured': f'δ-MAE gain over data-only in extrapolation: PINN [paper] {fmt_pct(100 * ge)}, '
                            f'PINN+penalty [paper] {fmt_pct(100 * gpe)} (interp: PINN {fmt_pct(100 * gi)})'
                            + (f'; with dense collocation: {extra}' if extra else ''),
                'rule': f'on the paper\'s collocation: reproduced if the best physics gain ≤ '
                        f'{100 * e_ok:g} %, partly if ≤ {100 * e_part:g} % (or if a dense-collocation '
                        f'model gains > {100 * e_part:g} %), refuted above'})

    # 5. UDE recovers c_n within 1.2-16.3 %
    uc = ude_conditions(R)
    bound = float(v.get('ude_rel_err_max', 0.163))
    if not uc:
        out.append({'claim': 'ude', 'status': 'not measured', 'measured': 'no UDE cells',
                    'rule': ''})
    else:
        texts, statuses = [], []
        for cond, coll in uc:
            errs = {n: R.ms(cond, 'ude', coll, 'ude_rel_err', n)[0] for n, _c, _s in material_rows(R)}
            splits = {n: s for n, _c, s in material_rows(R)}
            all_e = [e for e in errs.values() if math.isfinite(e)]
            tr_e = [e for n, e in errs.items() if splits[n] == 'train' and math.isfinite(e)]
            if not all_e:
                continue
            if max(all_e) <= bound:
                st = 'reproduced'
            elif (tr_e and max(tr_e) <= bound) or float(np.median(all_e)) <= bound:
                st = 'partly'
            else:
                st = 'refuted'
            statuses.append(st)
            texts.append(f'{cond_name(cond)} [{coll}]: relative error {100 * min(all_e):.1f}–'
                         f'{100 * max(all_e):.1f} % over {len(all_e)} materials (training materials '
                         f'{100 * min(tr_e):.1f}–{100 * max(tr_e):.1f} %) → {st}'
                         if tr_e else f'{cond_name(cond)} [{coll}]: {st}')
        order = ['reproduced', 'partly', 'refuted']
        status = order[max(order.index(s) for s in statuses)] if statuses else 'not measured'
        if len(set(statuses)) > 1:
            status = 'partly'
        out.append({'claim': 'ude', 'status': status, 'measured': '; '.join(texts),
                    'rule': f'reproduced if every material\'s error ≤ {100 * bound:g} % (paper '
                            f'{_band(_paper(R.cfg, "ude_c_n_rel_err_pct"))} %); partly if the '
                            'training materials or the median are within it'})
    claims = _paper(R.cfg, 'claims') or {}
    for item in out:
        item['text'] = claims.get(item['claim'], item['claim'])
    return out


def diagnostics(R: Results, threshold: float = 0.5) -> str:
    """Models that barely fit: regular nMAE δ above `threshold` (1.0 = the error of predicting the
    material's mean δ for every sample, roughly), checked per seed (a seed mean can hide one
    failed seed)."""
    rows = []
    for cond in R.conditions:
        if cond[2] != 'interp':       # extrapolation errors are Table 6's subject, not a fit failure
            continue
        for var in R.variants(('data', 'pinn', 'pinn_penalty', 'ude')):
            per_seed = R.values(cond, *var, 'nmae_delta')
            bad = {sd: v for sd, v in sorted(per_seed.items()) if math.isfinite(v) and v > threshold}
            if bad:
                m, s, n = R.ms(cond, *var, 'nmae_delta')
                rows.append([cond_name(cond), variant_name(*var),
                             f'{len(bad)} of {len(per_seed)}: '
                             + ', '.join(f'seed {sd} {v:.3g}' for sd, v in bad.items()),
                             fmt(m, s, n)])
    if not rows:
        return (f'Every model fits its training materials (interpolation test nMAE δ ≤ '
                f'{threshold:g} for every seed of every cell).')
    return (f'These interpolation models have a test nMAE δ above {threshold:g} (1 ≈ the error of '
            'predicting each material\'s mean δ): they did not fit the data, and the means and '
            'verdicts that include them reflect that failure, not what the physics does when the '
            'fit succeeds.\n\n'
            + md_table(['condition', 'model', 'seeds that did not fit (nMAE δ)', 'nMAE δ, all seeds'],
                       rows))


def verdict_section(R: Results) -> str:
    lines = []
    for i, item in enumerate(verdicts(R), 1):
        lines.append(f'{i}. **{item["text"]}** — **{item["status"]}**.  \n'
                     f'   Measured: {item["measured"]}.  \n   Rule: {item["rule"]}.')
    return '\n'.join(lines)


# ----------------------------------------------------------------------------- the report
def build_report(results: dict, figures: Sequence = ()) -> str:
    R = Results(results)
    cfg = R.cfg
    vers = results.get('versions') or {}
    cells = results.get('cells') or {}
    ok = [c for c in cells.values() if c.get('status') == 'ok']
    grid_cells = results.get('grid_cells') or []
    missing = [c for c in grid_cells if (cells.get(c) or {}).get('status') != 'ok']
    grid = cfg.get('grid') or {}
    wall = sum(c.get('wall_s', 0) for c in ok)
    parts = ['# Contact-estimator study report', '']
    if cfg.get('label'):
        parts += [f'> **{cfg["label"]}**', '']
    if missing:
        parts += [f'> **Incomplete run: {len(ok)} of {len(grid_cells)} cells of its grid are in these '
                  'results** (the tables show what was measured; `(n=k)` marks fewer seeds).', '']
    parts += [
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
        f'- Cells: {len(ok)} done, {len(missing)} of this grid missing or failed'
        + (f' ({", ".join(missing[:10])}{"…" if len(missing) > 10 else ""})' if missing else '')
        + f'; summed cell wall time {wall / 60:.1f} min'
        + (''.join(f'; run {i + 1}: {r["ok"]} cells in {r["wall_s"] / 60:.1f} min on {r["workers"]} '
                   f'worker(s) ({r["ok"] / max(r["wall_s"] / 60, 1e-9):.1f} cells/min)'
                   for i, r in enumerate(results.get('runs') or []))),
        '- Cells trained at (git commit, models-code hash): '
        + ', '.join(f'{c} ({n} cells)' for c, n in sorted(
            {c: sum(1 for x in ok if (x.get('git_commit'), x.get('code_hash')) == c)
             for c in {(x.get('git_commit'), x.get('code_hash')) for x in ok}}.items(),
            key=lambda kv: str(kv[0]))),
        f'- Training preset: {(cfg.get("training") or {}).get("preset")}; versions: '
        + ', '.join(f'{k} {v}' for k, v in vers.items()),
        '- Metrics: MAE against the noise-free ground truth on the test split (training materials; '
        'in extrapolation the window t > split time); RMS residual = unscaled RMS over R1, R2, R3 of '
        'the predictions at the test timestamps (central differences, Δt = '
        f'{(cfg.get("evaluation") or {}).get("residual_dt", 0.01)} s, true c_n); violations = share '
        'of test samples with |F_t| > μ|F_n| + 0.01 N; nMAE = MAE / std of the material\'s '
        'ground-truth δ (scale-free, to compare materials); the paper column gives the published '
        f'value where the issues state it, else "{NA}".',
        '',
        '## Verdict',
        '',
        verdict_section(R),
        '',
        '### Fit diagnostics',
        '',
        diagnostics(R),
        '',
        f'## {TABLE_TITLES["table1"]}',
        '',
        table1(R),
        '',
        f'## {TABLE_TITLES["table1b"]}',
        '',
        table1b(R),
        '',
        f'## {TABLE_TITLES["table2"]}',
        '',
        'Violation rates on the test split; "ground truth (floor)" applies the same rule to the '
        'exact forces at those samples. Reduction and cost are computed per seed.',
        '',
        table2(R),
        '',
        f'## {TABLE_TITLES["table3"]}',
        '',
        'Regular = training materials on the test split; zero-shot = every sample of the held-out '
        'materials (in extrapolation: those in the test window). The gap uses the mean nMAE of '
        'each group.',
        '',
        table3(R),
        '',
        f'## {TABLE_TITLES["table6"]}',
        '',
        table6(R),
        '',
        f'## {TABLE_TITLES["table7"]}',
        '',
        'ĉ_n = least-squares slope of the learned g(v) over v ∈ '
        f'{(cfg.get("ude") or {}).get("v_range", [-0.3, 0.3])} m/s; b, c from the fit '
        'a v + b v² + c v³; CV(g) = coefficient of variation of g(v)/v; c_n is never an input nor '
        'a target. (The UDE of issue 4 is linear in v by construction, so b, c ≈ 0 and '
        'CV(g) ≈ 0 are expected; the slope is what is learned.)',
        '',
        table7(R),
        '',
        f'## {TABLE_TITLES["weights"]}',
        '',
        table_weights(R),
        '',
    ]
    if figures:
        parts += ['## Figures', '']
        for fig in figures:
            fig = Path(fig)
            parts += [f'![{fig.stem}]({fig.name})', '']
    failures = results.get('failures') or {}
    if failures:
        parts += ['## Failed cells', '', md_table(['cell', 'error'],
                                                  [[k, v] for k, v in sorted(failures.items())]), '']
    return '\n'.join(parts)


def write_report(results: dict, out_dir, figures: Sequence = ()) -> Path:
    out_dir = Path(out_dir)
    path = out_dir / 'report.md'
    path.write_text(build_report(results, figures))
    return path
