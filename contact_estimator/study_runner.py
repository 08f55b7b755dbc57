"""`contact-estimator study`: the factorial study of issue 5 (grid, parallel cells, resume, report).

    contact-estimator study [--config config/study.yaml] [--quick] [--workers N] --out reports/<name>/

One *cell* = one trained model (density, noise, scope, method, collocation, seed), evaluated into
metric records. Cells are independent: they run in worker processes (multiprocessing `spawn`
context, one torch thread each), results.json is rewritten after every finished cell, and a rerun
skips the cells already there for the same config hash (resume). Then `study_report` writes
report.md (tables like the paper's Tables 1, 2, 3, 6, 7 and the verdict) and `study_figures` the PNGs.

results.json layout:
    schema, config_hash, config (effective study config incl. the resolved training config),
    versions, cells {cell_id: {status, wall_s, finished, ...}}, failures {cell_id: error},
    records [{cell, config_hash, kind, density, noise, scope, method, collocation, seed, material,
              metric, value}]   (one record per condition x method x seed x metric [x material])

config_hash covers everything that changes a cell's numbers (training config, dataset protocol,
material table, evaluation settings, package and torch versions) but not the grid lists, so a
study extended by seeds or conditions reuses the cells it already has.
"""
import argparse
import json
import math
import multiprocessing as mp
import os
import platform
import subprocess
import sys
import time
import traceback
from contextlib import contextmanager
from pathlib import Path
from typing import Dict, List, Optional

import numpy as np

from . import __version__
from .config import config_hash, deep_update, load_yaml
from .materials import ZERO_SHOT, load_materials

SCHEMA = 'contact_estimator.study/1'
PHYSICS_METHODS = ('pinn', 'pinn_penalty', 'ude')
STATE_CHANNELS = ('delta', 'v', 'z', 'f_n', 'f_t')


# ----------------------------------------------------------------------------- configuration
def load_study_config(path=None, quick: bool = False) -> dict:
    cfg = load_yaml(path or 'study')
    base = cfg.pop('extends', None)
    if base:                 # a variant study: the named config, with this file merged on top
        cfg = deep_update(load_study_config(base, quick=False), cfg)
        cfg.pop('quick', None)
    quick_cfg = cfg.pop('quick', None) or {}
    if quick:
        cfg = deep_update(cfg, quick_cfg)
    cfg['quick'] = bool(quick)
    for key in ('grid', 'training', 'evaluation'):
        if key not in cfg:
            raise ValueError(f'study config lacks the "{key}" section')
    grid = cfg['grid']
    for key in ('densities', 'noise', 'scopes', 'methods', 'seeds'):
        if not grid.get(key):
            raise ValueError(f'study config grid.{key} must be a non-empty list')
    bad = sorted(set(grid['methods']) - {'data', 'pinn', 'pinn_penalty'})
    if bad:
        raise ValueError(f'study config grid.methods: unknown {bad} (data, pinn, pinn_penalty; '
                         'the UDE has its own "ude" section)')
    bad = sorted(set(grid.get('collocation', ['paper'])) - {'paper', 'dense'})
    if bad:
        raise ValueError(f'study config grid.collocation: unknown {bad} (paper, dense)')
    return cfg


def resolve_training_config(spec: dict) -> dict:
    """config/training.yaml, then preset `spec['preset']`, then `spec['overrides']`
    (training.training_config of the models layer)."""
    from .training import training_config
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


CODE_FILES = ('training.py', 'networks.py', 'residuals.py', 'contact_model.py', 'dataset.py',
              'physics.py', 'ode_solver.py', 'forcing.py', 'materials.py', 'metrics.py',
              'study_runner.py')


def code_hash() -> str:
    """Short hash of the source files that determine a cell's numbers (recorded per cell)."""
    import hashlib
    h = hashlib.sha256()
    root = Path(__file__).resolve().parent
    for name in CODE_FILES:
        path = root / name
        h.update(name.encode())
        h.update(path.read_bytes() if path.exists() else b'<missing>')
    return h.hexdigest()[:12]


