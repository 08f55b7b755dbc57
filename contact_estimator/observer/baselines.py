"""Baselines on the same streams and noise draws as the observer (numpy).

- raw: F_n = k delta_meas, F_t = sigma0 z_meas (uses the measured z);
- causal Savitzky-Golay: at each sample the least-squares polynomial of order `order` through the
  last `window` samples (past and present only), evaluated at the newest, on the measured delta
  and z; the first window-1 samples use what is available. W = 15, p = 2 (prototype, training
  materials, paper push);
- least-squares c_n fit + simulation (offline): regress m dv/dt + k delta - F_ext on -v over the
  whole stream (dv/dt by central differences of the measured v, whose noise is independent of v
  at the same sample), then simulate the LuGre ODE with the fitted c_n from the measured initial
  state (z0 = 0) with the observer's discretisation;
- the floor: the EKF with the true process model (c_n, and the unmodelled effect of the data world
  with its true coefficient: quadratic as b2, Hunt-Crossley as the residual's x*y and |x|*y
  terms), no prior spread, no walk: what this measurement model allows with a perfect model;
- the time-indexed PINN (any model with the ContactModel `predict(material, t)` API), given the
  time since the contact onset (F = 0 before it: it is told when contact starts).
"""
import numpy as np

from contact_estimator.observer.ekf import CHANNELS, ContactEKF, run_filter
from contact_estimator.observer.force import ForceInterpolator
from contact_estimator.observer.prior_check import K_SD
from contact_estimator.observer.process import ProcessModel, ProcessNoise, initial_noise_guess


def raw(material, measured) -> dict:
    return {'f_n': material.k * measured[:, 0], 'f_t': material.sigma0 * measured[:, 2]}


def savgol_causal_weights(window: int, order: int) -> np.ndarray:
    """w (window,) with y_hat[n] = sum_i w[i] y[n - window + 1 + i]."""
    tau = np.arange(-window + 1, 1, dtype=float)
    return np.linalg.pinv(np.vander(tau, order + 1, increasing=True))[0]


def savgol_causal(y, window: int = 15, order: int = 2) -> np.ndarray:
    y = np.asarray(y, dtype=float)
    out = np.empty_like(y)
    if len(y) >= window:
        out[window - 1:] = np.convolve(y, savgol_causal_weights(window, order)[::-1], mode='valid')
    for n in range(min(window - 1, len(y))):
        out[n] = savgol_causal_weights(n + 1, min(order, n)) @ y[:n + 1]
    return out


def savgol(material, measured, window: int = 15, order: int = 2) -> dict:
    return {'f_n': material.k * savgol_causal(measured[:, 0], window, order),
            'f_t': material.sigma0 * savgol_causal(measured[:, 2], window, order)}


def fit_damping_ls(t, delta, v, f_ext, k: float, mass: float = 1.0) -> float:
    """Least-squares c_n of m dv/dt + k delta - F = -c v (central differences, interior)."""
    dvdt = (v[2:] - v[:-2]) / (t[2:] - t[:-2])
    y = mass * dvdt + k * delta[1:-1] - f_ext[1:-1]
    x = -v[1:-1]
    return float(x @ y / (x @ x))


def simulate_model(model: ProcessModel, t, f_ext, x0) -> np.ndarray:
    """Open-loop simulation with the observer's discretisation; (T, 3)."""
    f = ContactEKF(model, ('delta', 'v'), noise_std=(1.0, 1.0))
    f.reset(x0=list(x0[:3]) + [0.0] * model.n_params, P0_diag=[0.0] * (3 + model.n_params))
    out = np.empty((len(t), 3))
    out[0] = x0[:3]
    tl, fl = np.asarray(t, float).tolist(), np.asarray(f_ext, float).tolist()
    interp = ForceInterpolator()
    for i in range(1, len(tl)):
        dt = tl[i] - tl[i - 1]
        f.predict(dt, fl[i - 1], fl[i], interp.mid(dt, fl[i - 1], fl[i]))
        out[i] = f.x[:3]
    return out


def ls_fit_simulate(material, t, measured, f_ext, start: int = 0, mass: float = 1.0) -> dict:
    sl = slice(start, None)
    tt, y, F = t[sl], measured[sl], f_ext[sl]
    c_fit = fit_damping_ls(tt, y[:, 0], y[:, 1], F, material.k, mass)
    pm = ProcessModel.lugre(material, max(c_fit, 1e-3), mass=mass)
    sim = simulate_model(pm, tt, F, [y[0, 0], y[0, 1], 0.0])
    f_n, f_t = np.full(len(t), np.nan), np.full(len(t), np.nan)
    f_n[sl], f_t[sl] = material.k * sim[:, 0], material.sigma0 * sim[:, 2]
    return {'f_n': f_n, 'f_t': f_t, 'c': np.full(len(t), c_fit)}


