"""package.xml against rosdep and against the code: every key resolves for ROS 2 Jazzy on Ubuntu
noble with rosdep itself (offline, on the pinned rosdistro snapshot in test/data/rosdistro), every
import of the package is declared with the right scope (run time vs tests), and the pip
requirements of the two install routes carry the same dependencies.
"""
import ast
import hashlib
import importlib.util
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

REPO = Path(__file__).resolve().parent.parent
PACKAGE = 'contact_estimator'
SNAPSHOT = REPO / 'test' / 'data' / 'rosdistro'
REQS = REPO / 'requirements'

# Python imports that have a rosdep key (key as in the snapshot's rosdep/python.yaml).
ROSDEP_KEY = {
    'numpy': 'python3-numpy',
    'yaml': 'python3-yaml',
    'tqdm': 'python3-tqdm',
    'matplotlib': 'python3-matplotlib',
    'mcap_ros2': 'mcap-ros2-support',
    'pytest': 'python3-pytest',
    'rosbags': 'python3-rosbags-pip',
    'hypothesis': 'python3-hypothesis',
    'onnxruntime': 'python3-onnxruntime-pip',
}
# Python imports without a rosdep key: installed with pip, from this requirements line.
PIP_ONLY = {
    'torch': 'torch',
    'mcap': 'mcap',
    'zstandard': 'mcap',     # a dependency of mcap (compressed chunks)
    'lz4': 'mcap',           # a dependency of mcap (compressed chunks)
    'torchode': 'torchode',
    'ray': 'ray',
    'onnx': 'onnx',
}
# Declared run-time keys that the code needs without importing them.
USED_WITHOUT_IMPORT = {
    'std_msgs': 'bags/schemas.py reads std_msgs/msg/Header.msg (header of every contact message) '
                'from its share folder to write MCAP schemas',
}
# Test-only code inside the package: the benchmarks (`make bench` runs them from the venv).
TEST_SCOPE_IN_PACKAGE = ('bench',)


def _load_tool():
    spec = importlib.util.spec_from_file_location('rosdep_check', REPO / 'tools' / 'rosdep_check.py')
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


tool = _load_tool()


@pytest.fixture(scope='module')
def rosdep():
    """rosdep with its cache built from the snapshot only (`rosdep update` into a temp ROS_HOME)."""
    with tool.snapshot_rosdep(SNAPSHOT, 'jazzy') as resolver:
        yield resolver


@pytest.fixture(scope='module')
def declared():
    return tool.keys_by_name(REPO / 'package.xml')


@pytest.fixture(scope='module')
def jazzy_packages():
    """Names of every package released into Jazzy (the snapshot's jazzy/distribution.yaml)."""
    loader = getattr(yaml, 'CSafeLoader', yaml.SafeLoader)
    dist = yaml.load((SNAPSHOT / 'jazzy' / 'distribution.yaml').read_text(), Loader=loader)
    names = set()
    for repo, entry in dist['repositories'].items():
        release = entry.get('release')
        if release:
            names.update(release.get('packages', [repo]))
    return names


def _git_blob_id(path: Path) -> str:
    data = path.read_bytes()
    return hashlib.sha1(b'blob %d\0' % len(data) + data).hexdigest()


def test_snapshot_files_are_the_pinned_upstream_blobs():
    readme = (SNAPSHOT / 'README.md').read_text()
    pinned = dict((path, blob) for blob, path in re.findall(r'^([0-9a-f]{40})  (\S+)$', readme, re.M))
    assert set(pinned) == {'rosdep/base.yaml', 'rosdep/python.yaml', 'jazzy/distribution.yaml',
                           'LICENSE'}, pinned
    changed = {p: _git_blob_id(SNAPSHOT / p) for p, blob in pinned.items()
               if _git_blob_id(SNAPSHOT / p) != blob}
    assert not changed, f'snapshot files differ from the pinned upstream blobs: {changed}'
    assert 'BSD 3-Clause' in (SNAPSHOT / 'LICENSE').read_text()


