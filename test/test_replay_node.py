"""Replay node over real DDS: real rosbag2 bags, the project's split bags and a burst bag round-trip
through the recorder unchanged; uninstalled types are skipped; raw re-stamping; bad parameters.

Recorded bags are read back with independent readers (rosbags, the mcap library). Every wait is bounded.
"""
import subprocess
from pathlib import Path

import numpy as np
import pytest
from node_helpers import (
    PY,
    assert_same_content,
    output_of,
    read_mcap_independent,
    read_rosbags,
    round_trip,
    start,
    stop,
    wait_exit,
)


def test_round_trip_real_talker_bag(ros_env, real_bags_dir, tmp_path):
    """talker.mcap (written by rosbag2's mcap go writer): std_msgs String, rcl_interfaces Log, ParameterEvent."""
    source = real_bags_dir / 'talker.mcap'
    src = read_mcap_independent(source)
    topics = sorted(src)
    assert '/topic' in topics and len(src['/topic'][1]) == 10
    # Recorded off the wire by rosbag2: already padded, so they must come back byte for byte.
    assert all(len(b) % 4 == 0 for _type, msgs in src.values() for b in msgs)
    recorded = read_rosbags(round_trip(source, topics, ros_env, tmp_path, rate=20.0))
    assert_same_content(src, recorded, topics)
    # The recorder stored the QoS the replay offered: /rosout was recorded transient_local (as in the source).
    qos = recorded['/rosout'][2]
    assert qos and 'TRANSIENT_LOCAL' in str(qos[0].durability), qos


def test_round_trip_real_cdr_test_bag(ros_env, real_bags_dir, tmp_path):
    """cdr_test_0.mcap (libmcap 0.8.0): test_msgs BasicTypes and Arrays (ros-jazzy-test-msgs is installed)."""
    pytest.importorskip('test_msgs.msg')
    source = real_bags_dir / 'cdr_test_0.mcap'
    src = read_mcap_independent(source)
    topics = sorted(src)
    assert topics == ['/array_topic', '/test_topic']
    assert all(len(b) % 4 == 0 for _type, msgs in src.values() for b in msgs)
    recorded = read_rosbags(round_trip(source, topics, ros_env, tmp_path, rate=5.0))
    assert_same_content(src, recorded, topics)
    # Decodes with the installed type as well (the bytes are a valid test_msgs/BasicTypes).
    from rclpy.serialization import deserialize_message
    from test_msgs.msg import BasicTypes
    msg = deserialize_message(recorded['/test_topic'][1][0], BasicTypes)
    assert isinstance(msg, BasicTypes)


def _project_contact_bag(path: Path, n: int = 120):
    """A split contact bag written by the project's BagWriter (2 files), with a latched descriptor."""
    from rclpy.serialization import serialize_message

    from contact_estimator.bags.metadata import latched_qos_profiles
    from contact_estimator.bags.writer import BagWriter
    from contact_estimator.physics.materials import load_materials, lookup
    from contact_estimator.ros.messages import descriptor_status, joint_state, wrench_stamped
    mat = lookup(load_materials(), 'material_3')
    rng = np.random.default_rng(3)
    t0 = 1_700_000_000_000_000_000
    with BagWriter(path, split_messages=150) as bag:
        bag.add_topic('/contact/material_3/descriptor', 'diagnostic_msgs/msg/DiagnosticStatus',
                      latched_qos_profiles())
        bag.add_topic('/contact/material_3/measured_state', 'sensor_msgs/msg/JointState')
        bag.add_topic('/contact/material_3/applied_force', 'geometry_msgs/msg/WrenchStamped')
        bag.write_raw('/contact/material_3/descriptor', serialize_message(descriptor_status(mat)), t0)
        for i in range(n):
            stamp = t0 + i * 10_000_000
            bag.write_raw('/contact/material_3/measured_state',
                          serialize_message(joint_state(stamp, rng.standard_normal(3))), stamp)
            bag.write_raw('/contact/material_3/applied_force',
                          serialize_message(wrench_stamped(stamp, float(rng.standard_normal()))), stamp)


