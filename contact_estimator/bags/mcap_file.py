"""MCAP records of one file: header, summary, chunks, recovery of cut files (ROS-free).

The record layer under `bags.reader.BagReader`: `McapFile` indexes one MCAP file (schemas, channels,
per-channel counts, chunk layout, metadata records) from its summary section, or, when the file has no
usable summary (writer killed, file cut), by scanning every complete record.
"""
import struct
import zlib
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, List, NamedTuple, Optional, Tuple

MAGIC = b'\x89MCAP0\r\n'


OP_HEADER, OP_FOOTER, OP_SCHEMA, OP_CHANNEL, OP_MESSAGE, OP_CHUNK = 0x01, 0x02, 0x03, 0x04, 0x05, 0x06


OP_HEADER, OP_FOOTER, OP_SCHEMA, OP_CHANNEL, OP_MESSAGE, OP_CHUNK = 0x01, 0x02, 0x03, 0x04, 0x05, 0x06


OP_HEADER, OP_FOOTER, OP_SCHEMA, OP_CHANNEL, OP_MESSAGE, OP_CHUNK = 0x01, 0x02, 0x03, 0x04, 0x05, 0x06


OP_HEADER, OP_FOOTER, OP_SCHEMA, OP_CHANNEL, OP_MESSAGE, OP_CHUNK = 0x01, 0x02, 0x03, 0x04, 0x05, 0x06


OP_HEADER, OP_FOOTER, OP_SCHEMA, OP_CHANNEL, OP_MESSAGE, OP_CHUNK = 0x01, 0x02, 0x03, 0x04, 0x05, 0x06


OP_HEADER, OP_FOOTER, OP_SCHEMA, OP_CHANNEL, OP_MESSAGE, OP_CHUNK = 0x01, 0x02, 0x03, 0x04, 0x05, 0x06


OP_CHUNK_INDEX, OP_STATISTICS, OP_METADATA, OP_METADATA_INDEX, OP_DATA_END = 0x08, 0x0B, 0x0C, 0x0D, 0x0F


OP_CHUNK_INDEX, OP_STATISTICS, OP_METADATA, OP_METADATA_INDEX, OP_DATA_END = 0x08, 0x0B, 0x0C, 0x0D, 0x0F


OP_CHUNK_INDEX, OP_STATISTICS, OP_METADATA, OP_METADATA_INDEX, OP_DATA_END = 0x08, 0x0B, 0x0C, 0x0D, 0x0F


OP_CHUNK_INDEX, OP_STATISTICS, OP_METADATA, OP_METADATA_INDEX, OP_DATA_END = 0x08, 0x0B, 0x0C, 0x0D, 0x0F


OP_CHUNK_INDEX, OP_STATISTICS, OP_METADATA, OP_METADATA_INDEX, OP_DATA_END = 0x08, 0x0B, 0x0C, 0x0D, 0x0F


_REC = struct.Struct('<BQ')


_MSG = struct.Struct('<HIQQ')


_U16 = struct.Struct('<H')


_U32 = struct.Struct('<I')


_U64 = struct.Struct('<Q')


class BagFormatError(ValueError):
    """The file is not a readable MCAP bag."""


class RawMessage(NamedTuple):
    topic: str
    type: str
    data: bytes
    log_time_ns: int
    publish_time_ns: int


@dataclass
class SchemaRecord:
    id: int
    name: str
    encoding: str
    data: bytes


@dataclass
class ChannelRecord:
    id: int
    schema_id: int
    topic: str
    message_encoding: str
    metadata: Dict[str, str]


# --- record field parsing ------------------------------------------------------------------------
def _str(buf, off) -> Tuple[str, int]:
    (n,) = _U32.unpack_from(buf, off)
    off += 4
    if off + n > len(buf):
        raise BagFormatError('string runs past the end of its record')
    return bytes(buf[off:off + n]).decode('utf-8'), off + n


def _bytes(buf, off, width=_U32) -> Tuple[bytes, int]:
    (n,) = width.unpack_from(buf, off)
    off += width.size
    if off + n > len(buf):
        raise BagFormatError('byte array runs past the end of its record')
    return bytes(buf[off:off + n]), off + n


