"""Benchmark of the study's time: the shared stage 1 and the wall time against the compute floor.

The compute floor of a set of cells is the state-net row evaluations they make (each cell's
`net_evaluations`, and each stage 1 once: `stage1_evaluations` of its group) times the bare time of
one forward + backward per row (bench.training: the state net alone, 1 thread, 512 rows; measured
before and after the runs, the faster of the two), spread perfectly over the workers: the time no
schedule of this net on these cores beats. Two floors: `floor_shared`, the work a run sharing
stage 1 does (stage 1 once per group), and `floor_unshared`, the work had every cell trained its
own stage 1 (the study's floor before stage-1 sharing, the issue's "33 min" of the 126-cell grid).

The wall time is split in two factors, so that a busy machine is not mistaken for overhead:
    wall / floor = (cell CPU s / floor CPU s)          overhead of our code around the net
                 x (wall x workers / cell CPU s)       idle slots, Ray, and other processes' load
(cell CPU s: each cell's process CPU time plus each shared stage 1 once, measured in the cells).

Reduced grid (full mode; the full default grid is ~1 h and the lead's to schedule): the default
training schedule on (sparse, sigma 0.01, interp) with every learned method, `paper` collocation,
seeds 0 and 1 (2 stage-1 groups, 8 cells), run on the embedded Ray instance alternately without
and with stage-1 sharing (U S, then S U: drift on a shared machine cancels in the median), the
1-minute load average at the start and end of each run. Checks that both runs give the same
records. Also the committed full default run (docs/results/converged/results.json) against its
floor (its cells record their evaluations and CPU time).
Quick mode: the `--quick` grid's interp group, one pair (a smoke run).
"""
import json
import os
import statistics
import tempfile
import time
from pathlib import Path

from contact_estimator.study.cells import load_study_config
from contact_estimator.study.results import load_results
from contact_estimator.study.run_log import stage1_sharing
from contact_estimator.study.runner import run_study

GOAL_RATIO = 1.3            # issue 11: study wall time <= 1.3 x the compute floor
REPO = Path(__file__).resolve().parents[2]
REDUCED = {'densities': ['sparse'], 'noise': [0.01], 'scopes': ['interp'],
           'collocation': ['paper'], 'seeds': [0, 1]}


def _quiet(*a):
    pass


def _load() -> float:
    return round(os.getloadavg()[0], 2)


def evaluations(results: dict) -> dict:
    """Row evaluations and CPU seconds of the done cells: done (each shared stage 1 once) and had
    every cell trained its own stage 1."""
    cells = [c for c in (results.get('cells') or {}).values() if c.get('status') == 'ok']
    rest = sum(int(c.get('net_evaluations') or 0) for c in cells)
    shared = [c for c in cells if c.get('stage1_shared')]
    groups = {c['stage1_group']: int(c.get('stage1_evaluations') or 0) for c in shared}
    own = sum(int(c.get('stage1_evaluations') or 0) for c in shared)
    cpu_groups = {c['stage1_group']: float(c.get('stage1_cpu_s') or 0.0) for c in shared}
    cpu = sum(float(c.get('cpu_s') or 0.0) for c in cells) + sum(cpu_groups.values())
    return {'cells': len(cells), 'done': rest + sum(groups.values()), 'unshared': rest + own,
            'cpu_s': cpu if all('cpu_s' in c for c in cells) else None}


def _ratio(a, b):
    return round(a / b, 3) if a and b else None


def floor_ratio(ev: dict, wall_s: float, workers: int, row_us: float) -> dict:
    """Wall time of cells with evaluations `ev` (evaluations()) against their floors."""
    shared = ev['done'] * row_us * 1e-6 / workers
    unshared = ev['unshared'] * row_us * 1e-6 / workers
    out = {'cells': ev['cells'], 'workers': workers, 'wall_s': round(wall_s, 2),
           'net_evaluations': ev['done'], 'net_evaluations_unshared': ev['unshared'],
           'floor_shared_s': round(shared, 2), 'floor_unshared_s': round(unshared, 2),
           'ratio_wall_vs_floor_shared': _ratio(wall_s, shared),
           'ratio_wall_vs_floor_unshared': _ratio(wall_s, unshared)}
    if ev['cpu_s'] is not None:
        out.update(cell_cpu_s=round(ev['cpu_s'], 2),
                   ratio_cpu_vs_floor=_ratio(ev['cpu_s'], shared * workers),
                   ratio_wall_slots_vs_cpu=_ratio(wall_s * workers, ev['cpu_s']))
    return out


