"""The observer's process model and process noise (numpy / python floats; no torch).

Process model of one material, physical units:
    d delta/dt = v
    m dv/dt    = -g(v; theta) - k delta + F_ext + r(delta, v)
    dz/dt      = v - |v| z / v_s
    1 adapted parameter:   m dv/dt = -e^theta1 g(v) - k delta + F_ext + r(delta, v)
    2 adapted parameters:  m dv/dt = -e^theta1 c_prior v - e^theta2 (g_nl(v) - r(delta, v))
                                     - k delta + F_ext
    g(v) = c_prior v + g_nl(v),  g_nl(v) = b2 v|v| + b3 v^3
    r(delta, v) = f_ref sum_j w_j phi_j(delta / d_ref, v / v_ref)        (the learned residual)
With two parameters the linear damping and the learned effect (what the model adds to LuGre:
nonlinear damping and residual) each get their own online correction, so that an effect whose
learned size is off for a new material does not bias the damping estimate.
The classical LuGre observer is b2 = b3 = 0, r = 0 with c_prior the initial damping guess; the
learned observer takes c_prior = c_hat(e), b2, b3 and w from a trained dynamics model
(models.dynamics.DynamicsModel.process_coefficients). theta = log of the online correction of the
learned coefficient(s): it keeps them positive and makes their random walk relative.

`residual_basis` is the numpy twin of models.dynamics.basis_torch (same dictionary BASIS_NAMES;
test/test_dynamics_model.py checks the two against each other).
"""
import math
from dataclasses import dataclass, replace
from typing import Optional

import numpy as np

BASIS_NAMES = ('x*y', '|x|*y', 'x^2', 'x|x|', 'x^3', 'x^2*y')


def residual_basis(x: float, y: float):
    """phi_j(x, y) of BASIS_NAMES and their partials (python floats): (phi, dphi/dx, dphi/dy)."""
    ax = abs(x)
    sx = 1.0 if x > 0 else (-1.0 if x < 0 else 0.0)
    return ((x * y, ax * y, x * x, x * ax, x * x * x, x * x * y),
            (y, sx * y, 2.0 * x, 2.0 * ax, 3.0 * x * x, 2.0 * x * y),
            (x, ax, 0.0, 0.0, 0.0, x * x))


def residual_basis_array(x, y) -> np.ndarray:
    """phi_j(x, y) for numpy arrays, stacked on the last axis."""
    ax = np.abs(x)
    return np.stack([x * y, ax * y, x * x, x * ax, x * x * x, x * x * y], axis=-1)


