"""Reduced LuGre soft-contact model: the ground truth of the whole study (ROS-free).

State y = (delta, v, z):
    d delta/dt = v
    m dv/dt    = -c_n v - k delta + F_ext(t) [- F_extra(delta, v)]
    dz/dt      = v - |v| z / v_s
Forces F_n = k delta, F_t = sigma0 z; Coulomb cone |F_t| <= mu |F_n|.

F_extra is an optional effect that the LuGre model lacks (`Unmodelled`, dataset key
physics.unmodelled; default off), so that a learned residual has something to learn:
    quadratic      F_extra = c2 v|v|,  c2 = beta c_n k / (F_REF OMEGA_REF): at the velocity of a
                   quasi-static 100 N, 1 Hz push (v = F_REF OMEGA_REF / k) the quadratic force is
                   beta times the linear damping force c_n v;
    hunt_crossley  F_extra = lambda max(delta, 0) v,  lambda = 1.5 alpha k (the dissipative term
                   of Hunt & Crossley 1975; max() keeps it dissipative when delta < 0).
F_n stays the elastic k delta in every variant (the quantity raw k delta_meas and the observers
estimate).
"""
import math
from dataclasses import dataclass, field
from typing import List, Sequence

import numpy as np

from contact_estimator.physics.forcing import Forcing
from contact_estimator.physics.materials import PARAMETER_KEYS, Material, index_of
from contact_estimator.physics.ode_solver import Solution, solve_tsit5

STATE_NAMES = ('delta', 'v', 'z')
# Coulomb-cone violation tolerance [N]: |F_t| > mu |F_n| + epsilon (the paper's rule); data carry their own
CONE_EPSILON = 0.01
# Scales of the dimensionless parametrisations (unmodelled effects, dynamics models): force [N]
# and push frequency [rad/s] of a quasi-static 100 N, 1 Hz push.
F_REF = 100.0
OMEGA_REF = 2.0 * math.pi
UNMODELLED_KINDS = ('none', 'quadratic', 'hunt_crossley')


@dataclass(frozen=True)
class Unmodelled:
    """An effect the LuGre model lacks, subtracted from m dv/dt (see the module docstring)."""
    kind: str = 'none'
    beta: float = 0.5      # quadratic: c2 = beta c_n k / (F_REF OMEGA_REF)
    alpha: float = 0.2     # hunt_crossley: lambda = 1.5 alpha k [s/m]

    def __post_init__(self):
        if self.kind not in UNMODELLED_KINDS:
            raise ValueError(f'physics.unmodelled.kind must be one of {UNMODELLED_KINDS}, '
                             f'got {self.kind!r}')
        for name in ('beta', 'alpha'):
            value = float(getattr(self, name))
            if not math.isfinite(value) or value < 0:
                raise ValueError(f'physics.unmodelled.{name} must be finite and >= 0, got {value}')

    @classmethod
    def from_config(cls, cfg) -> 'Unmodelled':
        cfg = cfg or {}
        return cls(str(cfg.get('kind', 'none')), float(cfg.get('beta', 0.5)),
                   float(cfg.get('alpha', 0.2)))

    def coefficient(self, k, c_n):
        """c2 [N s^2/m^2] (quadratic) or lambda [N s/m^2] (hunt_crossley) per material; 0 if off."""
        k, c_n = np.asarray(k, dtype=np.float64), np.asarray(c_n, dtype=np.float64)
        if self.kind == 'quadratic':
            return self.beta * c_n * k / (F_REF * OMEGA_REF)
        if self.kind == 'hunt_crossley':
            return 1.5 * self.alpha * k
        return np.zeros(np.broadcast(k, c_n).shape)

    def force(self, coefficient, delta, v):
        """F_extra(delta, v) [N] for the per-material `coefficient`."""
        if self.kind == 'quadratic':
            return coefficient * v * np.abs(v)
        if self.kind == 'hunt_crossley':
            return coefficient * np.maximum(delta, 0.0) * v
        return 0.0 * v

    def to_dict(self) -> dict:
        return {'kind': self.kind, 'beta': float(self.beta), 'alpha': float(self.alpha)}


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
    cone_epsilon: float = CONE_EPSILON
    unmodelled: Unmodelled = field(default_factory=Unmodelled)

    @classmethod
    def from_config(cls, cfg: dict) -> 'PhysicsConfig':
        """From a resolved dataset config (config.load_config('dataset'))."""
        phys, time, solver = cfg.get('physics', {}), cfg.get('time', {}), cfg.get('solver', {})
        if solver.get('method', 'tsit5') != 'tsit5':
            raise ValueError(f"solver.method {solver['method']!r}: only 'tsit5' is implemented")
        return cls(mass=float(phys.get('mass', 1.0)),
                   forcing=Forcing.from_config(cfg['forcing']) if 'forcing' in cfg else Forcing(),
                   t_start=float(time.get('t_start', 0.0)), t_end=float(time.get('t_end', 5.0)),
                   dt=float(time.get('dt', 0.01)), rtol=float(solver.get('rtol', 1e-8)),
                   atol=float(solver.get('atol', 1e-8)),
                   max_steps=int(solver.get('max_steps', 200000)),
                   initial_state=tuple(float(x) for x in phys.get('initial_state', (0, 0, 0))),
                   cone_epsilon=float(phys.get('cone_epsilon', CONE_EPSILON)),
                   unmodelled=Unmodelled.from_config(phys.get('unmodelled')))

    def time_grid(self) -> np.ndarray:
        n = int(round((self.t_end - self.t_start) / self.dt)) + 1
        return self.t_start + self.dt * np.arange(n)


