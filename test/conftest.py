"""Shared fixtures: an isolated DDS domain for the whole test session, paths to real bags."""
import os
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from contact_estimator.ros.ros_env import reserved_domain  # noqa: E402


@pytest.fixture(scope='session', autouse=True)
def ros_env():
    """Loopback-only DDS in a domain reserved via domain_coordinator, for this process and children.

    Child processes get the returned dict as `env=`; rclpy.init() in-process uses os.environ.
    """
    with reserved_domain(apply_to_os_environ=True) as env:
        env = dict(env)
        env['PYTHONPATH'] = os.pathsep.join(filter(None, [str(REPO), env.get('PYTHONPATH')]))
        yield env


@pytest.fixture(scope='session')
def real_bags_dir():
    """../shared/real_bags: bags recorded by real rosbag2 (see its README)."""
    for candidate in (REPO.parent / 'shared' / 'real_bags', REPO / 'shared' / 'real_bags',
                      Path(os.environ.get('CONTACT_ESTIMATOR_REAL_BAGS', '/nonexistent'))):
        if candidate.is_dir():
            return candidate
    pytest.fail('real rosbag2 bags not found: expected ../shared/real_bags next to the repository')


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
