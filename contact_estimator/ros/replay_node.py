"""`replay` node (contact_replay): publishes a contact stream, synthetic or from any rosbag2 MCAP bag.

source:=synthetic  the physics (config/dataset.yaml: forcing, time grid, solver) for `materials`, with
                   measurement noise `noise_sigma` (seed `seed`); per material and sample it publishes
                   measured_state, true_state, applied_force, true_wrench, plus one latched descriptor,
                   every Δt/rate seconds.
source:=bag        every topic of `bag_path` (bag directory, split bags, or a bare .mcap) with its
                   recorded type and QoS, in log-time order, recorded timing scaled by `rate`; the stored
                   CDR bytes are published as they are. Topics whose type is not installed, or not CDR,
                   are skipped with a warning.
stamp_mode         keep:  header stamps as recorded (synthetic: onset + t with the fixed onset epoch
                          of generated bags, 1.7e9 s, so a synthetic stream equals the generated bag);
                   shift: every stamp moved by one constant so the stream starts now (intervals kept,
                          so `t = stamp - first stamp` stays the sample time at any rate);
                   now:   each message stamped with its publish time.
                   For raw bag data only messages whose first field is std_msgs/Header are re-stamped
                   (the 8 stamp bytes right after the CDR encapsulation header are patched).
"""
import fnmatch
import sys
import time
from functools import partial
from typing import Dict, Iterator, List, Optional, Tuple

from contact_estimator.bags.cdr import read_cdr_stamp, restamp_cdr
from contact_estimator.ros.node_runtime import (
    Param,
    check_executor,
    declare_params,
    executor_param,
    run_node,
)

NODE_NAME = 'contact_replay'
STAMP_MODES = ('keep', 'shift', 'now')
PARAMS = [
    Param('source', 'synthetic', 'str', "'synthetic' (physics) or 'bag' (rosbag2 MCAP at bag_path)"),
    Param('rate', 1.0, 'float', 'playback speed factor (> 0): period = Δt/rate, bag timing / rate'),
    Param('loop', False, 'bool', 'start over at the end (with stamp_mode shift the stamps keep increasing)'),
    Param('stamp_mode', 'keep', 'str', 'header stamps: keep | shift (start now, intervals kept) | now'),
    Param('materials', ['material_3'], 'str[]', 'synthetic: material names from config/materials.yaml'),
    Param('noise_sigma', 0.01, 'float', 'synthetic: measurement noise level (dataset.yaml noise.mode)'),
    Param('noise_mode', '', 'str', "synthetic: 'relative' | 'absolute' ('' = dataset.yaml)"),
    Param('seed', 0, 'int', 'synthetic: noise seed'),
    Param('dataset_config', 'dataset', 'str', 'synthetic: dataset config (name under config/ or path)'),
    Param('t_end', 0.0, 'float', 'synthetic: end time [s] (0 = dataset config time.t_end)'),
    Param('frame_id', 'contact', 'str', 'synthetic: header frame_id'),
    Param('topic_prefix', '/contact', 'str', 'synthetic: topics are <prefix>/<material>/<kind>'),
    Param('bag_path', '', 'str', 'bag: bag directory or .mcap file'),
    Param('include_topics', [], 'str[]', 'only these topics (exact names or fnmatch patterns; [] = all)'),
    Param('exclude_topics', [], 'str[]', 'skip these topics (exact names or fnmatch patterns)'),
    Param('remap', [], 'str[]', "publish topic FROM as TO: entries 'FROM:=TO'"),
    Param('qos_depth', 1000, 'int', 'publisher history depth (KEEP_LAST)'),
    Param('wait_for_subscribers', [], 'str[]',
          "before starting, wait until topics have subscribers: 'TOPIC=N' or '*=N' (every topic)"),
    Param('wait_timeout', 10.0, 'float', 'give up waiting for subscribers after this many s (then start)'),
    Param('settle_time', 0.5, 'float',
          's to wait after wait_for_subscribers is met: a writer can see a reader matched before the '
          'reader has matched the writer, and reliable samples sent in that gap are lost'),
    Param('exit_when_done', True, 'bool', 'exit (rc 0) when the stream ends (not with loop)'),
    Param('linger', 1.0, 'float', 's to keep publishers alive after the last message before exiting'),
    Param('progress_period', 2.0, 'float', 'log progress every this many s (0 = never)'),
    executor_param(),
]
HELP = __doc__.split('\n\n')[0]