def reduced_config(quick: bool) -> dict:
    """The benchmark's grid: REDUCED of the default config (no UDE cells), or the quick grid's
    interp group."""
    cfg = load_study_config(quick=quick)
    grid = cfg['grid']
    if quick:
        grid.update(scopes=['interp'], seeds=[grid['seeds'][0]])
    else:
        grid.update({k: list(v) for k, v in REDUCED.items()})
    cfg['ude'] = dict(cfg.get('ude') or {}, conditions=[])
    return cfg


def _numbers(results: dict) -> dict:
    return {(r['cell'], r['metric'], r['material']): r['value'] for r in results['records']
            if r['metric'] != 'train_wall_s'}


def one_run(cfg: dict, share: bool, workers: int):
    """One study run of `cfg` into a fresh folder: (row of the JSON, its records)."""
    with tempfile.TemporaryDirectory(prefix='bench_study_time_') as tmp:
        load0, t0 = _load(), time.perf_counter()
        summary = run_study(dict(cfg, share_stage1=share), tmp, workers=workers, progress=False,
                            make_report=False, figures=False, log=_quiet)
        total = time.perf_counter() - t0
        results = load_results(Path(tmp) / 'results.json')
    s1 = stage1_sharing(results)
    row = {'share_stage1': share, 'ok': summary.ok, 'failed': summary.failed,
           'wall_s': round(summary.wall_s, 2), 'total_s_incl_ray_start': round(total, 2),
           'load_1min': [load0, _load()], 'stage1_trainings': s1['trainings'],
           'stage1_s_spent': round(s1['seconds'], 2),
           'stage1_s_if_unshared': round(s1['unshared_seconds'], 2),
           'evaluations': evaluations(results)}
    return row, _numbers(results)


def _median(rows, *keys):
    vals = []
    for r in rows:
        for k in keys:
            r = r.get(k) if isinstance(r, dict) else None
        if r is not None:
            vals.append(r)
    return round(statistics.median(vals), 3) if vals else None


def alternating(cfg: dict, workers: int, pairs: int):
    """`pairs` pairs of runs without / with sharing, alternating the order: (runs, the shared /
    unshared wall ratio of each pair, all records identical)."""
    runs, ratios, identical = [], [], True
    for i in range(pairs):
        order = (False, True) if i % 2 == 0 else (True, False)
        pair = {}
        for share in order:
            row, numbers = one_run(cfg, share, workers)
            row['pair'] = i
            runs.append(row)
            pair[share] = (row, numbers)
        identical &= pair[False][1] == pair[True][1]
        ratios.append(pair[True][0]['wall_s'] / pair[False][0]['wall_s'])
    return runs, ratios, identical


def summarise(runs, ratios, identical, workers: int, row_us: float) -> dict:
    """Per run its floors (bare row time `row_us`), and the medians."""
    for r in runs:
        r['vs_floor'] = floor_ratio(r.pop('evaluations'), r['wall_s'], workers, row_us)
    shared = [r for r in runs if r['share_stage1']]
    unshared = [r for r in runs if not r['share_stage1']]
    med = statistics.median(ratios)
    return {'runs': runs, 'records_identical': bool(identical),
            'ratio_wall_shared_vs_unshared_per_pair': [round(x, 3) for x in ratios],
            'ratio_wall_shared_vs_unshared_median': round(med, 3),
            'saving_pct_median': round(100 * (1 - med), 1),
            'shared_ratio_wall_vs_floor_shared_median':
                _median(shared, 'vs_floor', 'ratio_wall_vs_floor_shared'),
            'shared_ratio_wall_vs_floor_unshared_median':
                _median(shared, 'vs_floor', 'ratio_wall_vs_floor_unshared'),
            'unshared_ratio_wall_vs_floor_unshared_median':
                _median(unshared, 'vs_floor', 'ratio_wall_vs_floor_unshared'),
            'shared_ratio_cpu_vs_floor_median': _median(shared, 'vs_floor', 'ratio_cpu_vs_floor'),
            'shared_ratio_wall_slots_vs_cpu_median':
                _median(shared, 'vs_floor', 'ratio_wall_slots_vs_cpu')}