@dataclass
class ProcessModel:
    """Per-material process model (what the observer needs, nothing else); see the module
    docstring. `c_prior_std` (and `b_prior_std` with two parameters) are the prior 1 sigma of
    theta; `n_params` = 1 adapts one factor on the whole g, 2 adapts c and the nonlinear part
    and the learned effect separately (only meaningful when the model has one)."""
    k: float
    sigma0: float
    mu: float
    v_s: float
    c_prior: float
    mass: float = 1.0
    b2: float = 0.0
    b3: float = 0.0
    res_w: tuple = ()
    d_ref: float = 1.0
    v_ref: float = 1.0
    f_ref: float = 100.0
    c_prior_std: float = 0.3
    b_prior_std: float = 0.3
    n_params: int = 1
    name: str = ''

    def __post_init__(self):
        for key in ('k', 'sigma0', 'mu', 'v_s', 'c_prior', 'mass'):
            val = float(getattr(self, key))
            if not math.isfinite(val) or val <= 0:
                raise ValueError(f'ProcessModel {self.name!r}: {key} must be finite and > 0, got {val}')
        if self.n_params not in (1, 2):
            raise ValueError(f'ProcessModel: n_params must be 1 or 2, got {self.n_params}')
        if self.res_w and len(self.res_w) != len(BASIS_NAMES):
            raise ValueError(f'ProcessModel: res_w needs {len(BASIS_NAMES)} weights, got {len(self.res_w)}')
        self.res_w = tuple(float(w) for w in self.res_w)

    @classmethod
    def lugre(cls, material, c_guess: float, c_prior_std: float = 0.3, mass: float = 1.0):
        """The classical LuGre process model (linear damping c_guess, no residual)."""
        return cls(material.k, material.sigma0, material.mu, material.v_s, float(c_guess), mass,
                   c_prior_std=c_prior_std, name=f'lugre/{getattr(material, "name", "")}')

    @classmethod
    def learned(cls, coefficients: dict, c_prior_std: float = 0.3, n_params: Optional[int] = None,
                b_prior_std: float = 0.3):
        """From DynamicsModel.process_coefficients(material); n_params None: 2 when the learned
        model has an effect beyond LuGre (nonlinear damping or a residual), else 1."""
        co = dict(coefficients)
        if n_params is None:
            effect = co.get('b2', 0.0) > 0 or co.get('b3', 0.0) > 0 or any(co.get('res_w', ()))
            n_params = 2 if effect else 1
        return cls(**co, c_prior_std=c_prior_std, b_prior_std=b_prior_std, n_params=n_params)

    def with_prior(self, c_prior: float) -> 'ProcessModel':
        return replace(self, c_prior=float(c_prior))

    @property
    def has_effect(self) -> bool:
        return self.b2 != 0.0 or self.b3 != 0.0 or any(self.res_w)

    def accel(self, delta: float, v: float, rho1: float, rho2: float, f: float):
        """(dv/dt, d/d delta, d/dv, G1, G2) at one point (python floats), G_j = the derivative
        w.r.t. the part that theta_j scales (d/d theta1 = G1 + G2 with one parameter: pass
        rho2 = rho1; then the residual is not scaled)."""
        av = abs(v)
        g1, dg1 = self.c_prior * v, self.c_prior
        g2 = v * (self.b2 * av + self.b3 * v * v)
        dg2 = 2.0 * self.b2 * av + 3.0 * self.b3 * v * v
        r = rd = rv = 0.0
        if self.res_w:     # residual_basis inlined (the hot path)
            x, y = delta / self.d_ref, v / self.v_ref
            w0, w1, w2, w3, w4, w5 = self.res_w
            ax = abs(x)
            sx = 1.0 if x > 0 else (-1.0 if x < 0 else 0.0)
            fr = self.f_ref
            r = fr * (y * (w0 * x + w1 * ax + w5 * x * x) + x * (w2 * x + w3 * ax + w4 * x * x))
            rd = fr / self.d_ref * (y * (w0 + w1 * sx + 2.0 * w5 * x)
                                    + 2.0 * (w2 * x + w3 * ax) + 3.0 * w4 * x * x)
            rv = fr / self.v_ref * (w0 * x + w1 * ax + w5 * x * x)
        im = 1.0 / self.mass
        if self.n_params == 1:
            return ((-rho1 * g1 - rho2 * g2 - self.k * delta + f + r) * im, (rd - self.k) * im,
                    (rv - rho1 * dg1 - rho2 * dg2) * im, -rho1 * g1 * im, -rho2 * g2 * im)
        e = rho2 * (r - g2)
        return ((-rho1 * g1 + e - self.k * delta + f) * im, (rho2 * rd - self.k) * im,
                (rho2 * (rv - dg2) - rho1 * dg1) * im, -rho1 * g1 * im, e * im)

    def accel_array(self, delta, v, rho1, rho2, f):
        """Vectorised dv/dt (numpy arrays): the UKF, the baselines' simulation, the tests."""
        av = np.abs(v)
        g = rho1 * self.c_prior * v + rho2 * v * (self.b2 * av + self.b3 * v * v)
        r = 0.0
        if self.res_w:
            phi = residual_basis_array(delta / self.d_ref, v / self.v_ref)
            r = self.f_ref * (phi @ np.asarray(self.res_w)) * (rho2 if self.n_params == 2 else 1.0)
        return (-g - self.k * delta + f + r) / self.mass


@dataclass
class ProcessNoise:
    """Process noise as continuous-time densities, so that any dt works.

    - force noise on m dv/dt: q_F = (kappa_f f_meas)^2 dt_nom [N^2 s]: white force noise whose
      dt_nom-average has a std of kappa_f f_meas, with f_meas = min(k r_delta, m r_v / dt_nom) the
      smaller force equivalent of the two measurement noises. Tying Q to R keeps the filter's
      bandwidth independent of the stream's amplitude (relative noise scales with it); the min
      keeps the NIS consistent where v is the more precise channel (ramps, stiff materials).
      `q_force` [N^2 s] overrides it.
    - bristle noise q_z = (kappa_z v_s)^2 [m^2/s] (enters only sigma_Ft: z is not measured);
    - random walk of each theta: q = rw_theta^2 [1/s] (relative drift of the coefficient per
      sqrt(s)), at full rate while the velocity is at least `rw_excitation` times its noise
      (the v noise std, or the delta noise std / dt_nom when v is not measured) and in
      proportion to |v| below that (`excitation`). A sample whose velocity is within the noise
      (a dwell after a step) carries no information on the damping, so the walk must not widen
      its covariance there: with the full walk through a dwell the damping wandered 0.2-0.6 %
      and z, which freezes at v = 0, kept that error (F_t 0.31-0.68x raw on steps of the
      held-out set against 0.02-0.22x for the true-c_n filter). rw_excitation 3 is the usual
      3-sigma detection level, not fitted; 0 gives the full walk always (before 2026-12-21).
    Defaults chosen on training data only: the 7 training materials on the paper push after 0.5 s
    without contact (the observer runs before contact), sigma 0.01 and 0.02, the classical EKF
    starting 30 % off. kappa_f 0.003-0.1 change nothing visible (Q is far below R: the filter
    trusts the model); rw_theta 0 / 0.0003 / 0.001 / 0.003 / 0.01 gave worst F_n 0.029 / 0.028 /
    0.026 / 0.029 / 0.045 of raw, worst F_t 0.264 / 0.264 / 0.260 / 0.260 / 0.282, damping error
    from 2 s median 0.27 / 0.27 / 0.26 / 0.50 / 1.26 % (worst 0.72 % up to 0.003, 2.0 % at 0.01),
    NIS per channel 0.99: 0.001 (the prototype's 0.003 was chosen on the abrupt-start paper push,
    whose worst case was the EKF's start-at-a-step failure that no Q setting fixed: a biased
    overdamped RK4 step, since fixed in ContactEKF._n_sub)."""
    kappa_f: float = 0.01
    kappa_z: float = 0.05
    rw_theta: float = 0.001
    dt_nom: float = 0.01
    q_force: Optional[float] = None
    rw_excitation: float = 3.0

    def excitation_speed(self, r_delta: float, r_v: Optional[float] = None) -> float:
        """The speed [m/s] above which the random walk runs at full rate (0: always)."""
        if self.rw_excitation <= 0.0:
            return 0.0
        return self.rw_excitation * (r_v if r_v is not None else r_delta / self.dt_nom)

    @staticmethod
    def excitation(v: float, speed: float) -> float:
        """The share of the random walk at velocity v: min(1, |v| / speed) (1 when speed is 0)."""
        return 1.0 if speed <= 0.0 else min(1.0, abs(v) / speed)

    def densities(self, model: ProcessModel, r_delta: float, r_v: Optional[float] = None):
        """(q_a [m^2/s^3], q_z [m^2/s], q_theta [1/s])."""
        qf = self.q_force
        if qf is None:
            qf = (self.kappa_f * model.k * r_delta) ** 2 * self.dt_nom
            if r_v is not None:
                qf = min(qf, (self.kappa_f * model.mass * r_v / self.dt_nom) ** 2 * self.dt_nom)
        return qf / model.mass ** 2, (self.kappa_z * model.v_s) ** 2, self.rw_theta ** 2


