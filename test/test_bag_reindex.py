"""`bag reindex`: killed or cut recordings become complete bags that rosbags and mcap read.

Every recovered message is compared with what the project's reader recovers from the cut bag and
with independent readers (rosbags AnyReader, mcap make_reader) of the reindexed one; the recorder
node is killed with SIGKILL mid-stream over real DDS.
"""
import json
import signal
import subprocess
import sys

import pytest
import yaml

from contact_estimator.bags.reader import BagReader
from contact_estimator.bags.reindex import REINDEX_KEY, reindex
from contact_estimator.bags.writer import BagWriter
from contact_estimator.data import contact_bag
from contact_estimator.data.series import ContactData

from bag_helpers import chunk_layout, jazzy_store

from node_helpers import output_of, start, stop, wait_for_text, wait_until


def recovered(path):
    """[(topic, log time, publish time, bytes)] the project's reader recovers from `path`."""
    return [(m.topic, m.log_time_ns, m.publish_time_ns, m.data) for m in BagReader(path).messages()]


def rosbags_all(path):
    from rosbags.highlevel import AnyReader
    with AnyReader([path], default_typestore=jazzy_store()) as ar:
        return [(c.topic, t, bytes(d)) for c, t, d in ar.messages()]


def mcap_all(path):
    """(topic, log, publish, bytes) of every message via mcap's reader (summary + indexes)."""
    from mcap.reader import make_reader
    out = []
    files = [path] if path.suffix == '.mcap' else sorted(path.glob('*.mcap'))
    for f in files:
        with open(f, 'rb') as fh:
            reader = make_reader(fh, validate_crcs=True)
            assert reader.get_summary() is not None
            out += [(c.topic, m.log_time, m.publish_time, bytes(m.data))
                    for _, c, m in reader.iter_messages(log_time_order=True)]
    return out


def assert_readable_by_both(path, expected):
    """rosbags (bag directory) and mcap read exactly the `expected` messages (compared in
    (log time, topic, bytes) order: readers may order messages of equal log time differently)."""
    def key(m):
        return m[1], m[0], m[-1]
    assert sorted(mcap_all(path), key=key) == sorted(expected, key=key)
    if path.is_dir():
        assert sorted(rosbags_all(path), key=key) == \
            sorted([(t, lt, d) for t, lt, _pt, d in expected], key=key)


