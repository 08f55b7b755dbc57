"""The paper's claims, graded from the measured numbers; fit diagnostics."""
import math
from dataclasses import dataclass
from typing import List

import numpy as np

from contact_estimator.study.format import (
    band_text,
    cond_name,
    fmt,
    fmt_pct,
    md_table,
    paper_value,
    variant_name,
)
from contact_estimator.study.results import Results, material_rows, ude_conditions


# ----------------------------------------------------------------------------- verdict
def mean_of(xs):
    xs = [x for x in xs if x is not None and math.isfinite(x)]
    return float(np.mean(xs)) if xs else float('nan')


def ratio_gain(R, cond, base, cand, metric='mae_delta'):
    a, b = R.ms(cond, *base, metric)[0], R.ms(cond, *cand, metric)[0]
    return (a - b) / a if a and math.isfinite(a) and math.isfinite(b) else float('nan')


def grade_at_most(value, reproduced: float, partly: float) -> str:
    """Status of a claim whose measure must be small: reproduced if value <= `reproduced`, partly
    if <= `partly`, refuted above; 'not measured' for NaN."""
    if not math.isfinite(value):
        return 'not measured'
    if value <= reproduced:
        return 'reproduced'
    return 'partly' if value <= partly else 'refuted'


def median_gain(R, cond, base, cand, metric='mae_delta'):
    """Gain of the seed medians: robust to one seed whose model did not fit."""
    a = [x for x in R.values(cond, *base, metric).values() if math.isfinite(x)]
    b = [x for x in R.values(cond, *cand, metric).values() if math.isfinite(x)]
    if not a or not b:
        return float('nan')
    ma, mb = float(np.median(a)), float(np.median(b))
    return (ma - mb) / ma if ma else float('nan')


@dataclass
class Verdict:
    """One claim of the paper, graded: status reproduced / partly / refuted / not measured."""
    claim: str
    status: str
    measured: str
    rule: str
    text: str = ''


PINN, PEN, DATA = ('pinn', 'paper'), ('pinn_penalty', 'paper'), ('data', 'none')


class Evidence:
    """The measured numbers the verdicts read: results index, verdict rules, condition groups."""

    def __init__(self, R: Results):
        self.R = R
        self.rules = R.cfg.get('verdict') or {}
        self.interp = [c for c in R.conditions if c[2] == 'interp'] or list(R.conditions)
        self.extrap = [c for c in R.conditions if c[2] == 'extrap']

    def rule(self, key: str, default: float) -> float:
        return float(self.rules.get(key, default))

    def gain(self, conds, variant, base=DATA) -> float:
        return mean_of([ratio_gain(self.R, c, base, variant) for c in conds])

    def density_gains(self, variant, fn=ratio_gain) -> dict:
        return {d: mean_of([fn(self.R, c, DATA, variant) for c in self.interp if c[0] == d])
                for d in ('dense', 'sparse')}


def _sparse_status(gs: float, gd: float, thr: float) -> str:
    if not (math.isfinite(gs) and math.isfinite(gd)):
        return 'not measured'
    if gs > gd and gs > thr:
        return 'reproduced'
    return 'partly' if gs > gd or gs > thr else 'refuted'


def verdict_sparse(ev: Evidence) -> Verdict:
    """1. physics helps most when sparse."""
    R = ev.R
    gains = ev.density_gains(PINN)
    gs, gd = gains['sparse'], gains['dense']
    thr = ev.rule('sparse_gain_min', 0.0)
    status = _sparse_status(gs, gd, thr)

    def by_density(variant):
        g = ev.density_gains(variant)
        return f'sparse {fmt_pct(100 * g["sparse"])}, dense {fmt_pct(100 * g["dense"])}'
    others = [var for var in R.variants() if var[0] != 'data' and var != PINN]
    extra = '; '.join(f'{variant_name(*var)}: {by_density(var)}' for var in others)
    if status == 'refuted':
        for var in others:
            g = ev.density_gains(var)
            if g['sparse'] > g['dense'] and g['sparse'] > thr:
                status = 'partly'
                extra += (f' — holds for {variant_name(*var)}, not for PINN with the paper\'s '
                          'collocation')
                break
    med = ev.density_gains(PINN, median_gain)
    return Verdict(
        'sparse', status,
        f'PINN [paper] δ-MAE gain over data-only (interp conditions): sparse '
        f'{fmt_pct(100 * gs)}, dense {fmt_pct(100 * gd)}'
        + (f' (gain of the seed medians: sparse {fmt_pct(100 * med["sparse"])}, '
           f'dense {fmt_pct(100 * med["dense"])})' if len(R.seeds) > 2 else '')
        + (f'; other models: {extra}' if extra else ''),
        f'judged on PINN with the paper\'s collocation: reproduced if gain(sparse) '
        f'> gain(dense) and gain(sparse) > {thr:g}; partly if only one holds, or '
        'if it holds only for another physics model')


