"""`contact-estimator generate`: simulate the contact physics and write the dataset as a bag.

    contact-estimator generate --out data/contact --noise 0.01 --noise-mode relative --seed 0

simulates the chosen materials (physics.simulate, via dataset.synthetic_contact_data), adds the
measurement noise and writes a rosbag2 MCAP bag (contact_topics.write_contact_bag): a directory
with metadata.yaml and <name>_0.mcap. Prints what it wrote.
"""
import argparse
import sys
import time
from pathlib import Path
from typing import List, Optional

from contact_estimator.config import load_config
from contact_estimator.physics.materials import TRAIN, ZERO_SHOT, load_materials

DEFAULT_OUT = 'contact_dataset'


def select_materials(spec: str, materials_cfg: str = 'materials'):
    """'all' | 'train' | 'zero_shot' | comma-separated names -> list of Material."""
    mats = load_materials(materials_cfg)
    if spec in ('all', ''):
        return mats
    if spec in ('train', TRAIN):
        return [m for m in mats if m.split == TRAIN]
    if spec in ('zero_shot', 'zero-shot', 'test'):
        return [m for m in mats if m.split == ZERO_SHOT]
    names = [n.strip() for n in spec.split(',') if n.strip()]
    table = {m.name: m for m in mats}
    # also accept bare ids: "1,3" -> material_1, material_3
    by_id = {str(m.id): m for m in mats if m.id is not None}
    unknown = [n for n in names if n not in table and n not in by_id]
    if unknown:
        raise ValueError(f'unknown materials {unknown}; known: {sorted(table)} (or all/train/'
                         'zero_shot)')
    return [table.get(n) or by_id[n] for n in names]


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        description='Simulate the reduced LuGre contact model for the material table and write '
                    'the synthetic dataset as a rosbag2 (Jazzy) MCAP bag.')
    p.add_argument('--out', default=DEFAULT_OUT,
                   help=f'bag directory to write (default: ./{DEFAULT_OUT}); a path ending in '
                        '.mcap writes a bare MCAP file')
    p.add_argument('--noise', type=float, default=None, metavar='SIGMA',
                   help='measurement noise level sigma (default: noise.default of the dataset '
                        'config, 0.01); 0 writes exact measurements')
    p.add_argument('--noise-mode', choices=('relative', 'absolute'), default=None,
                   help='relative: sigma x channel std (default); absolute: sigma in channel units')
    p.add_argument('--seed', type=int, default=None, help='noise seed (default: config seed)')
    p.add_argument('--materials', default='all',
                   help='all | train | zero_shot | comma-separated names or ids (default: all)')
    p.add_argument('--config', default='dataset',
                   help='dataset config YAML (default: config/dataset.yaml)')
    p.add_argument('--materials-config', default='materials',
                   help='materials table YAML (default: config/materials.yaml)')
    p.add_argument('--no-truth', action='store_true',
                   help='omit the ground-truth topics (true_state, true_wrench)')
    p.add_argument('--force', action='store_true', help='replace an existing bag at --out')
    return p


def main(argv: Optional[List[str]] = None) -> int:
    args = build_parser().parse_args(argv)
    from contact_estimator.bags.reader import BagReader
    from contact_estimator.data.contact_bag import write_contact_bag
    from contact_estimator.data.synthetic import synthetic_contact_data
    try:
        cfg = load_config('dataset', args.config)
        mats = select_materials(args.materials, args.materials_config)
        sigma = float(cfg.get('noise', {}).get('default', 0.01)) if args.noise is None \
            else float(args.noise)
        if sigma < 0:
            raise ValueError(f'--noise must be >= 0, got {sigma}')
        out = Path(args.out)
        if out.exists() and not args.force and (out.is_file() or any(
                p.name == 'metadata.yaml' or p.suffix == '.mcap' for p in out.iterdir())):
            raise FileExistsError(f'{out} already holds a bag (use --force to replace it)')
        t0 = time.perf_counter()
        data = synthetic_contact_data(mats, cfg, noise_sigma=sigma, noise_mode=args.noise_mode,
                                      seed=args.seed)
        t_sim = time.perf_counter() - t0
        write_contact_bag(out, data, include_truth=not args.no_truth, overwrite=args.force)
        t_all = time.perf_counter() - t0
    except (ValueError, FileExistsError, FileNotFoundError) as exc:
        print(f'contact-estimator generate: error: {exc}', file=sys.stderr)
        return 2
    bag = BagReader(out)
    size = sum(p.stat().st_size for p in bag.file_paths)
    noise = data.source['noise']
    print(f'wrote {out} ({", ".join(p.name for p in bag.file_paths)}, {size / 1e6:.2f} MB) '
          f'in {t_all:.2f} s (simulation {t_sim:.2f} s, '
          f'{data.source["solver"]["n_steps"]} solver steps)')
    print(f'  materials ({len(mats)}): {", ".join(f"{m.name}[{m.split}]" for m in mats)}')
    print(f'  samples per material: {len(data.series[0].t)} (t = {data.series[0].t[0]:g} .. '
          f'{data.series[0].t[-1]:g} s); noise sigma={noise["sigma"]:g} mode={noise["mode"]} '
          f'seed={noise["seed"]}')
    print(f'  {len(bag.topics)} topics, {bag.message_count} messages; sha256 '
          f'{bag.digest()[0][:16]}...')
    return 0


if __name__ == '__main__':  # pragma: no cover
    sys.exit(main())
