"""The accuracy claims of the paper, graded: physics helps most when sparse, force errors down by
up to 53 %, the cone penalty's 58-68 % at an 8-9 % cost, and the hard cone's stability."""
import math

from contact_estimator.study.evidence import (
    DATA,
    HARD,
    PEN,
    PINN,
    Evidence,
    Verdict,
    grade_at_least,
    mean_of,
    median_gain,
    pct,
    ppct,
    ratio_gain,
)
from contact_estimator.study.format import band_text, cond_name, fmt_pct, signed_pct, variant_name
from contact_estimator.study.paper import Paper


# ----------------------------------------------------------------------------- 1. sparse
def _sparse_status(gs: float, gd: float, thr: float) -> str:
    if not (math.isfinite(gs) and math.isfinite(gd)):
        return 'not measured'
    if gs > gd and gs > thr:
        return 'reproduced'
    return 'partly' if gs > gd or gs > thr else 'refuted'


def _paper_density_gain(P: Paper, method: str, density: str):
    return mean_of([P.gain_pct(c, method) for c in P.interp_conditions() if c[0] == density
                    and P.gain_pct(c, method) is not None])


def verdict_sparse(ev: Evidence) -> Verdict:
    """1. physics helps most when sparse."""
    R = ev.R
    gains = ev.density_gains(PINN)
    gs, gd = gains['sparse'], gains['dense']
    thr = ev.rule('sparse_gain_min', 0.0)
    status = _sparse_status(gs, gd, thr)

    def by_density(variant):
        g = ev.density_gains(variant)
        return f'sparse {pct(g["sparse"])}, dense {pct(g["dense"])}'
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
    ps, pd = _paper_density_gain(ev.P, 'pinn', 'sparse'), _paper_density_gain(ev.P, 'pinn', 'dense')
    return Verdict(
        'sparse', status,
        f'PINN [paper] δ-MAE gain over data-only (interp conditions): sparse '
        f'{pct(gs)}, dense {pct(gd)}'
        + (f' (gain of the seed medians: sparse {pct(med["sparse"])}, '
           f'dense {pct(med["dense"])})' if len(R.seeds) > 2 else '')
        + (f'; other models: {extra}' if extra else '')
        + f'; the paper\'s own Table 7 (PINN, derived): sparse {ppct(ps)}, dense {ppct(pd)}',
        f'judged on PINN with the paper\'s collocation: reproduced if gain(sparse) '
        f'> gain(dense) and gain(sparse) > {thr:g}; partly if only one holds, or '
        'if it holds only for another physics model',
        paper=f'δ gain sparse {ppct(ps)} vs dense {ppct(pd)}',
        ours=f'sparse {pct(gs)} vs dense {pct(gd)}')


# ----------------------------------------------------------------------------- 2. force
def _best_force(ev: Evidence, conds, variants):
    best = (float('nan'), None, None)
    for c in conds:
        for var in variants:
            g = ratio_gain(ev.R, c, DATA, var, 'mae_f_n')
            if math.isfinite(g) and not (best[0] >= g):
                best = (g, c, var)
    return best


def verdict_force(ev: Evidence) -> Verdict:
    """2. force errors drop by up to 53 % under sparse supervision (abstract)."""
    P = ev.P
    paper_max = P.abstract('force_error_reduction_max_pct')
    ok, part = ev.rule('force_reduction_reproduced_pct', 42.4), ev.rule('force_reduction_partly_pct', 10)
    g, c, var = _best_force(ev, ev.sparse, [PINN, PEN])
    status = grade_at_least(100 * g, ok, part)
    ga, ca, va = _best_force(ev, ev.interp, ev.physics_variants(False))
    gd, cd, vd = _best_force(ev, ev.sparse, ev.physics_variants(False))
    if status in ('refuted', 'partly') and math.isfinite(gd) and 100 * gd >= ok:
        status = 'partly'
    ps, pa = P.max_force_reduction(('sparse',)), P.max_force_reduction()

    def where(cond, v):
        return f'{cond_name(cond)}, {variant_name(*v)}' if cond else '—'
    return Verdict(
        'force', status,
        f'largest F_n-MAE reduction against data-only in the sparse conditions, paper\'s models: '
        f'{pct(g)} ({where(c, var)}); any physics model, sparse: {pct(gd)} ({where(cd, vd)}); '
        f'any condition and model: {pct(ga)} ({where(ca, va)}); the paper: up to {paper_max} % '
        f'(abstract), from Table 7 {ppct(pa and pa[0])} ({pa and cond_name(pa[1])}, a dense cell) '
        f'and at most {ppct(ps and ps[0])} in its sparse cells',
        f'on the paper\'s models in the sparse conditions: reproduced if the largest reduction '
        f'≥ {ok:g} % (0.8 × the paper\'s 53 %), partly if > {part:g} % (or if only a '
        'dense-collocation or hard-cone model reaches it), refuted below',
        paper=f'up to {paper_max} % (Table 7: sparse ≤ {ppct(ps and ps[0])})',
        ours=f'up to {pct(g)} (sparse, paper\'s models)')