def test_reindex_cut_split_bag(contact_data, tmp_path):
    """A split bag whose last file is cut mid-chunk, without metadata.yaml: reindex rewrites the
    cut file (every complete chunk kept), keeps the original, writes metadata.yaml."""
    small = ContactData(contact_data.series[:2], contact_data.source)
    path = tmp_path / 'cut'
    contact_bag.write_contact_bag(path, small, chunk_size=8192, split_messages=2000,
                                  custom_data={'recorded_by': 'test'})
    files = sorted(path.glob('*.mcap'), key=lambda p: int(p.stem.rpartition('_')[2]))
    assert len(files) == 3
    layout = chunk_layout(files[1])
    blob = files[1].read_bytes()
    cut = layout[2][0] + (layout[2][1] - layout[2][0]) // 2
    files[1].write_bytes(blob[:cut])
    files[2].unlink()
    (path / 'metadata.yaml').unlink()
    before = recovered(path)
    n_keep = 2000 + sum(n for _, end, n in layout if end <= cut)
    assert len(before) == n_keep
    for reader in (rosbags_all, mcap_all):
        with pytest.raises(Exception):
            reader(path)
    report = reindex(path)
    assert [f.rewritten for f in report.files] == [False, True]
    assert report.messages == n_keep and report.files[1].bytes_read <= cut
    assert report.files[1].backup == 'cut_1.mcap.orig'
    assert (path / 'cut_1.mcap.orig').read_bytes() == blob[:cut]
    text = '\n'.join(report.lines())
    assert f'cut_1.mcap: rewritten as a complete MCAP file: {n_keep - 2000} messages' in text
    after = BagReader(path)
    assert not after.recovered and after.message_count == n_keep
    assert recovered(path) == before
    assert_readable_by_both(path, before)
    meta = yaml.safe_load((path / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    assert meta['message_count'] == n_keep and meta['version'] == 9
    assert [f['message_count'] for f in meta['files']] == [2000, n_keep - 2000]
    assert meta['custom_data']['recorded_by'] == 'test'
    assert json.loads(meta['custom_data'][REINDEX_KEY])['files']['cut_1.mcap']['messages'] == \
        n_keep - 2000
    from mcap.reader import make_reader
    with open(path / 'cut_1.mcap', 'rb') as fh:
        reader = make_reader(fh)
        embedded = {m.name: m.metadata for m in reader.iter_metadata()}
        assert reader.get_header().profile == 'ros2'
    assert yaml.safe_load(embedded['rosbag2']['serialized_metadata'])['message_count'] == n_keep
    # contact data from the repaired bag equals the recovered part
    back = contact_bag.read_contact_bag(path)
    assert not back.source['recovered'] and back.source['recovery'] is None
    second = reindex(path)                       # idempotent: nothing left to rewrite
    assert not second.rewritten and recovered(path) == before


def test_reindex_bare_file_and_corrupt_chunk(tmp_path):
    """A bare .mcap file with one corrupt chunk: rewritten without that chunk (no metadata.yaml),
    with --no-backup semantics; an intact file is left as it is."""
    path = tmp_path / 'one.mcap'
    with BagWriter(path, chunk_size=512) as w:
        w.add_topic('/a', 'std_msgs/msg/String')
        for i in range(150):
            w.write('/a', {'data': f'm{i}'}, log_time_ns=10 + i)
    intact = path.read_bytes()
    assert not reindex(path).rewritten and path.read_bytes() == intact
    layout = chunk_layout(path)
    blob = bytearray(intact)
    blob[(layout[1][0] + layout[1][1]) // 2] ^= 0x55
    path.write_bytes(bytes(blob))
    expected = recovered(path)
    assert len(expected) == 150 - layout[1][2]
    report = reindex(path, backup=False)
    assert report.files[0].rewritten and report.files[0].chunks_dropped == 1
    assert report.metadata_written is None and not (tmp_path / 'metadata.yaml').exists()
    assert not list(tmp_path.glob('*.orig'))
    assert_readable_by_both(path, expected)


def test_recorder_sigkill_then_reindex_read_by_rosbags_and_mcap(ros_env, tmp_path):
    """The recorder node killed with SIGKILL mid-recording: its bag lists itself in metadata.yaml
    (written by the last flush); `contact-estimator bag reindex` makes it complete, and rosbags
    and mcap then read every message the project's reader recovers, byte for byte."""
    topic = '/contact/material_3/measured_state'
    out = tmp_path / 'killed_bag'
    rec = start('recorder_node', 'contact_recorder',
                {'output': str(out), 'topics': ['/contact/material_3/*'], 'discovery_period': 0.2,
                 'flush_period': 0.3}, ros_env, tmp_path, 'rec_killed')
    rep = start('replay_node', 'contact_replay',
                {'source': 'synthetic', 'rate': 5.0, 'loop': True, 'stamp_mode': 'shift',
                 'wait_for_subscribers': [f'{topic}=1'], 'wait_timeout': 30.0},
                ros_env, tmp_path, 'rep_for_kill')
    try:
        wait_for_text(rec, f'recording {topic}', 30)
        wait_until(lambda: sum(f.stat().st_size for f in out.glob('*.mcap')) > 20_000, 30,
                    'flushed chunks of the recorder')
        rec.send_signal(signal.SIGKILL)
        rec.wait(timeout=10)
    finally:
        stop(rep, signal.SIGTERM)
        if rec.poll() is None:
            rec.kill()
            rec.wait(timeout=10)
    assert rec.returncode == -signal.SIGKILL, output_of(rec)
    meta = yaml.safe_load((out / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    before = recovered(out)
    assert len(before) > 100 and BagReader(out).recovered
    assert 0 < meta['message_count'] <= len(before)
    assert topic in {t['topic_metadata']['name'] for t in meta['topics_with_message_count']}
    for reader in (rosbags_all, mcap_all):         # neither library opens the killed file
        with pytest.raises(Exception):
            reader(out)
    cli = subprocess.run([sys.executable, '-m', 'contact_estimator.cli', 'bag', 'reindex', str(out)],
                         capture_output=True, text=True, timeout=120, env=ros_env)
    assert cli.returncode == 0, cli.stderr
    assert f'{len(before)} messages; 1 rewritten' in cli.stdout, cli.stdout
    assert recovered(out) == before and not BagReader(out).recovered
    assert_readable_by_both(out, before)
    data = contact_bag.read_contact_bag(out)
    assert data.series[0].material.name == 'material_3' and len(data.series[0].t) > 50
