"""What the verdicts read and share: the `Evidence` (results index, paper values, rules,
condition groups), the `Verdict` record and the grading helpers."""
import math
from dataclasses import dataclass

import numpy as np

from contact_estimator.study.format import fmt_pct
from contact_estimator.study.paper import Paper
from contact_estimator.study.results import Results

PINN, PEN, HARD, DATA = ('pinn', 'paper'), ('pinn_penalty', 'paper'), ('pinn_hard', 'paper'), \
    ('data', 'none')


# ----------------------------------------------------------------------------- helpers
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


def grade_at_least(value, reproduced: float, partly: float) -> str:
    """Status of a claim whose measure must be large (mirror of grade_at_most)."""
    if not math.isfinite(value):
        return 'not measured'
    if value >= reproduced:
        return 'reproduced'
    return 'partly' if value > partly else 'refuted'


def median_gain(R, cond, base, cand, metric='mae_delta'):
    """Gain of the seed medians: robust to one seed whose model did not fit."""
    a = [x for x in R.values(cond, *base, metric).values() if math.isfinite(x)]
    b = [x for x in R.values(cond, *cand, metric).values() if math.isfinite(x)]
    if not a or not b:
        return float('nan')
    ma, mb = float(np.median(a)), float(np.median(b))
    return (ma - mb) / ma if ma else float('nan')


def pct(x) -> str:
    return fmt_pct(100 * x) if x is not None and math.isfinite(x) else '—'


def ppct(x, derived=True) -> str:
    """A paper percentage (already in %), * where derived from its tables."""
    return '—' if x is None else f'{x:.1f} %' + ('*' if derived else '')


@dataclass
class Verdict:
    """One claim of the paper, graded: status reproduced / partly / refuted / not measured."""
    claim: str
    status: str
    measured: str
    rule: str
    paper: str = '—'          # the paper's number, in a few words
    ours: str = '—'           # ours, the same measure
    text: str = ''


class Evidence:
    """The measured numbers the verdicts read: results index, paper values, verdict rules,
    condition groups."""

    def __init__(self, R: Results):
        self.R = R
        self.P = Paper(R.cfg)
        self.rules = R.cfg.get('verdict') or {}
        self.interp = [c for c in R.conditions if c[2] == 'interp'] or list(R.conditions)
        self.extrap = [c for c in R.conditions if c[2] == 'extrap']
        self.sparse = [c for c in self.interp if c[0] == 'sparse']

    def rule(self, key: str, default: float) -> float:
        return float(self.rules.get(key, default))

    def gain(self, conds, variant, base=DATA, metric='mae_delta') -> float:
        return mean_of([ratio_gain(self.R, c, base, variant, metric) for c in conds])

    def density_gains(self, variant, fn=ratio_gain) -> dict:
        return {d: mean_of([fn(self.R, c, DATA, variant) for c in self.interp if c[0] == d])
                for d in ('dense', 'sparse')}

    def physics_variants(self, paper_only=True):
        return [v for v in self.R.variants() if v[0] != 'data' and (v[1] == 'paper' or not paper_only)]