class Event:
    """One message to publish: at `offset_ns` of recorded time after the stream start."""
    __slots__ = ('offset_ns', 'topic', 'payload', 'stamp_ns')

    def __init__(self, offset_ns: int, topic: str, payload, stamp_ns: Optional[int]):
        self.offset_ns, self.topic, self.payload, self.stamp_ns = offset_ns, topic, payload, stamp_ns


# ---------------------------------------------------------------- sources (ROS-free)
class SyntheticSource:
    """Contact streams of `materials` from the physics, as message objects (built lazily)."""

    def __init__(self, materials: List[str], noise_sigma: float, noise_mode: str, seed: int,
                 dataset_config: str, t_end: float, frame_id: str, prefix: str):
        from contact_estimator.config import deep_update, load_yaml
        from contact_estimator.data.synthetic import synthetic_contact_data
        from contact_estimator.physics.materials import load_materials, lookup
        if not materials:
            raise ValueError('parameter materials is empty: name at least one material')
        cfg = load_yaml(dataset_config)
        if t_end > 0:
            cfg = deep_update(cfg, {'time': {'t_end': float(t_end)}})
        table = load_materials()
        mats = []
        for name in materials:
            try:
                mats.append(lookup(table, name))
            except KeyError as exc:
                raise ValueError(str(exc.args[0])) from None
        if noise_sigma < 0:
            raise ValueError(f'noise_sigma must be >= 0, got {noise_sigma}')
        self.data = synthetic_contact_data(mats, cfg, noise_sigma=noise_sigma,
                                           noise_mode=noise_mode or None, seed=seed)
        self.frame_id, self.prefix = frame_id, prefix
        from contact_estimator.ros.messages import KINDS, contact_topic
        self.topics = {contact_topic(m.name, kind, prefix): type_name
                       for m in mats for kind, type_name in KINDS.items()}
        self.latched = {contact_topic(m.name, 'descriptor', prefix) for m in mats}
        self.dt = float(cfg.get('time', {}).get('dt', 0.01))
        series0 = self.data.series[0]
        self.duration_ns = int(round((series0.t[-1] - series0.t[0]) * 1e9))
        self.count = sum(4 * len(s.t) for s in self.data.series)

    def qos(self, topic: str) -> Dict[str, str]:
        return {'reliability': 'reliable',
                'durability': 'transient_local' if topic in self.latched else 'volatile'}

    def latched_messages(self) -> List[Tuple[str, object]]:
        from contact_estimator.ros.messages import contact_topic, descriptor_status
        return [(contact_topic(s.material.name, 'descriptor', self.prefix),
                 descriptor_status(s.material)) for s in self.data.series]

    def events(self) -> Iterator[Event]:
        from contact_estimator.data.topics import DEFAULT_ONSET_NS
        from contact_estimator.physics.lugre import contact_forces
        from contact_estimator.ros.messages import (
            contact_topic,
            joint_state,
            seconds_to_ns,
            wrench_stamped,
        )
        n = len(self.data.series[0].t)
        t0 = self.data.series[0].t[0]
        for i in range(n):
            for s in self.data.series:
                m = s.material
                stamp = DEFAULT_ONSET_NS + seconds_to_ns(s.t[i])
                offset = seconds_to_ns(s.t[i] - t0)
                f_n, f_t = contact_forces(s.true_state[i], m.k, m.sigma0)
                fid = self.frame_id
                for kind, build in (
                        ('measured_state', partial(joint_state, stamp, s.measured[i], fid)),
                        ('true_state', partial(joint_state, stamp, s.true_state[i], fid)),
                        ('applied_force', partial(wrench_stamped, stamp, s.f_ext[i], 0.0, fid)),
                        ('true_wrench', partial(wrench_stamped, stamp, f_n, f_t, fid))):
                    yield Event(offset, contact_topic(m.name, kind, self.prefix), build, stamp)


