"""`bag info`: what `ros2 bag info` prints, from BagReader (ROS-free).

Files, size, storage, ROS distro, duration, start and end (local time, as ros2 bag info; the
epoch seconds in brackets), message count, one line per topic (type, count, serialization format
and the offered QoS: reliability, durability, history and depth), service event topics
(``<service>/_service_event``) listed apart as rosbag2 Jazzy does, and the reader's notes
(recovered files, corrupt chunks). `bag_info(path)` returns the same as a dict (``--json``).
"""
import time
from typing import List, Optional

from contact_estimator.bags.reader import BagReader, TopicInfo

SERVICE_EVENT_SUFFIX = '/_service_event'


def _size(n: int) -> str:
    for unit in ('B', 'KiB', 'MiB', 'GiB'):
        if n < 1024 or unit == 'GiB':
            return f'{n:.1f} {unit}' if unit != 'B' else f'{n} B'
        n /= 1024
    return f'{n} B'  # pragma: no cover


def _stamp(ns: Optional[int]) -> str:
    if ns is None:
        return '-'
    sec, nsec = divmod(int(ns), 10**9)
    return f'{time.strftime("%b %d %Y %H:%M:%S", time.localtime(sec))}.{nsec:09d} ({sec}.{nsec:09d})'


def qos_summary(info: TopicInfo) -> str:
    """'reliable, volatile, keep_last 10' of the first offered profile ('' when none)."""
    if not info.offered_qos_profiles:
        return ''
    q = info.offered_qos_profiles[0]
    history = q['history'] + (f' {q["depth"]}' if q['history'] == 'keep_last' else '')
    more = f' (+{len(info.offered_qos_profiles) - 1} more)' if len(info.offered_qos_profiles) > 1 \
        else ''
    return f'{q["reliability"]}, {q["durability"]}, {history}{more}'


def bag_info(path) -> dict:
    """The bag's summary (see module docstring) as plain data."""
    bag = path if isinstance(path, BagReader) else BagReader(path)
    start, end = bag.start_time_ns, bag.end_time_ns
    topics = [{'name': t.name, 'type': t.type, 'count': t.count,
               'serialization_format': t.serialization_format, 'qos': qos_summary(t),
               'offered_qos_profiles': t.offered_qos_profiles, 'type_hash': t.type_hash}
              for t in sorted(bag.topics.values(), key=lambda t: t.name)]
    meta = bag.metadata
    return {'path': str(bag.path), 'files': [p.name for p in bag.file_paths],
            'size_bytes': sum(p.stat().st_size for p in bag.file_paths),
            'storage_identifier': meta.storage_identifier if meta else 'mcap',
            'metadata_version': meta.version if meta else None,
            'ros_distro': (meta.ros_distro if meta else '') or '',
            'start_ns': start, 'end_ns': end,
            'duration_ns': (end - start) if start is not None else 0,
            'message_count': bag.message_count,
            'topics': [t for t in topics if not t['name'].endswith(SERVICE_EVENT_SUFFIX)],
            'services': [t for t in topics if t['name'].endswith(SERVICE_EVENT_SUFFIX)],
            'recovered': bag.recovered, 'notes': bag.notes,
            'custom_data': bag.custom_data}


def info_lines(info: dict) -> List[str]:
    """`info` as `ros2 bag info` lays it out."""
    d = info['duration_ns']
    lines = [f'Files:             {info["files"][0] if info["files"] else ""}']
    lines += [f'                   {name}' for name in info['files'][1:]]
    lines += [f'Bag size:          {_size(info["size_bytes"])}',
              f'Storage id:        {info["storage_identifier"]}',
              f'ROS Distro:        {info["ros_distro"] or "unknown"}',
              f'Duration:          {d // 10**9}.{d % 10**9:09d}s',
              f'Start:             {_stamp(info["start_ns"])}',
              f'End:               {_stamp(info["end_ns"])}',
              f'Messages:          {info["message_count"]}']
    if not info['topics']:
        lines.append('Topic information:')
    for i, t in enumerate(info['topics']):
        qos = f' | QoS: {t["qos"]}' if t['qos'] else ''
        lines.append(f'{"Topic information: " if i == 0 else " " * 19}Topic: {t["name"]} | '
                     f'Type: {t["type"]} | Count: {t["count"]} | '
                     f'Serialization Format: {t["serialization_format"]}{qos}')
    lines.append(f'Service:           {len(info["services"])}')
    for i, s in enumerate(info['services']):
        name = s['name'][:-len(SERVICE_EVENT_SUFFIX)]
        lines.append(f'{"Service information: " if i == 0 else " " * 21}Service: {name} | '
                     f'Type: {s["type"]} | Event Count: {s["count"]} | '
                     f'Serialization Format: {s["serialization_format"]}')
    if info['recovered'] or info['notes']:
        lines.append('Notes:             ' + ('recovered (a file was cut or a chunk dropped); '
                                             'see `bag reindex`' if info['recovered'] else ''))
        lines += [f'  {n}' for n in info['notes']]
    return lines