def truth_process_model(material, effect=None, mass: float = 1.0) -> ProcessModel:
    """The exact process model of the ground truth (physics.lugre.Unmodelled `effect` or None)."""
    pm = ProcessModel.lugre(material, material.c_n, c_prior_std=1e-9, mass=mass)
    kind = getattr(effect, 'kind', 'none')
    coef = float(effect.coefficient(material.k, material.c_n)) if kind != 'none' else 0.0
    if kind == 'quadratic':
        pm.b2 = coef
    elif kind == 'hunt_crossley':
        # -lambda max(delta, 0) v = -lambda/2 (delta + |delta|) v = f_ref (w x y + w |x| y)
        pm.d_ref, pm.v_ref = pm.f_ref / material.k, 1.0
        w = -0.5 * coef * pm.d_ref * pm.v_ref / pm.f_ref
        pm.res_w = (w, w, 0.0, 0.0, 0.0, 0.0)
    return pm


def observer_ekf(pm: ProcessModel, channels, noise_std, noise: ProcessNoise = None,
                 estimated_noise: bool = False, prior_check_sd: float = K_SD) -> ContactEKF:
    """A ContactEKF of `pm` on the measured `channels`, given the stream's noise (noise_std: one
    1 sigma per channel of CHANNELS), or with estimated_noise learning it online from
    observer.process.initial_noise_guess (the node's default); prior_check_sd: its prior check's
    threshold (observer.prior_check; 0 = off)."""
    std = (initial_noise_guess(pm, channels) if estimated_noise
           else np.asarray(noise_std)[[CHANNELS.index(c) for c in channels]])
    return ContactEKF(pm, channels, noise_std=std, noise=noise, adaptive_R=estimated_noise,
                      prior_check_sd=prior_check_sd)


def true_c_ekf(material, t, measured, f_ext, noise_std, noise: ProcessNoise = None,
               channels=('delta', 'v'), start: int = 0, mass: float = 1.0, effect=None) -> dict:
    """The floor: the EKF with the true process model (theta pinned: no prior spread, no walk)."""
    pm = truth_process_model(material, effect, mass)
    nz = noise or ProcessNoise()
    nz = ProcessNoise(nz.kappa_f, nz.kappa_z, 0.0, nz.dt_nom, nz.q_force)
    return run_filter(observer_ekf(pm, channels, noise_std, nz), t, f_ext, measured, start)


def true_structure_ekf(material, t, measured, f_ext, noise_std, noise: ProcessNoise = None,
                       channels=('delta', 'v'), start: int = 0, mass: float = 1.0, effect=None,
                       c_prior_std: float = 0.3, estimated_noise: bool = False,
                       prior_check_sd: float = K_SD) -> dict:
    """The identifiability floor of the damping estimate: the EKF with the true process model
    (c_n and the effect) that adapts what the learned observer adapts (c, and the effect's scale
    when there is one), starting at the truth with the learned observer's prior spread and random
    walk. Where it leaves c_n, the stream does not tell the damping apart from the effect (e.g. a
    Hunt-Crossley force lambda delta v on a push of nearly constant delta: c v + lambda delta v),
    so no observer of these measurements can be held to the damping target there.
    estimated_noise: the noise not given but estimated online from the same start guess as the
    learned observer's (observer.process.initial_noise_guess): the floor of an observer that has
    to learn the noise too. prior_check_sd: as the learned observer's (observer_ekf)."""
    from dataclasses import replace
    pm = truth_process_model(material, effect, mass)
    pm = replace(pm, c_prior_std=float(c_prior_std), n_params=2 if pm.has_effect else 1)
    f = observer_ekf(pm, channels, noise_std, noise or ProcessNoise(), estimated_noise, prior_check_sd)
    return run_filter(f, t, f_ext, measured, start)


def time_indexed(model, material, t, t_contact: float) -> dict:
    """A time-indexed model (ContactModel.predict(material, t)) on a stream whose contact starts
    at t_contact: its t is the time since onset; F = 0 before it."""
    t = np.asarray(t, dtype=float)
    f_n, f_t = np.zeros(len(t)), np.zeros(len(t))
    on = t >= t_contact
    if np.any(on):
        pred = model.predict(material, t[on] - t_contact)
        f_n[on], f_t[on] = pred.f_n, pred.f_t
    return {'f_n': f_n, 'f_t': f_t}
