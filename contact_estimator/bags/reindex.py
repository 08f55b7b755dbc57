"""`bag reindex`: turn a killed or cut recording into a complete rosbag2 bag again (ROS-free).

Like rosbag2's ``ros2 bag reindex`` it rebuilds ``metadata.yaml`` (version 9) from the bag's MCAP
files; unlike it, it also rewrites every MCAP file that lacks a usable summary (writer killed, file
cut) or holds a corrupt chunk as a clean MCAP file: the same header profile and library, schemas,
channels (with their QoS / type-hash metadata), every recovered message (same bytes, log and
publish times), chunked (zstd) with message indexes, summary, statistics, and a ``rosbag2``
metadata record holding the new bag metadata. Then the mcap library and rosbags read the bag. The
cut original is kept beside it as ``<file>.orig`` unless ``backup=False``. Intact files are read
through once (decompressed, CRC-checked) and left as they are when nothing is wrong.

The new metadata keeps the bag's custom_data and ros_distro (from metadata.yaml, else the embedded
record) and adds ``contact_estimator/reindexed``: a JSON record of what was rewritten.
"""
import json
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List, Optional

from mcap.writer import CompressionType
from mcap.writer import Writer as McapWriter

from contact_estimator.bags.mcap_file import McapFile
from contact_estimator.bags.metadata import ROS_DISTRO, BagMetadata, FileRecord, TopicRecord
from contact_estimator.bags.reader import BagReader

REINDEX_KEY = 'contact_estimator/reindexed'


@dataclass
class FileReport:
    name: str
    rewritten: bool
    messages: int
    size: int
    bytes_read: int                      # up to the end of the last complete record
    chunks_dropped: int = 0
    backup: Optional[str] = None
    notes: List[str] = field(default_factory=list)


@dataclass
class ReindexReport:
    path: Path
    files: List[FileReport]
    metadata_written: Optional[Path]

    @property
    def messages(self) -> int:
        return sum(f.messages for f in self.files)

    @property
    def rewritten(self) -> List[FileReport]:
        return [f for f in self.files if f.rewritten]

    def lines(self) -> List[str]:
        """The report as `contact-estimator bag reindex` prints it."""
        out = [f'{self.path}: {len(self.files)} file(s), {self.messages} messages; '
               f'{len(self.rewritten)} rewritten']
        for f in self.files:
            if not f.rewritten:
                out.append(f'  {f.name}: intact ({f.messages} messages)')
                continue
            lost = f'; {f.chunks_dropped} corrupt chunk(s) dropped' if f.chunks_dropped else ''
            out.append(f'  {f.name}: rewritten as a complete MCAP file: {f.messages} messages '
                       f'recovered from the first {f.bytes_read} of {f.size} bytes{lost}'
                       + (f'; original kept as {f.backup}' if f.backup else ''))
            out += [f'    {n}' for n in f.notes]
        if self.metadata_written:
            out.append(f'  wrote {self.metadata_written}')
        return out


class _FileStats:
    """Exact per-topic counts and log-time range of one file, as it will be after reindexing."""

    def __init__(self, bag: BagReader, f: McapFile):
        self.counts: Dict[str, int] = {}
        self.t_min = self.t_max = None
        if f.has_summary:               # read it through: a corrupt chunk shows only then
            for m in bag.file_messages(f):
                self.counts[m.topic] = self.counts.get(m.topic, 0) + 1
                self.t_min = m.log_time_ns if self.t_min is None else self.t_min
                self.t_max = m.log_time_ns
        if not f.has_summary or not f.dropped_chunks:   # the index / scan is exact then
            self.counts = {f.channels[c].topic: n for c, n in f.counts.items() if c in f.channels}
            self.t_min, self.t_max = f.t_min, f.t_max
        self.rewrite = not f.has_summary or bool(f.dropped_chunks)

    def record(self, name: str) -> FileRecord:
        n = sum(self.counts.values())
        start = self.t_min or 0
        return FileRecord(name, start, (self.t_max - start) if n else 0, n)


