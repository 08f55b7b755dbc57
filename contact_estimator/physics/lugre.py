"""Reduced LuGre soft-contact model: the ground truth of the whole study (ROS-free).

State y = (delta, v, z):
    d delta/dt = v
    m dv/dt    = -c_n v - k delta + F_ext(t)
    dz/dt      = v - |v| z / v_s
Forces F_n = k delta, F_t = sigma0 z; Coulomb cone |F_t| <= mu |F_n|.
"""
from dataclasses import dataclass, field
from typing import List, Sequence

import numpy as np

from contact_estimator.config import load_yaml
from contact_estimator.physics.forcing import Forcing
from contact_estimator.physics.materials import Material
from contact_estimator.physics.ode_solver import Solution, solve_tsit5

STATE_NAMES = ('delta', 'v', 'z')


@dataclass(frozen=True)
class PhysicsConfig:
    mass: float = 1.0
    forcing: Forcing = field(default_factory=Forcing)
    t_start: float = 0.0
    t_end: float = 5.0
    dt: float = 0.01
    rtol: float = 1e-8
    atol: float = 1e-8
    max_steps: int = 200000
    initial_state: tuple = (0.0, 0.0, 0.0)
    cone_epsilon: float = 0.01

    @classmethod
    def from_config(cls, cfg=None) -> 'PhysicsConfig':
        cfg = load_yaml('dataset') if cfg is None else cfg
        phys, time, solver = cfg.get('physics', {}), cfg.get('time', {}), cfg.get('solver', {})
        return cls(mass=float(phys.get('mass', 1.0)),
                   forcing=Forcing.from_config(cfg['forcing']) if 'forcing' in cfg else Forcing(),
                   t_start=float(time.get('t_start', 0.0)), t_end=float(time.get('t_end', 5.0)),
                   dt=float(time.get('dt', 0.01)), rtol=float(solver.get('rtol', 1e-8)),
                   atol=float(solver.get('atol', 1e-8)),
                   max_steps=int(solver.get('max_steps', 200000)),
                   initial_state=tuple(float(x) for x in phys.get('initial_state', (0, 0, 0))),
                   cone_epsilon=float(phys.get('cone_epsilon', 0.01)))

    def time_grid(self) -> np.ndarray:
        n = int(round((self.t_end - self.t_start) / self.dt)) + 1
        return self.t_start + self.dt * np.arange(n)


def material_arrays(materials: Sequence[Material]):
    """Column arrays (k, c_n, sigma0, mu, v_s), each of shape (n_materials,)."""
    return tuple(np.array([getattr(m, key) for m in materials], dtype=np.float64)
                 for key in ('k', 'c_n', 'sigma0', 'mu', 'v_s'))


def lugre_rhs(t, y, k, c_n, v_s, mass, forcing):
    """Right-hand side for a batch y of shape (batch, 3); parameters broadcast over the batch."""
    delta, v, z = y[..., 0], y[..., 1], y[..., 2]
    f_ext = forcing(t)
    return np.stack([v, (-c_n * v - k * delta + f_ext) / mass, v - np.abs(v) * z / v_s], axis=-1)


def contact_forces(state, k, sigma0):
    """(F_n, F_t) from states (..., 3) and per-row k, sigma0 (broadcast)."""
    state = np.asarray(state)
    return k * state[..., 0], sigma0 * state[..., 2]


def cone_margin(f_n, f_t, mu):
    """mu |F_n| - |F_t|: >= 0 inside the Coulomb cone."""
    return mu * np.abs(f_n) - np.abs(f_t)


def cone_violation(f_n, f_t, mu, epsilon=0.01):
    """True where |F_t| > mu |F_n| + epsilon (the study's violation rule)."""
    return np.abs(f_t) > mu * np.abs(f_n) + epsilon


@dataclass
class Trajectories:
    """Ground-truth trajectories of several materials on one time grid."""
    materials: List[Material]
    t: np.ndarray            # (T,)
    state: np.ndarray        # (n_materials, T, 3): delta, v, z
    f_ext: np.ndarray        # (T,)
    f_n: np.ndarray          # (n_materials, T)
    f_t: np.ndarray          # (n_materials, T)
    solution: Solution

    def index(self, name: str) -> int:
        for i, m in enumerate(self.materials):
            if m.name == name:
                return i
        raise KeyError(f'material {name!r} not in trajectories')


def simulate(materials: Sequence[Material], cfg: PhysicsConfig = None, t_eval=None) -> Trajectories:
    """Integrate all materials at once (batched adaptive Tsit5, float64)."""
    cfg = cfg or PhysicsConfig.from_config()
    materials = list(materials)
    t = cfg.time_grid() if t_eval is None else np.asarray(t_eval, dtype=np.float64)
    k, c_n, sigma0, _mu, v_s = material_arrays(materials)
    y0 = np.tile(np.asarray(cfg.initial_state, dtype=np.float64), (len(materials), 1))

    def rhs(tt, y):
        return lugre_rhs(tt, y, k, c_n, v_s, cfg.mass, cfg.forcing)

    sol = solve_tsit5(rhs, y0, t, rtol=cfg.rtol, atol=cfg.atol, max_steps=cfg.max_steps)
    if not sol.success:
        raise RuntimeError(f'contact ODE integration failed: {sol.message}')
    f_n, f_t = contact_forces(sol.y, k[:, None], sigma0[:, None])
    return Trajectories(materials, t, sol.y, cfg.forcing(t), f_n, f_t, sol)