def test_every_package_xml_key_resolves_for_jazzy_on_noble(rosdep, declared, jazzy_packages):
    resolved, errors = rosdep.resolve(list(declared), 'ubuntu:noble')
    assert not errors, 'package.xml keys without a rosdep rule for jazzy on ubuntu:noble:\n' + \
        '\n'.join(f'  {k} ({",".join(declared[k])}): {why}' for k, why in errors.items())
    # Independent oracle: a ROS package key is the apt package ros-jazzy-<name with dashes>.
    for key, (installer, packages) in resolved.items():
        if key in jazzy_packages:
            assert (installer, packages) == ('apt', ['ros-jazzy-' + key.replace('_', '-')]), key
    assert resolved['python3-numpy'] == ('apt', ['python3-numpy'])
    assert resolved['mcap-ros2-support'] == ('pip', ['mcap-ros2-support'])
    assert resolved['python3-rosbags-pip'] == ('pip', ['rosbags'])


def test_the_check_fails_on_the_keys_issue_13_named(rosdep):
    """The keys of the old package.xml: three without a rule, one to an unpinned torch+torchvision."""
    resolved, errors = rosdep.resolve(['python3-mcap', 'python3-mcap-ros2-support',
                                       'python3-torchode-pip', 'python3-pytorch-pip',
                                       'python3-torch'], 'ubuntu:noble')
    assert set(errors) == {'python3-mcap', 'python3-mcap-ros2-support', 'python3-torchode-pip'}
    assert all('no rosdep rule' in why for why in errors.values()), errors
    assert resolved['python3-pytorch-pip'] == ('pip', ['torch', 'torchvision'])
    assert resolved['python3-torch'] == ('apt', ['python3-torch'])
    # A rule that exists but not for this platform is an error too (not silently empty).
    _, errors = rosdep.resolve(['python3-torch'], 'ubuntu:focal')
    assert 'not available' in errors['python3-torch']


def test_rosdep_check_command_names_the_unresolved_key(tmp_path):
    """tools/rosdep_check.py (what `make rosdep-check` runs) on a copy of package.xml with one bad
    key: the good keys are listed with their rule, rc 1 names the bad one."""
    bad = tmp_path / 'package.xml'
    bad.write_text((REPO / 'package.xml').read_text().replace(
        '<test_depend>test_msgs</test_depend>',
        '<test_depend>test_msgs</test_depend>\n  <exec_depend>python3-torchode-pip</exec_depend>'))
    proc = subprocess.run([sys.executable, str(REPO / 'tools' / 'rosdep_check.py'),
                           '--package-xml', str(bad)], capture_output=True, text=True, timeout=180)
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert re.search(r'^rclpy +exec_depends +apt +ros-jazzy-rclpy$', proc.stdout, re.M), proc.stdout
    assert re.search(r'^python3-torchode-pip +UNRESOLVED .*no rosdep rule', proc.stdout, re.M)
    assert 'do not resolve for jazzy on ubuntu:noble: python3-torchode-pip' in proc.stderr


def _imports(path: Path):
    """Top-level module names imported by a file (absolute imports only)."""
    tree = ast.parse(path.read_text(), filename=str(path))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name.split('.')[0]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            yield node.module.split('.')[0]


def _scoped_imports():
    """{'run': {module: [files]}, 'test': {...}}: the package's own code is run time, except the
    benchmarks; test/ is test time. Standard library, first-party and test-local modules left out."""
    local = {p.stem for p in (REPO / 'test').rglob('*.py')} | {PACKAGE}
    scopes = {'run': {}, 'test': {}}
    files = [(p, 'test' if p.relative_to(REPO / PACKAGE).parts[0] in TEST_SCOPE_IN_PACKAGE
              else 'run') for p in sorted((REPO / PACKAGE).rglob('*.py'))]
    files += [(p, 'test') for p in sorted((REPO / 'test').rglob('*.py'))]
    for path, scope in files:
        for name in _imports(path):
            if name in sys.stdlib_module_names or name in local or name.startswith('ce_probe_'):
                continue
            scopes[scope].setdefault(name, set()).add(str(path.relative_to(REPO)))
    return scopes


