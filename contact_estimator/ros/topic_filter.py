"""Topic selection shared by the replay and recorder nodes: fnmatch patterns, remaps, wait rules."""
import fnmatch
from typing import Dict, List, Sequence, Tuple


def topic_selected(topic: str, include: Sequence[str], exclude: Sequence[str]) -> bool:
    """True if `topic` matches `include` (empty = every topic) and not `exclude` (exact or fnmatch)."""
    def match(patterns):
        return any(topic == p or fnmatch.fnmatchcase(topic, p) for p in patterns)
    return (not include or match(include)) and not match(exclude)


def parse_remap(entries: Sequence[str]) -> Dict[str, str]:
    """{'FROM': 'TO'} of entries 'FROM:=TO' (ValueError naming a bad entry)."""
    out = {}
    for entry in entries:
        src, sep, dst = entry.partition(':=')
        if not sep or not src or not dst:
            raise ValueError(f"remap entry {entry!r} must be 'FROM:=TO'")
        out[src] = dst
    return out


def parse_wait_rules(entries: Sequence[str]) -> List[Tuple[str, int]]:
    """[(topic or '*', n)] of entries 'TOPIC=N' / '*=N' (ValueError naming a bad entry)."""
    rules = []
    for entry in entries:
        topic, sep, n = entry.rpartition('=')
        if not sep or not topic or not n.isdigit():
            raise ValueError(f"wait_for_subscribers entry {entry!r} must be 'TOPIC=N' or '*=N'")
        rules.append((topic, int(n)))
    return rules
