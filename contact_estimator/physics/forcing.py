"""External forcing F_ext(t) = offset + sum_i A_i sin(2 pi f_i t) (plus optional phase)."""
import math
from dataclasses import dataclass, field
from typing import Tuple

import numpy as np


@dataclass(frozen=True)
class Forcing:
    offset: float = 150.0
    # (amplitude [N], frequency [Hz], phase [rad])
    terms: Tuple[Tuple[float, float, float], ...] = field(
        default=((200.0, 0.3, 0.0), (100.0, 0.8, 0.0), (50.0, 1.5, 0.0)))

    @classmethod
    def from_config(cls, cfg: dict) -> 'Forcing':
        terms = []
        for term in cfg.get('terms', []):
            terms.append((float(term['amplitude']), float(term['frequency']),
                          float(term.get('phase', 0.0))))
        return cls(offset=float(cfg.get('offset', 0.0)), terms=tuple(terms))

    def __call__(self, t):
        """F_ext at times t (float, numpy array or torch tensor; same type back)."""
        try:
            import torch
            if isinstance(t, torch.Tensor):
                out = torch.full_like(t, self.offset)
                for a, f, p in self.terms:
                    out = out + a * torch.sin(2 * math.pi * f * t + p)
                return out
        except ImportError:  # pragma: no cover - torch is a runtime dependency
            pass
        t_arr = np.asarray(t, dtype=np.float64)
        out = np.full_like(t_arr, self.offset)
        for a, f, p in self.terms:
            out = out + a * np.sin(2 * math.pi * f * t_arr + p)
        return out if out.shape else float(out)
