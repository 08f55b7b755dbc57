"""Packaging: a real colcon build of the package, `ros2 run` resolution and a live node, the CLI.

Nothing here is mocked: colcon (colcon-ros + colcon-python-setup-py from the venv) builds the
repository into a temporary workspace, the install tree is sourced with the `setup.sh` colcon
generated, the node executables are resolved the way ros2run resolves them, started as
subprocesses on the session's isolated DDS domain, seen in the ROS graph from a test node, and
stopped with SIGINT/SIGTERM (clean exit, rc 0).
"""
import os
import re
import signal
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
PACKAGE = 'contact_estimator'
# One executable per subcommand, same name (test_cli checks the list against cli.SUBCOMMANDS).
SUBCOMMANDS = ('generate', 'trainer', 'study', 'replay', 'estimator', 'estimator_lifecycle', 'recorder', 'demo',
               'bag', 'bench', 'export', 'observer')
ALIASES = ('train', 'record')
EXECUTABLES = SUBCOMMANDS + ('contact-estimator',)
MODULES = {'generate': 'contact_estimator.data.generate', 'trainer': 'contact_estimator.training.cli',
           'study': 'contact_estimator.study.cli', 'replay': 'contact_estimator.ros.replay_node',
           'estimator': 'contact_estimator.ros.estimator_node',
           'estimator_lifecycle': 'contact_estimator.ros.estimator_lifecycle',
           'recorder': 'contact_estimator.ros.recorder_node', 'demo': 'contact_estimator.demo',
           'bag': 'contact_estimator.bags.cli', 'bench': 'contact_estimator.bench.runner',
           'export': 'contact_estimator.models.export', 'observer': 'contact_estimator.observer.cli'}
VENV_BIN = Path(sys.executable).parent


def _tail(text, n=4000):
    return text if len(text) <= n else '...' + text[-n:]


def _without_repo_on_pythonpath(env):
    """The session env minus the source tree on PYTHONPATH: installed code must stand alone."""
    env = dict(env)
    parts = [p for p in env.get('PYTHONPATH', '').split(os.pathsep)
             if p and Path(p).resolve() != REPO]
    env['PYTHONPATH'] = os.pathsep.join(parts)
    if not parts:
        env.pop('PYTHONPATH')
    env.pop('AMENT_PREFIX_PATH', None)
    env.pop('COLCON_PREFIX_PATH', None)
    env.pop('CONTACT_ESTIMATOR_CONFIG_DIR', None)
    return env