def topic_selected(topic: str, include: List[str], exclude: List[str]) -> bool:
    def match(patterns):
        return any(topic == p or fnmatch.fnmatchcase(topic, p) for p in patterns)
    return (not include or match(include)) and not match(exclude)


def parse_remap(entries: List[str]) -> Dict[str, str]:
    out = {}
    for entry in entries:
        if ':=' not in entry:
            raise ValueError(f"remap entry {entry!r} must be 'FROM:=TO'")
        src, dst = entry.split(':=', 1)
        if not src or not dst:
            raise ValueError(f"remap entry {entry!r} must be 'FROM:=TO'")
        out[src] = dst
    return out


class BagSource:
    """Raw CDR messages of a rosbag2 MCAP bag (log-time order), filtered by topic."""

    def __init__(self, path: str, include: List[str], exclude: List[str], logger=None):
        from contact_estimator.bags.reader import BagReader
        from contact_estimator.ros.messages import message_class
        if not path:
            raise ValueError('source is bag but parameter bag_path is empty')
        self.reader = BagReader(path)
        self.path = path
        self.topics: Dict[str, str] = {}
        self.skipped: Dict[str, str] = {}
        self.header_first: Dict[str, bool] = {}
        self._qos: Dict[str, dict] = {}
        for name, info in sorted(self.reader.topics.items()):
            if not topic_selected(name, include, exclude):
                continue
            fmt = getattr(info, 'serialization_format', 'cdr') or 'cdr'
            if fmt != 'cdr':
                self.skipped[name] = f'serialization format {fmt!r} is not cdr'
                continue
            try:
                cls = message_class(info.type)
            except (ImportError, ValueError) as exc:
                self.skipped[name] = str(exc)
                continue
            self.topics[name] = info.type
            fields = list(cls.get_fields_and_field_types().items())
            self.header_first[name] = bool(fields) and fields[0][1] == 'std_msgs/Header'
            profiles = getattr(info, 'offered_qos_profiles', None) or []
            self._qos[name] = profiles[0] if profiles else {}
        self.latched = {t for t, q in self._qos.items() if _qos_value(q, 'durability') == 'transient_local'}
        self.count = sum(self.reader.topics[t].count for t in self.topics)

    def qos(self, topic: str) -> Dict[str, str]:
        q = self._qos.get(topic, {})
        return {'reliability': _qos_value(q, 'reliability') or 'reliable',
                'durability': _qos_value(q, 'durability') or 'volatile'}

    def latched_messages(self):
        return []

    def events(self) -> Iterator[Event]:
        first = None
        topics = list(self.topics)
        if not topics:
            return
        for raw in self.reader.messages(topics):
            if first is None:
                first = raw.log_time_ns
            yield Event(raw.log_time_ns - first, raw.topic, raw.data, None)


_RELIABILITY = {0: 'system_default', 1: 'reliable', 2: 'best_effort', 3: 'unknown', 4: 'best_available'}
_DURABILITY = {0: 'system_default', 1: 'transient_local', 2: 'volatile', 3: 'unknown', 4: 'best_available'}


def _qos_value(profile: dict, key: str) -> Optional[str]:
    """'reliable'/'best_effort' or 'transient_local'/'volatile' from a QoS dict (ints or names)."""
    if not isinstance(profile, dict) or key not in profile:
        return None
    value = profile[key]
    if isinstance(value, int) or (isinstance(value, str) and value.isdigit()):
        value = (_RELIABILITY if key == 'reliability' else _DURABILITY).get(int(value), 'unknown')
    value = str(value).lower()
    if value in ('reliable', 'best_effort', 'transient_local', 'volatile'):
        return value
    return None






