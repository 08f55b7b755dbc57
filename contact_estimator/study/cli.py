"""`contact-estimator study`: command line of the study (run, resume, list cells, report only)."""
import argparse
import sys
from pathlib import Path
from typing import List, Optional

from contact_estimator.study.cell_task import DEVICES
from contact_estimator.study.cells import expand_cells, load_study_config, study_hash
from contact_estimator.study.results import load_results
from contact_estimator.study.runner import run_study


# ----------------------------------------------------------------------------- CLI
def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        description='Run the factorial study of the paper (ablation grid, zero-shot, temporal '
                    'extrapolation, UDE recovery) and write results.json, report.md and figures.')
    p.add_argument('--config', default=None,
                   help='study config YAML (default: config/study.yaml of the package)')
    p.add_argument('--quick', action='store_true',
                   help="apply the config's `quick` preset (tiny grid, few epochs, 1 seed)")
    p.add_argument('--workers', type=int, default=None,
                   help='cells at once: CPUs of the embedded Ray instance (default: `workers` of '
                        'the config, 2)')
    p.add_argument('--address', default=None, metavar='auto|HOST:PORT',
                   help='run the cells on this existing Ray cluster (`ray start --head`; auto: '
                        'the one started on this machine) instead of an embedded instance')
    p.add_argument('--device', choices=DEVICES, default='cpu',
                   help='where the cells train (cuda: each cell asks Ray for --gpu-share of a GPU)')
    p.add_argument('--gpu-share', type=float, default=None, metavar='FRACTION',
                   help='share of a GPU per cell with --device cuda (default: `gpu_share` of the '
                        'config)')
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
    p.add_argument('--no-share-stage1', action='store_true',
                   help='every cell trains its own stage 1 (default: once per density, noise, '
                        'scope and seed, shared by its cells; the numbers are the same)')
    p.add_argument('--keep-stale', action='store_true',
                   help='on a resume, keep finished cells computed with other code for their kind '
                        '(default: they run again; the report lists the code of every cell)')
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


def configure(args) -> dict:
    """The study config of the command line: the config file, then the overriding options."""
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
    if args.no_share_stage1:
        cfg['share_stage1'] = False
    return cfg


def list_cells(cfg: dict, out_dir: Path) -> int:
    existing = load_results(out_dir / 'results.json') or {}
    same = existing.get('config_hash') == study_hash(cfg)[0]
    done = {k for k, v in (existing.get('cells') or {}).items()
            if same and v.get('status') == 'ok'}
    from contact_estimator.study.runner import stale_cells
    stale = set(stale_cells(existing)) & done if same else set()
    cells = expand_cells(cfg)
    for c in cells:
        mark = '  (done, stale: other code)' if c['id'] in stale else (
            '  (done)' if c['id'] in done else '')
        print(f"{c['id']}{mark}")
    ids = {c['id'] for c in cells}
    print(f'{len(cells)} cells, {len(done & ids)} done in {out_dir}'
          + (f' ({len(stale & ids)} stale)' if stale & ids else ''))
    return 0


def report_only(out_dir: Path, label: Optional[str], figures: bool) -> int:
    results = load_results(out_dir / 'results.json')
    if results is None:
        print(f'study: no results.json in {out_dir}', file=sys.stderr)
        return 2
    if label:
        results.setdefault('config', {})['label'] = label
    from contact_estimator.study.runner import write_report_files
    print(f'study: wrote {write_report_files(results, out_dir, figures)}')
    return 0


def _main(args) -> int:
    try:
        cfg = configure(args)
        out_dir = Path(args.out)
        if args.list_cells:
            return list_cells(cfg, out_dir)
        if args.report_only:
            return report_only(out_dir, args.label, not args.no_figures)
        summary = run_study(cfg, out_dir, workers=args.workers, progress=not args.no_progress,
                            figures=not args.no_figures, address=args.address, device=args.device,
                            gpu_share=args.gpu_share, keep_stale=args.keep_stale)
    except (ValueError, FileNotFoundError, KeyError, ConnectionError) as exc:
        print(f'study: error: {exc}', file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print('study: interrupted; finished cells are in results.json (rerun to resume)',
              file=sys.stderr)
        return 130
    return 1 if summary.failed else 0
