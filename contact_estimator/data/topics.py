"""The contact stream as ROS 2 topics: names, kinds, types, offered QoS, message dicts (ROS-free)."""
from typing import List, Optional, Sequence, Tuple

from contact_estimator.bags.metadata import default_qos_profiles, latched_qos_profiles
from contact_estimator.physics.lugre import STATE_NAMES
from contact_estimator.physics.materials import Material

NAMESPACE = '/contact'


FRAME_ID = 'contact'




JOINT_STATE = 'sensor_msgs/msg/JointState'


WRENCH_STAMPED = 'geometry_msgs/msg/WrenchStamped'


DIAGNOSTIC_STATUS = 'diagnostic_msgs/msg/DiagnosticStatus'


KINDS = {
    'measured_state': JOINT_STATE,
    'true_state': JOINT_STATE,
    'applied_force': WRENCH_STAMPED,
    'true_wrench': WRENCH_STAMPED,
    'descriptor': DIAGNOSTIC_STATUS,
}


REQUIRED_KINDS = ('measured_state', 'applied_force', 'descriptor')




DEFAULT_ONSET_NS = 1_700_000_000 * 10**9     # fixed epoch: generated bags are reproducible


CUSTOM_PREFIX = 'contact_estimator/'


# README table: (topic, type, content)
TOPIC_TABLE = (
    ('/contact/<material>/measured_state', JOINT_STATE,
     'name=[delta, v, z], position=[δ, v, z] measured (noisy)'),
    ('/contact/<material>/true_state', JOINT_STATE, 'same layout, ground truth (synthetic only)'),
    ('/contact/<material>/applied_force', WRENCH_STAMPED, 'wrench.force.z = F_ext [N]'),
    ('/contact/<material>/true_wrench', WRENCH_STAMPED,
     'wrench.force.z = F_n = kδ, wrench.force.x = F_t = σ0·z [N] (ground truth)'),
    ('/contact/<material>/descriptor', DIAGNOSTIC_STATUS,
     'name=<material>, values k, c_n, sigma0, mu, v_s, split, id (once, at the start)'),
)


def topic_table_markdown() -> str:
    """The topic table (topic, type, content, offered QoS) as Markdown, for the README."""
    lines = ['| topic | type | content | offered QoS |', '|---|---|---|---|']
    for topic, type_name, content in TOPIC_TABLE:
        kind = topic.rsplit('/', 1)[1]
        q = qos_for(kind)[0]
        lines.append(f'| `{topic}` | `{type_name}` | {content} | {q["reliability"]}, '
                     f'{q["durability"]}, {q["history"]} {q["depth"]} |')
    return '\n'.join(lines)


def topic_name(material: str, kind: str, prefix: str = NAMESPACE) -> str:
    """'<prefix>/<material>/<kind>' (prefix default '/contact')."""
    if kind not in KINDS:
        raise ValueError(f'unknown contact topic kind {kind!r}; expected one of {list(KINDS)}')
    return f'{prefix.rstrip("/")}/{material}/{kind}'


def parse_topic(name: str) -> Optional[Tuple[str, str]]:
    """'/contact/<material>/<kind>' -> (material, kind); None for any other topic."""
    parts = name.split('/')
    if len(parts) == 4 and parts[0] == '' and '/' + parts[1] == NAMESPACE and parts[3] in KINDS \
            and parts[2]:
        return parts[2], parts[3]
    return None


def qos_for(kind: str) -> List[dict]:
    return latched_qos_profiles(1) if kind == 'descriptor' else default_qos_profiles()


# --- message construction (dicts for the mcap_ros2 encoder) -------------------------------------
def stamp_of(stamp_ns: int) -> dict:
    stamp_ns = int(stamp_ns)
    return {'sec': stamp_ns // 10**9, 'nanosec': stamp_ns % 10**9}


def joint_state_msg(stamp_ns: int, values: Sequence[float], names=STATE_NAMES) -> dict:
    return {'header': {'stamp': stamp_of(stamp_ns), 'frame_id': FRAME_ID}, 'name': list(names),
            'position': [float(x) for x in values], 'velocity': [], 'effort': []}


def wrench_msg(stamp_ns: int, force_z: float, force_x: float = 0.0) -> dict:
    return {'header': {'stamp': stamp_of(stamp_ns), 'frame_id': FRAME_ID},
            'wrench': {'force': {'x': float(force_x), 'y': 0.0, 'z': float(force_z)},
                       'torque': {'x': 0.0, 'y': 0.0, 'z': 0.0}}}


def descriptor_msg(material: Material) -> dict:
    values = [{'key': key, 'value': repr(float(getattr(material, key)))}
              for key in ('k', 'c_n', 'sigma0', 'mu', 'v_s')]
    values.append({'key': 'split', 'value': material.split})
    if material.id is not None:
        values.append({'key': 'id', 'value': str(int(material.id))})
    return {'level': 0, 'name': material.name, 'message': 'contact material descriptor',
            'hardware_id': 'contact_estimator', 'values': values}


def material_from_descriptor(msg, topic: str = 'descriptor') -> Material:
    """Material from a decoded DiagnosticStatus (object or dict) descriptor message."""
    def get(obj, key):
        return obj[key] if isinstance(obj, dict) else getattr(obj, key)

    values = {str(get(kv, 'key')): str(get(kv, 'value')) for kv in get(msg, 'values')}
    name = str(get(msg, 'name'))
    missing = [k for k in ('k', 'c_n', 'sigma0', 'mu', 'v_s') if k not in values]
    if missing:
        raise ValueError(f'{topic}: descriptor of material {name!r} lacks values {missing}')
    entry = {'name': name, 'split': values.get('split', 'train')}
    try:
        for key in ('k', 'c_n', 'sigma0', 'mu', 'v_s'):
            entry[key] = float(values[key])
        if values.get('id', '') != '':
            entry['id'] = int(values['id'])
    except ValueError as exc:
        raise ValueError(f'{topic}: descriptor of material {name!r} has a non-numeric value: '
                         f'{exc}') from None
    return Material.from_dict(entry)
