"""The classical estimators against the learned models on the same test samples: the summary
table of the report's first page and the sentence that says where a learned model wins and
where it loses."""
import math

from contact_estimator.study.format import CLASSICAL, cond_name, fmt, md_table, variant_name
from contact_estimator.study.results import Results

SUMMARY_METRICS = (('mae_delta', 'MAE δ [m]'), ('mae_f_n', 'MAE F_n [N]'),
                   ('mae_f_t', 'MAE F_t [N]'), ('zs_mae_delta', 'zero-shot MAE δ [m]'))


def summary_conditions(R: Results):
    """The interpolation conditions at the lowest noise level (dense and sparse)."""
    interp = [c for c in R.conditions if c[2] == 'interp']
    if not interp:
        return []
    low = min(c[1] for c in interp)
    return [c for c in interp if c[1] == low]


def classical_summary(R: Results) -> str:
    """Classical rows and the learned models, interpolation at the lowest noise ('' if the results
    hold no classical rows)."""
    classical = R.variants(CLASSICAL)
    if not classical:
        return ''
    header = ['condition', 'estimator'] + [label for _m, label in SUMMARY_METRICS]
    rows = []
    for cond in summary_conditions(R):
        for var in classical + R.variants():
            if R.has(cond, *var):
                rows.append([cond_name(cond), variant_name(*var)]
                            + [fmt(*R.ms(cond, *var, m)) for m, _label in SUMMARY_METRICS])
    return md_table(header, rows)


def best_learned(R: Results, cond, metric: str):
    best = (float('nan'), None)
    for var in R.variants():
        m = R.ms(cond, *var, metric)[0]
        if math.isfinite(m) and not (best[0] <= m):
            best = (m, var)
    return best


def classical_text(R: Results) -> str:
    """Per condition and metric: does the best learned model beat every classical estimator
    except the known-parameter floor?"""
    classical = [v for v in R.variants(CLASSICAL) if v[0] != 'known_sim']
    out = []
    for cond in summary_conditions(R):
        for metric, label in SUMMARY_METRICS:
            learned, lvar = best_learned(R, cond, metric)
            cands = [(R.ms(cond, *v, metric)[0], v) for v in classical]
            cands = [(m, v) for m, v in cands if math.isfinite(m)]
            if lvar is None or not cands:
                continue
            cm, cvar = min(cands)
            verb = 'wins' if learned < cm else 'loses'
            out.append(f'{cond_name(cond)}, {label}: the best learned model '
                       f'({variant_name(*lvar)}, {fmt(learned)}) {verb} against the best classical '
                       f'one ({variant_name(*cvar)}, {fmt(cm)})')
    return ('; '.join(out) + '.') if out else ''
