"""The paper's claims, graded from the measured numbers against the paper's own numbers; fit
diagnostics.

Each verdict names the claim (the abstract's headline numbers and the sections' bands), the
paper's number, ours, the status (reproduced / partly / refuted / not measured) and the rule
(thresholds from the study config's `verdict` section): the accuracy claims in
study.verdicts_accuracy, the generalisation claims in study.verdicts_transfer.
"""
import math
from typing import List

from contact_estimator.study.evidence import Evidence, Verdict
from contact_estimator.study.format import cond_name, fmt, md_table, variant_name
from contact_estimator.study.results import Results
from contact_estimator.study.verdicts_accuracy import (
    verdict_force,
    verdict_hard,
    verdict_penalty,
    verdict_sparse,
)
from contact_estimator.study.verdicts_transfer import (
    verdict_extrap,
    verdict_ude,
    verdict_zero_shot,
    verdict_zero_shot_gain,
)

__all__ = ['Verdict', 'diagnostics', 'verdict_section', 'verdict_summary', 'verdicts']


# ----------------------------------------------------------------------------- all
def verdicts(R: Results) -> List[Verdict]:
    """The paper's claims, each graded from the measured numbers."""
    ev = Evidence(R)
    claims = ev.P.claims()
    claims.setdefault('hard', 'hard constraints are less stable than the soft penalty under sparse '
                      'supervision (the paper\'s reason for the penalty, §2.3.3)')
    graders = (verdict_sparse, verdict_force, verdict_penalty, verdict_hard,
               verdict_zero_shot_gain, verdict_zero_shot, verdict_extrap, verdict_ude)
    out = [grade(ev) for grade in graders]
    for item in out:
        item.text = claims.get(item.claim, item.claim)
    return out


def verdict_section(R: Results) -> str:
    lines = []
    for i, item in enumerate(verdicts(R), 1):
        lines.append(f'{i}. **{item.text}** — **{item.status}**.  \n'
                     f'   Measured: {item.measured}.' + (f'  \n   Rule: {item.rule}.' if item.rule else ''))
    return '\n'.join(lines)


def verdict_summary(R: Results) -> str:
    """One line per claim: the paper's number, ours, the status."""
    rows = [[str(i), item.text, item.paper, item.ours, f'**{item.status}**']
            for i, item in enumerate(verdicts(R), 1)]
    return md_table(['#', 'claim (paper)', 'paper', 'here', 'verdict'], rows)


# ----------------------------------------------------------------------------- diagnostics
def diagnostics(R: Results, threshold: float = 0.5) -> str:
    """Models that barely fit: regular nMAE δ above `threshold` (1.0 = the error of predicting the
    material's mean δ for every sample, roughly), checked per seed (a seed mean can hide one
    failed seed)."""
    rows = []
    for cond in R.conditions:
        if cond[2] != 'interp':       # extrapolation errors are Table 3's subject, not a fit failure
            continue
        for var in R.variants(('data', 'pinn', 'pinn_penalty', 'pinn_hard', 'ude')):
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
