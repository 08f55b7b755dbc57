"""The ablation tables of the report (paper Tables 1 and 7, the physics gain, the friction cone)
and the per-seed table of the sparse conditions, each cell beside the paper's value."""
import math

from contact_estimator.study.format import (
    CLASSICAL,
    DASH,
    fmt,
    fmt_paper,
    fmt_pct,
    md_table,
    variant_name,
    cond_name,
)
from contact_estimator.study.paper import Paper, regime_key
from contact_estimator.study.results import Results, physics_gain

TABLE1_METRICS = (('mae_delta', 'MAE δ [m]'), ('mae_v', 'MAE v [m/s]'),
                  ('mae_f_n', 'MAE F_n [N]'), ('mae_f_t', 'MAE F_t [N]'),
                  ('rms_residual', 'RMS residual (R1,R2,R3)'))


def table1_variants(R: Results):
    """Learned models, then the classical estimators (same test samples)."""
    return R.variants() + R.variants(CLASSICAL)


def table1(R: Results, P: Paper) -> str:
    full_n = len(R.seeds)
    header = ['condition', 'model']
    for _m, label in TABLE1_METRICS:
        header += [label, 'paper']
    header += ['violations', 'paper']
    rows = []
    for cond in R.conditions:
        for method, coll in table1_variants(R):
            if not R.has(cond, method, coll):
                continue
            row = [cond_name(cond), variant_name(method, coll)]
            for metric, _label in TABLE1_METRICS:
                row += [fmt(*R.ms(cond, method, coll, metric), full_n=full_n),
                        fmt_paper(P.ablation(cond, method, coll, metric))]
            row += [fmt_pct(*R.ms(cond, method, coll, 'violation_rate', scale=100),
                            full_n=full_n, digits=2),
                    fmt_paper(P.ablation(cond, method, coll, 'violation_pct'), pct=True)]
            rows.append(row)
    return md_table(header, rows)


def paper_gain(P: Paper, cond, method: str) -> str:
    """The paper's δ-MAE gain against data-only: derived from Table 7 (interpolation), as printed
    in Table 3 (extrapolation, where it prints the change)."""
    if cond[2] == 'interp':
        return fmt_paper(P.gain_pct(cond, method), pct=True, derived=True)
    row = P.table3(regime_key(cond[0], cond[1]), method)
    change = None if row is None else row.get('extrap_change_pct')
    return fmt_paper(None if change is None else -change, pct=True)


def table1b(R: Results, P: Paper) -> str:
    variants = [v for v in R.variants() if v[0] != 'data']
    header = ['condition']
    for v in variants:
        header.append(variant_name(*v))
        if v[1] == 'paper' and v[0] in ('pinn', 'pinn_penalty'):
            header.append('paper')
    rows = []
    for cond in R.conditions:
        if not R.has(cond, 'data', 'none'):
            continue
        row = [cond_name(cond)]
        for v in variants:
            m, s, n = physics_gain(R, cond, v)
            row.append(fmt_pct(100 * m, 100 * s, n))
            if v[1] == 'paper' and v[0] in ('pinn', 'pinn_penalty'):
                row.append(paper_gain(P, cond, v[0]))
        rows.append(row)
    return md_table(header, rows)


def _reduction(x, y):
    return 100 * (x - y) / x if x else float('nan')


def _cost(x, y):
    return 100 * (y - x) / x


def cone_row(R: Results, P: Paper, cond, coll: str, full_n: int) -> list:
    a, b, h = ('pinn', coll), ('pinn_penalty', coll), ('pinn_hard', coll)
    paper = coll == 'paper'
    vr = {v: fmt_pct(*R.ms(cond, *v, 'violation_rate', scale=100), full_n=full_n, digits=2)
          for v in (a, b, h)}
    row = [cond_name(cond), coll,
           fmt_pct(*R.ms(cond, *a, 'violation_rate_truth', scale=100), digits=2),
           vr[a], fmt_paper(P.ablation(cond, 'pinn', coll, 'violation_pct'), pct=True),
           vr[b], fmt_paper(P.ablation(cond, 'pinn_penalty', coll, 'violation_pct'), pct=True),
           fmt_pct(*R.paired(cond, a, b, 'violation_rate', _reduction), full_n=full_n),
           fmt_paper(P.penalty_reduction_pct(cond) if paper else None, pct=True, derived=True),
           fmt_pct(*R.paired(cond, a, b, 'mae_delta', _cost), full_n=full_n),
           fmt_paper(P.penalty_cost_pct(cond) if paper else None, pct=True, derived=True)]
    if R.has(cond, *h):
        row += [vr[h], fmt_pct(*R.paired(cond, a, h, 'mae_delta', _cost), full_n=full_n),
                fmt_pct(*R.paired(cond, a, h, 'mae_f_t', _cost), full_n=full_n)]
    else:
        row += [DASH, DASH, DASH]
    return row


def table1c(R: Results, P: Paper) -> str:
    full_n = len(R.seeds)
    header = ['condition', 'collocation', 'ground truth (floor)', 'PINN', 'paper', 'PINN+penalty',
              'paper', 'reduction by the penalty', 'paper', 'δ-MAE cost of the penalty', 'paper',
              'PINN+hard cone', 'δ-MAE cost of the hard cone', 'F_t-MAE cost of the hard cone']
    rows = []
    for cond in R.conditions:
        for coll in ('paper', 'dense'):
            if R.has(cond, 'pinn', coll) and R.has(cond, 'pinn_penalty', coll):
                rows.append(cone_row(R, P, cond, coll, full_n))
    return md_table(header, rows)


def truth_outside_cone(R: Results) -> str:
    """Where the ground truth itself leaves the cone (its violation rate on the test samples)."""
    out = []
    for cond in R.conditions:
        m = R.ms(cond, 'data', 'none', 'violation_rate_truth', scale=100)[0]
        if math.isfinite(m) and m > 0:
            out.append(f'{cond_name(cond)} {m:.2f} %')
    if not out:
        return 'The ground truth stays inside the cone on every test sample.'
    return ('The ground truth itself leaves the cone on some test samples (mean over seeds): '
            + ', '.join(out) + ': the samples where δ changes sign (see the method section), where '
            'F_n = kδ ≈ 0 while |F_t| = σ0|z| ≈ σ0 v_s. A model with 0.00 % there is stricter than '
            'the truth, and pays for it in F_t error on those samples.')


def per_seed_table(R: Results) -> str:
    """Every seed of every model in the sparse conditions: test MAE δ (nMAE δ)."""
    header = ['condition', 'model'] + [f'seed {s}: MAE δ [m] (nMAE δ)' for s in R.seeds]
    rows = []
    for cond in R.conditions:
        if cond[0] != 'sparse':
            continue
        for var in R.variants():
            mae, nmae = R.values(cond, *var, 'mae_delta'), R.values(cond, *var, 'nmae_delta')
            if not mae:
                continue
            row = [cond_name(cond), variant_name(*var)]
            for s in R.seeds:
                row.append(f'{mae[s]:.3g} ({nmae[s]:.3g})' if s in mae and s in nmae else DASH)
            rows.append(row)
    return md_table(header, rows)
