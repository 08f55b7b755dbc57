"""Benchmark of the study runner's executors: wall time and cells per minute.

The whole `--quick` study (tiny grid, quick training preset, 2 workers) run alternately with the
study's Ray executor (an embedded instance started and stopped inside the timing) and with
`SpawnPoolExecutor` (the spawned-process pool the study used before Ray, kept here as the
baseline), `repeats` times each, in the same run. The pool runs every cell with its own stage 1,
so Ray is timed that way too (`share_stage1` off, like for like), and once more sharing stage 1
(the study's default). And the overhead of a Ray task on its own: start/stop of the embedded
instance, and the round trip of a cell-sized task (the payload reference in, a real cell's outcome
back) without the training. The full default study's time: bench/study_time.py.
"""
import multiprocessing as mp
import os
import statistics
import tempfile
import time
from contextlib import contextmanager

from contact_estimator.study.cell_task import run_cell
from contact_estimator.study.cells import load_study_config
from contact_estimator.study.runner import run_study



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
    cfg = dict(load_study_config(quick=True), share_stage1=executor == 'ray_shared',
               derive_hard_cone=False)      # like for like: the process pool trains every cell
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
    runs = {'ray': [], 'pool': [], 'ray_shared': []}
    for _ in range(repeats):
        for executor in ('pool', 'ray', 'ray_shared'):
            runs[executor].append(_timed_quick_study(executor, workers))
    med = {k: statistics.median(r['total_s'] for r in v) for k, v in runs.items()}
    cells = runs['ray'][0]['ok']
    return {'workers': workers, 'repeats': repeats, 'cells': cells, 'runs': runs,
            'quick_study_wall_s_ray_median': round(med['ray'], 2),
            'quick_study_wall_s_pool_median': round(med['pool'], 2),
            'quick_study_wall_s_ray_shared_stage1_median': round(med['ray_shared'], 2),
            'ratio_quick_wall_ray_vs_pool': round(med['ray'] / med['pool'], 3),
            'ratio_quick_wall_ray_shared_vs_ray': round(med['ray_shared'] / med['ray'], 3),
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


def run(quick: bool = False) -> dict:
    workers = int(load_study_config(quick=quick).get('workers', 2))
    return {'executors': quick_comparison(workers), 'ray_overhead': ray_overhead(),
            'note': 'the full default study\'s time (stage-1 sharing, wall against the compute '
                    'floor): area study_time'}


if __name__ == '__main__':  # pragma: no cover
    import json
    import sys
    print(json.dumps(run(quick='--quick' in sys.argv), indent=2))
