"""Benchmark of the study runner: wall time and cells per minute.

quick=True : runs the whole `--quick` study (tiny grid, quick training preset) on the configured
             workers and reports its wall time and cells/min. Not representative of full training.
quick=False: the full default study takes far longer than a benchmark should, so this trains a
             sample of it — one cell per (method, collocation) variant of the default grid in one
             condition (dense, first noise level, interp, first seed) with the full training
             schedule, on the configured workers — and estimates the full default study as
                 sum over the grid's cells of the mean sampled cell time of its variant
                 / measured parallel speed-up (sum of cell times / sample wall time).
             Dense is the larger data set, so the estimate errs on the slow side for sparse cells.
Baseline in the same run: the sum of the cells' own wall times (serial equivalent), giving the
parallel speed-up ratio.
"""
import tempfile
import time
from collections import Counter, defaultdict

from .. import study_runner

GOAL_S = 15 * 60      # issue 5: full default study (3 seeds) <= 15 min on this machine


def _variant(c):
    return f"{c['method']}/{c['collocation']}"


def run(quick: bool = False) -> dict:
    cfg = study_runner.load_study_config(quick=quick)
    workers = int(cfg.get('workers', 2))
    full_cells = study_runner.expand_cells(study_runner.load_study_config(quick=False))
    with tempfile.TemporaryDirectory(prefix='bench_study_') as tmp:
        if quick:
            sample_cfg = cfg
        else:
            grid = cfg['grid']
            cond = {'density': 'dense', 'noise': grid['noise'][0], 'scope': 'interp'}
            sample_cfg = dict(cfg, grid=dict(grid, densities=[cond['density']],
                                             noise=[cond['noise']], scopes=[cond['scope']],
                                             seeds=[grid['seeds'][0]]),
                              ude=dict(cfg.get('ude') or {}, conditions=[cond]))
        t0 = time.perf_counter()
        summary = study_runner.run_study(sample_cfg, tmp, workers=workers, progress=not quick,
                                         make_report=quick, figures=quick, log=lambda *a: None)
        wall = time.perf_counter() - t0
        results = study_runner.load_results(study_runner.Path(tmp) / 'results.json')
    cells = results['cells']
    per_variant = defaultdict(list)
    for info in cells.values():
        if info.get('status') == 'ok':
            per_variant[_variant(info['cell'])].append(info['wall_s'])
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
           'mean_cell_s_by_variant': {k: round(sum(v) / len(v), 2)
                                      for k, v in sorted(per_variant.items())},
           'full_default_cells': len(full_cells)}
    if not quick and speedup:
        counts = Counter(_variant(c) for c in full_cells)
        missing = sorted(set(counts) - set(per_variant))
        est_serial = sum(n * (sum(per_variant[k]) / len(per_variant[k]))
                         for k, n in counts.items() if k in per_variant)
        est = est_serial / speedup
        out.update({'full_default_estimate_s': round(est, 1),
                    'full_default_estimate_min': round(est / 60, 1),
                    'full_default_cells_per_min_estimate': round(len(full_cells) / (est / 60), 3),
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