def excited_share(v: float, p_vv: float, speed: float, y_v: Optional[float] = None,
                  r_v: float = 0.0) -> float:
    """The share e of the EKF's partial damping update (observer.ekf): min(1, max(0, |v| - 3 sd(v))
    / speed), with v and sd(v) after this sample's v measurement y_v of variance r_v (the scalar
    update of v alone; the predicted ones when y_v is None or NaN).

    On the prediction alone (ContactEKF(excitation_posterior=False), before 2026-12-24) a wide
    damping prior closed the gate in the transients that identify the damping, because the
    damping's own uncertainty then dominates the predicted sd(v): with c_prior_std 1.0 and the
    prior 2x c_n, c ended 49-100 % off on material_5, material_9 and outside_3 (now 0.30-0.34 %),
    and up to 84x off on the validation set's outside materials. At rest the two agree; a gate on
    the velocity given theta (the Schur complement) did not: on a stiff material at rest a noise
    excursion of v makes its own damping sensitivity, and the gate opened."""
    if y_v is not None and y_v == y_v:
        v, p_vv = v + p_vv / (p_vv + r_v) * (y_v - v), p_vv * r_v / (p_vv + r_v)
    return ProcessNoise.excitation(max(0.0, abs(v) - 3.0 * math.sqrt(max(p_vv, 0.0))), speed)


# Start guesses of the measurement noise for adaptive R, as shares of each channel's scale
# (f_ref / k, f_ref / sqrt(k m), v_s). Chosen on the validation set (config/observer_val.yaml, the
# learned observer; 2026-12-24): an underestimate of the delta noise is what hurts. At 0.1 % (the
# guess 0.04-0.11x the true delta noise there) the filter followed the delta noise at rest, its
# velocity differentiated it and the unmeasured bristle state integrated that, which z forgets only
# with motion: F_t <= 0.3x raw on 22 of the 36 step streams (34 with the noise given). The delta
# guess at 1 %, 3 % and 10 % gave 30, 34 and 34 (damping within 2 %: 34 of 36 each, as with the
# noise given; residual estimator, no warm-up): an overestimate is harmless, since v and the model
# carry delta until the innovations bring R down. The v guess stays at 0.1 % (0.17-94x the true
# noise there): an overestimate makes v follow the model's still uncertain damping and z integrates
# that (every channel at 1 %: F_t 26 of 36; at 10 %: 0); an underestimate is what the EKF's
# warm-up rerun repairs (observer.adaptive_noise).
NOISE_GUESS_SHARE = {'delta': 0.03, 'v': 1e-3, 'z': 1e-3}


def initial_noise_guess(model: ProcessModel, channels) -> list:
    """Start guess of the 1 sigma of each measured channel for adaptive R (NOISE_GUESS_SHARE)."""
    scale = {'delta': model.f_ref / model.k, 'v': model.f_ref / math.sqrt(model.k * model.mass),
             'z': model.v_s}
    return [NOISE_GUESS_SHARE[c] * scale[c] for c in channels]
