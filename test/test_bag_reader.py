"""BagReader: real rosbag2 bags, a bag rosbags wrote, split bags, recovery of cut files."""

import numpy as np
import pytest
import yaml

from contact_estimator.bags.reader import BagReader
from contact_estimator.bags.writer import BagWriter
from contact_estimator.data import contact_bag
from contact_estimator.data import topics as ct
from contact_estimator.data.series import ContactData
from contact_estimator.physics.materials import lookup

from bag_helpers import (
    MATERIALS,
    jazzy_store,
    rosbags_messages,
    REAL_TABLE,
    assert_same_contact_data,
    chunk_layout,
    file_order_messages,
)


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


def test_split_bag_reads_in_time_order(contact_data, tmp_path):
    small = ContactData(contact_data.series[:3], contact_data.source)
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


def test_truncated_mcap_recovered_up_to_last_complete_chunk(contact_data, tmp_path):
    small = ContactData(contact_data.series[:2], contact_data.source)
    full_dir = tmp_path / 'full'
    contact_bag.write_contact_bag(full_dir, small, chunk_size=8192)
    full = full_dir / 'full_0.mcap'
    layout = chunk_layout(full)
    assert len(layout) >= 6
    everything = file_order_messages(full)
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