# ---------------------------------------------------------------- node
def make_qos(depth: int, reliability: str, durability: str):
    from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=depth,
                      reliability=(ReliabilityPolicy.BEST_EFFORT if reliability == 'best_effort'
                                   else ReliabilityPolicy.RELIABLE),
                      durability=(DurabilityPolicy.TRANSIENT_LOCAL if durability == 'transient_local'
                                  else DurabilityPolicy.VOLATILE))


def _build_node_class():
    from rclpy.node import Node

    from contact_estimator.ros.messages import message_class, ns_to_stamp

    class ContactReplay(Node):
        """Publishes the events of a source on time (a timer publishes everything that is due)."""

        def __init__(self, context=None):
            super().__init__(NODE_NAME, context=context)
            self.p = p = declare_params(self, PARAMS)
            self.executor_kind = check_executor(p['executor'])
            self.done = False
            self.exit_code = 0
            if p['rate'] <= 0:
                raise ValueError(f'parameter rate must be > 0, got {p["rate"]}')
            if p['stamp_mode'] not in STAMP_MODES:
                raise ValueError(f'parameter stamp_mode must be one of {STAMP_MODES}, got {p["stamp_mode"]!r}')
            if p['qos_depth'] < 1:
                raise ValueError(f'parameter qos_depth must be >= 1, got {p["qos_depth"]}')
            self.remap = parse_remap(p['remap'])
            if p['source'] == 'synthetic':
                self.source = SyntheticSource(p['materials'], p['noise_sigma'], p['noise_mode'], p['seed'],
                                              p['dataset_config'], p['t_end'], p['frame_id'],
                                              p['topic_prefix'])
                self.source.topics = {t: ty for t, ty in self.source.topics.items()
                                      if topic_selected(t, p['include_topics'], p['exclude_topics'])}
                tick = min(self.source.dt / p['rate'], 0.01)
            elif p['source'] == 'bag':
                self.source = BagSource(p['bag_path'], p['include_topics'], p['exclude_topics'])
                for topic, reason in self.source.skipped.items():
                    self.get_logger().warning(f'skipping topic {topic}: {reason}')
                tick = 0.002
            else:
                raise ValueError(f"parameter source must be 'synthetic' or 'bag', got {p['source']!r}")
            if not self.source.topics:
                raise ValueError('nothing to publish: no topic left after include/exclude/type checks')
            self.pubs = {}
            for topic, type_name in sorted(self.source.topics.items()):
                q = self.source.qos(topic)
                depth = 1 if q['durability'] == 'transient_local' and p['source'] == 'synthetic' \
                    else p['qos_depth']
                self.pubs[topic] = self.create_publisher(
                    message_class(type_name), self.remap.get(topic, topic),
                    make_qos(depth, q['reliability'], q['durability']))
            for topic, msg in self.source.latched_messages():
                if topic in self.pubs:
                    self.pubs[topic].publish(msg)
            self.wait_rules = self._parse_wait(p['wait_for_subscribers'])
            self.wait_deadline = time.monotonic() + p['wait_timeout']
            self.ready_at = None
            self.published = 0
            self.loops = 0
            self.started = None
            self.events = None
            self.pending = None
            self.finished_at = None
            self.stamp_offset = 0
            self.last_progress = time.monotonic()
            self.timer = self.create_timer(tick, self.on_tick)
            self.get_logger().info(
                f'replay source={p["source"]} topics={len(self.pubs)} messages={self.source.count} '
                f'rate={p["rate"]} stamp_mode={p["stamp_mode"]} loop={p["loop"]}')

        def _parse_wait(self, entries):
            rules = []
            for entry in entries:
                topic, sep, n = entry.rpartition('=')
                if not sep or not n.isdigit():
                    raise ValueError(f"wait_for_subscribers entry {entry!r} must be 'TOPIC=N' or '*=N'")
                rules.append((topic, int(n)))
            return rules

        def _subscribers_ready(self) -> bool:
            for topic, n in self.wait_rules:
                pubs = self.pubs.values() if topic == '*' else [
                    pub for t, pub in self.pubs.items() if t == topic or self.remap.get(t) == topic]
                if topic != '*' and not pubs:
                    raise ValueError(f'wait_for_subscribers names {topic!r}, which is not published')
                if any(pub.get_subscription_count() < n for pub in pubs):
                    return False
            return True

        def on_tick(self):
            """Publish everything that is due; start, loop and finish the stream."""
            now = time.monotonic()
            if self.started is None:
                if not self._subscribers_ready():
                    if now < self.wait_deadline:
                        return
                    self.get_logger().warning('wait_for_subscribers timed out; starting anyway')
                elif self.wait_rules:
                    self.ready_at = now if self.ready_at is None else self.ready_at
                    if now - self.ready_at < self.p['settle_time']:
                        return
                self._start_pass(now)
            if self.finished_at is not None:
                if now - self.finished_at >= self.p['linger'] and self.p['exit_when_done']:
                    self.done = True
                return
            due_ns = int((now - self.started) * self.p['rate'] * 1e9)
            while True:
                if self.pending is None:
                    self.pending = next(self.events, None)
                    if self.pending is None:
                        self._end_of_pass(now)
                        return
                if self.pending.offset_ns > due_ns:
                    break
                self._publish(self.pending)
                self.pending = None
            if self.p['progress_period'] > 0 and now - self.last_progress >= self.p['progress_period']:
                self.last_progress = now
                self.get_logger().info(f'published {self.published}/{self.source.count * (self.loops + 1)}')

        def _start_pass(self, now):
            self.started = now
            self.events = iter(self.source.events())
            self.pass_first_offset = None

        def _end_of_pass(self, now):
            self.loops += 1
            if self.p['loop']:
                # Next pass starts one sample period (or 1 ms) after this one's last message.
                span = getattr(self, 'last_offset_ns', 0)
                gap = int(getattr(self.source, 'dt', 0.001) * 1e9)
                self.stamp_offset += span + gap
                self._start_pass(now + gap * 1e-9 / self.p['rate'])
                return
            self.finished_at = now
            self.get_logger().info(f'replay finished: {self.published} messages published')

        def _publish(self, ev: Event):
            mode = self.p['stamp_mode']
            self.last_offset_ns = ev.offset_ns
            payload = ev.payload
            if isinstance(payload, bytes):
                if mode != 'keep' and self.source.header_first.get(ev.topic):
                    if mode == 'now':
                        new_stamp = self.get_clock().now().nanoseconds
                    else:
                        orig = read_cdr_stamp(payload)
                        new_stamp = None if orig is None else self._shifted(orig)
                    patched = None if new_stamp is None else restamp_cdr(payload, new_stamp)
                    if patched is not None:
                        payload = patched
            else:
                payload = payload()
                if mode == 'now':
                    ns_to_stamp(self.get_clock().now().nanoseconds, payload.header.stamp)
                elif mode == 'shift':
                    ns_to_stamp(self._shifted(ev.stamp_ns), payload.header.stamp)
            self.pubs[ev.topic].publish(payload)
            self.published += 1

        def _shifted(self, stamp_ns: int) -> int:
            """stamp + (constant chosen at the first shifted message) + loop offset."""
            if not hasattr(self, '_shift'):
                self._shift = self.get_clock().now().nanoseconds - stamp_ns
            return stamp_ns + self._shift + self.stamp_offset

    return ContactReplay


def main(argv=None) -> int:
    return run_node(lambda ctx: _build_node_class()(context=ctx), argv, prog='replay', node_name=NODE_NAME,
                    description=__doc__.strip(), params=PARAMS, params_file='config/replay.yaml')


if __name__ == '__main__':
    sys.exit(main())
