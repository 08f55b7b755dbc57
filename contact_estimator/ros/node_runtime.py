"""Shared plumbing of the project's rclpy nodes: parameter specs, --help table, clean spin/shutdown.

Every node module declares its parameters as a list of `Param` (name, default, type, description).
`run_node` then:
- prints the parameter table on -h/--help (before rclpy.init, so it works without DDS);
- initialises rclpy with the given argv (`--ros-args -p x:=y --params-file f.yaml` work as usual);
- installs its own SIGINT/SIGTERM handlers that only set a stop flag, spins in short slices until the
  flag is set (or the node says it is done), calls the node's `finish()` (the recorder closes its bag
  there), destroys the node and shuts the context down. A signal is a normal stop: rc 0.

Parameters are declared with dynamic typing and coerced here, so `rate:=2` and `rate:=2.0` both work
and a wrong type gives an error naming the parameter instead of a type-mismatch traceback.
"""
import math
import os
import signal
import sys
import threading
from dataclasses import dataclass
from typing import Any, Callable, List, Optional, Sequence, Tuple

TYPES = ('bool', 'int', 'float', 'str', 'str[]', 'float[]')
EXECUTORS = ('events', 'single_threaded')


@dataclass(frozen=True)
class Param:
    name: str
    default: Any
    type: str            # one of TYPES
    description: str
    dynamic: bool = False   # takes effect at run time when changed (documented in the table)

    def coerce(self, value):
        """The value converted to this parameter's type; ValueError naming the parameter otherwise."""
        try:
            return _coerce(self.type, value)
        except (TypeError, ValueError) as exc:
            raise ValueError(f'parameter {self.name!r} must be {self.type}, got {value!r} ({exc})') from None


def executor_param() -> 'Param':
    return Param('executor', 'events', 'str',
                 "'events' (rclpy.experimental EventsExecutor) | 'single_threaded' (SingleThreadedExecutor)")


def check_executor(value: str) -> str:
    if value not in EXECUTORS:
        raise ValueError(f'parameter executor must be one of {EXECUTORS}, got {value!r}')
    return value


def _coerce(kind, value):
    if kind == 'bool':
        if isinstance(value, bool):
            return value
        if isinstance(value, str) and value.lower() in ('true', 'false'):
            return value.lower() == 'true'
        raise ValueError('not a bool')
    if kind == 'int':
        if isinstance(value, bool) or not float(value).is_integer():
            raise ValueError('not an integer')
        return int(value)
    if kind == 'float':
        if isinstance(value, bool):
            raise ValueError('not a number')
        return float(value)
    if kind == 'str':
        if not isinstance(value, str):
            raise ValueError('not a string')
        return value
    if kind == 'str[]':
        if isinstance(value, str):
            return [value] if value else []
        return [str(v) for v in value]
    if kind == 'float[]':
        return [float(v) for v in value]
    raise ValueError(f'unknown parameter type {kind}')


def _fmt_default(p: Param) -> str:
    if p.type == 'str':
        return repr(p.default)
    if p.type.endswith('[]'):
        return '[' + ', '.join(str(v) for v in p.default) + ']'
    if isinstance(p.default, float) and math.isnan(p.default):
        return 'nan'
    return str(p.default).lower() if isinstance(p.default, bool) else str(p.default)


def param_table(params: Sequence[Param]) -> str:
    """Plain-text table (for --help)."""
    rows = [(p.name, p.type, _fmt_default(p), ('[dynamic] ' if p.dynamic else '') + p.description)
            for p in params]
    w0 = max(len('parameter'), *(len(r[0]) for r in rows))
    w1 = max(len('type'), *(len(r[1]) for r in rows))
    w2 = min(28, max(len('default'), *(len(r[2]) for r in rows)))
    lines = [f'  {"parameter":<{w0}}  {"type":<{w1}}  {"default":<{w2}}  description']
    for r in rows:
        lines.append(f'  {r[0]:<{w0}}  {r[1]:<{w1}}  {r[2]:<{w2}}  {r[3]}')
    return '\n'.join(lines)


def param_table_markdown(params: Sequence[Param]) -> str:
    lines = ['| parameter | type | default | description |', '|---|---|---|---|']
    for p in params:
        desc = ('(dynamic) ' if p.dynamic else '') + p.description
        lines.append(f'| `{p.name}` | {p.type} | `{_fmt_default(p)}` | {desc.replace("|", "/")} |')
    return '\n'.join(lines)


def help_text(prog: str, node_name: str, description: str, params: Sequence[Param],
              params_file: str) -> str:
    return (f'usage: {prog} [-h] [--ros-args [-p NAME:=VALUE ...] [--params-file FILE] [-r FROM:=TO ...]]\n\n'
            f'{description}\n\n'
            f'ROS node "{node_name}". Parameters (set with --ros-args -p NAME:=VALUE or\n'
            f'--params-file {params_file}; [dynamic] ones can be changed at run time with ros2 param set):\n'
            f'{param_table(params)}\n')


