"""Physics residuals of the reduced LuGre model, the friction-cone penalty and adaptive weights.

Residuals at a collocation time t, with derivatives by second-order central differences
(the state evaluated at t - dt, t, t + dt; dt = 0.01 s by default):
    R1 = d delta/dt - v
    R2 = m dv/dt + c_n v + k delta - F_ext          (UDE: c_n v replaced by g_theta(v, e))
    R3 = dz/dt - v + |v| z / v_s
All functions accept torch tensors (and numpy arrays / floats, via torch.as_tensor) and broadcast
per-row material parameters. The truncation error of the difference quotient is dt^2/6 * y'''.
"""
from dataclasses import dataclass, field
from typing import Dict, Optional

import torch

RESIDUAL_NAMES = ('r1', 'r2', 'r3')


def _t(x):
    return x if isinstance(x, torch.Tensor) else torch.as_tensor(x)


def central_difference(y_plus, y_minus, dt: float):
    """(y(t + dt) - y(t - dt)) / (2 dt): second-order accurate first derivative."""
    return (_t(y_plus) - _t(y_minus)) / (2.0 * dt)


def lugre_residuals(state_minus, state, state_plus, dt, k, c_n, v_s, mass, f_ext, damping=None):
    """(R1, R2, R3), each (N,), for states (N, 3) at t - dt, t, t + dt.

    `damping` (N,) replaces the c_n v term of R2 when given (the UDE's g_theta(v, e)); c_n is then
    ignored (pass None).
    """
    state_minus, state, state_plus = _t(state_minus), _t(state), _t(state_plus)
    d = central_difference(state_plus, state_minus, dt)
    delta, v, z = state[:, 0], state[:, 1], state[:, 2]
    k, v_s, f_ext = _t(k), _t(v_s), _t(f_ext)
    damp = _t(damping) if damping is not None else _t(c_n) * v
    r1 = d[:, 0] - v
    r2 = mass * d[:, 1] + damp + k * delta - f_ext
    r3 = d[:, 2] - v + torch.abs(v) * z / v_s
    return r1, r2, r3


def cone_penalty(f_n, f_t, mu, lambda_friction=1.5, lambda_neg=0.02, lambda_ineq=0.5):
    """lambda_ineq * (lambda_friction * mean(relu(|F_t| - mu |F_n|)^2) + lambda_neg * mean(relu(-F_n)^2)).

    Zero for forces inside the Coulomb cone with F_n >= 0; positive outside.
    """
    f_n, f_t, mu = _t(f_n), _t(f_t), _t(mu)
    friction = torch.relu(torch.abs(f_t) - mu * torch.abs(f_n)).pow(2).mean()
    negative = torch.relu(-f_n).pow(2).mean()
    return lambda_ineq * (lambda_friction * friction + lambda_neg * negative)


def rms(x):
    return torch.sqrt(torch.mean(x.detach() ** 2))


@dataclass
class AdaptiveResidualWeights:
    """r_i <- beta r_i + (1 - beta) RMS(R_i) / (RMS(R_1) + eps); weight_i = clamp(r_i, bounds_i).

    R1's ratio is 1 by construction, so its weight stays 1 (within [0.1, 10]).
    """
    beta: float = 0.95
    eps: float = 1e-8
    bounds: Dict[str, tuple] = field(default_factory=lambda: {
        'r1': (0.1, 10.0), 'r2': (0.15, 0.40), 'r3': (0.1, 10.0)})
    ratios: Optional[Dict[str, float]] = None

    def update(self, residuals: Dict[str, torch.Tensor]) -> Dict[str, float]:
        base = float(rms(residuals['r1']))
        new = {name: float(rms(residuals[name])) / (base + self.eps) for name in RESIDUAL_NAMES}
        if self.ratios is None:
            self.ratios = new
        else:
            self.ratios = {n: self.beta * self.ratios[n] + (1 - self.beta) * new[n]
                           for n in RESIDUAL_NAMES}
        return self.weights()

    def weights(self) -> Dict[str, float]:
        if self.ratios is None:
            return {n: min(max(1.0, self.bounds[n][0]), self.bounds[n][1]) for n in RESIDUAL_NAMES}
        return {n: min(max(self.ratios[n], self.bounds[n][0]), self.bounds[n][1])
                for n in RESIDUAL_NAMES}

    def state_dict(self) -> dict:
        return {'beta': self.beta, 'eps': self.eps, 'bounds': {k: list(v) for k, v in self.bounds.items()},
                'ratios': None if self.ratios is None else dict(self.ratios)}
