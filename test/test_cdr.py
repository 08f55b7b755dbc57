"""Fast CDR: the fixed-layout decoders and encoders against rosbags, rclpy and mcap_ros2."""
import struct

import numpy as np
import pytest

from contact_estimator.bags import cdr
from contact_estimator.data import contact_bag
from contact_estimator.data import topics as ct
from contact_estimator.physics.lugre import STATE_NAMES

from bag_helpers import jazzy_store, BagWriterEncoders


def test_fast_decoders_equal_rosbags_and_rclpy():
    from rclpy.serialization import deserialize_message, serialize_message
    from sensor_msgs.msg import JointState

    from contact_estimator.ros.messages import joint_state, wrench_stamped
    rng = np.random.default_rng(2)
    store = jazzy_store()
    enc_j = BagWriterEncoders.get(ct.JOINT_STATE)
    enc_w = BagWriterEncoders.get(ct.WRENCH_STAMPED)
    stamps = [int(x) for x in rng.integers(0, (2**31 - 1) * 10**9, 50)]
    vals = rng.standard_normal((50, 3))
    forces = rng.standard_normal(50)
    # mcap_ros2 encoding; one message with other joint order and one with a longer frame id
    js = [enc_j(ct.joint_state_msg(s, v)) for s, v in zip(stamps, vals)]
    js[7] = enc_j(dict(ct.joint_state_msg(stamps[7], vals[7][[2, 0, 1]]), name=['z', 'delta', 'v']))
    js[8] = enc_j(dict(ct.joint_state_msg(stamps[8], vals[8]),
                       header={'stamp': ct.stamp_of(stamps[8]), 'frame_id': 'other_frame'}))
    st, got = cdr.decode_joint_states(js, STATE_NAMES)
    ref = [store.deserialize_cdr(b, ct.JOINT_STATE) for b in js]
    assert st.tolist() == [r.header.stamp.sec * 10**9 + r.header.stamp.nanosec for r in ref]
    np.testing.assert_array_equal(got, vals)
    ws = [enc_w(ct.wrench_msg(s, f, f * 2)) for s, f in zip(stamps, forces)]
    st, force, torque = cdr.decode_wrenches(ws)
    ref = [store.deserialize_cdr(b, ct.WRENCH_STAMPED) for b in ws]
    np.testing.assert_array_equal(force, [[r.wrench.force.x, r.wrench.force.y, r.wrench.force.z]
                                          for r in ref])
    np.testing.assert_array_equal(force[:, 2], forces)
    assert st.tolist() == stamps
    # rclpy's serialization (garbage padding bytes, trailing bytes) decodes to the same values
    rj = [serialize_message(joint_state(s, v)) for s, v in zip(stamps, vals)]
    st, got = cdr.decode_joint_states(rj, STATE_NAMES)
    np.testing.assert_array_equal(got, vals)
    assert st.tolist() == stamps
    ref = deserialize_message(rj[3], JointState)
    assert list(ref.position) == list(got[3])
    rw = [serialize_message(wrench_stamped(s, float(f))) for s, f in zip(stamps, forces)]
    np.testing.assert_array_equal(cdr.decode_wrenches(rw)[1][:, 2], forces)
    with pytest.raises(ValueError, match='lack'):
        cdr.decode_joint_states([enc_j(dict(ct.joint_state_msg(1, [1, 2]), name=['a', 'b']))],
                               names=STATE_NAMES)


def test_fixed_layout_encoders_are_byte_identical_to_mcap_ros2():
    rng = np.random.default_rng(4)
    enc_j, enc_w = BagWriterEncoders.get(ct.JOINT_STATE), BagWriterEncoders.get(ct.WRENCH_STAMPED)
    fast_j, fast_w = contact_bag.joint_state_encoder(enc_j), contact_bag.wrench_encoder(enc_w)
    for stamp in [0, 1, 10**9 - 1, 1_700_000_000_123_456_789, (2**31 - 1) * 10**9 + 999_999_999]:
        v = rng.standard_normal(3).tolist()
        assert fast_j(stamp, v) == enc_j(ct.joint_state_msg(stamp, v))
        w = rng.standard_normal(6).tolist()
        msg = ct.wrench_msg(stamp, w[2], w[0])
        msg['wrench'] = {'force': dict(zip('xyz', w[:3])), 'torque': dict(zip('xyz', w[3:]))}
        assert fast_w(stamp, w) == enc_w(msg)
    with pytest.raises(ValueError, match='builtin_interfaces/Time'):
        fast_j(2**31 * 10**9, [0.0, 0.0, 0.0])


def test_struct_layout_of_a_joint_state_message():
    """The CDR bytes mcap_ros2 writes for our JointState, field by field (little endian)."""
    b = BagWriterEncoders.get(ct.JOINT_STATE)(ct.joint_state_msg(3 * 10**9 + 7, [1.0, 2.0, 3.0]))
    assert b[:4] == b'\x00\x01\x00\x00'
    assert struct.unpack_from('<iII', b, 4) == (3, 7, 8) and b[16:24] == b'contact\x00'
    parsed = cdr.parse_joint_state(b)
    assert parsed['name'] == ['delta', 'v', 'z'] and parsed['position'] == [1.0, 2.0, 3.0]
    assert parsed['velocity'] == [] and parsed['effort'] == []