def hash_basis(cfg: dict, training_cfg: dict, dataset_cfg: dict, materials) -> dict:
    vers = versions()
    return {'training': training_cfg, 'dataset': dataset_cfg,
            'materials': [m.to_dict() for m in materials],
            'evaluation': cfg['evaluation'], 'ude': {k: v for k, v in (cfg.get('ude') or {}).items()
                                                     if k not in ('conditions', 'collocation')},
            'versions': {k: vers[k] for k in ('contact_estimator', 'torch')}}


def study_hash(cfg: dict):
    """(config hash, resolved training config, dataset config, materials) of a study config."""
    dataset_cfg = load_yaml(cfg.get('dataset_config', 'dataset'))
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


# ----------------------------------------------------------------------------- evaluation
def _predict(model, material, t):
    p = model.predict(material, np.asarray(t, dtype=np.float64))
    return {name: np.asarray(getattr(p, name), dtype=np.float64) for name in STATE_CHANNELS}


def _state(pred):
    return np.stack([pred['delta'], pred['v'], pred['z']], axis=1)


def _groups(samples):
    for idx in np.unique(samples.material_index):
        yield int(idx), samples.material_index == idx


def evaluate_model(model, ds, data, phys, cell: dict, cfg: dict):
    """Metric records [(metric, value, material)] and figure arrays of one trained model."""
    from . import metrics, residuals
    import torch
    ev = cfg['evaluation']
    dt, eps = float(ev.get('residual_dt', 0.01)), float(ev.get('cone_epsilon', 0.01))
    mats = ds.materials
    truth_std = {s.material.name: np.std(s.true_state, axis=0) for s in data.series}
    recs = []

    def add(metric, value, material=None):
        recs.append((metric, float(value), material))

    def split_metrics(samples, prefix):
        """Pooled + per-material metrics of predictions on `samples` (ground truth y_true)."""
        cols = {k: [] for k in ('pd', 'pv', 'pfn', 'pft', 'truth', 'k', 's0', 'mu', 'r1', 'r2', 'r3')}
        per_mat_nmae = {}
        for idx, mask in _groups(samples):
            mat = mats[idx]
            t, truth = samples.t[mask], samples.y_true[mask]
            pred = _predict(model, mat, t)
            pm, pp = _predict(model, mat, t - dt), _predict(model, mat, t + dt)
            with torch.no_grad():
                r = residuals.lugre_residuals(
                    torch.as_tensor(_state(pm)), torch.as_tensor(_state(pred)),
                    torch.as_tensor(_state(pp)), dt, mat.k, mat.c_n, mat.v_s, phys.mass,
                    torch.as_tensor(np.asarray(phys.forcing(t), dtype=np.float64)))
            for name, arr in zip(('r1', 'r2', 'r3'), r):
                cols[name].append(arr.numpy())
            n = len(t)
            cols['pd'].append(pred['delta'])
            cols['pv'].append(pred['v'])
            cols['pfn'].append(pred['f_n'])
            cols['pft'].append(pred['f_t'])
            cols['truth'].append(truth)
            for key, val in (('k', mat.k), ('s0', mat.sigma0), ('mu', mat.mu)):
                cols[key].append(np.full(n, val))
            m = metrics.state_force_mae(pred['delta'], pred['v'], pred['f_n'], pred['f_t'], truth,
                                        mat.k, mat.sigma0)
            for key, val in m.items():
                add(f'{prefix}{key}', val, mat.name)
            nmae = metrics.normalized_mae(pred['delta'], truth[:, 0], truth_std[mat.name][0])
            per_mat_nmae[mat.name] = nmae
            add(f'{prefix}nmae_delta', nmae, mat.name)
            add(f'{prefix}violation_rate', metrics.violation_rate(pred['f_n'], pred['f_t'], mat.mu, eps),
                mat.name)
        cat = {k: np.concatenate(v) if v else np.zeros(0) for k, v in cols.items()}
        if len(cat['pd']) == 0:
            return per_mat_nmae
        m = metrics.state_force_mae(cat['pd'], cat['pv'], cat['pfn'], cat['pft'], cat['truth'],
                                    cat['k'], cat['s0'])
        for key, val in m.items():
            add(f'{prefix}{key}', val)
        for key, val in metrics.rms_residuals(cat['r1'], cat['r2'], cat['r3']).items():
            add(f'{prefix}{key}', val)
        add(f'{prefix}violation_rate', metrics.violation_rate(cat['pfn'], cat['pft'], cat['mu'], eps))
        fn_true, ft_true = cat['k'] * cat['truth'][:, 0], cat['s0'] * cat['truth'][:, 2]
        add(f'{prefix}violation_rate_truth', metrics.violation_rate(fn_true, ft_true, cat['mu'], eps))
        add(f'{prefix}nmae_delta', float(np.mean(list(per_mat_nmae.values()))))
        return per_mat_nmae

    reg = split_metrics(ds.test, '')
    if cell['scope'] == 'extrap':     # the temporal-extrapolation metric of Table 6, named as such
        add('extrap_mae_delta', next(v for m, v, mat in recs if m == 'mae_delta' and mat is None))
    zs = split_metrics(ds.zero_shot, 'zs_') if len(ds.zero_shot) else {}
    if reg and zs:
        add('zs_gap_nmae_delta', metrics.relative_gap(np.mean(list(zs.values())),
                                                      np.mean(list(reg.values()))))
    hist = getattr(model, 'history', None) or {}
    for name, val in (_final_residual_weights(hist) or {}).items():
        add(f'residual_weight_{name}', val)

    arrays = {}
    if is_figure_cell(cfg, cell):
        t_grid = data.series[0].t
        show = [i for i, m in enumerate(mats) if m.split == ZERO_SHOT]
        arrays['t'] = t_grid.astype(np.float32)
        arrays['zs_names'] = np.array([mats[i].name for i in show])
        arrays['zs_truth'] = np.stack([data.series[i].true_state for i in show]).astype(np.float32)
        arrays['zs_pred'] = np.stack([np.stack([_predict(model, mats[i], t_grid)[c] for c in
                                                STATE_CHANNELS], axis=1) for i in show]
                                     ).astype(np.float32)
        arrays['zs_sample_mat'] = np.array([mats[i].name for i in ds.zero_shot.material_index])
        arrays['zs_sample_t'] = ds.zero_shot.t.astype(np.float32)
        arrays['zs_sample_y'] = ds.zero_shot.y.astype(np.float32)
    if cell['method'] == 'ude':
        ude = cfg.get('ude') or {}
        lo, hi = ude.get('v_range', [-0.3, 0.3])
        v = np.linspace(float(lo), float(hi), int(ude.get('v_points', 61)))
        g_all = []
        for mat in mats:
            g = np.asarray(model.ude_g(mat, v), dtype=np.float64).ravel()
            g_all.append(g)
            for key, val in metrics.ude_recovery(v, g, mat.c_n).items():
                add(f'ude_{key}', val, mat.name)
        arrays['ude_v'] = v.astype(np.float32)
        arrays['ude_g'] = np.stack(g_all).astype(np.float32)
        arrays['ude_names'] = np.array([m.name for m in mats])
        arrays['ude_c_n'] = np.array([m.c_n for m in mats], dtype=np.float32)
    return recs, arrays


