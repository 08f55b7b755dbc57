"""BagWriter: bags the project writes, read back by independent readers (rosbags, mcap +
mcap_ros2), as rosbag2 writes them; flush and misuse."""
import shutil

import numpy as np
import pytest
import yaml

from contact_estimator.bags.reader import BagReader
from contact_estimator.bags.schemas import schema_for
from contact_estimator.bags.writer import BagWriter, cdr_encoder
from contact_estimator.data import topics as ct

from bag_helpers import (
    TYPES,
    QOS_FIELDS,
    jazzy_store,
    rosbags_messages,
    mcap_ros2_messages,
    canonical,
)


def test_generated_bag_read_by_rosbags_and_mcap_ros2_identically(contact_bag_dir, contact_data):
    ros, info = rosbags_messages(contact_bag_dir)
    files = sorted(contact_bag_dir.glob('*.mcap'))
    assert [f.name for f in files] == ['contact_0.mcap']
    mc = mcap_ros2_messages(files)
    n_expected = 10 * (1 + 501 * 4)
    assert len(ros) == len(mc) == n_expected
    key = lambda m: (m[0], m[2])  # noqa: E731 - (topic, log time) is unique per message
    ros_c = {key(m): canonical(m[1], m[3]) for m in ros}
    mc_c = {key(m): canonical(m[1], m[3]) for m in mc}
    assert len(ros_c) == n_expected and ros_c == mc_c
    # both equal what was written
    for s in contact_data.series:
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


def test_mcap_records_as_rosbag2_writes_them(contact_bag_dir):
    from mcap.reader import make_reader
    with open(contact_bag_dir / 'contact_0.mcap', 'rb') as fh:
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


def test_flush_and_split_write_metadata_yaml_of_what_is_on_disk(tmp_path):
    """metadata.yaml follows the recording: after each flush() and each split it describes the files
    and messages written so far (a killed writer leaves it behind); close() writes the final one."""
    from rosbags.rosbag2 import Reader
    from rosbags.rosbag2.errors import ReaderError
    path = tmp_path / 'live'
    w = BagWriter(path, split_messages=40, custom_data={'recorded_by': 'test'})
    w.add_topic('/a', 'std_msgs/msg/String')
    assert not (path / 'metadata.yaml').exists()
    for i in range(30):
        w.write('/a', {'data': str(i)}, log_time_ns=1000 + i)
    w.flush()
    info = yaml.safe_load((path / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    assert info['message_count'] == 30 and info['relative_file_paths'] == ['live_0.mcap']
    assert info['files'] == [{'path': 'live_0.mcap', 'starting_time': {'nanoseconds_since_epoch': 1000},
                              'duration': {'nanoseconds': 29}, 'message_count': 30}]
    assert info['topics_with_message_count'][0]['message_count'] == 30
    assert info['custom_data'] == {'recorded_by': 'test'}
    assert not list(path.glob('*.tmp'))                      # replaced atomically
    # rosbags accepts the metadata and fails only on the unfinished MCAP file (no footer yet)
    with pytest.raises(ReaderError, match='magic'):
        with Reader(path):
            pass
    for i in range(30, 45):                                  # 40 -> split into live_1.mcap
        w.write('/a', {'data': str(i)}, log_time_ns=1000 + i)
    info = yaml.safe_load((path / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    assert info['relative_file_paths'] == ['live_0.mcap', 'live_1.mcap']
    assert [f['message_count'] for f in info['files']] == [40, 0]
    w.flush()
    info = yaml.safe_load((path / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    assert [f['message_count'] for f in info['files']] == [40, 5] and info['message_count'] == 45
    w.close()
    with Reader(path) as reader:
        assert reader.message_count == 45
        assert [bytes(d) for _, _, d in reader.messages()] == \
            [cdr_encoder(schema_for('std_msgs/msg/String'))({'data': str(i)}) for i in range(45)]
