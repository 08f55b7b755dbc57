"""Prior-data conflict check of the observer: the learned prior re-centred once when the first
contact contradicts it (ROS-free, python; part of observer.ekf.ContactEKF).

A learned prior c_hat(e) that misses by several of its own sd (a material off the table's
c_n-k trend: validation outside_7, c_hat 4.25x c_n, 4.8 prior sd) is left within a few samples of
contact, but the filtered estimate keeps a memory of the far start: on
multisine12/outside_7/s0.02/none every start within 30 % of c_n reached 1.5 % from 2 s after
contact, the learned prior 2.6 % (2.9 % at worst later), and the UKF with the same prior 2.5 %:
the EKF's linearisation is not the cause, the first transient filtered from the wrong damping
is. The check (`PriorCheck`):

- anchor: while theta has learned nothing yet (sd(theta1) >= `onset_ratio` of its prior sd), a
  copy of the filter's state every `anchor_every` s of stream time, and the updates since it;
- onset: the first update after which sd(theta1) < onset_ratio x its prior sd;
- `window` s after the onset, once per reset: if some theta_j is more than `k_sd` of its prior
  sd from its prior mean, the prior is re-centred on theta (the same spread), the filter goes back
  to the anchor (theta rows of P reset to the prior, uncorrelated) and filters the kept updates
  again; the estimate of the newest update is returned. Otherwise the check ends and nothing
  changes (a prior that fits is never touched).

It is empirical Bayes (the prior's mean taken from the data it then meets), done once, so that
the estimate from then on is the one a prior centred near the truth would give. window 0.5 s and
k_sd 1 were chosen on the validation set (config/observer_val.yaml; k_sd 2 until 2026-12-24, 0.5
tried: docs/results/observer_val/prior_sweep.md). Cost: one state
copy per anchor, and once per reset a rerun of at most anchor_every + window s of updates (at
1 kHz and the defaults about 750 updates, tens of ms, once).
"""
import copy
import math

# the threshold in prior sd (ContactEKF, the node's prior_check_sd, the evaluation config)
K_SD = 1.0
# the filter state that a rerun restores (ContactEKF attributes; R is adapter.R, copied together)
STATE_KEYS = ('x', 'P', 'R', 'adapter', 'warm', '_force', '_t_since_reset', '_qth_step', 'qa',
              'qz', 'qth', 'v_excite', 'resets', 'phi')


class PriorCheck:
    """The check of one filter (see the module docstring); window None: off."""

    def __init__(self, window=0.5, k_sd: float = K_SD, anchor_every: float = 0.25,
                 onset_ratio: float = 0.9):
        self.window = None if window is None else float(window)
        self.k_sd, self.anchor_every = float(k_sd), float(anchor_every)
        self.onset_ratio = float(onset_ratio)
        for name, val in (('window', self.window), ('k_sd', self.k_sd),
                          ('anchor_every', self.anchor_every)):
            if val is not None and not (math.isfinite(val) and val > 0):
                raise ValueError(f'PriorCheck: {name} must be finite and > 0, got {val}')
        if not 0.0 < self.onset_ratio < 1.0:
            raise ValueError(f'PriorCheck: onset_ratio must be in (0, 1), got {onset_ratio}')
        self.recentred = 0       # how many times the prior was re-centred (diagnostics)
        self.last_distance = math.nan
        self.start()

    def start(self) -> None:
        """A reset: arm the check (a filter's reset() calls it)."""
        self.armed = self.window is not None
        self.anchor = None
        self.samples = []
        self.clock = self.t_anchor = 0.0
        self.t_onset = None
        self.theta_var = None    # theta's prior variances (ekf.prior_variances), at the first record

    def record(self, ekf, dt: float, f_prev: float, f_now: float, y) -> None:
        """Before ekf's update of (dt, f_prev, f_now, y); skipped while its warm-up is pending."""
        if not self.armed or ekf.warm.n > 0:
            return
        if self.theta_var is None:
            self.theta_var = ekf.prior_variances()[3:]
        if self.t_onset is None and (self.anchor is None or self.clock - self.t_anchor >= self.anchor_every):
            self.anchor = copy.deepcopy({k: v for k, v in vars(ekf).items() if k in STATE_KEYS})
            self.samples, self.t_anchor = [], self.clock
        self.clock += dt
        self.samples.append((dt, f_prev, f_now, list(y)))

    def due(self, ekf) -> bool:
        """After ekf's update: True when the prior is to be re-centred (then call `rerun`)."""
        if not self.armed or self.anchor is None:
            return False
        if self.t_onset is None:
            if ekf.P[3][3] < self.onset_ratio ** 2 * self.theta_var[0]:
                self.t_onset = self.clock
            return False
        if self.clock - self.t_onset < self.window - 1e-12:
            return False
        self.last_distance = max(abs(a - b) / math.sqrt(v)
                                 for a, b, v in zip(ekf.x[3:], ekf.theta0, self.theta_var))
        if self.last_distance > self.k_sd:
            return True
        self.armed, self.anchor, self.samples = False, None, []
        return False

    def rerun(self, ekf):
        """Re-centre ekf's prior on its theta, go back to the anchor, filter the kept updates
        again; returns the estimate of the newest."""
        theta = list(ekf.x[3:])
        anchor, samples = self.anchor, self.samples
        self.armed, self.anchor, self.samples = False, None, []
        vars(ekf).update(anchor)
        ekf.theta0 = theta
        for a in range(3, ekf.n):
            ekf.x[a] = theta[a - 3]
            for b in range(ekf.n):
                ekf.P[a][b] = ekf.P[b][a] = 0.0
            ekf.P[a][a] = self.theta_var[a - 3]
        self.recentred += 1
        est = ekf.outputs()
        for dt, f_prev, f_now, y in samples:
            est = ekf.update(dt, f_prev, f_now, y)
        return est
