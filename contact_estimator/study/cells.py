"""The study grid: the study config, its hash, and the cells (one trained model each)."""
import copy
import math
import platform
import subprocess
from functools import lru_cache
from pathlib import Path
from typing import List, Optional

import numpy as np

from contact_estimator import __version__
from contact_estimator.config import config_hash, load_config
from contact_estimator.physics.materials import load_materials
from contact_estimator.study.classical import settings as classical_settings
from contact_estimator.training.config import COLLOCATIONS, METHODS, PHYSICS_METHODS


# ----------------------------------------------------------------------------- configuration
def load_study_config(path=None, quick: bool = False) -> dict:
    """config/study.yaml, then the variant or overrides file `path`, then (quick) the
    config/study.quick.yaml variant; unknown keys are refused (config.load_config)."""
    cfg = load_config('study', path, 'study.quick' if quick else None)
    cfg['quick'] = bool(quick)
    grid = cfg['grid']
    for key in ('densities', 'noise', 'scopes', 'methods', 'seeds'):
        if not grid.get(key):
            raise ValueError(f'study config grid.{key} must be a non-empty list')
    grid_methods = [m for m in METHODS if m != 'ude']
    bad = sorted(set(grid['methods']) - set(grid_methods))
    if bad:
        raise ValueError(f'study config grid.methods: unknown {bad} ({", ".join(grid_methods)}; '
                         'the UDE has its own "ude" section)')
    classical_settings(cfg)          # refuses unknown classical estimators and keys
    bad = sorted(set(grid.get('collocation', ['paper'])) - set(COLLOCATIONS))
    if bad:
        raise ValueError(f'study config grid.collocation: unknown {bad} ({", ".join(COLLOCATIONS)})')
    return cfg


def resolve_training_config(spec: dict) -> dict:
    """config/training.yaml, then preset `spec['preset']`, then `spec['overrides']`
    (training.training_config of the models layer)."""
    from contact_estimator.training.config import training_config
    spec = spec or {}
    return training_config(preset=spec.get('preset'), overrides=spec.get('overrides') or {})


def versions() -> dict:
    import torch
    out = {'contact_estimator': __version__, 'torch': torch.__version__, 'numpy': np.__version__,
           'python': platform.python_version()}
    try:
        out['git_commit'] = subprocess.run(
            ['git', 'rev-parse', '--short', 'HEAD'], cwd=Path(__file__).resolve().parent,
            capture_output=True, text=True, timeout=5).stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        out['git_commit'] = None
    return out


# The code that determines a cell's numbers: these packages (every module in them) and modules
# (hashed per cell, see code_hash; the head and every worker must agree on it).
NUMERIC_CODE = ('contact_estimator.config', 'contact_estimator.physics', 'contact_estimator.data',
                'contact_estimator.models', 'contact_estimator.training',
                'contact_estimator.observer', 'contact_estimator.study.cell_task',
                'contact_estimator.study.classical',
                'contact_estimator.study.evaluate', 'contact_estimator.study.metrics')


# The code of each kind of cell, a subset of NUMERIC_CODE: a trained cell runs no observer and no
# classical estimator (test_study_cell_code runs trained cells in a fresh process under a profile
# hook and checks which functions run), so a change there leaves the trained cells of a study
# valid; a classical cell is cheap and takes all of it.
_NOT_TRAINED = ('contact_estimator.observer', 'contact_estimator.study.classical')
CELL_CODE = {'trained': tuple(m for m in NUMERIC_CODE if m not in _NOT_TRAINED),
             'classical': NUMERIC_CODE}


def cell_code_kind(cell: dict) -> str:
    return 'classical' if cell.get('kind') == 'classical' else 'trained'


def _package_root() -> Path:
    return Path(__file__).resolve().parent.parent


def _module_paths(name: str):
    """(path relative to the package root, is a package) of a module of NUMERIC_CODE."""
    rel = name.split('.', 1)[1].replace('.', '/')
    return (rel, True) if (_package_root() / rel).is_dir() else (rel + '.py', False)


def numeric_sources(modules=NUMERIC_CODE) -> List[Path]:
    """The source files of `modules` (default NUMERIC_CODE): every .py under a package, sorted,
    or the module's file; found on disk without importing them (not a hand list, and not what
    happens to be in sys.modules: the same on the head and on every worker). code_hash_at lists
    the same files at a git commit."""
    root, files = _package_root(), []
    for name in modules:
        rel, package = _module_paths(name)
        files += sorted((root / rel).rglob('*.py')) if package else [root / rel]
    return files


def _digest(items) -> str:
    import hashlib
    h = hashlib.sha256()
    for rel, data in items:
        h.update(rel.encode())
        h.update(data)
    return h.hexdigest()[:12]


def code_hash(modules=NUMERIC_CODE) -> str:
    """Short hash of the numeric code (relative path and bytes of every file of numeric_sources),
    recorded per cell."""
    root = _package_root()
    return _digest((path.resolve().relative_to(root).as_posix(), path.read_bytes())
                   for path in numeric_sources(modules))


@lru_cache(maxsize=None)
def _kind_code_hash(kind: str) -> str:
    return code_hash(CELL_CODE[kind])


def cell_code_hash(cell: dict) -> str:
    """The hash of the code that decides this cell's numbers (CELL_CODE of its kind)."""
    return _kind_code_hash(cell_code_kind(cell))


