"""An unscented Kalman filter on the same state, process model, Q and measurement model as
observer.ekf.ContactEKF (numpy), for the EKF-vs-UKF choice (bench/observer.py, README).

2n+1 sigma points (alpha = 1, beta = 2, kappa = 0), the EKF's mean discretisation vectorised over
them (`propagate_array`), the exact linear update (H selects channels). Measured (prototype,
paper push, 14 materials): equally accurate on smooth onsets, and more robust when the filter
started exactly at a large force step with c 30 % high until the EKF's overdamped substeps were
held to the same accuracy bound as here (ContactEKF._n_sub; now both identify c there), but
7-10x slower per update in numpy (250-510 us vs 21-33 us), over the 50 us budget; so the EKF is
the observer and this is the comparison.
It has no adaptive R, gate or divergence guard.
"""
import math
from typing import Optional

import numpy as np

from contact_estimator.observer.ekf import CHANNELS, Estimate
from contact_estimator.observer.force import ForceInterpolator
from contact_estimator.observer.process import ProcessModel, ProcessNoise


def propagate_array(model: ProcessModel, X: np.ndarray, dt: float, f0: float, f1: float,
                    fm: Optional[float] = None, lam_h_max: float = 0.5) -> np.ndarray:
    """The EKF's mean discretisation (RK4 substeps + exact z step at the RK4 mean velocity; no
    split at a sign change of v) over rows of X (N, 3 + p)."""
    d, v, z = X[:, 0].copy(), X[:, 1].copy(), X[:, 2].copy()
    rho1 = np.exp(X[:, 3])
    rho2 = np.exp(X[:, 4]) if X.shape[1] > 4 else rho1
    _, a, b, _, _ = model.accel(float(np.mean(d)), float(np.mean(v)), float(np.mean(rho1)),
                                float(np.mean(rho2)), f0)
    disc = 0.25 * b * b + a
    lam = math.sqrt(-a) if disc < 0 else 0.5 * abs(b) + math.sqrt(disc)
    n_sub = max(1, int(math.ceil(dt * lam / lam_h_max)))
    h = dt / n_sub
    q1, q2 = (f1 - f0, 0.0) if fm is None else (4.0 * fm - 3.0 * f0 - f1, 2.0 * (f0 + f1 - 2.0 * fm))
    acc = model.accel_array
    for i in range(n_sub):
        fa, fmid, fb = (f0 + u * (q1 + u * q2) for u in (i / n_sub, (i + 0.5) / n_sub, (i + 1.0) / n_sub))
        k1v = acc(d, v, rho1, rho2, fa)
        v2 = v + 0.5 * h * k1v
        k2v = acc(d + 0.5 * h * v, v2, rho1, rho2, fmid)
        v3 = v + 0.5 * h * k2v
        k3v = acc(d + 0.5 * h * v2, v3, rho1, rho2, fmid)
        v4 = v + h * k3v
        k4v = acc(d + h * v3, v4, rho1, rho2, fb)
        vn = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v)
        vb = (v + 2.0 * v2 + 2.0 * v3 + v4) / 6.0          # the RK4 mean velocity, as the EKF
        d = d + h * vb
        x = np.abs(vb) * h / model.v_s
        e = np.exp(-x)
        phi = np.where(x < 1e-8, 1.0 - 0.5 * x, -np.expm1(-x) / np.maximum(x, 1e-300))
        z = z * e + vb * h * phi
        v = vn
    out = X.copy()
    out[:, 0], out[:, 1], out[:, 2] = d, v, z
    return out


