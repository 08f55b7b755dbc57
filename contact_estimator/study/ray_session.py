"""The study's Ray instance: an embedded one on loopback (the default), or an existing cluster.

Embedded (`address=None`): `ray.init(address='local')` with `workers` CPUs, no dashboard, a temp
dir of its own (no stale `ray_current_cluster` from an earlier run can make it join a dead
cluster), and every socket on 127.0.0.1: on Linux Ray takes the machine's external address as its
node IP and its GCS and raylets listen on every interface unless RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER=0
is in the environment when `ray` is imported and when its processes start (`loopback_env`). The
instance uses token authentication with a token made for this process (RAY_AUTH_TOKEN in the
environment: nothing written to ~/.ray, no warning printed).

Join (`address='auto'` or 'HOST:PORT'): a cluster the user started (`ray start --head`, then
`ray start --address HOST:PORT` on the other machines); nothing of its environment is changed. The
address is probed first: `ray.init` on an address where nothing answers retries for minutes.
"""
import logging
import os
import secrets
import shutil
import signal
import socket
import tempfile
import threading
import time
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Iterator, Optional

# Read by `import ray` (ray_constants) and inherited by every process Ray starts.
LOOPBACK_ENV = {'RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER': '0',   # node IP 127.0.0.1, bind loopback
                'RAY_USAGE_STATS_ENABLED': '0'}            # no usage-stats reporting or prompt
# A temp dir whose AF_UNIX socket paths (<dir>/session_<date>_<pid>/sockets/plasma_store) fit in
# the 107 bytes Linux allows.
SESSION_SUFFIX_LEN = len('/session_2026-12-15_12-13-29_777303_1234567/sockets/plasma_store')
AF_UNIX_MAX = 107
PROBE_TIMEOUT_S = 5.0


@dataclass
class ClusterInfo:
    """What the study runs on."""
    embedded: bool
    address: str
    nodes: int
    cpus: float
    gpus: float
    init_s: float
    temp_dir: Optional[str] = None

    def describe(self) -> str:
        kind = 'embedded Ray on 127.0.0.1' if self.embedded else f'Ray cluster {self.address}'
        return (f'{kind}: {self.nodes} node(s), {self.cpus:g} CPU(s)'
                + (f', {self.gpus:g} GPU(s)' if self.gpus else ''))


def loopback_env(env=None) -> dict:
    """Put the embedded instance's settings into `env` (default os.environ); returns it."""
    env = os.environ if env is None else env
    env.update(LOOPBACK_ENV)
    if env.setdefault('RAY_AUTH_MODE', 'token') == 'token':
        env.setdefault('RAY_AUTH_TOKEN', secrets.token_hex(32))
    return env


def import_ray(loopback: bool):
    """`import ray`, with the loopback settings in place first when `loopback`."""
    if loopback:
        loopback_env()
    import ray
    if loopback:      # ray imported earlier (by a test, another module): the constant is computed
        ray._private.ray_constants.ENABLE_RAY_CLUSTER = False
    return ray


def ray_temp_dir() -> str:
    """A fresh temp dir of the study's own (the system temp, or /tmp if that path is too long)."""
    base = tempfile.gettempdir()
    if len(base) + len('/ce-ray-xxxxxxxx') + SESSION_SUFFIX_LEN > AF_UNIX_MAX:
        base = '/tmp'
    return tempfile.mkdtemp(prefix='ce-ray-', dir=base)


def resolve_address(ray, address: str) -> str:
    """HOST:PORT of `address` ('auto': RAY_ADDRESS or the cluster of the last `ray start`),
    checked to answer; a clear error otherwise."""
    target = address
    if address == 'auto':
        from ray._private.services import canonicalize_bootstrap_address
        target = canonicalize_bootstrap_address('auto')
        if not target:
            raise ConnectionError('--address auto: no running Ray cluster found on this machine '
                                  '(start one with `ray start --head`, or give HOST:PORT)')
    host, _, port = target.rpartition(':')
    if not host or not port.isdigit():
        raise ValueError(f'--address must be auto or HOST:PORT, got {address!r}')
    try:
        with socket.create_connection((host, int(port)), timeout=PROBE_TIMEOUT_S):
            pass
    except OSError as exc:
        raise ConnectionError(f'no Ray cluster answers at {target} ({exc}); is `ray start --head` '
                              'running there?') from exc
    return target


def _cluster_info(ray, embedded: bool, address: str, init_s: float, temp_dir) -> ClusterInfo:
    nodes = [n for n in ray.nodes() if n.get('Alive')]
    res = ray.cluster_resources()
    return ClusterInfo(embedded=embedded, address=address, nodes=len(nodes),
                       cpus=float(res.get('CPU', 0)), gpus=float(res.get('GPU', 0)),
                       init_s=round(init_s, 3), temp_dir=temp_dir)


@contextmanager
def _keep_sigterm_handler():
    """ray.init() installs its own SIGTERM handler (exit without cleanup): keep the caller's, so
    SIGTERM still ends the run cleanly (the finished cells kept)."""
    main = threading.current_thread() is threading.main_thread()
    previous = signal.getsignal(signal.SIGTERM) if main else None
    try:
        yield
    finally:
        if main and previous is not None:
            signal.signal(signal.SIGTERM, previous)


@contextmanager
def ray_session(address: Optional[str] = None, workers: int = 2,
                gpus: Optional[int] = 0) -> Iterator[ClusterInfo]:
    """Start (address None) or join a Ray instance; always shut down (and clean up) on exit.
    `gpus`: GPUs of the embedded instance (None: as detected)."""
    embedded = address is None
    ray = import_ray(loopback=embedded)
    if ray.is_initialized():
        raise RuntimeError('Ray is already initialised in this process')
    quiet = dict(include_dashboard=False, log_to_driver=False, logging_level=logging.WARNING)
    temp = None
    if embedded:
        temp = ray_temp_dir()
        kw = dict(address='local', num_cpus=int(workers), _temp_dir=temp,
                  _node_ip_address='127.0.0.1', **quiet)
        if gpus is not None:
            kw['num_gpus'] = int(gpus)
    else:
        kw = dict(address=resolve_address(ray, address), **quiet)
    t0 = time.perf_counter()
    try:
        with _keep_sigterm_handler():
            ctx = ray.init(**kw)
        yield _cluster_info(ray, embedded, ctx.address_info.get('gcs_address') or kw['address'],
                            time.perf_counter() - t0, temp)
    finally:
        with _keep_sigterm_handler():
            ray.shutdown()
        if temp is not None:
            shutil.rmtree(temp, ignore_errors=True)
