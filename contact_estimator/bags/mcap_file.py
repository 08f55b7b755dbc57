"""One MCAP file: its index (from the mcap library) and its messages (own in-chunk loop), ROS-free.

The record layer under `bags.reader.BagReader`. `McapFile(path)` indexes one file:

- intact file: header, schemas, channels, statistics (per-channel counts, times), chunk indexes and
  metadata records come from the mcap library (``make_reader(f).get_summary()``,
  ``iter_metadata()``); chunks are read with ``mcap.records.Chunk.read`` at their index offsets;
- file without a usable summary (writer killed, file cut): ``mcap.stream_reader.StreamReader``
  (``emit_chunks=True``) yields every complete record until the cut; the partial tail is dropped
  and `notes` say where it starts.

What stays our own is the per-message hot path: decompressing a chunk (size and CRC checked) and the
``struct`` loop over the message records inside it (`chunk_messages`). Through the library's record
classes that loop is 3.4-3.9x slower (one BytesIO, five reads and a dataclass per message; measured
on a 1 kHz x 1 h log: docs/bench/bench_physics_bags_1h.json). A chunk that cannot be decompressed or fails
its CRC is skipped with a note (`dropped_chunks`), the rest of the file is still read.
``Chunk.read``, ``ReadDataStream`` and ``StreamReader`` are used as mcap 1.6 has them (pinned in
requirements/runtime.txt).
"""
import struct
import zlib
from io import BytesIO
from pathlib import Path
from typing import Dict, Iterator, List, NamedTuple, Optional, Tuple

from mcap.data_stream import ReadDataStream
from mcap.exceptions import McapError
from mcap.reader import make_reader
from mcap.records import Channel, Chunk, DataEnd, Footer, Header, Message, Metadata, Schema
from mcap.stream_reader import StreamReader

MAGIC = b'\x89MCAP0\r\n'
_REC = struct.Struct('<BQ')           # opcode, record length
_MSG = struct.Struct('<HIQQ')         # channel id, sequence, log time, publish time
OP_SCHEMA, OP_CHANNEL, OP_MESSAGE = 0x03, 0x04, 0x05
# what the mcap readers raise at a cut or on garbage (CRCValidationError is a ValueError)
CUT_ERRORS = (McapError, struct.error, UnicodeDecodeError, ValueError, EOFError)


class BagFormatError(ValueError):
    """The file is not a readable MCAP bag."""


class RawMessage(NamedTuple):
    topic: str
    type: str
    data: bytes
    log_time_ns: int
    publish_time_ns: int


def chunk_bytes(chunk: Chunk) -> bytes:
    """The decompressed records of `chunk`, size- and CRC-checked (BagFormatError otherwise)."""
    try:
        if chunk.compression == 'zstd':
            import zstandard
            data = zstandard.ZstdDecompressor().decompress(
                chunk.data, max_output_size=chunk.uncompressed_size)
        elif chunk.compression == 'lz4':
            import lz4.frame
            data = lz4.frame.decompress(chunk.data)
        elif chunk.compression == '':
            data = chunk.data
        else:
            raise BagFormatError(f'unsupported chunk compression {chunk.compression!r}')
    except BagFormatError:
        raise
    except Exception as exc:  # noqa: BLE001 - zstandard.ZstdError, lz4 errors: corrupt data
        raise BagFormatError(f'{type(exc).__name__}: {exc}') from None
    if len(data) != chunk.uncompressed_size:
        raise BagFormatError(f'decompresses to {len(data)} bytes, expected '
                             f'{chunk.uncompressed_size}')
    if chunk.uncompressed_crc and zlib.crc32(data) != chunk.uncompressed_crc:
        raise BagFormatError('fails its CRC check')
    return data


def _record(cls, data: bytes, start: int, end: int):
    return cls.read(ReadDataStream(BytesIO(data[start:end])))