def _map(buf, off) -> Tuple[Dict[str, str], int]:
    (n,) = _U32.unpack_from(buf, off)
    off += 4
    end = off + n
    out = {}
    while off < end:
        key, off = _str(buf, off)
        value, off = _str(buf, off)
        out[key] = value
    return out, end


def _parse_schema(buf, off=0) -> SchemaRecord:
    (sid,) = _U16.unpack_from(buf, off)
    name, off = _str(buf, off + 2)
    encoding, off = _str(buf, off)
    data, off = _bytes(buf, off)
    return SchemaRecord(sid, name, encoding, data)


def _parse_channel(buf, off=0) -> ChannelRecord:
    cid, sid = struct.unpack_from('<HH', buf, off)
    topic, off = _str(buf, off + 4)
    encoding, off = _str(buf, off)
    meta, off = _map(buf, off)
    return ChannelRecord(cid, sid, topic, encoding, meta)


def _decompress(compression: str, data: bytes, size: int) -> bytes:
    if compression == '':
        return data
    if compression == 'zstd':
        import zstandard
        return zstandard.ZstdDecompressor().decompress(data, max_output_size=size)
    if compression == 'lz4':
        import lz4.frame
        return lz4.frame.decompress(data)
    raise BagFormatError(f'unsupported chunk compression {compression!r}')