# ----------------------------------------------------------------------------- 3. penalty
def _penalty_numbers(ev: Evidence, conds):
    """Per condition with both models: violation reduction [%], δ-MAE cost [%], PINN and floor
    violation rates."""
    R = ev.R
    reds, costs, pinn_v, floor_v = [], [], [], []
    for c in conds:
        vp, vq = R.ms(c, *PINN, 'violation_rate')[0], R.ms(c, *PEN, 'violation_rate')[0]
        if math.isfinite(vp) and math.isfinite(vq):
            reds.append(100 * (vp - vq) / vp if vp > 0 else float('nan'))
            costs.append(-100 * ratio_gain(R, c, PINN, PEN))
            pinn_v.append(vp)
            floor_v.append(R.ms(c, *PINN, 'violation_rate_truth')[0])
    return reds, costs, pinn_v, floor_v


def verdict_penalty(ev: Evidence) -> Verdict:
    """3. the penalty cuts violations 58-68 % (up to 68 %) in sparse regimes at 8-9 % cost."""
    P = ev.P
    reds, costs, pinn_v, floor_v = _penalty_numbers(ev, ev.sparse)
    red, cost = mean_of(reds), mean_of(costs)
    all_reds = _penalty_numbers(ev, ev.R.conditions)[0]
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
    band = P.text('penalty_violation_reduction_pct') or []
    pcost = P.text('penalty_accuracy_cost_pct') or []
    return Verdict(
        'penalty', status,
        f'violation reduction PINN → PINN+penalty [paper collocation], mean over the '
        f'{len(reds)} sparse interp conditions: {fmt_pct(red)} (paper {band_text(band)} %, '
        f'up to {P.abstract("violation_reduction_max_pct")} %); largest over all {len(all_reds)} '
        f'conditions {fmt_pct(max([r for r in all_reds if math.isfinite(r)], default=float("nan")))}; '
        f'δ-MAE cost {fmt_pct(cost)} (paper {band_text(pcost)} %); PINN violation rate '
        f'{fmt_pct(100 * pv, digits=2)} vs ground-truth floor {fmt_pct(100 * fv, digits=2)} '
        '(paper: PINN 17.2–20.3 %, floor not given)'
        + ('; note: the PINN\'s violations are at most 1.5 × the ground-truth floor, so there is '
           'little for the penalty to cut and the reduction is dominated by a handful of test '
           'samples' if near_floor else ''),
        f'on the sparse interp conditions: reproduced if reduction ≥ {r_ok:g} % and cost ≤ '
        f'{max_cost:g} %; partly if reduction ≥ {r_part:g} %',
        paper=f'violations −{band_text(band)} %, δ-MAE +{band_text(pcost)} %',
        ours=f'violations {signed_pct(-red)}, δ-MAE {signed_pct(cost)}')


# ----------------------------------------------------------------------------- hard cone
def verdict_hard(ev: Evidence) -> Verdict:
    """The paper's reason for the soft penalty: hard constraints are less stable under sparse
    supervision (§2.3.3). Measured: the hard cone's violations, its δ-MAE against the soft
    penalty in the sparse conditions, and its seeds that did not fit."""
    R = ev.R
    hard = [v for v in R.variants() if v[0] == 'pinn_hard']
    if not hard:
        return Verdict('hard', 'not measured', 'no PINN+hard cone cells', '')
    viol = [R.ms(c, *v, 'violation_rate')[0] for c in R.conditions for v in hard]
    vmax = max([x for x in viol if math.isfinite(x)], default=float('nan'))
    cost = mean_of([-ratio_gain(R, c, PEN, HARD) for c in ev.sparse])
    fails = {v: sum(1 for c in ev.sparse for x in R.values(c, *v, 'nmae_delta').values() if x > 0.5)
             for v in (PEN, HARD)}
    thr = ev.rule('hard_cost_reproduced_pct', 10.0)
    if not math.isfinite(cost):
        status = 'not measured'
    elif 100 * cost > thr or fails[HARD] > fails[PEN]:
        status = 'reproduced'
    else:
        status = 'refuted' if cost <= 0 else 'partly'
    return Verdict(
        'hard', status,
        f'PINN+hard cone: largest violation rate over every cell {fmt_pct(100 * vmax, digits=2)}; '
        f'δ-MAE against PINN+penalty [paper] in the sparse interp conditions {pct(cost)}; seeds '
        f'that did not fit (sparse, nMAE δ > 0.5): hard cone {fails[HARD]}, penalty {fails[PEN]}',
        f'reproduced if the hard cone is > {thr:g} % worse in δ-MAE than the penalty in the sparse '
        'conditions or fails on more seeds; refuted if it is no worse; partly in between',
        paper='less stable (no number)', ours=f'δ-MAE {signed_pct(100 * cost)} vs the penalty; '
        f'violations ≤ {fmt_pct(100 * vmax, digits=2)}')
