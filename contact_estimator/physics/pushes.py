"""Pushes beyond the paper's multi-sine: steps, ramps, contact starting mid-stream, and a batched
fixed-step simulation of many (material, push, effect) rows on one time grid (numpy only).

- `PiecewiseLinear(times, values)`: linear interpolation through knots, constant outside (a step
  is two knots a short rise apart, a ramp two knots far apart).
- `Onset(profile, t_contact, rise)`: no contact (F = 0, zero state) before t_contact, then the
  profile, evaluated at t - t_contact, faded in with the C2 smootherstep 6u^5 - 15u^4 + 10u^3
  over `rise` seconds (band-limited, so that a 100 Hz force topic resolves the onset).
- `simulate_rows(rows, t, mass, substeps)`: classical RK4 with `substeps` fixed steps per sample
  interval, every row's push evaluated once, vectorised, on the fine grid. For a large batch of
  long streams with different pushes this is much cheaper than the shared-step adaptive Tsit5 of
  `lugre.simulate` (whose step the stiffest row and the sharpest push decide); its accuracy
  against Tsit5 is checked in test/test_pushes.py (|lambda| h <= 0.4 on every material used).
"""
from dataclasses import dataclass
from typing import Callable, Sequence, Tuple

import numpy as np

from contact_estimator.physics.lugre import Unmodelled
from contact_estimator.physics.materials import Material


@dataclass(frozen=True)
class PiecewiseLinear:
    times: Tuple[float, ...]
    values: Tuple[float, ...]

    def __post_init__(self):
        t = np.asarray(self.times, dtype=np.float64)
        if len(t) != len(self.values) or len(t) < 1 or np.any(np.diff(t) < 0):
            raise ValueError('PiecewiseLinear: times must be non-decreasing and match values')

    def __call__(self, t):
        out = np.interp(np.asarray(t, dtype=np.float64), self.times, self.values)
        return out if out.shape else float(out)


@dataclass(frozen=True)
class Onset:
    profile: Callable
    t_contact: float
    rise: float = 0.2

    def __call__(self, t):
        t = np.asarray(t, dtype=np.float64)
        u = np.clip((t - self.t_contact) / self.rise, 0.0, 1.0)
        w = u * u * u * (u * (6.0 * u - 15.0) + 10.0)
        out = w * np.asarray(self.profile(t - self.t_contact), dtype=np.float64)
        return out if out.shape else float(out)


def _fine_grid(t: np.ndarray, substeps: int) -> np.ndarray:
    """Every interval's substep starts and midpoints, then the last sample: 2 n S + 1 points."""
    h = np.diff(t) / substeps
    j = np.arange(2 * substeps) / 2.0
    fine = t[:-1, None] + h[:, None] * j[None, :]
    return np.concatenate([fine.reshape(-1), t[-1:]])


def simulate_rows(rows: Sequence[Tuple[Material, Callable, Unmodelled]], t, mass: float = 1.0,
                  substeps: int = 10, y0=None) -> np.ndarray:
    """True states (B, T, 3) of rows = [(material, push F(t), unmodelled effect), ...] on the
    grid t, from y0 (default the zero state), by fixed-step RK4 (`substeps` per interval)."""
    t = np.asarray(t, dtype=np.float64)
    if t.ndim != 1 or len(t) < 2 or np.any(np.diff(t) <= 0):
        raise ValueError('simulate_rows: t must be 1-D, strictly increasing, >= 2 samples')
    substeps = int(substeps)
    if substeps < 1:
        raise ValueError(f'simulate_rows: substeps must be >= 1, got {substeps}')
    mats = [r[0] for r in rows]
    k = np.array([m.k for m in mats])
    c = np.array([m.c_n for m in mats])
    vs = np.array([m.v_s for m in mats])
    coef = np.array([float(r[2].coefficient(m.k, m.c_n)) for m, r in zip(mats, rows)])
    quad = np.array([r[2].kind == 'quadratic' for r in rows])
    hc = np.array([r[2].kind == 'hunt_crossley' for r in rows])
    fine = _fine_grid(t, substeps)
    F = np.stack([np.broadcast_to(np.asarray(r[1](fine), dtype=np.float64), fine.shape)
                  for r in rows])

    def rhs(y, f):
        delta, v, z = y[:, 0], y[:, 1], y[:, 2]
        extra = coef * (np.where(quad, v * np.abs(v), 0.0) + np.where(hc, np.maximum(delta, 0) * v, 0))
        return np.stack([v, (-c * v - k * delta + f - extra) / mass, v - np.abs(v) * z / vs], axis=1)

    y = np.zeros((len(rows), 3)) if y0 is None else np.array(y0, dtype=np.float64).reshape(len(rows), 3)
    out = np.empty((len(rows), len(t), 3))
    out[:, 0] = y
    col = 0
    for i in range(len(t) - 1):
        h = (t[i + 1] - t[i]) / substeps
        for _ in range(substeps):
            f0, fm, f1 = F[:, col], F[:, col + 1], F[:, col + 2]
            k1 = rhs(y, f0)
            k2 = rhs(y + 0.5 * h * k1, fm)
            k3 = rhs(y + 0.5 * h * k2, fm)
            k4 = rhs(y + h * k3, f1)
            y = y + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
            col += 2
        out[:, i + 1] = y
    return out
