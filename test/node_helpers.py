"""Helpers of the node tests (a plain module: pytest puts test/ on sys.path).

Nodes run as subprocesses (`python -m contact_estimator.ros.<node>_node --ros-args --params-file ...`)
in the session's isolated domain; recorded bags are read back with independent readers (rosbags for
bag directories, the mcap library for bare .mcap files). Every wait is bounded.
"""
import signal
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from contact_estimator.ros.launch import (
    NodeTimeout,
    node_output,
    start_node,
    wait_for_output,
    wait_node,
)

REPO = Path(__file__).resolve().parent.parent
PY = sys.executable
start = start_node            # start(module, node, params, env, tmp_path, tag, extra=())
output_of = node_output


def wait_exit(proc, timeout: float, what: str = None) -> int:
    """Exit code of `proc` within `timeout` s; else kill it and fail with its output."""
    try:
        return wait_node(proc, timeout)
    except NodeTimeout as exc:
        pytest.fail(f'process did not {what or f"finish within {timeout} s"}: {exc}')


def stop(proc, sig=signal.SIGINT, timeout=20.0) -> int:
    if proc.poll() is None:
        proc.send_signal(sig)
    return wait_exit(proc, timeout, what=f'stop within {timeout} s of {sig!r}')


def wait_for_text(proc, text: str, timeout: float) -> None:
    if not wait_for_output(proc, text, timeout):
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
                     'wait_for_subscribers': ['*=1'], 'wait_timeout': 30.0, 'linger': 0.2},
                    env, tmp_path, f'{tag}_replay', quiet)
        rc = wait_exit(rep, 60)
        assert rc == 0, output_of(rep)
        assert 'wait_for_subscribers timed out' not in output_of(rep), output_of(rep)
        assert '0 past ack_timeout' in output_of(rep), output_of(rep)   # every message acknowledged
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


def wait_until(cond, timeout: float, what: str, poll: float = 0.05):
    """Poll `cond()` until it is true (returns its value) or fail after `timeout` s."""
    deadline = time.monotonic() + timeout
    while True:
        value = cond()
        if value:
            return value
        if time.monotonic() >= deadline:
            pytest.fail(f'timed out after {timeout} s waiting for {what() if callable(what) else what}')
        time.sleep(poll)


def stamps_of(msgs):
    return np.array([m.header.stamp.sec * 10**9 + m.header.stamp.nanosec for m in msgs], dtype=np.int64)


def diag_values(arr):
    status = arr.status[0]
    level = status.level
    level = level[0] if isinstance(level, (bytes, bytearray)) else int(level)
    return level, status.message, {kv.key: kv.value for kv in status.values}


def output_qos():
    """Reliable, keep last OUTPUT_DEPTH: what a probe subscribes the estimator's outputs with.

    A reliable KEEP_LAST reader silently drops its oldest untaken sample once `depth` are waiting
    (no message_lost event: that one counts samples the writer gave up, not the reader's own
    history). The probe's single-threaded executor takes them one callback at a time, so during a
    burst (the replay at rate 4: 400 estimates/s on each output) the backlog grows to hundreds of
    samples; with depth 100 the ~/wrench reader lost 30-130 of 801 in 4 of 10 runs here while the
    depth-1000 readers of the same estimator got all. The depth must hold a whole stream."""
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    return QoSProfile(depth=OUTPUT_DEPTH, reliability=ReliabilityPolicy.RELIABLE)


OUTPUT_DEPTH = 10000          # as the recorder's default qos_depth


class Probe:
    """In-process test node: publishes raw input, collects outputs, calls parameter services."""

    def __init__(self, context, prefix='/bad', input_qos=None, node='/contact_estimator', outputs=True):
        import rclpy
        from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
        from geometry_msgs.msg import WrenchStamped
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
        from sensor_msgs.msg import JointState
        self.node = rclpy.create_node('bad_input_probe', context=context)
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)
        self.target = node
        qos = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)
        self.pub = self.node.create_publisher(JointState, f'{prefix}/measured_state', input_qos or qos)
        self.pub_desc = self.node.create_publisher(
            DiagnosticStatus, f'{prefix}/descriptor',
            QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE,
                       durability=DurabilityPolicy.TRANSIENT_LOCAL))
        self.wrench, self.diags = [], []
        if outputs:
            self.node.create_subscription(WrenchStamped, f'{node}/wrench', self.wrench.append, output_qos())
        self.node.create_subscription(DiagnosticArray, '/diagnostics', self.diags.append, 100)

    def spin_until(self, cond, timeout, what):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if cond():
                return
            self.executor.spin_once(timeout_sec=0.05)
        pytest.fail(f'timed out after {timeout} s waiting for {what() if callable(what) else what}')

    def call(self, srv_type, name, request, timeout=20.0):
        client = self.node.create_client(srv_type, name)
        self.spin_until(lambda: client.service_is_ready(), timeout, f'service {name}')
        future = client.call_async(request)
        self.spin_until(future.done, timeout, f'response of {name}')
        self.node.destroy_client(client)
        return future.result()

    def set_params(self, **values):
        from rcl_interfaces.srv import SetParametersAtomically
        from rclpy.parameter import Parameter
        req = SetParametersAtomically.Request()
        req.parameters = [Parameter(k, value=v).to_parameter_msg() for k, v in values.items()]
        return self.call(SetParametersAtomically, f'{self.target}/set_parameters_atomically', req).result

    def set_param(self, name, value):
        """One ordinary SetParameters request with one parameter (what `ros2 param set` sends)."""
        from rcl_interfaces.srv import SetParameters
        from rclpy.parameter import Parameter
        req = SetParameters.Request(parameters=[Parameter(name, value=value).to_parameter_msg()])
        results = self.call(SetParameters, f'{self.target}/set_parameters', req).results
        assert len(results) == 1
        return results[0]

    def send(self, stamp_ns, values, frame='contact', names=('delta', 'v', 'z')):
        from contact_estimator.ros.messages import joint_state
        msg = joint_state(stamp_ns, values, frame)
        msg.name = list(names)
        self.pub.publish(msg)

    def stream(self, rate_hz, stamps_and_values, until=None, timeout=30.0, what='stream'):
        """Publish (stamp ns, values) pairs at `rate_hz` while spinning; stop early when `until()`
        holds. Returns how many were sent; fails after `timeout` s if `until` never held."""
        period, sent = 1.0 / rate_hz, 0
        deadline = time.monotonic() + timeout
        next_send = time.monotonic()
        for stamp, values in stamps_and_values:
            while time.monotonic() < next_send:
                self.executor.spin_once(timeout_sec=max(0.0, next_send - time.monotonic()))
            self.send(stamp, values)
            sent += 1
            next_send += period
            if until is not None and until():
                return sent
            if time.monotonic() > deadline:
                break
        if until is not None and not until():
            pytest.fail(f'{what}: condition not met after {sent} messages; last diagnostics {self.last_diag()}')
        return sent

    def diag_with(self, cond, timeout, what):
        """Spin until a diagnostics message of the estimator satisfies cond(level, message, values)."""
        self.spin_until(lambda: self.diags and cond(*self.last_diag()), timeout,
                        lambda: f'{what}; last {self.last_diag()}')
        return self.last_diag()

    def last_diag(self):
        return diag_values(self.diags[-1]) if self.diags else (None, '', {})

    def close(self):
        self.executor.shutdown()
        self.node.destroy_node()


