"""Independent oracles for the contact physics (used by the tests only; no project imports).

linear_response(): closed-form solution of the linear delta-v subsystem

    m delta'' + c delta' + k delta = F0 + sum_i A_i sin(w_i t + phi_i),   delta(0) = delta'(0) = 0

as homogeneous + particular solution:
- particular: F0/k + sum_i Im(A_i e^{j(w_i t + phi_i)} / (k - m w_i^2 + j c w_i)), its derivatives
  by multiplying each term with (j w_i);
- homogeneous: the transient that cancels the particular solution's initial values d0, v0, with
  alpha = c / (2m), w0^2 = k/m:
    underdamped  (alpha < w0): e^{-alpha t} (d0 cos(wd t) + (v0 + alpha d0)/wd sin(wd t)),
                               wd = sqrt(w0^2 - alpha^2)
    overdamped   (alpha > w0): C1 e^{r1 t} + C2 e^{r2 t}, r1,2 = -alpha -+ sqrt(alpha^2 - w0^2),
                               C1 + C2 = d0, r1 C1 + r2 C2 = v0
    critical     (alpha = w0): (d0 + (v0 + alpha d0) t) e^{-alpha t}
  (d0, v0 are the negated particular values at t = 0, so that the sum starts at rest).
"""
import math

import numpy as np

TWO_PI = 2.0 * math.pi


def damping_regime(k: float, c: float, m: float, rel_tol: float = 1e-12) -> str:
    disc = c * c - 4.0 * m * k
    if abs(disc) <= rel_tol * max(c * c, 4.0 * m * k):
        return 'critical'
    return 'underdamped' if disc < 0 else 'overdamped'


def _particular(t, k, c, m, offset, terms):
    """(delta_p, v_p, a_p) of the steady-state response at times t."""
    t = np.asarray(t, dtype=np.float64)
    d = np.full_like(t, offset / k)
    v = np.zeros_like(t)
    a = np.zeros_like(t)
    for amp, freq, phase in terms:
        w = TWO_PI * freq
        x = amp / complex(k - m * w * w, c * w)          # complex amplitude of delta
        e = np.exp(1j * (w * t + phase))
        d = d + np.imag(x * e)
        v = v + np.imag(1j * w * x * e)
        a = a + np.imag(-w * w * x * e)
    return d, v, a


def _homogeneous(t, k, c, m, d0, v0):
    """(delta_h, v_h, a_h) of the free response with delta_h(0)=d0, delta_h'(0)=v0."""
    t = np.asarray(t, dtype=np.float64)
    alpha = c / (2.0 * m)
    w0sq = k / m
    regime = damping_regime(k, c, m)
    if regime == 'underdamped':
        wd = math.sqrt(w0sq - alpha * alpha)
        b = (v0 + alpha * d0) / wd
        env = np.exp(-alpha * t)
        cos, sin = np.cos(wd * t), np.sin(wd * t)
        d = env * (d0 * cos + b * sin)
        v = env * ((b * wd - alpha * d0) * cos - (d0 * wd + alpha * b) * sin)
    elif regime == 'overdamped':
        s = math.sqrt(alpha * alpha - w0sq)
        r1, r2 = -alpha - s, -alpha + s
        c1 = (v0 - r2 * d0) / (r1 - r2)
        c2 = d0 - c1
        e1, e2 = np.exp(r1 * t), np.exp(r2 * t)
        d = c1 * e1 + c2 * e2
        v = c1 * r1 * e1 + c2 * r2 * e2
    else:
        b = v0 + alpha * d0
        env = np.exp(-alpha * t)
        d = (d0 + b * t) * env
        v = (b - alpha * (d0 + b * t)) * env
    a = -(c * v + k * d) / m                           # the free ODE itself
    return d, v, a


def linear_response(t, k: float, c: float, m: float, offset: float, terms):
    """Exact (delta, v, a) from rest under F(t) = offset + sum A sin(2 pi f t + phase).

    terms: iterable of (amplitude, frequency [Hz], phase [rad]) (phase optional: 2-tuples ok).
    """
    terms = [(float(x[0]), float(x[1]), float(x[2]) if len(x) > 2 else 0.0) for x in terms]
    dp, vp, ap = _particular(t, k, c, m, offset, terms)
    dp0, vp0, _ = _particular(np.zeros(1), k, c, m, offset, terms)
    dh, vh, ah = _homogeneous(t, k, c, m, -float(dp0[0]), -float(vp0[0]))
    return dp + dh, vp + vh, ap + ah


def forcing_value(t, offset: float, terms):
    t = np.asarray(t, dtype=np.float64)
    out = np.full_like(t, offset)
    for x in terms:
        phase = float(x[2]) if len(x) > 2 else 0.0
        out = out + float(x[0]) * np.sin(TWO_PI * float(x[1]) * t + phase)
    return out


def max_rel_error(actual, expected) -> float:
    """max |actual - expected| over the trajectory / max |expected|."""
    expected = np.asarray(expected)
    scale = float(np.max(np.abs(expected)))
    return float(np.max(np.abs(np.asarray(actual) - expected)) / scale)


def torchode_reference(materials, mass, offset, terms, t_eval, method='dopri5', rtol=1e-12,
                       atol=1e-12, max_steps=2_000_000):
    """Full (delta, v, z) trajectories of the LuGre model by torchode (float64, batched).

    An integration independent of the project's own solver (its tableau, controller and output
    handling are torchode's). Returns (state (M, T, 3) numpy, stats dict).
    """
    import torch
    import torchode as to

    terms = [(float(x[0]), float(x[1]), float(x[2]) if len(x) > 2 else 0.0) for x in terms]
    dt = torch.float64
    k = torch.tensor([mt.k for mt in materials], dtype=dt)
    c = torch.tensor([mt.c_n for mt in materials], dtype=dt)
    inv_vs = 1.0 / torch.tensor([mt.v_s for mt in materials], dtype=dt)
    amp = torch.tensor([x[0] for x in terms], dtype=dt)
    omega = torch.tensor([TWO_PI * x[1] for x in terms], dtype=dt)
    phase = torch.tensor([x[2] for x in terms], dtype=dt)
    inv_m = 1.0 / float(mass)

    def f(t, y):
        force = float(offset) + torch.sin(t[:, None] * omega + phase) @ amp
        delta, v, z = y[:, 0], y[:, 1], y[:, 2]
        out = torch.empty_like(y)
        out[:, 0] = v
        out[:, 1] = (force - c * v - k * delta) * inv_m
        out[:, 2] = v - torch.abs(v) * z * inv_vs
        return out

    n = len(materials)
    y0 = torch.zeros((n, 3), dtype=dt)
    te = torch.tensor(np.asarray(t_eval, dtype=np.float64), dtype=dt).repeat(n, 1)
    term = to.ODETerm(f)
    step = {'dopri5': to.Dopri5, 'tsit5': to.Tsit5}[method](term=term)
    ctrl = to.IntegralController(atol=atol, rtol=rtol, term=term)
    solver = to.AutoDiffAdjoint(step, ctrl, max_steps=max_steps)
    with torch.inference_mode():
        sol = solver.solve(to.InitialValueProblem(y0=y0, t_eval=te))
    status = sol.status.numpy()
    stats = {k2: v.numpy() if hasattr(v, 'numpy') else v for k2, v in sol.stats.items()}
    return sol.ys.numpy(), status, stats