@lru_cache(maxsize=None)
def code_hash_at(commit: str, modules=NUMERIC_CODE) -> Optional[str]:
    """code_hash(modules) of the package at git `commit`: the same files in the same order, read
    with `git show`; None without git, a checkout of the package or that commit."""
    def git(*args, text=True):
        return subprocess.run(['git', '-C', str(_package_root()), *args], capture_output=True,
                              text=text, timeout=30, check=True).stdout
    try:
        prefix = git('rev-parse', '--show-prefix').strip()        # e.g. 'contact_estimator/'
        items = []
        for name in modules:
            rel, package = _module_paths(name)
            if package:
                listed = git('ls-tree', '-r', '--full-tree', '--name-only', commit, '--',
                             prefix + rel).split()
                files = sorted(Path(f[len(prefix):]) for f in listed if f.endswith('.py'))
            else:
                files = [Path(rel)]
            for f in files:
                items.append((f.as_posix(), git('show', f'{commit}:{prefix}{f.as_posix()}',
                                                text=False)))
    except (OSError, ValueError, subprocess.SubprocessError):
        return None
    return _digest(items)


def recorded_cell_code_hash(info: dict) -> Optional[str]:
    """The cell_code_hash a finished cell of results.json was computed with: recorded, or (a cell
    recorded before the per-kind hash) that of its git commit, if the commit's numeric code is
    the code the cell recorded (its code_hash; not a tree changed since the commit); else None."""
    if info.get('cell_code_hash'):
        return info['cell_code_hash']
    commit, full = info.get('git_commit'), info.get('code_hash')
    if not commit or not full or code_hash_at(commit) != full:
        return None
    return code_hash_at(commit, CELL_CODE[cell_code_kind(info.get('cell') or {})])


# training-config keys added after committed runs, at the value that reproduces those runs: left
# out of the hash at that value, so that adding them does not make the committed results stale
HASH_NEUTRAL_TRAINING = {('loss', 'physics', 'collocation_materials'): 'all',
                         ('schedule', 'stage3', 'direction'): 'two_loop',
                         ('schedule', 'stage2', 'collocation'): None,
                         ('loss', 'physics', 'onset_until'): 0.0,
                         ('loss', 'physics', 'onset_dt'): 0.001}


def _without_neutral(training_cfg: dict) -> dict:
    out = copy.deepcopy(training_cfg)
    for path, neutral in HASH_NEUTRAL_TRAINING.items():
        parent = out
        for key in path[:-1]:
            parent = parent.get(key) if isinstance(parent, dict) else None
        if isinstance(parent, dict) and parent.get(path[-1], neutral) == neutral:
            parent.pop(path[-1], None)
    return out


def hash_basis(cfg: dict, training_cfg: dict, dataset_cfg: dict, materials) -> dict:
    vers = versions()
    classical = {k: v for k, v in classical_settings(cfg).items() if k != 'methods'}
    return {'training': _without_neutral(training_cfg), 'dataset': dataset_cfg,
            **({'classical': classical} if classical_settings(cfg)['methods'] else {}),
            'materials': [m.to_dict() for m in materials],
            'evaluation': cfg['evaluation'], 'ude': {k: v for k, v in (cfg.get('ude') or {}).items()
                                                     if k not in ('conditions', 'collocation')},
            'versions': {k: vers[k] for k in ('contact_estimator', 'torch')}}


def study_hash(cfg: dict):
    """(config hash, resolved training config, dataset config, materials) of a study config."""
    dataset_cfg = load_config('dataset', cfg.get('dataset_config'))
    materials = load_materials(cfg.get('materials_config', 'materials'))
    training_cfg = resolve_training_config(cfg['training'])
    return (config_hash(hash_basis(cfg, training_cfg, dataset_cfg, materials)), training_cfg,
            dataset_cfg, materials)


# ----------------------------------------------------------------------------- the grid
def cell_id(c: dict) -> str:
    return (f"{c['density']}_n{c['noise']:g}_{c['scope']}_{c['method']}_{c['collocation']}"
            f"_s{c['seed']}")


def expand_cells(cfg: dict) -> List[dict]:
    """Every cell of the grid, in run order (see below)."""
    grid = cfg['grid']
    colls = list(grid.get('collocation') or ['paper'])
    cells = []
    ude = cfg.get('ude') or {}
    # Order: seeds outermost, so an interrupted (or time-boxed) run holds complete seeds; within a
    # seed the UDE cells first, then interp before extrap and dense/sparse side by side, so a partial
    # run fills every table and the sparse-vs-dense comparison early.
    for seed in grid['seeds']:
        for cond in ude.get('conditions') or []:
            for coll in ude.get('collocation') or ['paper']:
                cells.append({'kind': 'ude', 'density': cond['density'],
                              'noise': float(cond['noise']), 'scope': cond['scope'],
                              'method': 'ude', 'collocation': coll, 'seed': int(seed)})
        for scope in grid['scopes']:
            for noise in grid['noise']:
                for density in grid['densities']:
                    for method in grid['methods']:
                        for coll in (colls if method in PHYSICS_METHODS else ['none']):
                            cells.append({'kind': 'ablation', 'density': density,
                                          'noise': float(noise), 'scope': scope, 'method': method,
                                          'collocation': coll, 'seed': int(seed)})
                    for method in classical_settings(cfg)['methods']:   # study.classical
                        cells.append({'kind': 'classical', 'density': density,
                                      'noise': float(noise), 'scope': scope, 'method': method,
                                      'collocation': 'none', 'seed': int(seed)})
    seen, out = set(), []
    for c in cells:
        c['id'] = cell_id(c)
        if c['id'] not in seen:
            seen.add(c['id'])
            out.append(c)
    return out


def is_figure_cell(cfg: dict, cell: dict) -> bool:
    fig = (cfg.get('figures') or {}).get('condition') or {}
    same = (cell['density'] == fig.get('density') and cell['scope'] == fig.get('scope')
            and math.isclose(cell['noise'], float(fig.get('noise', -1))))
    return same or cell['method'] == 'ude'
