"""Training configuration: the resolved config of config/training.yaml (+ preset, overrides), method lists."""
from typing import Optional, Union

from contact_estimator.config import deep_update, load_yaml

METHODS = ('data', 'pinn', 'pinn_penalty', 'ude')


COLLOCATIONS = ('paper', 'dense')


PRESETS = ('paper', 'demo', 'quick')


PHYSICS_METHODS = ('pinn', 'pinn_penalty', 'ude')


# ---------------------------------------------------------------------------------- config
def training_config(preset: Optional[str] = None, path=None, overrides: Optional[dict] = None) -> dict:
    """Resolved training config: base of `path` (default config/training.yaml) + preset + overrides."""
    raw = load_yaml(path or 'training')
    presets = raw.pop('presets', {}) or {}
    if preset is not None:
        if preset not in presets:
            raise ValueError(f'unknown training preset {preset!r}; known: {sorted(presets)}')
        raw = deep_update(raw, presets[preset])
        raw['preset'] = preset
    else:
        raw.setdefault('preset', 'paper')
    return deep_update(raw, overrides or {})


def resolve_config(train_cfg: Union[None, str, dict]) -> dict:
    """Accepts None (paper preset), a preset name, or a (possibly partial) config dict."""
    if train_cfg is None:
        return training_config('paper')
    if isinstance(train_cfg, str):
        return training_config(train_cfg)
    cfg = dict(train_cfg)
    preset = cfg.pop('preset', None)
    presets = cfg.pop('presets', None)
    base = training_config(preset if preset in (presets or {}) or preset in PRESETS else None)
    return deep_update(base, cfg)
