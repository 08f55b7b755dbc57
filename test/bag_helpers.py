"""Helpers of the bag tests (a plain module: pytest puts test/ on sys.path): independent readers
(rosbags, mcap + mcap_ros2), comparable message values, small bags written as a recorder does."""
import shutil
from pathlib import Path

import numpy as np

from contact_estimator.bags.schemas import schema_for
from contact_estimator.bags.writer import BagWriter, cdr_encoder
from contact_estimator.data import topics as ct
from contact_estimator.data.series import ContactData, MaterialSeries
from contact_estimator.physics.materials import load_materials, lookup

MATERIALS = load_materials()
TYPES = (ct.JOINT_STATE, ct.WRENCH_STAMPED, ct.DIAGNOSTIC_STATUS)
V9_FIELDS = ['version', 'storage_identifier', 'duration', 'starting_time', 'message_count',
             'topics_with_message_count', 'compression_format', 'compression_mode',
             'relative_file_paths', 'files', 'custom_data', 'ros_distro']
QOS_FIELDS = ['history', 'depth', 'reliability', 'durability', 'deadline', 'lifespan',
              'liveliness', 'liveliness_lease_duration', 'avoid_ros_namespace_conventions']


def jazzy_store():
    from rosbags.typesys import Stores, get_typestore
    return get_typestore(Stores.ROS2_JAZZY)


def rosbags_messages(path):
    """[(topic, type, log_time, decoded)] with rosbags AnyReader (reads metadata.yaml)."""
    from rosbags.highlevel import AnyReader
    out = []
    with AnyReader([Path(path)], default_typestore=jazzy_store()) as reader:
        conns = {c.topic: c for c in reader.connections}
        for conn, stamp, raw in reader.messages(connections=list(conns.values())):
            out.append((conn.topic, conn.msgtype, stamp, reader.deserialize(raw, conn.msgtype)))
        info = {c.topic: (c.msgtype, c.msgcount, c.digest) for c in reader.connections}
    return out, info


def mcap_ros2_messages(files):
    """[(topic, schema name, log_time, decoded)] with the mcap reader + mcap_ros2 decoder."""
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory
    out = []
    for f in files:
        with open(f, 'rb') as fh:
            reader = make_reader(fh, decoder_factories=[DecoderFactory()])
            for schema, channel, message, decoded in reader.iter_decoded_messages():
                out.append((channel.topic, schema.name, message.log_time, decoded))
    return out


def canonical(type_name, msg):
    """Comparable plain values of a decoded message (rosbags or mcap_ros2 objects)."""
    if type_name == ct.JOINT_STATE:
        st = msg.header.stamp
        return (st.sec, st.nanosec, msg.header.frame_id, tuple(msg.name),
                tuple(float(x) for x in msg.position), len(msg.velocity), len(msg.effort))
    if type_name == ct.WRENCH_STAMPED:
        st, w = msg.header.stamp, msg.wrench
        return (st.sec, st.nanosec, msg.header.frame_id,
                (w.force.x, w.force.y, w.force.z, w.torque.x, w.torque.y, w.torque.z))
    if type_name == ct.DIAGNOSTIC_STATUS:
        level = msg.level if isinstance(msg.level, int) else int.from_bytes(bytes(msg.level), 'little')
        return (level, msg.name, msg.message, msg.hardware_id,
                tuple((kv.key, kv.value) for kv in msg.values))
    raise AssertionError(type_name)


REAL_TABLE = {
    'talker.mcap': {'/topic': ('std_msgs/msg/String', 10), '/rosout': ('rcl_interfaces/msg/Log', 10),
                    '/parameter_events': ('rcl_interfaces/msg/ParameterEvent', 0)},
    'cdr_test_0.mcap': {'/test_topic': ('test_msgs/msg/BasicTypes', 3),
                        '/array_topic': ('test_msgs/msg/Arrays', 4)},
}


def talker_dir(real_bags_dir, tmp_path):
    d = tmp_path / 'talker'
    d.mkdir()
    shutil.copy(real_bags_dir / 'talker.mcap', d / 'talker.mcap')
    shutil.copy(real_bags_dir / 'talker_metadata.yaml', d / 'metadata.yaml')
    return d