def _penalty_numbers(ev: Evidence):
    """Per condition with both models: violation reduction [%], δ-MAE cost [%], PINN and floor
    violation rates."""
    R = ev.R
    reds, costs, pinn_v, floor_v = [], [], [], []
    for c in R.conditions:
        vp, vq = R.ms(c, *PINN, 'violation_rate')[0], R.ms(c, *PEN, 'violation_rate')[0]
        if math.isfinite(vp) and math.isfinite(vq):
            reds.append(100 * (vp - vq) / vp if vp > 0 else float('nan'))
            costs.append(-100 * ratio_gain(R, c, PINN, PEN))
            pinn_v.append(vp)
            floor_v.append(R.ms(c, *PINN, 'violation_rate_truth')[0])
    return reds, costs, pinn_v, floor_v


def verdict_penalty(ev: Evidence) -> Verdict:
    """2. the penalty cuts violations 58-68 % at a small accuracy cost."""
    reds, costs, pinn_v, floor_v = _penalty_numbers(ev)
    red, cost = mean_of(reds), mean_of(costs)
    r_ok, r_part = ev.rule('penalty_reduction_reproduced', 50), ev.rule('penalty_reduction_partly', 20)
    max_cost = ev.rule('penalty_max_cost_pct', 10)
    if not math.isfinite(red):
        status = 'not measured' if not reds else 'refuted'
    elif red >= r_ok and cost <= max_cost:
        status = 'reproduced'
    else:
        status = 'partly' if red >= r_part else 'refuted'
    pv, fv = mean_of(pinn_v), mean_of(floor_v)
    near_floor = math.isfinite(pv) and pv <= 1.5 * fv
    return Verdict(
        'penalty', status,
        f'violation reduction PINN → PINN+penalty [paper collocation], mean over '
        f'{len(reds)} conditions: {fmt_pct(red)} (paper '
        f'{band_text(paper_value(ev.R.cfg, "penalty_violation_reduction_pct"))} %); δ-MAE '
        f'cost {fmt_pct(cost)}; PINN violation rate {fmt_pct(100 * pv, digits=2)}'
        f' vs ground-truth floor {fmt_pct(100 * fv, digits=2)}'
        + ('; note: the PINN\'s violations are at most 1.5 × the '
           'ground-truth floor, so there is little for the penalty to cut and the '
           'reduction is dominated by a handful of test samples' if near_floor else ''),
        f'reproduced if reduction ≥ {r_ok:g} % and cost ≤ {max_cost:g} %; partly if '
        f'reduction ≥ {r_part:g} %')


def verdict_zero_shot(ev: Evidence) -> Verdict:
    """3. zero-shot materials within 5 % of the regular ones."""
    R = ev.R
    gaps = {var: mean_of([R.ms(c, *var, 'zs_gap_nmae_delta')[0] for c in ev.interp])
            for var in R.variants()}
    phys = mean_of([gaps.get(PINN, float('nan')), gaps.get(PEN, float('nan'))])
    g_ok, g_part = ev.rule('zero_shot_gap_reproduced', 0.05), ev.rule('zero_shot_gap_partly', 0.25)
    return Verdict(
        'zero_shot', grade_at_most(phys, g_ok, g_part),
        'normalized δ-MAE gap zero-shot vs regular (interp conditions): '
        + '; '.join(f'{variant_name(*k)} {fmt_pct(100 * g)}' for k, g in gaps.items())
        + f'; physics models [paper] mean {fmt_pct(100 * phys)}',
        f'gap of PINN and PINN+penalty [paper]: reproduced if ≤ {100 * g_ok:g} %, '
        f'partly if ≤ {100 * g_part:g} %')


