"""replay(bag) -> recorder round trips over real DDS, and a recorder stopped (SIGTERM) or killed mid-stream.

Nodes run as subprocesses (`python -m contact_estimator.<node>_node --ros-args --params-file ...`) in the
session's isolated domain. Recorded bags are read back with independent readers: rosbags (bag
directories with metadata.yaml) and the mcap library (bare .mcap files), never with the project's reader
alone. Every wait is bounded.
"""
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

REPO = Path(__file__).resolve().parent.parent
PY = sys.executable


def write_params(path: Path, node: str, params: dict) -> Path:
    path.write_text(yaml.safe_dump({node: {'ros__parameters': params}}))
    return path


def start(module: str, node: str, params: dict, env, tmp_path: Path, tag: str, extra=()):
    pfile = write_params(tmp_path / f'{tag}.yaml', node, params)
    log = open(tmp_path / f'{tag}.log', 'w+')
    proc = subprocess.Popen([PY, '-m', f'contact_estimator.ros.{module}', '--ros-args', '--params-file',
                             str(pfile), *extra], env=env, cwd=tmp_path, stdout=log,
                            stderr=subprocess.STDOUT)
    proc.log_path = tmp_path / f'{tag}.log'
    proc.log_file = log
    return proc


def output_of(proc) -> str:
    proc.log_file.flush()
    return proc.log_path.read_text()


def stop(proc, sig=signal.SIGINT, timeout=20.0) -> int:
    if proc.poll() is None:
        proc.send_signal(sig)
    return wait_exit(proc, timeout, what=f'stop within {timeout} s of {sig!r}')


def wait_exit(proc, timeout: float, what: str = None) -> int:
    """Exit code of `proc` within `timeout` s; else kill it and fail with its output."""
    try:
        return proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait(timeout=10)
        pytest.fail(f'process did not {what or f"finish within {timeout} s"}:\n'
                    f'{output_of(proc)[-3000:]}')


def wait_for_text(proc, text: str, timeout: float) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if text in output_of(proc):
            return
        if proc.poll() is not None:
            break
        time.sleep(0.1)
    pytest.fail(f'{text!r} not seen within {timeout} s (rc={proc.poll()}):\n{output_of(proc)[-3000:]}')


# ---------------------------------------------------------------- independent readers
def read_mcap_independent(path: Path):
    """{topic: (type, [payload bytes...])} of an MCAP file or bag directory via the mcap library."""
    from mcap.reader import make_reader
    files = [path] if path.suffix == '.mcap' else sorted(path.glob('*.mcap'))
    out = {}
    for f in files:
        with open(f, 'rb') as stream:
            reader = make_reader(stream)
            summary = reader.get_summary()
            for ch in summary.channels.values():
                out.setdefault(ch.topic, (summary.schemas[ch.schema_id].name, []))
            for schema, channel, message in reader.iter_messages(log_time_order=True):
                out[channel.topic][1].append(bytes(message.data))
    return out


def read_rosbags(path: Path):
    """{topic: (type, [payload...], [offered qos...])} with rosbags (validates metadata.yaml too)."""
    from rosbags.rosbag2 import Reader
    out = {}
    with Reader(path) as reader:
        for c in reader.connections:
            out.setdefault(c.topic, (c.msgtype, [], getattr(c.ext, 'offered_qos_profiles', None)))
        for conn, _t, raw in reader.messages():
            out[conn.topic][1].append(bytes(raw))
    return out


# ---------------------------------------------------------------- round trip
def round_trip(source: Path, topics, env, tmp_path: Path, rate: float = 10.0, tag: str = 'rt'):
    """Replay `source` (bag) while recording `topics`; returns the recorded bag directory."""
    out = tmp_path / f'{tag}_bag'
    # --disable-rosout-logs: the nodes' own log lines must not mix with a replayed /rosout.
    quiet = ('--disable-rosout-logs',)
    rec = start('recorder_node', 'contact_recorder',
                {'output': str(out), 'topics': list(topics), 'discovery_period': 0.2,
                 'flush_period': 0.5}, env, tmp_path, f'{tag}_recorder', quiet)
    try:
        rep = start('replay_node', 'contact_replay',
                    {'source': 'bag', 'bag_path': str(source), 'rate': rate,
                     'wait_for_subscribers': ['*=1'], 'wait_timeout': 30.0, 'linger': 1.0},
                    env, tmp_path, f'{tag}_replay', quiet)
        rc = wait_exit(rep, 60)
        assert rc == 0, output_of(rep)
        assert 'wait_for_subscribers timed out' not in output_of(rep), output_of(rep)
        time.sleep(0.5)
    finally:
        rc = stop(rec, signal.SIGINT)
    assert rc == 0, output_of(rec)
    assert 'Traceback' not in output_of(rec), output_of(rec)
    return out


def wire_form(payload: bytes) -> bytes:
    """What a subscriber receives for `payload`: DDS sends serialized data padded with zero bytes to a
    multiple of 4 (rosbag2 records that form; rclpy's serialize_message does not pad). Payloads that
    came off the wire (the real bags) are already a multiple of 4 and must come back unchanged."""
    return payload + b'\x00' * (-len(payload) % 4)


