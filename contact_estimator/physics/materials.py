"""The material table: LuGre contact parameters of each material and its study split."""
from dataclasses import asdict, dataclass
from typing import List, Optional, Sequence

import numpy as np

from contact_estimator.config import load_yaml

TRAIN = 'train'
ZERO_SHOT = 'zero_shot'
# Parameters a model may see (c_n is deliberately excluded: the UDE must discover it).
DESCRIPTOR_KEYS = ('k', 'sigma0', 'mu', 'v_s')
# Every physical parameter of a material, in table order.
PARAMETER_KEYS = ('k', 'c_n', 'sigma0', 'mu', 'v_s')


@dataclass(frozen=True)
class Material:
    name: str
    k: float        # normal stiffness [N/m]
    c_n: float      # normal damping [N s/m]
    sigma0: float   # bristle stiffness [N/m]
    mu: float       # Coulomb friction coefficient [-]
    v_s: float      # Stribeck-like velocity scale [m/s]
    split: str = TRAIN
    id: Optional[int] = None

    def descriptor(self) -> np.ndarray:
        """(k, sigma0, mu, v_s): what a model is allowed to know about the material."""
        return np.array([getattr(self, key) for key in DESCRIPTOR_KEYS], dtype=np.float64)

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> 'Material':
        missing = [key for key in ('name',) + PARAMETER_KEYS if key not in d]
        if missing:
            raise ValueError(f'material entry {d!r} lacks {missing}')
        for key in PARAMETER_KEYS:
            value = float(d[key])
            if not np.isfinite(value) or value <= 0:
                raise ValueError(f'material {d["name"]!r}: {key} must be finite and > 0, got {value}')
        split = d.get('split', TRAIN)
        if split not in (TRAIN, ZERO_SHOT):
            raise ValueError(f'material {d["name"]!r}: split must be {TRAIN!r} or {ZERO_SHOT!r}')
        return cls(name=str(d['name']), **{key: float(d[key]) for key in PARAMETER_KEYS},
                   split=split, id=d.get('id'))


def load_materials(path='materials') -> List[Material]:
    cfg = load_yaml(path)
    if 'materials' not in cfg:
        raise ValueError(f'{path}: no "materials" list')
    mats = [Material.from_dict(d) for d in cfg['materials']]
    names = [m.name for m in mats]
    if len(set(names)) != len(names):
        raise ValueError(f'{path}: duplicate material names in {names}')
    return mats


def index_of(materials: Sequence[Material], name: str) -> int:
    """Position of material `name` in `materials` (KeyError naming the known ones): the one lookup
    by name of the package (`lookup` returns the material itself)."""
    for i, m in enumerate(materials):
        if m.name == name:
            return i
    raise KeyError(f'unknown material {name!r}; known: {sorted(m.name for m in materials)}')


def lookup(materials: Sequence[Material], name: str) -> Material:
    return materials[index_of(materials, name)]
