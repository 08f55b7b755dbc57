"""Estimator over real DDS: a best-effort (SensorDataQoS) publisher is matched, and /diagnostics walks
through the levels as the input changes: OK at the expected rate, WARN below it, WARN on a model
mismatch, STALE once the input stops, WARN for a publisher with incompatible QoS; QoS overrides.

Issue 13: a SensorDataQoS publisher matched 0 subscriptions (0 of 50 messages estimated) while
/diagnostics said OK 'estimating (0.0 Hz)'; with the input stopped for 4 s it still said OK.
Oracles: the offline ContactModel.predict of the same checkpoint (inputs built from it, so the
mismatch is 0 until the test makes it large) and the documented rules (ros/health.py). Every wait
is bounded.
"""
import signal

import numpy as np
from node_helpers import Probe, output_of, start, stop

OK, WARN, STALE = 0, 1, 3
T0 = 1_800_000_000_000_000_000


def _samples(model, start_index, count, period_s, factor=1.0):
    """(stamp, measured) pairs whose measured state is the model's own prediction times `factor`."""
    t = (start_index + np.arange(count)) * period_s
    state = model.predict(model.material('material_3'), t).state() * factor
    return [(T0 + int(round(ti * 1e9)), list(map(float, s))) for ti, s in zip(t, state)]


def test_sensor_data_qos_publisher_and_every_diagnostics_level(ros_env, tmp_path, tiny_model, rclpy_context):
    from diagnostic_msgs.msg import DiagnosticStatus
    from rclpy.qos import qos_profile_sensor_data

    from contact_estimator.models.contact_model import ContactModel
    model = ContactModel.load(tiny_model)
    est = start('estimator_node', 'contact_estimator',
                {'mode': 'trajectory', 'model_path': str(tiny_model), 'input_topic': '/sensor/measured_state',
                 'descriptor_topic': '/sensor/descriptor', 'expected_rate': 50.0, 'diagnostics_period': 0.25},
                ros_env, tmp_path, 'est_levels')
    probe = Probe(rclpy_context, prefix='/sensor', input_qos=qos_profile_sensor_data)
    period = 0.02
    try:
        probe.spin_until(lambda: probe.pub.get_subscription_count() >= 1, 45, 'the estimator matching SensorDataQoS')
        # Before any input: STALE, naming the topic (was: OK 'estimating (0.0 Hz)').
        level, message, _ = probe.diag_with(lambda lv, m, v: lv == STALE, 20, 'STALE before any input')
        assert 'no input on /sensor/measured_state' in message and '1 publisher(s)' in message, message
        # 50 best-effort messages at 50 Hz: all 50 estimated (was: 0 of 50).
        probe.stream(50.0, _samples(model, 0, 50, period))
        probe.spin_until(lambda: len(probe.wrench) >= 50, 20, '50 estimates of 50 SensorDataQoS messages')
        assert len(probe.wrench) == 50
        # OK while the input comes at the expected rate with the model's own values.
        sent = 50
        sent += probe.stream(50.0, _samples(model, sent, 400, period), timeout=15, what='OK at 50 Hz',
                             until=lambda: probe.last_diag()[0] == OK and int(probe.last_diag()[2]['received']) > 100)
        level, message, vals = probe.last_diag()
        assert message.startswith('estimating (') and 40 <= float(vals['input_rate_hz']) <= 60, (message, vals)
        # WARN below min_rate_ratio x expected_rate (10 Hz < 0.8 x 50 Hz).
        sent += probe.stream(10.0, _samples(model, sent, 100, period), timeout=15, what='WARN at 10 Hz',
                             until=lambda: probe.last_diag()[0] == WARN and 'input rate' in probe.last_diag()[1])
        assert '< 40 Hz (0.8 x expected 50 Hz)' in probe.last_diag()[1], probe.last_diag()
        # WARN on model mismatch: measured values 3x the model's (normalised RMS error > 0.4).
        sent += probe.stream(50.0, _samples(model, sent, 400, period, factor=3.0), timeout=15, what='mismatch',
                             until=lambda: 'model mismatch' in probe.last_diag()[1])
        level, message, vals = probe.last_diag()
        assert level == WARN and float(vals['state_nrms_error_recent_delta']) > 0.4, (message, vals)
        # Input stops: STALE after stale_periods / expected_rate = 1 s.
        level, message, _ = probe.diag_with(lambda lv, m, v: lv == STALE, 10, 'STALE after the input stopped')
        assert 'no input on /sensor/measured_state for' in message and 'stale after 1 s' in message, message
        # A best-effort publisher on the (reliable, latched) descriptor topic: incompatible, said so.
        bad = probe.node.create_publisher(DiagnosticStatus, '/sensor/descriptor', qos_profile_sensor_data)
        probe.diag_with(lambda lv, m, v: 'a publisher of /sensor/descriptor offers incompatible QoS' in m, 20,
                        'the incompatible descriptor publisher in diagnostics')
        probe.node.destroy_publisher(bad)
        assert est.poll() is None, output_of(est)
    finally:
        probe.close()
        rc = stop(est, signal.SIGINT)
    log = output_of(est)
    assert rc == 0 and 'Traceback' not in log, log
    assert 'set qos_overrides./sensor/descriptor.subscription.' in log, log


def test_qos_override_of_the_input_subscription(ros_env, tmp_path, tiny_model, rclpy_context):
    """qos_overrides./o/measured_state.subscription.reliability:=reliable (rclpy QoSOverridingOptions):
    a best-effort publisher no longer matches (WARN naming it), a reliable one does."""
    from rclpy.qos import QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
    topic = '/o/measured_state'
    est = start('estimator_node', 'contact_estimator',
                {'mode': 'trajectory', 'model_path': str(tiny_model), 'input_topic': topic, 'expected_rate': 0.0,
                 'diagnostics_period': 0.25, 'qos_overrides': {topic: {'subscription': {'reliability': 'reliable'}}}},
                ros_env, tmp_path, 'est_override')
    probe = Probe(rclpy_context, prefix='/o', input_qos=qos_profile_sensor_data)
    try:
        level, message, vals = probe.diag_with(lambda lv, m, v: 'incompatible QoS' in m, 45,
                                               'the best-effort publisher reported incompatible')
        assert level == WARN and f'a publisher of {topic} offers incompatible QoS (Best effort publisher and ' \
            'reliable subscription)' in message, message
        assert probe.pub.get_subscription_count() == 0
        reliable = probe.node.create_publisher(probe.pub.msg_type, topic,
                                               QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE))
        probe.node.destroy_publisher(probe.pub)
        probe.pub = reliable
        probe.spin_until(lambda: reliable.get_subscription_count() >= 1, 30, 'the reliable publisher matched')
        probe.send(T0, [0.001, 0.01, 0.0])
        probe.spin_until(lambda: len(probe.wrench) >= 1, 20, 'an estimate through the reliable subscription')
        probe.diag_with(lambda lv, m, v: lv == OK, 20, 'OK once the incompatible publisher is gone')
    finally:
        probe.close()
        rc = stop(est, signal.SIGINT)
    assert rc == 0 and 'Traceback' not in output_of(est), output_of(est)
