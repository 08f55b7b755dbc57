"""The classical estimators against the learned models on the same test samples: the summary
table of the report's first page, the table of where the best learned model wins and where it
loses against each classical estimator, and the sentence that says so."""
import math

from contact_estimator.study.format import CLASSICAL, cond_name, fmt, md_table, variant_name
from contact_estimator.study.results import Results

SUMMARY_METRICS = (('mae_delta', 'MAE δ [m]'), ('mae_f_n', 'MAE F_n [N]'),
                   ('mae_f_t', 'MAE F_t [N]'), ('zs_mae_delta', 'zero-shot MAE δ [m]'))
# The metrics of the win/lose comparison (every condition).
VERSUS_METRICS = (('mae_f_n', 'F_n'), ('mae_f_t', 'F_t'), ('mae_delta', 'δ'),
                  ('zs_mae_f_n', 'zero-shot F_n'))
FLOOR = 'known_sim'
CLASSICAL_NOTE = (
    'What each classical row is given (study/classical.py; the estimators are '
    'observer/baselines.py), per material, on the measured stream of the cell\'s noise draw: raw '
    '= k δ_meas, σ0 z_meas at the sample; causal Savitzky–Golay = the filter of the measured δ, v, '
    'z up to the sample; LS c_n fit + simulation = c_n by least squares from the measured stream '
    'of the training window (extrap: t ≤ split time), then the LuGre simulation from the measured '
    'initial state; known-parameter simulation = the same with the true c_n (the floor: a perfect '
    'model started from a noisy measurement); observer = the LuGre EKF on (δ, v), damping adapted '
    'online from a prior 30 % off (it gives forces, not v). Raw, SG and the observer are online: '
    'they see the measurements up to the sample (in extrapolation those of the test window too), '
    'the learned models see only their training samples. None of them is trained, so the '
    'held-out materials are treated like the others (the LS fit uses their own stream): a learned '
    'model\'s zero-shot prediction sees no data of those materials. Every classical row is '
    'independent of the label density (dense and sparse share the noise draw and the test '
    'samples).')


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
    """(mean over seeds, variant) of the learned model with the lowest `metric` in `cond`."""
    best = (float('nan'), None)
    for var in R.variants():
        m = R.ms(cond, *var, metric)[0]
        if math.isfinite(m) and not (best[0] <= m):
            best = (m, var)
    return best


def versus(R: Results, cvar, metric: str):
    """Conditions where the best learned model is more accurate than the classical `cvar`
    (means over seeds), and those where it is not: (wins, losses)."""
    wins, losses = [], []
    for cond in R.conditions:
        learned, lvar = best_learned(R, cond, metric)
        c = R.ms(cond, *cvar, metric)[0]
        if lvar is None or not math.isfinite(c):
            continue
        (wins if learned < c else losses).append(cond)
    return wins, losses


def _short(cond) -> str:
    return f'{cond[0]} σ={cond[1]:g} {cond[2]}'


def _cell(wins, losses) -> str:
    n = len(wins) + len(losses)
    if not n:
        return '—'
    text = f'wins {len(wins)} of {n}'
    if 0 < len(wins) < n:
        text += ' (' + ', '.join(_short(c) for c in wins) + ')'
    return text


def versus_table(R: Results) -> str:
    """Per classical estimator and metric: in how many conditions (and which) the best learned
    model of the condition has the lower error."""
    classical = R.variants(CLASSICAL)
    if not classical:
        return ''
    header = ['classical estimator'] + [f'best learned model, {label}'
                                        for _m, label in VERSUS_METRICS]
    rows = [[variant_name(*cvar)] + [_cell(*versus(R, cvar, m)) for m, _label in VERSUS_METRICS]
            for cvar in classical]
    return md_table(header, rows)


def _names(variants) -> str:
    return ', '.join(variant_name(*v) for v in variants) or 'none'


def classical_text(R: Results) -> str:
    """Plainly: which classical estimators the best learned model beats, where, and where it
    loses (F_n and F_t, every condition), and how close it comes to the known-parameter floor."""
    classical = [v for v in R.variants(CLASSICAL) if v[0] != FLOOR]
    if not classical:
        return ''
    out = []
    for metric, label in (('mae_f_n', 'F_n'), ('mae_f_t', 'F_t')):
        always, never, mixed = [], [], []
        for cvar in classical:
            wins, losses = versus(R, cvar, metric)
            if not wins and not losses:
                continue
            (always if not losses else never if not wins else mixed).append((cvar, wins))
        parts = []
        if always:
            parts.append(f'beats {_names(v for v, _w in always)} in every condition')
        if never:
            parts.append(f'loses to {_names(v for v, _w in never)} in every condition')
        parts += [f'against {variant_name(*v)} wins only in ' + ', '.join(_short(c) for c in w)
                  for v, w in mixed]
        if parts:
            out.append(f'on {label} the best learned model of each condition ' + '; '.join(parts))
    floor = [(cond, best_learned(R, cond, 'mae_f_n'), R.ms(cond, FLOOR, 'none', 'mae_f_n')[0])
             for cond in summary_conditions(R)]
    floor = [f'{_short(c)}: {fmt(b[0])} N against {fmt(f)} N' for c, b, f in floor
             if b[1] is not None and math.isfinite(f)]
    text = 'Where a learned model wins and where it loses: ' + '. And '.join(out) + '.'
    if not out:
        text = 'Where a learned model wins and where it loses: no condition holds both.'
    if floor:
        text += (' The known-parameter simulation is the floor (best learned F_n MAE against it: '
                 + '; '.join(floor) + ').')
    return text
