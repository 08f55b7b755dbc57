"""`contact-estimator`: one user-facing command with a subcommand per job.

Each subcommand lazily imports its module and calls ``main(argv) -> int`` with the remaining
arguments; the module owns its own argparse (so ``contact-estimator SUB --help`` is the module's
help). Importing a module only when it is asked for keeps ``contact-estimator --help`` fast and
lets one subcommand work while another's dependencies are missing.

Every subcommand is also installed as an executable of the same name (``ros2 run contact_estimator
SUB``, ``.venv/bin/SUB``): the console scripts call ``run_executable(SUB)``, which dispatches the
same way with usage lines naming the executable. ``train`` and ``record`` are kept as aliases of
``trainer`` and ``recorder``.
"""
import difflib
import importlib
import os
import sys
from typing import List, Optional

from contact_estimator import __version__

PROG = 'contact-estimator'

# name -> (module, one-line description, runs DDS by itself and needs a private domain when none is set)
SUBCOMMANDS = {
    'generate': ('contact_estimator.data.generate',
                 'simulate LuGre contact streams and write them as rosbag2 MCAP bags', False),
    'trainer': ('contact_estimator.training.cli',
                'train a contact model (data-only MLP, PINN, PINN+cone penalty, UDE) from a bag',
                False),
    'study': ('contact_estimator.study.cli',
              'run the comparison study (methods x noise x density x seeds) and write its report', False),
    'replay': ('contact_estimator.ros.replay_node',
               'ROS 2 node: publish a recorded contact bag on its topics in (scaled) real time', False),
    'estimator': ('contact_estimator.ros.estimator_node',
                  'ROS 2 node: estimate contact forces live from measured state with a trained model',
                  False),
    'estimator_lifecycle': ('contact_estimator.ros.estimator_lifecycle',
                            'ROS 2 managed (lifecycle) node: the estimator behind configure/activate',
                            False),
    'recorder': ('contact_estimator.ros.recorder_node',
                 'ROS 2 node: record contact topics into a rosbag2 MCAP bag', False),
    'demo': ('contact_estimator.demo',
             'end-to-end run: generate, train, replay + estimate live over ROS 2, record, report', True),
    'bag': ('contact_estimator.bags.cli',
            'bag tools: info (like ros2 bag info), export (CSV per topic), reindex (repair a killed recording)',
            False),
    'bench': ('contact_estimator.bench.runner',
              'run all benchmarks and write reports/bench/bench.json', False),
    'export': ('contact_estimator.models.export',
               'export a trained model to ONNX / TorchScript (C++, ros2_control), with a parity check',
               False),
    'observer': ('contact_estimator.observer.cli',
                 'online observer offline: held-out evaluation table (eval), run on a bag (run)',
                 False),
}
# Older names, still accepted: alias -> subcommand.
ALIASES = {'train': 'trainer', 'record': 'recorder'}


def _help_text() -> str:
    width = max(len(name) for name in SUBCOMMANDS)
    lines = [
        f'usage: {PROG} [-h] [--version] SUBCOMMAND [ARGS...]',
        '',
        'Physics-guided soft-contact force estimation on ROS 2 Jazzy.',
        '',
        'subcommands:',
    ]
    lines += [f'  {name:<{width}}  {desc}' for name, (_, desc, _) in SUBCOMMANDS.items()]
    aliases = ', '.join(f'{alias} = {sub}' for alias, sub in ALIASES.items())
    lines += [
        f'  (aliases: {aliases})',
        '',
        'options:',
        '  -h, --help  show this help and exit',
        '  --version   print the package version and exit',
        '',
        f'Run `{PROG} SUBCOMMAND --help` for the options of one subcommand. ROS 2 nodes also accept',
        '`--ros-args -p name:=value --params-file file.yaml`. Each subcommand is also an executable',
        'of the same name (`ros2 run contact_estimator SUBCOMMAND`).',
    ]
    return '\n'.join(lines)


def _error(msg: str, rc: int) -> int:
    print(f'{PROG}: error: {msg}', file=sys.stderr)
    return rc


