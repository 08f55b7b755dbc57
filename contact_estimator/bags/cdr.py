"""Fast CDR encoding/decoding of fixed-layout stamped messages (JointState, WrenchStamped) and
header-stamp patching of raw CDR bytes (ROS-free, numpy).
"""
import struct
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np


# --- fast CDR decoding of the two fixed-layout stream types --------------------------------------
def _align(off: int, n: int) -> int:
    """Align absolute offset `off` to `n` (CDR alignment counts from after the 4-byte header)."""
    rel = off - 4
    return off + ((-rel) % n)


def _parse_header(buf, const: list) -> Tuple[int, int, str, int]:
    if len(buf) < 16 or buf[0] != 0 or buf[1] != 1:
        raise ValueError('not little-endian plain CDR (encapsulation 0x0001)')
    const.append((0, 2))
    sec, nsec, n = struct.unpack_from('<iII', buf, 4)
    off = 16
    if n < 1 or off + n > len(buf):
        raise ValueError('bad frame_id length')
    const.append((12, 16 + n))
    frame = bytes(buf[off:off + n - 1]).decode('utf-8')
    return sec, nsec, frame, off + n


def parse_joint_state(buf) -> dict:
    """One JointState from CDR bytes (tolerates rclpy's padding bytes and trailing bytes).

    Returns sec, nanosec, frame_id, name, position, velocity, effort and the byte layout
    (`const`: ranges that must equal across same-shaped messages; `fields`: float64 ranges).
    """
    const, fields = [], {}
    sec, nsec, frame, off = _parse_header(buf, const)
    off = _align(off, 4)
    (count,) = struct.unpack_from('<I', buf, off)
    const.append((off, off + 4))
    off += 4
    names = []
    for _ in range(count):
        off = _align(off, 4)
        (n,) = struct.unpack_from('<I', buf, off)
        if n < 1 or off + 4 + n > len(buf):
            raise ValueError('bad joint name length')
        const.append((off, off + 4 + n))
        names.append(bytes(buf[off + 4:off + 3 + n]).decode('utf-8'))
        off += 4 + n
    arrays = {}
    for key in ('position', 'velocity', 'effort'):
        off = _align(off, 4)
        (n,) = struct.unpack_from('<I', buf, off)
        const.append((off, off + 4))
        off += 4
        if n:
            off = _align(off, 8)
            if off + 8 * n > len(buf):
                raise ValueError(f'{key} array runs past the message end')
            arrays[key] = list(struct.unpack_from(f'<{n}d', buf, off))
            fields[key] = (off, n)
            off += 8 * n
        else:
            arrays[key] = []
    return {'sec': sec, 'nanosec': nsec, 'frame_id': frame, 'name': names, **arrays,
            'const': const, 'fields': fields}


def parse_wrench_stamped(buf) -> dict:
    """One WrenchStamped from CDR bytes: sec, nanosec, frame_id, force (3,), torque (3,)."""
    const = []
    sec, nsec, frame, off = _parse_header(buf, const)
    off = _align(off, 8)
    if off + 48 > len(buf):
        raise ValueError('wrench runs past the message end')
    values = struct.unpack_from('<6d', buf, off)
    return {'sec': sec, 'nanosec': nsec, 'frame_id': frame, 'force': list(values[:3]),
            'torque': list(values[3:]), 'const': const, 'fields': {'wrench': (off, 6)}}


def batch_decode(datas: List[bytes], parse, field: str, width: int):
    """Decode same-typed messages: stamps (N,) int64 ns, values (N, width), per-message names.

    Messages of equal length whose meaningful non-numeric bytes (lengths, strings, counts) equal
    those of the group's first message are decoded at once from a (N, L) byte matrix; any other
    message is parsed on its own.
    """
    n = len(datas)
    stamps = np.zeros(n, np.int64)
    values = np.full((n, width), np.nan)
    names: List[Optional[tuple]] = [None] * n
    by_len: Dict[int, List[int]] = {}
    for i, d in enumerate(datas):
        by_len.setdefault(len(d), []).append(i)
    for length, idx in by_len.items():
        first = parse(datas[idx[0]])
        rest = idx
        if field in first['fields'] and first['fields'][field][1] == width and len(idx) > 1:
            mat = np.frombuffer(b''.join(datas[i] for i in idx), np.uint8).reshape(len(idx), length)
            cols = np.concatenate([np.arange(a, b) for a, b in first['const']])
            same = np.all(mat[:, cols] == mat[0, cols], axis=1)
            good = np.flatnonzero(same)
            sel = np.asarray(idx)[good]
            sub = mat[good]
            sec = np.ascontiguousarray(sub[:, 4:8]).view('<i4')[:, 0].astype(np.int64)
            nsec = np.ascontiguousarray(sub[:, 8:12]).view('<u4')[:, 0].astype(np.int64)
            stamps[sel] = sec * 10**9 + nsec
            off = first['fields'][field][0]
            values[sel] = np.ascontiguousarray(sub[:, off:off + 8 * width]).view('<f8')
            key = tuple(first.get('name', ()))
            for i in sel:
                names[i] = key
            rest = [idx[j] for j in np.flatnonzero(~same)]
        for i in rest:
            msg = parse(datas[i])
            stamps[i] = msg['sec'] * 10**9 + msg['nanosec']
            vals = msg['force'] + msg['torque'] if field == 'wrench' else msg[field]
            if len(vals) != width:
                raise ValueError(f'expected {width} {field} values, got {len(vals)}')
            values[i] = vals
            names[i] = tuple(msg.get('name', ()))
    return stamps, values, names


