"""Shared fixtures: an isolated DDS domain for the whole test session, paths to real bags."""
from pathlib import Path

import pytest

from contact_estimator.ros.ros_env import reserved_domain

REPO = Path(__file__).resolve().parent.parent


@pytest.fixture(scope='session', autouse=True)
def ros_env():
    """Loopback-only DDS in a domain reserved via domain_coordinator, for this process and children.

    Child processes get the returned dict as `env=`; rclpy.init() in-process uses os.environ.
    """
    with reserved_domain(apply_to_os_environ=True) as env:
        yield dict(env)


@pytest.fixture(scope='session')
def real_bags_dir():
    """test/data/real_bags: bags recorded by real rosbag2 (Apache-2.0, see its README and LICENSE)."""
    path = REPO / 'test' / 'data' / 'real_bags'
    assert (path / 'talker.mcap').is_file(), f'{path} lacks the real rosbag2 test bags'
    return path


@pytest.fixture
def rclpy_context(ros_env):
    """An initialised rclpy context on the isolated domain, shut down afterwards."""
    import rclpy
    from rclpy.context import Context
    ctx = Context()
    rclpy.init(context=ctx)
    try:
        yield ctx
    finally:
        ctx.try_shutdown()