def assert_same_contact_data(a: ContactData, b: ContactData, truth=True):
    assert [s.material for s in a.series] == [s.material for s in b.series]
    for x, y in zip(a.series, b.series):
        np.testing.assert_allclose(y.t, x.t - x.t[0], rtol=0, atol=1e-12)
        np.testing.assert_array_equal(y.measured, x.measured)
        np.testing.assert_array_equal(y.f_ext, x.f_ext)
        if truth:
            np.testing.assert_array_equal(y.true_state, x.true_state)


def chunk_layout(path):
    """[(chunk start offset, end offset incl. message indexes, n messages)] via the mcap package."""
    from mcap.reader import make_reader
    from mcap.records import Chunk, Message
    from mcap.stream_reader import breakup_chunk
    with open(path, 'rb') as fh:
        summary = make_reader(fh).get_summary()
        out = []
        for ci in summary.chunk_indexes:
            fh.seek(ci.chunk_start_offset + 9)
            chunk = Chunk.read(__import__('mcap.data_stream', fromlist=['ReadDataStream'])
                               .ReadDataStream(fh))
            n = sum(isinstance(r, Message) for r in breakup_chunk(chunk))
            out.append((ci.chunk_start_offset, ci.chunk_start_offset + ci.chunk_length +
                        ci.message_index_length, n))
    return out


def file_order_messages(path):
    from mcap.reader import make_reader
    with open(path, 'rb') as fh:
        return [(c.topic, m.log_time, m.data) for _, c, m in
                make_reader(fh).iter_messages(log_time_order=False)]


def make_series(name='material_3', n=40, t0=0.0, dt=0.01, seed=0):
    rng = np.random.default_rng(seed)
    mat = lookup(MATERIALS, name)
    return MaterialSeries(mat, t0 + dt * np.arange(n), rng.standard_normal((n, 3)),
                          rng.standard_normal(n), rng.standard_normal((n, 3)))


def raw_contact_bag(path, material, stamps_m, values, stamps_f, forces, descriptor=True,
                     serializer='mcap', arrival=False):
    """Bag with measured_state/applied_force/descriptor of one material, as a recorder writes it
    (write_raw of serialized messages with arbitrary stamps). Log times: stamp + a small delay,
    or with `arrival` the message's position in the stream (header stamps may then go back)."""
    names = {k: ct.topic_name(material.name, k) for k in ('descriptor', 'measured_state',
                                                            'applied_force')}
    with BagWriter(path) as w:
        for kind, topic in names.items():
            if kind == 'descriptor' and not descriptor:
                continue
            w.add_topic(topic, ct.KINDS[kind], ct.qos_for(kind))
        if serializer == 'rclpy':
            from rclpy.serialization import serialize_message

            from contact_estimator.ros.messages import (
                descriptor_status,
                joint_state,
                wrench_stamped,
            )
            enc_d = lambda m: serialize_message(descriptor_status(m))  # noqa: E731
            enc_j = lambda s, v: serialize_message(joint_state(s, v))  # noqa: E731
            enc_w = lambda s, f: serialize_message(wrench_stamped(s, f))  # noqa: E731
        else:
            enc_d = lambda m: w.encoder(names['descriptor'])(ct.descriptor_msg(m))  # noqa: E731
            enc_j = lambda s, v: w.encoder(names['measured_state'])(  # noqa: E731
                ct.joint_state_msg(s, v))
            enc_w = lambda s, f: w.encoder(names['applied_force'])(  # noqa: E731
                ct.wrench_msg(s, f))
        first = int(min(stamps_m[0], stamps_f[0]))
        if descriptor:
            w.write_raw(names['descriptor'], enc_d(material), first - 1000)
        for i, (s, v) in enumerate(zip(stamps_m, values)):
            log = first + 1000 * i if arrival else int(s) + 7
            w.write_raw(names['measured_state'], enc_j(int(s), v), log)
        for i, (s, f) in enumerate(zip(stamps_f, forces)):
            log = first + 1000 * i + 1 if arrival else int(s) + 9
            w.write_raw(names['applied_force'], enc_w(int(s), float(f)), log)


class BagWriterEncoders:
    """mcap_ros2 encoders of installed types (what BagWriter.write uses)."""

    @staticmethod
    def get(type_name):
        return cdr_encoder(schema_for(type_name))
