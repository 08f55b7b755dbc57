"""The estimator's input handling, in-process: the JointState parser and the node's callback under
generated messages (hypothesis: any float, any length, any stamp), and the 1.5e154 regression.

The node is built in this process and its callback called directly with real sensor_msgs/JointState
objects (quick: no DDS in between; the DDS path of the same inputs is in test_estimator_node.py).
Oracle: a classifier written from the documented drop rules, and the offline ContactModel.predict.
"""
import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from contact_estimator.ros.messages import parse_joint_state

STATE = ('delta', 'v', 'z')
BOUNDS = {'delta': 10.0, 'v': 100.0, 'z': 1.0}


@pytest.fixture(scope='module')
def inprocess_estimator(tiny_model, ros_env):
    """The estimator node in this process (its callbacks called directly, nothing spun)."""
    import rclpy
    from rclpy.context import Context
    from rclpy.parameter import Parameter

    from contact_estimator.models.contact_model import ContactModel
    from contact_estimator.ros.estimator_node import ContactEstimatorNode
    ctx = Context()
    rclpy.init(context=ctx)
    overrides = [Parameter('mode', value='trajectory'), Parameter('model_path', value=str(tiny_model)), Parameter('input_topic', value='/fuzz/in'),
                 Parameter('wrench_topic', value='/fuzz/wrench'),
                 Parameter('admissibility_topic', value='/fuzz/admissibility'),
                 Parameter('state_topic', value='/fuzz/state'), Parameter('diagnostics_topic', value='/fuzz/diag')]
    node = ContactEstimatorNode(context=ctx, parameter_overrides=overrides)
    try:
        yield node, ContactModel.load(tiny_model)
    finally:
        node.destroy_node()
        ctx.try_shutdown()


def joint_state(frame, names, position, sec, nanosec, velocity=()):
    from sensor_msgs.msg import JointState
    msg = JointState()
    msg.header.frame_id = frame
    msg.header.stamp.sec, msg.header.stamp.nanosec = sec, nanosec
    msg.name, msg.position, msg.velocity = list(names), list(position), list(velocity)
    return msg


def expected_outcome(msg, last_stamp):
    """The drop reason (or 'estimated') the node's documented rules give for `msg`."""
    if msg.header.frame_id != 'contact':
        return 'wrong_frame'
    position, names = list(msg.position), list(msg.name)
    if len(position) != 3 or (names and sorted(names) != sorted(STATE)):
        return 'malformed'
    values = [position[names.index(n)] for n in STATE] if names else position
    if not all(math.isfinite(v) for v in values):
        return 'non_finite'
    if any(abs(v) > BOUNDS[n] for n, v in zip(STATE, values)):
        return 'out_of_range'
    if msg.header.stamp.nanosec >= 10**9:
        return 'malformed'
    stamp = msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec
    if last_stamp is not None and stamp == last_stamp:
        return 'duplicate'
    if last_stamp is not None and stamp < last_stamp:
        return 'out_of_order'
    return 'estimated'


ANY_FLOAT = st.floats(allow_nan=True, allow_infinity=True)
IN_RANGE = st.floats(-0.5, 0.5)
MESSAGES = st.builds(
    joint_state,
    frame=st.sampled_from(['contact'] * 6 + ['world', '']),
    names=st.one_of(st.just([]), st.just(list(STATE)), st.permutations(list(STATE)),
                    st.lists(st.sampled_from(['delta', 'v', 'z', 'x', '']), max_size=4)),
    position=st.one_of(st.lists(IN_RANGE, min_size=3, max_size=3), st.lists(ANY_FLOAT, min_size=3, max_size=3),
                       st.lists(ANY_FLOAT, max_size=7)),
    sec=st.one_of(st.integers(1_700_000_000, 1_700_000_010), st.integers(-2**31, 2**31 - 1)),
    nanosec=st.one_of(st.integers(0, 10**9 - 1), st.integers(0, 2**32 - 1)),
    velocity=st.lists(ANY_FLOAT, max_size=4))
FUZZ_EXAMPLES, FUZZ_BATCH = 550, 20          # 11,000 generated messages per run