def test_round_trip_project_split_bag(ros_env, tmp_path):
    source = tmp_path / 'project_bag'
    _project_contact_bag(source)
    assert len(list(source.glob('*.mcap'))) == 2, 'expected a split bag'
    src = read_rosbags(source)
    topics = sorted(src)
    recorded = read_rosbags(round_trip(source, topics, ros_env, tmp_path, rate=4.0))
    assert_same_content(src, recorded, topics)


def test_replay_skips_uninstalled_types_and_remaps(ros_env, tmp_path):
    """A topic whose type is not installed is skipped with a warning; remap renames a topic on the wire."""
    from rclpy.serialization import serialize_message
    from std_msgs.msg import String

    from contact_estimator.bags.schemas import MessageSchema
    from contact_estimator.bags.writer import BagWriter
    source = tmp_path / 'odd_bag'
    fake = MessageSchema('no_such_pkg/msg/Thing', 'int32 x\n', 'RIHS01_' + '0' * 64)
    with BagWriter(source) as bag:
        bag.add_topic('/thing', 'no_such_pkg/msg/Thing', schema=fake)
        bag.add_topic('/chatter', 'std_msgs/msg/String')
        for i in range(5):
            bag.write_raw('/thing', b'\x00\x01\x00\x00' + i.to_bytes(4, 'little'), 1000 + i * 1_000_000)
            bag.write_raw('/chatter', serialize_message(String(data=f'hello {i}')), 1000 + i * 1_000_000)
    out = tmp_path / 'odd_rec'
    rec = start('recorder_node', 'contact_recorder', {'output': str(out), 'topics': ['/renamed'],
                                                       'discovery_period': 0.2}, ros_env, tmp_path, 'odd_rec')
    try:
        rep = start('replay_node', 'contact_replay',
                    {'source': 'bag', 'bag_path': str(source), 'remap': ['/chatter:=/renamed'],
                     'wait_for_subscribers': ['/renamed=1'], 'wait_timeout': 30.0},
                    ros_env, tmp_path, 'odd_rep')
        assert wait_exit(rep, 60) == 0, output_of(rep)
        log = output_of(rep)
        assert 'skipping topic /thing' in log and 'no_such_pkg/msg/Thing is not installed' in log, log
        assert '0 past ack_timeout' in log, log     # the recorder acknowledged every message
    finally:
        assert stop(rec) == 0
    recorded = read_rosbags(out)
    assert list(recorded) == ['/renamed']
    assert recorded['/renamed'][1] == [serialize_message(String(data=f'hello {i}')) for i in range(5)]


def test_burst_split_bag_round_trip_loses_nothing(ros_env, tmp_path):
    """An 8-topic split bag of 6074 messages stamped within 1 us (as rosbag2's test bag on which
    replay lost messages in 6 of 10 runs): replay -> recorder keeps every message, byte for byte.
    (20 consecutive runs: contact_estimator/bench/replay_burst.py.)"""
    from contact_estimator.bench.replay_burst import TOPICS, round_trip as burst_round_trip, write_burst_bag
    source = tmp_path / 'burst_source'
    write_burst_bag(source)
    src = read_mcap_independent(source)
    assert len(list(source.glob('*.mcap'))) >= 6 and sum(len(v[1]) for v in src.values()) == 6074
    stamps = [t for _c, t, _r in _log_times(source)]
    assert max(stamps) - min(stamps) < 1000
    res = burst_round_trip(source, ros_env, tmp_path, 'burst')
    assert res['lost'] == 0, res
    recorded = read_rosbags(Path(res['bag']))
    assert_same_content(src, recorded, sorted(TOPICS))


def _log_times(path):
    from rosbags.rosbag2 import Reader
    with Reader(path) as reader:
        return [(c.topic, t, None) for c, t, _raw in reader.messages()]


