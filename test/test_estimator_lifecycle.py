"""The managed estimator (executable estimator_lifecycle) driven through its lifecycle services
~/change_state and ~/get_state over real DDS: configure loads model and material (and fails, with
the reason, when it cannot), activate starts the estimates, deactivate stops them, cleanup releases
the subscriptions, shutdown ends the process with rc 0.

Oracles: the lifecycle states the node reports, the samples that come back as estimates (by stamp),
the node's own counts in /diagnostics, and the graph (subscription counts). Every wait is bounded.
"""
import signal

import pytest
from node_helpers import Probe, output_of, start, stop, wait_exit

T0, MS = 1_800_000_000_000_000_000, 1_000_000
NODE = '/contact_estimator'


def _transition(probe, transition_id):
    from lifecycle_msgs.srv import ChangeState
    req = ChangeState.Request()
    req.transition.id = transition_id
    return probe.call(ChangeState, f'{NODE}/change_state', req).success


def _state(probe) -> str:
    """The node's lifecycle state. get_state is idempotent, so a call whose response does not come
    is sent again (up to 4 x 5 s): right after the node starts, the client can see the service
    ready before the server has matched the client's response reader, and that first response
    is lost (seen once in a fresh-clone run: no response in 20 s)."""
    from lifecycle_msgs.srv import GetState
    for attempt in range(4):
        try:
            return probe.call(GetState, f'{NODE}/get_state', GetState.Request(), timeout=5.0).current_state.label
        except pytest.fail.Exception:
            if attempt == 3:
                raise


def test_lifecycle_configure_activate_deactivate_cleanup_shutdown(ros_env, tmp_path, tiny_model, rclpy_context):
    from lifecycle_msgs.msg import Transition
    from node_helpers import stamps_of

    from contact_estimator.models.contact_model import ContactModel
    missing = tmp_path / 'not_yet.pt'
    est = start('estimator_lifecycle', 'contact_estimator',
                {'mode': 'trajectory', 'model_path': str(missing), 'input_topic': '/life/measured_state', 'expected_rate': 0.0,
                 'diagnostics_period': 0.2}, ros_env, tmp_path, 'est_life')
    probe = Probe(rclpy_context, prefix='/life')
    model = ContactModel.load(tiny_model)
    try:
        assert _state(probe) == 'unconfigured'
        assert probe.pub.get_subscription_count() == 0          # nothing subscribed before configure
        # configure fails on a missing checkpoint (stays unconfigured), succeeds once model_path is set.
        assert _transition(probe, Transition.TRANSITION_CONFIGURE) is False
        assert _state(probe) == 'unconfigured'
        assert probe.set_param('model_path', str(tiny_model)).successful
        # While unconfigured, start-up parameters may change too (they apply at configure).
        assert probe.set_param('expected_rate', 20.0).successful
        assert not probe.set_param('executor', 'single_threaded').successful
        assert _transition(probe, Transition.TRANSITION_CONFIGURE) is True
        assert _state(probe) == 'inactive'
        probe.spin_until(lambda: probe.pub.get_subscription_count() >= 1, 30, 'the subscription made at configure')
        # Inactive: input is ignored and nothing is published.
        for i in range(3):
            probe.send(T0 + i * MS, [0.001, 0.01, 0.0])
        level, message, _ = probe.diag_with(lambda lv, m, v: v.get('ignored_while_inactive') == '3', 20,
                                            'the 3 samples ignored while inactive')
        assert level == 0 and message.startswith('inactive (lifecycle): input ignored (3 so far)'), message
        assert _transition(probe, Transition.TRANSITION_ACTIVATE) is True
        assert _state(probe) == 'active'
        probe.send(T0 + 10 * MS, [0.001, 0.01, 0.0])
        probe.spin_until(lambda: len(probe.wrench) >= 1, 20, 'the first estimate after activate')
        level, _msg, vals = probe.diag_with(lambda lv, m, v: v.get('estimated') == '1', 20, 'diagnostics when active')
        assert vals['ignored_while_inactive'] == '3' and vals['received'] == '1' and level == 0, vals
        assert vals['expected_rate_hz'] == '20.0'
        res = probe.set_param('expected_rate', 50.0)       # configured: fixed
        assert not res.successful and 'fixed once configured' in res.reason, res.reason
        pred = model.predict(model.material('material_3'), 0.0)
        assert abs(probe.wrench[0].wrench.force.z - float(pred.f_n)) <= 1e-5 * abs(float(pred.f_n)) + 1e-4
        # Deactivate: ignored again; activate: estimating again.
        assert _transition(probe, Transition.TRANSITION_DEACTIVATE) is True
        assert _state(probe) == 'inactive'
        probe.send(T0 + 20 * MS, [0.001, 0.01, 0.0])
        probe.diag_with(lambda lv, m, v: v.get('ignored_while_inactive') == '4', 20,
                        'the sample sent while inactive counted as ignored')
        assert _transition(probe, Transition.TRANSITION_ACTIVATE) is True
        probe.send(T0 + 30 * MS, [0.001, 0.01, 0.0])
        probe.spin_until(lambda: len(probe.wrench) >= 2, 20, 'the estimate after the second activate')
        probe.diag_with(lambda lv, m, v: v.get('estimated') == '2' and v.get('active') == 'True', 20,
                        'two estimates in all')
        assert list(stamps_of(probe.wrench) - T0) == [10 * MS, 30 * MS]
        # Cleanup releases the subscription (back to unconfigured); shutdown ends the process.
        assert _transition(probe, Transition.TRANSITION_DEACTIVATE) is True
        assert _transition(probe, Transition.TRANSITION_CLEANUP) is True
        assert _state(probe) == 'unconfigured'
        probe.spin_until(lambda: probe.pub.get_subscription_count() == 0, 30, 'the subscription gone after cleanup')
        assert _transition(probe, Transition.TRANSITION_UNCONFIGURED_SHUTDOWN) is True
        assert wait_exit(est, 20, 'exit after the shutdown transition') == 0
    finally:
        probe.close()
        if est.poll() is None:
            stop(est, signal.SIGINT)
    log = output_of(est)
    assert 'configure failed: model not loaded: model checkpoint not found' in log, log
    assert 'finalized' in log and 'Traceback' not in log, log


def test_lifecycle_help_names_the_states(ros_env):
    import subprocess

    from node_helpers import PY
    proc = subprocess.run([PY, '-m', 'contact_estimator.ros.estimator_lifecycle', '--help'], env=ros_env,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert 'ROS node "contact_estimator"' in proc.stdout and '~/change_state' in proc.stdout
    assert 'expected_rate' in proc.stdout
