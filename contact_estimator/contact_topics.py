"""The contact stream as ROS 2 topics, and ContactData <-> rosbag2 MCAP bag (ROS-free).

Topics, one namespace per material (standard common_interfaces types):

| topic                                 | type                            | content                                   |
|---------------------------------------|---------------------------------|-------------------------------------------|
| /contact/<material>/measured_state    | sensor_msgs/msg/JointState      | name=[delta, v, z], position=[δ, v, z] (measured, noisy) |
| /contact/<material>/true_state        | sensor_msgs/msg/JointState      | same layout, ground truth (synthetic only) |
| /contact/<material>/applied_force     | geometry_msgs/msg/WrenchStamped | wrench.force.z = F_ext [N]                |
| /contact/<material>/true_wrench       | geometry_msgs/msg/WrenchStamped | force.z = F_n = kδ, force.x = F_t = σ0 z [N] (ground truth) |
| /contact/<material>/descriptor        | diagnostic_msgs/msg/DiagnosticStatus | name=<material>, values k, c_n, sigma0, mu, v_s, split, id (one message per material, at the start) |

Header stamps are the sample times: stamp = onset + t, frame_id ``contact``. The descriptor is
offered reliable + transient_local (depth 1), the streams reliable + volatile (depth 10).

Reading (`read_contact_bag`) accepts any bag with these topic names: the ones `write_contact_bag`
writes (``contact-estimator generate``) and the ones the recorder node writes (possibly only
measured_state + applied_force + descriptor, of one material, with arbitrary stamps). Per material,
measured_state, applied_force and descriptor are required; true_state is used when it covers the
samples. Times are t = stamp − stamp of the first kept measured sample.

Sample policy (documented choice):
- measured_state and applied_force samples are paired by identical header stamps; samples present
  on only one of the two topics are dropped, logged and counted (source['dropped']) in every mode
  (a live recording can miss the first message of a topic);
- NaN/Inf values, duplicate stamps and stamps going backwards (in bag order) are errors by
  default (``on_invalid='raise'``: ValueError naming topic, count and first stamp); with
  ``on_invalid='drop'`` those samples are dropped, logged and counted instead;
- JointState samples are matched by joint name (any order); a message without names is read in
  the documented order (delta, v, z) when it holds exactly three positions;
- true_state is used only when it covers every kept sample (else ignored, with a note).
"""
import hashlib
import json
import logging
import struct
from pathlib import Path
from typing import Dict, Iterable, List, Optional, Sequence, Tuple

import numpy as np

from .bag_reader import BagReader
from .bag_records import default_qos_profiles, latched_qos_profiles
from .bag_writer import BagWriter
from .dataset import ContactData, MaterialSeries
from .materials import Material

LOG = logging.getLogger(__name__)

NAMESPACE = '/contact'
FRAME_ID = 'contact'
STATE_NAMES = ('delta', 'v', 'z')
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
DESCRIPTOR_FIELDS = ('k', 'c_n', 'sigma0', 'mu', 'v_s', 'split', 'id')
DEFAULT_ONSET_NS = 1_700_000_000 * 10**9     # fixed epoch: generated bags are reproducible
CUSTOM_PREFIX = 'contact_estimator/'
ON_INVALID = ('raise', 'drop')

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


def topic_name(material: str, kind: str) -> str:
    if kind not in KINDS:
        raise ValueError(f'unknown contact topic kind {kind!r}; expected one of {list(KINDS)}')
    return f'{NAMESPACE}/{material}/{kind}'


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


# --- fast CDR decoding of the two fixed-layout stream types --------------------------------------
def _align(off: int, n: int) -> int:
    """Align absolute offset `off` to `n` (CDR alignment counts from after the 4-byte header)."""
    rel = off - 4
    return off + ((-rel) % n)


def _parse_header(buf, const: list) -> Tuple[int, int, str, int]:
    if len(buf) < 16 or buf[0] != 0 or buf[1] != 1:
        raise ValueError('not little-endian plain CDR (encapsulation 0x0001)')
    const.append((0, 2))
    sec, nsec, n = struct.unpack_from('<iII', buf, 4)
    off = 16
    if n < 1 or off + n > len(buf):
        raise ValueError('bad frame_id length')
    const.append((12, 16 + n))
    frame = bytes(buf[off:off + n - 1]).decode('utf-8')
    return sec, nsec, frame, off + n