def _final_residual_weights(history) -> Optional[Dict[str, float]]:
    """The adaptive residual weights at the end of training, if the model's history logs them."""
    if not isinstance(history, dict):
        return None
    for key in ('residual_weights', 'final_residual_weights', 'weights'):
        val = history.get(key)
        if isinstance(val, list) and val:
            val = val[-1]
        if isinstance(val, dict) and val:
            try:
                return {str(k): float(v) for k, v in val.items() if k in ('r1', 'r2', 'r3')}
            except (TypeError, ValueError):
                return None
    return None


# ----------------------------------------------------------------------------- one cell (worker)
_WORKER: dict = {}


def _init_worker(payload: dict, threads: int = 1) -> None:
    import torch
    torch.set_num_threads(int(threads))
    _WORKER.clear()
    _WORKER.update(payload)


def _run_cell(cell: dict) -> dict:
    """Train + evaluate one cell with the worker's ground truth and config; never raises."""
    t0 = time.perf_counter()
    try:
        from .dataset import build_dataset
        from .physics import PhysicsConfig
        from .training import train_model
        import torch
        cfg, data = _WORKER['cfg'], _WORKER['data']
        ds = build_dataset(data, cell['density'], cell['noise'], cell['scope'], cell['seed'],
                           dataset_cfg=_WORKER['dataset_cfg'])
        coll = cell['collocation'] if cell['collocation'] != 'none' else 'paper'
        t_train = time.perf_counter()
        model = train_model(ds, cell['method'], _WORKER['training_cfg'], seed=cell['seed'],
                            collocation=coll, progress=False)
        train_s = time.perf_counter() - t_train
        phys = PhysicsConfig.from_config(_WORKER['dataset_cfg'])
        recs, arrays = evaluate_model(model, ds, data, phys, cell, cfg)
        recs.append(('train_wall_s', train_s, None))
        h = model.history
        info = {'n_train': ds.condition['n_train'], 'n_test': ds.condition['n_test'],
                'n_zero_shot': ds.condition['n_zero_shot'], 'torch_threads': torch.get_num_threads(),
                'train_s': round(train_s, 3),
                'stage_s': h['stage_seconds'], 'net_evaluations': h['net_evaluations']}
        return {'cell': cell, 'status': 'ok', 'records': recs, 'arrays': arrays, 'info': info,
                'wall_s': time.perf_counter() - t0}
    except Exception as exc:  # noqa: BLE001 - a failed cell is reported, the study goes on
        return {'cell': cell, 'status': 'failed', 'error': f'{type(exc).__name__}: {exc}',
                'traceback': traceback.format_exc(), 'wall_s': time.perf_counter() - t0}


