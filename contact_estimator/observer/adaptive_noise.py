"""Measurement noise learned online (adaptive R), one scalar channel at a time.

Each sequential scalar update of the EKF hands over its innovation nu, the channel's predicted
variance p_prior (so S = p_prior + R), the post-fit residual and the posterior variance. Two
estimators of R, both unbiased while the filter is consistent:
- 'innovation' (default; Mehra's covariance matching): R ~ E[nu^2] - p_prior, floored at 0;
- 'residual' (before 2026-12-24): R ~ E[res^2] + p_post.
The running mean is bias-corrected: sample n weighs max(dt / tau, 1 / (n + 1)), so the start
guess counts as one sample, not as tau seconds of data, and after tau / dt samples it is an
exponential mean over tau. Measured on the validation set (config/observer_val.yaml; the learned
observer, R starting from observer.process.initial_noise_guess): from an underestimate both come
up within 5-10 samples; from an overestimate the residual estimator, with p_post in it, comes
down slowly (multisine13/outside_8/s0.01, the v guess 94x the noise: still 10x after 200
samples; the innovation estimator 1.1x after 100), the innovation estimator at worst as 1/n
(outside_7, the delta guess 13x: about 1.7x after 200).

Until R settles, the filter follows the noise of an underestimated channel, and the unmeasured z
integrates the velocity that follows it; at rest z keeps that error until motion (validation set,
multisine14/material_1/s0.02: the v guess 0.17x the noise, F_t 0.76x raw against 0.058x with the
noise given, all of it accrued in the first 0.2 s). So the EKF filters its first `warmup`
samples once more, from the first, with the R learned from them (`rerun_warmup`).

The node's default (noise estimated) against the noise given, learned observer, whole sets:
validation (312 cases) F_t <= 0.3x raw 310 (given 310; innovation without the warm-up 304;
residual without 303; all as before 2026-12-24, the delta guess at 0.1 %: 241), damping within
2 % 299 (301; 297; 297; 243), F_n <= 0.15x raw 312 in each; warm-up 30 or 60 alike. Held-out
evaluation (324): F_t 313 (313), damping 305 (306), F_n 324 (324).
"""
from typing import Sequence

ESTIMATORS = ('innovation', 'residual')


class NoiseAdapter:
    """Adaptive R of the measured channels (R[j] is the variance of channel j)."""

    def __init__(self, r0: Sequence[float], tau: float = 2.0, estimator: str = 'innovation'):
        if estimator not in ESTIMATORS:
            raise ValueError(f'noise estimator must be one of {ESTIMATORS}, got {estimator!r}')
        if not tau > 0:
            raise ValueError(f'tau_R must be > 0, got {tau!r}')
        self.R = [float(r) for r in r0]
        self.floor = [1e-6 * r for r in self.R]
        self.tau = float(tau)
        self.innovation = estimator == 'innovation'
        self.n = [0] * len(self.R)

    def update(self, j: int, dt: float, nu: float, p_prior: float, res: float, p_post: float) -> None:
        if self.innovation:
            est = max(nu * nu - p_prior, 0.0)
        else:
            est = res * res + p_post
        beta = min(1.0, max(dt / self.tau, 1.0 / (self.n[j] + 2.0)))
        self.n[j] += 1
        self.R[j] = max((1.0 - beta) * self.R[j] + beta * est, self.floor[j])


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

    def record(self, theta, dt: float, f_prev: float, f_now: float, y) -> None:
        if self.n > 0 and self.samples:
            if len(self.samples) == 1:
                self.theta = list(theta)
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