def parse_joint_state(buf) -> dict:
    """One JointState from CDR bytes (tolerates rclpy's padding bytes and trailing bytes).

    Returns sec, nanosec, frame_id, name, position, velocity, effort and the byte layout
    (`const`: ranges that must equal across same-shaped messages; `fields`: float64 ranges).
    """
    const, fields = [], {}
    sec, nsec, frame, off = _parse_header(buf, const)
    off = _align(off, 4)
    (count,) = struct.unpack_from('<I', buf, off)
    const.append((off, off + 4))
    off += 4
    names = []
    for _ in range(count):
        off = _align(off, 4)
        (n,) = struct.unpack_from('<I', buf, off)
        if n < 1 or off + 4 + n > len(buf):
            raise ValueError('bad joint name length')
        const.append((off, off + 4 + n))
        names.append(bytes(buf[off + 4:off + 3 + n]).decode('utf-8'))
        off += 4 + n
    arrays = {}
    for key in ('position', 'velocity', 'effort'):
        off = _align(off, 4)
        (n,) = struct.unpack_from('<I', buf, off)
        const.append((off, off + 4))
        off += 4
        if n:
            off = _align(off, 8)
            if off + 8 * n > len(buf):
                raise ValueError(f'{key} array runs past the message end')
            arrays[key] = list(struct.unpack_from(f'<{n}d', buf, off))
            fields[key] = (off, n)
            off += 8 * n
        else:
            arrays[key] = []
    return {'sec': sec, 'nanosec': nsec, 'frame_id': frame, 'name': names, **arrays,
            'const': const, 'fields': fields}


def parse_wrench_stamped(buf) -> dict:
    """One WrenchStamped from CDR bytes: sec, nanosec, frame_id, force (3,), torque (3,)."""
    const = []
    sec, nsec, frame, off = _parse_header(buf, const)
    off = _align(off, 8)
    if off + 48 > len(buf):
        raise ValueError('wrench runs past the message end')
    values = struct.unpack_from('<6d', buf, off)
    return {'sec': sec, 'nanosec': nsec, 'frame_id': frame, 'force': list(values[:3]),
            'torque': list(values[3:]), 'const': const, 'fields': {'wrench': (off, 6)}}


def _batch_decode(datas: List[bytes], parse, field: str, width: int):
    """Decode same-typed messages: stamps (N,) int64 ns, values (N, width), per-message names.

    Messages of equal length whose meaningful non-numeric bytes (lengths, strings, counts) equal
    those of the group's first message are decoded at once from a (N, L) byte matrix; any other
    message is parsed on its own.
    """
    n = len(datas)
    stamps = np.zeros(n, np.int64)
    values = np.full((n, width), np.nan)
    names: List[Optional[tuple]] = [None] * n
    by_len: Dict[int, List[int]] = {}
    for i, d in enumerate(datas):
        by_len.setdefault(len(d), []).append(i)
    for length, idx in by_len.items():
        first = parse(datas[idx[0]])
        rest = idx
        if field in first['fields'] and first['fields'][field][1] == width and len(idx) > 1:
            mat = np.frombuffer(b''.join(datas[i] for i in idx), np.uint8).reshape(len(idx), length)
            cols = np.concatenate([np.arange(a, b) for a, b in first['const']])
            same = np.all(mat[:, cols] == mat[0, cols], axis=1)
            good = np.flatnonzero(same)
            sel = np.asarray(idx)[good]
            sub = mat[good]
            sec = np.ascontiguousarray(sub[:, 4:8]).view('<i4')[:, 0].astype(np.int64)
            nsec = np.ascontiguousarray(sub[:, 8:12]).view('<u4')[:, 0].astype(np.int64)
            stamps[sel] = sec * 10**9 + nsec
            off = first['fields'][field][0]
            values[sel] = np.ascontiguousarray(sub[:, off:off + 8 * width]).view('<f8')
            key = tuple(first.get('name', ()))
            for i in sel:
                names[i] = key
            rest = [idx[j] for j in np.flatnonzero(~same)]
        for i in rest:
            msg = parse(datas[i])
            stamps[i] = msg['sec'] * 10**9 + msg['nanosec']
            vals = msg['force'] + msg['torque'] if field == 'wrench' else msg[field]
            if len(vals) != width:
                raise ValueError(f'expected {width} {field} values, got {len(vals)}')
            values[i] = vals
            names[i] = tuple(msg.get('name', ()))
    return stamps, values, names


