"""Write rosbag2 (Jazzy) compatible MCAP bags without rosbag2 (ROS-free).

    with BagWriter('out/my_bag') as bag:                  # -> out/my_bag/my_bag_0.mcap + metadata.yaml
        bag.add_topic('/chatter', 'std_msgs/msg/String')
        bag.write('/chatter', {'data': 'hi'}, log_time_ns=stamp)     # encoded by mcap_ros2
        bag.write_raw('/chatter', cdr_bytes, log_time_ns=stamp)      # already serialized CDR

What goes into the file, as rosbag2's MCAP storage plugin writes it: MCAP header profile ``ros2``;
one Schema per type (encoding ``ros2msg``, rosbag2's full definition text, see msg_schemas); one
Channel per topic (message encoding ``cdr``, metadata ``offered_qos_profiles`` (YAML string) and
``topic_type_hash`` (RIHS01)); Messages with log_time and publish_time; chunked (zstd by default)
with message indexes, summary and statistics; and a Metadata record ``rosbag2`` holding
``serialized_metadata`` (the bag's metadata record, as rosbag2 >= Iron writes it). ``metadata.yaml``
(version 9) is written on close, and on every `flush()` and split (atomic replace) describing what
is on disk then, so a killed writer leaves a bag directory that lists its files, topics, QoS and
counts (its last file has no summary: `contact-estimator bag reindex` finishes it). A path ending in
``.mcap`` writes a bare MCAP file (no metadata.yaml). With ``split_messages`` / ``split_bytes`` the
bag is split into ``<name>_N.mcap``.
"""
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, List, Optional, Sequence, Union

from mcap.writer import CompressionType
from mcap.writer import Writer as McapWriter

from contact_estimator.bags.metadata import (
    BagMetadata,
    FileRecord,
    TopicRecord,
    default_qos_profiles,
    dump_qos_profiles,
    parse_qos_profiles,
)
from contact_estimator.bags.schemas import MessageSchema, normalize_type_name, schema_for

try:
    from importlib.metadata import version as _pkg_version
    _MCAP_VERSION = _pkg_version('mcap')
    _MCAP_ROS2_VERSION = _pkg_version('mcap-ros2-support')
except Exception:  # noqa: BLE001 - metadata unavailable in odd installs
    _MCAP_VERSION = _MCAP_ROS2_VERSION = 'unknown'

LIBRARY = f'contact_estimator; mcap-python/{_MCAP_VERSION} mcap-ros2-support/{_MCAP_ROS2_VERSION}'
COMPRESSION = {'zstd': CompressionType.ZSTD, 'lz4': CompressionType.LZ4,
               'none': CompressionType.NONE, '': CompressionType.NONE}


class BagWriteError(RuntimeError):
    pass


def cdr_encoder(schema: MessageSchema):
    """CDR encoder (message dict/object -> bytes) of `schema`'s root type, from mcap_ros2.

    The one use of mcap_ros2's private ``_dynamic`` module: mcap-ros2-support 0.6 has no public
    per-schema encoder (its public ``Writer`` owns the MCAP file: no channel metadata, no split).
    Pinned in requirements/runtime.txt; test_bag_writer checks the bytes against rclpy's.
    """
    from mcap_ros2._dynamic import serialize_dynamic
    encoders = serialize_dynamic(schema.name, schema.text)
    if schema.name not in encoders:
        raise BagWriteError(f'mcap_ros2 could not build an encoder for {schema.name}')
    return encoders[schema.name]


@dataclass
class _Topic:
    name: str
    type: str
    schema: MessageSchema
    qos: List[dict]
    count: int = 0
    encoder: object = None


class _File:
    """One open <name>_N.mcap file."""

    def __init__(self, path: Path, compression, chunk_size: int):
        self.path = path
        self.stream = open(path, 'wb')
        self.mcap = McapWriter(self.stream, chunk_size=chunk_size, compression=compression)
        self.mcap.start(profile='ros2', library=LIBRARY)
        self.schema_ids: Dict[str, int] = {}
        self.channel_ids: Dict[str, int] = {}
        self.count = 0
        self.bytes = 0
        self.t_min: Optional[int] = None
        self.t_max: Optional[int] = None

    def channel(self, topic: _Topic) -> int:
        cid = self.channel_ids.get(topic.name)
        if cid is None:
            sid = self.schema_ids.get(topic.type)
            if sid is None:
                sid = self.mcap.register_schema(topic.type, topic.schema.encoding,
                                                topic.schema.data)
                self.schema_ids[topic.type] = sid
            cid = self.mcap.register_channel(
                topic=topic.name, message_encoding='cdr', schema_id=sid,
                metadata={'offered_qos_profiles': dump_qos_profiles(topic.qos),
                          'topic_type_hash': topic.schema.type_hash})
            self.channel_ids[topic.name] = cid
        return cid

    def record(self) -> FileRecord:
        start = self.t_min or 0
        return FileRecord(self.path.name, start, (self.t_max - start) if self.count else 0,
                          self.count)

    def close(self, metadata_yaml: Optional[str]) -> None:
        if metadata_yaml is not None:
            self.mcap.add_metadata('rosbag2', {'serialized_metadata': metadata_yaml})
        self.mcap.finish()
        self.stream.close()


