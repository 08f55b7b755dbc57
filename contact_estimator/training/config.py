"""Training configuration: config/training.yaml resolved with a preset, a user file and overrides;
the method and collocation lists."""
from typing import Optional, Union

from contact_estimator.config import load_config

METHODS = ('data', 'pinn', 'pinn_penalty', 'pinn_hard', 'ude')
PHYSICS_METHODS = ('pinn', 'pinn_penalty', 'pinn_hard', 'ude')
# methods whose friction cone holds by construction (networks.cone_project), not by a penalty
HARD_CONE_METHODS = ('pinn_hard',)
COLLOCATIONS = ('paper', 'dense')
# 'paper' is config/training.yaml itself; every other preset is the variant config/training.<name>.yaml
PRESETS = ('paper', 'demo', 'quick', 'converged')


def training_config(preset: Optional[str] = None, path=None, overrides: Optional[dict] = None) -> dict:
    """config/training.yaml, then the preset's variant (None or 'paper': none), then the user's
    file `path` (overrides of the default, or a variant with `extends:`), then `overrides`; an
    unknown key anywhere is a ConfigKeyError naming it."""
    if preset not in (None, 'paper') and preset not in PRESETS:
        raise ValueError(f'unknown training preset {preset!r}; known: {list(PRESETS)}')
    variant = None if preset in (None, 'paper') else f'training.{preset}'
    return load_config('training', variant, path, overrides=overrides)


def resolve_config(train_cfg: Union[None, str, dict]) -> dict:
    """None (the paper preset) or a preset name: resolved from config/; a dict: a resolved config,
    used as it is (train_model then reads no config file, so a cell runs on a machine or a Ray
    worker without the package's config/ folder)."""
    if train_cfg is None or isinstance(train_cfg, str):
        return training_config(train_cfg)
    if not isinstance(train_cfg, dict):
        raise TypeError(f'training config must be None, a preset name or a dict, got {type(train_cfg).__name__}')
    return train_cfg
