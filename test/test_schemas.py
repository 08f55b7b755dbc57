"""Message schemas as rosbag2 builds them: text and RIHS01 hash against rosbags and a real rosbag2 bag."""

import pytest

from contact_estimator.bags.schemas import DELIMITER, schema_for, split_schema_text

from bag_helpers import TYPES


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