# ----------------------------------------------------------------------------- results.json
def load_results(path: Path) -> Optional[dict]:
    if not path.exists():
        return None
    try:
        return json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise ValueError(f'{path} is not valid JSON ({exc}); move it away to start afresh') from exc


def write_results(path: Path, results: dict) -> None:
    tmp = path.with_suffix('.json.tmp')
    tmp.write_text(json.dumps(results, indent=1, default=_json_default))
    os.replace(tmp, path)


def _json_default(o):
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    return str(o)


def _clean(value):
    return None if value is None or not math.isfinite(value) else value


def records_of(result: dict, chash: str) -> List[dict]:
    cell = result['cell']
    base = {'cell': cell['id'], 'config_hash': chash, 'kind': cell['kind'],
            'density': cell['density'], 'noise': cell['noise'], 'scope': cell['scope'],
            'method': cell['method'], 'collocation': cell['collocation'], 'seed': cell['seed']}
    return [dict(base, material=mat, metric=metric, value=_clean(value))
            for metric, value, mat in result['records']]


@contextmanager
def _single_thread_env():
    keys = ('OMP_NUM_THREADS', 'MKL_NUM_THREADS', 'OPENBLAS_NUM_THREADS')
    old = {k: os.environ.get(k) for k in keys}
    os.environ.update({k: '1' for k in keys})
    try:
        yield
    finally:
        for k, v in old.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


