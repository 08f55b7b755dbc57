"""Online contact observer: an extended Kalman filter (ROS-free, python floats, no torch).

State x = (delta, v, z, theta1[, theta2]) with the process model of observer.process (the learned
dynamics, or the classical LuGre model) and F_ext as the known input; theta = log of the online
correction of the damping coefficient(s), a random walk (online identification). Outputs per
sample (`Estimate`): F_n = k delta and F_t = sigma0 z with their 1 sigma, the cone margin
mu |F_n| - |F_t| with its 1 sigma (linearised, with the delta-z covariance) and the probability
that the sample is admissible, Phi(margin / sigma), the damping estimate c = c_prior e^theta1 with
its 1 sigma (delta method), the NIS and the number of channels used.

Discretisation of one step dt (any dt: 1 kHz, 100 Hz, jitter):
- mean: (delta, v) by RK4 with n_sub substeps from the local eigenvalues of the (delta, v)
  Jacobian (|lambda h| <= lam_h_max = 0.5 for accuracy, lambda the fastest eigenvalue, oscillatory
  or overdamped; at most MAX_SUB), at the step's start and, for a
  model with an effect (nonlinear damping stiffens with |v|), again at its end state, the step
  redone with more substeps where the end needs them; z by the exact solution of its
  linear ODE for the substep's RK4 mean velocity (its displacement / h), split at a sign change
  of v on a quadratic velocity profile (stable for any v/v_s). lam_h_max 0.5 is the largest step
  whose open-loop z error stays below 0.1 % of v_s after a 100 N step up and down on every
  training material (0.29 % at 0.75, 0.07 % at 0.5, 0.01 % at 0.3; the prototype's trapezoid z
  mean at 0.75: 3.3 %): at 1 kHz that is one substep on every material of the table;
- covariance: P <- Phi P Phi^T + Q with Phi the exact Jacobian of that discrete map (tangent-
  linear RK4 and z step, carried along with the mean; a frozen-Jacobian exp(A dt) left c 2-14 %
  off on stiff materials in the prototype); Q from observer.process.ProcessNoise;
- F_ext between samples: observer.force.ForceInterpolator (causal cubic with a kink fallback).
Measurement: any subset of (delta, v, z), diagonal R (given, or adapted online:
observer.adaptive_noise), as sequential scalar updates (observer.covariance; exact for this
linear H; the sum of the scalar normalised innovations is the joint NIS). The theta rows take a
partial (Schmidt) update scaled by the excitation e = min(1, max(0, |v| - 3 sd(v)) / v_excite) of
the velocity beyond 3 sd of its own estimate (v_excite as for the random walk, ProcessNoise.excitation):
x_theta += e K_theta nu, P_theta,theta -= e (2 - e) K_theta K_theta^T S, the rest in full. This
is the Joseph-form covariance of the gain diag(1, 1, 1, e, ...) K, so P stays consistent for any
e. A linearised update reads the measured noise within which v lies as motion: at rest before
contact the full update had cut sd(theta1) from 0.30 to 0.10 (theta1-theta2 correlation -0.89;
the UKF: 0.16, -0.47), and the onset then drove the effect's scale to its bound (validation set,
step00/outside_8/s0.02/quadratic: c 133 % off; partial update 1.7 %). `excitation_update=False`
gives the full update. The gate reads v after this sample's v measurement (process.excited_share).
A prior the first contact contradicts is re-centred once (observer.prior_check; prior_check_sd=0:
off). Safeguards: |theta| <= log 20, a divergence guard (restart from the measurement, keeping
theta), a Huber-type gate in the first 0.2 s after a reset.
"""
import math
from typing import Optional, Sequence

import numpy as np

from contact_estimator.observer import covariance
from contact_estimator.observer.adaptive_noise import GUESS_WEIGHT, NoiseAdapter, Warmup, rerun_warmup
from contact_estimator.observer.estimate import ESTIMATE_FIELDS, Estimate, run_filter
from contact_estimator.observer.force import ForceInterpolator, z_split, z_step
from contact_estimator.observer.prior_check import K_SD, PriorCheck
from contact_estimator.observer.process import ProcessModel, ProcessNoise, excited_share