def decode_joint_states(datas: List[bytes], names: Sequence[str], topic: str = 'JointState'):
    """(stamps_ns (N,), values (N, len(names))) with columns ordered as `names`."""
    if not datas:
        return np.zeros(0, np.int64), np.zeros((0, len(names)))
    first = parse_joint_state(datas[0])
    width = len(first['position'])
    try:
        stamps, pos, msg_names = batch_decode(datas, parse_joint_state, 'position', width)
    except (ValueError, struct.error) as exc:
        raise ValueError(f'{topic}: undecodable JointState message: {exc}') from None
    out = np.empty((len(datas), len(names)))
    groups: Dict[tuple, List[int]] = {}
    for i, key in enumerate(msg_names):
        groups.setdefault(key, []).append(i)
    for key, rows in groups.items():
        if not key and pos.shape[1] == len(names):
            key = tuple(names)      # unnamed joints: positions in the documented order
        missing = [n for n in names if n not in key]
        if missing:
            raise ValueError(f'{topic}: JointState names {list(key)} lack {missing} '
                             f'(expected name={list(names)})')
        rows = np.asarray(rows)
        out[rows] = pos[rows][:, [key.index(n) for n in names]]
    return stamps, out


class FixedLayoutEncoder:
    """Fast CDR encoding of a stamped fixed-shape message (JointState with fixed names,
    WrenchStamped): mcap_ros2's encoder serializes a template once, each message then patches
    the stamp and the float64 payload into a copy. Byte-identical to encoding every message with
    mcap_ros2 (test_bags checks it)."""

    _STAMP = struct.Struct('<iI')

    def __init__(self, encode, template_msg: dict, parse, field: str):
        self.template = bytes(encode(template_msg))
        layout = parse(self.template)
        self.offset, width = layout['fields'][field]
        self.width = width
        self._values = struct.Struct(f'<{width}d')

    def __call__(self, stamp_ns: int, values) -> bytes:
        sec, nsec = divmod(int(stamp_ns), 10**9)
        if not -2**31 <= sec < 2**31:
            raise ValueError(f'stamp {stamp_ns} ns does not fit a builtin_interfaces/Time')
        buf = bytearray(self.template)
        self._STAMP.pack_into(buf, 4, sec, nsec)
        self._values.pack_into(buf, self.offset, *values)
        return bytes(buf)


def decode_wrenches(datas: List[bytes], topic: str = 'WrenchStamped'):
    """(stamps_ns (N,), force (N, 3), torque (N, 3))."""
    if not datas:
        return np.zeros(0, np.int64), np.zeros((0, 3)), np.zeros((0, 3))
    try:
        stamps, vals, _ = batch_decode(datas, parse_wrench_stamped, 'wrench', 6)
    except (ValueError, struct.error) as exc:
        raise ValueError(f'{topic}: undecodable WrenchStamped message: {exc}') from None
    return stamps, vals[:, :3], vals[:, 3:]


# ---------------------------------------------------------------- CDR header patching
def restamp_cdr(data: bytes, stamp_ns: int) -> Optional[bytes]:
    """CDR bytes of a Header-first message with header.stamp replaced; None if not plain CDR."""
    if len(data) < 12 or data[0] != 0:
        return None
    if data[1] == 1:
        fmt = '<iI'
    elif data[1] == 0:
        fmt = '>iI'
    else:
        return None
    sec, nsec = divmod(int(stamp_ns), 1_000_000_000)
    return data[:4] + struct.pack(fmt, sec, nsec) + data[12:]


def read_cdr_stamp(data: bytes) -> Optional[int]:
    if len(data) < 12 or data[0] != 0 or data[1] not in (0, 1):
        return None
    sec, nsec = struct.unpack('<iI' if data[1] == 1 else '>iI', data[4:12])
    return sec * 1_000_000_000 + nsec