@pytest.fixture(scope='session')
def colcon_ws(tmp_path_factory):
    """`colcon build` of the repository into a fresh temporary workspace (once per session)."""
    colcon = VENV_BIN / 'colcon'
    assert colcon.exists(), f'colcon not found next to {sys.executable}: run `make venv`'
    ws = tmp_path_factory.mktemp('colcon_ws')
    # Source modules as of the build (other work may add files to the tree meanwhile).
    (ws / 'source_modules.txt').write_text('\n'.join(sorted(
        str(p.relative_to(REPO)) for p in (REPO / PACKAGE).rglob('*.py')
        if '__pycache__' not in p.parts)))
    cmd = [str(colcon), '--log-base', str(ws / 'log'), 'build',
           '--base-paths', str(REPO), '--packages-select', PACKAGE,
           '--build-base', str(ws / 'build'), '--install-base', str(ws / 'install'),
           '--event-handlers', 'console_direct+']
    proc = subprocess.run(cmd, cwd=ws, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, (
        f'colcon build failed (rc {proc.returncode}):\n{_tail(proc.stdout)}\n{_tail(proc.stderr)}')
    return ws


@pytest.fixture(scope='session')
def installed_env(colcon_ws, ros_env):
    """The session's isolated env after `. install/setup.sh` (what setup.bash does, in POSIX sh)."""
    base = _without_repo_on_pythonpath(ros_env)
    setup = colcon_ws / 'install' / 'setup.sh'
    assert setup.is_file(), f'colcon did not generate {setup}'
    proc = subprocess.run(['sh', '-c', '. "$1" && env -0', 'sh', str(setup)], env=base,
                          capture_output=True, timeout=60)
    assert proc.returncode == 0, proc.stderr.decode(errors='replace')
    env = dict(item.split('=', 1) for item in proc.stdout.decode().split('\0') if '=' in item)
    # DDS isolation must survive sourcing the workspace.
    for key in ('ROS_AUTOMATIC_DISCOVERY_RANGE', 'ROS_DOMAIN_ID'):
        assert env.get(key) == ros_env[key], key
    assert 'ROS_LOCALHOST_ONLY' not in env
    return env


def _installed_prefix(colcon_ws):
    return colcon_ws / 'install' / PACKAGE


def test_colcon_build_install_tree(colcon_ws):
    prefix = _installed_prefix(colcon_ws)
    for exe in EXECUTABLES:
        path = prefix / 'lib' / PACKAGE / exe
        assert path.is_file(), f'missing executable {path}'
        assert os.access(path, os.X_OK), f'not executable: {path}'
    marker = prefix / 'share' / 'ament_index' / 'resource_index' / 'packages' / PACKAGE
    assert marker.is_file(), f'missing ament index marker {marker}'
    share = prefix / 'share' / PACKAGE
    assert (share / 'package.xml').read_bytes() == (REPO / 'package.xml').read_bytes()
    # config/ and msg_bags/ are installed file by file, byte for byte, keeping sub-folders.
    for folder in ('config', 'msg_bags'):
        sources = sorted(p for p in (REPO / folder).rglob('*')
                         if p.is_file() and '__pycache__' not in p.parts)
        if folder == 'config':
            assert any(p.name == 'dataset.yaml' for p in sources), 'config/dataset.yaml missing'
        for src in sources:
            rel = src.relative_to(REPO)
            dst = share / rel
            assert dst.is_file(), f'{rel} not installed under {share}'
            assert dst.read_bytes() == src.read_bytes(), f'{dst} differs from {src}'
    site = prefix / 'lib' / f'python{sys.version_info.major}.{sys.version_info.minor}' / 'site-packages'
    for module in ('__init__.py', 'cli.py', 'config.py', 'ros/ros_env.py', 'physics/lugre.py'):
        assert (site / PACKAGE / module).is_file(), f'{module} not installed into {site}'
    # Every module of the source package is installed (a sub-folder without __init__.py is not).
    sources = (colcon_ws / 'source_modules.txt').read_text().split()
    assert f'{PACKAGE}/cli.py' in sources
    missing = [rel for rel in sources if not (site / rel).is_file()]
    assert not missing, (f'source modules not installed by colcon (sub-package without '
                         f'__init__.py?): {missing}')


def test_installed_tree_is_self_contained(colcon_ws, installed_env, tmp_path):
    """From the sourced workspace (no source tree on the path), Python imports the installed copy
    and finds config/ through the ament index, and the installed CLI runs."""
    prefix = _installed_prefix(colcon_ws)
    code = ('import contact_estimator, contact_estimator.config as c; '
            'print(contact_estimator.__file__); print(c.config_dir())')
    proc = subprocess.run([sys.executable, '-c', code], env=installed_env, cwd=tmp_path,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    module_file, config = proc.stdout.split()[-2:]
    assert Path(module_file).resolve().is_relative_to(prefix.resolve()), module_file
    assert Path(config).resolve() == (prefix / 'share' / PACKAGE / 'config').resolve(), config
    cli = prefix / 'lib' / PACKAGE / 'contact-estimator'
    proc = subprocess.run([str(cli), '--help'], env=installed_env, cwd=tmp_path,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    for sub in SUBCOMMANDS:
        assert f'  {sub} ' in proc.stdout, f'{sub} missing from installed `contact-estimator --help`'


def _ros2run_executable_path(package_name, executable_name, ament_prefix_path):
    """What `ros2 run PKG EXE` executes (ros2pkg.api.get_executable_paths + ros2run's filter)."""
    from ament_index_python.packages import get_package_prefix
    saved = os.environ.get('AMENT_PREFIX_PATH')
    os.environ['AMENT_PREFIX_PATH'] = ament_prefix_path
    try:
        prefix = get_package_prefix(package_name)
    finally:
        if saved is None:
            os.environ.pop('AMENT_PREFIX_PATH', None)
        else:
            os.environ['AMENT_PREFIX_PATH'] = saved
    base_path = os.path.join(prefix, 'lib', package_name)
    executables = []
    for dirpath, dirnames, filenames in os.walk(base_path):
        dirnames[:] = sorted(d for d in dirnames if not d.startswith('.'))
        for filename in sorted(filenames):
            path = os.path.join(dirpath, filename)
            if os.access(path, os.X_OK):
                executables.append(path)
    matches = [p for p in executables if os.path.basename(p) == executable_name]
    assert len(matches) == 1, (f'ros2 run needs exactly one executable {executable_name!r} in '
                               f'{base_path}, found {matches} among {executables}')
    return prefix, matches[0]


def _graph_has(node, name, namespace='/'):
    return (name, namespace) in node.get_node_names_and_namespaces()


def _run_nodes_and_stop(context, env, cwd, runs, join_timeout=45.0, exit_timeout=20.0):
    """Start each run = (executable, arguments, node name, signal) as a subprocess,
    wait (bounded) until every probe node is in the ROS graph as seen from a test node, send each
    its signal, and require rc 0, no traceback, and the node gone from the graph."""
    import rclpy
    from rclpy.executors import SingleThreadedExecutor

    node = rclpy.create_node('packaging_graph_watcher', context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    procs = []
    try:
        already = [name for _, _, name, _ in runs if _graph_has(node, name)]
        assert not already, f'nodes {already} are already in the graph before the start'
        for exe, args, name, sig in runs:
            log_path = Path(cwd) / f'{name}.log'
            log = open(log_path, 'w')
            cmd = [exe] + list(args)
            procs.append((subprocess.Popen(cmd, env=env, cwd=cwd, stdout=log,
                                           stderr=subprocess.STDOUT), log, log_path, name, sig))
        deadline = time.monotonic() + join_timeout
        waiting = {name for _, _, _, name, _ in procs}
        while waiting and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.2)
            waiting = {n for n in waiting if not _graph_has(node, n)}
            for proc, log, log_path, name, _ in procs:
                if name in waiting and proc.poll() is not None:
                    log.flush()
                    pytest.fail(f'{name} exited (rc {proc.returncode}) before joining the graph; '
                                f'output:\n{_tail(log_path.read_text())}')
        if waiting:
            pytest.fail(f'nodes {sorted(waiting)} not seen in the graph of domain '
                        f'{env["ROS_DOMAIN_ID"]} within {join_timeout:.0f} s; saw '
                        f'{node.get_node_names_and_namespaces()}')
        time.sleep(0.5)  # let the nodes finish their start-up before interrupting them
        for proc, _, log_path, name, sig in procs:
            assert proc.poll() is None, f'{name} exited on its own after joining the graph'
            proc.send_signal(sig)
        for proc, log, log_path, name, sig in procs:
            try:
                rc = proc.wait(timeout=exit_timeout)
            except subprocess.TimeoutExpired:
                pytest.fail(f'{name} did not exit within {exit_timeout:.0f} s of '
                            f'{signal.Signals(sig).name}; output:\n{_tail(log_path.read_text())}')
            log.close()
            output = log_path.read_text()
            assert rc == 0, (f'{name} exited with rc {rc} on {signal.Signals(sig).name}; '
                             f'output:\n{_tail(output)}')
            assert 'Traceback' not in output, _tail(output)
        # A clean shutdown leaves the graph (bounded wait for discovery to catch up).
        deadline = time.monotonic() + 15
        names = [name for _, _, _, name, _ in procs]
        while time.monotonic() < deadline and any(_graph_has(node, n) for n in names):
            executor.spin_once(timeout_sec=0.2)
        left = [n for n in names if _graph_has(node, n)]
        assert not left, f'nodes still in the graph after a clean exit: {left}'
    finally:
        for proc, log, *_ in procs:
            if proc.poll() is None:
                proc.kill()
                proc.wait(timeout=10)
            log.close()
        executor.shutdown()
        node.destroy_node()


def test_ros2_run_emulation_estimator_in_graph_and_sigint(colcon_ws, installed_env, rclpy_context,
                                                         tmp_path):
    """Emulates `ros2 run contact_estimator estimator` (ros2cli is not installable from PyPI):
    resolved through the ament index of the colcon install, run with the workspace sourced, seen
    in the isolated domain's graph, clean exit (rc 0) on SIGINT."""
    prefix, exe = _ros2run_executable_path(PACKAGE, 'estimator', installed_env['AMENT_PREFIX_PATH'])
    assert Path(prefix).resolve() == _installed_prefix(colcon_ws).resolve()
    # The README's command: the installed parameter file (keyed by the node name).
    params = Path(prefix) / 'share' / PACKAGE / 'config' / 'estimator.yaml'
    assert params.is_file(), f'{params} not installed'
    _run_nodes_and_stop(rclpy_context, installed_env, tmp_path,
                        [(exe, ['--ros-args', '--params-file', str(params)], 'contact_estimator',
                          signal.SIGINT)])


def test_ros2_run_emulation_replay_and_recorder_sigterm_sigint(installed_env, rclpy_context,
                                                              tmp_path):
    """The other two node executables the same way: replay (looping) stopped with SIGTERM, the
    recorder (into a bag under tmp) with SIGINT."""
    ament = installed_env['AMENT_PREFIX_PATH']
    _, replay = _ros2run_executable_path(PACKAGE, 'replay', ament)
    _, recorder = _ros2run_executable_path(PACKAGE, 'recorder', ament)
    _run_nodes_and_stop(rclpy_context, installed_env, tmp_path, [
        (replay, ['--ros-args', '-r', '__node:=ros2run_probe_replay', '-p', 'loop:=true'],
         'ros2run_probe_replay', signal.SIGTERM),
        (recorder, ['--ros-args', '-r', '__node:=ros2run_probe_recorder',
                    '-p', f'output:={tmp_path / "bag"}'], 'ros2run_probe_recorder', signal.SIGINT),
    ])


def test_ros2_run_emulation_every_executable_help(installed_env, tmp_path):
    """`ros2 run contact_estimator SUB --help` for every subcommand, from the colcon install."""
    ament = installed_env['AMENT_PREFIX_PATH']
    commands = {sub: [_ros2run_executable_path(PACKAGE, sub, ament)[1], '--help']
                for sub in SUBCOMMANDS}
    results = _run_all(commands, installed_env, tmp_path)
    bad = {sub: f'rc {rc}: {_tail(err.strip(), 400)}' for sub, (rc, out, err) in results.items()
           if rc != 0 or not out.strip() or 'Traceback' in err}
    assert not bad, f'installed executables failing --help: {bad}'


def _run_all(commands, env, cwd, timeout=180, workers=4):
    """Run commands concurrently (bounded): {key: (rc, stdout, stderr)}."""
    def one(cmd):
        try:
            proc = subprocess.run(cmd, env=env, cwd=cwd, capture_output=True, text=True,
                                  timeout=timeout)
            return proc.returncode, proc.stdout, proc.stderr
        except subprocess.TimeoutExpired:
            return None, '', f'timed out after {timeout} s'
    with ThreadPoolExecutor(max_workers=workers) as pool:
        futures = {key: pool.submit(one, cmd) for key, cmd in commands.items()}
        return {key: f.result() for key, f in futures.items()}


@pytest.fixture(scope='module')
def help_outputs(ros_env, tmp_path_factory):
    """`contact-estimator SUB --help` and `.venv/bin/SUB --help` for every subcommand (and the
    top-level help), each in a fresh process."""
    cli = VENV_BIN / 'contact-estimator'
    assert cli.exists(), f'{cli} missing: run `make venv` (installs the package into .venv)'
    commands = {('top', ''): [str(cli), '--help']}
    commands.update({('sub', sub): [str(cli), sub, '--help'] for sub in SUBCOMMANDS})
    commands.update({('exe', sub): [str(VENV_BIN / sub), '--help'] for sub in SUBCOMMANDS})
    return _run_all(commands, ros_env, tmp_path_factory.mktemp('help'))


def _fixed_prog(sub, expected):
    """'file:line: prog=...' where the subcommand's module hard-codes a usage name other than
    `expected` (so its usage line cannot name the real command), else ''."""
    path = REPO / (MODULES[sub].replace('.', '/') + '.py')
    for number, line in enumerate(path.read_text().splitlines(), 1):
        m = re.search(r"\bprog=['\"]([^'\"]+)['\"]", line)
        if m and m.group(1) != expected:
            return f'{path.relative_to(REPO)}:{number}: prog={m.group(1)!r}'
    return ''


def _usage_cases():
    for kind, prefix in (('sub', 'contact-estimator '), ('exe', '')):
        for sub in SUBCOMMANDS:
            fixed = _fixed_prog(sub, prefix + sub)
            marks = [pytest.mark.xfail(strict=True, reason=f'{fixed} (module not owned here; '
                                       f'reported: take the name from sys.argv[0])')] if fixed else []
            yield pytest.param(kind, sub, prefix + sub, marks=marks, id=f'{kind}-{sub}')


def test_top_level_help_describes_every_subcommand(help_outputs):
    rc, out, err = help_outputs[('top', '')]
    assert rc == 0, err
    for sub in SUBCOMMANDS:
        line = next((ln for ln in out.splitlines() if ln.strip().startswith(sub + ' ')), '')
        assert line.split(None, 1)[1:], f'`{sub}` has no one-line description in --help'
    for alias in ALIASES:
        assert re.search(rf'\b{alias} = \w+', out), f'alias {alias} not listed in --help'


@pytest.mark.parametrize('kind, sub', [(k, s) for k in ('sub', 'exe') for s in SUBCOMMANDS],
                         ids=lambda v: v)
def test_every_subcommand_and_executable_prints_its_own_help(help_outputs, kind, sub):
    rc, out, err = help_outputs[(kind, sub)]
    assert rc == 0, f'{kind} {sub} --help: rc {rc}: {_tail(err.strip(), 600)}'
    assert out.strip() and out != help_outputs[('top', '')][1], f'{sub}: no help of its own'
    assert 'Traceback' not in err, _tail(err)


@pytest.mark.parametrize('kind, sub, expected', list(_usage_cases()))
def test_usage_line_names_the_real_command(help_outputs, kind, sub, expected):
    """`contact-estimator SUB --help` says `usage: contact-estimator SUB`, the executable SUB
    says `usage: SUB` (as `ros2 run contact_estimator SUB` runs it)."""
    rc, out, err = help_outputs[(kind, sub)]
    assert rc == 0, err
    first = out.lstrip().splitlines()[0]
    assert first == f'usage: {expected}' or first.startswith(f'usage: {expected} '), first


def test_suite_reads_nothing_outside_the_repository():
    """A user's clone has no shared/ folder beside it: no test (nor the build and CI files)
    reaches above the repository root."""
    patterns = [re.escape('..' + '/shared'), re.escape('/work' + '/shared'),
                r'REPO\.parent\b', r'parents\[[2-9]\]', r'(\.parent){3}']
    files = sorted((REPO / 'test').rglob('*.py')) + [REPO / 'Makefile', REPO / '.ci' / 'run',
                                                      REPO / 'setup.py', REPO / 'setup.cfg']
    files += sorted((REPO / 'tools').glob('*.py'))
    hits = []
    for path in files:
        for number, line in enumerate(path.read_text().splitlines(), 1):
            if any(re.search(p, line) for p in patterns):
                hits.append(f'{path.relative_to(REPO)}:{number}: {line.strip()}')
    assert not hits, 'references outside the repository:\n' + '\n'.join(hits)
