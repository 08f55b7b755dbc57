"""The study's dataset protocol: noise, train/val/test split, dense/sparse density, temporal scope.

Two layers:
- `ContactData`: per-material time series as a bag holds them (measured state, applied force and,
  for synthetic data, the ground truth). Built from the physics (`synthetic_contact_data`) or read
  from a rosbag2 MCAP bag (`ContactData.from_bag`, via `contact_topics`).
- `Dataset`: the protocol applied to a ContactData (deterministic by seed): flat sample arrays for
  train / val / test over the training materials, the held-out (zero-shot) materials, and the full
  time grids every physics model may use as collocation points.
"""
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence

import numpy as np

from .config import load_yaml
from .materials import TRAIN, ZERO_SHOT, Material
from .physics import PhysicsConfig, contact_forces, simulate

DENSITIES = ('dense', 'sparse')
SCOPES = ('interp', 'extrap')
NOISE_MODES = ('relative', 'absolute')


@dataclass
class MaterialSeries:
    """One material's contact stream: samples at times t (seconds since contact onset)."""
    material: Material
    t: np.ndarray                       # (T,)
    measured: np.ndarray                # (T, 3): delta, v, z as measured
    f_ext: np.ndarray                   # (T,): applied force
    true_state: Optional[np.ndarray] = None   # (T, 3): ground truth, when known

    def validate(self) -> None:
        name = self.material.name
        n = len(self.t)
        if self.measured.shape != (n, 3) or self.f_ext.shape != (n,):
            raise ValueError(f'{name}: inconsistent sample shapes t{self.t.shape} '
                             f'measured{self.measured.shape} f_ext{self.f_ext.shape}')
        if self.true_state is not None and self.true_state.shape != (n, 3):
            raise ValueError(f'{name}: true_state shape {self.true_state.shape} != ({n}, 3)')
        if n and np.any(np.diff(self.t) <= 0):
            bad = int(np.argmax(np.diff(self.t) <= 0))
            raise ValueError(f'{name}: sample stamps are not strictly increasing '
                             f'(t[{bad}]={self.t[bad]:.9g} >= t[{bad + 1}]={self.t[bad + 1]:.9g})')
        for label, arr in (('t', self.t), ('measured', self.measured), ('f_ext', self.f_ext),
                           ('true_state', self.true_state)):
            if arr is not None and not np.all(np.isfinite(arr)):
                raise ValueError(f'{name}: {label} holds {int(np.sum(~np.isfinite(arr)))} '
                                 f'NaN/Inf values')


@dataclass
class ContactData:
    series: List[MaterialSeries]
    source: Dict = field(default_factory=dict)   # provenance: kind, path, sha256, noise, ...

    @property
    def materials(self) -> List[Material]:
        return [s.material for s in self.series]

    def get(self, name: str) -> MaterialSeries:
        for s in self.series:
            if s.material.name == name:
                return s
        raise KeyError(f'material {name!r} not in contact data; have {[m.name for m in self.materials]}')

    def validate(self) -> None:
        for s in self.series:
            s.validate()

    @classmethod
    def from_bag(cls, path, **kwargs) -> 'ContactData':
        from .contact_topics import read_contact_bag
        return read_contact_bag(path, **kwargs)


def noise_scale(true_state: np.ndarray, sigma: float, mode: str) -> np.ndarray:
    """Per-channel noise standard deviation (3,) for one material."""
    if mode == 'absolute':
        return np.full(3, float(sigma))
    if mode == 'relative':
        return float(sigma) * np.std(true_state, axis=0)
    raise ValueError(f'noise mode must be one of {NOISE_MODES}, got {mode!r}')


def add_noise(true_state: np.ndarray, sigma: float, mode: str, rng: np.random.Generator) -> np.ndarray:
    return true_state + rng.standard_normal(true_state.shape) * noise_scale(true_state, sigma, mode)