class BagWriter:
    """rosbag2-compatible MCAP bag writer (see module docstring)."""

    def __init__(self, path, *, compression: str = 'zstd', chunk_size: int = 1024 * 1024,
                 split_messages: Optional[int] = None, split_bytes: Optional[int] = None,
                 custom_data: Optional[Dict[str, str]] = None, overwrite: bool = False):
        if compression not in COMPRESSION:
            raise ValueError(f'compression must be one of {sorted(COMPRESSION)}, got {compression!r}')
        self.path = Path(path)
        self.bare = self.path.suffix == '.mcap'
        if self.bare and (split_messages or split_bytes):
            raise ValueError('a bare .mcap path cannot be split; give a bag directory')
        self._compression = COMPRESSION[compression]
        self._chunk_size = int(chunk_size)
        self._split_messages = int(split_messages) if split_messages else None
        self._split_bytes = int(split_bytes) if split_bytes else None
        self.custom_data: Dict[str, str] = {}
        for k, v in (custom_data or {}).items():
            self.set_custom_data(k, v)
        self._topics: Dict[str, _Topic] = {}
        self._files: List[FileRecord] = []
        self._file: Optional[_File] = None
        self._closed = False
        self.name = self.path.stem if self.bare else self.path.name
        self._prepare(overwrite)
        self._open_file()

    # --- lifecycle --------------------------------------------------------------------------
    def _prepare(self, overwrite: bool) -> None:
        if self.bare:
            if self.path.exists() and not overwrite:
                raise FileExistsError(f'{self.path} exists (pass overwrite=True to replace it)')
            self.path.parent.mkdir(parents=True, exist_ok=True)
            return
        if self.path.exists():
            if not self.path.is_dir():
                raise FileExistsError(f'{self.path} exists and is not a bag directory')
            ours = [p for p in self.path.iterdir()
                    if p.name == 'metadata.yaml' or p.suffix == '.mcap']
            if ours and not overwrite:
                raise FileExistsError(f'bag directory {self.path} already holds a bag '
                                      '(pass overwrite=True to replace it)')
            for p in ours:
                p.unlink()
        self.path.mkdir(parents=True, exist_ok=True)

    def _open_file(self) -> None:
        if self.bare:
            fpath = self.path
        else:
            fpath = self.path / f'{self.name}_{len(self._files)}.mcap'
        self._file = _File(fpath, self._compression, self._chunk_size)

    def _close_file(self) -> None:
        f, self._file = self._file, None
        self._files.append(f.record())
        f.close(self.metadata().info_yaml())

    def _write_metadata(self) -> None:
        if not self.bare:
            self.metadata().write(self.path)

    def __enter__(self) -> 'BagWriter':
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        self.close()

    def flush(self) -> None:
        """Finish the open chunk, hand everything written so far to the OS and rewrite
        metadata.yaml to describe it: if the process dies afterwards, BagReader recovers the file
        up to here (no summary needed) and `bag reindex` turns it into a complete bag."""
        self._check_open()
        self._file.mcap.flush()
        self._write_metadata()

    def close(self) -> None:
        """Finish the MCAP file(s) (summary, indexes) and write metadata.yaml."""
        if self._closed:
            return
        self._closed = True
        self._close_file()
        self._write_metadata()

    # --- topics -----------------------------------------------------------------------------
    def add_topic(self, topic: str, type_name: str,
                  qos_profiles: Union[Sequence[dict], str, None] = None,
                  schema: Optional[MessageSchema] = None) -> None:
        """Declare `topic` of `type_name` (schema and type hash from the installed .msg/.json).

        qos_profiles: offered QoS profiles (list of dicts as bag_records.qos_profile builds, or a
        YAML string); default: reliable, volatile, keep_last 10.
        """
        self._check_open()
        if not topic.startswith('/'):
            raise ValueError(f'topic name {topic!r} must be absolute (start with "/")')
        type_name = normalize_type_name(type_name)
        qos = default_qos_profiles() if qos_profiles is None else parse_qos_profiles(qos_profiles)
        existing = self._topics.get(topic)
        if existing is not None:
            if existing.type != type_name:
                raise BagWriteError(f'topic {topic} already added with type {existing.type}, '
                                    f'not {type_name}')
            return
        schema = schema or schema_for(type_name)
        self._topics[topic] = _Topic(topic, type_name, schema, qos)
        self._file.channel(self._topics[topic])

    @property
    def topics(self) -> Dict[str, str]:
        return {name: t.type for name, t in self._topics.items()}

    def set_custom_data(self, key: str, value: str) -> None:
        if not isinstance(key, str) or not isinstance(value, str):
            raise TypeError(f'custom_data entries must be str: str, got {key!r}: {value!r}')
        self.custom_data[key] = value

    # --- messages ---------------------------------------------------------------------------
    def _check_open(self) -> None:
        if self._closed:
            raise BagWriteError(f'bag {self.path} is closed')

    def _topic(self, topic: str) -> _Topic:
        info = self._topics.get(topic)
        if info is None:
            raise KeyError(f'topic {topic!r} was not added to the bag (call add_topic first); '
                           f'known: {sorted(self._topics)}')
        return info

    def write_raw(self, topic: str, data: Union[bytes, bytearray, memoryview], log_time_ns: int,
                  publish_time_ns: Optional[int] = None) -> None:
        """Write one already CDR-serialized message."""
        self._check_open()
        info = self._topic(topic)
        log_time_ns = int(log_time_ns)
        if log_time_ns < 0:
            raise ValueError(f'{topic}: log time must be >= 0 ns, got {log_time_ns}')
        publish_time_ns = log_time_ns if publish_time_ns is None else int(publish_time_ns)
        f = self._file
        if f.count and ((self._split_messages and f.count >= self._split_messages)
                        or (self._split_bytes and f.bytes >= self._split_bytes)):
            self._close_file()
            self._open_file()
            f = self._file
            for other in self._topics.values():   # every file declares every topic, as rosbag2
                f.channel(other)
            self._write_metadata()                # lists the new file
        cid = f.channel(info)
        data = bytes(data)
        f.mcap.add_message(channel_id=cid, log_time=log_time_ns, data=data,
                           publish_time=publish_time_ns, sequence=info.count)
        info.count += 1
        f.count += 1
        f.bytes += len(data)
        if f.t_min is None or log_time_ns < f.t_min:
            f.t_min = log_time_ns
        if f.t_max is None or log_time_ns > f.t_max:
            f.t_max = log_time_ns

    def encoder(self, topic: str):
        """The mcap_ros2 CDR encoder (msg dict/object -> bytes) of `topic`'s schema."""
        info = self._topic(topic)
        if info.encoder is None:
            info.encoder = cdr_encoder(info.schema)
        return info.encoder

    def write(self, topic: str, msg, log_time_ns: Optional[int] = None,
              publish_time_ns: Optional[int] = None) -> None:
        """Encode `msg` (a dict or object with the type's fields) with mcap_ros2 and write it."""
        if log_time_ns is None:
            log_time_ns = time.time_ns()
        encode = self.encoder(topic)            # KeyError for a topic that was not added
        try:
            data = encode(msg)
        except Exception as exc:  # noqa: BLE001 - report which topic/type failed
            raise BagWriteError(f'{topic}: cannot encode message as {self._topic(topic).type}: '
                                f'{exc}') from exc
        self.write_raw(topic, data, log_time_ns, publish_time_ns)

    # --- metadata ---------------------------------------------------------------------------
    def metadata(self) -> BagMetadata:
        files = list(self._files)
        if self._file is not None:
            files.append(self._file.record())
        counted = [f for f in files if f.message_count]
        start = min((f.starting_time_ns for f in counted), default=0)
        end = max((f.starting_time_ns + f.duration_ns for f in counted), default=0)
        return BagMetadata(
            duration_ns=end - start if counted else 0, starting_time_ns=start,
            message_count=sum(f.message_count for f in files),
            topics=[TopicRecord(t.name, t.type, 'cdr', list(t.qos), t.schema.type_hash, t.count)
                    for t in self._topics.values()],
            relative_file_paths=[f.path for f in files], files=files,
            custom_data=dict(self.custom_data))