class McapFile:
    """Index of one MCAP file (see module docstring); `messages()` reads it."""

    def __init__(self, path: Path):
        self.path = Path(path)
        self.size = self.path.stat().st_size
        self.profile = self.library = ''
        self.schemas: Dict[int, Schema] = {}
        self.channels: Dict[int, Channel] = {}
        self.counts: Dict[int, int] = {}
        self.metadata: List[Tuple[str, Dict[str, str]]] = []
        self.chunk_ranges: List[Tuple[int, int]] = []   # (start, end) log times, file order
        self.t_min: Optional[int] = None
        self.t_max: Optional[int] = None
        self.has_summary = False
        self.notes: List[str] = []
        self.dropped_chunks: Dict[int, str] = {}        # byte offset -> why
        self.recovered_bytes = self.size                # bytes up to the end of the last record
        self._chunk_offsets: List[int] = []
        with open(self.path, 'rb') as fh:
            self._read_header(fh)
            if not self._read_summary(fh):
                self._scan(fh)

    # --- index -------------------------------------------------------------------------------
    def _read_header(self, fh) -> None:
        try:
            header = next(StreamReader(fh).records)
        except (StopIteration, *CUT_ERRORS) as exc:
            raise BagFormatError(f'{self.path}: not an MCAP file ({type(exc).__name__}: '
                                 f'{exc})') from None
        if not isinstance(header, Header):
            raise BagFormatError(f'{self.path}: MCAP file lacks its Header record')
        self.profile, self.library = header.profile, header.library

    def _read_summary(self, fh) -> bool:
        """Index from the summary section; False (with a note) if the file has none usable."""
        fh.seek(max(0, self.size - len(MAGIC)))
        if fh.read(len(MAGIC)) != MAGIC:    # first: get_summary() on a cut file reads garbage
            self.notes.append(f'{self.path.name}: no valid footer (truncated or unfinished '
                              'file): recovered by scanning up to the last complete chunk')
            return False
        fh.seek(0)                          # make_reader checks the magic at the position
        reader = make_reader(fh)
        try:
            summary = reader.get_summary()
            metadata = [(m.name, dict(m.metadata)) for m in reader.iter_metadata()] \
                if summary is not None else []
        except CUT_ERRORS as exc:
            self.notes.append(f'{self.path.name}: unreadable summary ({exc}): scanned instead')
            return False
        if summary is None or summary.statistics is None:
            what = 'footer without summary' if summary is None else 'summary without statistics'
            self.notes.append(f'{self.path.name}: {what}: scanned')
            return False
        self.schemas, self.channels = dict(summary.schemas), dict(summary.channels)
        stats = summary.statistics
        self.counts = dict(stats.channel_message_counts)
        if stats.message_count:
            self.t_min, self.t_max = stats.message_start_time, stats.message_end_time
        chunks = sorted(summary.chunk_indexes, key=lambda c: c.chunk_start_offset)
        self.chunk_ranges = [(c.message_start_time, c.message_end_time) for c in chunks]
        self._chunk_offsets = [c.chunk_start_offset for c in chunks]
        self.metadata = metadata
        self.has_summary = True
        return True

    def _scan(self, fh) -> None:
        """No usable summary: count the messages of every complete chunk / loose message."""
        counts: Dict[int, int] = {}
        accept: Dict[int, tuple] = {}

        def by_channel(cid):
            accept[cid] = (cid, '')
            return accept[cid]

        n_chunks = 0
        for kind, _offset, batch, _ordered in self._batches(fh, accept, by_channel, True):
            n_chunks += kind == 'chunk'
            if not batch:
                continue
            times = [m.log_time_ns for m in batch]
            for m in batch:
                counts[m.topic] = counts.get(m.topic, 0) + 1
            self.chunk_ranges.append((min(times), max(times)))
        self.counts = counts
        if self.chunk_ranges:
            self.t_min = min(r[0] for r in self.chunk_ranges)
            self.t_max = max(r[1] for r in self.chunk_ranges)
        self.notes.append(f'{self.path.name}: recovered {sum(counts.values())} messages '
                          f'from {n_chunks} complete chunk(s)')

    def time_sorted_chunks(self) -> bool:
        """True when chunks do not overlap in log time and come in time order."""
        last = -1
        for t0, t1 in self.chunk_ranges:
            if t0 < last:
                return False
            last = t1
        return True

    # --- data section ------------------------------------------------------------------------
    def _records(self, fh, scanning: bool) -> Iterator[Tuple[int, object]]:
        """(byte offset, Chunk or Message) of the data section, in file order."""
        if self.has_summary and self._chunk_offsets:
            for offset in self._chunk_offsets:
                fh.seek(offset + 9)
                yield offset, Chunk.read(ReadDataStream(fh))
            return
        fh.seek(0)
        records = StreamReader(fh, emit_chunks=True).records
        end = 0                          # end of the last complete record
        while True:
            try:
                rec = next(records)
            except StopIteration:
                break
            except CUT_ERRORS as exc:
                if scanning:
                    self._note_cut(fh, end, exc)
                break
            start, end = end, fh.tell()  # StreamReader yields a record once all of it was read
            if isinstance(rec, (Chunk, Message)):
                yield start, rec
            elif isinstance(rec, (Schema, Channel)):
                self._register(rec)
            elif isinstance(rec, Metadata) and scanning:
                self.metadata.append((rec.name, dict(rec.metadata)))
            elif isinstance(rec, (DataEnd, Footer)):
                break

    def _note_cut(self, fh, end: int, exc: Exception) -> None:
        self.recovered_bytes = end
        if end >= self.size:
            self.notes.append(f'{self.path.name}: ends after its last complete record (byte '
                              f'{end}): no summary or footer')
            return
        fh.seek(end)
        op = fh.read(1)
        self.notes.append(f'{self.path.name}: record (opcode 0x{op[0]:02x}) at byte {end} is cut '
                          f'off ({type(exc).__name__}): its {self.size - end} bytes are dropped')

    def _batches(self, fh, accept: dict, resolve, scanning: bool = False):
        """('chunk' | 'loose', byte offset, [RawMessage], in log-time order?) per readable chunk
        and per run of loose (un-chunked) messages, in file order."""
        loose: List[RawMessage] = []
        loose_at = 0
        for offset, rec in self._records(fh, scanning):
            if isinstance(rec, Message):
                info = accept.get(rec.channel_id, accept)
                if info is accept:
                    info = resolve(rec.channel_id)
                if info is not None:
                    loose_at = loose_at if loose else offset
                    loose.append(RawMessage(info[0], info[1], rec.data, rec.log_time,
                                            rec.publish_time))
                continue
            if loose:
                yield 'loose', loose_at, loose, False
                loose = []
            batch: List[RawMessage] = []
            try:
                ordered = self.chunk_messages(chunk_bytes(rec), accept, resolve, batch)
            except BagFormatError as exc:
                if offset not in self.dropped_chunks:
                    self.dropped_chunks[offset] = str(exc)
                    self.notes.append(f'{self.path.name}: chunk at byte {offset} is unreadable '
                                      f'({exc}): its messages are dropped')
                continue
            yield 'chunk', offset, batch, ordered
        if loose:
            yield 'loose', loose_at, loose, False

    def chunk_messages(self, data: bytes, accept: dict, resolve, out: list) -> bool:
        """Append a RawMessage per message of an accepted channel in decompressed chunk `data`;
        True if they came in log-time order.

        accept: {channel id: (topic, type) or None (not wanted)}; resolve(cid) fills it for a
        channel seen first here. Schema/Channel records inside the chunk are registered.
        """
        off, n = 0, len(data)
        unpack_rec, unpack_msg = _REC.unpack_from, _MSG.unpack_from
        append, get = out.append, accept.get
        missing = accept      # a sentinel no accept value can be
        prev, ordered = -1, True
        while off + 9 <= n:
            op, length = unpack_rec(data, off)
            start = off + 9
            off = start + length
            if off > n:
                raise BagFormatError('holds a cut-off record')
            if op == OP_MESSAGE:
                cid, _seq, lt, pt = unpack_msg(data, start)
                info = get(cid, missing)
                if info is missing:
                    info = resolve(cid)
                if info is not None:
                    append(RawMessage(info[0], info[1], data[start + 22:off], lt, pt))
                    if lt < prev:
                        ordered = False
                    prev = lt
            elif op == OP_SCHEMA:
                self._register(_record(Schema, data, start, off))
            elif op == OP_CHANNEL:
                self._register(_record(Channel, data, start, off))
        return ordered

    def _register(self, rec) -> None:
        table = self.schemas if isinstance(rec, Schema) else self.channels
        table.setdefault(rec.id, rec)

    def messages(self, accept: dict, resolve) -> Iterator[RawMessage]:
        """RawMessages of the accepted channels in log-time order (see `chunk_messages`)."""
        streaming = self.time_sorted_chunks()
        pending: List[RawMessage] = []
        with open(self.path, 'rb') as fh:
            for _kind, _offset, batch, ordered in self._batches(fh, accept, resolve):
                if not streaming:
                    pending.extend(batch)
                    continue
                if not ordered:
                    batch.sort(key=_log_time)
                yield from batch
        if pending:
            pending.sort(key=_log_time)   # stable: file order among equal log times
            yield from pending


def _log_time(m: RawMessage) -> int:
    return m.log_time_ns
