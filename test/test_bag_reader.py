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


def _string_bag(path, n=200, chunk_size=512, compression='zstd'):
    """A bag of n std_msgs/String messages on /a in small chunks; returns the .mcap path."""
    with BagWriter(path, chunk_size=chunk_size, compression=compression) as w:
        w.add_topic('/a', 'std_msgs/msg/String')
        for i in range(n):
            w.write('/a', {'data': f'message {i}'}, log_time_ns=1000 + i)
    return path / f'{path.name}_0.mcap'


@pytest.mark.parametrize('compression', ['zstd', 'none'])
def test_corrupt_chunk_of_an_intact_file_is_skipped_with_a_note(tmp_path, compression):
    """One byte flipped inside chunk 2 of an intact file: that chunk's messages are dropped, every
    other message is read, and the bag says so (the reader used to stop there silently)."""
    from mcap.reader import make_reader
    path = tmp_path / 'corrupt'
    f = _string_bag(path, compression=compression)
    layout = chunk_layout(f)
    everything = file_order_messages(f)
    assert len(layout) >= 5
    blob = bytearray(f.read_bytes())
    start, end, n_bad = layout[2]
    blob[start + (end - start) // 2] ^= 0xFF        # inside the chunk's (compressed) records
    f.write_bytes(bytes(blob))
    with open(f, 'rb') as fh, pytest.raises(Exception):   # the library refuses the whole file
        list(make_reader(fh, validate_crcs=True).iter_messages())
    reader = BagReader(path)
    assert not reader.recovered                     # found only when the chunk is read
    got = [(r.topic, r.log_time_ns, r.data) for r in reader.messages()]
    n_before = sum(n for _, _, n in layout[:2])
    assert got == everything[:n_before] + everything[n_before + n_bad:]
    assert len(got) == 200 - n_bad and n_bad > 0
    assert reader.recovered
    assert any(f'chunk at byte {start} is unreadable' in note for note in reader.notes), reader.notes
    decoded = [m.data for _, m in reader.decoded()]
    assert decoded == [f'message {i}' for i in range(200) if not n_before <= i < n_before + n_bad]


def test_decoded_skips_undecodable_messages_with_a_note(tmp_path):
    """decoded() goes on past messages it cannot decode: a service event schema rosbag2 stores with
    encoding 'unknown' (services of primitive fields), a schema naming a type it does not define,
    and one malformed CDR payload; each is counted per topic and noted."""
    from contact_estimator.bags.schemas import MessageSchema
    unknown = MessageSchema('std_srvs/srv/SetBool_Event', '=' * 80 + '\nSRV: std_srvs/srv/SetBool\n'
                            'bool data\n---\nbool success\nstring message\n',
                            'RIHS01_' + '1' * 64, encoding='unknown')
    broken = MessageSchema('foo_msgs/msg/Broken', 'foo_msgs/Missing inner\n', 'RIHS01_' + '2' * 64)
    path = tmp_path / 'mixed'
    with BagWriter(path) as w:
        w.add_topic('/ok', 'std_msgs/msg/String')
        w.add_topic('/set_bool/_service_event', unknown.name, schema=unknown)
        w.add_topic('/broken', broken.name, schema=broken)
        for i in range(30):
            w.write('/ok', {'data': f'ok {i}'}, log_time_ns=100 * i)
            w.write_raw('/set_bool/_service_event', b'\x00\x01\x00\x00' + bytes(8), 100 * i + 1)
            if i % 3 == 0:
                w.write_raw('/broken', b'\x00\x01\x00\x00', 100 * i + 2)
        w.write_raw('/ok', b'\x00\x01\x00\x00\x05', 5000)     # a string whose length is cut off
        w.write('/ok', {'data': 'last'}, log_time_ns=6000)
    reader = BagReader(path)
    got = [(raw.topic, raw.log_time_ns, msg.data) for raw, msg in reader.decoded()]
    assert got == [('/ok', 100 * i, f'ok {i}') for i in range(30)] + [('/ok', 6000, 'last')]
    assert reader.undecodable == {'/set_bool/_service_event': 30, '/broken': 10, '/ok': 1}
    notes = '\n'.join(reader.notes)
    assert "/set_bool/_service_event: 30 message(s) undecodable, skipped" in notes
    assert "schema encoding 'unknown'" in notes
    assert '/broken: 10 message(s) undecodable' in notes and '/ok: 1 message(s) undecodable' in notes
    # independently (mcap's reader, rosbags' CDR decoder; rosbags' bag reader itself refuses a
    # schema of encoding 'unknown'): the same /ok messages decode to the same strings
    from mcap.reader import make_reader
    theirs = []
    with open(path / 'mixed_0.mcap', 'rb') as fh:
        for _, ch, m in make_reader(fh).iter_messages(topics=['/ok']):
            try:
                theirs.append(('/ok', m.log_time, jazzy_store().deserialize_cdr(
                    m.data, 'std_msgs/msg/String').data))
            except Exception:  # noqa: BLE001 - rosbags refuses the malformed one too
                pass
    assert theirs == got


def test_split_files_not_yet_listed_in_metadata_are_read(tmp_path):
    """A writer killed right after starting a new split file: metadata.yaml lists the earlier files
    only; the reader reads the later <name>_N.mcap too and says so."""
    path = tmp_path / 'late'
    with BagWriter(path, split_messages=10) as w:
        w.add_topic('/a', 'std_msgs/msg/String')
        for i in range(25):
            w.write('/a', {'data': str(i)}, log_time_ns=10 + i)
    meta_file = path / 'metadata.yaml'
    doc = yaml.safe_load(meta_file.read_text())
    info = doc['rosbag2_bagfile_information']
    assert info['relative_file_paths'] == ['late_0.mcap', 'late_1.mcap', 'late_2.mcap']
    info['relative_file_paths'] = info['relative_file_paths'][:2]
    info['files'] = info['files'][:2]
    meta_file.write_text(yaml.safe_dump(doc, sort_keys=False))
    reader = BagReader(path)
    assert [f.path.name for f in reader.files] == ['late_0.mcap', 'late_1.mcap', 'late_2.mcap']
    assert [m.data for _, m in reader.decoded()] == [str(i) for i in range(25)]
    assert any("['late_2.mcap'] not listed in metadata.yaml" in n for n in reader.notes)
