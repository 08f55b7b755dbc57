#!/usr/bin/env python3
"""Offline rosdep check: every dependency key of package.xml must resolve for ROS 2 Jazzy on
Ubuntu 24.04 (noble), with rosdep's own resolver, against the pinned rosdistro snapshot.

rosdep itself does the work (`rosdep update`, then `rosdep resolve --os ubuntu:noble
--rosdistro jazzy KEY...`), fed only from test/data/rosdistro: a sources list of file:// URLs
(ROSDEP_SOURCE_PATH), the reduced rosdistro index (ROSDISTRO_INDEX_URL) and a temporary ROS_HOME
for rosdep's cache. Nothing is fetched, and the user's own rosdep set-up (/etc/ros/rosdep,
~/.ros/rosdep) is neither read nor written.

    python tools/rosdep_check.py [--package-xml package.xml] [--os ubuntu:noble] [--rosdistro jazzy]

Prints key, dependency type, installer and packages for each key; exits 1 naming every key that
does not resolve. `make rosdep-check` runs it; test/test_rosdep.py calls the same functions.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Dict, Iterator, List, Sequence, Tuple

REPO = Path(__file__).resolve().parent.parent
SNAPSHOT = REPO / 'test' / 'data' / 'rosdistro'
DEP_TYPES = ('buildtool_depends', 'buildtool_export_depends', 'build_depends',
             'build_export_depends', 'exec_depends', 'test_depends', 'doc_depends')
TIMEOUT_S = 120


class RosdepError(RuntimeError):
    """rosdep could not be run against the snapshot (not: a key did not resolve)."""


def package_keys(package_xml: Path, rosdistro: str = 'jazzy') -> Dict[str, List[str]]:
    """{dependency type: [rosdep keys]} of a package.xml, conditions evaluated for ROS 2."""
    from catkin_pkg.package import parse_package
    pkg = parse_package(str(package_xml))
    pkg.evaluate_conditions({'ROS_VERSION': '2', 'ROS_PYTHON_VERSION': '3', 'ROS_DISTRO': rosdistro})
    keys = {}
    for dep_type in DEP_TYPES:
        names = [d.name for d in getattr(pkg, dep_type) if d.evaluated_condition is not False]
        if names:
            keys[dep_type] = names
    return keys


def rosdep_env(snapshot: Path, home: Path, rosdistro: str) -> Dict[str, str]:
    """Environment that points rosdep at the snapshot only (sources list written under home)."""
    snapshot = Path(snapshot).resolve()
    sources = home / 'sources.list.d'
    sources.mkdir(parents=True, exist_ok=True)
    (sources / '20-default.list').write_text(
        '# the pinned rosdistro snapshot (test/data/rosdistro/README.md)\n'
        f'yaml {(snapshot / "rosdep" / "base.yaml").as_uri()}\n'
        f'yaml {(snapshot / "rosdep" / "python.yaml").as_uri()}\n')
    env = {k: v for k, v in os.environ.items() if not k.startswith(('ROSDEP_', 'ROSDISTRO_'))}
    env.update({
        'ROS_HOME': str(home / 'ros_home'),
        'ROSDEP_SOURCE_PATH': str(sources),
        'ROSDISTRO_INDEX_URL': (snapshot / 'index-v4.yaml').as_uri(),
        'ROS_DISTRO': rosdistro,
        'ROS_VERSION': '2',
        'ROS_PYTHON_VERSION': '3',
    })
    return env


def _rosdep(args: Sequence[str], env: Dict[str, str]) -> subprocess.CompletedProcess:
    code = 'import sys; from rosdep2.main import rosdep_main; sys.exit(rosdep_main())'
    try:
        return subprocess.run([sys.executable, '-c', code] + list(args), env=env,
                              capture_output=True, text=True, timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired:
        raise RosdepError(f'rosdep {" ".join(args[:2])} did not finish within {TIMEOUT_S} s') from None


def parse_resolve_output(stdout: str) -> Dict[str, Tuple[str, List[str]]]:
    """`rosdep resolve` stdout -> {key: (installer, [packages])}."""
    resolved, key, installer = {}, None, None
    for line in stdout.splitlines():
        m = re.fullmatch(r'#ROSDEP\[(.+)\]', line.strip())
        if m:
            key, installer = m.group(1), None
            continue
        if key is None:
            continue
        if installer is None and line.startswith('#'):
            installer = line[1:].strip()
            resolved[key] = (installer, [])
        elif installer is not None:
            resolved[key][1].extend(line.split())
    return resolved


class Resolver:
    """rosdep with its cache built from the snapshot (see snapshot_rosdep)."""

    def __init__(self, env: Dict[str, str], rosdistro: str):
        self.env, self.rosdistro = env, rosdistro

    def resolve(self, keys: Sequence[str], os_spec: str = 'ubuntu:noble'
                ) -> Tuple[Dict[str, Tuple[str, List[str]]], Dict[str, str]]:
        """({key: (installer, [packages])}, {key: rosdep's error}) for each key."""
        keys = list(dict.fromkeys(keys))
        if not keys:
            return {}, {}
        proc = _rosdep(['resolve', f'--os={os_spec}', f'--rosdistro={self.rosdistro}'] + keys,
                       self.env)
        resolved = parse_resolve_output(proc.stdout)
        errors = {}
        stderr_lines = [ln.strip() for ln in proc.stderr.splitlines() if ln.strip()]
        for key in keys:
            if key in resolved:
                continue
            said = [ln for ln in stderr_lines if f"'{key}'" in ln or f'[{key}]' in ln]
            errors[key] = '; '.join(dict.fromkeys(said)) or (
                f'not resolved (rosdep resolve rc {proc.returncode}): {proc.stderr.strip()}')
        if proc.returncode != 0 and not errors:
            raise RosdepError(f'rosdep resolve failed (rc {proc.returncode}) though every key '
                              f'printed a rule:\n{proc.stderr}')
        return resolved, {k: errors[k] for k in keys if k in errors}


@contextmanager
def snapshot_rosdep(snapshot: Path = SNAPSHOT, rosdistro: str = 'jazzy') -> Iterator[Resolver]:
    """`rosdep update` from the snapshot into a temporary ROS_HOME; yields a Resolver on it."""
    for name in ('rosdep/base.yaml', 'rosdep/python.yaml', f'{rosdistro}/distribution.yaml',
                 'index-v4.yaml'):
        if not (Path(snapshot) / name).is_file():
            raise RosdepError(f'rosdistro snapshot incomplete: {Path(snapshot) / name} missing')
    with tempfile.TemporaryDirectory(prefix='rosdep_check_') as tmp:
        env = rosdep_env(Path(snapshot), Path(tmp), rosdistro)
        update = _rosdep(['update', '--rosdistro', rosdistro], env)
        if update.returncode != 0 or 'ERROR' in update.stderr:
            raise RosdepError(f'rosdep update against {snapshot} failed (rc {update.returncode}):'
                              f'\n{update.stdout}\n{update.stderr}')
        yield Resolver(env, rosdistro)


def resolve(keys: Sequence[str], os_spec: str = 'ubuntu:noble', rosdistro: str = 'jazzy',
            snapshot: Path = SNAPSHOT) -> Tuple[Dict[str, Tuple[str, List[str]]], Dict[str, str]]:
    """Resolve keys with rosdep against the snapshot: ({key: (installer, packages)}, {key: error})."""
    with snapshot_rosdep(snapshot, rosdistro) as rosdep:
        return rosdep.resolve(keys, os_spec)


def keys_by_name(package_xml: Path, rosdistro: str = 'jazzy') -> Dict[str, List[str]]:
    """{key: [dependency types]} of a package.xml, in declaration order."""
    types_of = {}
    for dep_type, names in package_keys(package_xml, rosdistro).items():
        for name in names:
            types_of.setdefault(name, []).append(dep_type)
    return types_of


def check(package_xml: Path, os_spec: str, rosdistro: str, snapshot: Path = SNAPSHOT):
    """(rows [(key, dep types, installer, packages)], {key: error}) for every key of package_xml."""
    types_of = keys_by_name(package_xml, rosdistro)
    resolved, errors = resolve(list(types_of), os_spec, rosdistro, snapshot)
    rows = [(key, ','.join(types_of[key]), *resolved[key]) for key in types_of if key in resolved]
    return rows, errors


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog='tools/rosdep_check.py', description=__doc__.splitlines()[0])
    p.add_argument('--package-xml', type=Path, default=REPO / 'package.xml',
                   help='package manifest to check (default: the repository package.xml)')
    p.add_argument('--os', dest='os_spec', default='ubuntu:noble',
                   help='OS_NAME:OS_VERSION to resolve for (default %(default)s, the Jazzy platform)')
    p.add_argument('--rosdistro', default='jazzy', help='ROS distribution (default %(default)s)')
    p.add_argument('--snapshot', type=Path, default=SNAPSHOT,
                   help='rosdistro snapshot folder (default: test/data/rosdistro)')
    args = p.parse_args(argv)
    try:
        rows, errors = check(args.package_xml, args.os_spec, args.rosdistro, args.snapshot)
    except RosdepError as exc:
        print(f'rosdep check: error: {exc}', file=sys.stderr)
        return 2
    width = max([len(r[0]) for r in rows] + [len(k) for k in errors] + [3])
    for key, types, installer, packages in rows:
        print(f'{key:<{width}}  {types:<14}  {installer:<4}  {" ".join(packages)}')
    for key, why in errors.items():
        print(f'{key:<{width}}  UNRESOLVED      {why}')
    where = f'{args.rosdistro} on {args.os_spec}'
    if errors:
        print(f'rosdep check: {len(errors)} of {len(rows) + len(errors)} keys of {args.package_xml} '
              f'do not resolve for {where}: {", ".join(errors)}', file=sys.stderr)
        return 1
    print(f'rosdep check: all {len(rows)} keys of {args.package_xml} resolve for {where}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