def synthetic_contact_data(materials: Sequence[Material], dataset_cfg: dict = None,
                           noise_sigma: float = 0.0, noise_mode: str = None,
                           seed: int = None) -> ContactData:
    """Ground truth from the physics; `measured` carries noise of `noise_sigma` (0: exact)."""
    dataset_cfg = load_yaml('dataset') if dataset_cfg is None else dataset_cfg
    noise_mode = noise_mode or dataset_cfg.get('noise', {}).get('mode', 'relative')
    seed = int(dataset_cfg.get('seed', 0) if seed is None else seed)
    traj = simulate(materials, PhysicsConfig.from_config(dataset_cfg))
    rng = np.random.default_rng([seed, 7919])
    series = []
    for i, mat in enumerate(traj.materials):
        truth = traj.state[i]
        measured = add_noise(truth, noise_sigma, noise_mode, rng) if noise_sigma > 0 else truth.copy()
        series.append(MaterialSeries(mat, traj.t.copy(), measured, traj.f_ext.copy(), truth.copy()))
    source = {'kind': 'synthetic', 'noise': {'sigma': float(noise_sigma), 'mode': noise_mode,
                                             'seed': seed},
              'solver': {'n_steps': traj.solution.n_steps, 'n_f_evals': traj.solution.n_f_evals}}
    return ContactData(series, source)


@dataclass
class Samples:
    """Flat samples (one row per sample) of one split."""
    material_index: np.ndarray          # (N,) index into Dataset.materials
    t: np.ndarray                       # (N,)
    y: np.ndarray                       # (N, 3) measured (noisy) delta, v, z: the training targets
    f_ext: np.ndarray                   # (N,)
    y_true: Optional[np.ndarray] = None  # (N, 3) ground truth when known (evaluation)

    def __len__(self) -> int:
        return len(self.t)

    def subset(self, mask) -> 'Samples':
        return Samples(self.material_index[mask], self.t[mask], self.y[mask], self.f_ext[mask],
                       None if self.y_true is None else self.y_true[mask])

    @classmethod
    def concat(cls, parts: List['Samples']) -> 'Samples':
        if not parts:
            return cls(np.zeros(0, int), np.zeros(0), np.zeros((0, 3)), np.zeros(0), np.zeros((0, 3)))
        has_true = all(p.y_true is not None for p in parts)
        return cls(np.concatenate([p.material_index for p in parts]),
                   np.concatenate([p.t for p in parts]), np.concatenate([p.y for p in parts]),
                   np.concatenate([p.f_ext for p in parts]),
                   np.concatenate([p.y_true for p in parts]) if has_true else None)


@dataclass
class Dataset:
    materials: List[Material]          # every material of the data (training + held-out)
    train: Samples
    val: Samples
    test: Samples                      # training materials, test split / extrapolation window
    zero_shot: Samples                 # held-out materials, every sample (in the test window)
    collocation: Samples               # every timestamp of every material (labels unused)
    condition: Dict                    # density, noise, scope, seed, counts, ...
    source: Dict = field(default_factory=dict)

    @property
    def train_materials(self) -> List[Material]:
        return [m for m in self.materials if m.split == TRAIN]

    @property
    def zero_shot_materials(self) -> List[Material]:
        return [m for m in self.materials if m.split == ZERO_SHOT]

    def forces(self, samples: Samples, state=None):
        """(F_n, F_t) for `state` (default: samples.y_true, else samples.y) of those samples."""
        state = (samples.y_true if samples.y_true is not None else samples.y) if state is None else state
        k = np.array([m.k for m in self.materials])[samples.material_index]
        sigma0 = np.array([m.sigma0 for m in self.materials])[samples.material_index]
        return contact_forces(state, k, sigma0)


