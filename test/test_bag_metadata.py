"""rosbag2 metadata (metadata.yaml v4..v9) and QoS profile records."""

import pytest
import yaml

from contact_estimator.bags.metadata import (
    BagMetadata,
    dump_qos_profiles,
    parse_qos_profiles,
    qos_profile,
)
from contact_estimator.bags.reader import BagReader
from contact_estimator.bags.schemas import schema_for
from contact_estimator.data import topics as ct

from bag_helpers import (
    V9_FIELDS,
    QOS_FIELDS,
    REAL_TABLE,
    talker_dir,
)


def test_metadata_yaml_has_the_rosbag2_v9_field_set(contact_bag_dir):
    doc = yaml.safe_load((contact_bag_dir / 'metadata.yaml').read_text())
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
    with Reader(contact_bag_dir) as reader:
        assert reader.message_count == info['message_count']
        assert reader.ros_distro == "jazzy" and reader.storage.metadata.custom == custom
        conn = next(c for c in reader.connections if c.topic.endswith('material_1/descriptor'))
        assert conn.ext.offered_qos_profiles[0].durability.name == 'TRANSIENT_LOCAL'
    # our model round-trips it
    meta = BagMetadata.read(contact_bag_dir)
    assert yaml.safe_load(meta.to_yaml()) == doc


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