def test_replay_publisher_qos_override(ros_env, tmp_path):
    """qos_overrides.<topic>.publisher.reliability:=best_effort (rclpy QoSOverridingOptions): the replay
    publishes that topic best effort, as a sensor driver would; the recorder matches and stores the
    offered QoS (the other topics stay reliable)."""
    topic = '/contact/material_3/measured_state'
    out = tmp_path / 'be_rec'
    rec = start('recorder_node', 'contact_recorder', {'output': str(out), 'topics': ['/contact/material_3/*'],
                                                       'discovery_period': 0.2}, ros_env, tmp_path, 'be_rec')
    try:
        rep = start('replay_node', 'contact_replay',
                    {'source': 'synthetic', 't_end': 0.3, 'rate': 2.0, 'linger': 0.5,
                     'wait_for_subscribers': ['*=1'], 'wait_timeout': 30.0,
                     'qos_overrides': {topic: {'publisher': {'reliability': 'best_effort'}}}},
                    ros_env, tmp_path, 'be_rep')
        assert wait_exit(rep, 60) == 0, output_of(rep)
    finally:
        assert stop(rec) == 0, output_of(rec)
    recorded = read_rosbags(out)
    assert 'BEST_EFFORT' in str(recorded[topic][2][0].reliability), recorded[topic][2]
    assert 'RELIABLE' in str(recorded['/contact/material_3/applied_force'][2][0].reliability)
    assert len(recorded[topic][1]) == 31 and len(recorded['/contact/material_3/applied_force'][1]) == 31


def test_replay_help_and_bad_parameters(ros_env, tmp_path):
    proc = subprocess.run([PY, '-m', 'contact_estimator.ros.replay_node', '--help'], env=ros_env,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert 'ROS node "contact_replay"' in proc.stdout and 'ack_timeout' in proc.stdout
    proc = subprocess.run([PY, '-m', 'contact_estimator.ros.replay_node', '--ros-args', '-p', 'rate:=-1.0'],
                          env=ros_env, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 1 and 'rate must be > 0' in proc.stderr and 'Traceback' not in proc.stderr
    proc = subprocess.run([PY, '-m', 'contact_estimator.ros.replay_node', '--ros-args', '-p',
                           'materials:=[no_such_material]'], env=ros_env, capture_output=True,
                          text=True, timeout=60)
    assert proc.returncode == 1 and "unknown material 'no_such_material'" in proc.stderr, proc.stderr
    proc = subprocess.run([PY, '-m', 'contact_estimator.ros.replay_node', '--ros-args', '-p', 'source:=bag',
                           '-p', f'bag_path:={tmp_path / "missing"}'], env=ros_env, capture_output=True,
                          text=True, timeout=60)
    assert proc.returncode == 1 and 'missing' in proc.stderr and 'Traceback' not in proc.stderr, proc.stderr
    proc = subprocess.run([PY, '-m', 'contact_estimator.ros.replay_node', '--ros-args', '-p', 'clock:=true',
                           '-p', 'stamp_mode:=now'], env=ros_env, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 1 and 'clock needs stamp_mode keep or shift' in proc.stderr, proc.stderr


def test_restamp_cdr_patches_only_the_header_stamp():
    """stamp_mode shift/now on raw bag data: the 8 stamp bytes after the CDR header, nothing else."""
    from rclpy.serialization import deserialize_message, serialize_message
    from sensor_msgs.msg import JointState

    from contact_estimator.bags.cdr import read_cdr_stamp, restamp_cdr
    from contact_estimator.ros.messages import joint_state
    data = serialize_message(joint_state(1_700_000_000_123_456_789, [1.0, -2.0, 3.5], 'contact'))
    assert read_cdr_stamp(data) == 1_700_000_000_123_456_789
    patched = restamp_cdr(data, 1_800_000_001_000_000_007)
    assert len(patched) == len(data) and patched[12:] == data[12:] and patched[:4] == data[:4]
    msg = deserialize_message(patched, JointState)
    assert (msg.header.stamp.sec, msg.header.stamp.nanosec) == (1_800_000_001, 7)
    assert list(msg.position) == [1.0, -2.0, 3.5] and msg.header.frame_id == 'contact'
    assert restamp_cdr(b'\x00\x07\x00\x00' + data[4:], 5) is None   # not plain CDR: left alone