def verdict_extrap(ev: Evidence) -> Verdict:
    """4. physics does not help temporal extrapolation."""
    ge, gpe, gi = ev.gain(ev.extrap, PINN), ev.gain(ev.extrap, PEN), ev.gain(ev.interp, PINN)
    e_ok, e_part = ev.rule('extrap_gain_reproduced', 0.05), ev.rule('extrap_gain_partly', 0.20)
    best = max([g for g in (ge, gpe) if math.isfinite(g)], default=float('nan'))
    status = grade_at_most(best, e_ok, e_part)
    dense_g = {var: ev.gain(ev.extrap, var) for var in ev.R.variants() if var[1] == 'dense'}
    extra = '; '.join(f'{variant_name(*var)} {fmt_pct(100 * g)}' for var, g in dense_g.items())
    if status == 'reproduced' and any(math.isfinite(g) and g > e_part for g in dense_g.values()):
        status = 'partly'
        extra += ' — physics does help extrapolation with dense collocation'
    return Verdict(
        'extrap', status,
        f'δ-MAE gain over data-only in extrapolation: PINN [paper] {fmt_pct(100 * ge)}, '
        f'PINN+penalty [paper] {fmt_pct(100 * gpe)} (interp: PINN {fmt_pct(100 * gi)})'
        + (f'; with dense collocation: {extra}' if extra else ''),
        f'on the paper\'s collocation: reproduced if the best physics gain ≤ '
        f'{100 * e_ok:g} %, partly if ≤ {100 * e_part:g} % (or if a dense-collocation '
        f'model gains > {100 * e_part:g} %), refuted above')


def _ude_condition(R: Results, cond, coll, bound: float):
    """(status, text) of the UDE's c_n recovery in one condition; None if nothing measured."""
    errs = {n: R.ms(cond, 'ude', coll, 'ude_rel_err', n)[0] for n, _c, _s in material_rows(R)}
    splits = {n: s for n, _c, s in material_rows(R)}
    all_e = [e for e in errs.values() if math.isfinite(e)]
    tr_e = [e for n, e in errs.items() if splits[n] == 'train' and math.isfinite(e)]
    if not all_e:
        return None
    if max(all_e) <= bound:
        st = 'reproduced'
    elif (tr_e and max(tr_e) <= bound) or float(np.median(all_e)) <= bound:
        st = 'partly'
    else:
        st = 'refuted'
    if not tr_e:
        return st, f'{cond_name(cond)} [{coll}]: {st}'
    return st, (f'{cond_name(cond)} [{coll}]: relative error {100 * min(all_e):.1f}–'
                f'{100 * max(all_e):.1f} % over {len(all_e)} materials (training materials '
                f'{100 * min(tr_e):.1f}–{100 * max(tr_e):.1f} %) → {st}')


def verdict_ude(ev: Evidence) -> Verdict:
    """5. the UDE recovers c_n within 1.2-16.3 %."""
    R = ev.R
    uc = ude_conditions(R)
    if not uc:
        return Verdict('ude', 'not measured', 'no UDE cells', '')
    bound = ev.rule('ude_rel_err_max', 0.163)
    graded = [g for g in (_ude_condition(R, cond, coll, bound) for cond, coll in uc) if g]
    statuses = [st for st, _t in graded]
    order = ['reproduced', 'partly', 'refuted']
    status = order[max(order.index(s) for s in statuses)] if statuses else 'not measured'
    if len(set(statuses)) > 1:
        status = 'partly'
    return Verdict(
        'ude', status, '; '.join(t for _st, t in graded),
        f'reproduced if every material\'s error ≤ {100 * bound:g} % (paper '
        f'{band_text(paper_value(R.cfg, "ude_c_n_rel_err_pct"))} %); partly if the '
        'training materials or the median are within it')


CLAIMS = (verdict_sparse, verdict_penalty, verdict_zero_shot, verdict_extrap, verdict_ude)


def verdicts(R: Results) -> List[Verdict]:
    """The paper's five claims, each graded from the measured numbers."""
    ev = Evidence(R)
    claims = paper_value(R.cfg, 'claims') or {}
    out = [grade(ev) for grade in CLAIMS]
    for item in out:
        item.text = claims.get(item.claim, item.claim)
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
        lines.append(f'{i}. **{item.text}** — **{item.status}**.  \n'
                     f'   Measured: {item.measured}.  \n   Rule: {item.rule}.')
    return '\n'.join(lines)
