"""What the replay node publishes, without rclpy: a synthetic contact stream or the messages of a bag.

A source has `topics` ({topic: type}), `count` (messages per pass), `topic_count(topic)` (messages of
one topic per pass), `qos(topic)` (reliability and
durability names), `latched_messages()` (sent once at start), `header_first` ({topic: bool}: the
message starts with a std_msgs/Header, so raw CDR can be re-stamped), `start_ns` (the recorded time of
the stream start: synthetic, the first stamp; bag, the first selected message's log time; /clock
counts from it) and `events()`: the messages in publishing order as `Event`s, each at `offset_ns` of
recorded time after the stream start.
"""
from functools import partial
from typing import Dict, Iterator, List, Optional, Sequence, Tuple

from contact_estimator.bags.metadata import POLICIES
from contact_estimator.bags.reader import BagReader
from contact_estimator.config import load_config
from contact_estimator.data.synthetic import synthetic_contact_data
from contact_estimator.data.topics import DEFAULT_ONSET_NS, KINDS, topic_name
from contact_estimator.physics.lugre import contact_forces
from contact_estimator.physics.materials import load_materials, lookup
from contact_estimator.ros.messages import (
    descriptor_status,
    joint_state,
    message_class,
    seconds_to_ns,
    wrench_stamped,
)
from contact_estimator.ros.topic_filter import topic_selected

RELIABILITIES = ('reliable', 'best_effort')
DURABILITIES = ('transient_local', 'volatile')


class Event:
    """One message to publish: at `offset_ns` of recorded time after the stream start."""
    __slots__ = ('offset_ns', 'topic', 'payload', 'stamp_ns')

    def __init__(self, offset_ns: int, topic: str, payload, stamp_ns: Optional[int]):
        self.offset_ns, self.topic, self.payload, self.stamp_ns = offset_ns, topic, payload, stamp_ns


def offered_policy(profile: dict, key: str, choices: Sequence[str], default: str) -> str:
    """The `key` policy name ('reliability' or 'durability') of a recorded QoS profile, if it is one
    of `choices` (integers of old metadata translated with bags.metadata.POLICIES), else `default`."""
    value = profile.get(key) if isinstance(profile, dict) else None
    if isinstance(value, int) and not isinstance(value, bool):
        value = POLICIES[key].get(value)
    value = str(value).lower() if value is not None else None
    return value if value in choices else default


class SyntheticSource:
    """Contact streams of `materials` from the physics, as message objects (built lazily)."""

    def __init__(self, materials: List[str], noise_sigma: float, noise_mode: str, seed: int,
                 dataset_config: str, t_end: float, frame_id: str, prefix: str):
        if not materials:
            raise ValueError('parameter materials is empty: name at least one material')
        cfg = load_config('dataset', dataset_config,
                          overrides={'time': {'t_end': float(t_end)}} if t_end > 0 else None)
        table = load_materials()
        try:
            mats = [lookup(table, name) for name in materials]
        except KeyError as exc:
            raise ValueError(str(exc.args[0])) from None
        if noise_sigma < 0:
            raise ValueError(f'noise_sigma must be >= 0, got {noise_sigma}')
        self.data = synthetic_contact_data(mats, cfg, noise_sigma=noise_sigma,
                                           noise_mode=noise_mode or None, seed=seed)
        self.frame_id, self.prefix = frame_id, prefix
        self.topics = {topic_name(m.name, kind, prefix): type_name
                       for m in mats for kind, type_name in KINDS.items()}
        self.latched = {topic_name(m.name, 'descriptor', prefix) for m in mats}
        self.header_first: Dict[str, bool] = {}   # payloads are message objects, stamped directly
        self.dt = float(cfg.get('time', {}).get('dt', 0.01))
        self.count = sum(4 * len(s.t) for s in self.data.series)
        self.start_ns = DEFAULT_ONSET_NS + seconds_to_ns(self.data.series[0].t[0])

    def topic_count(self, topic: str) -> int:
        return 1 if topic in self.latched else len(self.data.series[0].t)

    def select(self, include: Sequence[str], exclude: Sequence[str]) -> None:
        self.topics = {t: ty for t, ty in self.topics.items() if topic_selected(t, include, exclude)}

    def qos(self, topic: str) -> Dict[str, str]:
        return {'reliability': 'reliable',
                'durability': 'transient_local' if topic in self.latched else 'volatile'}

    def latched_messages(self) -> List[Tuple[str, object]]:
        return [(topic_name(s.material.name, 'descriptor', self.prefix), descriptor_status(s.material))
                for s in self.data.series]

    def events(self) -> Iterator[Event]:
        n = len(self.data.series[0].t)
        t0 = self.data.series[0].t[0]
        fid = self.frame_id
        for i in range(n):
            for s in self.data.series:
                m = s.material
                stamp = DEFAULT_ONSET_NS + seconds_to_ns(s.t[i])
                offset = seconds_to_ns(s.t[i] - t0)
                f_n, f_t = contact_forces(s.true_state[i], m.k, m.sigma0)
                for kind, build in (
                        ('measured_state', partial(joint_state, stamp, s.measured[i], fid)),
                        ('true_state', partial(joint_state, stamp, s.true_state[i], fid)),
                        ('applied_force', partial(wrench_stamped, stamp, s.f_ext[i], 0.0, fid)),
                        ('true_wrench', partial(wrench_stamped, stamp, f_n, f_t, fid))):
                    yield Event(offset, topic_name(m.name, kind, self.prefix), build, stamp)


class BagSource:
    """Raw CDR messages of a rosbag2 MCAP bag (log-time order), filtered by topic."""

    def __init__(self, path: str, include: Sequence[str], exclude: Sequence[str]):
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
        self.count = sum(self.reader.topics[t].count for t in self.topics)
        self.start_ns = self._first_log_time()

    def _first_log_time(self) -> int:
        if not self.topics:
            return 0
        messages = self.reader.messages(list(self.topics))
        try:
            first = next(messages, None)
        finally:
            getattr(messages, "close", lambda: None)()
        return first.log_time_ns if first is not None else 0

    def topic_count(self, topic: str) -> int:
        return int(self.reader.topics[topic].count)

    def select(self, include: Sequence[str], exclude: Sequence[str]) -> None:
        """Filtering happened when the bag was opened."""

    def qos(self, topic: str) -> Dict[str, str]:
        q = self._qos.get(topic, {})
        return {'reliability': offered_policy(q, 'reliability', RELIABILITIES, 'reliable'),
                'durability': offered_policy(q, 'durability', DURABILITIES, 'volatile')}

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
