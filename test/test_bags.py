"""Bags: written by the project, read back by independent readers (rosbags, mcap + mcap_ros2),
and real rosbag2 bags read by the project's reader."""
import hashlib
import shutil
import struct
from pathlib import Path

import numpy as np
import pytest
import yaml

from contact_estimator.bags import cdr
from contact_estimator.bags.metadata import (
    BagMetadata,
    dump_qos_profiles,
    parse_qos_profiles,
    qos_profile,
)
from contact_estimator.bags.reader import BagReader
from contact_estimator.bags.schemas import DELIMITER, schema_for, split_schema_text
from contact_estimator.bags.writer import BagWriter
from contact_estimator.config import load_config, share_dir
from contact_estimator.data import contact_bag
from contact_estimator.data import topics as ct
from contact_estimator.data.series import ContactData, MaterialSeries
from contact_estimator.data.synthetic import synthetic_contact_data
from contact_estimator.physics.lugre import STATE_NAMES
from contact_estimator.physics.materials import load_materials, lookup

MATERIALS = load_materials()
TYPES = (ct.JOINT_STATE, ct.WRENCH_STAMPED, ct.DIAGNOSTIC_STATUS)
V9_FIELDS = ['version', 'storage_identifier', 'duration', 'starting_time', 'message_count',
             'topics_with_message_count', 'compression_format', 'compression_mode',
             'relative_file_paths', 'files', 'custom_data', 'ros_distro']
QOS_FIELDS = ['history', 'depth', 'reliability', 'durability', 'deadline', 'lifespan',
              'liveliness', 'liveliness_lease_duration', 'avoid_ros_namespace_conventions']


@pytest.fixture(scope='module')
def data():
    return synthetic_contact_data(MATERIALS, load_config('dataset'), noise_sigma=0.01,
                                  noise_mode='relative', seed=0)


@pytest.fixture(scope='module')
def bag(data, tmp_path_factory):
    path = tmp_path_factory.mktemp('bags') / 'contact'
    contact_bag.write_contact_bag(path, data)
    return path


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