def assert_same_content(source: dict, recorded: dict, topics):
    for topic in topics:
        assert topic in recorded, f'{topic} not recorded; recorded {sorted(recorded)}'
        src_type, src_msgs = source[topic][0], source[topic][1]
        rec_type, rec_msgs = recorded[topic][0], recorded[topic][1]
        assert rec_type == src_type, f'{topic}: recorded type {rec_type} != source {src_type}'
        assert len(rec_msgs) == len(src_msgs), f'{topic}: {len(rec_msgs)} recorded != {len(src_msgs)} in source'
        for i, (a, b) in enumerate(zip(src_msgs, rec_msgs)):
            assert b == wire_form(a), (f'{topic} message {i}: payload bytes differ '
                                       f'({len(a)} bytes {a[-16:]!r} vs {len(b)} bytes {b[-16:]!r})')
    assert sorted(recorded) == sorted(topics)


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
        time.sleep(0.3)
    finally:
        assert stop(rec) == 0
    recorded = read_rosbags(out)
    assert list(recorded) == ['/renamed']
    assert recorded['/renamed'][1] == [serialize_message(String(data=f'hello {i}')) for i in range(5)]


def test_recorder_sigterm_and_sigkill_mid_stream(ros_env, tmp_path):
    """SIGTERM mid-stream: a complete bag with every message received, none lost in between.
    SIGKILL mid-stream: BagReader recovers the file up to the last flushed chunk."""
    from rclpy.serialization import deserialize_message
    from sensor_msgs.msg import JointState

    from contact_estimator.bags.reader import BagReader
    topic = '/contact/material_3/measured_state'
    term_out, kill_out = tmp_path / 'term_bag', tmp_path / 'kill_bag'
    rec_term = start('recorder_node', 'contact_recorder',
                     {'output': str(term_out), 'topics': ['/contact/*'], 'discovery_period': 0.2,
                      'flush_period': 0.3}, ros_env, tmp_path, 'rec_term')
    rec_kill = start('recorder_node', 'contact_recorder',
                     {'output': str(kill_out), 'topics': [topic], 'discovery_period': 0.2,
                      'flush_period': 0.3, 'compression': 'none'}, ros_env, tmp_path, 'rec_kill')
    rep = start('replay_node', 'contact_replay',
                {'source': 'synthetic', 'rate': 5.0, 'loop': True, 'stamp_mode': 'shift',
                 'wait_for_subscribers': ['*=1', f'{topic}=2'], 'wait_timeout': 30.0},
                ros_env, tmp_path, 'rep_loop')
    try:
        wait_for_text(rec_term, f'recording {topic}', 30)
        wait_for_text(rec_kill, f'recording {topic}', 30)
        time.sleep(2.5)   # ~1200 messages per recorder, several flushed chunks
        rec_kill.kill()
        rec_kill.wait(timeout=10)
        rc = stop(rec_term, signal.SIGTERM)
        assert rc == 0, output_of(rec_term)
    finally:
        stop(rep, signal.SIGTERM)
        for p in (rec_term, rec_kill):
            if p.poll() is None:
                p.kill()
                p.wait(timeout=10)
    log = output_of(rec_term)
    assert 'closed' in log and 'Traceback' not in log, log
    # Complete bag: metadata.yaml + summary; rosbags reads it; counts agree with the recorder's log.
    assert (term_out / 'metadata.yaml').is_file()
    recorded = read_rosbags(term_out)
    n_total = sum(len(v[1]) for v in recorded.values())
    assert f'closed: {n_total} messages' in log, (n_total, log[-500:])
    meta = yaml.safe_load((term_out / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    assert meta['message_count'] == n_total
    msgs = [deserialize_message(b, JointState) for b in recorded[topic][1]]
    assert len(msgs) > 100
    stamps = np.array([m.header.stamp.sec * 10**9 + m.header.stamp.nanosec for m in msgs])
    steps = np.diff(stamps)
    # shift + loop keeps a 10 ms sample spacing across passes: any lost message shows as a gap.
    assert np.all(np.abs(steps - 10_000_000) <= 1), f'gaps/duplicates in the recorded stream: {set(steps.tolist())}'
    assert len(recorded['/contact/material_3/descriptor'][1]) == 1
    # Killed recorder: no summary, no metadata.yaml; the project's reader recovers the flushed chunks.
    assert not (kill_out / 'metadata.yaml').exists()
    reader = BagReader(kill_out)
    assert reader.recovered
    raws = list(reader.messages())
    assert len(raws) > 50, len(raws)
    kstamps = [deserialize_message(r.data, JointState).header.stamp for r in raws]
    kns = np.array([s.sec * 10**9 + s.nanosec for s in kstamps])
    assert np.all(np.diff(kns) == 10_000_000)


def test_node_help_and_bad_parameters(ros_env, tmp_path):
    for module, name in (('replay_node', 'contact_replay'), ('estimator_node', 'contact_estimator'),
                         ('recorder_node', 'contact_recorder')):
        proc = subprocess.run([PY, '-m', f'contact_estimator.ros.{module}', '--help'], env=ros_env,
                              capture_output=True, text=True, timeout=60)
        assert proc.returncode == 0, proc.stderr
        assert f'ROS node "{name}"' in proc.stdout and 'qos_depth' in proc.stdout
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
