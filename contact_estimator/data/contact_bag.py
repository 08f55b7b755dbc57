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
import json
import logging
from pathlib import Path
from typing import Dict, Iterable, List, NamedTuple, Optional

import numpy as np

from contact_estimator.bags.cdr import FixedLayoutEncoder, parse_joint_state, parse_wrench_stamped
from contact_estimator.bags.reader import BagReader
from contact_estimator.bags.writer import BagWriter
from contact_estimator.data.contact_samples import ON_INVALID, Drops, TopicStream, clean_samples
from contact_estimator.data.series import ContactData, MaterialSeries
from contact_estimator.data.topics import (
    CUSTOM_PREFIX,
    DEFAULT_ONSET_NS,
    KINDS,
    NAMESPACE,
    REQUIRED_KINDS,
    descriptor_msg,
    joint_state_msg,
    material_from_descriptor,
    parse_topic,
    qos_for,
    topic_name,
    wrench_msg,
)
from contact_estimator.physics.lugre import CONE_EPSILON, STATE_NAMES
from contact_estimator.physics.materials import Material

LOG = logging.getLogger(__name__)



def joint_state_encoder(encode, names=STATE_NAMES) -> FixedLayoutEncoder:
    """FixedLayoutEncoder (stamp_ns, values) for JointState name=`names` from an mcap_ros2
    encoder (e.g. BagWriter.encoder(topic))."""
    return FixedLayoutEncoder(encode, joint_state_msg(0, [1.0] * len(names), names),
                              parse_joint_state, 'position')


def wrench_encoder(encode) -> FixedLayoutEncoder:
    """FixedLayoutEncoder (stamp_ns, (fx, fy, fz, tx, ty, tz)) for WrenchStamped."""
    return FixedLayoutEncoder(encode, wrench_msg(0, 1.0, 1.0), parse_wrench_stamped, 'wrench')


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
              CUSTOM_PREFIX + 'source': json.dumps(data.source, sort_keys=True, default=str),
              CUSTOM_PREFIX + 'physics': json.dumps({'mass': data.mass,
                                                     'cone_epsilon': data.cone_epsilon})}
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


def read_contact_bag(path, materials: Optional[Iterable[str]] = None,
                     on_invalid: str = 'raise', physics: Optional[dict] = None) -> ContactData:
    """ContactData from a bag holding /contact/<material>/... topics (see module docstring).

    materials: names to read (default: every material with a contact stream in the bag).
    on_invalid: 'raise' (default) or 'drop' for NaN/Inf samples and duplicate/backwards stamps.
    physics: {'mass', 'cone_epsilon'} of the data when the bag does not record them (bags written
    by `write_contact_bag` do; a robot's recording does not): the `physics` section of the resolved
    dataset config. source: kind 'bag', path, sha256 (of the MCAP files' bytes in order), files,
    noise/dataset info when the bag carries it (custom_data), dropped-sample counts, reader notes.
    """
    if on_invalid not in ON_INVALID:
        raise ValueError(f'on_invalid must be one of {ON_INVALID}, got {on_invalid!r}')
    bag = BagReader(path)
    streams = _contact_streams(bag, materials)
    decoders = {info.name: TopicStream(info.name, k, info.count)
                for m, kinds in streams.items() for k, info in kinds.items()
                if k in ('measured_state', 'applied_force', 'true_state', 'descriptor')}
    for msg in bag.messages(list(decoders)):
        decoders[msg.topic].add(msg.data)
    custom = bag.custom_data
    drops = Drops(on_invalid)
    notes = list(bag.notes)
    series = [_material_series(bag, mat, decoders, drops, notes)
              for mat in _material_order(streams, custom)]
    sha, files = bag.digest()
    source = {'kind': 'bag', 'path': str(Path(path).resolve()), 'sha256': sha, 'files': files,
              'onset_ns': {s.material.name: s.onset_ns for s in series},
              'recovered': bag.recovered, 'recovery': recovery_of(bag), 'notes': notes,
              'dropped': drops.counts, 'on_invalid': on_invalid, 'library': bag.library,
              'ros_distro': bag.metadata.ros_distro if bag.metadata else None}
    for key, label in (('noise', 'noise'), ('source', 'dataset'), ('physics', 'physics')):
        text = custom.get(CUSTOM_PREFIX + key)
        if text:
            try:
                source[label] = json.loads(text)
            except ValueError:
                source[label] = text
    phys = _data_physics(source.get('physics'), physics, notes)
    source['physics'] = phys
    return ContactData([s.series for s in series], source, mass=phys['mass'],
                       cone_epsilon=phys['cone_epsilon'])


def recovery_of(bag: BagReader) -> Optional[dict]:
    """What was recovered of a cut/killed recording: {files: [{name, messages, chunks_dropped,
    bytes_read, size}], messages, notes}; None for an intact bag."""
    if not bag.recovered:
        return None
    files = [{'name': f.path.name, 'messages': sum(f.counts.values()),
              'chunks_dropped': len(f.dropped_chunks), 'bytes_read': f.recovered_bytes,
              'size': f.size, 'scanned': not f.has_summary}
             for f in bag.files if not f.has_summary or f.dropped_chunks]
    return {'files': files, 'messages': sum(x['messages'] for x in files),
            'bag_messages': bag.message_count, 'notes': list(bag.notes)}


