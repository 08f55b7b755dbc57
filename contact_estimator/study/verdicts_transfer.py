"""The generalisation claims of the paper, graded: zero-shot improvement (14-29 %), zero-shot
within 5 % of the regular materials, no help in temporal extrapolation, UDE recovery of c_n."""
import math

import numpy as np

from contact_estimator.study.format import band_text, cond_name, fmt_pct, signed_pct, variant_name
from contact_estimator.study.paper import pct_change_down
from contact_estimator.study.results import material_rows, ude_conditions
from contact_estimator.study.evidence import (
    DATA,
    PEN,
    PINN,
    Evidence,
    Verdict,
    grade_at_least,
    grade_at_most,
    mean_of,
    pct,
    ppct,
    ratio_gain,
)


# ----------------------------------------------------------------------------- zero-shot gain
def verdict_zero_shot_gain(ev: Evidence) -> Verdict:
    """Physics improves zero-shot transfer by 14-29 % (abstract, Table 3): zero-shot δ-MAE of the
    paper's physics models against data-only in the interpolation conditions."""
    R, P = ev.R, ev.P
    gains = {(c, v): ratio_gain(R, c, DATA, v, 'zs_mae_delta') for c in ev.interp
             for v in (PINN, PEN)}
    finite = [g for g in gains.values() if math.isfinite(g)]
    mean = mean_of(finite)
    band = P.abstract('zero_shot_improvement_pct') or [14, 29]
    ok, part = ev.rule('zero_shot_gain_reproduced_pct', band[0]), ev.rule('zero_shot_gain_partly_pct', 0)
    status = grade_at_least(100 * mean, ok, part)
    dense = {v: ev.gain(ev.interp, v, metric='zs_mae_delta') for v in ev.physics_variants(False)
             if v[1] != 'paper'}
    if status != 'reproduced' and any(math.isfinite(g) and 100 * g >= ok for g in dense.values()):
        status = 'partly'
    printed = [r.get('zs_change_pct') for r in P.raw.get('table3') or [] if r.get('zs_change_pct')
               is not None and r['regime'] != 'extrap_avg']
    return Verdict(
        'zero_shot_gain', status,
        f'zero-shot δ-MAE reduction against data-only, PINN and PINN+penalty [paper], interp '
        f'conditions: mean {pct(mean)}, range {pct(min(finite, default=float("nan")))} to '
        f'{pct(max(finite, default=float("nan")))}'
        + ('; ' + '; '.join(f'{variant_name(*v)} {pct(g)}' for v, g in dense.items()) if dense else '')
        + f'; the paper: {band_text(band)} % (abstract), Table 3 prints '
        + ', '.join(f'{x:g} %' for x in printed),
        f'reproduced if the mean reduction ≥ {ok:g} % (the band\'s lower end), partly if > '
        f'{part:g} % (or if only a dense-collocation model reaches it), refuted otherwise',
        paper=f'zero-shot δ-MAE −{band_text(band)} %', ours=f'zero-shot δ-MAE {signed_pct(-100 * mean)} (mean)')


# ----------------------------------------------------------------------------- zero-shot gap
def _raw_gap(R, cond, var):
    zs, reg = R.ms(cond, *var, 'zs_mae_delta')[0], R.ms(cond, *var, 'mae_delta')[0]
    return zs / reg - 1 if reg and math.isfinite(zs) and math.isfinite(reg) else float('nan')


def verdict_zero_shot(ev: Evidence) -> Verdict:
    """Zero-shot materials within 5 % of the regular ones (abstract, Table 2)."""
    R, P = ev.R, ev.P
    gaps = {var: mean_of([R.ms(c, *var, 'zs_gap_nmae_delta')[0] for c in ev.interp])
            for var in R.variants()}
    phys = mean_of([gaps.get(PINN, float('nan')), gaps.get(PEN, float('nan'))])
    g_ok, g_part = ev.rule('zero_shot_gap_reproduced', 0.05), ev.rule('zero_shot_gap_partly', 0.25)
    zs_avg, reg_avg = P.table2('zero_shot_avg') or {}, P.table2('regular_avg') or {}
    paper_gap = pct_change_down(reg_avg.get('mae_delta'), zs_avg.get('mae_delta'))
    cell = P.table2_cell()
    cond = (cell.get('density'), float(cell.get('noise', 0)), cell.get('scope'))
    raw = _raw_gap(R, cond, (cell.get('method'), 'paper'))
    within = P.abstract('supervised_match_within_pct')
    return Verdict(
        'zero_shot', grade_at_most(abs(phys), g_ok, g_part),
        'normalized δ-MAE gap zero-shot vs regular (interp conditions): '
        + '; '.join(f'{variant_name(*k)} {pct(g)}' for k, g in gaps.items())
        + f'; physics models [paper] mean {pct(phys)}; raw δ-MAE gap as in the paper\'s Table 2 '
        f'({cond_name(cond)}, {variant_name(cell.get("method"), "paper")}): {pct(raw)} (paper '
        f'{ppct(None if paper_gap is None else -paper_gap)}: {zs_avg.get("mae_delta")} m vs '
        f'{reg_avg.get("mae_delta")} m)',
        f'|gap| of PINN and PINN+penalty [paper] (nMAE: materials of other stiffness compare): '
        f'reproduced if ≤ {100 * g_ok:g} %, partly if ≤ {100 * g_part:g} %',
        paper=f'within {within} % (Table 2: {ppct(None if paper_gap is None else -paper_gap)})',
        ours=f'{pct(phys)} (nMAE gap)')


