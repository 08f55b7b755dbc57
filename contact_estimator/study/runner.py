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
import multiprocessing as mp
import os
import sys
import time
import traceback
from contextlib import contextmanager
from pathlib import Path
from typing import Optional

import numpy as np

from contact_estimator.study.cells import code_hash, expand_cells, study_hash, versions
from contact_estimator.study.evaluate import evaluate_model
from contact_estimator.study.results import SCHEMA, load_results, records_of, write_results

# ----------------------------------------------------------------------------- one cell (worker)
_WORKER: dict = {}


def init_worker(payload: dict, threads: int = 1) -> None:
    import torch
    torch.set_num_threads(int(threads))
    _WORKER.clear()
    _WORKER.update(payload)


def run_cell_in_worker(cell: dict) -> dict:
    """Train + evaluate one cell with the worker's ground truth and config; never raises."""
    t0 = time.perf_counter()
    try:
        import torch

        from contact_estimator.data.protocol import build_dataset
        from contact_estimator.physics.lugre import PhysicsConfig
        from contact_estimator.training.trainer import train_model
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


@contextmanager
def single_thread_env():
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
    from contact_estimator.data.synthetic import synthetic_contact_data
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
        bar = progress_bar_cells(len(todo), progress)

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
                init_worker(payload, threads=1)
                try:
                    for cell in todo:
                        handle(run_cell_in_worker(cell))
                finally:
                    torch.set_num_threads(old_threads)
            else:
                ctx = mp.get_context('spawn')
                with single_thread_env():
                    pool = ctx.Pool(min(workers, len(todo)), initializer=init_worker,
                                    initargs=(payload, 1))
                try:
                    for res in pool.imap_unordered(run_cell_in_worker, todo):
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
        from contact_estimator.study.report import write_report
        fig_paths = []
        if figures:
            from contact_estimator.study.figures import make_figures
            fig_paths = make_figures(results, out_dir)
        summary['report'] = str(write_report(results, out_dir, figures=fig_paths))
    log(f'study: {n_ok} cells ran, {n_failed} failed, {skipped} skipped in {wall:.1f} s'
        + (f' ({summary["cells_per_min"]:.2f} cells/min)' if summary['cells_per_min'] else '')
        + (f'; report {summary.get("report")}' if make_report else ''))
    return summary


class NoBar:
    def update(self, n=1):
        pass

    def set_postfix_str(self, *a, **k):
        pass

    def close(self):
        pass


def progress_bar_cells(total, enabled):
    if not enabled:
        return NoBar()
    from tqdm import tqdm
    return tqdm(total=total, desc='study cells', unit='cell', dynamic_ncols=True, file=sys.stderr)