def decode_joint_states(datas: List[bytes], topic: str = 'JointState',
                        names: Sequence[str] = STATE_NAMES):
    """(stamps_ns (N,), values (N, len(names))) with columns ordered as `names`."""
    if not datas:
        return np.zeros(0, np.int64), np.zeros((0, len(names)))
    first = parse_joint_state(datas[0])
    width = len(first['position'])
    try:
        stamps, pos, msg_names = _batch_decode(datas, parse_joint_state, 'position', width)
    except (ValueError, struct.error) as exc:
        raise ValueError(f'{topic}: undecodable JointState message: {exc}') from None
    out = np.empty((len(datas), len(names)))
    groups: Dict[tuple, List[int]] = {}
    for i, key in enumerate(msg_names):
        groups.setdefault(key, []).append(i)
    for key, rows in groups.items():
        if not key and pos.shape[1] == len(names):
            key = tuple(names)      # unnamed joints: positions in the documented order
        missing = [n for n in names if n not in key]
        if missing:
            raise ValueError(f'{topic}: JointState names {list(key)} lack {missing} '
                             f'(expected name={list(names)})')
        rows = np.asarray(rows)
        out[rows] = pos[rows][:, [key.index(n) for n in names]]
    return stamps, out


class FixedLayoutEncoder:
    """Fast CDR encoding of a stamped fixed-shape message (JointState with fixed names,
    WrenchStamped): mcap_ros2's encoder serializes a template once, each message then patches
    the stamp and the float64 payload into a copy. Byte-identical to encoding every message with
    mcap_ros2 (test_bags checks it)."""

    _STAMP = struct.Struct('<iI')

    def __init__(self, encode, template_msg: dict, parse, field: str):
        self.template = bytes(encode(template_msg))
        layout = parse(self.template)
        self.offset, width = layout['fields'][field]
        self.width = width
        self._values = struct.Struct(f'<{width}d')

    def __call__(self, stamp_ns: int, values) -> bytes:
        sec, nsec = divmod(int(stamp_ns), 10**9)
        if not -2**31 <= sec < 2**31:
            raise ValueError(f'stamp {stamp_ns} ns does not fit a builtin_interfaces/Time')
        buf = bytearray(self.template)
        self._STAMP.pack_into(buf, 4, sec, nsec)
        self._values.pack_into(buf, self.offset, *values)
        return bytes(buf)


def joint_state_encoder(encode, names=STATE_NAMES) -> FixedLayoutEncoder:
    """FixedLayoutEncoder (stamp_ns, values) for JointState name=`names` from an mcap_ros2
    encoder (e.g. BagWriter.encoder(topic))."""
    return FixedLayoutEncoder(encode, joint_state_msg(0, [1.0] * len(names), names),
                              parse_joint_state, 'position')


def wrench_encoder(encode) -> FixedLayoutEncoder:
    """FixedLayoutEncoder (stamp_ns, (fx, fy, fz, tx, ty, tz)) for WrenchStamped."""
    return FixedLayoutEncoder(encode, wrench_msg(0, 1.0, 1.0), parse_wrench_stamped, 'wrench')


def decode_wrenches(datas: List[bytes], topic: str = 'WrenchStamped'):
    """(stamps_ns (N,), force (N, 3), torque (N, 3))."""
    if not datas:
        return np.zeros(0, np.int64), np.zeros((0, 3)), np.zeros((0, 3))
    try:
        stamps, vals, _ = _batch_decode(datas, parse_wrench_stamped, 'wrench', 6)
    except (ValueError, struct.error) as exc:
        raise ValueError(f'{topic}: undecodable WrenchStamped message: {exc}') from None
    return stamps, vals[:, :3], vals[:, 3:]