def committed_run(row_us: float,
                  path: Path = REPO / 'docs' / 'results' / 'converged' / 'results.json') -> dict:
    """The committed full default run (docs/results/converged): its measured wall time and its
    cells' CPU time against its compute floor. Its wall time spans every session it ran in,
    pauses included; the CPU ratio is the one to read."""
    if not path.exists():
        return {'note': f'{path} not found'}
    results = json.loads(path.read_text())
    runs = [r for r in results.get('runs') or [] if r.get('ok')]
    if not runs:
        return {'note': 'no run log in the committed results'}
    wall = sum(r['wall_s'] for r in runs)
    ev = evaluations(results)
    out = floor_ratio(ev, wall, int(runs[-1]['workers']), row_us)
    out.update(runs=len(runs), load_during_run=[r.get('load') for r in runs])
    logged = sum(int(r.get('ok') or 0) for r in runs)
    if logged < ev['cells']:
        # a run resumed across sessions keeps the log of its last runs only: their wall time
        # is not the study's
        for key in ('ratio_wall_vs_floor_shared', 'ratio_wall_vs_floor_unshared',
                    'ratio_wall_slots_vs_cpu'):
            out[key] = None
        out['note'] = (f'the run log covers {logged} of its {ev["cells"]} cells (resumed across '
                       'sessions): no wall-time ratio; the cells\' CPU against the floor is the '
                       'measure (ratio_cpu_vs_floor)')
        return out
    if not out['net_evaluations']:
        out['note'] = ('its cells predate the evaluation counts (no net_evaluations): no floor; '
                       'the issue quotes 60 min against a floor of 33 min (1.8x) for it')
        return out
    out['note'] = ('wall time measured in the study run; floor from its evaluations and the bare '
                   'row time measured in this benchmark run')
    return out


def machine_note(runs, cpus: int, workers: int) -> dict:
    """Whether the runs had the machine to themselves: the 1-minute load seen at their starts and
    ends against the cores. Above `cpus` other processes took cores from the cells (Ray starts
    its workers at a raised niceness, so they yield to every normal process): wall times and the
    wall / floor ratio then measure the machine, not the study; the shared / unshared ratio of a
    pair and the CPU seconds still compare like for like."""
    loads = [x for r in runs for x in r.get('load_1min') or []]
    top = max(loads) if loads else None
    contended = top is not None and top > cpus + 0.5
    return {'cpus': cpus, 'workers': workers, 'load_1min_max': top,
            'contended': bool(contended),
            'wall_vs_floor_meaningful': not contended,
            'note': ('machine shared with other processes during the runs (load above its cores): '
                     'wall / floor is not the study\'s; the pair ratios and CPU seconds are'
                     if contended else 'the machine was not overloaded during the runs')}


def run(quick: bool = False) -> dict:
    from contact_estimator.bench.training import _bare_row_us
    from contact_estimator.training.config import training_config
    cfg = reduced_config(quick)
    workers = int(cfg.get('workers', 2))
    tcfg = training_config(cfg.get('training', {}).get('preset'))
    row_before = _bare_row_us(tcfg)
    load0 = _load()
    runs, ratios, identical = alternating(cfg, workers, pairs=1 if quick else 2)
    row_after = _bare_row_us(tcfg)
    row_us = min(row_before, row_after)    # the floor from the less contended measurement
    fork = summarise(runs, ratios, identical, workers, row_us)
    ratio = fork['shared_ratio_wall_vs_floor_unshared_median']
    out = {'grid': {k: cfg['grid'][k] for k in ('densities', 'noise', 'scopes', 'methods',
                                                 'collocation', 'seeds')},
           'training_preset': cfg.get('training', {}).get('preset'), 'workers': workers,
           'cpus': os.cpu_count(), 'load_1min_start_end': [load0, _load()],
           'bare_net_fwd_bwd_us_per_row': {'before': round(row_before, 3),
                                           'after': round(row_after, 3), 'used': round(row_us, 3)},
           'stage1_fork': fork, 'machine': machine_note(fork['runs'], os.cpu_count(), workers),
           'goal_ratio': GOAL_RATIO,
           'goal_met_shared_vs_floor_unshared': bool(ratio is not None and ratio <= GOAL_RATIO),
           'goal_met_shared_vs_floor_shared': bool(
               fork['shared_ratio_wall_vs_floor_shared_median'] is not None
               and fork['shared_ratio_wall_vs_floor_shared_median'] <= GOAL_RATIO)}
    if not quick:
        out['committed_full_default'] = committed_run(row_us)
    return out


if __name__ == '__main__':  # pragma: no cover
    import sys
    print(json.dumps(run(quick='--quick' in sys.argv), indent=2))