def partial_bag(source: dict) -> Optional[str]:
    """What makes the bag of `source` (read_contact_bag's) partial, or None when it is whole."""
    rec = source.get('recovery')
    if not rec:
        return None
    files = ', '.join(f"{f['name']}: {f['messages']} messages from {f['bytes_read']} of "
                      f"{f['size']} bytes" + (f", {f['chunks_dropped']} corrupt chunk(s) dropped"
                                              if f['chunks_dropped'] else '')
                      for f in rec['files'])
    return (f'bag {source.get("path")} is partial: recovered from a cut or killed recording '
            f'({files}; {rec["bag_messages"]} messages read in all)')


def _data_physics(recorded, given: Optional[dict], notes: List[str]) -> dict:
    """{'mass', 'cone_epsilon', 'from'}: what the bag recorded, else the caller's, else defaults."""
    out = {'mass': 1.0, 'cone_epsilon': CONE_EPSILON, 'from': 'default'}
    for origin, values in (('config', given), ('bag', recorded)):
        if isinstance(values, dict) and values.get('mass') is not None:
            out = {'mass': float(values['mass']),
                   'cone_epsilon': float(values.get('cone_epsilon', CONE_EPSILON)), 'from': origin}
    if isinstance(given, dict) and out['from'] == 'bag' and given.get('mass') is not None \
            and float(given['mass']) != out['mass']:
        notes.append(f'the bag records mass {out["mass"]:g} kg; the given {float(given["mass"]):g} '
                     'kg is not used')
    return out


def _contact_streams(bag: BagReader, materials: Optional[Iterable[str]]) -> Dict[str, dict]:
    """{material: {kind: TopicInfo}} of the bag's contact streams, checked (names the problem)."""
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
    return streams


def _material_order(streams: Dict[str, dict], custom: Dict[str, str]) -> List[str]:
    """The materials in the order the bag lists them (custom data), then any others."""
    order = list(streams)
    if CUSTOM_PREFIX + 'materials' in custom:
        try:
            listed = json.loads(custom[CUSTOM_PREFIX + 'materials'])
            order = [m for m in listed if m in streams] + [m for m in streams if m not in listed]
        except (ValueError, TypeError):
            pass
    return order


class _ReadSeries(NamedTuple):
    material: Material
    series: MaterialSeries
    onset_ns: int


def _descriptor_of(bag: BagReader, mat: str, decoders) -> Material:
    dtopic = topic_name(mat, 'descriptor')
    decoder = bag.decoder(dtopic)
    descs = [material_from_descriptor(decoder(d), dtopic) for d in decoders[dtopic].pending]
    material = descs[0]
    if material.name != mat:
        raise ValueError(f'{dtopic}: descriptor names material {material.name!r}, not {mat!r}')
    if any(d != material for d in descs[1:]):
        raise ValueError(f'{dtopic}: conflicting descriptor messages for material {mat!r}')
    return material


def _covering(common: np.ndarray, stamps: np.ndarray, values: np.ndarray):
    """(values at the stamps `common` or None when `stamps` lacks some, how many it has)."""
    if np.array_equal(common, stamps):
        return np.ascontiguousarray(values), len(common)
    _, ci, ti = np.intersect1d(common, stamps, assume_unique=True, return_indices=True)
    return (np.ascontiguousarray(values[ti]) if len(ci) == len(common) else None), len(ci)


def _material_series(bag: BagReader, mat: str, decoders, drops: Drops, notes: List[str]
                     ) -> _ReadSeries:
    """One material's series: measured_state and applied_force paired by stamp, cleaned; the
    ground truth when it covers every kept sample."""
    material = _descriptor_of(bag, mat, decoders)
    mtopic, ftopic = topic_name(mat, 'measured_state'), topic_name(mat, 'applied_force')
    ms, mv = clean_samples(mat, mtopic, *decoders[mtopic].arrays(), drops)
    fs, fz = clean_samples(mat, ftopic, *decoders[ftopic].arrays(), drops)
    if np.array_equal(ms, fs):      # the usual case: every sample on both topics, no copies
        common, mv, fz = ms, mv, fz[:, 0]
    else:
        common, mi, fi = np.intersect1d(ms, fs, assume_unique=True, return_indices=True)
        um = np.ones(len(ms), bool)
        um[mi] = False
        uf = np.ones(len(fs), bool)
        uf[fi] = False
        drops.handle(mat, mtopic, 'no applied_force sample at the same stamp', um, ms,
                     always_drop=True)
        drops.handle(mat, ftopic, 'no measured_state sample at the same stamp', uf, fs,
                     always_drop=True)
        mv, fz = mv[mi], fz[fi, 0]
    if len(common) == 0:
        raise ValueError(f'bag {bag.path}: material {mat!r} has no measured_state sample '
                         'with an applied_force sample of the same stamp')
    true_state = None
    ttopic = topic_name(mat, 'true_state')
    if ttopic in decoders and len(decoders[ttopic]):
        ts, tv = clean_samples(mat, ttopic, *decoders[ttopic].arrays(), drops)
        true_state, covered = _covering(common, ts, tv)
        if true_state is None:
            notes.append(f'{ttopic}: covers {covered} of {len(common)} samples: ignored')
            LOG.warning('%s', notes[-1])
    t = (common - common[0]).astype(np.float64) / 1e9
    s = MaterialSeries(material, t, np.ascontiguousarray(mv), np.ascontiguousarray(fz), true_state)
    s.validate()
    return _ReadSeries(material, s, int(common[0]))