class ContactUKF:
    def __init__(self, model: ProcessModel, channels=('delta', 'v'), noise_std=None,
                 noise: Optional[ProcessNoise] = None, theta0: float = 0.0, force_interp='cubic'):
        self.model = model
        self.channels = tuple(channels)
        self.idx = tuple(CHANNELS.index(c) for c in self.channels)
        if isinstance(noise_std, dict):
            noise_std = [noise_std[c] for c in self.channels]
        std = np.asarray(noise_std, dtype=float)
        self.R = np.diag(std ** 2)
        self.noise = noise or ProcessNoise()
        r_delta = float(std[self.channels.index('delta')]) if 'delta' in self.channels \
            else 1e-3 * model.f_ref / model.k
        r_v = float(std[self.channels.index('v')]) if 'v' in self.channels else None
        self.qa, self.qz, self.qth = self.noise.densities(model, r_delta, r_v)
        self.v_excite = self.noise.excitation_speed(r_delta, r_v)
        self.p = model.n_params
        self.n = 3 + self.p
        self.theta0 = float(theta0)
        self._force = ForceInterpolator(force_interp)
        self.wm = np.full(2 * self.n + 1, 1.0 / (2 * self.n))
        self.wm[0] = 0.0
        self.wc = self.wm.copy()
        self.wc[0] = 2.0
        self.H = np.zeros((len(self.idx), self.n))
        self.H[np.arange(len(self.idx)), list(self.idx)] = 1.0
        self.x = None

    def reset(self, y=None):
        m = self.model
        x = np.array([0.0, 0.0, 0.0] + [self.theta0] * self.p)
        var = [(m.f_ref / m.k) ** 2, (m.f_ref / math.sqrt(m.k * m.mass)) ** 2, m.v_s ** 2,
               m.c_prior_std ** 2] + ([m.b_prior_std ** 2] if self.p == 2 else [])
        var = np.array(var)
        if y is not None:
            for j, i in enumerate(self.idx):
                x[i], var[i] = y[j], self.R[j, j]
        self.x, self.P = x, np.diag(var)
        self._force.reset()

    def _Q(self, dt):
        Q = np.zeros((self.n, self.n))
        Q[0, 0], Q[0, 1], Q[1, 1] = self.qa * dt ** 3 / 3, self.qa * dt * dt / 2, self.qa * dt
        Q[1, 0] = Q[0, 1]
        Q[2, 2] = self.qz * dt
        Q[3:, 3:] = np.eye(self.p) * self.qth * dt * ProcessNoise.excitation(self.x[1], self.v_excite)
        return Q

    def update(self, dt, f_prev, f_now, y) -> Estimate:
        if self.x is None:
            self.reset(y)
            return self.outputs()
        fm = self._force.mid(dt, f_prev, f_now)
        L = np.linalg.cholesky(self.P + 1e-30 * np.eye(self.n)) * math.sqrt(self.n)
        X = np.vstack([self.x, self.x + L.T, self.x - L.T])
        Xp = propagate_array(self.model, X, dt, f_prev, f_now, fm)
        xm = self.wm @ Xp
        D = Xp - xm
        P = (D.T * self.wc) @ D + self._Q(dt)
        nu = np.asarray(y, dtype=float) - self.H @ xm
        S = self.H @ P @ self.H.T + self.R
        K = np.linalg.solve(S, self.H @ P).T
        self.x = xm + K @ nu
        self.P = P - K @ S @ K.T
        self.P = 0.5 * (self.P + self.P.T)
        return self.outputs(float(nu @ np.linalg.solve(S, nu)), len(self.idx))

    def outputs(self, nis=0.0, n=0) -> Estimate:
        m, x, P = self.model, self.x, self.P
        fn, ft = m.k * x[0], m.sigma0 * x[2]
        margin = m.mu * abs(fn) - abs(ft)
        gd, gz = m.mu * m.k * (1.0 if x[0] >= 0 else -1.0), -m.sigma0 * (1.0 if x[2] >= 0 else -1.0)
        s_m = math.sqrt(max(gd * gd * P[0, 0] + gz * gz * P[2, 2] + 2 * gd * gz * P[0, 2], 1e-300))
        c = m.c_prior * math.exp(x[3])
        b2 = math.exp(x[4]) if self.p == 2 else math.nan
        s_b2 = b2 * math.sqrt(P[4, 4]) if self.p == 2 else math.nan
        return Estimate(fn, ft, m.k * math.sqrt(P[0, 0]), m.sigma0 * math.sqrt(P[2, 2]), margin,
                        s_m, 0.5 * (1 + math.erf(margin / (s_m * math.sqrt(2)))), c,
                        c * math.sqrt(P[3, 3]), b2, s_b2, nis, n)
