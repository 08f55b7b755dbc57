"""The issue's targets for the observer, checked on evaluation rows (observer.evaluation.case_row).

Each target: a per-case value (lower is better), a limit, the cases it applies to; the verdict
is PASS when every case is within the limit. Where the floor (the EKF with the true process
model: c_n and the data world's effect; for the damping target the same model adapting what the
learned observer adapts, from the truth) is itself above the limit on a failing case, that is
said beside: the target is then not reachable by any observer with this measurement model.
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


def _get(key):
    return lambda r: r.get(key)


def _ratio(a, b):
    return lambda r: (r[a] / r[b]) if r.get(a) is not None and r.get(b) else None


ALL = lambda r: True          # noqa: E731
LUGRE = lambda r: r['world'] == 'none'          # noqa: E731
EFFECT = lambda r: r['world'] != 'none'         # noqa: E731

TARGETS = (
    Target('fn_raw', 'F_n MAE <= 0.15x raw k*delta_meas, every case, z unmeasured',
           _get('learned_fn'), 0.15, ALL, _get('ekf_true_c_fn')),
    Target('ft_raw', 'F_t MAE <= 0.3x raw sigma0*z_meas, z unmeasured', _get('learned_ft'), 0.3,
           ALL, _get('ekf_true_c_ft')),
    Target('damping', 'damping estimate within 2 % from 2 s after contact, every material',
           _get('learned_cmax'), 0.02, ALL, _get('ekf_true_adapt_cmax'), True),
    Target('vs_ekf_lugre', 'learned F_n MAE <= 1.1x the classical LuGre EKF, LuGre data',
           _ratio('learned_fn_mae', 'ekf_lugre_fn_mae'), 1.1, LUGRE),
    Target('vs_ekf_effect', 'learned F_n MAE <= 0.5x the classical LuGre EKF, effect on',
           _ratio('learned_fn_mae', 'ekf_lugre_fn_mae'), 0.5, EFFECT),
    Target('vs_ls_effect', 'learned F_n MAE <= 0.5x the least-squares fit + simulation, effect on',
           _ratio('learned_fn_mae', 'ls_sim_fn_mae'), 0.5, EFFECT),
)
# What the issue measured for the classical LuGre EKF (the floor to beat), for comparison.
CLASSICAL_BAR = {'fn': (0.05, 0.13), 'ft': (0.07, 0.19), 'c_2s': 0.01}


def check(target: Target, rows: List[dict], where: Callable[[dict], bool] = ALL) -> dict:
    vals = [(target.value(r), r) for r in rows if target.applies(r) and where(r)]
    vals = [(v, r) for v, r in vals if v is not None and not math.isnan(v)]
    if not vals:
        return {'key': target.key, 'n': 0, 'verdict': 'n/a'}
    worst_v, worst_r = max(vals, key=lambda p: p[0])
    fails = [(v, r) for v, r in vals if v > target.limit]
    out = {'key': target.key, 'text': target.text, 'limit': target.limit, 'n': len(vals),
           'n_pass': len(vals) - len(fails), 'worst': float(worst_v), 'worst_case': worst_r['case'],
           'median': float(np.median([v for v, _ in vals])),
           'verdict': 'PASS' if not fails else 'FAIL', 'percent': target.percent}
    if target.floor is not None and fails:
        floors = [target.floor(r) for _, r in fails]
        out['fails_floor_above_limit'] = int(sum(1 for f in floors if f is not None and f > target.limit))
        out['floor_worst_on_fails'] = float(max(f for f in floors if f is not None))
    if fails:
        kinds = {}
        for _, r in fails:
            label = f"{r['world']}/{'late' if r['late'] else r['kind']}"
            kinds[label] = kinds.get(label, 0) + 1
        out['fails_by'] = kinds
    return out


def check_all(rows: List[dict]) -> List[dict]:
    """Every target on all its cases, then per data world."""
    out = []
    for t in TARGETS:
        res = check(t, rows)
        res['by_world'] = {w: check(t, rows, lambda r, w=w: r['world'] == w)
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
