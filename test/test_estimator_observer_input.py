"""The observer mode's input handling, in-process: the node's two callbacks (measured state, applied
force) called directly with real message objects. Bad force messages are counted by reason and the
held force stays; a state whose force stops is dropped as stale_force (never estimated with an
unknown force) and the filter restarts keeping its damping estimate; generated force messages
(hypothesis: any float, any stamp, any frame) never raise. The node stays up throughout.

Oracle: the documented drop rules (README, estimator) and observer.run_filter on the same samples."""
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from contact_estimator.ros.messages import joint_state, wrench_stamped

T0 = 1_800_000_000_000_000_000
MS = 1_000_000


def _make_node(ctx, **extra):
    from rclpy.parameter import Parameter

    from contact_estimator.ros.estimator_node import ContactEstimatorNode
    values = dict((
        ('material', 'material_5'), ('input_topic', '/obsin/state'), ('force_topic', '/obsin/force'),
        ('wrench_topic', '/obsin/wrench'), ('admissibility_topic', '/obsin/adm'), ('state_topic', '/obsin/st'),
        ('wrench_sigma_topic', '/obsin/sigma'), ('observer_topic', '/obsin/obs'),
        ('diagnostics_topic', '/obsin/diag'), ('noise_delta', 1e-4), ('noise_v', 1e-3),
        ('force_max_age', 0.055)), **extra)
    return ContactEstimatorNode(context=ctx, parameter_overrides=[Parameter(k, value=v) for k, v in values.items()])


@pytest.fixture(scope='module')
def observer_node(ros_env):
    import rclpy
    from rclpy.context import Context
    ctx = Context()
    rclpy.init(context=ctx)
    node = _make_node(ctx)
    try:
        yield node
    finally:
        node.destroy_node()
        ctx.try_shutdown()


def _reset(node):
    from std_srvs.srv import Trigger
    assert node.on_reset(Trigger.Request(), Trigger.Response()).success


def _stream(n=300):
    from observer_helpers import stream
    s, std = stream('material_5', t_end=(n - 1) * 0.01, seed=2)
    return s, T0 + np.round(s.t * 1e9).astype(np.int64)


def test_bad_force_messages_are_counted_and_the_held_force_stays(observer_node):
    node = observer_node
    s, stamps = _stream(200)
    _reset(node)
    before = dict(node.stats.counts)
    est0 = node.stats.estimated
    for i in range(200):
        node.on_state(joint_state(int(stamps[i]), list(s.measured[i])))
        node.on_force(wrench_stamped(int(stamps[i]), float(s.f_ext[i])))
        if i == 100:      # each kind of bad force message once, between two good ones
            node.on_force(wrench_stamped(int(stamps[i]) + 1, math.nan))
            node.on_force(wrench_stamped(int(stamps[i]) + 2, 1.0, frame_id='elsewhere'))
            node.on_force(wrench_stamped(int(stamps[i]) - 5 * MS, 1.0))
            bad = wrench_stamped(int(stamps[i]) + 3, 1.0)
            bad.header.stamp.nanosec = 1_500_000_000                        # nanosec >= 1e9
            node.on_force(bad)
            node.on_force(wrench_stamped(int(stamps[i]), 1.0))             # duplicate stamp
    got = {r: node.stats.counts[r] - before[r] for r in node.stats.counts}
    assert got['force_non_finite'] == 1 and got['force_wrong_frame'] == 1, got
    assert got['force_out_of_order'] == 2 and got['force_malformed'] == 1, got
    assert node.stats.estimated - est0 == 200 and sum(got[r] for r in ('stale_force', 'inference_error')) == 0
    vals = node.diagnostics_values()
    vals.update(node.observer_values())
    assert vals['force_non_finite_messages'] >= 1 and vals['pending_samples'] == 0, vals
    assert abs(vals['damping'] / s.material.c_n - 1) < 0.05, vals
    assert vals['damping_prior_recentred'] == 0, vals        # the table's c_n: the prior fits


def test_a_state_whose_force_stopped_is_dropped_as_stale_force(observer_node):
    node = observer_node
    s, stamps = _stream(300)
    _reset(node)
    before, est0 = dict(node.stats.counts), node.stats.estimated
    restarts = node.mode_impl.restarts
    for i in range(300):
        node.on_state(joint_state(int(stamps[i]), list(s.measured[i])))
        if not 150 <= i < 200:                       # the force topic pauses for 0.5 s
            node.on_force(wrench_stamped(int(stamps[i]), float(s.f_ext[i])))
    stale = node.stats.counts['stale_force'] - before['stale_force']
    # the samples more than force_max_age (0.055 s) after the last force are stale; those within
    # it were released with the held force when the force came back (zero-order hold)
    assert stale == 50 - 5, stale
    assert node.stats.estimated - est0 == 300 - stale
    assert node.mode_impl.restarts > restarts and node.mode_impl.theta is not None


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(value=st.floats(allow_nan=True, allow_infinity=True), sec=st.integers(-2**31, 2**31 - 1),
       nanosec=st.integers(0, 2**32 - 1), frame=st.sampled_from(['contact', '', 'x']))
def test_fuzz_force_callback_never_raises(observer_node, value, sec, nanosec, frame):
    from geometry_msgs.msg import WrenchStamped
    msg = WrenchStamped()
    msg.header.frame_id = frame
    msg.header.stamp.sec, msg.header.stamp.nanosec = sec, nanosec
    msg.wrench.force.z = value
    before = sum(observer_node.stats.counts.values()) + len(observer_node.sync.forces)
    observer_node.on_force(msg)
    assert sum(observer_node.stats.counts.values()) + len(observer_node.sync.forces) >= before


def test_a_far_damping_prior_is_recentred_and_said_in_diagnostics(rclpy_context):
    """c_prior 4x the stream's c_n (a material off the learned trend): the prior check re-centres it
    once into the contact, the diagnostics say so with theta's distance in prior sd, and the damping
    estimate ends near c_n; prior_check_sd 0 leaves it alone. Every sample is estimated."""
    s, stamps = _stream(250)
    for k_sd, recentred in ((2.0, 1), (0.0, 0)):
        node = _make_node(rclpy_context, c_prior=4.0 * s.material.c_n, prior_check_sd=k_sd)
        try:
            for i in range(len(s.t)):
                node.on_state(joint_state(int(stamps[i]), list(s.measured[i])))
                node.on_force(wrench_stamped(int(stamps[i]), float(s.f_ext[i])))
            vals = node.observer_values()
            assert node.stats.estimated == len(s.t)
            assert vals['damping_prior_recentred'] == recentred, vals
            if recentred:
                assert vals['damping_prior_conflict_sd'] > 4.0, vals
                assert abs(vals['damping'] / s.material.c_n - 1) < 0.05, vals
        finally:
            node.destroy_node()
