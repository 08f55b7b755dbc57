"""Benchmark: replay -> recorder round trips of a burst bag, counting lost messages.

The bag stands in for the 8-topic split bag of rosbag2's test resources on which replay lost
messages at random (6 of 10 runs): 8 topics, split into several files, 6074 messages whose log
times all fall within 1 us, so the replay node publishes the whole bag at once. Topics carry
uneven counts (2000 ... 74), so the busiest one exceeds the publishers' history depth (1000).
Each run starts the recorder (our recorder node), replays the bag at rate 1 and compares what the
recorder wrote, read back with the mcap library, with the bag: lost = messages of the bag missing
from the recording, per run. Goal: 0 lost in every one of 20 consecutive runs (quick: 3).

Under load (`under_load`): the same round trip beside LOAD_HOGS busy-loop processes, alternating
the recorder's default drain_timeout with the 3 s drain it had before 2026-12-24 (the baseline,
measured in the same run): on a stop the recorder is thousands of messages behind, and what it
drains after the stop is logged ('drained N messages in S s').
"""
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Dict, Optional

from contact_estimator.bags.writer import BagWriter

RUNS, QUICK_RUNS = 20, 3
LOAD_RUNS, QUICK_LOAD_RUNS, LOAD_HOGS = 8, 1, 8        # per setting, alternating
OLD_DRAIN_S = 3.0          # the recorder's fixed drain limit before drain_timeout
# topic -> (type, message count): 6074 messages in all
TOPICS = {
    '/burst/strings': ('std_msgs/msg/String', 2000),
    '/burst/joint_states': ('sensor_msgs/msg/JointState', 1500),
    '/burst/wrenches': ('geometry_msgs/msg/WrenchStamped', 1000),
    '/burst/ints': ('std_msgs/msg/Int32', 600),
    '/burst/floats': ('std_msgs/msg/Float64', 400),
    '/burst/vectors': ('geometry_msgs/msg/Vector3Stamped', 300),
    '/burst/headers': ('std_msgs/msg/Header', 200),
    '/burst/status': ('diagnostic_msgs/msg/DiagnosticStatus', 74),
}
T0_NS = 1_700_000_000_000_000_000


def _message(type_name: str, i: int):
    from contact_estimator.ros.messages import message_class, ns_to_stamp
    msg = message_class(type_name)()
    if hasattr(msg, 'header'):
        ns_to_stamp(T0_NS + i, msg.header.stamp)
        msg.header.frame_id = f'frame_{i}'
    if type_name == 'std_msgs/msg/String':
        msg.data = f'burst message {i}'
    elif type_name in ('std_msgs/msg/Int32', 'std_msgs/msg/Float64'):
        msg.data = type(msg.data)(i)
    elif type_name == 'sensor_msgs/msg/JointState':
        msg.name, msg.position = ['delta', 'v', 'z'], [i * 1e-3, -i * 1e-3, 0.5]
    elif type_name == 'geometry_msgs/msg/WrenchStamped':
        msg.wrench.force.z = float(i)
    elif type_name == 'geometry_msgs/msg/Vector3Stamped':
        msg.vector.x = float(i)
    elif type_name == 'std_msgs/msg/Header':
        ns_to_stamp(T0_NS + i, msg.stamp)
        msg.frame_id = f'frame_{i}'
    elif type_name == 'diagnostic_msgs/msg/DiagnosticStatus':
        msg.name, msg.message = f'status {i}', 'burst'
    return msg