def test_fuzz_estimator_callback_never_raises(inprocess_estimator):
    """Any float, any length, any stamp: no exception escapes the callback; each message is either
    estimated or counted under exactly the drop reason the rules give; statistics stay finite."""
    node, model = inprocess_estimator
    mat3 = model.material('material_3')
    seen = {'messages': 0}

    @settings(max_examples=FUZZ_EXAMPLES, deadline=None, database=None,
              suppress_health_check=list(HealthCheck))
    @given(st.lists(MESSAGES, min_size=FUZZ_BATCH, max_size=FUZZ_BATCH))
    def run(batch):
        node.onset.reset()
        first = last = None
        for msg in batch:
            want = expected_outcome(msg, last)
            before = dict(node.stats.counts, estimated=node.stats.estimated, received=node.stats.received)
            node.on_state(msg)
            after = dict(node.stats.counts, estimated=node.stats.estimated, received=node.stats.received)
            changed = {k for k in after if after[k] != before[k]} - {'received'}
            assert after['received'] == before['received'] + 1
            if want == 'estimated':
                stamp = msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec
                t = 0.0 if first is None else (stamp - first) * 1e-9
                pred = model.predict(mat3, t)
                finite = all(math.isfinite(float(x)) for x in (pred.f_n, pred.f_t, pred.delta, pred.v, pred.z))
                want = 'estimated' if finite else 'inference_error'
                if want == 'estimated':
                    first = stamp if first is None else first
                    last = stamp
            assert changed == {want}, (want, changed, msg)
            seen['messages'] += 1

    run()
    assert seen['messages'] >= 10_000, seen
    vals = node.diagnostics_values()
    for name in STATE:
        assert math.isfinite(vals[f'state_rms_error_{name}']), vals
    # both paths exercised in bulk. The draws are random per run: over 30 runs of this generator
    # (the rules above as the classifier) 'estimated' took 1049-1247 of the 11,000 messages (mean
    # 1146, sd 50) and out_of_range >= 1705, and one suite run saw 991; the bars sit well below
    # (a bar at 1000 failed there without a defect)
    assert node.stats.estimated > 500 and node.stats.counts['out_of_range'] > 100, node.stats.counts


def test_regression_position_1_5e154_is_dropped_not_fatal(inprocess_estimator):
    """A JointState position of 1.5e154 (also 1e300) ended the node with OverflowError, rc 1; 1e30 was
    accepted and kept the run's state RMS error at 3.4e29 for good. Now: out_of_range drops."""
    node, _model = inprocess_estimator
    node.onset.reset()
    node.stats.error.reset()
    counts = dict(node.stats.counts)
    sec = 1_700_000_100
    node.on_state(joint_state('contact', STATE, [0.001, 0.01, 0.0], sec, 0))
    rms_before = node.diagnostics_values()['state_rms_error_delta']
    for i, position in enumerate(([1.5e154, 0.0, 0.0], [1e300, 0.0, 0.0], [0.0, 0.0, 1e30], [0.0, -1e30, 0.0])):
        node.on_state(joint_state('contact', STATE, position, sec, 1000 * (i + 1)))
    node.on_state(joint_state('contact', STATE, [0.001, 0.01, 0.0], sec, 10_000_000))
    assert node.stats.counts['out_of_range'] == counts['out_of_range'] + 4
    vals = node.diagnostics_values()
    assert vals['state_rms_error_delta'] < 1.0 and math.isfinite(rms_before), vals
    assert vals['state_rms_error_z'] < 1.0 and vals['state_error_skipped'] == 0, vals


@settings(max_examples=500, deadline=None, database=None, suppress_health_check=list(HealthCheck))
@given(MESSAGES)
def test_fuzz_parse_joint_state(msg):
    """Never raises; returns 3 finite values in (delta, v, z) order, or a reason."""
    values, reason = parse_joint_state(msg, STATE)
    position, names = list(msg.position), list(msg.name)
    if len(position) != 3 or (names and sorted(names) != sorted(STATE)):
        assert (values, reason) == (None, 'malformed')
    elif not all(math.isfinite(v) for v in position):
        assert (values, reason) == (None, 'non_finite')
    else:
        assert reason == '' and values == tuple(position[names.index(n)] for n in STATE) if names \
            else values == tuple(position)
