"""The one configuration loader: YAML files under `config/`, their variants, strict merging, hashes.

Lookup order for the config folder: $CONTACT_ESTIMATOR_CONFIG_DIR, the source tree's `config/`
(next to this package), then the installed `share/contact_estimator/config` (ament index).

Every configuration *kind* (``dataset``, ``training``, ``study``) has a shipped default
``config/<kind>.yaml`` that holds every key. A variant is any YAML file that names its parent with
``extends: <name or path>`` and holds only what it changes (``config/training.quick.yaml``,
``config/study.quick.yaml``, ``config/study.physics_weight10.yaml``; a user's own file may extend
one of those or hold overrides of the default directly). `load_config(kind, source, overrides)`
resolves the chain onto the default, then applies `overrides` (e.g. from ``--set``); a key that the
default does not have is an error naming the key and the file it came from (`ConfigKeyError`).
Configs are resolved once, at the top (a CLI, a node, the study), and passed down as dicts.
"""
import copy
import hashlib
import json
import os
from pathlib import Path
from typing import Iterable, Optional, Sequence

import yaml

PACKAGE = 'contact_estimator'
# Subtrees whose keys are free (checked elsewhere): the study's training overrides are training-config
# keys, validated when the training config is resolved.
OPEN_KEYS = {'study': ('training.overrides',)}


class ConfigKeyError(ValueError):
    """A configuration names a key that its kind does not have."""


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


def config_path(name_or_path) -> Path:
    """A path to a YAML file, or a bare name ('dataset', 'training.quick') under config/."""
    text = str(name_or_path)
    path = Path(text)
    if '/' not in text and not text.endswith(('.yaml', '.yml')):
        path = config_dir() / f'{text}.yaml'
    elif not path.exists() and not path.is_absolute() and (config_dir() / path).exists():
        path = config_dir() / path
    if not path.exists():
        raise FileNotFoundError(f'config file not found: {path}')
    return path


def load_yaml(name_or_path) -> dict:
    """The mapping in one YAML file (no variant resolution): see `config_path` for the lookup."""
    path = config_path(name_or_path)
    with open(path, encoding='utf-8') as f:
        data = yaml.safe_load(f) or {}
    if not isinstance(data, dict):
        raise ValueError(f'config file {path} must hold a mapping, got {type(data).__name__}')
    return data


def deep_update(base: dict, override: dict) -> dict:
    """Return a copy of `base` with `override` merged in recursively (any keys accepted)."""
    out = copy.deepcopy(base)
    for key, value in (override or {}).items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = deep_update(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def merge_strict(base: dict, override: dict, origin: str = 'override',
                 open_keys: Sequence[str] = (), _path: str = '') -> dict:
    """`deep_update` that refuses keys `base` does not have (ConfigKeyError naming key and origin).

    A key whose value in `base` is null, or whose dotted path is in `open_keys`, takes any value.
    """
    out = copy.deepcopy(base)
    for key, value in (override or {}).items():
        dotted = f'{_path}{key}'
        if key not in out:
            known = ', '.join(sorted(str(k) for k in out)) or 'none'
            raise ConfigKeyError(f'{origin}: unknown config key {dotted!r} (known at this level: '
                                 f'{known})')
        if dotted in open_keys:
            out[key] = deep_update(out[key] or {}, value) if isinstance(value, dict) else value
        elif isinstance(value, dict) and isinstance(out[key], dict):
            out[key] = merge_strict(out[key], value, origin, open_keys, dotted + '.')
        else:
            out[key] = copy.deepcopy(value)
    return out


def variant_chain(source) -> list:
    """[(origin, mapping without `extends`)] from `source` up its `extends:` chain (child first)."""
    chain, seen = [], set()
    name = source
    while name is not None:
        path = config_path(name)
        if path.resolve() in seen:
            raise ValueError(f'config {path}: `extends` loop')
        seen.add(path.resolve())
        doc = load_yaml(path)
        parent = doc.pop('extends', None)
        chain.append((str(path), doc))
        name = parent
    return chain


def load_config(kind: str, *sources, overrides: Optional[dict] = None) -> dict:
    """The resolved config of `kind`: config/<kind>.yaml, then each source in order with its
    `extends:` chain (a name under config/ or a path; None entries are skipped), then `overrides` —
    every key checked against the default (ConfigKeyError names an unknown key and its file)."""
    default_path = config_path(kind)
    cfg = load_yaml(default_path)
    if 'extends' in cfg:
        raise ValueError(f'{default_path}: the default {kind} config cannot extend another')
    open_keys = OPEN_KEYS.get(kind, ())
    for source in sources:
        if source is None:
            continue
        for origin, doc in reversed(variant_chain(source)):
            if Path(origin).resolve() != default_path.resolve():
                cfg = merge_strict(cfg, doc, origin, open_keys)
    return merge_strict(cfg, overrides or {}, '--set/overrides', open_keys)


def config_hash(cfg) -> str:
    """Stable short hash of a JSON-able config (sorted keys)."""
    blob = json.dumps(cfg, sort_keys=True, default=str).encode()
    return hashlib.sha256(blob).hexdigest()[:16]


def files_sha256(paths: Iterable) -> tuple:
    """(sha256 of the files' bytes in order, [{name, sha256, size}]): the one digest of a bag's
    files, of a checkpoint (one file) or of any file list."""
    total = hashlib.sha256()
    files = []
    for p in map(Path, paths):
        h = hashlib.sha256()
        with open(p, 'rb') as f:
            for block in iter(lambda: f.read(1 << 20), b''):
                h.update(block)
                total.update(block)
        files.append({'name': p.name, 'sha256': h.hexdigest(), 'size': p.stat().st_size})
    return total.hexdigest(), files


def file_sha256(path) -> str:
    """sha256 of one file's bytes."""
    return files_sha256([path])[0]


def parse_overrides(items) -> dict:
    """`KEY=VALUE` strings, KEY a dotted path (e.g. schedule.stage2.lr=5e-4), as one nested
    overrides dict (`contact-estimator train --set`, `bench single_material --override`); VALUE
    read as YAML (null, true, lists), a number where it reads as one (5e-4 too), else a string."""
    out = {}
    for item in items or ():
        key, sep, text = str(item).partition('=')
        path = [part for part in key.strip().split('.') if part]
        if not sep or not path:
            raise ValueError(f'override {item!r}: expected KEY=VALUE, KEY a dotted path '
                             f'(e.g. schedule.stage2.lr=5e-4)')
        value = yaml.safe_load(text)
        if isinstance(value, str):
            try:
                value = float(value)
            except ValueError:
                pass
        node = out
        for part in path[:-1]:
            node = node.setdefault(part, {})
            if not isinstance(node, dict):
                raise ValueError(f'override {item!r}: {part} is set to a value above')
        node[path[-1]] = value
    return out
