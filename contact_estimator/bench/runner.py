"""`contact-estimator bench`: run every benchmark module and write their results as JSON.

Benchmarks live in `contact_estimator/bench/<area>.py`, each exposing `run(quick=False) -> dict`.
Machines are noisy: each module reports ratios against a baseline measured in the same run next to
its raw numbers. Speed and memory targets are checked here (reported as `goal_met`), never in tests.
"""
import argparse
import importlib
import json
import pkgutil
import platform
import sys
import time
from pathlib import Path

from contact_estimator import __version__
from contact_estimator.ros.ros_env import reserved_domain


def available_areas():
    from contact_estimator import bench as benchmarks
    return sorted(m.name for m in pkgutil.iter_modules(benchmarks.__path__) if not m.name.startswith('_') and m.name != 'runner')


def build_parser():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument('--quick', action='store_true', help='small sizes (a smoke run, not for reporting)')
    p.add_argument('--only', nargs='*', default=None, metavar='AREA',
                   help='run only these benchmark areas (default: all)')
    p.add_argument('--out', default='reports/bench', help='output folder for bench.json (default %(default)s)')
    p.add_argument('--list', action='store_true', help='list benchmark areas and exit')
    return p


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    areas = available_areas()
    if args.list:
        print('\n'.join(areas))
        return 0
    chosen = areas if not args.only else args.only
    unknown = sorted(set(chosen) - set(areas))
    if unknown:
        print(f'unknown benchmark area(s) {unknown}; available: {areas}', file=sys.stderr)
        return 2
    out_dir = Path(args.out)
    out_dir.mkdir(parents=True, exist_ok=True)
    results = {'package_version': __version__, 'python': sys.version.split()[0],
               'machine': platform.machine(), 'processor': platform.processor(),
               'quick': bool(args.quick), 'started': time.strftime('%Y-%m-%dT%H:%M:%S'), 'areas': {}}
    failed = []
    with reserved_domain(apply_to_os_environ=True):
        for i, area in enumerate(chosen, 1):
            print(f'[bench {i}/{len(chosen)}] {area} ...', flush=True)
            t0 = time.perf_counter()
            try:
                module = importlib.import_module(f'contact_estimator.bench.{area}')
                res = module.run(quick=args.quick)
                status = 'ok'
            except Exception as exc:  # noqa: BLE001 - one failing area must not lose the others
                res, status = {'error': f'{type(exc).__name__}: {exc}'}, 'failed'
                failed.append(area)
            res = dict(res)
            res['status'] = status
            res['bench_wall_s'] = round(time.perf_counter() - t0, 3)
            results['areas'][area] = res
            print(json.dumps({area: res}, indent=2, default=str), flush=True)
            (out_dir / 'bench.json').write_text(json.dumps(results, indent=2, default=str))
    print(f'wrote {out_dir / "bench.json"}' + (f'; FAILED areas: {failed}' if failed else ''))
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
