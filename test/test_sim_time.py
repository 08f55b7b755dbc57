"""Simulated time over real DDS: replay clock:=true publishes /clock from the bag's time; an estimator
and a recorder with use_sim_time:=true run on it. A bag replayed at rate 2 gives the same estimates
as at rate 1, and in simulated time the same input rate (100 Hz, not 200), the same recorded log
times (the bag's, not the wall clock's) and diagnostics stamped in the bag's time.

Issue 13: replay published no /clock, so use_sim_time workflows (as with ros2 bag play --clock)
failed. Oracles: the source bag (its stamps and log times), the recorded bags read with rosbags,
and the rate-1 run for the rate-2 run. Every wait is bounded.
"""
import signal

import numpy as np
import pytest
from node_helpers import (
    Probe,
    diag_values,
    output_of,
    read_rosbags,
    stamps_of,
    start,
    stop,
    wait_exit,
    wait_for_text,
)

TOPIC = '/contact/material_3/measured_state'
OUT = '/contact_estimator/wrench'
N = 101


@pytest.fixture(scope='module')
def contact_bag(tmp_path_factory):
    """A 1 s, 100 Hz contact bag of material_3 (log time = stamp = onset + t)."""
    from contact_estimator.config import deep_update, load_config
    from contact_estimator.data.contact_bag import write_contact_bag
    from contact_estimator.data.synthetic import synthetic_contact_data
    from contact_estimator.physics.materials import load_materials
    cfg = deep_update(load_config('dataset'), {'time': {'t_end': 1.0}})
    mats = [m for m in load_materials() if m.name == 'material_3']
    data = synthetic_contact_data(mats, cfg, noise_sigma=0.01, seed=2)
    return write_contact_bag(tmp_path_factory.mktemp('simtime') / 'bag', data)


def _run(rate, bag, model, env, tmp_path, probe):
    """replay (clock, rate) -> estimator (sim time) -> recorder (sim time); the recorded bag and the
    estimator's last diagnostics (STALE once the replay and its /clock stopped)."""
    tag = f'rate{rate:g}'
    out = tmp_path / f'{tag}_rec'
    sim = {'use_sim_time': True}
    probe.diags.clear()
    est = start('estimator_node', 'contact_estimator',
                dict(sim, mode='trajectory', model_path=str(model), input_topic=TOPIC, diagnostics_period=0.1, mismatch_warn=0.0),
                env, tmp_path, f'{tag}_est')
    rec = start('recorder_node', 'contact_recorder',
                dict(sim, output=str(out), topics=[OUT, '/clock', '/diagnostics'], discovery_period=0.1),
                env, tmp_path, f'{tag}_rec')
    try:
        wait_for_text(rec, f'recording {OUT}', 45)
        probe.spin_until(lambda: probe.node.count_publishers(OUT) >= 1, 20, 'the estimator output')
        rep = start('replay_node', 'contact_replay',
                    {'source': 'bag', 'bag_path': str(bag), 'rate': rate, 'clock': True, 'linger': 0.2,
                     'include_topics': [TOPIC], 'wait_for_subscribers': [f'{TOPIC}=1', '/clock=2'],
                     'wait_timeout': 30.0}, env, tmp_path, f'{tag}_rep')
        assert wait_exit(rep, 60) == 0, output_of(rep)
        assert 'timed out' not in output_of(rep), output_of(rep)
        # STALE after the last estimate: the estimates were published >= 0.5 s ago (the recorder,
        # reliable, has them by now).
        last = probe.diag_with(lambda lv, m, v: v.get('estimated') == str(N) and lv == 3, 20,
                               f'rate {rate}: STALE after {N} estimates')
        assert stop(rec, signal.SIGINT) == 0, output_of(rec)
    finally:
        for proc in (rec, est):
            if proc.poll() is None:
                stop(proc, signal.SIGINT)
    for proc in (est, rec):
        assert proc.returncode == 0 and 'Traceback' not in output_of(proc), output_of(proc)
    return read_rosbags(out), last


def test_replay_clock_rate_2_gives_the_same_estimates_as_rate_1(ros_env, tmp_path, tiny_model, contact_bag,
                                                               rclpy_context):
    from diagnostic_msgs.msg import DiagnosticArray
    from geometry_msgs.msg import WrenchStamped
    from rclpy.serialization import deserialize_message
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import JointState
    src = stamps_of([deserialize_message(b, JointState) for b in read_rosbags(contact_bag)[TOPIC][1]])
    assert len(src) == N
    probe = Probe(rclpy_context, prefix='/simtime_probe')
    runs = {}
    try:
        for rate in (1.0, 2.0):
            recorded, last = _run(rate, contact_bag, tiny_model, ros_env, tmp_path, probe)
            clocks = [deserialize_message(b, Clock).clock for b in recorded['/clock'][1]]
            diags = [deserialize_message(b, DiagnosticArray) for b in recorded['/diagnostics'][1]]
            runs[rate] = ([deserialize_message(b, WrenchStamped) for b in recorded[OUT][1]],
                          np.array([c.sec * 10**9 + c.nanosec for c in clocks], dtype=np.int64),
                          diags, _log_times(tmp_path / f'rate{rate:g}_rec'), last)
    finally:
        probe.close()
    for rate, (wrench, clock, diags, log_times, last) in runs.items():
        assert len(wrench) == N and np.array_equal(stamps_of(wrench), src), (rate, len(wrench))
        # /clock is the bag's time: from its start, never backwards, not beyond its end.
        assert len(clock) > 10 and np.all(np.diff(clock) >= 0), rate
        assert src[0] <= clock[0] and clock[-1] <= src[-1] + 50_000_000, (rate, clock[0] - src[0], clock[-1] - src[-1])
        # The recorder logs messages at their /clock time (the wall clock is years away). The bound
        # is loose on purpose: on a loaded machine (load 24 on 2 cores) delivery lagged 0.34 s.
        lag = log_times[OUT] - stamps_of(wrench)
        assert np.all(np.abs(lag) < 5_000_000_000), (rate, lag.min(), lag.max())
        # Diagnostics (once input came) are stamped in the bag's time, the input rate is the bag's
        # 100 Hz in simulated time (at rate 2 the wall-clock rate is 200 Hz).
        values = [diag_values(d) for d in diags]
        came = [i for i, (_l, _m, v) in enumerate(values) if int(v['received']) > 0]
        came_stamps = stamps_of([diags[i] for i in came])
        assert came and src[0] <= came_stamps.min() and came_stamps.max() <= src[-1] + 100_000_000, rate
        flowing = [float(values[i][2]['input_rate_hz']) for i in came if 10 <= int(values[i][2]['received']) < N]
        assert flowing and all(70.0 <= r <= 130.0 for r in flowing), (rate, flowing)
        assert all(v['sim_time'] == 'True' for _l, _m, v in values)
        # The replay ended: /clock stopped, and the estimator says so.
        assert 'simulated time stopped' in last[1] and f'no input on {TOPIC}' in last[1], last
    # Same estimates, value for value.
    pairs = [((a.wrench.force.z, a.wrench.force.x), (b.wrench.force.z, b.wrench.force.x))
             for a, b in zip(runs[1.0][0], runs[2.0][0])]
    assert all(a == b for a, b in pairs)


def _log_times(bag):
    from rosbags.rosbag2 import Reader
    out = {}
    with Reader(bag) as reader:
        for conn, t, _raw in reader.messages():
            out.setdefault(conn.topic, []).append(t)
    return {k: np.array(v, dtype=np.int64) for k, v in out.items()}
