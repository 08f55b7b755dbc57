"""`contact-estimator bag`: rosbag2 bag tools without rosbag2 (ROS-free).

    contact-estimator bag info PATH [--json]          like `ros2 bag info` (topics, types, counts, QoS)
    contact-estimator bag export PATH --csv DIR [--topics T ...]   one CSV per topic, flattened
    contact-estimator bag reindex PATH [--no-backup]  finish a killed/cut recording (clean MCAP +
                                                      metadata.yaml), report what was recovered

PATH is a bag directory (metadata.yaml + <name>_N.mcap) or a bare .mcap file. Exit status 0 on
success, 2 when the bag cannot be read (the error names the problem).
"""
import argparse
import json
import sys
from typing import List, Optional

from contact_estimator.bags.mcap_file import BagFormatError
from contact_estimator.bags.metadata import MetadataError

EXIT_BAD_INPUT = 2


def build_parser() -> argparse.ArgumentParser:
    # no prog=: argparse takes argv[0], which the dispatcher sets (`contact-estimator bag`, or `bag`)
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest='command', required=True, metavar='COMMAND')
    info = sub.add_parser('info', help='print what the bag holds (like ros2 bag info)')
    info.add_argument('path', help='bag directory or .mcap file')
    info.add_argument('--json', action='store_true', help='print the summary as JSON')
    export = sub.add_parser('export', help='write one CSV per topic (fields flattened)')
    export.add_argument('path', help='bag directory or .mcap file')
    export.add_argument('--csv', required=True, metavar='DIR', help='output folder for the CSVs')
    export.add_argument('--topics', nargs='+', default=None, metavar='TOPIC',
                        help='topics to export (default: all)')
    reindex = sub.add_parser(
        'reindex', help='rewrite killed/cut MCAP files as complete ones and rebuild metadata.yaml')
    reindex.add_argument('path', help='bag directory or .mcap file')
    reindex.add_argument('--no-backup', action='store_true',
                         help='do not keep the cut originals as <file>.orig')
    return p


def _info(args) -> int:
    from contact_estimator.bags.info import bag_info, info_lines
    info = bag_info(args.path)
    print(json.dumps(info, indent=2) if args.json else '\n'.join(info_lines(info)))
    return 0


def _export(args) -> int:
    from contact_estimator.bags.export import export_csv
    from contact_estimator.bags.reader import BagReader
    bag = BagReader(args.path)
    done = export_csv(bag, args.csv, args.topics)
    for t in done:
        print(f'{t.topic} [{t.type}]: {t.rows} rows, {len(t.columns)} columns -> {t.path}')
    for topic, n in sorted(bag.undecodable.items()):
        print(f'{topic}: {n} undecodable message(s) skipped', file=sys.stderr)
    for note in bag.notes:
        print(f'note: {note}', file=sys.stderr)
    return 0


def _reindex(args) -> int:
    from contact_estimator.bags.reindex import reindex
    report = reindex(args.path, backup=not args.no_backup)
    print('\n'.join(report.lines()))
    return 0


def main(argv: Optional[List[str]] = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    run = {'info': _info, 'export': _export, 'reindex': _reindex}[args.command]
    try:
        return run(args)
    except (BagFormatError, MetadataError, FileNotFoundError, KeyError, OSError) as exc:
        msg = exc.args[0] if isinstance(exc, KeyError) and exc.args else exc
        print(f'{parser.prog} {args.command}: error: {msg}', file=sys.stderr)
        return EXIT_BAD_INPUT


if __name__ == '__main__':  # pragma: no cover
    sys.exit(main())