def declare_params(node, params: Sequence[Param]) -> dict:
    """Declare every parameter (dynamic typing) and return {name: coerced value}."""
    from rcl_interfaces.msg import ParameterDescriptor
    values = {}
    for p in params:
        desc = ParameterDescriptor(description=p.description, dynamic_typing=True)
        value = node.declare_parameter(p.name, p.default, desc).value
        values[p.name] = p.coerce(p.default if value is None else value)
    return values


def split_help(argv: Sequence[str]) -> bool:
    """True if -h/--help appears among the non-ROS arguments."""
    args = list(argv)
    if '--ros-args' in args:
        args = args[:args.index('--ros-args')]
    return '-h' in args or '--help' in args


def non_ros_args(argv: Sequence[str]) -> List[str]:
    from rclpy.utilities import remove_ros_args
    return remove_ros_args(['prog'] + list(argv))[1:]


def run_node(make_node: Callable, argv: Optional[Sequence[str]], *, node_name: str,
             description: str, params: Sequence[Param], params_file: str,
             prog: Optional[str] = None) -> int:
    """Parse argv, build the node with `make_node(context)`, spin until stopped; return the rc.
    Usage and error lines name the command as invoked (`prog`, default basename of sys.argv[0])."""
    prog = prog or os.path.basename(sys.argv[0])
    argv = list(sys.argv[1:] if argv is None else argv)
    if split_help(argv):
        print(help_text(prog, node_name, description, params, params_file))
        return 0
    extra = non_ros_args(argv)
    if extra:
        print(f'{prog}: unrecognised arguments {extra} (node settings are ROS parameters: '
              f'--ros-args -p NAME:=VALUE; see --help)', file=sys.stderr)
        return 2

    import rclpy
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.signals import SignalHandlerOptions

    from contact_estimator.ros.ros_env import assert_isolated

    try:
        assert_isolated()
    except RuntimeError as exc:
        print(f'{prog}: {exc}', file=sys.stderr)
        return 2
    stop = threading.Event()
    previous = {}

    def _on_signal(signum, _frame):
        stop.set()

    for sig in (signal.SIGINT, signal.SIGTERM):
        previous[sig] = signal.signal(sig, _on_signal)
    context = Context()
    node = None
    rc = 0
    try:
        rclpy.init(args=[prog] + argv, context=context, signal_handler_options=SignalHandlerOptions.NO)
        try:
            node = make_node(context)
        except Exception as exc:  # noqa: BLE001 - report a clear reason, no traceback wall
            print(f'{prog}: cannot start node {node_name}: {exc}', file=sys.stderr)
            return 1
        kind = getattr(node, 'executor_kind', 'single_threaded')
        if kind == 'events':
            # rclpy's C++ events executor (rclpy.experimental): no per-callback wait-set rebuild.
            from rclpy.experimental import EventsExecutor
            executor = EventsExecutor(context=context)
        else:
            executor = SingleThreadedExecutor(context=context)
        executor.add_node(node)
        while not stop.is_set() and context.ok() and not getattr(node, 'done', False):
            executor.spin_once(timeout_sec=0.05)
        if hasattr(node, 'finish'):
            # Let the node drain what already arrived (the recorder loses nothing it received).
            node.finish(executor)
        rc = int(getattr(node, 'exit_code', 0) or 0)
    except Exception as exc:  # noqa: BLE001
        print(f'{prog}: node {node_name} failed: {type(exc).__name__}: {exc}', file=sys.stderr)
        import traceback
        traceback.print_exc()
        rc = 1
    finally:
        if node is not None:
            try:
                node.destroy_node()
            except Exception:  # noqa: BLE001
                pass
        context.try_shutdown()
        for sig, handler in previous.items():
            signal.signal(sig, handler)
    return rc


def drain(executor, counter: Callable[[], int], max_s: float, idle_slices: int = 5,
          slice_s: float = 0.02) -> Tuple[int, float, bool]:
    """Spin until `counter()` (messages handled so far) stays unchanged for `idle_slices` slices,
    or for at most `max_s` s. Returns (messages handled, seconds, True if it stopped at max_s with
    a message still waiting: what the middleware holds beyond that is not handled)."""
    import time
    t0 = time.monotonic()
    deadline, start, idle = t0 + max_s, counter(), 0
    while idle < idle_slices:
        if time.monotonic() >= deadline:     # one more look: is anything still waiting?
            before = counter()
            executor.spin_once(timeout_sec=0.0)
            return counter() - start, time.monotonic() - t0, counter() != before
        before = counter()
        executor.spin_once(timeout_sec=slice_s)
        idle = idle + 1 if counter() == before else 0
    return counter() - start, time.monotonic() - t0, False