def _bag_metadata(bag: BagReader, stats: Dict[str, _FileStats]) -> BagMetadata:
    files = [stats[f.path.name].record(f.path.name) for f in bag.files]
    counted = [r for r in files if r.message_count]
    start = min((r.starting_time_ns for r in counted), default=0)
    end = max((r.starting_time_ns + r.duration_ns for r in counted), default=0)
    totals: Dict[str, int] = {}
    for s in stats.values():
        for topic, n in s.counts.items():
            totals[topic] = totals.get(topic, 0) + n
    topics = [TopicRecord(t.name, t.type, t.serialization_format, list(t.offered_qos_profiles),
                          t.type_hash, totals.get(t.name, 0)) for t in bag.topics.values()]
    custom = bag.custom_data
    rewritten = {f.path.name: {'messages': sum(stats[f.path.name].counts.values()),
                               'bytes_read': f.recovered_bytes, 'size': f.size,
                               'chunks_dropped': len(f.dropped_chunks)}
                 for f in bag.files if stats[f.path.name].rewrite}
    if rewritten:
        custom[REINDEX_KEY] = json.dumps({'files': rewritten}, sort_keys=True)
    return BagMetadata(duration_ns=end - start, starting_time_ns=start,
                       message_count=sum(r.message_count for r in files), topics=topics,
                       relative_file_paths=[r.path for r in files], files=files,
                       custom_data=custom,
                       ros_distro=(bag.metadata.ros_distro if bag.metadata else '') or ROS_DISTRO)


def _rewrite(bag: BagReader, f: McapFile, info_yaml: str, tmp: Path) -> int:
    """Write f's recovered content as a complete MCAP file at `tmp`; the number of messages."""
    with open(tmp, 'wb') as out:
        w = McapWriter(out, compression=CompressionType.ZSTD)
        w.start(profile=f.profile, library=f.library)
        schema_ids = {sid: w.register_schema(s.name, s.encoding, s.data)
                      for sid, s in f.schemas.items()}
        channel_ids: Dict[str, int] = {}
        for ch in f.channels.values():
            if ch.topic not in channel_ids:
                channel_ids[ch.topic] = w.register_channel(
                    topic=ch.topic, message_encoding=ch.message_encoding,
                    schema_id=schema_ids.get(ch.schema_id, 0), metadata=dict(ch.metadata))
        sequence: Dict[str, int] = {}
        n = 0
        for m in bag.file_messages(f):
            seq = sequence.get(m.topic, 0)
            sequence[m.topic] = seq + 1
            w.add_message(channel_id=channel_ids[m.topic], log_time=m.log_time_ns, data=m.data,
                          publish_time=m.publish_time_ns, sequence=seq)
            n += 1
        for name, values in f.metadata:
            if name != 'rosbag2':
                w.add_metadata(name, values)
        w.add_metadata('rosbag2', {'serialized_metadata': info_yaml})
        w.finish()
        out.flush()
        os.fsync(out.fileno())
    return n


def _backup_name(path: Path) -> Path:
    candidate = path.with_name(path.name + '.orig')
    i = 1
    while candidate.exists():
        candidate = path.with_name(f'{path.name}.orig.{i}')
        i += 1
    return candidate


def reindex(path, backup: bool = True) -> ReindexReport:
    """Rebuild `path` (bag directory or bare .mcap file) as a complete bag; see module docstring."""
    path = Path(path)
    bag = BagReader(path)
    stats = {f.path.name: _FileStats(bag, f) for f in bag.files}
    meta = _bag_metadata(bag, stats)
    reports = []
    for f in bag.files:
        s = stats[f.path.name]
        rep = FileReport(f.path.name, s.rewrite, sum(s.counts.values()), f.size,
                         f.recovered_bytes, len(f.dropped_chunks), notes=list(f.notes))
        if s.rewrite:
            tmp = f.path.with_name(f.path.name + '.reindex-tmp')
            written = _rewrite(bag, f, meta.info_yaml(), tmp)
            if written != rep.messages:
                tmp.unlink()
                raise RuntimeError(f'{f.path}: wrote {written} messages, expected {rep.messages}')
            if backup:
                target = _backup_name(f.path)
                os.replace(f.path, target)
                rep.backup = target.name
            os.replace(tmp, f.path)
        reports.append(rep)
    return ReindexReport(path, reports, meta.write(path) if path.is_dir() else None)
