"""The issue's targets for the observer, checked on evaluation rows (observer.evaluation.case_row).

Each target: a per-case value (lower is better), a limit, the cases it applies to; the verdict
is PASS when every case is within the limit. Where the floor (the EKF with the true process
model: c_n and the data world's effect; for the damping target the same model adapting what the
learned observer adapts, from the truth) is itself above the limit on a failing case, that is
said beside: the target is then not reachable by any observer with this measurement model (e.g. a
filter started mid-contact cannot know z0, which enters neither delta nor v; a Hunt-Crossley
lambda*delta*v on a push of nearly constant delta reads as damping).

F_n and F_t have a second floor, `floor_adapt`: the same true process model adapting what the
learned observer adapts, started at the truth (the damping target's floor). An observer of a new
material has to identify the damping online, and on a staircase F_t with z unmeasured hangs on it:
measured on the three step failures of both sets (2026-12-24), the true-c EKF gives 0.02-0.17x
raw with c at the truth, 0.54-0.89x with c pinned 0.1 % low, 0.25-0.78x 0.1 % high and 1.0-2.4x
0.3 % off; every adapting filter tried (this EKF, its full update, the UKF), started at the truth,
stays at 0.32-0.76x, with c within 0.19-0.34 % from 2.5 s. The comparisons between two
estimators (learned against the classical EKF or the LS fit) have it too, as the same ratio of the
adapting true model: on the validation set's multisine04/outside_6/s0.01/hunt_crossley the learned
F_n is 0.684x the classical EKF's, the adapting true model 0.667x (the learned at 1.03x of it);
where the true model identifying the damping online does not reach the bar, no observer that has
to identify it does.

Two verdicts, both reported: `verdict` is the strict one (every case within the limit);
`verdict_reachable` is PASS when every failing case is floor-limited (a floor above the limit
and the learned observer within `floor_tol`, 1.1, the issue's own "within 1.1x" tolerance, of it)
or, for the comparisons between two estimators, negligible: the learned F_n error itself at most
`negligible` (config/observer_eval.yaml, default 0.01) of the raw error, where a ratio of two
errors that small compares noise draws (e.g. 0.0011x against 0.0006x raw on a slow ramp, where
the same filter started at the true damping does worse than started 30 % off). Any other failure
is the observer's own and fails both verdicts.
"""
import math
from dataclasses import dataclass
from typing import Callable, List, Optional

import numpy as np


@dataclass(frozen=True)
class Target:
    key: str
    text: str
    value: Callable[[dict], Optional[float]]
    limit: float
    applies: Callable[[dict], bool]
    floor: Optional[Callable[[dict], Optional[float]]] = None
    percent: bool = False
    floor_adapt: Optional[Callable[[dict], Optional[float]]] = None   # true model, adapting (above)
    floor_tol: float = 1.1
    size: Optional[Callable[[dict], Optional[float]]] = None   # learned error / raw (comparisons)


def excused(target: Target, value: float, row: dict, negligible: float) -> bool:
    """A failing case that does not count against the reachable verdict: at the floor, or a
    comparison whose learned error is below `negligible` of the raw error."""
    size = target.size(row) if target.size is not None else None
    return at_floor(target, value, row) or (size is not None and size <= negligible)


def at_floor(target: Target, value: float, row: dict) -> bool:
    """A failing case that the true process model does not bring within the limit either: a floor
    (pinned, or adapting as the learned observer does) is above it and the learned observer
    within floor_tol of that floor."""
    for floor in (target.floor, target.floor_adapt):
        f = floor(row) if floor is not None else None
        if f is not None and not math.isnan(f) and f > target.limit and value <= target.floor_tol * f:
            return True
    return False


def _get(key):
    return lambda r: r.get(key)


def _ratio(a, b):
    return lambda r: (r[a] / r[b]) if r.get(a) is not None and r.get(b) else None


ALL = lambda r: True          # noqa: E731
LUGRE = lambda r: r['world'] == 'none'          # noqa: E731
EFFECT = lambda r: r['world'] != 'none'         # noqa: E731