def test_every_import_is_declared_with_its_scope(declared, jazzy_packages):
    """Run-time imports are exec_depends, test-only ones test_depends (or pip-only, documented);
    a declared run-time key that only the tests use is an error too."""
    run_keys = {k for k, types in declared.items() if set(types) & {'exec_depends', 'build_depends'}}
    test_keys = {k for k, types in declared.items() if 'test_depends' in types}
    scopes = _scoped_imports()
    problems, used = [], {'run': set(), 'test': set()}
    for scope, modules in scopes.items():
        for module, files in sorted(modules.items()):
            where = ', '.join(sorted(files)[:3])
            key = module if module in jazzy_packages else ROSDEP_KEY.get(module)
            if key is None and module not in PIP_ONLY:
                problems.append(f'{module} (imported by {where}) is neither a Jazzy package nor in '
                                f'ROSDEP_KEY / PIP_ONLY of {Path(__file__).name}: find its rosdep '
                                f'key (or pip requirement) and declare it')
            elif key is not None:
                used[scope].add(key)
                allowed = run_keys if scope == 'run' else run_keys | test_keys
                if key not in allowed:
                    kind = 'exec_depend' if scope == 'run' else 'test_depend'
                    problems.append(f'{module} (imported by {where}) needs <{kind}>{key}</{kind}> '
                                    f'in package.xml')
    for key in sorted(run_keys - used['run'] - set(USED_WITHOUT_IMPORT)):
        only_tests = key in used['test']
        problems.append(f'<exec_depend>{key}</exec_depend> is not used by the run-time code'
                        + (' (only by tests/benchmarks: make it a test_depend)' if only_tests else ''))
    for key in sorted(test_keys - used['test'] - used['run']):
        problems.append(f'<test_depend>{key}</test_depend> is imported nowhere')
    assert not problems, 'package.xml does not match the imports:\n  ' + '\n  '.join(problems)


def _requirement_names(*files):
    """Distribution names (lower case, '_' -> '-') of requirement files, following -r includes."""
    names = set()
    for name in files:
        for line in (REQS / name).read_text().splitlines():
            line = line.split('#', 1)[0].strip()
            if line.startswith('-r '):
                names |= _requirement_names(line[3:].strip())
            elif line:
                names.add(re.split(r'[\[<>=!~; ]', line, 1)[0].lower().replace('_', '-'))
    return names


def test_pip_routes_carry_the_declared_dependencies(declared, jazzy_packages):
    """ROS packages of package.xml <-> ros-jazzy-* wheels (pip-only route); pip-only imports are in
    requirements/python.txt (run time) or test.txt, and documented in package.xml and the README."""
    ros_run = {k for k, t in declared.items() if k in jazzy_packages and 'exec_depends' in t}
    ros_test = {k for k, t in declared.items() if k in jazzy_packages and t == ['test_depends']}
    wheels = {n[len('ros-jazzy-'):].replace('-', '_') for n in _requirement_names('ros-jazzy.txt')}
    assert wheels == ros_run, (f'requirements/ros-jazzy.txt vs run-time ROS keys of package.xml: '
                               f'missing wheels {sorted(ros_run - wheels)}, extra {sorted(wheels - ros_run)}')
    test_wheels = {n[len('ros-jazzy-'):].replace('-', '_') for n in _requirement_names('test.txt')
                   if n.startswith('ros-jazzy-')}
    assert ros_test <= test_wheels, f'test ROS keys without a wheel in test.txt: {ros_test - test_wheels}'
    assert not {n for n in _requirement_names('python.txt') if n.startswith('ros-')}, \
        'requirements/python.txt is the Python-only file (route 1): no ROS wheels in it'
    scopes = _scoped_imports()
    python_reqs, test_reqs = _requirement_names('python.txt'), _requirement_names('test.txt')
    manifest_comments = ' '.join(re.findall(r'<!--(.*?)-->', (REPO / 'package.xml').read_text(), re.S))
    readme = (REPO / 'README.md').read_text()
    for scope, reqs in (('run', python_reqs), ('test', test_reqs)):
        for module in sorted(set(scopes[scope]) & set(PIP_ONLY)):
            dist = PIP_ONLY[module]
            assert dist in reqs, f'{module} ({scope} time, no rosdep key) needs a line {dist}==... ' \
                f'in requirements/{"python" if scope == "run" else "test"}.txt'
            assert re.search(rf'\b{re.escape(dist)}\b', manifest_comments), \
                f'package.xml comments must say how {dist} (no rosdep key) is installed'
            if scope == 'run':
                assert re.search(rf'\b{re.escape(dist)}\b', readme), \
                    f'README must say how {dist} (no rosdep key) is installed'
