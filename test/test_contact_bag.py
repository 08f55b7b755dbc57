"""ContactData <-> bag: round trip, recorder-style bags, the sample policy, the committed sample bag."""
import hashlib

import numpy as np
import pytest

from contact_estimator.bags.reader import BagReader
from contact_estimator.bags.writer import BagWriter
from contact_estimator.config import share_dir
from contact_estimator.data import contact_bag
from contact_estimator.data import topics as ct
from contact_estimator.data.series import ContactData

from bag_helpers import (
    MATERIALS,
    BagWriterEncoders,
    talker_dir,
    assert_same_contact_data,
    make_series,
    raw_contact_bag,
)


def test_contact_data_from_talker_bag_names_missing_topics(real_bags_dir, tmp_path):
    for path in (real_bags_dir / 'talker.mcap', talker_dir(real_bags_dir, tmp_path)):
        with pytest.raises(ValueError) as err:
            contact_bag.read_contact_bag(path)
        text = str(err.value)
        for kind in ct.REQUIRED_KINDS:
            assert f'/contact/<material>/{kind}' in text
        assert '/topic [std_msgs/msg/String]' in text and '/rosout' in text


def test_round_trip_contact_data(contact_bag_dir, contact_data):
    back = contact_bag.read_contact_bag(contact_bag_dir)
    assert_same_contact_data(contact_data, back)
    src = back.source
    assert src['kind'] == 'bag' and src['path'] == str(contact_bag_dir.resolve())
    assert src['sha256'] == hashlib.sha256((contact_bag_dir / 'contact_0.mcap').read_bytes()).hexdigest()
    assert src['files'][0]['name'] == 'contact_0.mcap'
    assert src['noise'] == {'sigma': 0.01, 'mode': 'relative', 'seed': 0}
    assert src['dataset']['solver'] == contact_data.source['solver']
    assert src['dropped'] == {} and not src['recovered']
    # one material only, and a bare .mcap file
    one = contact_bag.read_contact_bag(contact_bag_dir / 'contact_0.mcap', materials=['material_6'])
    assert [s.material.name for s in one.series] == ['material_6']
    assert_same_contact_data(ContactData([contact_data.get('material_6')]), one)
    with pytest.raises(ValueError, match='material_42'):
        contact_bag.read_contact_bag(contact_bag_dir, materials=['material_42'])


@pytest.mark.parametrize('serializer', ['mcap', 'rclpy'])
def test_recorder_style_bag_arbitrary_stamps(tmp_path, serializer):
    s = make_series()
    rng = np.random.default_rng(1)
    stamps = 1234_567_890_123 + np.cumsum(rng.integers(9_000_000, 11_000_000, len(s.t)))
    f_stamps = np.delete(stamps, 0)            # the first applied_force sample was missed
    f_vals = np.delete(s.f_ext, 0)
    path = tmp_path / f'rec_{serializer}'
    raw_contact_bag(path, s.material, stamps, s.measured, f_stamps, f_vals, serializer=serializer)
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
    s = make_series(n=30)
    stamps = 10**15 + 10_000_000 * np.arange(30)
    values = s.measured.copy()
    values[5, 2] = np.nan
    values[9, 0] = np.inf
    m_stamps = stamps.copy()
    m_stamps[20] = m_stamps[19]                 # duplicate stamp
    m_stamps[25] = m_stamps[10]                 # goes backwards (and duplicates an old stamp)
    m_stamps[27] = m_stamps[26] - 1             # goes backwards to a new stamp
    path = tmp_path / 'bad'
    raw_contact_bag(path, s.material, m_stamps, values, stamps, s.f_ext, arrival=True)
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
    s = make_series()
    stamps = 10**15 + 10_000_000 * np.arange(len(s.t))
    path = tmp_path / 'nodesc'
    raw_contact_bag(path, s.material, stamps, s.measured, stamps, s.f_ext, descriptor=False)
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


def test_committed_sample_bag(contact_data):
    path = share_dir() / 'msg_bags' / 'contact_default'
    files = sorted(path.glob('*.mcap'))
    assert (path / 'metadata.yaml').is_file() and len(files) == 1
    size = sum(f.stat().st_size for f in files) + (path / 'metadata.yaml').stat().st_size
    assert size < 5 * 2**20, f'sample bag is {size / 2**20:.2f} MiB'
    sample = contact_bag.read_contact_bag(path)
    assert sample.source['noise'] == {'sigma': 0.01, 'mode': 'relative', 'seed': 0}
    assert [s.material.name for s in sample.series] == [m.name for m in MATERIALS]
    for a, b in zip(contact_data.series, sample.series):
        np.testing.assert_allclose(b.measured, a.measured, rtol=1e-9, atol=1e-15)
        np.testing.assert_allclose(b.true_state, a.true_state, rtol=1e-9, atol=1e-15)


def test_topic_table_matches_the_written_topics(contact_bag_dir):
    table = ct.topic_table_markdown()
    reader = BagReader(contact_bag_dir)
    kinds = {ct.parse_topic(t)[1]: i.type for t, i in reader.topics.items()}
    assert kinds == ct.KINDS
    for kind, type_name in ct.KINDS.items():
        assert f'`/contact/<material>/{kind}` | `{type_name}`' in table
    assert ct.parse_topic('/contact/material_1/measured_state') == ('material_1', 'measured_state')
    assert ct.parse_topic('/contact/material_1/other') is None
    assert ct.parse_topic('/elsewhere/material_1/measured_state') is None


def test_batched_decoding_equals_one_batch(contact_bag_dir, monkeypatch):
    """read_contact_bag decodes each topic in batches while reading (bounded memory): any batch
    size gives the same data, also when a topic holds more messages than the bag said."""
    from contact_estimator.bags.cdr import decode_joint_states
    from contact_estimator.data import contact_samples
    from contact_estimator.physics.lugre import STATE_NAMES
    whole = contact_bag.read_contact_bag(contact_bag_dir)
    monkeypatch.setattr(contact_samples.TopicStream, 'BATCH', 37)
    batched = contact_bag.read_contact_bag(contact_bag_dir)
    assert_same_contact_data(whole, batched)
    assert batched.source['recovery'] is None and not batched.source['recovered']
    encode = BagWriterEncoders.get(ct.JOINT_STATE)
    datas = [encode(ct.joint_state_msg(10**9 + i, [i, 2.0 * i, -i])) for i in range(100)]
    stream = contact_samples.TopicStream('/x', 'measured_state', expected=3)   # grows past 3
    for d in datas:
        stream.add(d)
    stamps, values = stream.arrays()
    ref_stamps, ref_values = decode_joint_states(datas, STATE_NAMES)
    assert len(stream) == 100
    np.testing.assert_array_equal(stamps, ref_stamps)
    np.testing.assert_array_equal(values, ref_values)
