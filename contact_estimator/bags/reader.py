"""Read rosbag2 MCAP bags without rosbag2 (ROS-free; the MCAP record layer is bags.mcap_file).

`BagReader(path)` accepts
- a bag directory with ``metadata.yaml`` (rosbag2 versions 4..9) listing one or more
  ``<name>_N.mcap`` files (split bags: messages are merged in log-time order);
- a bag directory without ``metadata.yaml`` (e.g. the recorder was killed before writing it):
  its ``*.mcap`` files, in ``_N`` order;
- a bare ``.mcap`` file.

A file without summary/footer (writer killed mid-recording) or cut anywhere is recovered up to its
last complete record: every complete chunk (CRC-checked when the writer stored one) is read, the
partial tail is dropped, and `notes` / `recovered` say so. A corrupt chunk of an intact file is
skipped with a note and makes the bag `recovered` too (found while reading its messages). Topic
counts of a scanned file come from scanning it; for intact files from the MCAP statistics record.

    bag = BagReader('msg_bags/contact_default')
    bag.topics['/contact/material_1/measured_state'].count
    for raw in bag.messages(['/chatter']):       # RawMessage(topic, type, data, log/publish ns)
        ...
    for raw, msg in bag.decoded():               # decoded with mcap_ros2, from the bag's schema
        ...                                      # (undecodable messages: skipped, noted)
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


def _listed_paths(bag_dir: Path, metadata: BagMetadata, notes: List[str]) -> List[Path]:
    """The MCAP files metadata.yaml lists, plus later splits it does not list yet (a recorder
    killed between starting a new split file and its next metadata.yaml update)."""
    if metadata.storage_identifier != 'mcap':
        raise BagFormatError(f'{bag_dir}: storage {metadata.storage_identifier!r}'
                             ' is not supported (only mcap)')
    if metadata.compression_mode.lower() in ('file', 'message'):
        raise BagFormatError(
            f'{bag_dir}: rosbag2 compression_mode {metadata.compression_mode!r} '
            f'({metadata.compression_format}) is not supported; MCAP chunk compression is '
            "(re-record with the mcap storage's own compression, or decompress the files first)")
    names = metadata.relative_file_paths or [f.path for f in metadata.files]
    paths = [bag_dir / Path(n).name for n in names]
    missing = [str(p) for p in paths if not p.is_file()]
    if missing:
        raise FileNotFoundError(f'{bag_dir / METADATA_FILE} lists missing bag files: {missing}')
    if paths:
        head, last = _split_index(paths[-1])
        later = [p for p in sorted(bag_dir.glob('*.mcap'), key=_split_index)
                 if p not in paths and _split_index(p)[0] == head and _split_index(p)[1] > last]
        if later:
            notes.append(f'{bag_dir.name}: {[p.name for p in later]} not listed in '
                         f'{METADATA_FILE} (writer stopped after a split?): read too')
            paths += later
    return paths


def bag_paths(path: Path, notes: List[str]) -> Tuple[List[Path], Optional[BagMetadata]]:
    """(MCAP files in bag order, metadata.yaml or None) of a bag directory or bare file."""
    if not path.exists():
        raise FileNotFoundError(f'no bag at {path}')
    if not path.is_dir():
        return [path], None
    meta_path = path / METADATA_FILE
    if meta_path.is_file():
        metadata = BagMetadata.read(meta_path)
        return _listed_paths(path, metadata, notes), metadata
    paths = sorted(path.glob('*.mcap'), key=_split_index)
    if not paths:
        raise FileNotFoundError(f'{path} holds neither {METADATA_FILE} nor *.mcap files')
    notes.append(f'{path.name}: no {METADATA_FILE} (writer did not finish?)'
                 f'; reading {[p.name for p in paths]}')
    return paths, None


class BagReader:
    """Reader of rosbag2 MCAP bags (see module docstring)."""

    def __init__(self, path):
        self.path = Path(path)
        self._open_notes: List[str] = []
        self._notes: List[str] = []
        paths, self.metadata = bag_paths(self.path, self._open_notes)
        self.files: List[McapFile] = [McapFile(p) for p in paths]
        for f in self.files:
            if f.profile != 'ros2':
                self._notes.append(f'{f.path.name}: MCAP profile {f.profile!r} (expected ros2)')
        if self.metadata is None:
            self.metadata = self._embedded_metadata()
        for note in self.notes:
            LOG.info('%s', note)
        self._decoders: Dict[str, object] = {}
        self.undecodable: Dict[str, int] = {}
        self._topics = self._build_topics()

    # --- bag-level information ----------------------------------------------------------------
    @property
    def notes(self) -> List[str]:
        """What the reader noticed: missing metadata, recovered files and where they were cut,
        corrupt chunks skipped (known once read), undecodable messages skipped by `decoded`."""
        return self._open_notes + [n for f in self.files for n in f.notes] + self._notes

    @property
    def recovered(self) -> bool:
        """True if some file had no usable summary (read by scanning) or a chunk was dropped."""
        return any(not f.has_summary or f.dropped_chunks for f in self.files)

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

    def schema(self, type_name: str):
        """The bag's MCAP Schema record (mcap.records.Schema) of `type_name`, or None."""
        for f in self.files:
            for s in f.schemas.values():
                if s.name == type_name:
                    return s
        return None

    def _embedded_metadata(self) -> Optional[BagMetadata]:
        for name, values in reversed(self.mcap_metadata):
            if name == 'rosbag2' and 'serialized_metadata' in values:
                try:
                    return BagMetadata.from_yaml(values['serialized_metadata'],
                                                 'MCAP rosbag2 metadata record')
                except MetadataError as exc:
                    self._notes.append(f'embedded rosbag2 metadata unreadable: {exc}')
        return None

    def _channel_topic(self, topics: Dict[str, TopicInfo], f: McapFile, cid: int, ch) -> None:
        schema = f.schemas.get(ch.schema_id)
        type_name = schema.name if schema else ''
        info = topics.get(ch.topic)
        if info is None:
            qos = []
            if ch.metadata.get('offered_qos_profiles'):
                try:
                    qos = parse_qos_profiles(ch.metadata['offered_qos_profiles'])
                except MetadataError as exc:
                    self._notes.append(f'{ch.topic}: unreadable QoS in channel ({exc})')
            info = topics[ch.topic] = TopicInfo(ch.topic, type_name, 0, ch.message_encoding, qos,
                                                ch.metadata.get('topic_type_hash', ''))
        elif type_name and info.type and type_name != info.type:
            raise BagFormatError(f'topic {ch.topic} has two types in {self.path}: '
                                 f'{info.type} and {type_name}')
        info.count += f.counts.get(cid, 0)

    def _build_topics(self) -> Dict[str, TopicInfo]:
        topics: Dict[str, TopicInfo] = {}
        for f in self.files:
            for cid, ch in f.channels.items():
                self._channel_topic(topics, f, cid, ch)
        for rec in (self.metadata.topics if self.metadata is not None else []):
            info = topics.get(rec.name)
            if info is None:
                topics[rec.name] = TopicInfo(rec.name, rec.type, 0, rec.serialization_format,
                                             list(rec.offered_qos_profiles),
                                             rec.type_description_hash)
                continue
            info.type = info.type or rec.type
            info.offered_qos_profiles = info.offered_qos_profiles or list(rec.offered_qos_profiles)
            info.type_hash = info.type_hash or rec.type_description_hash
        return topics

    @property
    def topics(self) -> Dict[str, TopicInfo]:
        return self._topics

    # --- messages ------------------------------------------------------------------------------
    def file_messages(self, f: McapFile, wanted: Optional[set] = None) -> Iterator[RawMessage]:
        """Raw messages of one of the bag's files (of topics `wanted`, default all), log-time order."""
        accept: Dict[int, Optional[Tuple[str, str]]] = {}

        def resolve(cid):
            ch = f.channels.get(cid)
            if ch is None:
                raise BagFormatError(f'{f.path.name}: message on unknown channel {cid}')
            schema = f.schemas.get(ch.schema_id)
            type_name = schema.name if schema else self._topics[ch.topic].type
            accept[cid] = (ch.topic, type_name) if wanted is None or ch.topic in wanted else None
            return accept[cid]

        for cid in f.channels:
            resolve(cid)
        return f.messages(accept, resolve)

    def messages(self, topics: Optional[Iterable[str]] = None) -> Iterator[RawMessage]:
        """Raw messages (of `topics`, default all) in log-time order across all files."""
        wanted = None
        if topics is not None:
            wanted = {topics} if isinstance(topics, str) else set(topics)
        iters = [self.file_messages(f, wanted) for f in self.files]
        if len(iters) == 1:
            return iters[0]
        ordered = all(a.t_max is None or b.t_min is None or a.t_max <= b.t_min
                      for a, b in zip(self.files, self.files[1:]))
        if ordered:
            return _chain(iters)
        return heapq.merge(*iters, key=_log_time)

    def decoder(self, topic: str):
        """mcap_ros2 decoder (CDR bytes -> message object) built from the bag's own schema with
        the public ``mcap_ros2.decoder.DecoderFactory`` (so types that are not installed decode)."""
        dec = self._decoders.get(topic)
        if dec is None:
            from mcap_ros2.decoder import DecoderFactory
            info = self._topics.get(topic)
            if info is None:
                raise KeyError(f'topic {topic!r} not in bag {self.path}')
            schema = self.schema(info.type)
            if schema is None:
                raise BagFormatError(f'{topic}: the bag holds no schema for {info.type}')
            # a fresh factory per schema: it caches decoders by schema id, and ids are per file
            try:
                dec = DecoderFactory().decoder_for(info.serialization_format, schema)
            except Exception as exc:  # noqa: BLE001 - McapROS2DecodeError, parse errors
                raise BagFormatError(f'{topic}: cannot build a decoder for {info.type}: '
                                     f'{exc}') from None
            if dec is None:
                raise BagFormatError(
                    f'{topic}: no decoder for {info.type} (schema encoding {schema.encoding!r}, '
                    f'message encoding {info.serialization_format!r}; needs ros2msg + cdr)')
            self._decoders[topic] = dec
        return dec

    def decoded(self, topics: Optional[Iterable[str]] = None):
        """(RawMessage, decoded message object) pairs in log-time order.

        A message that cannot be decoded (no usable schema, malformed CDR) is skipped: counted per
        topic in `undecodable`, and one note per topic says how many and why.
        """
        failed: Dict[str, int] = {}
        reasons: Dict[str, str] = {}
        try:
            for raw in self.messages(topics):
                if raw.topic in reasons and raw.topic not in self._decoders:
                    failed[raw.topic] += 1         # no decoder for this topic: known already
                    continue
                try:
                    msg = self.decoder(raw.topic)(raw.data)
                except Exception as exc:  # noqa: BLE001 - any decode failure: skip, count
                    failed[raw.topic] = failed.get(raw.topic, 0) + 1
                    reasons.setdefault(raw.topic, f'{type(exc).__name__}: {exc}')
                    continue
                yield raw, msg
        finally:
            for topic, n in failed.items():
                self.undecodable[topic] = self.undecodable.get(topic, 0) + n
                self._notes.append(f'{topic}: {n} message(s) undecodable, skipped '
                                   f'({reasons[topic]})')
                LOG.warning('%s', self._notes[-1])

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
