"""rosbag2 bag metadata (``metadata.yaml``) and QoS profile records (ROS-free).

Writing follows rosbag2 Jazzy (metadata version 9, rosbag2_storage's yaml.hpp field order):

    rosbag2_bagfile_information:
      version: 9
      storage_identifier: mcap
      duration: {nanoseconds: N}
      starting_time: {nanoseconds_since_epoch: N}
      message_count: N
      topics_with_message_count:
        - topic_metadata: {name, type, serialization_format,
                           offered_qos_profiles: [ {history: keep_last, depth, ...} ],
                           type_description_hash: RIHS01_...}
          message_count: N
      compression_format: ''
      compression_mode: ''
      relative_file_paths: [<name>_0.mcap, ...]
      files: [{path, starting_time: {nanoseconds_since_epoch}, duration: {nanoseconds}, message_count}]
      custom_data: {str: str}
      ros_distro: jazzy

In version 9 ``offered_qos_profiles`` is a YAML sequence with policy names (``keep_last``,
``reliable``, ...); versions 4..8 store it as a string holding a YAML list with integer policies
(as in shared/real_bags/talker_metadata.yaml). Both are read; QoS profiles are always returned as
lists of dicts with policy names. The MCAP channel metadata ``offered_qos_profiles`` is always a
string (`dump_qos_profiles`), as rosbag2's ``serialize_rclcpp_qos_vector`` writes it.
"""
import copy
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Dict, List, Optional, Sequence, Union

import yaml

METADATA_FILE = 'metadata.yaml'
METADATA_VERSION = 9
ROS_DISTRO = 'jazzy'

# rmw enums: integer values (metadata v4..v8) <-> names (v9, rmw_qos_*_policy_to_str)
HISTORY = {0: 'system_default', 1: 'keep_last', 2: 'keep_all', 3: 'unknown'}
RELIABILITY = {0: 'system_default', 1: 'reliable', 2: 'best_effort', 3: 'unknown',
               4: 'best_available'}
DURABILITY = {0: 'system_default', 1: 'transient_local', 2: 'volatile', 3: 'unknown',
              4: 'best_available'}
LIVELINESS = {0: 'system_default', 1: 'automatic', 2: 'manual_by_node', 3: 'manual_by_topic',
              4: 'unknown', 5: 'best_available'}
POLICIES = {'history': HISTORY, 'reliability': RELIABILITY, 'durability': DURABILITY,
            'liveliness': LIVELINESS}
DURATION_KEYS = ('deadline', 'lifespan', 'liveliness_lease_duration')
QOS_KEYS = ('history', 'depth', 'reliability', 'durability', 'deadline', 'lifespan', 'liveliness',
            'liveliness_lease_duration', 'avoid_ros_namespace_conventions')
# RMW_DURATION_INFINITE as rosbag2 Jazzy records an endpoint's "no deadline/lifespan" offer
INFINITE = {'sec': 9223372036, 'nsec': 854775807}


_Loader = getattr(yaml, 'CSafeLoader', yaml.SafeLoader)     # libyaml when available
_Dumper = getattr(yaml, 'CSafeDumper', yaml.SafeDumper)


def _load(text: str):
    return yaml.load(text, Loader=_Loader)  # noqa: S506 - a safe loader


class MetadataError(ValueError):
    """metadata.yaml is missing fields or malformed."""


def qos_profile(history: str = 'keep_last', depth: int = 10, reliability: str = 'reliable',
                durability: str = 'volatile', deadline: Optional[dict] = None,
                lifespan: Optional[dict] = None, liveliness: str = 'automatic',
                liveliness_lease_duration: Optional[dict] = None,
                avoid_ros_namespace_conventions: bool = False) -> dict:
    """One offered QoS profile in rosbag2's record form (durations default to infinite)."""
    prof = {'history': history, 'depth': int(depth), 'reliability': reliability,
            'durability': durability, 'deadline': dict(deadline or INFINITE),
            'lifespan': dict(lifespan or INFINITE), 'liveliness': liveliness,
            'liveliness_lease_duration': dict(liveliness_lease_duration or INFINITE),
            'avoid_ros_namespace_conventions': bool(avoid_ros_namespace_conventions)}
    return normalize_qos(prof)


def default_qos_profiles() -> List[dict]:
    """What an rclpy publisher with QoS depth 10 (reliable, volatile) offers."""
    return [qos_profile()]


def latched_qos_profiles(depth: int = 1) -> List[dict]:
    """Reliable + transient_local (a 'latched' topic such as the material descriptor)."""
    return [qos_profile(depth=depth, durability='transient_local')]


