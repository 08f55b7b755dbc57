"""`contact-estimator bag info` and `bag export --csv` on the project's bags and real rosbag2 bags,
checked against independent readers (rosbags, the mcap library)."""
import csv
import dataclasses
import json

import numpy as np
import pytest

from contact_estimator import cli
from contact_estimator.bags.export import csv_name, flatten
from contact_estimator.bags.info import bag_info
from contact_estimator.bags.schemas import MessageSchema
from contact_estimator.bags.writer import BagWriter

from bag_helpers import REAL_TABLE, jazzy_store, talker_dir


def rosbags_summary(path):
    """{topic: (type, count, first offered QoS)} and (start, end) ns from rosbags' bag reader."""
    from rosbags.highlevel import AnyReader
    with AnyReader([path], default_typestore=jazzy_store()) as ar:
        topics = {c.topic: (c.msgtype, c.msgcount) for c in ar.connections}
        return topics, ar.start_time, ar.end_time


@pytest.mark.parametrize('which', ['project', 'talker_v4', 'cdr_test'])
def test_info_agrees_with_rosbags(which, contact_bag_dir, real_bags_dir, tmp_path, capsys):
    path = {'project': contact_bag_dir, 'talker_v4': talker_dir(real_bags_dir, tmp_path),
            'cdr_test': real_bags_dir / 'cdr_test_0.mcap'}[which]
    info = bag_info(path)
    topics, start, end = rosbags_summary(path)
    assert {t['name']: (t['type'], t['count']) for t in info['topics']} == topics
    assert info['start_ns'] == start and info['end_ns'] == end - 1   # rosbags: end = last + 1
    assert info['duration_ns'] == end - 1 - start
    assert info['message_count'] == sum(c for _, c in topics.values())
    assert info['services'] == [] and not info['recovered']
    if which != 'project':
        expected = REAL_TABLE['talker.mcap' if which == 'talker_v4' else 'cdr_test_0.mcap']
        assert {t['name']: (t['type'], t['count']) for t in info['topics']} == expected
    assert cli.main(['bag', 'info', str(path)]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith('Files:') and f'Messages:          {info["message_count"]}' in out
    d = info['duration_ns']
    assert f'Duration:          {d // 10**9}.{d % 10**9:09d}s' in out
    s = info['start_ns']
    assert out[5].startswith('Start:') and out[5].endswith(f'({s // 10**9}.{s % 10**9:09d})')
    first = info['topics'][0]
    assert (f'Topic information: Topic: {first["name"]} | Type: {first["type"]} | '
            f'Count: {first["count"]} | Serialization Format: cdr') in out[8]
    assert sum(' | Type: ' in line for line in out) == len(info['topics'])
    assert cli.main(['bag', 'info', str(path), '--json']) == 0
    assert json.loads(capsys.readouterr().out)['message_count'] == info['message_count']


def test_info_of_the_project_bag_shows_qos_and_services(contact_bag_dir, tmp_path, capsys):
    info = bag_info(contact_bag_dir)
    by_name = {t['name']: t for t in info['topics']}
    assert by_name['/contact/material_1/descriptor']['qos'] == 'reliable, transient_local, keep_last 1'
    assert by_name['/contact/material_1/measured_state']['qos'] == 'reliable, volatile, keep_last 10'
    assert info['ros_distro'] == 'jazzy' and info['metadata_version'] == 9
    # a service event topic is listed as a service, as rosbag2 Jazzy's info does
    event = MessageSchema('std_srvs/srv/SetBool_Event', 'bool data\n', 'RIHS01_' + '3' * 64,
                          encoding='unknown')
    path = tmp_path / 'svc'
    with BagWriter(path) as w:
        w.add_topic('/set_bool/_service_event', event.name, schema=event)
        w.add_topic('/a', 'std_msgs/msg/String')
        for i in range(3):
            w.write_raw('/set_bool/_service_event', b'\x00\x01\x00\x00', 10 + i)
        w.write('/a', {'data': 'x'}, 20)
    assert cli.main(['bag', 'info', str(path)]) == 0
    out = capsys.readouterr().out
    assert 'Service:           1' in out
    assert ('Service information: Service: /set_bool | Type: std_srvs/srv/SetBool_Event | '
            'Event Count: 3 | Serialization Format: cdr') in out
    assert 'Topic: /a | Type: std_msgs/msg/String | Count: 1' in out
    assert cli.main(['bag', 'info', str(tmp_path / 'nothing')]) == 2
    assert 'no bag at' in capsys.readouterr().err


# --- export ------------------------------------------------------------------------------------
def rosbags_flat(msg, prefix=''):
    """Independent flattening of a rosbags message: {column: value}; 8-bit numpy arrays (rosbags
    has no bytes type: byte -> int8, char and uint8 -> uint8) give both forms, a hex cell and
    indexed columns; the caller checks whichever the CSV has (and the test which one it must be)."""
    out = {}
    if dataclasses.is_dataclass(msg):
        # message fields (ROS 2 field names are lower case; constants upper case, not in the CDR;
        # rosidl's dummy member of an empty message is no field of it)
        names = [f.name for f in dataclasses.fields(msg)
                 if not f.name.startswith('__') and f.name == f.name.lower()
                 and f.name != 'structure_needs_at_least_one_member']
        if sorted(names) == ['nanosec', 'sec'] and prefix:
            return {prefix: int(msg.sec) * 10**9 + int(msg.nanosec)}
        for name in names:
            out.update(rosbags_flat(getattr(msg, name), f'{prefix}.{name}' if prefix else name))
    elif isinstance(msg, np.ndarray) and msg.dtype in (np.uint8, np.int8):   # byte, char, uint8
        out[prefix] = ('hex', msg.astype(np.uint8).tobytes().hex(), msg.tolist())
    elif isinstance(msg, (np.ndarray, list, tuple)):
        for i, item in enumerate(list(msg)):
            out.update(rosbags_flat(item, f'{prefix}.{i}'))
    else:
        out[prefix] = msg.item() if isinstance(msg, np.generic) else msg
    return out


def same_cell(cell: str, value) -> bool:
    if isinstance(value, bool):
        return cell == ('true' if value else 'false')
    if isinstance(value, int):
        return int(cell) == value
    if isinstance(value, float):
        return float(cell) == value or (np.isnan(value) and cell == 'nan')
    return cell == value


def check_csv_against_rosbags(path, out_dir, topic, type_name):
    """Every CSV row of `topic` equals rosbags' decoding of the message of bag `path`."""
    from rosbags.highlevel import AnyReader
    with open(out_dir / csv_name(topic), newline='') as fh:
        rows = list(csv.DictReader(fh))
    with AnyReader([path], default_typestore=jazzy_store()) as ar:
        conns = [c for c in ar.connections if c.topic == topic]
        theirs = [(t, ar.deserialize(d, c.msgtype)) for c, t, d in ar.messages(connections=conns)]
    assert len(rows) == len(theirs) == conns[0].msgcount
    for row, (stamp, msg) in zip(rows, theirs):
        assert int(row.pop('log_time_ns')) == stamp
        row.pop('publish_time_ns')
        flat = rosbags_flat(msg)
        for key, value in flat.items():
            if isinstance(value, tuple) and value[0] == 'hex':
                if key in row:
                    assert row.pop(key) == value[1], (topic, key)
                else:
                    for i, v in enumerate(value[2]):
                        assert int(row.pop(f'{key}.{i}')) == v, (topic, key)
                continue
            assert same_cell(row.pop(key), value), (topic, key, value)
        assert not any(row.values()), (topic, {k: v for k, v in row.items() if v})
    return rows


@pytest.mark.parametrize('which', ['project', 'talker_v4', 'cdr_test'])
def test_export_csv_equals_rosbags(which, contact_bag_dir, real_bags_dir, tmp_path, capsys):
    path = {'project': contact_bag_dir, 'talker_v4': talker_dir(real_bags_dir, tmp_path),
            'cdr_test': real_bags_dir / 'cdr_test_0.mcap'}[which]
    out_dir = tmp_path / 'csv'
    topics = ['/contact/material_1/measured_state', '/contact/material_1/applied_force',
              '/contact/material_1/descriptor'] if which == 'project' else None
    assert cli.main(['bag', 'export', str(path), '--csv', str(out_dir)]
                    + (['--topics', *topics] if topics else [])) == 0
    printed = capsys.readouterr().out
    info = bag_info(path)
    for t in info['topics']:
        if topics and t['name'] not in topics:
            assert not (out_dir / csv_name(t['name'])).exists()
            continue
        assert f'{t["name"]} [{t["type"]}]: {t["count"]} rows' in printed
        # rosbags yields no message from the talker directory with its v4 metadata.yaml (it does
        # from the bare file): compare with the bare file there
        theirs = real_bags_dir / 'talker.mcap' if which == 'talker_v4' else path
        check_csv_against_rosbags(theirs, out_dir, t['name'], t['type'])
    with open(out_dir / csv_name(info['topics'][0]['name']), newline='') as fh:
        header = next(csv.reader(fh))
    assert header[:2] == ['log_time_ns', 'publish_time_ns']
    if which == 'project':
        with open(out_dir / 'contact.material_1.measured_state.csv', newline='') as fh:
            header = next(csv.reader(fh))
        assert header == ['log_time_ns', 'publish_time_ns', 'header.stamp', 'header.frame_id',
                          'name.0', 'name.1', 'name.2', 'position.0', 'position.1', 'position.2']
    if which == 'cdr_test':
        with open(out_dir / 'array_topic.csv', newline='') as fh:
            header = next(csv.reader(fh))
        assert 'byte_values' in header and 'uint8_values' in header       # blobs: one hex cell
        assert 'char_values.0' in header and 'basic_types_values.2.int64_value' in header
    assert not list(out_dir.glob('.*'))                                    # spool files removed


def test_flatten_rules():
    from types import SimpleNamespace as NS
    msg = NS(header=NS(stamp=NS(sec=3, nanosec=7), frame_id='f'), data=b'\x01\xff',
             values=[NS(key='k', value='v')], flag=True, x=0.1, arr=[1.5, 2.5], empty=[])
    assert flatten(msg) == {'header.stamp': 3_000_000_007, 'header.frame_id': 'f',
                            'data': '01ff', 'values.0.key': 'k', 'values.0.value': 'v',
                            'flag': 'true', 'x': 0.1, 'arr.0': 1.5, 'arr.1': 2.5}
    assert csv_name('/contact/material_1/measured_state') == 'contact.material_1.measured_state.csv'


def test_export_names_unknown_topics_and_skips_undecodable(tmp_path, capsys):
    path = tmp_path / 'bag'
    with BagWriter(path) as w:
        w.add_topic('/a', 'std_msgs/msg/String')
        w.write('/a', {'data': 'fine'}, 1)
        w.write_raw('/a', b'\x00\x01\x00\x00\x09', 2)             # malformed CDR
    assert cli.main(['bag', 'export', str(path), '--csv', str(tmp_path / 'o'),
                     '--topics', '/nope']) == 2
    assert "topics ['/nope'] not in bag" in capsys.readouterr().err
    assert cli.main(['bag', 'export', str(path), '--csv', str(tmp_path / 'o')]) == 0
    captured = capsys.readouterr()
    assert '/a [std_msgs/msg/String]: 1 rows' in captured.out
    assert '/a: 1 undecodable message(s) skipped' in captured.err
    with open(tmp_path / 'o' / 'a.csv', newline='') as fh:
        assert list(csv.DictReader(fh)) == [{'log_time_ns': '1', 'publish_time_ns': '1',
                                             'data': 'fine'}]
