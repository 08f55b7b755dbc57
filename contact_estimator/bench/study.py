"""Benchmark of the study runner: wall time and cells per minute.

quick=True : runs the whole `--quick` study (tiny grid, quick training preset) on the configured
             workers and reports its wall time and cells/min. Not representative of full training.
quick=False: the full default study takes far longer than a benchmark should, so this trains a
             sample of it with the full training schedule on the configured workers: one cell per
             (method, collocation) variant of the default grid (UDE included) in the condition
             (dense, first noise level, interp, first seed), plus the paper-collocation variants in
             the same condition at sparse density (cheap: few training rows). It estimates
                 sum over the grid's cells of the sampled time of its (variant, density)
                 / measured parallel speed-up (sum of cell times / sample wall time),
             using the dense-density time where a (variant, sparse) pair was not sampled (the
             dense-collocation variants, whose cost is dominated by the collocation points that
             both densities share). Extrapolation cells train on 60 % of the window, so the estimate
             errs on the slow side for them.
Baseline in the same run: the sum of the cells' own wall times (serial equivalent), giving the
parallel speed-up ratio. full_default_compute_floor_min: the grid's state-net evaluations (from
the sampled cells) x one bare forward + backward per row, divided by the workers: the time no
schedule of this net can beat on this machine.
"""
import tempfile
import time
from collections import Counter, defaultdict
from pathlib import Path

from contact_estimator.study.cells import expand_cells, load_study_config
from contact_estimator.study.results import load_results
from contact_estimator.study.runner import run_study

GOAL_S = 15 * 60      # issue 5: full default study (3 seeds) <= 15 min on this machine


def _variant(c):
    return f"{c['method']}/{c['collocation']}"


def run(quick: bool = False) -> dict:
    cfg = load_study_config(quick=quick)
    workers = int(cfg.get('workers', 2))
    full_cells = expand_cells(load_study_config(quick=False))
    with tempfile.TemporaryDirectory(prefix='bench_study_') as tmp:
        if quick:
            samples = [cfg]
        else:
            grid = cfg['grid']
            cond = {'density': 'dense', 'noise': grid['noise'][0], 'scope': 'interp'}
            one = dict(densities=[cond['density']], noise=[cond['noise']], scopes=[cond['scope']],
                       seeds=[grid['seeds'][0]])
            samples = [dict(cfg, grid=dict(grid, **one), ude=dict(cfg.get('ude') or {},
                                                                    conditions=[cond])),
                       dict(cfg, grid=dict(grid, **dict(one, densities=['sparse']),
                                           collocation=['paper']),
                            ude=dict(cfg.get('ude') or {}, conditions=[]))]
        t0 = time.perf_counter()
        study_wall, n_cells, n_ok, n_failed = 0.0, 0, 0, 0
        for sample_cfg in samples:
            summary = run_study(sample_cfg, tmp, workers=workers, progress=not quick,
                                             make_report=quick, figures=quick,
                                             log=lambda *a: None)
            study_wall += summary['wall_s']
            n_cells += summary['cells']
            n_ok += summary['ok']
            n_failed += summary['failed']
        wall = time.perf_counter() - t0
        results = load_results(Path(tmp) / 'results.json')
        summary = {'cells': n_cells, 'ok': n_ok, 'failed': n_failed, 'wall_s': study_wall}
    per_variant = defaultdict(list)
    per_key = defaultdict(list)
    evals_key = defaultdict(list)
    for info in results['cells'].values():
        if info.get('status') == 'ok':
            per_variant[_variant(info['cell'])].append(info['wall_s'])
            per_key[(_variant(info['cell']), info['cell']['density'])].append(info['wall_s'])
            evals_key[(_variant(info['cell']), info['cell']['density'])].append(
                info.get('net_evaluations', 0))
    serial = sum(sum(v) for v in per_variant.values())
    speedup = serial / summary['wall_s'] if summary['wall_s'] > 0 else None
    out = {'mode': 'quick study' if quick else 'sample of the full default study',
           'workers': workers, 'cells': summary['cells'], 'ok': summary['ok'],
           'failed': summary['failed'], 'wall_s': round(wall, 2),
           'study_wall_s': round(summary['wall_s'], 2),
           'cells_per_min': round(summary['ok'] / (summary['wall_s'] / 60), 3)
           if summary['ok'] else None,
           'serial_cell_time_s': round(serial, 2),
           'ratio_parallel_speedup_vs_serial_cells': round(speedup, 3) if speedup else None,
           'mean_cell_s_by_variant_density': {f'{k[0]}@{k[1]}': round(sum(v) / len(v), 2)
                                              for k, v in sorted(per_key.items())},
           'full_default_cells': len(full_cells)}
    if not quick and speedup:
        def cell_time(c):
            for key in ((_variant(c), c['density']), (_variant(c), 'dense')):
                if key in per_key:
                    return sum(per_key[key]) / len(per_key[key])
            return None
        def cell_evals(c):
            for key in ((_variant(c), c['density']), (_variant(c), 'dense')):
                if key in evals_key:
                    return sum(evals_key[key]) / len(evals_key[key])
            return 0

        times = [cell_time(c) for c in full_cells]
        # compute floor: every state-net evaluation of the grid at the bare forward + backward
        # time per row (1 thread, this run), spread perfectly over the workers
        from contact_estimator.bench.training import _bare_row_us
        from contact_estimator.training.config import training_config
        row_us = _bare_row_us(training_config(cfg.get('training', {}).get('preset')))
        floor = sum(cell_evals(c) for c in full_cells) * row_us * 1e-6 / workers
        out.update({'bare_net_fwd_bwd_us_per_row': round(row_us, 3),
                    'full_default_net_evaluations': int(sum(cell_evals(c) for c in full_cells)),
                    'full_default_compute_floor_min': round(floor / 60, 1)})
        missing = sorted({_variant(c) for c, t in zip(full_cells, times) if t is None})
        est = sum(t for t in times if t is not None) / speedup
        counts = Counter(_variant(c) for c in full_cells)
        out.update({'full_default_estimate_s': round(est, 1),
                    'full_default_estimate_min': round(est / 60, 1),
                    'full_default_cells_per_min_estimate': round(len(full_cells) / (est / 60), 3),
                    'full_default_cells_by_variant': dict(sorted(counts.items())),
                    'variants_not_sampled': missing,
                    'goal_s': GOAL_S, 'goal_met': bool(est <= GOAL_S and not missing)})
    else:
        out.update({'full_default_estimate_s': None,
                    'note': 'quick mode measures the quick preset only; run without --quick to '
                            'estimate the full default study'})
    return out


if __name__ == '__main__':  # pragma: no cover
    import json
    import sys
    print(json.dumps(run(quick='--quick' in sys.argv), indent=2))
