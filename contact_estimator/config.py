"""Locating and loading the YAML configuration files under `config/`.

Lookup order for the config folder: $CONTACT_ESTIMATOR_CONFIG_DIR, the source tree's `config/`
(next to this package), then the installed `share/contact_estimator/config` (ament index).
"""
import copy
import hashlib
import json
import os
from pathlib import Path

import yaml

PACKAGE = 'contact_estimator'


def config_dir() -> Path:
    env = os.environ.get('CONTACT_ESTIMATOR_CONFIG_DIR')
    if env:
        return Path(env)
    source = Path(__file__).resolve().parent.parent / 'config'
    if source.is_dir():
        return source
    try:
        from ament_index_python.packages import get_package_share_directory
        share = Path(get_package_share_directory(PACKAGE)) / 'config'
        if share.is_dir():
            return share
    except Exception:  # noqa: BLE001 - ament index absent or package not installed
        pass
    raise FileNotFoundError(
        'contact_estimator config/ folder not found: set CONTACT_ESTIMATOR_CONFIG_DIR')


def share_dir() -> Path:
    """Folder holding config/ and msg_bags/ (source tree or installed share)."""
    return config_dir().parent


def load_yaml(name_or_path) -> dict:
    """Load `name_or_path`: a path to a YAML file, or a bare name ('dataset') under config/."""
    path = Path(name_or_path)
    if not path.suffix:
        path = config_dir() / f'{name_or_path}.yaml'
    elif not path.exists() and not path.is_absolute():
        candidate = config_dir() / path
        if candidate.exists():
            path = candidate
    if not path.exists():
        raise FileNotFoundError(f'config file not found: {path}')
    with open(path, encoding='utf-8') as f:
        data = yaml.safe_load(f) or {}
    if not isinstance(data, dict):
        raise ValueError(f'config file {path} must hold a mapping, got {type(data).__name__}')
    return data


def deep_update(base: dict, override: dict) -> dict:
    """Return a copy of `base` with `override` merged in recursively."""
    out = copy.deepcopy(base)
    for key, value in (override or {}).items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = deep_update(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def config_hash(cfg) -> str:
    """Stable short hash of a JSON-able config (sorted keys)."""
    blob = json.dumps(cfg, sort_keys=True, default=str).encode()
    return hashlib.sha256(blob).hexdigest()[:16]