# ----------------------------------------------------------------------------- the study
def run_study(cfg: dict, out_dir, workers: Optional[int] = None, progress: bool = True,
              make_report: bool = True, figures: bool = True, log=print) -> dict:
    """Run (or resume) the study of `cfg` into `out_dir`; returns a summary dict."""
    from .dataset import synthetic_contact_data
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / 'cells').mkdir(exist_ok=True)
    workers = int(workers if workers is not None else cfg.get('workers', 2))
    if workers < 1:
        raise ValueError(f'--workers must be >= 1, got {workers}')
    chash, training_cfg, dataset_cfg, materials = study_hash(cfg)
    cells = expand_cells(cfg)
    path = out_dir / 'results.json'
    results = load_results(path)
    if results is not None and results.get('config_hash') != chash:
        backup = out_dir / f"results.{results.get('config_hash', 'old')}.json"
        os.replace(path, backup)
        log(f'study: results.json has config hash {results.get("config_hash")} != {chash}: '
            f'moved to {backup.name}, starting afresh')
        results = None
    if results is None:
        results = {'schema': SCHEMA, 'config_hash': chash, 'cells': {}, 'failures': {},
                   'records': []}
    results.update({'config': dict(cfg, training_resolved=training_cfg, dataset=dataset_cfg,
                                   materials=[m.to_dict() for m in materials]),
                    'versions': versions(), 'grid_cells': [c['id'] for c in cells]})
    commit = results['versions'].get('git_commit')
    source = code_hash()
    done = {cid for cid, info in results['cells'].items() if info.get('status') == 'ok'}
    todo = [c for c in cells if c['id'] not in done]
    skipped = len(cells) - len(todo)
    log(f'study: {len(cells)} cells, {skipped} already done (config hash {chash}), '
        f'{len(todo)} to run on {workers} worker(s)')
    t0 = time.perf_counter()
    n_ok = n_failed = 0
    if todo:
        data = synthetic_contact_data(materials, dataset_cfg, noise_sigma=0.0)
        payload = {'cfg': cfg, 'data': data, 'dataset_cfg': dataset_cfg,
                   'training_cfg': training_cfg}
        bar = _progress(len(todo), progress)

        def handle(res):
            nonlocal n_ok, n_failed
            cell = res['cell']
            cid = cell['id']
            results['records'] = [r for r in results['records'] if r['cell'] != cid]
            if res['status'] == 'ok':
                n_ok += 1
                results['records'].extend(records_of(res, chash))
                if res['arrays']:
                    np.savez_compressed(out_dir / 'cells' / f'{cid}.npz', **res['arrays'])
                results['cells'][cid] = {'status': 'ok', 'wall_s': round(res['wall_s'], 3),
                                         'finished': time.strftime('%Y-%m-%dT%H:%M:%S'),
                                         'git_commit': commit, 'code_hash': source,
                                         'cell': {k: v for k, v in cell.items() if k != 'id'},
                                         **res['info']}
                results['failures'].pop(cid, None)
            else:
                n_failed += 1
                results['failures'][cid] = res['error']
                results['cells'][cid] = {'status': 'failed', 'wall_s': round(res['wall_s'], 3),
                                         'error': res['error']}
                log(f'study: cell {cid} FAILED: {res["error"]}\n{res.get("traceback", "")}')
            write_results(path, results)
            bar.set_postfix_str(f'{cid} {res["wall_s"]:.0f}s', refresh=False)
            bar.update(1)

        write_results(path, results)
        try:
            if workers == 1:
                import torch
                old_threads = torch.get_num_threads()
                _init_worker(payload, threads=1)
                try:
                    for cell in todo:
                        handle(_run_cell(cell))
                finally:
                    torch.set_num_threads(old_threads)
            else:
                ctx = mp.get_context('spawn')
                with _single_thread_env():
                    pool = ctx.Pool(min(workers, len(todo)), initializer=_init_worker,
                                    initargs=(payload, 1))
                try:
                    for res in pool.imap_unordered(_run_cell, todo):
                        handle(res)
                    pool.close()
                except BaseException:
                    pool.terminate()
                    raise
                finally:
                    pool.join()
        finally:
            bar.close()
    else:
        write_results(path, results)
    wall = time.perf_counter() - t0
    if todo:        # the run log: wall time of each (resumed) run, for benchmarks and the report
        results.setdefault('runs', []).append({
            'finished': time.strftime('%Y-%m-%dT%H:%M:%S'), 'wall_s': round(wall, 1),
            'workers': workers, 'ran': n_ok + n_failed, 'ok': n_ok, 'failed': n_failed,
            'skipped': skipped})
        write_results(path, results)
    summary = {'cells': len(cells), 'skipped': skipped, 'ran': n_ok + n_failed, 'ok': n_ok,
               'failed': n_failed, 'wall_s': wall, 'workers': workers, 'config_hash': chash,
               'cells_per_min': (n_ok / (wall / 60.0)) if n_ok and wall > 0 else None,
               'results': str(path)}
    if make_report:
        from .study_report import write_report
        fig_paths = []
        if figures:
            from .study_figures import make_figures
            fig_paths = make_figures(results, out_dir)
        summary['report'] = str(write_report(results, out_dir, figures=fig_paths))
    log(f'study: {n_ok} cells ran, {n_failed} failed, {skipped} skipped in {wall:.1f} s'
        + (f' ({summary["cells_per_min"]:.2f} cells/min)' if summary['cells_per_min'] else '')
        + (f'; report {summary.get("report")}' if make_report else ''))
    return summary


class _NoBar:
    def update(self, n=1):
        pass

    def set_postfix_str(self, *a, **k):
        pass

    def close(self):
        pass


def _progress(total, enabled):
    if not enabled:
        return _NoBar()
    from tqdm import tqdm
    return tqdm(total=total, desc='study cells', unit='cell', dynamic_ncols=True, file=sys.stderr)