# --- writing ---------------------------------------------------------------------------------------
def write_contact_bag(path, data: ContactData, qos: Optional[Dict[str, List[dict]]] = None,
                      onset_ns: int = DEFAULT_ONSET_NS, include_truth: bool = True,
                      overwrite: bool = False, custom_data: Optional[Dict[str, str]] = None,
                      **writer_kwargs) -> Path:
    """Write `data` as a rosbag2 MCAP bag (directory, or bare file if `path` ends in .mcap).

    qos: {kind: offered QoS profiles} overrides (kinds as in KINDS). include_truth: also write
    true_state/true_wrench (when the series has a ground truth). Dataset information (the data's
    source: noise sigma/mode/seed, solver stats, material order) goes into metadata custom_data
    under 'contact_estimator/*' (JSON strings). Returns the bag path.
    """
    data.validate()
    if not data.series:
        raise ValueError('contact data holds no material series: nothing to write')
    qos = dict(qos or {})
    bad = [k for k in qos if k not in KINDS]
    if bad:
        raise ValueError(f'qos overrides for unknown kinds {bad}; expected some of {list(KINDS)}')
    custom = {CUSTOM_PREFIX + 'format': '1',
              CUSTOM_PREFIX + 'materials': json.dumps([m.name for m in data.materials]),
              CUSTOM_PREFIX + 'source': json.dumps(data.source, sort_keys=True, default=str)}
    if 'noise' in data.source:
        custom[CUSTOM_PREFIX + 'noise'] = json.dumps(data.source['noise'], sort_keys=True)
    custom.update(custom_data or {})
    events = []   # (stamp, material index, sample index)
    stamps = []
    for mi, s in enumerate(data.series):
        if len(s.t) and s.t[0] < 0:
            raise ValueError(f'{s.material.name}: sample times must be >= 0 (t[0]={s.t[0]})')
        st = int(onset_ns) + np.round(np.asarray(s.t, np.float64) * 1e9).astype(np.int64)
        if np.any(np.diff(st) <= 0):
            raise ValueError(f'{s.material.name}: sample times collide at ns resolution')
        stamps.append(st)
        events.append(np.stack([st, np.full(len(st), mi), np.arange(len(st))], axis=1))
    order = np.concatenate(events) if events else np.zeros((0, 3), np.int64)
    order = order[np.argsort(order[:, 0], kind='stable')]
    with BagWriter(path, overwrite=overwrite, custom_data=custom, **writer_kwargs) as bag:
        for s in data.series:
            name = s.material.name
            for kind in KINDS:
                if kind in ('true_state', 'true_wrench') and (not include_truth
                                                              or s.true_state is None):
                    continue
                bag.add_topic(topic_name(name, kind), KINDS[kind], qos.get(kind, qos_for(kind)))
        t0 = int(order[0, 0]) if len(order) else int(onset_ns)
        for s in data.series:
            bag.write(topic_name(s.material.name, 'descriptor'), descriptor_msg(s.material), t0)
        topics = [{kind: topic_name(s.material.name, kind) for kind in KINDS} for s in data.series]
        forces = []
        for s in data.series:
            if include_truth and s.true_state is not None:
                forces.append((s.material.k * s.true_state[:, 0],
                               s.material.sigma0 * s.true_state[:, 2]))
            else:
                forces.append(None)
        first = topics[0]
        enc_js = joint_state_encoder(bag.encoder(first['measured_state']))
        enc_w = wrench_encoder(bag.encoder(first['applied_force']))
        rows = []
        for mi, s in enumerate(data.series):
            zeros = np.zeros(len(s.t))
            applied = np.stack([zeros, zeros, s.f_ext, zeros, zeros, zeros], axis=1)
            truth = None
            if forces[mi] is not None:
                truth = (s.true_state.tolist(),
                         np.stack([forces[mi][1], zeros, forces[mi][0], zeros, zeros, zeros],
                                  axis=1).tolist())
            rows.append((s.measured.tolist(), applied.tolist(), truth))
        write = bag.write_raw
        for stamp, mi, i in order.tolist():
            tp = topics[mi]
            measured, applied, truth = rows[mi]
            write(tp['measured_state'], enc_js(stamp, measured[i]), stamp)
            write(tp['applied_force'], enc_w(stamp, applied[i]), stamp)
            if truth is not None:
                write(tp['true_state'], enc_js(stamp, truth[0][i]), stamp)
                write(tp['true_wrench'], enc_w(stamp, truth[1][i]), stamp)
    return Path(path)


# --- reading ---------------------------------------------------------------------------------------
def contact_layout(topics) -> Dict[str, Dict[str, object]]:
    """{material: {kind: TopicInfo}} of the contact topics among `topics` (name -> TopicInfo)."""
    out: Dict[str, Dict[str, object]] = {}
    for name, info in topics.items():
        parsed = parse_topic(name)
        if parsed:
            out.setdefault(parsed[0], {})[parsed[1]] = info
    return out


