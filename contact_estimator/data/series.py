"""Per-material contact streams: `MaterialSeries` and `ContactData` (ROS-free, bag-free)."""
from dataclasses import dataclass, field
from typing import Dict, List, Optional

import numpy as np

from contact_estimator.physics.materials import Material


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
        from contact_estimator.data.contact_bag import read_contact_bag
        return read_contact_bag(path, **kwargs)
