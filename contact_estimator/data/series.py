"""Per-material contact streams: `MaterialSeries` and `ContactData` (ROS-free, bag-free)."""
from dataclasses import dataclass, field
from typing import Dict, List, Optional

import numpy as np

from contact_estimator.physics.lugre import CONE_EPSILON
from contact_estimator.physics.materials import Material, index_of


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
    """The contact streams of several materials, with the physical constants that belong to them:
    the effective mass m of the dynamics [kg] (the paper does not state it; 1.0 is the project's
    documented choice in config/dataset.yaml) and the cone-violation tolerance [N]."""
    series: List[MaterialSeries]
    source: Dict = field(default_factory=dict)   # provenance: kind, path, sha256, noise, ...
    mass: float = 1.0
    cone_epsilon: float = CONE_EPSILON

    @property
    def materials(self) -> List[Material]:
        return [s.material for s in self.series]

    def get(self, name: str) -> MaterialSeries:
        return self.series[index_of(self.materials, name)]

    def validate(self) -> None:
        for s in self.series:
            s.validate()
