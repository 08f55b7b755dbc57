"""The observer's /diagnostics over real DDS, the classical LuGre EKF on a material_5 stream under a
push it was not tuned on: with the right material WARN in at most 1 % of the diagnostic periods;
told material_1 (at run time) WARN with the NIS rule within 1 s; the input stops: ERROR.

Oracle: the documented rules (ros/health.py) and the chi-square band of the normalised innovation
squared (observer/nis.py). Every wait is bounded. The probe reads diagnostics only (progress from
their `estimated` count): this test is about the diagnostics."""
import signal
import time

from node_helpers import diag_values, output_of, start, stop, wait_exit
from observer_node_helpers import ObserverProbe, replay_params, shift_bag

WARN, ERROR = 1, 2
PERIOD = 0.1
RATE = 2.0                        # replay speed: the 100 Hz stream arrives at 200 Hz


def _estimated(probe) -> int:
    return int(probe.last_diag()[2].get('estimated', 0))


def _levels(probe, since: int):
    return [diag_values(a)[:2] for a in probe.diags[since:]]


def test_nis_warn_on_a_wrong_material_and_error_when_the_input_stops(ros_env, tmp_path, rclpy_context):
    bag, s, std = shift_bag(tmp_path, 'material_5', t_end=30.0, seed=5)
    probe = ObserverProbe(rclpy_context, outputs=False)
    est = start('estimator_node', 'contact_estimator',
                {'material': 'material_5', 'input_topic': '/contact/material_5/measured_state',
                 'force_topic': '/contact/material_5/applied_force', 'noise_delta': float(std[0]),
                 'noise_v': float(std[1]), 'expected_rate': 100.0 * RATE, 'min_rate_ratio': 0.5,
                 'diagnostics_period': PERIOD}, ros_env, tmp_path, 'health')
    try:
        probe.diag_with(lambda lv, m, v: True, 45, 'the estimator diagnostics')
        rep = start('replay_node', 'contact_replay', replay_params(bag, 'material_5', RATE), ros_env, tmp_path, 'rep')
        probe.spin_until(lambda: _estimated(probe) >= 1, 45, 'the first estimate')
        first = len(probe.diags)
        # the right material for 9 s (~90 periods, 18 s of the stream)
        probe.spin_until(lambda: _estimated(probe) >= 100 * RATE * 9.0, 30,
                         lambda: f'9 s of estimates ({_estimated(probe)} so far)')
        right = [lv for lv, _ in _levels(probe, first)]
        warned = [m for lv, m in _levels(probe, first) if lv == WARN]
        print(f'right material: WARN in {len(warned)} of {len(right)} periods {warned[:3]}')
        assert len(right) >= 60 and len(warned) <= 0.01 * len(right), warned
        # the wrong material: the observer restarts with material_1's model; WARN (NIS) within 1 s
        mark = len(probe.diags)
        assert probe.set_param('material', 'material_1').successful
        t_set = time.monotonic()
        probe.spin_until(lambda: any(lv == WARN and 'normalised innovation squared' in m
                                     for lv, m in _levels(probe, mark)), 5, 'the NIS WARN')
        latency = time.monotonic() - t_set
        print(f'wrong material: NIS WARN after {latency:.2f} s: {_levels(probe, mark)[-1][1]}')
        assert latency <= 1.0
        # the input stops: ERROR after error_periods / expected_rate = 0.5 s, naming both topics
        assert wait_exit(rep, 40) == 0, output_of(rep)
        level, message, vals = probe.diag_with(lambda lv, m, v: lv == ERROR, 10, 'ERROR after the input stopped')
        assert 'no input on /contact/material_5/measured_state for' in message, message
        assert '/contact/material_5/applied_force for' in message and 'ERROR after 0.5 s' in message, message
        assert int(vals['received']) == len(s.t) == int(vals['estimated']) + int(vals['dropped']), vals
        assert est.poll() is None, output_of(est)
    finally:
        probe.close()
        rc = stop(est, signal.SIGINT)
    assert rc == 0 and 'Traceback' not in output_of(est), output_of(est)
