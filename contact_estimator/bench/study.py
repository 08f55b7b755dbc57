"""Benchmark of the study runner: its executors, wall time and cells per minute.

Both modes: the whole `--quick` study (tiny grid, quick training preset, 2 workers) run alternately
with the study's Ray executor (an embedded instance started and stopped inside the timing) and
with `SpawnPoolExecutor` (the spawned-process pool the study used before Ray, kept here as the
baseline), `repeats` times each, in the same run; and the overhead of a Ray task on its own: start/stop of the embedded
instance, and the round trip of a cell-sized task (the payload reference in, a real cell's
outcome back) without the training.

quick=False also estimates the full default study, which takes far longer than a benchmark should:
it trains a sample with the full training schedule on the configured workers (Ray executor): one
cell per (method, collocation) variant of the default grid (UDE included) in the condition (dense,
first noise level, interp, first seed), plus the paper-collocation variants at sparse density
(cheap: few training rows). It estimates
    sum over the grid's cells of the sampled time of its (variant, density)
    / measured parallel speed-up (sum of cell times / sample wall time),
using the dense-density time where a (variant, sparse) pair was not sampled (the dense-collocation
variants, whose cost is dominated by the collocation points that both densities share).
Extrapolation cells train on 60 % of the window, so the estimate errs on the slow side for them.
full_default_compute_floor_min: the grid's state-net evaluations (from the sampled cells) x one
bare forward + backward per row, divided by the workers: the time no schedule of this net beats.
"""
import multiprocessing as mp
import os
import statistics
import tempfile
import time
from collections import Counter, defaultdict
from contextlib import contextmanager
from pathlib import Path

from contact_estimator.study.cell_task import run_cell
from contact_estimator.study.cells import expand_cells, load_study_config
from contact_estimator.study.results import load_results
from contact_estimator.study.runner import run_study

GOAL_S = 15 * 60      # issue 5: full default study (3 seeds) <= 15 min on this machine


def _quiet(*a):
    pass


def _variant(c):
    return f"{c['method']}/{c['collocation']}"


# ----------------------------------------------------------------------------- executors
_PAYLOAD: dict = {}


def _init_pool_worker(payload) -> None:
    _PAYLOAD['payload'] = payload


def _pool_cell(cell):
    return run_cell(cell, _PAYLOAD['payload'])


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


class SpawnPoolExecutor:
    """The baseline: the study's executor before Ray, a multiprocessing `spawn` pool of `workers`
    processes (one BLAS/OpenMP thread each, the payload sent once per process)."""
    name = 'spawn-pool'

    def __init__(self, workers: int = 2):
        self.workers = int(workers)
        self.slots = self.workers

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        pass

    def describe(self) -> str:
        return f'{self.workers} spawned processes (benchmark baseline)'

    def map(self, payload, cells):
        cells = list(cells)
        with _single_thread_env():
            pool = mp.get_context('spawn').Pool(min(self.workers, len(cells)),
                                                initializer=_init_pool_worker, initargs=(payload,))
        try:
            yield from pool.imap_unordered(_pool_cell, cells)
            pool.close()
        except BaseException:
            pool.terminate()
            raise
        finally:
            pool.join()


def _timed_quick_study(executor: str, workers: int) -> dict:
    cfg = load_study_config(quick=True)
    runner = SpawnPoolExecutor(workers) if executor == 'pool' else None
    with tempfile.TemporaryDirectory(prefix='bench_study_') as tmp:
        t0 = time.perf_counter()
        summary = run_study(cfg, tmp, workers=workers, progress=False, make_report=False,
                            log=_quiet, executor=runner)
        total = time.perf_counter() - t0
    return {'total_s': round(total, 2), 'cells_s': round(summary.wall_s, 2), 'ok': summary.ok,
            'failed': summary.failed}


