"""`trainer`: train a contact model from a rosbag2 bag (or from synthetic data).

Run as `trainer`, `contact-estimator trainer` (alias `contact-estimator train`) or
`ros2 run contact_estimator trainer`; usage lines name the command as it was called.

Reads the recorded contact topics of a rosbag2 MCAP bag (ContactData.from_bag), applies the study's
dataset protocol (density, noise, scope, seed), trains one model with the three-stage schedule and
writes a self-describing checkpoint (weights, config, material table, scalers, method, provenance
with the bag path and its sha256, package version).
"""
import argparse
import logging
import sys
import time
from pathlib import Path

from contact_estimator import __version__

EXIT_BAD_INPUT = 2


def build_parser() -> argparse.ArgumentParser:
    from contact_estimator.training.config import COLLOCATIONS, METHODS, PRESETS
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument('--bag', help='rosbag2 bag directory (or .mcap file) with the contact topics')
    src.add_argument('--synthetic', action='store_true',
                     help='train on synthetic data from the physics instead of a bag (no ROS needed)')
    p.add_argument('--config', default=None, help='training config YAML (default config/training.yaml)')
    p.add_argument('--dataset-config', default=None,
                   help='dataset protocol YAML (default config/dataset.yaml)')
    p.add_argument('--preset', choices=PRESETS, default='paper', help='training preset (%(default)s)')
    p.add_argument('--method', choices=METHODS + ('dynamics',), required=True,
                   help='model kind: data-only MLP, PINN, PINN + cone penalty, hard-cone PINN, '
                        'UDE; dynamics: the dynamics-form model (training/dynamics.py, '
                        'config/dynamics.yaml)')
    p.add_argument('--density', choices=('dense', 'sparse'), default='dense',
                   help='training-sample density of the dataset protocol (default %(default)s)')
    p.add_argument('--noise', type=float, default=None, metavar='SIGMA',
                   help='draw fresh measurement noise of this level on the ground truth '
                        '(omitted: use the recorded measurements as they are)')
    p.add_argument('--scope', choices=('interp', 'extrap'), default='interp',
                   help='test split: interpolation (random stamps) or temporal extrapolation '
                        '(the last part of each trajectory) (default %(default)s)')
    p.add_argument('--seed', type=int, default=0,
                   help='seed of the data split, the drawn noise and the initial weights '
                        '(default %(default)s)')
    p.add_argument('--collocation', choices=COLLOCATIONS, default=None,
                   help='physics collocation points (default: the config, "paper")')
    p.add_argument('--threads', type=int, default=None, help='torch threads (default: the config)')
    p.add_argument('--device', default='cpu', metavar='cpu|cuda[:N]',
                   help='torch device to train on (default %(default)s; the model is saved for CPU)')
    p.add_argument('--set', action='append', default=[], metavar='KEY=VALUE',
                   help='override a training config entry, e.g. schedule.stage1.epochs=50 '
                        '(VALUE parsed as YAML, 5e-4 as a number; repeatable)')
    p.add_argument('--on-invalid', choices=('raise', 'drop'), default='raise',
                   help='NaN/Inf samples or non-monotonic stamps in the bag: fail (default) or '
                        'drop them (counted, logged and kept in the provenance)')
    p.add_argument('--allow-partial', action='store_true',
                   help='train on a bag recovered from a cut or killed recording (refused without '
                        'it; the checkpoint provenance records what was recovered)')
    p.add_argument('--out', required=True, help='checkpoint path to write (model.pt)')
    p.add_argument('--no-progress', action='store_true', help='no progress bar')
    p.add_argument('--version', action='version', version=f'contact_estimator {__version__}')
    return p


def strip_ros_args(argv):
    """Drop a trailing `--ros-args ...` block (ros2 run may append one; the trainer has no ROS
    parameters)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if '--ros-args' in argv:
        i = argv.index('--ros-args')
        rest = argv[i + 1:]
        end = rest.index('--') + 1 if '--' in rest else len(rest)
        argv = argv[:i] + rest[end:]
    return argv


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(strip_ros_args(argv))
    logging.basicConfig(level=logging.INFO, format='[trainer] %(message)s')
    try:
        return _run(args)
    except (ValueError, KeyError, FileNotFoundError, FloatingPointError, OSError) as exc:
        msg = exc.args[0] if isinstance(exc, KeyError) and exc.args else exc
        print(f'{parser.prog}: error: {msg}', file=sys.stderr)
        return EXIT_BAD_INPUT


def _run(args) -> int:
    from contact_estimator.config import load_config, parse_overrides
    from contact_estimator.data.contact_bag import partial_bag, read_contact_bag
    from contact_estimator.data.protocol import build_dataset
    from contact_estimator.data.synthetic import synthetic_contact_data
    from contact_estimator.training.config import training_config
    from contact_estimator.models.device import resolve_device
    from contact_estimator.training.trainer import train_model
    resolve_device(args.device)                 # refuse a bad --device before reading any data
    if args.method == 'dynamics':
        from contact_estimator.training.dynamics import run_cli
        return run_cli(args, parse_overrides(args.set))
    if args.noise is not None and (args.noise < 0 or args.noise != args.noise):
        raise ValueError(f'--noise must be >= 0, got {args.noise}')
    dataset_cfg = load_config('dataset', args.dataset_config)
    cfg = training_config(args.preset, path=args.config, overrides=parse_overrides(args.set))
    if args.threads is not None:
        cfg.setdefault('runtime', {})['threads'] = int(args.threads)
    collocation = args.collocation or cfg.get('collocation', {}).get('default', 'paper')
    t0 = time.perf_counter()
    if args.bag:
        bag = Path(args.bag)
        if not bag.exists():
            raise FileNotFoundError(f'bag not found: {bag}')
        data = read_contact_bag(bag, on_invalid=args.on_invalid, physics=dataset_cfg.get('physics'))
        partial = partial_bag(data.source)
        if partial and not args.allow_partial:
            raise ValueError(f'{partial}. Training on it needs --allow-partial (the checkpoint then '
                             f'records what was recovered), or repair it: contact-estimator bag '
                             f'reindex {bag}')
        dropped = data.source.get('dropped')
        if dropped:
            logging.warning('dropped invalid samples while reading %s: %s', bag, dropped)
        provenance = dict(data.source)      # kind 'bag', path, sha256 of the MCAP files, ...
    else:
        from contact_estimator.physics.materials import load_materials
        data = synthetic_contact_data(load_materials(), dataset_cfg)
        provenance = {'kind': 'synthetic', 'source': data.source}
    data.validate()
    dataset = build_dataset(data, args.density, args.noise, args.scope, args.seed,
                            dataset_cfg=dataset_cfg)
    logging.info('data: %d materials, %d train / %d val / %d test samples (%.1fs)',
                 len(dataset.materials), len(dataset.train), len(dataset.val), len(dataset.test),
                 time.perf_counter() - t0)
    model = train_model(dataset, args.method, cfg, seed=args.seed, collocation=collocation,
                        progress=not args.no_progress, device=args.device)
    provenance.update(condition=dataset.condition, seed=args.seed, preset=args.preset,
                      collocation=collocation, command='contact-estimator train')
    out = model.save(args.out, provenance=provenance)
    logging.info('wrote %s', out)
    return 0


if __name__ == '__main__':
    sys.exit(main())