def normalize_qos(profile: dict) -> dict:
    """A QoS dict with policy names (ints of metadata v4..v8 translated) in rosbag2 key order."""
    missing = [k for k in QOS_KEYS if k not in profile]
    if missing:
        raise MetadataError(f'QoS profile {profile!r} lacks {missing}')
    out = {}
    for key in QOS_KEYS:
        value = profile[key]
        if key in POLICIES:
            table = POLICIES[key]
            if isinstance(value, bool) or not isinstance(value, (int, str)):
                raise MetadataError(f'QoS {key}: unexpected value {value!r}')
            if isinstance(value, int):
                value = table.get(value, 'unknown')
            else:
                value = value.lower()
                if value not in table.values():
                    raise MetadataError(f'QoS {key}: unknown policy {value!r}; '
                                        f'expected one of {sorted(set(table.values()))}')
        elif key in DURATION_KEYS:
            if not isinstance(value, dict) or 'sec' not in value or 'nsec' not in value:
                raise MetadataError(f'QoS {key}: expected {{sec, nsec}}, got {value!r}')
            value = {'sec': int(value['sec']), 'nsec': int(value['nsec'])}
        elif key == 'depth':
            value = int(value)
        else:
            value = bool(value)
        out[key] = value
    return out


def parse_qos_profiles(value: Union[str, Sequence[dict], None]) -> List[dict]:
    """Offered QoS profiles from metadata/channel form (YAML string or list) to list of dicts."""
    if value is None or value == '':
        return []
    if isinstance(value, str):
        return copy.deepcopy(_parse_qos_text(value))
    if not isinstance(value, list):
        raise MetadataError(f'offered_qos_profiles must be a list, got {type(value).__name__}')
    return [normalize_qos(p) for p in value]


@lru_cache(maxsize=256)
def _parse_qos_text(text: str) -> List[dict]:
    try:
        value = _load(text)
    except yaml.YAMLError as exc:
        raise MetadataError(f'offered_qos_profiles is not valid YAML: {exc}') from None
    if value is None:
        return []
    if not isinstance(value, list):
        raise MetadataError(f'offered_qos_profiles must be a list, got {type(value).__name__}')
    return [normalize_qos(p) for p in value]


def _yaml_scalar(value) -> str:
    if isinstance(value, bool):
        return 'true' if value else 'false'
    return str(value)


def dump_qos_profiles(profiles: Sequence[dict]) -> str:
    """Offered QoS profiles as the YAML string rosbag2 writes (MCAP channel metadata)."""
    lines = []
    for prof in profiles:
        prof = normalize_qos(prof)
        first = True
        for key in QOS_KEYS:
            lead = '- ' if first else '  '
            first = False
            value = prof[key]
            if key in DURATION_KEYS:
                lines.append(f'{lead}{key}:')
                lines.append(f'    sec: {value["sec"]}')
                lines.append(f'    nsec: {value["nsec"]}')
            else:
                lines.append(f'{lead}{key}: {_yaml_scalar(value)}')
    return '\n'.join(lines)


@dataclass
class FileRecord:
    path: str
    starting_time_ns: int = 0
    duration_ns: int = 0
    message_count: int = 0

    def to_dict(self) -> dict:
        return {'path': self.path,
                'starting_time': {'nanoseconds_since_epoch': int(self.starting_time_ns)},
                'duration': {'nanoseconds': int(self.duration_ns)},
                'message_count': int(self.message_count)}


@dataclass
class TopicRecord:
    name: str
    type: str
    serialization_format: str = 'cdr'
    offered_qos_profiles: List[dict] = field(default_factory=list)
    type_description_hash: str = ''
    message_count: int = 0

    def to_dict(self, version: int = METADATA_VERSION) -> dict:
        qos = [normalize_qos(p) for p in self.offered_qos_profiles]
        if version < 9:
            # v4..v8: a string holding a YAML list with integer policies
            inverse = {k: {v: i for i, v in t.items()} for k, t in POLICIES.items()}
            qos = [{k: (inverse[k].get(v, 3) if k in POLICIES else v) for k, v in p.items()}
                   for p in qos]
            qos = yaml.safe_dump(qos, sort_keys=False, default_flow_style=False).strip() if qos \
                else ''
        meta = {'name': self.name, 'type': self.type,
                'serialization_format': self.serialization_format,
                'offered_qos_profiles': qos}
        if version >= 7:
            meta['type_description_hash'] = self.type_description_hash
        return {'topic_metadata': meta, 'message_count': int(self.message_count)}