def material_arrays(materials: Sequence[Material]):
    """Column arrays (k, c_n, sigma0, mu, v_s), each of shape (n_materials,)."""
    return tuple(np.array([getattr(m, key) for m in materials], dtype=np.float64)
                 for key in PARAMETER_KEYS)


def lugre_rhs(t, y, k, c_n, v_s, mass, forcing, unmodelled: Unmodelled = None, coefficient=0.0):
    """Right-hand side for a batch y of shape (batch, 3); parameters broadcast over the batch.
    `unmodelled` (with its per-row `coefficient`) subtracts F_extra from m dv/dt."""
    delta, v, z = y[..., 0], y[..., 1], y[..., 2]
    f_ext = forcing(t)
    acc = -c_n * v - k * delta + f_ext
    if unmodelled is not None and unmodelled.kind != 'none':
        acc = acc - unmodelled.force(coefficient, delta, v)
    return np.stack([v, acc / mass, v - np.abs(v) * z / v_s], axis=-1)


def contact_forces(state, k, sigma0):
    """(F_n, F_t) from states (..., 3) and per-row k, sigma0 (broadcast)."""
    state = np.asarray(state)
    return k * state[..., 0], sigma0 * state[..., 2]


def central_difference(x_minus, x_plus, dt: float):
    """(x(t + dt) - x(t - dt)) / (2 dt): second-order accurate first derivative (numpy or torch)."""
    return (x_plus - x_minus) / (2.0 * dt)


def lugre_residuals(state_minus, state, state_plus, dt, k, c_n, v_s, mass, f_ext, damping=None):
    """Physics residuals (R1, R2, R3), each (N,), of states (N, 3) at t - dt, t, t + dt:

        R1 = d delta/dt - v,   R2 = m dv/dt + c_n v + k delta - F_ext,   R3 = dz/dt - v + |v| z / v_s

    with derivatives by central differences (truncation error dt^2/6 times the third derivative).
    The one implementation, for numpy arrays and torch tensors alike (pass one kind; parameters per
    row or scalar; dt too). `damping` (N,) replaces the c_n v term of R2 when given (the UDE's
    g_theta(v, e); c_n is then unused).
    """
    if getattr(dt, 'ndim', 0) == 1:          # a step per row
        dt = dt[:, None]
    d = central_difference(state_minus, state_plus, dt)
    delta, v, z = state[:, 0], state[:, 1], state[:, 2]
    damp = c_n * v if damping is None else damping
    r1 = d[:, 0] - v
    r2 = mass * d[:, 1] + damp + k * delta - f_ext
    r3 = d[:, 2] - v + abs(v) * z / v_s
    return r1, r2, r3


def cone_margin(f_n, f_t, mu):
    """mu |F_n| - |F_t|: >= 0 inside the Coulomb cone."""
    return mu * np.abs(f_n) - np.abs(f_t)


def cone_violation(f_n, f_t, mu, epsilon=CONE_EPSILON):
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
        return index_of(self.materials, name)


def simulate(materials: Sequence[Material], cfg: PhysicsConfig, t_eval=None) -> Trajectories:
    """Integrate all materials at once (batched adaptive Tsit5, float64); cfg.unmodelled adds its
    effect to every material (default off)."""
    materials = list(materials)
    t = cfg.time_grid() if t_eval is None else np.asarray(t_eval, dtype=np.float64)
    k, c_n, sigma0, _mu, v_s = material_arrays(materials)
    y0 = np.tile(np.asarray(cfg.initial_state, dtype=np.float64), (len(materials), 1))
    extra = cfg.unmodelled.coefficient(k, c_n)

    def rhs(tt, y):
        return lugre_rhs(tt, y, k, c_n, v_s, cfg.mass, cfg.forcing, cfg.unmodelled, extra)

    sol = solve_tsit5(rhs, y0, t, rtol=cfg.rtol, atol=cfg.atol, max_steps=cfg.max_steps)
    if not sol.success:
        raise RuntimeError(f'contact ODE integration failed: {sol.message}')
    f_n, f_t = contact_forces(sol.y, k[:, None], sigma0[:, None])
    return Trajectories(materials, t, sol.y, cfg.forcing(t), f_n, f_t, sol)
