"""Synthetic contact data from the physics: ground truth plus measurement noise."""
from typing import Sequence

import numpy as np

from contact_estimator.data.series import ContactData, MaterialSeries
from contact_estimator.physics.lugre import PhysicsConfig, simulate
from contact_estimator.physics.materials import Material

NOISE_MODES = ('relative', 'absolute')


def noise_scale(true_state: np.ndarray, sigma: float, mode: str) -> np.ndarray:
    """Per-channel noise standard deviation (3,) for one material."""
    if mode == 'absolute':
        return np.full(3, float(sigma))
    if mode == 'relative':
        return float(sigma) * np.std(true_state, axis=0)
    raise ValueError(f'noise mode must be one of {NOISE_MODES}, got {mode!r}')


def add_noise(true_state: np.ndarray, sigma: float, mode: str, rng: np.random.Generator) -> np.ndarray:
    return true_state + rng.standard_normal(true_state.shape) * noise_scale(true_state, sigma, mode)


def synthetic_contact_data(materials: Sequence[Material], dataset_cfg: dict,
                           noise_sigma: float = 0.0, noise_mode: str = None,
                           seed: int = None) -> ContactData:
    """Ground truth from the physics of a resolved dataset config; `measured` carries noise of
    `noise_sigma` (0: exact)."""
    noise_mode = noise_mode or dataset_cfg.get('noise', {}).get('mode', 'relative')
    seed = int(dataset_cfg.get('seed', 0) if seed is None else seed)
    phys = PhysicsConfig.from_config(dataset_cfg)
    traj = simulate(materials, phys)
    rng = np.random.default_rng([seed, 7919])
    series = []
    for i, mat in enumerate(traj.materials):
        truth = traj.state[i]
        measured = add_noise(truth, noise_sigma, noise_mode, rng) if noise_sigma > 0 else truth.copy()
        series.append(MaterialSeries(mat, traj.t.copy(), measured, traj.f_ext.copy(), truth.copy()))
    source = {'kind': 'synthetic', 'noise': {'sigma': float(noise_sigma), 'mode': noise_mode,
                                             'seed': seed},
              'solver': {'n_steps': traj.solution.n_steps, 'n_f_evals': traj.solution.n_f_evals},
              'physics': {'mass': phys.mass, 'cone_epsilon': phys.cone_epsilon}}
    return ContactData(series, source, mass=phys.mass, cone_epsilon=phys.cone_epsilon)
