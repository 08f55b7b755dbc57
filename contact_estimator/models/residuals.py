"""Training-side physics terms: the friction-cone penalty and the adaptive residual weights (torch).

The residuals themselves (R1, R2, R3 by central differences) are `physics.lugre.lugre_residuals`,
one implementation for numpy and torch. These functions accept torch tensors (and numpy arrays /
floats, via torch.as_tensor) and broadcast per-row material parameters.
"""
from dataclasses import dataclass, field
from typing import Dict, Optional

import torch

RESIDUAL_NAMES = ('r1', 'r2', 'r3')


def _t(x):
    return x if isinstance(x, torch.Tensor) else torch.as_tensor(x)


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
