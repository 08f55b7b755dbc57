"""The study's dataset protocol: noise, train/val/test split, dense/sparse density, temporal scope.

Two layers:
- `ContactData`: per-material time series as a bag holds them (measured state, applied force and,
  for synthetic data, the ground truth). Built from the physics (`synthetic_contact_data`) or read
  from a rosbag2 MCAP bag (`data.contact_bag.read_contact_bag`).
- `Dataset`: the protocol applied to a ContactData (deterministic by seed): flat sample arrays for
  train / val / test over the training materials, the held-out (zero-shot) materials, and the full
  time grids every physics model may use as collocation points.
"""
from dataclasses import dataclass, field
from typing import Dict, List, Optional

import numpy as np

from contact_estimator.data.series import ContactData
from contact_estimator.data.synthetic import add_noise
from contact_estimator.physics.lugre import CONE_EPSILON, contact_forces
from contact_estimator.physics.materials import TRAIN, ZERO_SHOT, Material

DENSITIES = ('dense', 'sparse')


SCOPES = ('interp', 'extrap')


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
    mass: float = 1.0                  # of the data (ContactData.mass)
    cone_epsilon: float = CONE_EPSILON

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
                  scope: str = 'interp', seed: int = 0, *, dataset_cfg: dict,
                  noise_mode: str = None) -> Dataset:
    """Apply the protocol of a resolved dataset config (split, sparse factor, split time, noise
    mode) to contact data.

    noise_sigma None: use the recorded measurements as they are. A number: draw fresh measurement
    noise of that level on the ground truth (requires true_state; synthetic data and bags written by
    `contact-estimator generate` have it). Deterministic given `seed`.
    """
    if density not in DENSITIES:
        raise ValueError(f'density must be one of {DENSITIES}, got {density!r}')
    if scope not in SCOPES:
        raise ValueError(f'scope must be one of {SCOPES}, got {scope!r}')
    cfg = dataset_cfg
    split_cfg, scope_cfg = cfg.get('split', {}), cfg.get('scope', {})
    noise_mode = noise_mode or cfg.get('noise', {}).get('mode', 'relative')
    f_train, f_val = float(split_cfg.get('train', 0.7)), float(split_cfg.get('val', 0.15))
    f_test = float(split_cfg.get('test', 1.0 - f_train - f_val))
    if min(f_train, f_val, f_test) < 0 or abs(f_train + f_val + f_test - 1.0) > 1e-9:
        raise ValueError(f'split fractions train {f_train:g} + val {f_val:g} + test {f_test:g} '
                         'must be >= 0 and sum to 1')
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
                   dict(data.source), mass=data.mass, cone_epsilon=data.cone_epsilon)
