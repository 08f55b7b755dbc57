"""Benchmark of the study's time: the shared stage 1 and the wall time against the compute floor.

The compute floor of a set of cells is the state-net row evaluations they make (each cell's
`net_evaluations`, and each stage 1 once: `stage1_evaluations` of its group) times the bare time of
one forward + backward per row (bench.training: the state net alone, 1 thread, 512 rows, measured
in this run), spread perfectly over the workers: the time no schedule of this net on these cores
beats. Two floors: `floor_shared`, the work the run did (stage 1 once per group), and
`floor_unshared`, the work had every cell trained its own stage 1 (the study's floor before stage-1
sharing: 33 min for the 126 cells of the previous default grid).

Full mode:
- the stage-1 group of (dense, first noise level, interp, seed 0) — every (method, collocation) of
  the default grid and its UDE cells — run twice on the embedded Ray instance: sharing stage 1 and
  every cell training its own; wall times (the saving), the records bit-identical, and the wall /
  floor ratio of the shared run;
- the committed full default run (docs/results/results.json, when it holds a run log): its wall
  time (measured in that run) against its floor (its evaluations, this run's bare row time).
Quick mode: the same on the `--quick` grid's interp group (a smoke run).
"""
import json
import tempfile
import time
from pathlib import Path

from contact_estimator.study.cells import load_study_config
from contact_estimator.study.results import load_results
from contact_estimator.study.run_log import stage1_sharing
from contact_estimator.study.runner import run_study

GOAL_RATIO = 1.3            # issue 11: study wall time <= 1.3 x the compute floor
REPO = Path(__file__).resolve().parents[2]


def _quiet(*a):
    pass


def evaluations(results: dict) -> dict:
    """Row evaluations of the done cells: done (each shared stage 1 once) and had every cell
    trained its own stage 1."""
    cells = [c for c in (results.get('cells') or {}).values() if c.get('status') == 'ok']
    rest = sum(int(c.get('net_evaluations', 0)) for c in cells)
    groups = {c['stage1_group']: int(c.get('stage1_evaluations', 0)) for c in cells
              if c.get('stage1_shared')}
    own = sum(int(c.get('stage1_evaluations', 0)) for c in cells if c.get('stage1_shared'))
    return {'cells': len(cells), 'done': rest + sum(groups.values()), 'unshared': rest + own}


def floor_ratio(results: dict, wall_s: float, workers: int, row_us: float) -> dict:
    ev = evaluations(results)
    shared = ev['done'] * row_us * 1e-6 / workers
    unshared = ev['unshared'] * row_us * 1e-6 / workers
    return {'cells': ev['cells'], 'workers': workers, 'wall_min': round(wall_s / 60, 2),
            'net_evaluations': ev['done'], 'net_evaluations_unshared': ev['unshared'],
            'floor_shared_min': round(shared / 60, 2), 'floor_unshared_min': round(unshared / 60, 2),
            'ratio_wall_vs_floor_shared': round(wall_s / shared, 3) if shared else None,
            'ratio_wall_vs_floor_unshared': round(wall_s / unshared, 3) if unshared else None,
            'goal_ratio': GOAL_RATIO}


def group_config(quick: bool) -> dict:
    """The study config of one stage-1 group: every variant of the grid (and its UDE cells) in
    (dense or the quick grid's density, first noise level, interp, seed 0)."""
    cfg = load_study_config(quick=quick)
    grid = cfg['grid']
    cond = {'density': grid['densities'][0], 'noise': grid['noise'][0], 'scope': 'interp'}
    grid.update(densities=[cond['density']], noise=[cond['noise']], scopes=['interp'],
                seeds=[grid['seeds'][0]])
    cfg['ude'] = dict(cfg.get('ude') or {}, conditions=[cond])
    return cfg


def _run(cfg: dict, share: bool, workers: int):
    with tempfile.TemporaryDirectory(prefix='bench_study_time_') as tmp:
        t0 = time.perf_counter()
        summary = run_study(dict(cfg, share_stage1=share), tmp, workers=workers, progress=False,
                            make_report=False, figures=False, log=_quiet)
        total = time.perf_counter() - t0
        results = load_results(Path(tmp) / 'results.json')
    return summary, total, results


def _numbers(results: dict) -> dict:
    out = {}
    for r in results['records']:
        if r['metric'] != 'train_wall_s':
            out[(r['cell'], r['metric'], r['material'])] = r['value']
    return out


def fork_saving(quick: bool, workers: int, row_us: float) -> dict:
    """One stage-1 group shared and unshared (unshared first, then shared: a machine that gets
    busier during the benchmark errs against the saving)."""
    cfg = group_config(quick)
    own, own_total, own_res = _run(cfg, False, workers)
    shared, shared_total, shared_res = _run(cfg, True, workers)
    s1 = stage1_sharing(shared_res)
    return {'condition': {k: cfg['grid'][k][0] for k in ('densities', 'noise', 'scopes', 'seeds')},
            'cells': shared.ok, 'failed': shared.failed + own.failed,
            'wall_s_unshared': round(own.wall_s, 2), 'wall_s_shared': round(shared.wall_s, 2),
            'ratio_wall_shared_vs_unshared': round(shared.wall_s / own.wall_s, 3),
            'saving_pct': round(100 * (1 - shared.wall_s / own.wall_s), 1),
            'total_s_incl_ray_start_unshared': round(own_total, 2),
            'total_s_incl_ray_start_shared': round(shared_total, 2),
            'stage1_trainings': s1['trainings'], 'stage1_s_spent': round(s1['seconds'], 2),
            'stage1_s_unshared': round(s1['unshared_seconds'], 2),
            'records_identical': _numbers(own_res) == _numbers(shared_res),
            'shared_vs_floor': floor_ratio(shared_res, shared.wall_s, workers, row_us),
            'unshared_vs_floor': floor_ratio(own_res, own.wall_s, workers, row_us)}


def committed_run(row_us: float, path: Path = REPO / 'docs' / 'results' / 'results.json') -> dict:
    """The committed full default run: its measured wall time against its compute floor."""
    if not path.exists():
        return {'note': f'{path} not found'}
    results = json.loads(path.read_text())
    runs = [r for r in results.get('runs') or [] if r.get('ok')]
    if not runs:
        return {'note': 'no run log in the committed results'}
    wall = sum(r['wall_s'] for r in runs)
    out = floor_ratio(results, wall, int(runs[-1]['workers']), row_us)
    out.update(runs=len(runs), load_during_run=[r.get('load') for r in runs],
               note='wall time measured in the study run; floor from its evaluations and the bare '
                    'row time measured in this benchmark run')
    out['goal_met'] = bool(out['ratio_wall_vs_floor_unshared'] is not None
                           and out['ratio_wall_vs_floor_unshared'] <= GOAL_RATIO)
    return out


def run(quick: bool = False) -> dict:
    from contact_estimator.bench.training import _bare_row_us
    from contact_estimator.training.config import training_config
    cfg = load_study_config(quick=quick)
    workers = int(cfg.get('workers', 2))
    row_us = _bare_row_us(training_config(cfg.get('training', {}).get('preset')))
    out = {'bare_net_fwd_bwd_us_per_row': round(row_us, 3), 'workers': workers,
           'stage1_fork': fork_saving(quick, workers, row_us)}
    if not quick:
        out['committed_full_default'] = committed_run(row_us)
    return out


if __name__ == '__main__':  # pragma: no cover
    import sys
    print(json.dumps(run(quick='--quick' in sys.argv), indent=2))
