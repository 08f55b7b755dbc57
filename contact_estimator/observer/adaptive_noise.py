"""Measurement noise learned online (adaptive R), one scalar channel at a time.

Each sequential scalar update of the EKF hands over its innovation nu, the channel's predicted
variance p_prior (so S = p_prior + R), the post-fit residual and the posterior variance. Two
estimators of R, both unbiased while the filter is consistent:
- 'innovation' (default; Mehra's covariance matching): R ~ E[nu^2] - p_prior, floored at 0;
- 'residual' (before 2026-12-24): R ~ E[res^2] + p_post.
The running mean is a weighted, bias-corrected one. An innovation weighs w = (R / S)^2, its
information on R relative to a sample with p_prior = 0 (Var(nu^2) = 2 S^2); the residual estimator
weighs every sample 1. Sample n enters with max(w dt / tau, w / (W + g + w)), W the weight seen
so far and g = guess_weight (GUESS_WEIGHT) the samples the start guess weighs; once W passes
tau / dt it is an exponential mean over tau.
- The weight (2026-12-24): after a reset and at a contact onset p_prior is 100-5000x R on the
  evaluation streams. Weighed as one sample each, those innovations had set the v noise at 2.5x
  the truth after the warm-up of ramp02/material_7/s0.02/quadratic when it started from the truth
  (13x from the guess, with Q and v_excite tied to it and coming down over 10 s; damping 2.17 % off
  against 0.31 % with the noise given). Weighed (g = 1): 0.91x, and 0.41 %.
- The guess at 0.3 of a sample, not 1 (2026-12-24): an overestimated guess (the v guess is 0.2-94x
  the true noise on the validation set) otherwise stays in the mean for seconds (from 16x, still
  1.5x at 2 s on ramp01/material_5/s0.02). Validation set (312 cases, learned observer, damping
  within 2 % / F_t <= 0.3x raw): noise given 301 / 310; unweighted with the guess as one sample
  299 / 310; weighted, g = 1: 300 / 310; g = 0.3: 301 / 310 (median damping error 0.55 %, F_t 99th
  percentile 0.284x raw); g = 0.1: 301 / 310 (0.52 %, 0.291x, nearer the F_t bar). Re-tying Q to R
  every 100 samples after the warm-up changed nothing (301 / 310).
- Before it (the guess as one sample, unweighted), measured on the validation set: from an
  underestimate both estimators come up within 5-10 samples; from an overestimate the residual
  estimator, with p_post in it, comes down slowly (multisine13/outside_8/s0.01, the v guess 94x
  the noise: still 10x after 200 samples; the innovation estimator 1.1x after 100).

Until R settles, the filter follows the noise of an underestimated channel, and the unmeasured z
integrates the velocity that follows it; at rest z keeps that error until motion (validation set,
multisine14/material_1/s0.02: the v guess 0.17x the noise, F_t 0.76x raw against 0.058x with the
noise given, all of it accrued in the first 0.2 s). So the EKF filters its first `warmup`
samples once more, from the first, with the R learned from them (`rerun_warmup`).

The node's default (noise estimated) against the noise given, learned observer, whole sets:
validation (312 cases) F_t <= 0.3x raw 310 (given 310; before the weighted mean 310; innovation
without the warm-up 304; residual without 303; all as before 2026-12-24, the delta guess at
0.1 %: 241), damping within 2 % 301 (301; 299; 297; 297; 243), F_n <= 0.15x raw 312 in each;
warm-up 30 or 60 alike. Held-out evaluation (324): F_t 313 (given 313), damping 307 (306; before
the weighted mean 305), F_n 324 (324).
"""
from typing import Sequence

ESTIMATORS = ('innovation', 'residual')
GUESS_WEIGHT = 0.3          # samples the start guess weighs (module docstring)


class NoiseAdapter:
    """Adaptive R of the measured channels (R[j] is the variance of channel j)."""

    def __init__(self, r0: Sequence[float], tau: float = 2.0, estimator: str = 'innovation',
                 guess_weight: float = GUESS_WEIGHT):
        if estimator not in ESTIMATORS:
            raise ValueError(f'noise estimator must be one of {ESTIMATORS}, got {estimator!r}')
        if not tau > 0:
            raise ValueError(f'tau_R must be > 0, got {tau!r}')
        if not guess_weight > 0:
            raise ValueError(f'noise guess_weight must be > 0 (samples), got {guess_weight!r}')
        self.R = [float(r) for r in r0]
        self.floor = [1e-6 * r for r in self.R]
        self.tau = float(tau)
        self.guess_weight = float(guess_weight)
        self.innovation = estimator == 'innovation'
        self.n = [0] * len(self.R)               # samples seen, and their weight in all
        self.n_eff = [0.0] * len(self.R)

    def update(self, j: int, dt: float, nu: float, p_prior: float, res: float, p_post: float) -> None:
        r = self.R[j]
        if self.innovation:
            est = max(nu * nu - p_prior, 0.0)
            w = (r / (p_prior + r)) ** 2         # the sample's information on R, relative
        else:
            est, w = res * res + p_post, 1.0
        beta = min(1.0, max(w * dt / self.tau, w / (self.n_eff[j] + self.guess_weight + w)))
        self.n[j] += 1
        self.n_eff[j] += w
        self.R[j] = max((1.0 - beta) * r + beta * est, self.floor[j])


class Warmup:
    """The first `n` updates after a filter's reset (dt, f_prev, f_now, y), kept to filter them
    once more with the R learned from them (`rerun_warmup`); n = 0: no warm-up."""

    def __init__(self, n: int):
        self.n = max(0, int(n))
        self.samples = []        # the first entry is the reset's measurement alone
        self.theta = None        # theta when the first update came (a restart may keep it)

    def start(self, y) -> None:
        """A reset from measurement y; None (a reset to an explicit state): nothing to rerun."""
        if self.n > 0:
            self.samples = [(None, None, None, list(y))] if y is not None else []

    def record(self, x, dt: float, f_prev: float, f_now: float, y) -> None:
        """Before an update; x: the filter's state (its theta from index 3 on)."""
        if self.n > 0 and self.samples:
            if len(self.samples) == 1:
                self.theta = list(x[3:])
            self.samples.append((dt, f_prev, f_now, list(y)))

    @property
    def due(self) -> bool:
        return self.n > 0 and len(self.samples) > self.n

    def take(self):
        """The kept samples and theta; the warm-up ends (once per filter)."""
        samples, self.samples, self.n = self.samples, [], 0
        return samples, self.theta


def rerun_warmup(ekf):
    """Filter the warm-up samples of `ekf` (a ContactEKF; `ekf.warm`, a Warmup) again from their
    first, once, with the R learned so far (held during the rerun; Q and v_excite follow it, as
    for a filter given that R); returns the estimate of the newest sample."""
    samples, theta = ekf.warm.take()
    adaptive, ekf.adaptive_R = ekf.adaptive_R, False
    try:
        ekf.tie_process_noise()
        ekf.reset(samples[0][3])
        ekf.x[3:] = theta
        est = None
        for dt, f_prev, f_now, y in samples[1:]:
            est = ekf.update(dt, f_prev, f_now, y)
    finally:
        ekf.adaptive_R = adaptive
    return est
