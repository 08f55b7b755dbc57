"""ROS message builders/parsers for the contact stream (message classes only, no rclpy node).

Conventions (the brief's topic table, contact_estimator.data.topics; the same goes into bags):
  /contact/<material>/measured_state  sensor_msgs/msg/JointState    name=[delta, v, z], position=[δ, v, z]
  /contact/<material>/true_state      sensor_msgs/msg/JointState    ground truth
  /contact/<material>/applied_force   geometry_msgs/msg/WrenchStamped force.z = F_ext
  /contact/<material>/true_wrench     geometry_msgs/msg/WrenchStamped force.z = F_n, force.x = F_t
  /contact/<material>/descriptor      diagnostic_msgs/msg/DiagnosticStatus name=<material>, KeyValue
                                      k, c_n, sigma0, mu, v_s, split (latched: transient_local)
Estimator outputs (per input sample, with the input's stamp):
  ~/wrench         geometry_msgs/msg/WrenchStamped   force.z = F_n, force.x = F_t (estimated)
  ~/admissibility  geometry_msgs/msg/Vector3Stamped  x = margin mu|F_n| - |F_t| [N], y = 1.0 admissible
                                                     / 0.0 not, z = cone bound mu|F_n| [N]
  ~/state          sensor_msgs/msg/JointState        predicted delta, v, z
"""
import importlib
import math
from typing import Dict, Optional, Sequence, Tuple

from contact_estimator.data.topics import FRAME_ID, descriptor_msg
from contact_estimator.physics.lugre import STATE_NAMES


def message_class(type_name: str):
    """The installed Python class of 'pkg/msg/Type' (ImportError/AttributeError name the type)."""
    parts = type_name.split('/')
    if len(parts) == 2:
        parts = [parts[0], 'msg', parts[1]]
    if len(parts) != 3 or not all(parts):
        raise ValueError(f'malformed ROS type name {type_name!r} (expected pkg/msg/Type)')
    pkg, sub, name = parts
    try:
        module = importlib.import_module(f'{pkg}.{sub}')
    except ImportError as exc:
        raise ImportError(f'message type {type_name} is not installed (no Python package '
                          f'{pkg}.{sub}: {exc})') from None
    try:
        return getattr(module, name)
    except AttributeError:
        raise ImportError(f'message type {type_name} is not installed ({pkg}.{sub} has no {name})') from None


# ---------------------------------------------------------------- stamps
def stamp_to_ns(stamp) -> int:
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)


def ns_to_stamp(ns: int, stamp=None):
    if stamp is None:
        from builtin_interfaces.msg import Time
        stamp = Time()
    ns = int(ns)
    stamp.sec, stamp.nanosec = ns // 1_000_000_000, ns % 1_000_000_000
    return stamp


def seconds_to_ns(t: float) -> int:
    return int(round(float(t) * 1e9))


# ---------------------------------------------------------------- builders
def joint_state(stamp_ns: int, values: Sequence[float], frame_id: str = FRAME_ID,
                names: Sequence[str] = STATE_NAMES):
    from sensor_msgs.msg import JointState
    msg = JointState()
    ns_to_stamp(stamp_ns, msg.header.stamp)
    msg.header.frame_id = frame_id
    msg.name = list(names)
    msg.position = [float(v) for v in values]
    return msg


def wrench_stamped(stamp_ns: int, f_z: float, f_x: float = 0.0, frame_id: str = FRAME_ID):
    from geometry_msgs.msg import WrenchStamped
    msg = WrenchStamped()
    ns_to_stamp(stamp_ns, msg.header.stamp)
    msg.header.frame_id = frame_id
    msg.wrench.force.z = float(f_z)
    msg.wrench.force.x = float(f_x)
    return msg


def admissibility(stamp_ns: int, margin: float, admissible: bool, bound: float,
                  frame_id: str = FRAME_ID):
    from geometry_msgs.msg import Vector3Stamped
    msg = Vector3Stamped()
    ns_to_stamp(stamp_ns, msg.header.stamp)
    msg.header.frame_id = frame_id
    msg.vector.x = float(margin)
    msg.vector.y = 1.0 if admissible else 0.0
    msg.vector.z = float(bound)
    return msg


def descriptor_status(material):
    """DiagnosticStatus announcing a Material: the same content data.topics.descriptor_msg writes into bags."""
    from diagnostic_msgs.msg import DiagnosticStatus, KeyValue
    d = descriptor_msg(material)
    msg = DiagnosticStatus(level=bytes([d['level']]), name=d['name'], message=d['message'],
                           hardware_id=d['hardware_id'])
    msg.values = [KeyValue(key=kv['key'], value=kv['value']) for kv in d['values']]
    return msg


# ---------------------------------------------------------------- parsers
def parse_joint_state(msg, names: Sequence[str] = STATE_NAMES) -> Tuple[Optional[tuple], str]:
    """(values (3 floats in `names` order), '') or (None, reason): 'malformed' (wrong length, names
    that are not a permutation of `names`) or 'non_finite'. Never raises on any JointState."""
    position = msg.position
    if len(position) != len(names):
        return None, 'malformed'
    msg_names = list(msg.name)
    if msg_names and msg_names != list(names):
        # Re-order by name when they are a permutation of the expected names.
        if sorted(msg_names) != sorted(names):
            return None, 'malformed'
        position = [position[msg_names.index(n)] for n in names]
    values = tuple(float(v) for v in position)
    for v in values:
        if not math.isfinite(v):
            return None, 'non_finite'
    return values, ''


def parse_descriptor(msg) -> Dict[str, object]:
    """{'name': str, key: float...} from a descriptor DiagnosticStatus (values it cannot parse: absent)."""
    out: Dict[str, object] = {'name': msg.name}
    for kv in msg.values:
        if kv.key == 'split':
            out['split'] = kv.value
            continue
        try:
            value = float(kv.value)
        except ValueError:
            continue
        if math.isfinite(value):
            out[kv.key] = value
    return out
