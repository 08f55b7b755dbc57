"""DDS isolation: every process we start talks DDS on loopback only, in its own domain.

`ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST` keeps discovery on this machine, `ROS_LOCALHOST_ONLY`
(deprecated in Jazzy) is removed, and `ROS_DOMAIN_ID` is reserved through `domain_coordinator`
(ids 1-100, one port lock per id) so concurrent test sessions and demos never cross-talk.
`FASTRTPS_DEFAULT_PROFILES_FILE` points at config/fastdds_loopback.xml: Fast DDS binds the sockets it
receives on to 127.0.0.1 (not 0.0.0.0 and the external interface); intra-host data still goes
through shared memory.
"""
import contextlib
import os
from pathlib import Path
from typing import Dict, Iterator, Optional

from contact_estimator.config import config_dir

PROFILES_ENV = 'FASTRTPS_DEFAULT_PROFILES_FILE'     # Fast DDS 2.x (Jazzy)


def loopback_profile() -> Path:
    """The Fast DDS XML profile that keeps UDP on the loopback interface."""
    path = config_dir() / 'fastdds_loopback.xml'
    if not path.is_file():
        raise FileNotFoundError(f'Fast DDS loopback profile not found: {path}')
    return path


def isolated_env(domain_id: int, base: Optional[Dict[str, str]] = None) -> Dict[str, str]:
    """A copy of `base` (default os.environ) set up for loopback-only DDS in `domain_id`."""
    env = dict(os.environ if base is None else base)
    env['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    env['ROS_DOMAIN_ID'] = str(int(domain_id))
    env.pop('ROS_LOCALHOST_ONLY', None)
    env.pop('ROS_STATIC_PEERS', None)
    env.setdefault('RMW_IMPLEMENTATION', 'rmw_fastrtps_cpp')
    env[PROFILES_ENV] = str(loopback_profile())
    env.setdefault('PYTHONUNBUFFERED', '1')
    return env


@contextlib.contextmanager
def reserved_domain(apply_to_os_environ: bool = True) -> Iterator[Dict[str, str]]:
    """Reserve a ROS_DOMAIN_ID for the block; yields the isolated environment for children.

    With apply_to_os_environ, this process's own environment is switched too (and restored),
    so rclpy.init() in this process joins the same isolated domain.
    """
    import domain_coordinator
    with domain_coordinator.domain_id() as domain:
        env = isolated_env(domain)
        saved = dict(os.environ)
        if apply_to_os_environ:
            os.environ.clear()
            os.environ.update(env)
        try:
            yield env
        finally:
            if apply_to_os_environ:
                os.environ.clear()
                os.environ.update(saved)


def assert_isolated(env: Optional[Dict[str, str]] = None) -> None:
    """Refuse to touch DDS unless discovery is loopback-only and a domain id is set."""
    env = os.environ if env is None else env
    if env.get('ROS_AUTOMATIC_DISCOVERY_RANGE') != 'LOCALHOST' or 'ROS_DOMAIN_ID' not in env:
        raise RuntimeError('refusing to start DDS: set ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST and a '
                           'reserved ROS_DOMAIN_ID (see contact_estimator.ros.ros_env.reserved_domain)')