# --- generated bag: independent readers ----------------------------------------------------------
def test_generated_bag_read_by_rosbags_and_mcap_ros2_identically(bag, data):
    ros, info = rosbags_messages(bag)
    files = sorted(bag.glob('*.mcap'))
    assert [f.name for f in files] == ['contact_0.mcap']
    mc = mcap_ros2_messages(files)
    n_expected = 10 * (1 + 501 * 4)
    assert len(ros) == len(mc) == n_expected
    key = lambda m: (m[0], m[2])  # noqa: E731 - (topic, log time) is unique per message
    ros_c = {key(m): canonical(m[1], m[3]) for m in ros}
    mc_c = {key(m): canonical(m[1], m[3]) for m in mc}
    assert len(ros_c) == n_expected and ros_c == mc_c
    # both equal what was written
    for s in data.series:
        name = s.material.name
        stamps = ct.DEFAULT_ONSET_NS + np.round(s.t * 1e9).astype(np.int64)
        for i in (0, 1, 250, 500):
            st = int(stamps[i])
            js = ros_c[(ct.topic_name(name, 'measured_state'), st)]
            assert js[:4] == (st // 10**9, st % 10**9, 'contact', ('delta', 'v', 'z'))
            assert js[4] == tuple(s.measured[i])
            assert ros_c[(ct.topic_name(name, 'true_state'), st)][4] == tuple(s.true_state[i])
            assert ros_c[(ct.topic_name(name, 'applied_force'), st)][3][2] == s.f_ext[i]
            tw = ros_c[(ct.topic_name(name, 'true_wrench'), st)][3]
            assert tw[2] == s.material.k * s.true_state[i, 0]
            assert tw[0] == s.material.sigma0 * s.true_state[i, 2]
        desc = ros_c[(ct.topic_name(name, 'descriptor'), int(stamps[0]))]
        values = dict(desc[4])
        assert desc[1] == name and values['split'] == s.material.split
        assert float(values['k']) == s.material.k and float(values['v_s']) == s.material.v_s
    for topic, (type_name, count, digest) in info.items():
        mat, kind = ct.parse_topic(topic)
        assert type_name == ct.KINDS[kind]
        assert count == (1 if kind == 'descriptor' else 501)
        assert digest == jazzy_store().hash_rihs01(type_name)


def test_metadata_yaml_has_the_rosbag2_v9_field_set(bag):
    doc = yaml.safe_load((bag / 'metadata.yaml').read_text())
    assert list(doc) == ['rosbag2_bagfile_information']
    info = doc['rosbag2_bagfile_information']
    assert list(info) == V9_FIELDS
    assert info['version'] == 9 and info['storage_identifier'] == 'mcap'
    assert info['ros_distro'] == 'jazzy'
    assert info['compression_format'] == '' and info['compression_mode'] == ''
    assert info['relative_file_paths'] == ['contact_0.mcap']
    start = ct.DEFAULT_ONSET_NS
    assert info['starting_time'] == {'nanoseconds_since_epoch': start}
    assert info['duration'] == {'nanoseconds': 5 * 10**9}
    assert info['message_count'] == 10 * (1 + 4 * 501)
    assert info['files'] == [{'path': 'contact_0.mcap',
                              'starting_time': {'nanoseconds_since_epoch': start},
                              'duration': {'nanoseconds': 5 * 10**9},
                              'message_count': info['message_count']}]
    assert sum(t['message_count'] for t in info['topics_with_message_count']) == \
        info['message_count']
    for entry in info['topics_with_message_count']:
        assert list(entry) == ['topic_metadata', 'message_count']
        meta = entry['topic_metadata']
        assert list(meta) == ['name', 'type', 'serialization_format', 'offered_qos_profiles',
                              'type_description_hash']
        assert meta['serialization_format'] == 'cdr'
        assert meta['type_description_hash'] == schema_for(meta['type']).type_hash
        (qos,) = meta['offered_qos_profiles']      # v9: a YAML list with policy names
        assert list(qos) == QOS_FIELDS
        kind = ct.parse_topic(meta['name'])[1]
        assert qos['history'] == 'keep_last' and qos['reliability'] == 'reliable'
        assert qos['durability'] == ('transient_local' if kind == 'descriptor' else 'volatile')
        assert qos['deadline'] == {'sec': 9223372036, 'nsec': 854775807}
    custom = info['custom_data']
    assert all(isinstance(k, str) and isinstance(v, str) for k, v in custom.items())
    assert yaml.safe_load(custom['contact_estimator/noise']) == \
        {'sigma': 0.01, 'mode': 'relative', 'seed': 0}
    # rosbags' rosbag2 reader accepts it and agrees on counts and QoS
    from rosbags.rosbag2 import Reader
    with Reader(bag) as reader:
        assert reader.message_count == info['message_count']
        assert reader.ros_distro == "jazzy" and reader.storage.metadata.custom == custom
        conn = next(c for c in reader.connections if c.topic.endswith('material_1/descriptor'))
        assert conn.ext.offered_qos_profiles[0].durability.name == 'TRANSIENT_LOCAL'
    # our model round-trips it
    meta = BagMetadata.read(bag)
    assert yaml.safe_load(meta.to_yaml()) == doc


def test_mcap_records_as_rosbag2_writes_them(bag):
    from mcap.reader import make_reader
    with open(bag / 'contact_0.mcap', 'rb') as fh:
        reader = make_reader(fh)
        header = reader.get_header()
        summary = reader.get_summary()
        metadata = list(reader.iter_metadata())
    assert header.profile == 'ros2' and 'contact_estimator' in header.library
    assert 'mcap-ros2-support' in header.library
    assert {s.name for s in summary.schemas.values()} == set(TYPES)
    for s in summary.schemas.values():
        assert s.encoding == 'ros2msg'
        assert s.data.decode() == schema_for(s.name).text
    for ch in summary.channels.values():
        assert ch.message_encoding == 'cdr'
        assert set(ch.metadata) == {'offered_qos_profiles', 'topic_type_hash'}
        type_name = summary.schemas[ch.schema_id].name
        assert ch.metadata['topic_type_hash'] == jazzy_store().hash_rihs01(type_name)
        profiles = yaml.safe_load(ch.metadata['offered_qos_profiles'])
        assert isinstance(profiles, list) and list(profiles[0]) == QOS_FIELDS
    assert summary.statistics.message_count == 10 * (1 + 4 * 501)
    assert len(summary.chunk_indexes) >= 1
    assert [m.name for m in metadata] == ['rosbag2']
    embedded = yaml.safe_load(metadata[0].metadata['serialized_metadata'])
    assert embedded['version'] == 9 and embedded['message_count'] == 10 * (1 + 4 * 501)


@pytest.mark.parametrize('type_name', TYPES)
def test_schema_text_and_hash_agree_with_rosbags(type_name):
    """Our schema (rosbag2's text: .msg files verbatim, sorted depth-first dependencies) parses
    to exactly the definition rosbags generates for Jazzy, and the hash is rosbags' RIHS01."""
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore
    schema = schema_for(type_name)
    sections = split_schema_text(schema.text)
    assert sections[0][0] is None
    parsed = {}
    for dep, text in sections:
        name = type_name if dep is None else dep.replace('/', '/msg/', 1) if '/msg/' not in dep \
            else dep
        parsed.update(get_types_from_msg(text, name))
    fresh = get_typestore(Stores.EMPTY)
    fresh.register(parsed)
    ref = get_typestore(Stores.ROS2_JAZZY)
    assert fresh.generate_msgdef(type_name, ros_version=2) == \
        ref.generate_msgdef(type_name, ros_version=2)
    assert schema.type_hash == fresh.hash_rihs01(type_name) == ref.hash_rihs01(type_name)
    assert schema.type_hash.startswith('RIHS01_') and len(schema.type_hash) == 7 + 64
    deps = [d for d, _ in sections[1:]]
    assert len(deps) == len(set(deps))
    assert all(('\n' + DELIMITER + f'MSG: {d}\n') in schema.text for d in deps)


def test_schema_text_equals_the_real_rosbag2_bag(real_bags_dir):
    """rosbag2 itself wrote cdr_test_0.mcap: our schema text for its types is byte-identical."""
    from mcap.reader import make_reader
    with open(real_bags_dir / 'cdr_test_0.mcap', 'rb') as fh:
        schemas = make_reader(fh).get_summary().schemas.values()
    assert {s.name for s in schemas} == {'test_msgs/msg/BasicTypes', 'test_msgs/msg/Arrays'}
    for s in schemas:
        assert schema_for(s.name).text == s.data.decode()


# --- real rosbag2 bags ---------------------------------------------------------------------------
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


@pytest.mark.parametrize('name', sorted(REAL_TABLE))
def test_reader_lists_real_bags(real_bags_dir, name):
    reader = BagReader(real_bags_dir / name)
    assert {t: (i.type, i.count) for t, i in reader.topics.items()} == REAL_TABLE[name]
    assert not reader.recovered
    assert all(i.serialization_format == 'cdr' for i in reader.topics.values())
    raws = list(reader.messages())
    assert len(raws) == sum(c for _, c in REAL_TABLE[name].values())
    assert all(a.log_time_ns <= b.log_time_ns for a, b in zip(raws, raws[1:]))
    # decoded from the bag's own schemas (types not installed decode too), equal to rosbags
    from rosbags.highlevel import AnyReader
    ours = [(raw.topic, raw.log_time_ns, msg) for raw, msg in reader.decoded()]
    with AnyReader([real_bags_dir / name], default_typestore=jazzy_store()) as ar:
        theirs = [(c.topic, t, ar.deserialize(d, c.msgtype)) for c, t, d in ar.messages()]
    assert len(ours) == len(theirs)
    for (t1, ts1, m1), (t2, ts2, m2) in zip(sorted(ours, key=lambda x: (x[1], x[0])),
                                            sorted(theirs, key=lambda x: (x[1], x[0]))):
        assert (t1, ts1) == (t2, ts2)
        if t1 == '/topic':
            assert m1.data == m2.data and m1.data.startswith('Hello, world!')
        elif t1 == '/rosout':
            assert (m1.name, m1.msg, m1.level) == (m2.name, m2.msg, m2.level)
        elif t1 == '/test_topic':
            assert (m1.int64_value, m1.float64_value, m1.bool_value) == \
                (m2.int64_value, m2.float64_value, m2.bool_value)
        elif t1 == '/array_topic':
            assert list(m1.string_values) == list(m2.string_values)
            assert list(m1.int32_values) == list(m2.int32_values)


def test_reader_parses_metadata_version_4(real_bags_dir, tmp_path):
    d = talker_dir(real_bags_dir, tmp_path)
    reader = BagReader(d)
    meta = reader.metadata
    assert meta.version == 4 and meta.storage_identifier == 'mcap' and meta.message_count == 20
    assert {t.name: t.message_count for t in meta.topics} == \
        {t: c for t, (_, c) in REAL_TABLE['talker.mcap'].items()}
    qos = meta.topic('/topic').offered_qos_profiles[0]     # integers translated to names
    assert (qos['history'], qos['reliability'], qos['durability'], qos['liveliness']) == \
        ('unknown', 'reliable', 'volatile', 'automatic')
    assert meta.topic('/rosout').offered_qos_profiles[0]['lifespan'] == {'sec': 10, 'nsec': 0}
    assert {t: (i.type, i.count) for t, i in reader.topics.items()} == REAL_TABLE['talker.mcap']


def test_contact_data_from_talker_bag_names_missing_topics(real_bags_dir, tmp_path):
    for path in (real_bags_dir / 'talker.mcap', talker_dir(real_bags_dir, tmp_path)):
        with pytest.raises(ValueError) as err:
            contact_bag.read_contact_bag(path)
        text = str(err.value)
        for kind in ct.REQUIRED_KINDS:
            assert f'/contact/<material>/{kind}' in text
        assert '/topic [std_msgs/msg/String]' in text and '/rosout' in text


def test_reader_reads_a_bag_written_by_rosbags(tmp_path):
    """A second, independent writer (rosbags, metadata v9, its own MCAP storage and schemas):
    our reader lists it, decodes it and builds contact data from it."""
    from rosbags.interfaces import (
        Qos,
        QosDurability,
        QosHistory,
        QosLiveliness,
        QosReliability,
        QosTime,
    )
    from rosbags.rosbag2 import StoragePlugin, Writer
    store = jazzy_store()
    mat = lookup(MATERIALS, 'material_9')
    path = tmp_path / 'by_rosbags'
    qos = Qos(QosHistory.KEEP_LAST, 10, QosReliability.RELIABLE, QosDurability.TRANSIENT_LOCAL,
              QosTime(0, 0), QosTime(0, 0), QosLiveliness.AUTOMATIC, QosTime(0, 0), False)
    Time, Header = store.types['builtin_interfaces/msg/Time'], store.types['std_msgs/msg/Header']
    JointState = store.types[ct.JOINT_STATE]
    Wrench, WrenchStamped = store.types['geometry_msgs/msg/Wrench'], store.types[ct.WRENCH_STAMPED]
    Vector3 = store.types['geometry_msgs/msg/Vector3']
    Status, KeyValue = store.types[ct.DIAGNOSTIC_STATUS], store.types['diagnostic_msgs/msg/KeyValue']
    rng = np.random.default_rng(5)
    values, forces = rng.standard_normal((20, 3)), rng.standard_normal(20)
    stamps = 2 * 10**18 + 10_000_000 * np.arange(20)
    with Writer(path, version=9, storage_plugin=StoragePlugin.MCAP) as w:
        cd = w.add_connection(ct.topic_name(mat.name, 'descriptor'), ct.DIAGNOSTIC_STATUS,
                              typestore=store, offered_qos_profiles=[qos])
        cm = w.add_connection(ct.topic_name(mat.name, 'measured_state'), ct.JOINT_STATE,
                              typestore=store)
        cf = w.add_connection(ct.topic_name(mat.name, 'applied_force'), ct.WRENCH_STAMPED,
                              typestore=store)
        kv = [KeyValue(key=d['key'], value=d['value']) for d in ct.descriptor_msg(mat)['values']]
        w.write(cd, int(stamps[0]), store.serialize_cdr(
            Status(level=0, name=mat.name, message='', hardware_id='', values=kv),
            ct.DIAGNOSTIC_STATUS))
        for st, v, f in zip(stamps.tolist(), values, forces):
            header = Header(stamp=Time(sec=st // 10**9, nanosec=st % 10**9), frame_id='contact')
            w.write(cm, st, store.serialize_cdr(JointState(
                header=header, name=['delta', 'v', 'z'], position=np.array(v),
                velocity=np.zeros(0), effort=np.zeros(0)), ct.JOINT_STATE))
            w.write(cf, st, store.serialize_cdr(WrenchStamped(
                header=header, wrench=Wrench(force=Vector3(x=0.0, y=0.0, z=float(f)),
                                             torque=Vector3(x=0.0, y=0.0, z=0.0))),
                ct.WRENCH_STAMPED))
    reader = BagReader(path)
    assert reader.metadata.version == 9 and reader.metadata.ros_distro == 'rosbags'
    assert {t: i.count for t, i in reader.topics.items()} == {
        cd.topic: 1, cm.topic: 20, cf.topic: 20}
    assert reader.topics[cd.topic].offered_qos_profiles[0]['durability'] == 'transient_local'
    assert reader.topics[cm.topic].type_hash == store.hash_rihs01(ct.JOINT_STATE)
    data = contact_bag.read_contact_bag(path)
    (series,) = data.series
    assert series.material == mat
    np.testing.assert_array_equal(series.measured, values)
    np.testing.assert_array_equal(series.f_ext, forces)
    np.testing.assert_allclose(series.t, 0.01 * np.arange(20), rtol=0, atol=1e-12)


# --- round trip, split, recovery ------------------------------------------------------------------
def assert_same_contact_data(a: ContactData, b: ContactData, truth=True):
    assert [s.material for s in a.series] == [s.material for s in b.series]
    for x, y in zip(a.series, b.series):
        np.testing.assert_allclose(y.t, x.t - x.t[0], rtol=0, atol=1e-12)
        np.testing.assert_array_equal(y.measured, x.measured)
        np.testing.assert_array_equal(y.f_ext, x.f_ext)
        if truth:
            np.testing.assert_array_equal(y.true_state, x.true_state)


def test_round_trip_contact_data(bag, data):
    back = contact_bag.read_contact_bag(bag)
    assert_same_contact_data(data, back)
    src = back.source
    assert src['kind'] == 'bag' and src['path'] == str(bag.resolve())
    assert src['sha256'] == hashlib.sha256((bag / 'contact_0.mcap').read_bytes()).hexdigest()
    assert src['files'][0]['name'] == 'contact_0.mcap'
    assert src['noise'] == {'sigma': 0.01, 'mode': 'relative', 'seed': 0}
    assert src['dataset']['solver'] == data.source['solver']
    assert src['dropped'] == {} and not src['recovered']
    # one material only, and a bare .mcap file
    one = contact_bag.read_contact_bag(bag / 'contact_0.mcap', materials=['material_6'])
    assert [s.material.name for s in one.series] == ['material_6']
    assert_same_contact_data(ContactData([data.get('material_6')]), one)
    with pytest.raises(ValueError, match='material_42'):
        contact_bag.read_contact_bag(bag, materials=['material_42'])


def test_split_bag_reads_in_time_order(data, tmp_path):
    small = ContactData(data.series[:3], data.source)
    path = tmp_path / 'split'
    contact_bag.write_contact_bag(path, small, split_messages=1000)
    files = sorted(path.glob('*.mcap'))
    n = 3 * (1 + 4 * 501)
    assert len(files) == -(-n // 1000)
    meta = yaml.safe_load((path / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    assert meta['relative_file_paths'] == [f'split_{i}.mcap' for i in range(len(files))]
    assert [f['message_count'] for f in meta['files']] == [1000] * (len(files) - 1) + \
        [n - 1000 * (len(files) - 1)]
    reader = BagReader(path)
    raws = list(reader.messages())
    assert len(raws) == n
    times = [r.log_time_ns for r in raws]
    assert times == sorted(times)
    ros, _ = rosbags_messages(path)
    assert sorted((m[0], m[2]) for m in ros) == sorted((r.topic, r.log_time_ns) for r in raws)
    assert_same_contact_data(small, contact_bag.read_contact_bag(path))
    # without metadata.yaml (writer killed before writing it): files in _N order
    (path / 'metadata.yaml').unlink()
    assert [r.log_time_ns for r in BagReader(path).messages()] == times


def test_split_files_out_of_time_order_are_merged(tmp_path):
    path = tmp_path / 'unordered'
    with BagWriter(path, split_messages=4) as w:
        w.add_topic('/a', 'std_msgs/msg/String')
        for t in [100, 110, 120, 130, 5, 15, 105, 200, 1, 2]:     # 3 files, overlapping in time
            w.write('/a', {'data': f'm{t}'}, log_time_ns=t)
    assert len(list(path.glob('*.mcap'))) == 3
    reader = BagReader(path)
    got = [(raw.log_time_ns, msg.data) for raw, msg in reader.decoded()]
    assert got == [(t, f'm{t}') for t in sorted([100, 110, 120, 130, 5, 15, 105, 200, 1, 2])]
    assert reader.topics['/a'].count == 10


def _chunk_layout(path):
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


def _file_order_messages(path):
    from mcap.reader import make_reader
    with open(path, 'rb') as fh:
        return [(c.topic, m.log_time, m.data) for _, c, m in
                make_reader(fh).iter_messages(log_time_order=False)]


def test_truncated_mcap_recovered_up_to_last_complete_chunk(data, tmp_path):
    small = ContactData(data.series[:2], data.source)
    full_dir = tmp_path / 'full'
    contact_bag.write_contact_bag(full_dir, small, chunk_size=8192)
    full = full_dir / 'full_0.mcap'
    layout = _chunk_layout(full)
    assert len(layout) >= 6
    everything = _file_order_messages(full)
    blob = full.read_bytes()
    cases = {'mid_chunk': layout[3][0] + (layout[3][1] - layout[3][0]) // 2,   # in chunk 3
             'chunk_boundary': layout[3][0],                                   # right before it
             'no_summary': layout[-1][1]}                                      # data, no summary
    for label, cut in cases.items():
        d = tmp_path / f'cut_{label}'
        d.mkdir()
        (d / 'cut_0.mcap').write_bytes(blob[:cut])
        reader = BagReader(d)
        assert reader.recovered and reader.notes, label
        n_keep = sum(n for start, end, n in layout if end <= cut)
        got = [(r.topic, r.log_time_ns, r.data) for r in reader.messages()]
        assert sorted(got, key=lambda x: x[1]) == sorted(everything[:n_keep], key=lambda x: x[1])
        assert sum(t.count for t in reader.topics.values()) == n_keep
        if label == 'no_summary':
            assert n_keep == len(everything)
        # the contact reader works on the recovered part (unpaired tail samples dropped, counted)
        back = contact_bag.read_contact_bag(d, on_invalid='raise')
        assert back.source['recovered']
        for s in back.series:
            full_s = small.get(s.material.name)
            k = len(s.t)
            assert 0 < k <= len(full_s.t)
            np.testing.assert_array_equal(s.measured, full_s.measured[:k])
    # the same file with only the header left: nothing to recover, a clear empty bag
    (tmp_path / 'only_header.mcap').write_bytes(blob[:layout[0][0]])
    assert BagReader(tmp_path / 'only_header.mcap').message_count == 0


def test_flushed_unclosed_writer_is_recoverable(tmp_path):
    path = tmp_path / 'live'
    w = BagWriter(path, chunk_size=1 << 20)
    w.add_topic('/a', 'std_msgs/msg/String')
    for i in range(50):
        w.write('/a', {'data': str(i)}, log_time_ns=1000 + i)
    w.flush()
    w.write('/a', {'data': 'not flushed'}, log_time_ns=2000)
    snapshot = tmp_path / 'snapshot'
    snapshot.mkdir()
    shutil.copy(path / 'live_0.mcap', snapshot / 'live_0.mcap')   # as a killed writer leaves it
    w.close()
    reader = BagReader(snapshot)
    assert reader.recovered
    assert [msg.data for _, msg in reader.decoded()] == [str(i) for i in range(50)]
    assert BagReader(path).topics['/a'].count == 51


# --- contact reading rules -----------------------------------------------------------------------
def _series(name='material_3', n=40, t0=0.0, dt=0.01, seed=0):
    rng = np.random.default_rng(seed)
    mat = lookup(MATERIALS, name)
    return MaterialSeries(mat, t0 + dt * np.arange(n), rng.standard_normal((n, 3)),
                          rng.standard_normal(n), rng.standard_normal((n, 3)))


def _raw_contact_bag(path, material, stamps_m, values, stamps_f, forces, descriptor=True,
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


@pytest.mark.parametrize('serializer', ['mcap', 'rclpy'])
def test_recorder_style_bag_arbitrary_stamps(tmp_path, serializer):
    s = _series()
    rng = np.random.default_rng(1)
    stamps = 1234_567_890_123 + np.cumsum(rng.integers(9_000_000, 11_000_000, len(s.t)))
    f_stamps = np.delete(stamps, 0)            # the first applied_force sample was missed
    f_vals = np.delete(s.f_ext, 0)
    path = tmp_path / f'rec_{serializer}'
    _raw_contact_bag(path, s.material, stamps, s.measured, f_stamps, f_vals, serializer=serializer)
    back = contact_bag.read_contact_bag(path)
    (got,) = back.series
    assert got.material == s.material and got.true_state is None
    np.testing.assert_array_equal(got.measured, s.measured[1:])
    np.testing.assert_array_equal(got.f_ext, f_vals)
    np.testing.assert_allclose(got.t, (stamps[1:] - stamps[1]) / 1e9, rtol=0, atol=1e-15)
    assert back.source['dropped'] == {
        'material_3': {'no applied_force sample at the same stamp': 1}}
    assert back.source['onset_ns'] == {'material_3': int(stamps[1])}


def test_bad_samples_raise_or_are_dropped(tmp_path):
    s = _series(n=30)
    stamps = 10**15 + 10_000_000 * np.arange(30)
    values = s.measured.copy()
    values[5, 2] = np.nan
    values[9, 0] = np.inf
    m_stamps = stamps.copy()
    m_stamps[20] = m_stamps[19]                 # duplicate stamp
    m_stamps[25] = m_stamps[10]                 # goes backwards (and duplicates an old stamp)
    m_stamps[27] = m_stamps[26] - 1             # goes backwards to a new stamp
    path = tmp_path / 'bad'
    _raw_contact_bag(path, s.material, m_stamps, values, stamps, s.f_ext, arrival=True)
    with pytest.raises(ValueError, match=r'measured_state: 2 sample\(s\) with NaN/Inf'):
        contact_bag.read_contact_bag(path)
    back = contact_bag.read_contact_bag(path, on_invalid='drop')
    dropped = back.source['dropped']['material_3']
    assert dropped['NaN/Inf values'] == 2
    assert dropped['duplicate stamps'] == 2
    assert dropped['stamps going backwards'] == 1
    keep = [i for i in range(30) if i not in (5, 9, 20, 25, 27)]
    np.testing.assert_array_equal(back.series[0].measured, values[keep])
    # the applied_force samples of the dropped stamps 20, 25, 27 have no partner -> dropped too
    assert dropped['no measured_state sample at the same stamp'] == 5
    with pytest.raises(ValueError, match='on_invalid'):
        contact_bag.read_contact_bag(path, on_invalid='ignore')


def test_missing_descriptor_or_wrong_type_is_named(tmp_path):
    s = _series()
    stamps = 10**15 + 10_000_000 * np.arange(len(s.t))
    path = tmp_path / 'nodesc'
    _raw_contact_bag(path, s.material, stamps, s.measured, stamps, s.f_ext, descriptor=False)
    with pytest.raises(ValueError, match=r"material 'material_3' lacks its descriptor: missing "
                                         r'/contact/material_3/descriptor'):
        contact_bag.read_contact_bag(path)
    path = tmp_path / 'emptydesc'
    with BagWriter(path) as w:
        w.add_topic('/contact/material_3/descriptor', ct.DIAGNOSTIC_STATUS)
        w.add_topic('/contact/material_3/measured_state', ct.JOINT_STATE)
        w.add_topic('/contact/material_3/applied_force', ct.JOINT_STATE)   # wrong type
        w.write('/contact/material_3/descriptor', ct.descriptor_msg(s.material), 1)
    with pytest.raises(ValueError, match='applied_force has type sensor_msgs/msg/JointState, '
                                         'expected geometry_msgs/msg/WrenchStamped'):
        contact_bag.read_contact_bag(path)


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


class BagWriterEncoders:
    """mcap_ros2 encoders of installed types (what BagWriter.write uses)."""

    @staticmethod
    def get(type_name):
        from mcap_ros2._dynamic import serialize_dynamic
        schema = schema_for(type_name)
        return serialize_dynamic(type_name, schema.text)[type_name]


# --- records, writer errors -------------------------------------------------------------------------
def test_qos_records_round_trip():
    prof = qos_profile(depth=5, reliability='best_effort', durability='transient_local',
                       deadline={'sec': 1, 'nsec': 2})
    text = dump_qos_profiles([prof])
    assert text.startswith('- history: keep_last\n  depth: 5\n  reliability: best_effort\n')
    assert parse_qos_profiles(text) == [prof]
    # metadata v4..v8 integers
    assert parse_qos_profiles('- history: 1\n  depth: 3\n  reliability: 2\n  durability: 1\n'
                              '  deadline: {sec: 0, nsec: 0}\n  lifespan: {sec: 0, nsec: 0}\n'
                              '  liveliness: 1\n  liveliness_lease_duration: {sec: 0, nsec: 0}\n'
                              '  avoid_ros_namespace_conventions: false')[0]['reliability'] == \
        'best_effort'
    with pytest.raises(ValueError, match='lacks'):
        parse_qos_profiles([{'history': 'keep_last'}])
    with pytest.raises(ValueError, match='unknown policy'):
        parse_qos_profiles([dict(prof, durability='forever')])


def test_writer_refuses_bad_use(tmp_path):
    path = tmp_path / 'w'
    with BagWriter(path) as w:
        w.add_topic('/a', 'std_msgs/msg/String')
        with pytest.raises(KeyError, match="'/b' was not added"):
            w.write_raw('/b', b'', 1)
        with pytest.raises(ValueError, match='absolute'):
            w.add_topic('relative', 'std_msgs/msg/String')
        with pytest.raises(Exception, match='std_msgs/msg/Nope'):
            w.add_topic('/n', 'std_msgs/msg/Nope')
        w.add_topic('/i', 'std_msgs/msg/Int32')
        with pytest.raises(Exception, match='/i: cannot encode message as std_msgs/msg/Int32'):
            w.write('/i', {'data': 'abc'}, 1)
    with pytest.raises(FileExistsError):
        BagWriter(path)
    BagWriter(path, overwrite=True).close()
    assert BagReader(path).message_count == 0
    with pytest.raises(FileNotFoundError):
        BagReader(tmp_path / 'nothing')
    (tmp_path / 'junk.mcap').write_bytes(b'not an mcap file at all')
    with pytest.raises(ValueError, match='not an MCAP file'):
        BagReader(tmp_path / 'junk.mcap')


# --- generate CLI and the committed sample bag -----------------------------------------------------
def test_generate_cli(tmp_path, capsys):
    from contact_estimator.data import generate
    out = tmp_path / 'gen'
    args = ['--out', str(out), '--materials', 'material_1,3', '--noise', '0.02',
            '--noise-mode', 'absolute', '--seed', '5']
    assert generate.main(args) == 0
    printed = capsys.readouterr().out
    assert str(out) in printed and 'material_3[zero_shot]' in printed and 'sigma=0.02' in printed
    data = contact_bag.read_contact_bag(out)
    assert [s.material.name for s in data.series] == ['material_1', 'material_3']
    assert data.source['noise'] == {'sigma': 0.02, 'mode': 'absolute', 'seed': 5}
    resid = np.concatenate([s.measured - s.true_state for s in data.series])
    assert abs(np.std(resid) - 0.02) < 0.002
    first = (out / 'gen_0.mcap').read_bytes()
    assert generate.main(args) == 2                          # exists
    assert 'already holds a bag' in capsys.readouterr().err
    assert generate.main(args + ['--force']) == 0
    assert (out / 'gen_0.mcap').read_bytes() == first         # deterministic
    assert generate.main(['--out', str(tmp_path / 'x'), '--materials', 'unobtainium']) == 2
    assert generate.main(['--out', str(tmp_path / 'y'), '--materials', 'train', '--no-truth',
                          '--noise', '0']) == 0
    train = contact_bag.read_contact_bag(tmp_path / 'y')
    assert len(train.series) == 7 and all(s.true_state is None for s in train.series)
    with pytest.raises(SystemExit):
        generate.main(['--help'])


def test_committed_sample_bag(data):
    path = share_dir() / 'msg_bags' / 'contact_default'
    files = sorted(path.glob('*.mcap'))
    assert (path / 'metadata.yaml').is_file() and len(files) == 1
    size = sum(f.stat().st_size for f in files) + (path / 'metadata.yaml').stat().st_size
    assert size < 5 * 2**20, f'sample bag is {size / 2**20:.2f} MiB'
    sample = contact_bag.read_contact_bag(path)
    assert sample.source['noise'] == {'sigma': 0.01, 'mode': 'relative', 'seed': 0}
    assert [s.material.name for s in sample.series] == [m.name for m in MATERIALS]
    for a, b in zip(data.series, sample.series):
        np.testing.assert_allclose(b.measured, a.measured, rtol=1e-9, atol=1e-15)
        np.testing.assert_allclose(b.true_state, a.true_state, rtol=1e-9, atol=1e-15)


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


def test_topic_table_matches_the_written_topics(bag):
    table = ct.topic_table_markdown()
    reader = BagReader(bag)
    kinds = {ct.parse_topic(t)[1]: i.type for t, i in reader.topics.items()}
    assert kinds == ct.KINDS
    for kind, type_name in ct.KINDS.items():
        assert f'`/contact/<material>/{kind}` | `{type_name}`' in table
    assert ct.parse_topic('/contact/material_1/measured_state') == ('material_1', 'measured_state')
    assert ct.parse_topic('/contact/material_1/other') is None
    assert ct.parse_topic('/elsewhere/material_1/measured_state') is None