class McapFile:
    """Index of one MCAP file: header, schemas, channels, counts, chunk layout, metadata."""

    def __init__(self, path: Path):
        self.path = path
        self.size = path.stat().st_size
        self.profile = self.library = ''
        self.schemas: Dict[int, SchemaRecord] = {}
        self.channels: Dict[int, ChannelRecord] = {}
        self.counts: Dict[int, int] = {}
        self.metadata: List[Tuple[str, Dict[str, str]]] = []
        self.chunk_ranges: List[Tuple[int, int]] = []   # (start, end) log times, file order
        self.t_min: Optional[int] = None
        self.t_max: Optional[int] = None
        self.data_start = 0
        self.data_end = self.size            # where the data section ends (summary or EOF)
        self.has_summary = False
        self.notes: List[str] = []
        with open(path, 'rb') as f:
            self._read_header(f)
            if not self._read_summary(f):
                self._scan(f)

    # header / summary -----------------------------------------------------------------------
    def _read_header(self, f) -> None:
        magic = f.read(8)
        if magic != MAGIC:
            raise BagFormatError(f'{self.path}: not an MCAP file (bad magic {magic[:8]!r})')
        head = f.read(9)
        if len(head) < 9 or head[0] != OP_HEADER:
            raise BagFormatError(f'{self.path}: MCAP file lacks its Header record')
        (length,) = _U64.unpack_from(head, 1)
        body = f.read(length)
        if len(body) < length:
            raise BagFormatError(f'{self.path}: MCAP Header record is truncated')
        self.profile, off = _str(body, 0)
        self.library, _ = _str(body, off)
        self.data_start = 8 + 9 + length

    def _read_summary(self, f) -> bool:
        """Use the summary section when the file ends with a valid footer; False otherwise."""
        if self.size < self.data_start + 37 + 8:
            self.notes.append(f'{self.path.name}: no footer (file ends after '
                              f'{self.size} bytes): recovered by scanning')
            return False
        f.seek(self.size - 37)
        tail = f.read(37)
        if tail[-8:] != MAGIC or tail[0] != OP_FOOTER:
            self.notes.append(f'{self.path.name}: no valid footer (truncated or unfinished '
                              'file): recovered by scanning up to the last complete chunk')
            return False
        summary_start, _summary_offset_start = struct.unpack_from('<QQ', tail, 9)
        if summary_start == 0 or not self.data_start <= summary_start <= self.size - 37:
            self.notes.append(f'{self.path.name}: footer without summary: scanned')
            return False
        f.seek(summary_start)
        summary = f.read(self.size - 37 - summary_start)
        stats = None
        chunk_ranges, meta_offsets = [], []
        try:
            off = 0
            while off + 9 <= len(summary):
                op, length = _REC.unpack_from(summary, off)
                start, end = off + 9, off + 9 + length
                if end > len(summary):
                    raise BagFormatError('summary record runs past the summary section')
                if op == OP_SCHEMA:
                    s = _parse_schema(summary, start)
                    self.schemas[s.id] = s
                elif op == OP_CHANNEL:
                    c = _parse_channel(summary, start)
                    self.channels[c.id] = c
                elif op == OP_STATISTICS:
                    stats = summary[start:end]
                elif op == OP_CHUNK_INDEX:
                    t0, t1 = struct.unpack_from('<QQ', summary, start)
                    chunk_ranges.append((t0, t1))
                elif op == OP_METADATA_INDEX:
                    moff, mlen = struct.unpack_from('<QQ', summary, start)
                    meta_offsets.append((moff, mlen))
                off = end
        except (BagFormatError, struct.error, UnicodeDecodeError) as exc:
            self.notes.append(f'{self.path.name}: unreadable summary ({exc}): scanned instead')
            self.schemas.clear()
            self.channels.clear()
            return False
        if stats is None:
            self.notes.append(f'{self.path.name}: summary without statistics: scanned')
            return False
        (msg_count, _n_schemas, _n_channels, _n_att, _n_meta, _n_chunks, t0, t1) = \
            struct.unpack_from('<QHIIIIQQ', stats, 0)
        (nbytes,) = _U32.unpack_from(stats, 42)
        counts = {}
        for i in range(nbytes // 10):
            cid, n = struct.unpack_from('<HQ', stats, 46 + 10 * i)
            counts[cid] = n
        self.counts = counts
        if msg_count:
            self.t_min, self.t_max = t0, t1
        self.chunk_ranges = chunk_ranges
        self.data_end = summary_start
        self.has_summary = True
        for moff, mlen in meta_offsets:
            f.seek(moff)
            rec = f.read(mlen)
            if len(rec) == mlen and rec and rec[0] == OP_METADATA:
                name, off = _str(rec, 9)
                values, _ = _map(rec, off)
                self.metadata.append((name, values))
        return True

    def _scan(self, f) -> None:
        """No usable summary: read every complete record, counting messages per channel."""
        counts: Dict[int, int] = {}
        t_min = t_max = None
        n_chunks = 0
        for kind, payload in self.iter_data(f, scanning=True):
            if kind == 'chunk':
                try:
                    payload = self.chunk_records(payload)
                except BagFormatError as exc:
                    self.notes.append(str(exc) + ': dropped from there on')
                    break
                n_chunks += 1
            if payload:
                chunk_min = chunk_max = None
                for cid, _seq, lt, _pt, _data in payload:
                    counts[cid] = counts.get(cid, 0) + 1
                    chunk_min = lt if chunk_min is None or lt < chunk_min else chunk_min
                    chunk_max = lt if chunk_max is None or lt > chunk_max else chunk_max
                if chunk_min is not None:
                    self.chunk_ranges.append((chunk_min, chunk_max))
                    t_min = chunk_min if t_min is None else min(t_min, chunk_min)
                    t_max = chunk_max if t_max is None else max(t_max, chunk_max)
        self.counts = counts
        self.t_min, self.t_max = t_min, t_max
        self.notes.append(f'{self.path.name}: recovered {sum(counts.values())} messages '
                          f'from {n_chunks} complete chunk(s)')

    # data section ---------------------------------------------------------------------------
    def iter_data(self, f, scanning: bool = False):
        """Yield ('chunk', decompressed records bytes) for each complete chunk and
        ('loose', [(cid, seq, log, pub, data), ...]) for runs of un-chunked messages;
        when `scanning`, register top-level schemas/channels/metadata found on the way."""
        f.seek(self.data_start)
        pos = self.data_start
        end = self.data_end
        loose = []
        while pos + 9 <= end:
            head = f.read(9)
            if len(head) < 9:
                break
            op, length = _REC.unpack_from(head, 0)
            if pos + 9 + length > end:
                if scanning:
                    self.notes.append(f'{self.path.name}: record (opcode 0x{op:02x}) at byte '
                                      f'{pos} is cut off: dropped')
                break
            if op == OP_CHUNK:
                body = f.read(length)
                try:
                    data = self._chunk_data(body, pos)
                except BagFormatError as exc:
                    if scanning:
                        self.notes.append(str(exc) + ': dropped from there on')
                    break
                if loose:
                    yield 'loose', loose
                    loose = []
                yield 'chunk', data
            elif op == OP_MESSAGE:
                body = f.read(length)
                cid, seq, lt, pt = _MSG.unpack_from(body, 0)
                loose.append((cid, seq, lt, pt, body[22:]))
            elif op == OP_SCHEMA and scanning:
                s = _parse_schema(f.read(length))
                self.schemas[s.id] = s
            elif op == OP_CHANNEL and scanning:
                c = _parse_channel(f.read(length))
                self.channels[c.id] = c
            elif op == OP_METADATA and scanning:
                body = f.read(length)
                name, off = _str(body, 0)
                values, _ = _map(body, off)
                self.metadata.append((name, values))
            elif op in (OP_FOOTER, OP_DATA_END):
                break
            else:
                f.seek(length, 1)
            pos += 9 + length
        if loose:
            yield 'loose', loose

    def _chunk_data(self, body: bytes, pos: int) -> bytes:
        """The decompressed, CRC-checked records of the chunk record `body` at byte `pos`."""
        try:
            _t0, _t1, usize, crc = struct.unpack_from('<QQQI', body, 0)
            compression, off = _str(body, 28)
            (rlen,) = _U64.unpack_from(body, off)
            off += 8
            if off + rlen > len(body):
                raise BagFormatError(f'{self.path.name}: chunk at byte {pos} is cut off')
            data = _decompress(compression, body[off:off + rlen], usize)
        except BagFormatError:
            raise
        except Exception as exc:  # noqa: BLE001 - corrupt compressed data, struct errors
            raise BagFormatError(f'{self.path.name}: chunk at byte {pos} is unreadable '
                                 f'({type(exc).__name__}: {exc})') from None
        if len(data) != usize:
            raise BagFormatError(f'{self.path.name}: chunk at byte {pos} decompresses to '
                                 f'{len(data)} bytes, expected {usize}')
        if crc and zlib.crc32(data) != crc:
            raise BagFormatError(f'{self.path.name}: chunk at byte {pos} fails its CRC check')
        return data

    def _register(self, op: int, record) -> None:
        if op == OP_SCHEMA:
            s = _parse_schema(record)
            self.schemas.setdefault(s.id, s)
        elif op == OP_CHANNEL:
            c = _parse_channel(record)
            self.channels.setdefault(c.id, c)

    def chunk_records(self, data: bytes) -> list:
        """[(cid, seq, log, pub, data)] of the messages in decompressed chunk records."""
        out = []
        off, n = 0, len(data)
        unpack_rec, unpack_msg = _REC.unpack_from, _MSG.unpack_from
        while off + 9 <= n:
            op, length = unpack_rec(data, off)
            start = off + 9
            off = start + length
            if off > n:
                raise BagFormatError(f'{self.path.name}: chunk holds a cut-off record')
            if op == OP_MESSAGE:
                cid, seq, lt, pt = unpack_msg(data, start)
                out.append((cid, seq, lt, pt, data[start + 22:off]))
            elif op in (OP_SCHEMA, OP_CHANNEL):
                self._register(op, data[start:off])
        return out

    def chunk_messages(self, data: bytes, accept: dict, out: list) -> bool:
        """Append RawMessage of the accepted channels ({cid: (topic, type) or None}) found in
        decompressed chunk records to `out`; True if they came in log-time order."""
        off, n = 0, len(data)
        unpack_rec, unpack_msg = _REC.unpack_from, _MSG.unpack_from
        append, get = out.append, accept.get
        prev, ordered = -1, True
        missing = object()
        while off + 9 <= n:
            op, length = unpack_rec(data, off)
            start = off + 9
            off = start + length
            if op == OP_MESSAGE:
                cid, _seq, lt, pt = unpack_msg(data, start)
                info = get(cid, missing)
                if info is None:
                    continue
                if info is missing:
                    raise KeyError(cid)      # the caller resolves the channel and retries
                append(RawMessage(info[0], info[1], data[start + 22:off], lt, pt))
                if lt < prev:
                    ordered = False
                prev = lt
            elif op in (OP_SCHEMA, OP_CHANNEL):
                self._register(op, data[start:off])
        if off > n:
            raise BagFormatError(f'{self.path.name}: chunk holds a cut-off record')
        return ordered

    def time_sorted_chunks(self) -> bool:
        """True when chunks do not overlap in log time and come in time order."""
        last = -1
        for t0, t1 in self.chunk_ranges:
            if t0 < last:
                return False
            last = t1
        return True