def write_burst_bag(path: Path, split_messages: int = 1000) -> Dict[str, int]:
    """Write the burst bag (split every `split_messages` messages); returns {topic: count}.

    Messages are interleaved round robin over the topics; message n of the bag has log time
    T0 + n * 1000 // total ns, so all 6074 lie within 1 us."""
    from rclpy.serialization import serialize_message
    total = sum(n for _t, n in TOPICS.values())
    queues = {topic: [serialize_message(_message(ty, i)) for i in range(n)]
              for topic, (ty, n) in TOPICS.items()}
    with BagWriter(path, split_messages=split_messages) as bag:
        for topic, (type_name, _n) in TOPICS.items():
            bag.add_topic(topic, type_name)
        n = 0
        while n < total:
            for topic, queue in queues.items():
                if queue:
                    bag.write_raw(topic, queue.pop(0), T0_NS + n * 1000 // total)
                    n += 1
    return {topic: count for topic, (_ty, count) in TOPICS.items()}


def read_counts(path: Path) -> Dict[str, int]:
    """{topic: messages} of a bag directory, read with the mcap library (not the project's reader)."""
    from mcap.reader import make_reader
    counts: Dict[str, int] = {}
    for f in sorted(Path(path).glob('*.mcap')):
        with open(f, 'rb') as stream:
            for _schema, channel, _message in make_reader(stream).iter_messages():
                counts[channel.topic] = counts.get(channel.topic, 0) + 1
    return counts


def round_trip(bag: Path, env: Dict[str, str], workdir: Path, tag: str, timeout: float = 60.0,
               recorder_params: Optional[dict] = None) -> dict:
    """Record while replaying `bag`; {'lost', 'recorded', 'wall_s', 'bag', 'drained'} of the run
    (drained: what the recorder wrote after the stop, from its log)."""
    from contact_estimator.ros.launch import node_output, start_node, stop_node, wait_node
    out = workdir / f'{tag}_bag'
    quiet = ('--disable-rosout-logs',)
    t0 = time.perf_counter()
    rec = start_node('recorder_node', 'contact_recorder',
                     {'output': str(out), 'topics': ['/burst/*'], 'discovery_period': 0.2,
                      **(recorder_params or {})}, env, workdir, f'{tag}_recorder', quiet)
    try:
        rep = start_node('replay_node', 'contact_replay',
                         {'source': 'bag', 'bag_path': str(bag), 'wait_for_subscribers': ['*=1'],
                          'wait_timeout': 30.0, 'linger': 0.2}, env, workdir, f'{tag}_replay', quiet)
        rc = wait_node(rep, timeout)
        if rc != 0:
            raise RuntimeError(f'replay exited with {rc}:\n{node_output(rep)[-2000:]}')
    finally:
        rc_rec = stop_node(rec)
    if rc_rec != 0:
        raise RuntimeError(f'recorder exited with {rc_rec}:\n{node_output(rec)[-2000:]}')
    wall = time.perf_counter() - t0
    recorded = read_counts(out)
    expected = {topic: n for topic, (_ty, n) in TOPICS.items()}
    lost = {t: n - recorded.get(t, 0) for t, n in expected.items() if recorded.get(t, 0) != n}
    drained = re.search(r'drained (\d+) messages in ([0-9.]+) s', node_output(rec))
    return {'lost': sum(lost.values()), 'lost_by_topic': lost, 'recorded': sum(recorded.values()),
            'wall_s': round(wall, 3), 'bag': str(out), 'replay_log': node_output(rep)[-400:],
            'drained': [int(drained.group(1)), float(drained.group(2))] if drained else None}


def under_load(bag: Path, env: Dict[str, str], work: Path, runs: int) -> dict:
    """Round trips beside LOAD_HOGS busy loops, alternating the default drain_timeout with the
    old 3 s limit: lost messages and what was drained after the stop, per setting."""
    settings = {'default': {}, f'drain {OLD_DRAIN_S:g} s (before 2026-12-24)': {'drain_timeout': OLD_DRAIN_S}}
    hogs = [subprocess.Popen([sys.executable, '-c', 'while True: pass']) for _ in range(LOAD_HOGS)]
    out = {name: {'lost_per_run': [], 'drained_per_run': []} for name in settings}
    try:
        for i in range(runs):
            for name, params in settings.items():
                res = round_trip(bag, env, work, f'load{i}_{"old" if params else "new"}',
                                 recorder_params=params)
                out[name]['lost_per_run'].append(res['lost'])
                out[name]['drained_per_run'].append(res['drained'])
                print(f'[replay_burst] under load, {name}: run {i + 1}/{runs} lost {res["lost"]}, '
                      f'drained {res["drained"]}', flush=True)
    finally:
        for h in hogs:
            h.kill()
            h.wait(timeout=10)
    for v in out.values():
        v['runs_with_loss'] = sum(1 for n in v['lost_per_run'] if n)
    return {'hogs': LOAD_HOGS, 'runs_per_setting': runs, 'settings': out,
            'goal': '0 lost in every run with the default', 'goal_met': not out['default']['runs_with_loss']}


def run(quick: bool = False) -> dict:
    from contact_estimator.ros.ros_env import isolated_env, reserved_domain
    runs = QUICK_RUNS if quick else RUNS
    own = None
    if os.environ.get('ROS_AUTOMATIC_DISCOVERY_RANGE') != 'LOCALHOST' or 'ROS_DOMAIN_ID' not in os.environ:
        own = reserved_domain(apply_to_os_environ=True)
        own.__enter__()
    try:
        env = isolated_env(int(os.environ['ROS_DOMAIN_ID']))
        work = Path(tempfile.mkdtemp(prefix='bench_replay_burst_'))
        bag = work / 'burst_bag'
        expected = write_burst_bag(bag)
        results = []
        for i in range(runs):
            res = round_trip(bag, env, work, f'run{i}')
            res.pop('replay_log')
            print(f'[replay_burst] run {i + 1}/{runs}: lost {res["lost"]} of {sum(expected.values())} '
                  f'({res["wall_s"]} s)', flush=True)
            results.append(res)
        lost = [r['lost'] for r in results]
        loaded = under_load(bag, env, work, QUICK_LOAD_RUNS if quick else LOAD_RUNS)
        return {'runs': runs, 'messages_per_run': sum(expected.values()), 'topics': len(expected),
                'bag_files': len(list(bag.glob('*.mcap'))), 'lost_per_run': lost,
                'runs_with_loss': sum(1 for n in lost if n), 'wall_s_per_run': [r['wall_s'] for r in results],
                'goal': '0 lost in every run, idle and under load',
                'goal_met': not any(lost) and loaded['goal_met'], 'under_load': loaded}
    finally:
        if own is not None:
            own.__exit__(None, None, None)
