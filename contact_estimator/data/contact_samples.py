"""Samples of the contact topics: decoded in batches while a bag is read, then checked (ROS-free).

The sample policy of `data.contact_bag.read_contact_bag` (documented there): NaN/Inf values,
duplicate stamps and stamps going backwards are errors (``on_invalid='raise'``) or dropped, logged
and counted (``'drop'``).
"""
import logging
from typing import Dict, List, Tuple

import numpy as np

from contact_estimator.bags.cdr import decode_joint_states, decode_wrenches
from contact_estimator.physics.lugre import STATE_NAMES

LOG = logging.getLogger(__name__)
ON_INVALID = ('raise', 'drop')


class TopicStream:
    """One contact topic read from a bag, decoded in batches as the messages arrive, into arrays
    sized from the bag's message count (so the message bytes of a long recording are never all
    held: read_contact_bag of a 1 kHz x 1 h log peaked at 2.2 GB before, see docs/bench)."""
    BATCH = 50_000

    def __init__(self, topic: str, kind: str, expected: int = 0):
        self.topic, self.kind = topic, kind
        self.pending: List[bytes] = []      # descriptor: every message, kept as bytes
        width = 1 if kind == 'applied_force' else len(STATE_NAMES)
        self._stamps = np.empty(max(int(expected), 0), np.int64)
        self._values = np.empty((len(self._stamps), width))
        self._n = 0

    def add(self, data: bytes) -> None:
        self.pending.append(data)
        if len(self.pending) >= self.BATCH and self.kind != 'descriptor':
            self._decode()

    def _decode(self) -> None:
        if self.kind == 'applied_force':
            stamps, force, _ = decode_wrenches(self.pending, self.topic)
            values = force[:, 2:3]                              # F_ext = force.z
        else:
            stamps, values = decode_joint_states(self.pending, STATE_NAMES, self.topic)
        end = self._n + len(stamps)
        if end > len(self._stamps):         # more messages than the bag said: grow
            grow = max(end, 2 * len(self._stamps))
            self._stamps = np.resize(self._stamps, grow)
            self._values = np.resize(self._values, (grow, self._values.shape[1]))
        self._stamps[self._n:end] = stamps
        self._values[self._n:end] = values
        self._n = end
        self.pending = []

    def __len__(self) -> int:
        return self._n + len(self.pending)

    def arrays(self) -> Tuple[np.ndarray, np.ndarray]:
        """(stamps ns (N,), values (N, 3) for JointState, (N, 1) force.z for WrenchStamped)."""
        if self.pending:
            self._decode()
        return self._stamps[:self._n], self._values[:self._n]


class Drops:
    """Invalid samples: raise, or drop and count them per material and reason."""

    def __init__(self, on_invalid: str):
        self.on_invalid = on_invalid
        self.counts: Dict[str, Dict[str, int]] = {}

    def handle(self, material: str, topic: str, reason: str, bad: np.ndarray, stamps,
               always_drop: bool = False) -> None:
        n = int(np.sum(bad))
        if not n:
            return
        first = int(np.asarray(stamps)[np.flatnonzero(bad)[0]])
        text = (f'{topic}: {n} sample(s) with {reason} (first at stamp {first // 10**9}.'
                f'{first % 10**9:09d})')
        if self.on_invalid == 'raise' and not always_drop:
            raise ValueError(text)
        LOG.warning('%s: dropped', text)
        self.counts.setdefault(material, {})
        self.counts[material][reason] = self.counts[material].get(reason, 0) + n


def order_bad(stamps: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """(duplicate, backwards) masks over stamps in bag order (first occurrence kept)."""
    n = len(stamps)
    dup = np.zeros(n, bool)
    back = np.zeros(n, bool)
    if n:
        running = np.maximum.accumulate(stamps)
        prev_max = np.concatenate([[np.iinfo(np.int64).min], running[:-1]])
        dup_or_back = stamps <= prev_max
        _, first_idx = np.unique(stamps, return_index=True)
        seen_before = np.ones(n, bool)
        seen_before[first_idx] = False
        dup = dup_or_back & seen_before
        back = dup_or_back & ~seen_before
    return dup, back


def clean_samples(material, topic, stamps, values, drops: Drops):
    """(stamps, values) without NaN/Inf samples and duplicate/backwards stamps (see Drops)."""
    if len(stamps) < 2 or np.all(np.diff(stamps) > 0):     # the usual case: no copies
        if np.isfinite(values).all():
            return stamps, values
    finite = np.all(np.isfinite(values), axis=1)
    drops.handle(material, topic, 'NaN/Inf values', ~finite, stamps)
    dup, back = order_bad(stamps)
    drops.handle(material, topic, 'duplicate stamps', dup, stamps)
    drops.handle(material, topic, 'stamps going backwards', back & ~dup, stamps)
    keep = finite & ~dup & ~back
    return stamps[keep], values[keep]