CHANNELS = ('delta', 'v', 'z')
MAX_SUB = 256
THETA_MAX = math.log(20.0)
__all__ = ['CHANNELS', 'ESTIMATE_FIELDS', 'ContactEKF', 'Estimate', 'run_filter']


class ContactEKF:
    """EKF on (delta, v, z, theta...); see the module docstring.

    channels: measured channels, a subset of CHANNELS (default delta and v; a bristle state is not
    measurable on hardware). noise_std: 1 sigma per measured channel (dict or sequence aligned
    with channels): the sensor's, or the initial guess when adaptive_R."""

    def __init__(self, model: ProcessModel, channels: Sequence[str] = ('delta', 'v'),
                 noise_std=None, noise: Optional[ProcessNoise] = None, adaptive_R: bool = False,
                 tau_R: float = 2.0, theta0=0.0, force_interp: str = 'cubic',
                 lam_h_max: float = 0.5, gate: Optional[float] = 3.0, gate_time: float = 0.2,
                 excitation_update: bool = True, noise_estimator: str = 'innovation',
                 warmup: int = 30, noise_guess_weight: float = GUESS_WEIGHT,
                 excitation_posterior: bool = True, prior_check_sd: float = K_SD):
        self.model = model
        self.channels = tuple(channels)
        unknown = [c for c in self.channels if c not in CHANNELS]
        if unknown or not self.channels or len(set(self.channels)) != len(self.channels):
            raise ValueError(f'channels must be distinct names of {CHANNELS}, got {self.channels}')
        self.idx = tuple(CHANNELS.index(c) for c in self.channels)
        if noise_std is None:
            raise ValueError('noise_std is required (the initial guess when adaptive_R)')
        if isinstance(noise_std, dict):
            noise_std = [noise_std[c] for c in self.channels]
        noise_std = [float(s) for s in noise_std]
        if len(noise_std) != len(self.channels) or not all(s > 0 and math.isfinite(s) for s in noise_std):
            raise ValueError('noise_std must give one finite value > 0 per measured channel')
        self.adaptive_R = bool(adaptive_R)
        self.adapter = NoiseAdapter([s * s for s in noise_std], tau_R, noise_estimator, noise_guess_weight)
        self.R = self.adapter.R                  # the adapter updates it in place
        self.warm = Warmup(warmup if self.adaptive_R else 0)
        self.noise = noise or ProcessNoise()
        self.tie_process_noise()
        self.p = model.n_params
        self.n = 3 + self.p
        self._propagate, self._downdate = covariance.for_states(self.n)     # the P algebra, unrolled
        th0 = [float(theta0)] * self.p if np.ndim(theta0) == 0 else [float(a) for a in theta0]
        if len(th0) != self.p:
            raise ValueError(f'theta0 needs {self.p} values')
        self.theta0 = th0
        self._force = ForceInterpolator(force_interp)
        self._state_dependent = model.has_effect     # nonlinear damping or a residual
        self.lam_h_max = float(lam_h_max)
        self.gate2 = None if gate is None else float(gate) ** 2
        self.gate_time = float(gate_time)
        self.excitation_update = bool(excitation_update)
        # the channel whose measurement the partial update's gate reads (None: the prediction)
        self._gate_v = self.channels.index('v') if excitation_posterior and 'v' in self.channels else None
        self.check = PriorCheck(k_sd=prior_check_sd) if prior_check_sd else PriorCheck(window=None)
        self.resets, self.x, self.P = 0, None, None
        self._t_since_reset = 0.0

    # --- initialisation --------------------------------------------------------------------
    def tie_process_noise(self):
        """Q and v_excite from the current R (ProcessNoise ties them to the measurement noise)."""
        ch, m = self.channels, self.model
        r_delta = math.sqrt(self.R[ch.index('delta')]) if 'delta' in ch else 1e-3 * m.f_ref / m.k
        r_v = math.sqrt(self.R[ch.index('v')]) if 'v' in ch else None
        self.qa, self.qz, self.qth = self.noise.densities(m, r_delta, r_v)
        self.v_excite, self._qth_step = self.noise.excitation_speed(r_delta, r_v), self.qth

    def prior_variances(self):
        m = self.model
        var = [(m.f_ref / m.k) ** 2, (m.f_ref / math.sqrt(m.k * m.mass)) ** 2, m.v_s ** 2,
               m.c_prior_std ** 2]
        return var + ([m.b_prior_std ** 2] if self.p == 2 else [])

    def reset(self, y=None, x0=None, P0_diag=None):
        """Start from a measurement y (aligned with channels) or an explicit x0; unmeasured delta
        and v start at 0 with a wide prior, z at 0 with variance v_s^2, theta at theta0."""
        x = [0.0, 0.0, 0.0] + list(self.theta0)
        var = self.prior_variances()
        if y is not None:
            for j, i in enumerate(self.idx):
                x[i] = float(y[j])
                var[i] = self.R[j]
        if x0 is not None:
            x = [float(a) for a in x0]
        if P0_diag is not None:
            var = [float(a) for a in P0_diag]
        if len(x) != self.n or len(var) != self.n:
            raise ValueError(f'reset: x0 and P0_diag need {self.n} values')
        self.x = x
        self.P = [[var[i] if i == j else 0.0 for j in range(self.n)] for i in range(self.n)]
        self._force.reset()
        self._t_since_reset = 0.0
        self.check.start()
        self.warm.start(y if x0 is None else None)       # the warm-up (adaptive_noise)

    # --- time update -----------------------------------------------------------------------
    def _rho(self):
        rho1 = math.exp(self.x[3])
        return rho1, (math.exp(self.x[4]) if self.p == 2 else rho1)

    def _n_sub(self, dt: float, a: float, b: float) -> int:
        disc = 0.25 * b * b + a
        # |lambda h| <= lam_h_max for the fastest mode, overdamped too (stability alone biased v)
        lam = math.sqrt(-a) if disc < 0 else 0.5 * abs(b) + math.sqrt(disc)
        ns = dt * lam / self.lam_h_max
        return MAX_SUB if ns >= MAX_SUB else max(1, int(math.ceil(ns)))

    def _substep(self, h, d, v, z, rho1, rho2, fa, fm, fb, T, first=None):
        """One RK4 substep of (delta, v) and the exact z step, with the tangent-linear map.

        T: the tangents (d delta, d v, d z) over the columns (delta0, v0, theta_a, theta_b), flat,
        then dz/dz0, where theta_a scales the linear damping g1 and theta_b the nonlinear part g2 (with
        one parameter the theta column is their sum, by linearity). The RK4 tangent map is
        T <- M T + N with M (2x2) and the theta forcings N built stage by stage from the stage
        Jacobians J_k = [[0, 1], [a_k, b_k]]: m_k = J_k (I + c_k h m_{k-1}), s_k = J_k (c_k h
        s_{k-1}) + (0, g_k); M = I + h/6 (m1 + 2 m2 + 2 m3 + m4), N likewise."""
        accel, h2, h6 = self.model.accel, 0.5 * h, h / 6.0
        k1, a, b, g1, g2 = first or accel(d, v, rho1, rho2, fa)
        m00, m01, m10, m11 = 0.0, 1.0, a, b
        pa0, pa1, pb0, pb1 = 0.0, g1, 0.0, g2
        M00, M01, M10, M11, Na0, Na1, Nb0, Nb1 = m00, m01, m10, m11, pa0, pa1, pb0, pb1
        v2 = v + h2 * k1
        # stage 2 at (d + h/2 v, v2), c = h/2, weight 2
        k2, a, b, g1, g2 = accel(d + h2 * v, v2, rho1, rho2, fm)
        x00, x01, x10, x11 = 1.0 + h2 * m00, h2 * m01, h2 * m10, 1.0 + h2 * m11
        m00, m01, m10, m11 = x10, x11, a * x00 + b * x10, a * x01 + b * x11
        pa0, pa1 = h2 * pa1, h2 * (a * pa0 + b * pa1) + g1
        pb0, pb1 = h2 * pb1, h2 * (a * pb0 + b * pb1) + g2
        M00, M01, M10, M11 = M00 + 2.0 * m00, M01 + 2.0 * m01, M10 + 2.0 * m10, M11 + 2.0 * m11
        Na0, Na1, Nb0, Nb1 = Na0 + 2.0 * pa0, Na1 + 2.0 * pa1, Nb0 + 2.0 * pb0, Nb1 + 2.0 * pb1
        v3 = v + h2 * k2
        # stage 3 at (d + h/2 v2, v3), c = h/2, weight 2
        k3, a, b, g1, g2 = accel(d + h2 * v2, v3, rho1, rho2, fm)
        x00, x01, x10, x11 = 1.0 + h2 * m00, h2 * m01, h2 * m10, 1.0 + h2 * m11
        m00, m01, m10, m11 = x10, x11, a * x00 + b * x10, a * x01 + b * x11
        pa0, pa1 = h2 * pa1, h2 * (a * pa0 + b * pa1) + g1
        pb0, pb1 = h2 * pb1, h2 * (a * pb0 + b * pb1) + g2
        M00, M01, M10, M11 = M00 + 2.0 * m00, M01 + 2.0 * m01, M10 + 2.0 * m10, M11 + 2.0 * m11
        Na0, Na1, Nb0, Nb1 = Na0 + 2.0 * pa0, Na1 + 2.0 * pa1, Nb0 + 2.0 * pb0, Nb1 + 2.0 * pb1
        v4 = v + h * k3
        # stage 4 at (d + h v3, v4), c = h, weight 1
        acc, a, b, g1, g2 = accel(d + h * v3, v4, rho1, rho2, fb)
        x00, x01, x10, x11 = 1.0 + h * m00, h * m01, h * m10, 1.0 + h * m11
        M00, M01 = M00 + x10, M01 + x11
        M10, M11 = M10 + a * x00 + b * x10, M11 + a * x01 + b * x11
        Na0, Na1 = Na0 + h * pa1, Na1 + h * (a * pa0 + b * pa1) + g1
        Nb0, Nb1 = Nb0 + h * pb1, Nb1 + h * (a * pb0 + b * pb1) + g2
        d_new = d + h6 * (v + 2.0 * v2 + 2.0 * v3 + v4)
        v_new = v + h6 * (k1 + 2.0 * k2 + 2.0 * k3 + acc)
        M00, M01, M10, M11 = 1.0 + h6 * M00, h6 * M01, h6 * M10, 1.0 + h6 * M11
        dd_d, dd_v, dd_a, dd_b, dv_d, dv_v, dv_a, dv_b, dz_d, dz_v, dz_a, dz_b, dz_z = T
        ed_d, ed_v = M00 * dd_d + M01 * dv_d, M00 * dd_v + M01 * dv_v
        ev_d, ev_v = M10 * dd_d + M11 * dv_d, M10 * dd_v + M11 * dv_v
        ed_a, ev_a = M00 * dd_a + M01 * dv_a + h6 * Na0, M10 * dd_a + M11 * dv_a + h6 * Na1
        ed_b, ev_b = M00 * dd_b + M01 * dv_b + h6 * Nb0, M10 * dd_b + M11 * dv_b + h6 * Nb1
        vs = self.model.v_s
        # z: the exact step for constant v at the substep's RK4 mean velocity (d_new - d) / h
        # (4th order in the displacement; the trapezoid (v + v_new) / 2 left the open-loop z 3 %
        # of v_s off after a step, 0.07 % now); split where v changes sign (force.z_split)
        vbar = (d_new - d) / h
        z_new, ez, dzv = z_step(z, vbar, h, vs)
        if v * v_new < 0.0:
            z_new = z_split(z, v, v_new, vbar, h, vs)
        hz = dzv / h
        return d_new, v_new, z_new, (
            ed_d, ed_v, ed_a, ed_b, ev_d, ev_v, ev_a, ev_b, ez * dz_d + hz * (ed_d - dd_d),
            ez * dz_v + hz * (ed_v - dd_v), ez * dz_a + hz * (ed_a - dd_a),
            ez * dz_b + hz * (ed_b - dd_b), ez * dz_z)

    def _steps(self, n_sub: int, dt: float, rho1: float, rho2: float, f0: float, q1: float, q2: float, first):
        """n_sub RK4 substeps over dt, F_ext = f0 + u (q1 + u q2) on u in [0, 1], from the current
        state and its accel `first` (stage 1): the end (delta, v, z) and the tangent-linear map T."""
        d, v, z = self.x[0], self.x[1], self.x[2]
        h = dt / n_sub
        T = (1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0)
        fa = f0
        for i in range(n_sub):
            u, w = (i + 0.5) / n_sub, (i + 1.0) / n_sub
            fb = f0 + w * (q1 + w * q2)
            d, v, z, T = self._substep(h, d, v, z, rho1, rho2, fa, f0 + u * (q1 + u * q2), fb, T, first)
            fa, first = fb, None
        return d, v, z, T

    def predict(self, dt: float, f0: float, f1: float, fm: Optional[float] = None):
        """Propagate over dt; F_ext runs from f0 to f1 (through fm at dt/2 when given, else
        linearly). Phi is the exact Jacobian of this discrete map."""
        rho1, rho2 = self._rho()
        self._qth_step = self.qth * ProcessNoise.excitation(self.x[1], self.v_excite)
        first = self.model.accel(self.x[0], self.x[1], rho1, rho2, f0)    # also stage 1 of RK4
        n_sub = self._n_sub(dt, first[1], first[2])
        q1, q2 = (f1 - f0, 0.0) if fm is None else (4.0 * fm - 3.0 * f0 - f1, 2.0 * (f0 + f1 - 2.0 * fm))
        while True:
            d, v, z, T = self._steps(n_sub, dt, rho1, rho2, f0, q1, q2, first)
            if not self._state_dependent:      # LuGre: the (delta, v) Jacobian is constant
                break
            # the step count from the end state too: nonlinear damping stiffens with |v| (a step
            # of F from rest: 2 substeps chosen at v = 0 were unstable at the end's 0.6 m/s)
            _, a, b, _, _ = self.model.accel(d, v, rho1, rho2, f1)
            n_end = self._n_sub(dt, a, b)
            if n_end <= n_sub or n_sub >= MAX_SUB:
                break
            n_sub = min(MAX_SUB, max(n_end, 2 * n_sub))
        self.x[0], self.x[1], self.x[2] = d, v, z
        dd_d, dd_v, dd_a, dd_b, dv_d, dv_v, dv_a, dv_b, dz_d, dz_v, dz_a, dz_b, dz_z = T
        if self.p == 1:        # one parameter scales g1 + g2: its column is the sum (linearity)
            self.phi = ((dd_d, dd_v, 0.0, dd_a + dd_b), (dv_d, dv_v, 0.0, dv_a + dv_b),
                        (dz_d, dz_v, dz_z, dz_a + dz_b))
        else:
            self.phi = ((dd_d, dd_v, 0.0, dd_a, dd_b), (dv_d, dv_v, 0.0, dv_a, dv_b),
                        (dz_d, dz_v, dz_z, dz_a, dz_b))
        self.P = self._propagate(self.phi, self.P, self.qa, self.qz, self._qth_step, dt)

    # --- measurement update ----------------------------------------------------------------
    def correct(self, y, dt: float = 0.0):
        """Sequential scalar updates; y aligned with channels (None / NaN entries skipped).
        Returns (NIS, channels used)."""
        x, P = self.x, self.P
        nis, used = 0.0, 0
        # partial update of theta (module docstring): e on the mean, e (2 - e) on its covariance
        # from the part of |v| beyond 3 sd of its estimate (after a reset v is one raw sample)
        e = 1.0
        if self.excitation_update:
            jv = self._gate_v
            y_v, r_v = (y[jv], self.R[jv]) if jv is not None else (None, 0.0)
            e = excited_share(x[1], P[1][1], self.v_excite, y_v, r_v)
        w_th = e * (2.0 - e)
        for j, i in enumerate(self.idx):
            yj = y[j]
            if yj is None or yj != yj:
                continue
            nu = yj - x[i]
            Pi = P[i]
            s = Pi[i] + self.R[j]
            r2 = nu * nu / s
            nis += r2
            used += 1
            if self.gate2 is not None and r2 > self.gate2 and self._t_since_reset < self.gate_time:
                # robust update in the first gate_time s after a reset only: an innovation beyond
                # the gate is not trusted as linear information (S inflated to read as exactly
                # `gate` sigmas); later it is off, since gating a real transient locks the filter
                # out. The NIS reported is the raw one.
                s = nu * nu / self.gate2
            P = self.P = self._downdate(x, P, i, nu, s, e, w_th, THETA_MAX)    # x in place
            if self.adaptive_R and dt > 0.0:
                self.adapter.update(j, dt, nu, Pi[i], yj - x[i], P[i][i])
        return nis, used

    # --- outputs ---------------------------------------------------------------------------
    def outputs(self, nis: float = 0.0, n: int = 0) -> Estimate:
        m, x, P = self.model, self.x, self.P
        fn, ft = m.k * x[0], m.sigma0 * x[2]
        s_fn, s_ft = m.k * math.sqrt(max(P[0][0], 0.0)), m.sigma0 * math.sqrt(max(P[2][2], 0.0))
        margin = m.mu * abs(fn) - abs(ft)
        gd = m.mu * m.k * (1.0 if x[0] >= 0 else -1.0)
        gz = -m.sigma0 * (1.0 if x[2] >= 0 else -1.0)
        s_m = math.sqrt(max(gd * gd * P[0][0] + gz * gz * P[2][2] + 2.0 * gd * gz * P[0][2], 1e-300))
        p_adm = 0.5 * (1.0 + math.erf(margin / (s_m * math.sqrt(2.0))))
        c = m.c_prior * math.exp(x[3])
        s_c = c * math.sqrt(max(P[3][3], 0.0))
        eff = s_eff = math.nan
        if self.p == 2:        # the learned effect's online scale e^theta2 (1 = as learned)
            eff = math.exp(x[4])
            s_eff = eff * math.sqrt(max(P[4][4], 0.0))
        return Estimate(fn, ft, s_fn, s_ft, margin, s_m, p_adm, c, s_c, eff, s_eff, nis, n)

    def update(self, dt: float, f_prev: float, f_now: float, y) -> Estimate:
        """One sample: propagate over dt with F_ext from f_prev to f_now, then correct with y. The
        first call starts from y; later a dt not finite and > 0 or a non-finite force is refused."""
        if self.x is None:
            self.reset(y)
            return self.outputs()
        if not (dt > 0.0 and math.isfinite(dt) and math.isfinite(f_prev) and math.isfinite(f_now)):
            raise ValueError(f'ContactEKF.update: dt must be finite and > 0 and the forces finite, '
                             f'got dt={dt!r}, f_prev={f_prev!r}, f_now={f_now!r}')
        self.warm.record(self.x, dt, f_prev, f_now, y)
        self.check.record(self, dt, f_prev, f_now, y)
        fm = self._force.mid(dt, f_prev, f_now)
        self._t_since_reset += dt
        self.predict(dt, f_prev, f_now, fm)
        if not all(map(math.isfinite, self.x)) or not math.isfinite(self.P[0][0]):
            # divergence guard (a grossly wrong model): restart from this measurement, keep theta
            th = [a if math.isfinite(a) else b for a, b in zip(self.x[3:], self.theta0)]
            self.reset(y)
            self.x[3:] = th
            self.resets += 1
            return self.outputs(math.inf, len(self.idx))
        nis, n = self.correct(y, dt)
        if self.warm.due:
            return rerun_warmup(self)
        if self.check.due(self):
            return self.check.rerun(self)
        return self.outputs(nis, n)