def quick_comparison(workers: int = 2, repeats: int = 2) -> dict:
    """--quick study wall time, Ray against the spawn pool, alternating (machine drift cancels)."""
    runs = {'ray': [], 'pool': []}
    for _ in range(repeats):
        for executor in ('pool', 'ray'):
            runs[executor].append(_timed_quick_study(executor, workers))
    med = {k: statistics.median(r['total_s'] for r in v) for k, v in runs.items()}
    cells = runs['ray'][0]['ok']
    return {'workers': workers, 'repeats': repeats, 'cells': cells, 'runs': runs,
            'quick_study_wall_s_ray_median': round(med['ray'], 2),
            'quick_study_wall_s_pool_median': round(med['pool'], 2),
            'ratio_quick_wall_ray_vs_pool': round(med['ray'] / med['pool'], 3),
            'ray_extra_s_per_quick_study': round(med['ray'] - med['pool'], 2),
            'ray_extra_ms_per_cell_incl_startup': round(1000 * (med['ray'] - med['pool'])
                                                        / max(cells, 1), 1)}


def _real_outcome():
    """A real cell's payload and outcome (the cheapest cell of the quick grid, run here)."""
    from contact_estimator.study.runner import make_payload, plan_study
    cfg = load_study_config(quick=True)
    with tempfile.TemporaryDirectory(prefix='bench_study_') as tmp:
        plan = plan_study(cfg, tmp, log=_quiet)
    payload = make_payload(plan, 'cpu')
    cell = next(c for c in plan.cells if c['method'] == 'data' and c['scope'] == 'interp')
    return payload, cell, run_cell(cell, payload)


def _echo_cell(cell, payload, outcome):
    """A Ray task shaped like a cell (payload in, the outcome back) without the training."""
    return outcome


def ray_overhead(n: int = 30) -> dict:
    """Start/stop of the embedded instance; round trip of a cell-sized task, in ms."""
    import pickle

    from contact_estimator.study.ray_session import import_ray, ray_session
    payload, cell, outcome = _real_outcome()
    t0 = time.perf_counter()
    with ray_session(workers=1) as info:
        started = time.perf_counter() - t0
        ray = import_ray(loopback=True)
        task = ray.remote(_echo_cell).options(num_cpus=1)
        payload_ref, outcome_ref = ray.put(payload), ray.put(outcome)
        ray.get(task.remote(cell, payload_ref, outcome_ref), timeout=120)       # worker warm
        times = []
        for _ in range(n):
            t1 = time.perf_counter()
            ray.get(task.remote(cell, payload_ref, outcome_ref), timeout=120)
            times.append(time.perf_counter() - t1)
        t2 = time.perf_counter()
    stop = time.perf_counter() - t2
    return {'embedded_start_s': round(started, 2), 'ray_init_s': info.init_s,
            'embedded_stop_s': round(stop, 2), 'tasks': n,
            'outcome_bytes': len(pickle.dumps(outcome)), 'payload_bytes': len(pickle.dumps(payload)),
            'per_cell_overhead_ms_median': round(1000 * statistics.median(times), 2),
            'per_cell_overhead_ms_max': round(1000 * max(times), 2)}


# ----------------------------------------------------------------------------- full estimate
def sample_configs(cfg: dict) -> list:
    grid = cfg['grid']
    cond = {'density': 'dense', 'noise': grid['noise'][0], 'scope': 'interp'}
    one = dict(densities=[cond['density']], noise=[cond['noise']], scopes=[cond['scope']],
               seeds=[grid['seeds'][0]])
    return [dict(cfg, grid=dict(grid, **one), ude=dict(cfg.get('ude') or {}, conditions=[cond])),
            dict(cfg, grid=dict(grid, **dict(one, densities=['sparse']), collocation=['paper']),
                 ude=dict(cfg.get('ude') or {}, conditions=[]))]


def run_sample(cfg: dict, workers: int):
    """Train the sample (Ray executor); (results.json, totals) of it."""
    totals = Counter()
    with tempfile.TemporaryDirectory(prefix='bench_study_') as tmp:
        for sample_cfg in sample_configs(cfg):
            summary = run_study(sample_cfg, tmp, workers=workers, progress=True,
                                make_report=False, figures=False, log=_quiet)
            totals.update(cells=summary.ok + summary.failed, ok=summary.ok,
                          failed=summary.failed)
            totals['wall_s'] += summary.wall_s
        return load_results(Path(tmp) / 'results.json'), totals