# ----------------------------------------------------------------------------- CLI
def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog='contact-estimator study',
        description='Run the factorial study of the paper (ablation grid, zero-shot, temporal '
                    'extrapolation, UDE recovery) and write results.json, report.md and figures.')
    p.add_argument('--config', default=None,
                   help='study config YAML (default: config/study.yaml of the package)')
    p.add_argument('--quick', action='store_true',
                   help="apply the config's `quick` preset (tiny grid, few epochs, 1 seed)")
    p.add_argument('--workers', type=int, default=None,
                   help='parallel worker processes (default: `workers` of the config, 2)')
    p.add_argument('--out', default='reports/study',
                   help='report folder, e.g. reports/<name>/ (default %(default)s)')
    p.add_argument('--list-cells', action='store_true',
                   help='print the cells of the grid (and which are done in --out) and exit')
    p.add_argument('--seeds', type=int, nargs='+', default=None,
                   help='override the grid seeds (e.g. --seeds 0 for a 1-seed subset)')
    p.add_argument('--collocation', nargs='+', choices=('paper', 'dense'), default=None,
                   help='override the collocation options of the physics and UDE cells')
    p.add_argument('--report-only', action='store_true',
                   help='do not train: rewrite report.md and figures from results.json')
    p.add_argument('--no-figures', action='store_true', help='skip the PNG figures')
    p.add_argument('--training-preset', default=None, metavar='PRESET',
                   help='override the training preset of the config (a preset of config/training.yaml, '
                        'e.g. demo for a reduced schedule; labelled in the report)')
    p.add_argument('--label', default=None,
                   help='a line shown at the top of report.md (e.g. what subset this run is)')
    p.add_argument('--no-progress', action='store_true', help='no progress bar')
    return p


def _interrupt(signum, frame):
    raise KeyboardInterrupt(f'signal {signum}')


def main(argv: Optional[List[str]] = None) -> int:
    args = build_parser().parse_args(argv)
    import signal
    import threading
    if threading.current_thread() is not threading.main_thread():
        return _main(args)
    # SIGTERM stops the study cleanly: the pool is terminated, finished cells stay in
    # results.json, a rerun resumes.
    previous = signal.signal(signal.SIGTERM, _interrupt)
    try:
        return _main(args)
    finally:
        signal.signal(signal.SIGTERM, previous)


def _main(args) -> int:
    try:
        cfg = load_study_config(args.config, quick=args.quick)
        if args.seeds is not None:
            cfg['grid']['seeds'] = list(args.seeds)
        if args.collocation is not None:
            cfg['grid']['collocation'] = list(args.collocation)
            if cfg.get('ude'):
                cfg['ude']['collocation'] = list(args.collocation)
        if args.training_preset is not None:
            cfg.setdefault('training', {})['preset'] = args.training_preset
        if args.label:
            cfg['label'] = args.label
        out_dir = Path(args.out)
        if args.list_cells:
            existing = load_results(out_dir / 'results.json') or {}
            same = existing.get('config_hash') == study_hash(cfg)[0]
            done = {k for k, v in (existing.get('cells') or {}).items()
                    if same and v.get('status') == 'ok'}
            cells = expand_cells(cfg)
            for c in cells:
                print(f"{c['id']}{'  (done)' if c['id'] in done else ''}")
            print(f'{len(cells)} cells, {len(done & {c["id"] for c in cells})} done in {out_dir}')
            return 0
        if args.report_only:
            results = load_results(out_dir / 'results.json')
            if results is None:
                print(f'study: no results.json in {out_dir}', file=sys.stderr)
                return 2
            if args.label:
                results.setdefault('config', {})['label'] = args.label
            from .study_report import write_report
            figs = []
            if not args.no_figures:
                from .study_figures import make_figures
                figs = make_figures(results, out_dir)
            print(f'study: wrote {write_report(results, out_dir, figures=figs)}')
            return 0
        summary = run_study(cfg, out_dir, workers=args.workers, progress=not args.no_progress,
                            figures=not args.no_figures)
    except (ValueError, FileNotFoundError, KeyError) as exc:
        print(f'study: error: {exc}', file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print('study: interrupted; finished cells are in results.json (rerun to resume)',
              file=sys.stderr)
        return 130
    return 1 if summary['failed'] else 0


if __name__ == '__main__':
    sys.exit(main())
