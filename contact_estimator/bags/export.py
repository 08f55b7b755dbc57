"""`bag export --csv DIR`: one CSV file per topic with the messages' fields flattened (ROS-free).

Messages are decoded with the public ``mcap_ros2.decoder.DecoderFactory`` from the bag's own
schemas, so types that are not installed export too. Columns (documented choice):

- ``log_time_ns``, ``publish_time_ns``: the MCAP message times;
- nested fields as dotted names (``wrench.force.z``, ``header.frame_id``);
- a ``builtin_interfaces/Time`` or ``Duration`` (any field holding exactly ``sec`` and ``nanosec``,
  such as ``header.stamp``) as one integer column in nanoseconds, named after the field;
- arrays as indexed columns (``position.0``, ``position.1``, ...; ``values.0.key`` for arrays of
  messages); a topic whose arrays change length gets the union of the columns, empty cells where a
  message has fewer elements. ``byte[]``/``uint8[]`` arrays (blobs, images) are one hex cell;
- floats as Python's shortest round-trip repr, booleans as ``true``/``false``.

Columns appear in the order they are first seen. File names: the topic without its leading slash,
``/`` replaced by ``.`` (``/contact/material_1/measured_state`` -> ``contact.material_1.measured_state.csv``).
Messages that cannot be decoded are skipped and counted (BagReader.decoded).
"""
import csv
import json
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, Iterable, List, Optional

from contact_estimator.bags.reader import BagReader

TIME_FIELDS = ('nanosec', 'sec')        # sorted field names of builtin_interfaces/Time, Duration


def _fields(obj) -> Optional[List[str]]:
    slots = getattr(type(obj), '__slots__', None)
    if slots is not None:
        return list(slots)
    if hasattr(obj, '__dict__') and not isinstance(obj, type):
        return list(vars(obj))
    return None


def flatten(obj, prefix: str = '', out: Optional[Dict[str, object]] = None) -> Dict[str, object]:
    """{dotted column: cell value} of a decoded message (see module docstring)."""
    out = {} if out is None else out
    if isinstance(obj, (bytes, bytearray, memoryview)):
        out[prefix] = bytes(obj).hex()
    elif isinstance(obj, (list, tuple)):
        for i, item in enumerate(obj):
            flatten(item, f'{prefix}.{i}' if prefix else str(i), out)
    elif isinstance(obj, bool):
        out[prefix] = 'true' if obj else 'false'
    elif isinstance(obj, (int, float, str)):
        out[prefix] = obj
    else:
        names = _fields(obj)
        if names is None:
            out[prefix] = str(obj)
        elif tuple(sorted(names)) == TIME_FIELDS and prefix:
            out[prefix] = int(obj.sec) * 1_000_000_000 + int(obj.nanosec)
        else:
            for name in names:
                flatten(getattr(obj, name), f'{prefix}.{name}' if prefix else name, out)
    return out


def csv_name(topic: str) -> str:
    return topic.strip('/').replace('/', '.') + '.csv'


@dataclass
class TopicExport:
    topic: str
    type: str
    path: Path
    rows: int
    columns: List[str]


class _Spool:
    """Rows of one topic as JSON lines until every column is known."""

    def __init__(self, path: Path):
        self.path = path
        self.tmp = path.with_name('.' + path.name + '.rows')
        self.fh = open(self.tmp, 'w', encoding='utf-8')
        self.columns: Dict[str, None] = {'log_time_ns': None, 'publish_time_ns': None}
        self.rows = 0

    def add(self, raw, msg) -> None:
        row = {'log_time_ns': raw.log_time_ns, 'publish_time_ns': raw.publish_time_ns}
        flatten(msg, '', row)
        for key in row:
            if key not in self.columns:
                self.columns[key] = None
        self.fh.write(json.dumps(row) + '\n')
        self.rows += 1

    def finish(self) -> List[str]:
        self.fh.close()
        columns = list(self.columns)
        with open(self.tmp, encoding='utf-8') as src, \
                open(self.path, 'w', newline='', encoding='utf-8') as out:
            writer = csv.DictWriter(out, fieldnames=columns, restval='')
            writer.writeheader()
            for line in src:
                writer.writerow({k: repr(v) if isinstance(v, float) else v
                                 for k, v in json.loads(line).items()})
        os.unlink(self.tmp)
        return columns


def export_csv(path, out_dir, topics: Optional[Iterable[str]] = None) -> List[TopicExport]:
    """Write one CSV per topic of bag `path` into `out_dir` (see module docstring)."""
    bag = path if isinstance(path, BagReader) else BagReader(path)
    wanted = list(topics) if topics is not None else list(bag.topics)
    unknown = [t for t in wanted if t not in bag.topics]
    if unknown:
        raise KeyError(f'topics {unknown} not in bag {bag.path}; it has {sorted(bag.topics)}')
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    spools = {t: _Spool(out_dir / csv_name(t)) for t in wanted}
    try:
        for raw, msg in bag.decoded(wanted):
            spools[raw.topic].add(raw, msg)
    except BaseException:
        for s in spools.values():
            s.fh.close()
            s.tmp.unlink(missing_ok=True)
        raise
    result = []
    for topic, spool in spools.items():
        columns = spool.finish()
        result.append(TopicExport(topic, bag.topics[topic].type, spool.path, spool.rows, columns))
    return result
