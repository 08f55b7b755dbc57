"""Read rosbag2 MCAP bags without rosbag2 (ROS-free, own MCAP record parser).

`BagReader(path)` accepts
- a bag directory with ``metadata.yaml`` (rosbag2 versions 4..9) listing one or more
  ``<name>_N.mcap`` files (split bags: messages are merged in log-time order);
- a bag directory without ``metadata.yaml`` (e.g. the recorder was killed before writing it):
  its ``*.mcap`` files, in ``_N`` order;
- a bare ``.mcap`` file.

A file without summary/footer (writer killed mid-recording) or cut anywhere is recovered up to its
last complete record: every complete chunk (CRC-checked when the writer stored one) is read, the
partial tail is dropped, and `notes` / `recovered` say so. Topic counts of such a file come from
scanning it; for intact files from the MCAP statistics record.

    bag = BagReader('msg_bags/contact_default')
    bag.topics['/contact/material_1/measured_state'].count
    for raw in bag.messages(['/chatter']):       # RawMessage(topic, type, data, log/publish ns)
        ...
    for raw, msg in bag.decoded():               # decoded with mcap_ros2, from the bag's schema
        ...
"""
import heapq
import logging
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, Iterable, Iterator, List, Optional, Tuple

from contact_estimator.bags.mcap_file import BagFormatError, McapFile, RawMessage
from contact_estimator.bags.metadata import (
    METADATA_FILE,
    BagMetadata,
    MetadataError,
    parse_qos_profiles,
)
from contact_estimator.config import files_sha256

LOG = logging.getLogger(__name__)


@dataclass
class TopicInfo:
    name: str
    type: str
    count: int = 0
    serialization_format: str = 'cdr'
    offered_qos_profiles: List[dict] = field(default_factory=list)
    type_hash: str = ''