def _missing_error(bag: BagReader) -> ValueError:
    found = ', '.join(f'{n} [{t.type}]' for n, t in sorted(bag.topics.items())) or 'none'
    need = ', '.join(f'{NAMESPACE}/<material>/{k} [{KINDS[k]}]' for k in REQUIRED_KINDS)
    return ValueError(f'bag {bag.path} holds no contact stream: missing topics {need} '
                      f'(topics in the bag: {found})')


class _Drops:
    def __init__(self, on_invalid: str):
        self.on_invalid = on_invalid
        self.counts: Dict[str, Dict[str, int]] = {}

    def handle(self, material: str, topic: str, reason: str, bad: np.ndarray, stamps,
               always_drop: bool = False) -> None:
        n = int(np.sum(bad))
        if not n:
            return
        first = int(np.asarray(stamps)[np.flatnonzero(bad)[0]])
        text = (f'{topic}: {n} sample(s) with {reason} (first at stamp {first // 10**9}.'
                f'{first % 10**9:09d})')
        if self.on_invalid == 'raise' and not always_drop:
            raise ValueError(text)
        LOG.warning('%s: dropped', text)
        self.counts.setdefault(material, {})
        self.counts[material][reason] = self.counts[material].get(reason, 0) + n


def _order_bad(stamps: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """(duplicate, backwards) masks over stamps in bag order (first occurrence kept)."""
    n = len(stamps)
    dup = np.zeros(n, bool)
    back = np.zeros(n, bool)
    if n:
        running = np.maximum.accumulate(stamps)
        prev_max = np.concatenate([[np.iinfo(np.int64).min], running[:-1]])
        dup_or_back = stamps <= prev_max
        _, first_idx = np.unique(stamps, return_index=True)
        seen_before = np.ones(n, bool)
        seen_before[first_idx] = False
        dup = dup_or_back & seen_before
        back = dup_or_back & ~seen_before
    return dup, back


def _clean(material, topic, stamps, values, drops: _Drops):
    finite = np.all(np.isfinite(values), axis=1)
    drops.handle(material, topic, 'NaN/Inf values', ~finite, stamps)
    dup, back = _order_bad(stamps)
    drops.handle(material, topic, 'duplicate stamps', dup, stamps)
    drops.handle(material, topic, 'stamps going backwards', back & ~dup, stamps)
    keep = finite & ~dup & ~back
    return stamps[keep], values[keep]


def _sha256_files(paths: Sequence[Path]) -> Tuple[str, List[dict]]:
    total = hashlib.sha256()
    files = []
    for p in paths:
        h = hashlib.sha256()
        with open(p, 'rb') as f:
            for block in iter(lambda: f.read(1 << 20), b''):
                h.update(block)
                total.update(block)
        files.append({'name': p.name, 'sha256': h.hexdigest(), 'size': p.stat().st_size})
    return total.hexdigest(), files


def read_contact_bag(path, materials: Optional[Iterable[str]] = None,
                     on_invalid: str = 'raise') -> ContactData:
    """ContactData from a bag holding /contact/<material>/... topics (see module docstring).

    materials: names to read (default: every material with a contact stream in the bag).
    on_invalid: 'raise' (default) or 'drop' for NaN/Inf samples and duplicate/backwards stamps.
    source: kind 'bag', path, sha256 (of the MCAP files' bytes in order), files, noise/dataset
    info when the bag carries it (custom_data), dropped-sample counts, reader notes.
    """
    if on_invalid not in ON_INVALID:
        raise ValueError(f'on_invalid must be one of {ON_INVALID}, got {on_invalid!r}')
    bag = BagReader(path)
    layout = contact_layout(bag.topics)
    streams = {m: kinds for m, kinds in layout.items() if 'measured_state' in kinds
               or 'applied_force' in kinds}
    if not streams:
        raise _missing_error(bag)
    if materials is not None:
        wanted = list(materials)
        unknown = [m for m in wanted if m not in streams]
        if unknown:
            raise ValueError(f'bag {bag.path} holds no contact stream for materials {unknown}; '
                             f'it has {sorted(streams)}')
        streams = {m: streams[m] for m in wanted}
    for mat, kinds in streams.items():
        missing = [topic_name(mat, k) for k in REQUIRED_KINDS if k not in kinds]
        if 'descriptor' in kinds and kinds['descriptor'].count == 0:
            missing.append(topic_name(mat, 'descriptor') + ' (no message)')
        if missing:
            what = 'descriptor' if all('descriptor' in x for x in missing) else 'topics'
            raise ValueError(f'bag {bag.path}: material {mat!r} lacks its {what}: missing '
                             f'{", ".join(missing)}')
        for kind, info in kinds.items():
            if info.type != KINDS[kind]:
                raise ValueError(f'bag {bag.path}: topic {info.name} has type {info.type}, '
                                 f'expected {KINDS[kind]}')
    wanted_topics = [topic_name(m, k) for m, kinds in streams.items() for k in kinds
                     if k in ('measured_state', 'applied_force', 'true_state', 'descriptor')]
    raw: Dict[str, List[bytes]] = {t: [] for t in wanted_topics}
    for msg in bag.messages(wanted_topics):
        raw[msg.topic].append(msg.data)

    custom = bag.custom_data
    order = list(streams)
    if CUSTOM_PREFIX + 'materials' in custom:
        try:
            listed = json.loads(custom[CUSTOM_PREFIX + 'materials'])
            order = [m for m in listed if m in streams] + [m for m in streams if m not in listed]
        except (ValueError, TypeError):
            pass
    drops = _Drops(on_invalid)
    series = []
    onsets = {}
    notes = list(bag.notes)
    for mat in order:
        kinds = streams[mat]
        dtopic = topic_name(mat, 'descriptor')
        decoder = bag.decoder(dtopic)
        descs = [material_from_descriptor(decoder(d), dtopic) for d in raw[dtopic]]
        material = descs[0]
        if material.name != mat:
            raise ValueError(f'{dtopic}: descriptor names material {material.name!r}, '
                             f'not {mat!r}')
        if any(d != material for d in descs[1:]):
            raise ValueError(f'{dtopic}: conflicting descriptor messages for material {mat!r}')
        mtopic, ftopic = topic_name(mat, 'measured_state'), topic_name(mat, 'applied_force')
        ms, mv = decode_joint_states(raw[mtopic], mtopic)
        fs, fforce, _ = decode_wrenches(raw[ftopic], ftopic)
        ms, mv = _clean(mat, mtopic, ms, mv, drops)
        fs, fz = _clean(mat, ftopic, fs, fforce[:, 2:3], drops)
        common, mi, fi = np.intersect1d(ms, fs, assume_unique=True, return_indices=True)
        um = np.ones(len(ms), bool)
        um[mi] = False
        uf = np.ones(len(fs), bool)
        uf[fi] = False
        drops.handle(mat, mtopic, 'no applied_force sample at the same stamp', um, ms,
                     always_drop=True)
        drops.handle(mat, ftopic, 'no measured_state sample at the same stamp', uf, fs,
                     always_drop=True)
        if len(common) == 0:
            raise ValueError(f'bag {bag.path}: material {mat!r} has no measured_state sample '
                             'with an applied_force sample of the same stamp')
        measured, f_ext = mv[mi], fz[fi, 0]
        true_state = None
        ttopic = topic_name(mat, 'true_state')
        if raw.get(ttopic):
            ts, tv = decode_joint_states(raw[ttopic], ttopic)
            ts, tv = _clean(mat, ttopic, ts, tv, drops)
            _, ci, ti = np.intersect1d(common, ts, assume_unique=True, return_indices=True)
            if len(ci) == len(common):
                true_state = tv[ti]
            else:
                notes.append(f'{ttopic}: covers {len(ci)} of {len(common)} samples: ignored')
                LOG.warning('%s', notes[-1])
        onsets[mat] = int(common[0])
        t = (common - common[0]).astype(np.float64) / 1e9
        s = MaterialSeries(material, t, np.ascontiguousarray(measured), np.ascontiguousarray(f_ext),
                           None if true_state is None else np.ascontiguousarray(true_state))
        s.validate()
        series.append(s)
    sha, files = _sha256_files(bag.file_paths)
    source = {'kind': 'bag', 'path': str(Path(path).resolve()), 'sha256': sha, 'files': files,
              'onset_ns': onsets,
              'recovered': bag.recovered, 'notes': notes, 'dropped': drops.counts,
              'on_invalid': on_invalid, 'library': bag.library,
              'ros_distro': bag.metadata.ros_distro if bag.metadata else None}
    for key, label in (('noise', 'noise'), ('source', 'dataset')):
        text = custom.get(CUSTOM_PREFIX + key)
        if text:
            try:
                source[label] = json.loads(text)
            except ValueError:
                source[label] = text
    return ContactData(series, source)