def build_dataset(data: ContactData, density: str = 'dense', noise_sigma: Optional[float] = None,
                  scope: str = 'interp', seed: int = 0, dataset_cfg: dict = None,
                  noise_mode: str = None) -> Dataset:
    """Apply the protocol to contact data.

    noise_sigma None: use the recorded measurements as they are. A number: draw fresh measurement
    noise of that level on the ground truth (requires true_state; synthetic data and bags written by
    `contact-estimator generate` have it). Deterministic given `seed`.
    """
    if density not in DENSITIES:
        raise ValueError(f'density must be one of {DENSITIES}, got {density!r}')
    if scope not in SCOPES:
        raise ValueError(f'scope must be one of {SCOPES}, got {scope!r}')
    cfg = load_yaml('dataset') if dataset_cfg is None else dataset_cfg
    split_cfg, scope_cfg = cfg.get('split', {}), cfg.get('scope', {})
    noise_mode = noise_mode or cfg.get('noise', {}).get('mode', 'relative')
    f_train, f_val = float(split_cfg.get('train', 0.7)), float(split_cfg.get('val', 0.15))
    sparse_factor = int(split_cfg.get('sparse_factor', 10))
    split_time = float(scope_cfg.get('split_time', 3.0))
    data.validate()
    if not any(m.split == TRAIN for m in data.materials):
        raise ValueError('contact data holds no training material')
    materials = data.materials
    rng = np.random.default_rng([int(seed), 104729])
    train, val, test, zero, coll = [], [], [], [], []
    counts = {}
    for idx, s in enumerate(data.series):
        mat = s.material
        if noise_sigma is None:
            y = s.measured
        else:
            if s.true_state is None:
                raise ValueError(f'{mat.name}: noise_sigma={noise_sigma} asks for fresh noise on the '
                                 'ground truth, but the data holds no ground-truth state')
            y = add_noise(s.true_state, noise_sigma, noise_mode, rng) if noise_sigma > 0 else s.true_state
        n = len(s.t)
        full = Samples(np.full(n, idx), s.t, y, s.f_ext, s.true_state)
        coll.append(full)
        in_window = s.t <= split_time + 1e-9 if scope == 'extrap' else np.ones(n, bool)
        if mat.split == ZERO_SHOT:
            zero.append(full.subset(~in_window if scope == 'extrap' else in_window))
            counts[mat.name] = {'zero_shot': int(np.sum(~in_window if scope == 'extrap' else in_window))}
            continue
        window_idx = np.flatnonzero(in_window)
        perm = rng.permutation(window_idx)
        n_tr, n_va = int(round(f_train * len(perm))), int(round(f_val * len(perm)))
        tr_idx, va_idx, te_idx = perm[:n_tr], perm[n_tr:n_tr + n_va], perm[n_tr + n_va:]
        if scope == 'extrap':
            te_idx = np.flatnonzero(~in_window)     # test = the unseen future window
        if density == 'sparse':
            tr_idx = tr_idx[::sparse_factor]
        tr_idx, va_idx, te_idx = np.sort(tr_idx), np.sort(va_idx), np.sort(te_idx)
        train.append(full.subset(tr_idx))
        val.append(full.subset(va_idx))
        test.append(full.subset(te_idx))
        counts[mat.name] = {'train': len(tr_idx), 'val': len(va_idx), 'test': len(te_idx)}
    train_s, val_s = Samples.concat(train), Samples.concat(val)
    test_s, zero_s = Samples.concat(test), Samples.concat(zero)
    condition = {'density': density, 'noise_sigma': noise_sigma, 'noise_mode': noise_mode,
                 'scope': scope, 'seed': int(seed), 'split_time': split_time,
                 'sparse_factor': sparse_factor,
                 'n_train': len(train_s), 'n_val': len(val_s), 'n_test': len(test_s),
                 'n_zero_shot': len(zero_s), 'per_material': counts}
    return Dataset(materials, train_s, val_s, test_s, zero_s, Samples.concat(coll), condition,
                   dict(data.source))