class BagReader:
    """Reader of rosbag2 MCAP bags (see module docstring)."""

    def __init__(self, path):
        self.path = Path(path)
        if not self.path.exists():
            raise FileNotFoundError(f'no bag at {self.path}')
        self.metadata: Optional[BagMetadata] = None
        self.notes: List[str] = []
        if self.path.is_dir():
            meta_path = self.path / METADATA_FILE
            if meta_path.is_file():
                self.metadata = BagMetadata.read(meta_path)
                if self.metadata.storage_identifier != 'mcap':
                    raise BagFormatError(f'{self.path}: storage {self.metadata.storage_identifier!r}'
                                         ' is not supported (only mcap)')
                if self.metadata.compression_mode.lower() in ('file', 'message'):
                    raise BagFormatError(
                        f'{self.path}: rosbag2 compression_mode '
                        f'{self.metadata.compression_mode!r} ({self.metadata.compression_format}) '
                        'is not supported; MCAP chunk compression is (re-record with the mcap '
                        "storage's own compression, or decompress the files first)")
                names = self.metadata.relative_file_paths or [f.path for f in self.metadata.files]
                paths = [self.path / Path(n).name for n in names]
                missing = [str(p) for p in paths if not p.is_file()]
                if missing:
                    raise FileNotFoundError(f'{meta_path} lists missing bag files: {missing}')
            else:
                paths = sorted(self.path.glob('*.mcap'), key=_split_index)
                if not paths:
                    raise FileNotFoundError(f'{self.path} holds neither {METADATA_FILE} nor '
                                            '*.mcap files')
                self.notes.append(f'{self.path.name}: no {METADATA_FILE} (writer did not finish?)'
                                  f'; reading {[p.name for p in paths]}')
        elif self.path.suffix == '.mcap' or self.path.is_file():
            paths = [self.path]
        else:
            raise BagFormatError(f'{self.path} is neither a bag directory nor an .mcap file')
        self.files: List[McapFile] = [McapFile(p) for p in paths]
        for f in self.files:
            self.notes.extend(f.notes if not f.has_summary else [])
            if f.profile != 'ros2':
                self.notes.append(f'{f.path.name}: MCAP profile {f.profile!r} (expected ros2)')
        if self.metadata is None:
            self.metadata = self._embedded_metadata()
        for note in self.notes:
            LOG.info('%s', note)
        self._decoders = {}
        self._topics = self._build_topics()

    # --- bag-level information ----------------------------------------------------------------
    @property
    def recovered(self) -> bool:
        """True if some file had no usable summary and was read by scanning."""
        return any(not f.has_summary for f in self.files)

    @property
    def file_paths(self) -> List[Path]:
        return [f.path for f in self.files]

    @property
    def custom_data(self) -> Dict[str, str]:
        return dict(self.metadata.custom_data) if self.metadata else {}

    @property
    def message_count(self) -> int:
        return sum(t.count for t in self._topics.values())

    @property
    def start_time_ns(self) -> Optional[int]:
        times = [f.t_min for f in self.files if f.t_min is not None]
        return min(times) if times else None

    @property
    def end_time_ns(self) -> Optional[int]:
        times = [f.t_max for f in self.files if f.t_max is not None]
        return max(times) if times else None

    @property
    def library(self) -> str:
        return self.files[0].library if self.files else ''

    @property
    def mcap_metadata(self) -> List[Tuple[str, Dict[str, str]]]:
        return [m for f in self.files for m in f.metadata]

    def digest(self) -> Tuple[str, List[dict]]:
        """(sha256 of the bag's MCAP files' bytes in order, [{name, sha256, size}]): the bag's one
        digest (metadata.yaml is not part of it: rosbag2 rewrites it, e.g. on reindex)."""
        return files_sha256(self.file_paths)

    def schema_text(self, type_name: str) -> Optional[str]:
        for f in self.files:
            for s in f.schemas.values():
                if s.name == type_name:
                    return s.data.decode('utf-8')
        return None

    def _embedded_metadata(self) -> Optional[BagMetadata]:
        for name, values in reversed(self.mcap_metadata):
            if name == 'rosbag2' and 'serialized_metadata' in values:
                try:
                    return BagMetadata.from_yaml(values['serialized_metadata'],
                                                 'MCAP rosbag2 metadata record')
                except MetadataError as exc:
                    self.notes.append(f'embedded rosbag2 metadata unreadable: {exc}')
        return None

    def _build_topics(self) -> Dict[str, TopicInfo]:
        topics: Dict[str, TopicInfo] = {}
        for f in self.files:
            for cid, ch in f.channels.items():
                schema = f.schemas.get(ch.schema_id)
                type_name = schema.name if schema else ''
                info = topics.get(ch.topic)
                if info is None:
                    qos = []
                    if ch.metadata.get('offered_qos_profiles'):
                        try:
                            qos = parse_qos_profiles(ch.metadata['offered_qos_profiles'])
                        except MetadataError as exc:
                            self.notes.append(f'{ch.topic}: unreadable QoS in channel ({exc})')
                    info = topics[ch.topic] = TopicInfo(
                        ch.topic, type_name, 0, ch.message_encoding, qos,
                        ch.metadata.get('topic_type_hash', ''))
                elif type_name and info.type and type_name != info.type:
                    raise BagFormatError(f'topic {ch.topic} has two types in {self.path}: '
                                         f'{info.type} and {type_name}')
                info.count += f.counts.get(cid, 0)
        if self.metadata is not None:
            for rec in self.metadata.topics:
                info = topics.get(rec.name)
                if info is None:
                    topics[rec.name] = TopicInfo(rec.name, rec.type, 0, rec.serialization_format,
                                                 list(rec.offered_qos_profiles),
                                                 rec.type_description_hash)
                    continue
                info.type = info.type or rec.type
                info.offered_qos_profiles = info.offered_qos_profiles or \
                    list(rec.offered_qos_profiles)
                info.type_hash = info.type_hash or rec.type_description_hash
        return topics

    @property
    def topics(self) -> Dict[str, TopicInfo]:
        return self._topics

    # --- messages ------------------------------------------------------------------------------
    def _file_messages(self, f: McapFile, wanted: Optional[set]) -> Iterator[RawMessage]:
        accept: Dict[int, Optional[Tuple[str, str]]] = {}

        def resolve(cid):
            ch = f.channels.get(cid)
            if ch is None:
                raise BagFormatError(f'{f.path.name}: message on unknown channel {cid}')
            schema = f.schemas.get(ch.schema_id)
            type_name = schema.name if schema else self._topics[ch.topic].type
            accept[cid] = (ch.topic, type_name) if wanted is None or ch.topic in wanted else None

        for cid in f.channels:
            resolve(cid)
        streaming = f.has_summary and f.time_sorted_chunks()
        pending: List[RawMessage] = []
        with open(f.path, 'rb') as fh:
            for kind, payload in f.iter_data(fh):
                batch: List[RawMessage] = []
                if kind == 'chunk':
                    while True:
                        try:
                            ordered = f.chunk_messages(payload, accept, batch)
                            break
                        except KeyError as exc:   # channel declared inside this chunk
                            batch.clear()
                            resolve(exc.args[0])
                        except BagFormatError:
                            return
                else:
                    for cid, _seq, lt, pt, data in payload:
                        if cid not in accept:
                            resolve(cid)
                        info = accept[cid]
                        if info is not None:
                            batch.append(RawMessage(info[0], info[1], data, lt, pt))
                    ordered = False
                if streaming:
                    if not ordered:
                        batch.sort(key=_log_time)
                    yield from batch
                else:
                    pending.extend(batch)
        if not streaming:
            pending.sort(key=_log_time)   # stable: file order among equal log times
            yield from pending

    def messages(self, topics: Optional[Iterable[str]] = None) -> Iterator[RawMessage]:
        """Raw messages (of `topics`, default all) in log-time order across all files."""
        wanted = None
        if topics is not None:
            wanted = {topics} if isinstance(topics, str) else set(topics)
        iters = [self._file_messages(f, wanted) for f in self.files]
        if len(iters) == 1:
            return iters[0]
        ordered = all(a.t_max is None or b.t_min is None or a.t_max <= b.t_min
                      for a, b in zip(self.files, self.files[1:]))
        if ordered:
            return _chain(iters)
        return heapq.merge(*iters, key=_log_time)

    def decoder(self, topic: str):
        """mcap_ros2 decoder (CDR bytes -> message object) built from the bag's own schema."""
        dec = self._decoders.get(topic)
        if dec is None:
            info = self._topics.get(topic)
            if info is None:
                raise KeyError(f'topic {topic!r} not in bag {self.path}')
            text = self.schema_text(info.type)
            if text is None:
                raise BagFormatError(f'{topic}: the bag holds no schema for {info.type}')
            from mcap_ros2._dynamic import generate_dynamic
            decoders = generate_dynamic(info.type, text)
            if info.type not in decoders:
                raise BagFormatError(f'{topic}: cannot build a decoder for {info.type}')
            dec = self._decoders[topic] = decoders[info.type]
        return dec

    def decoded(self, topics: Optional[Iterable[str]] = None):
        """(RawMessage, decoded message object) pairs in log-time order."""
        for raw in self.messages(topics):
            yield raw, self.decoder(raw.topic)(raw.data)

    def __repr__(self) -> str:
        return (f'BagReader({str(self.path)!r}: {len(self.files)} file(s), '
                f'{len(self._topics)} topics, {self.message_count} messages)')


def _log_time(m: RawMessage) -> int:
    return m.log_time_ns


def _chain(iters):
    for it in iters:
        yield from it


def _split_index(path: Path):
    stem = path.stem
    head, _, tail = stem.rpartition('_')
    return (head, int(tail)) if tail.isdigit() else (stem, -1)