TARGETS = (
    Target('fn_raw', 'F_n MAE <= 0.15x raw k*delta_meas, every case, z unmeasured',
           _get('learned_fn'), 0.15, ALL, _get('ekf_true_c_fn'), floor_adapt=_get('ekf_true_adapt_fn')),
    Target('ft_raw', 'F_t MAE <= 0.3x raw sigma0*z_meas, z unmeasured', _get('learned_ft'), 0.3,
           ALL, _get('ekf_true_c_ft'), floor_adapt=_get('ekf_true_adapt_ft')),
    Target('damping', 'damping estimate within 2 % from 2 s after contact, every material',
           _get('learned_cmax'), 0.02, ALL, _get('ekf_true_adapt_cmax'), True),
    Target('vs_ekf_lugre', 'learned F_n MAE <= 1.1x the classical LuGre EKF, LuGre data',
           _ratio('learned_fn_mae', 'ekf_lugre_fn_mae'), 1.1, LUGRE, size=_get('learned_fn'),
           floor_adapt=_ratio('ekf_true_adapt_fn_mae', 'ekf_lugre_fn_mae')),
    Target('vs_ekf_effect', 'learned F_n MAE <= 0.5x the classical LuGre EKF, effect on',
           _ratio('learned_fn_mae', 'ekf_lugre_fn_mae'), 0.5, EFFECT, size=_get('learned_fn'),
           floor_adapt=_ratio('ekf_true_adapt_fn_mae', 'ekf_lugre_fn_mae')),
    Target('vs_ls_effect', 'learned F_n MAE <= 0.5x the least-squares fit + simulation, effect on',
           _ratio('learned_fn_mae', 'ls_sim_fn_mae'), 0.5, EFFECT, size=_get('learned_fn'),
           floor_adapt=_ratio('ekf_true_adapt_fn_mae', 'ls_sim_fn_mae')),
)
# The first three bars again for the learned observer as the node runs it by default: the noise
# not given but estimated online (evaluation's `learned_auto`). Their adapting floor is the true
# model adapting the same parameters with the noise estimated the same way (`ekf_true_adapt_auto`,
# since 2026-12-24; before, the noise-given one): an observer that has to learn the noise is held
# to what the true model does with the same knowledge. The pinned floor stays the noise-given one.
_AUTO = {'fn_raw': 'fn', 'ft_raw': 'ft', 'damping': 'cmax'}


def _auto(t: Target) -> Target:
    part = _AUTO[t.key]
    floor_auto = _get(f'ekf_true_adapt_auto_{part}')
    floor, floor_adapt = (floor_auto, None) if t.key == 'damping' else (t.floor, floor_auto)
    return Target(f'{t.key}_auto', f'{t.text}; noise estimated (the node default)', _get(f'learned_auto_{part}'),
                  t.limit, t.applies, floor, t.percent, floor_adapt=floor_adapt)


TARGETS += tuple(_auto(t) for t in TARGETS if t.key in _AUTO)
# What the issue measured for the classical LuGre EKF (the floor to beat), for comparison.
CLASSICAL_BAR = {'fn': (0.05, 0.13), 'ft': (0.07, 0.19), 'c_2s': 0.01}


NEGLIGIBLE = 0.01


def check(target: Target, rows: List[dict], where: Callable[[dict], bool] = ALL,
          negligible: float = NEGLIGIBLE) -> dict:
    vals = [(target.value(r), r) for r in rows if target.applies(r) and where(r)]
    vals = [(v, r) for v, r in vals if v is not None and not math.isnan(v)]
    if not vals:
        return {'key': target.key, 'n': 0, 'verdict': 'n/a', 'verdict_reachable': 'n/a'}
    worst_v, worst_r = max(vals, key=lambda p: p[0])
    fails = [(v, r) for v, r in vals if v > target.limit]
    out = {'key': target.key, 'text': target.text, 'limit': target.limit, 'n': len(vals),
           'n_pass': len(vals) - len(fails), 'worst': float(worst_v), 'worst_case': worst_r['case'],
           'median': float(np.median([v for v, _ in vals])),
           'verdict': 'PASS' if not fails else 'FAIL', 'percent': target.percent}
    own = [(v, r) for v, r in fails if not excused(target, v, r, negligible)]
    out['n_own_fails'] = len(own)
    out['verdict_reachable'] = 'PASS' if not own else 'FAIL'
    if own:
        out['own_fails'] = sorted(r['case'] for _, r in own)
    for name, floor in (('floor', target.floor), ('floor_adapt', target.floor_adapt)):
        floors = [floor(r) for _, r in fails] if floor is not None else []
        floors = [f for f in floors if f is not None and not math.isnan(f)]
        if floors:
            out[f'fails_{name}_above_limit'] = int(sum(1 for f in floors if f > target.limit))
            out[f'{name}_worst_on_fails'] = float(max(floors))
    if fails:
        kinds = {}
        for _, r in fails:
            label = f"{r['world']}/{'late' if r['late'] else r['kind']}"
            kinds[label] = kinds.get(label, 0) + 1
        out['fails_by'] = kinds
    return out


def check_all(rows: List[dict], negligible: float = NEGLIGIBLE) -> List[dict]:
    """Every target on all its cases, then per data world."""
    out = []
    for t in TARGETS:
        res = check(t, rows, negligible=negligible)
        res['by_world'] = {w: check(t, rows, lambda r, w=w: r['world'] == w, negligible)
                           for w in sorted({r['world'] for r in rows})}
        out.append(res)
    return out


def classical_bar(rows: List[dict]) -> dict:
    """The classical LuGre EKF on LuGre data (not late), against what the issue measured."""
    sel = [r for r in rows if r['world'] == 'none' and not r['late']]
    if not sel:
        return {}
    fn = np.array([r['ekf_lugre_fn'] for r in sel])
    ft = np.array([r['ekf_lugre_ft'] for r in sel])
    c2 = np.array([r['ekf_lugre_c2'] for r in sel])
    return {'n': len(sel), 'fn_median': float(np.median(fn)), 'fn_worst': float(fn.max()),
            'ft_median': float(np.median(ft)), 'ft_worst': float(ft.max()),
            'c_at_2s_worst': float(c2.max()), 'c_at_2s_within_1pct': int(np.sum(c2 <= 0.01)),
            'issue_bar': CLASSICAL_BAR}