def per_variant_density(results: dict):
    """({(variant, density): [cell wall s]}, {(variant, density): [net evaluations]})."""
    times, evals = defaultdict(list), defaultdict(list)
    for info in results['cells'].values():
        if info.get('status') == 'ok':
            key = (_variant(info['cell']), info['cell']['density'])
            times[key].append(info['wall_s'])
            evals[key].append(info.get('net_evaluations', 0))
    return times, evals


def _lookup(table, c, default=None):
    for key in ((_variant(c), c['density']), (_variant(c), 'dense')):
        if key in table:
            return sum(table[key]) / len(table[key])
    return default


def full_estimate(cfg: dict, workers: int, times, evals, speedup: float) -> dict:
    from contact_estimator.bench.training import _bare_row_us
    from contact_estimator.training.config import training_config
    full_cells = expand_cells(load_study_config(quick=False))
    cell_times = [_lookup(times, c) for c in full_cells]
    n_evals = sum(_lookup(evals, c, 0) for c in full_cells)
    row_us = _bare_row_us(training_config(cfg.get('training', {}).get('preset')))
    floor = n_evals * row_us * 1e-6 / workers
    missing = sorted({_variant(c) for c, t in zip(full_cells, cell_times) if t is None})
    est = sum(t for t in cell_times if t is not None) / speedup
    return {'bare_net_fwd_bwd_us_per_row': round(row_us, 3),
            'full_default_net_evaluations': int(n_evals),
            'full_default_compute_floor_min': round(floor / 60, 1),
            'full_default_estimate_s': round(est, 1),
            'full_default_estimate_min': round(est / 60, 1),
            'full_default_cells_per_min_estimate': round(len(full_cells) / (est / 60), 3),
            'full_default_cells_by_variant': dict(sorted(Counter(_variant(c)
                                                                 for c in full_cells).items())),
            'variants_not_sampled': missing, 'goal_s': GOAL_S,
            'goal_met': bool(est <= GOAL_S and not missing)}


def full_sample(workers: int) -> dict:
    cfg = load_study_config(quick=False)
    t0 = time.perf_counter()
    results, totals = run_sample(cfg, workers)
    wall = time.perf_counter() - t0
    times, evals = per_variant_density(results)
    serial = sum(sum(v) for v in times.values())
    speedup = serial / totals['wall_s'] if totals['wall_s'] > 0 else None
    out = {'mode': 'sample of the full default study (Ray executor)', 'workers': workers,
           'cells': totals['cells'], 'ok': totals['ok'], 'failed': totals['failed'],
           'wall_s': round(wall, 2), 'study_wall_s': round(totals['wall_s'], 2),
           'cells_per_min': round(totals['ok'] / (totals['wall_s'] / 60), 3) if totals['ok'] else None,
           'serial_cell_time_s': round(serial, 2),
           'ratio_parallel_speedup_vs_serial_cells': round(speedup, 3) if speedup else None,
           'mean_cell_s_by_variant_density': {f'{k[0]}@{k[1]}': round(sum(v) / len(v), 2)
                                              for k, v in sorted(times.items())},
           'full_default_cells': len(expand_cells(cfg))}
    if speedup:
        out.update(full_estimate(cfg, workers, times, evals, speedup))
    return out


def run(quick: bool = False) -> dict:
    workers = int(load_study_config(quick=quick).get('workers', 2))
    out = {'executors': quick_comparison(workers), 'ray_overhead': ray_overhead()}
    if quick:
        out['note'] = ('quick mode: executors on the quick preset only; run without --quick to '
                       'estimate the full default study')
    else:
        out['full_default'] = full_sample(workers)
    return out


if __name__ == '__main__':  # pragma: no cover
    import json
    import sys
    print(json.dumps(run(quick='--quick' in sys.argv), indent=2))