def _load_main(sub: str):
    """Import the subcommand's module and return its main, or (None, error message)."""
    module_name = SUBCOMMANDS[sub][0]
    try:
        module = importlib.import_module(module_name)
    except ModuleNotFoundError as exc:
        missing = exc.name or ''
        if missing and (missing == module_name or module_name.startswith(missing + '.')):
            return None, (f"subcommand '{sub}' is not available: module {module_name} is not part "
                          f'of this installation (contact_estimator {__version__})')
        return None, (f"subcommand '{sub}' needs the Python module '{missing}', which is not "
                      f'installed (needed by {module_name}); run `make venv`, or install the '
                      f'Python dependencies with pip from requirements/python.txt (README: '
                      f'"For ROS 2 Jazzy users")')
    main = getattr(module, 'main', None)
    if not callable(main):
        return None, f'module {module_name} has no main(argv) function'
    return main, None


def _run(prog: str, main, rest: List[str]) -> int:
    saved_argv = sys.argv
    # argparse derives `prog` from basename(argv[0]): usage lines read "contact-estimator SUB"
    # (or the executable's name, for run_executable).
    sys.argv = [prog] + list(rest)
    try:
        rc = main(list(rest))
    finally:
        sys.argv = saved_argv
    if rc is None:
        return 0
    return int(rc) if isinstance(rc, (int, bool)) else 1


def dispatch(sub: str, rest: List[str], prog: str) -> int:
    """Run subcommand `sub` (a key of SUBCOMMANDS) with arguments `rest`; `prog` is argv[0]."""
    entry, problem = _load_main(sub)
    if entry is None:
        return _error(problem, 1)
    wants_domain = SUBCOMMANDS[sub][2]
    is_help = any(a in ('-h', '--help') for a in rest)
    try:
        if wants_domain and not is_help and 'ROS_DOMAIN_ID' not in os.environ:
            # A self-contained run (the demo) must never talk to anybody else's DDS graph:
            # reserve a private domain (loopback only) for it and every process it starts.
            from contact_estimator.ros.ros_env import reserved_domain
            with reserved_domain(apply_to_os_environ=True) as env:
                print(f'[{prog}] DDS on loopback only, ROS_DOMAIN_ID={env["ROS_DOMAIN_ID"]}',
                      flush=True)
                return _run(prog, entry, rest)
        return _run(prog, entry, rest)
    except KeyboardInterrupt:
        print(f'[{prog}] interrupted', file=sys.stderr)
        return 130


def main(argv: Optional[List[str]] = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv:
        print(_help_text(), file=sys.stderr)
        return 2
    first = argv[0]
    if first in ('-h', '--help', 'help'):
        if first == 'help' and len(argv) > 1:
            return main([argv[1], '--help'])
        print(_help_text())
        return 0
    if first == '--version':
        print(f'{PROG} {__version__}')
        return 0
    sub = ALIASES.get(first, first)
    if sub not in SUBCOMMANDS:
        close = difflib.get_close_matches(first, list(SUBCOMMANDS) + list(ALIASES), n=1)
        hint = f"; did you mean '{close[0]}'?" if close else ''
        return _error(f"unknown subcommand '{first}'{hint} (choose from {', '.join(SUBCOMMANDS)})",
                      2)
    return dispatch(sub, argv[1:], f'{PROG} {sub}')


def run_executable(sub: str, argv: Optional[List[str]] = None) -> int:
    """The installed executable `sub` (console script): `contact-estimator SUB`, usage lines
    naming the executable as it was called (basename of argv[0], e.g. under `ros2 run`)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    prog = os.path.basename(sys.argv[0] or '') or sub
    return dispatch(sub, argv, prog)


# Console scripts (setup.py): one executable per subcommand, same name.
def generate_main() -> int:
    return run_executable('generate')


def trainer_main() -> int:
    return run_executable('trainer')


def study_main() -> int:
    return run_executable('study')


def replay_main() -> int:
    return run_executable('replay')


def estimator_main() -> int:
    return run_executable('estimator')


def estimator_lifecycle_main() -> int:
    return run_executable('estimator_lifecycle')


def recorder_main() -> int:
    return run_executable('recorder')


def demo_main() -> int:
    return run_executable('demo')


def bag_main() -> int:
    return run_executable('bag')


def bench_main() -> int:
    return run_executable('bench')


def export_main() -> int:
    return run_executable('export')


def observer_main() -> int:
    return run_executable('observer')


if __name__ == '__main__':
    sys.exit(main())