@dataclass
class BagMetadata:
    """The rosbag2_bagfile_information record of a bag."""
    version: int = METADATA_VERSION
    storage_identifier: str = 'mcap'
    duration_ns: int = 0
    starting_time_ns: int = 0
    message_count: int = 0
    topics: List[TopicRecord] = field(default_factory=list)
    compression_format: str = ''
    compression_mode: str = ''
    relative_file_paths: List[str] = field(default_factory=list)
    files: List[FileRecord] = field(default_factory=list)
    custom_data: Dict[str, str] = field(default_factory=dict)
    ros_distro: str = ROS_DISTRO

    def topic(self, name: str) -> TopicRecord:
        for t in self.topics:
            if t.name == name:
                return t
        raise KeyError(f'topic {name!r} not in bag metadata')

    def to_dict(self) -> dict:
        info = {'version': int(self.version), 'storage_identifier': self.storage_identifier,
                'duration': {'nanoseconds': int(self.duration_ns)},
                'starting_time': {'nanoseconds_since_epoch': int(self.starting_time_ns)},
                'message_count': int(self.message_count),
                'topics_with_message_count': [t.to_dict(self.version) for t in self.topics],
                'compression_format': self.compression_format,
                'compression_mode': self.compression_mode,
                'relative_file_paths': list(self.relative_file_paths)}
        if self.version >= 5:
            info['files'] = [f.to_dict() for f in self.files]
        if self.version >= 6:
            info['custom_data'] = {str(k): str(v) for k, v in self.custom_data.items()}
        if self.version >= 8:
            info['ros_distro'] = self.ros_distro
        return {'rosbag2_bagfile_information': info}

    def to_yaml(self) -> str:
        return yaml.dump(self.to_dict(), Dumper=_Dumper, sort_keys=False,
                         default_flow_style=False, allow_unicode=True, width=100)

    def info_yaml(self) -> str:
        """The inner record alone (what rosbag2 stores in the MCAP 'rosbag2' metadata record)."""
        return yaml.dump(self.to_dict()['rosbag2_bagfile_information'], Dumper=_Dumper,
                         sort_keys=False, default_flow_style=False, allow_unicode=True,
                         width=100).strip()

    def write(self, bag_dir) -> Path:
        path = Path(bag_dir) / METADATA_FILE
        tmp = path.with_suffix('.yaml.tmp')
        tmp.write_text(self.to_yaml(), encoding='utf-8')
        tmp.replace(path)
        return path

    @classmethod
    def from_dict(cls, doc: dict, origin: str = 'metadata') -> 'BagMetadata':
        if not isinstance(doc, dict):
            raise MetadataError(f'{origin}: expected a mapping, got {type(doc).__name__}')
        info = doc.get('rosbag2_bagfile_information', doc)
        if not isinstance(info, dict):
            raise MetadataError(f'{origin}: rosbag2_bagfile_information is not a mapping')

        def need(d, key, where):
            if key not in d:
                raise MetadataError(f'{origin}: {where} lacks required field {key!r}')
            return d[key]

        try:
            version = int(need(info, 'version', 'rosbag2_bagfile_information'))
            topics = []
            for i, entry in enumerate(need(info, 'topics_with_message_count',
                                           'rosbag2_bagfile_information') or []):
                meta = need(entry, 'topic_metadata', f'topics_with_message_count[{i}]')
                where = f'topic_metadata of topics_with_message_count[{i}]'
                topics.append(TopicRecord(
                    name=str(need(meta, 'name', where)), type=str(need(meta, 'type', where)),
                    serialization_format=str(meta.get('serialization_format', 'cdr')),
                    offered_qos_profiles=parse_qos_profiles(meta.get('offered_qos_profiles'))
                    if version >= 4 else [],
                    type_description_hash=str(meta.get('type_description_hash', '') or ''),
                    message_count=int(entry.get('message_count', 0))))
            files = []
            for i, entry in enumerate(info.get('files') or []):
                files.append(FileRecord(
                    path=str(need(entry, 'path', f'files[{i}]')),
                    starting_time_ns=int(entry.get('starting_time', {})
                                         .get('nanoseconds_since_epoch', 0)),
                    duration_ns=int(entry.get('duration', {}).get('nanoseconds', 0)),
                    message_count=int(entry.get('message_count', 0))))
            return cls(
                version=version,
                storage_identifier=str(need(info, 'storage_identifier',
                                            'rosbag2_bagfile_information')),
                duration_ns=int((info.get('duration') or {}).get('nanoseconds', 0)),
                starting_time_ns=int((info.get('starting_time') or {})
                                     .get('nanoseconds_since_epoch', 0)),
                message_count=int(info.get('message_count', 0)),
                topics=topics,
                compression_format=str(info.get('compression_format', '') or ''),
                compression_mode=str(info.get('compression_mode', '') or ''),
                relative_file_paths=[str(p) for p in need(info, 'relative_file_paths',
                                                          'rosbag2_bagfile_information') or []],
                files=files,
                custom_data={str(k): str(v) for k, v in (info.get('custom_data') or {}).items()},
                ros_distro=str(info.get('ros_distro', '') or ''))
        except (TypeError, AttributeError, ValueError) as exc:
            if isinstance(exc, MetadataError):
                raise
            raise MetadataError(f'{origin}: malformed bag metadata: {exc}') from None

    @classmethod
    def from_yaml(cls, text: str, origin: str = 'metadata.yaml') -> 'BagMetadata':
        try:
            doc = _load(text)
        except yaml.YAMLError as exc:
            raise MetadataError(f'{origin}: not valid YAML: {exc}') from None
        return cls.from_dict(doc, origin)

    @classmethod
    def read(cls, path) -> 'BagMetadata':
        """Read `path` (a metadata.yaml file or a bag directory holding one)."""
        path = Path(path)
        if path.is_dir():
            path = path / METADATA_FILE
        if not path.is_file():
            raise FileNotFoundError(f'no rosbag2 metadata file at {path}')
        return cls.from_yaml(path.read_text(encoding='utf-8'), str(path))