# ----------------------------------------------------------------------------- extrapolation
def verdict_extrap(ev: Evidence) -> Verdict:
    """Physics does not help temporal extrapolation (Table 3: 6-10 % worse)."""
    P = ev.P
    ge, gpe, gi = ev.gain(ev.extrap, PINN), ev.gain(ev.extrap, PEN), ev.gain(ev.interp, PINN)
    e_ok, e_part = ev.rule('extrap_gain_reproduced', 0.05), ev.rule('extrap_gain_partly', 0.20)
    best = max([g for g in (ge, gpe) if math.isfinite(g)], default=float('nan'))
    status = grade_at_most(best, e_ok, e_part)
    dense_g = {var: ev.gain(ev.extrap, var) for var in ev.R.variants() if var[1] == 'dense'}
    extra = '; '.join(f'{variant_name(*var)} {pct(g)}' for var, g in dense_g.items())
    if status == 'reproduced' and any(math.isfinite(g) and g > e_part for g in dense_g.values()):
        status = 'partly'
        extra += ' — physics does help extrapolation with dense collocation'
    band = P.text('extrap_degradation_pct') or []
    return Verdict(
        'extrap', status,
        f'δ-MAE gain over data-only in extrapolation: PINN [paper] {pct(ge)}, '
        f'PINN+penalty [paper] {pct(gpe)} (interp: PINN {pct(gi)})'
        + (f'; with dense collocation: {extra}' if extra else '')
        + f'; the paper: {band_text(band)} % worse (Table 3: +6.1 to +9.7 %)',
        f'on the paper\'s collocation: reproduced if the best physics gain ≤ '
        f'{100 * e_ok:g} %, partly if ≤ {100 * e_part:g} % (or if a dense-collocation '
        f'model gains > {100 * e_part:g} %), refuted above',
        paper=f'δ-MAE +{band_text(band)} % (no gain)', ours=f'δ-MAE {signed_pct(-100 * best)} (best physics model)')


# ----------------------------------------------------------------------------- UDE
def _ude_condition(R, cond, coll, bound: float):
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
        return st, f'{cond_name(cond)} [{coll}]: {st}', (min(all_e), max(all_e))
    return st, (f'{cond_name(cond)} [{coll}]: relative error {100 * min(all_e):.1f}–'
                f'{100 * max(all_e):.1f} % over {len(all_e)} materials (training materials '
                f'{100 * min(tr_e):.1f}–{100 * max(tr_e):.1f} %) → {st}'), (min(all_e), max(all_e))


def verdict_ude(ev: Evidence) -> Verdict:
    """The UDE recovers c_n within 1.2-16.3 % (Table 6)."""
    R = ev.R
    uc = ude_conditions(R)
    if not uc:
        return Verdict('ude', 'not measured', 'no UDE cells', '')
    bound = ev.rule('ude_rel_err_max', 0.163)
    graded = [g for g in (_ude_condition(R, cond, coll, bound) for cond, coll in uc) if g]
    statuses = [st for st, _t, _r in graded]
    order = ['reproduced', 'partly', 'refuted']
    status = order[max(order.index(s) for s in statuses)] if statuses else 'not measured'
    if len(set(statuses)) > 1:
        status = 'partly'
    band = band_text(ev.P.text('ude_c_n_rel_err_pct'))
    lo = min((r[0] for _s, _t, r in graded), default=float('nan'))
    hi = max((r[1] for _s, _t, r in graded), default=float('nan'))
    return Verdict(
        'ude', status, '; '.join(t for _st, t, _r in graded),
        f'reproduced if every material\'s error ≤ {100 * bound:g} % (paper {band} % over '
        'materials 1–5); partly if the training materials or the median are within it',
        paper=f'{band} % (materials 1–5)',
        ours=f'{fmt_pct(100 * lo)}–{fmt_pct(100 * hi)} (all 10 materials)'.replace(' %–', '–'))
