"""Estimator node over real DDS: replay(synthetic) -> estimator -> recorder, bad input, run-time
parameters (test_estimator_input.py drives its callback in-process with generated messages).

Oracles: the offline `ContactModel.predict` of the same checkpoint on the same inputs (the node must
put exactly those numbers on the wire), the Coulomb cone rule |F_t| <= mu |F_n| + 0.01 N evaluated on
the published forces, and bags read back with rosbags. Every wait is bounded.
"""
import signal
import subprocess

import numpy as np
from node_helpers import PY, Probe, diag_values, output_of, read_rosbags, start, stamps_of, stop, wait_exit, wait_for_text

TOPIC = '/contact/material_3/measured_state'


def test_replay_estimator_recorder_pipeline(ros_env, tmp_path, tiny_model, rclpy_context):
    from diagnostic_msgs.msg import DiagnosticArray
    from geometry_msgs.msg import Vector3Stamped, WrenchStamped
    from rclpy.serialization import deserialize_message
    from sensor_msgs.msg import JointState

    from contact_estimator.models.contact_model import ContactModel
    from contact_estimator.physics.materials import load_materials, lookup
    from contact_estimator.config import file_sha256

    bag = tmp_path / 'live_bag'
    probe = Probe(rclpy_context, prefix='/pipeline_probe')
    est = start('estimator_node', 'contact_estimator',
                {'mode': 'trajectory', 'model_path': str(tiny_model), 'material': 'material_3', 'input_topic': TOPIC},
                ros_env, tmp_path, 'est')
    rec = start('recorder_node', 'contact_recorder',
                {'output': str(bag), 'topics': ['/contact/*', '/contact_estimator/*', '/diagnostics'],
                 'discovery_period': 0.2}, ros_env, tmp_path, 'rec')
    try:
        for out in ('wrench', 'admissibility', 'state'):
            wait_for_text(rec, f'recording /contact_estimator/{out}', 45)
        rep = start('replay_node', 'contact_replay',
                    {'source': 'synthetic', 'materials': ['material_1', 'material_3'], 't_end': 2.0, 'rate': 4.0,
                     'stamp_mode': 'shift', 'noise_sigma': 0.01, 'seed': 5,
                     'wait_for_subscribers': ['*=1', f'{TOPIC}=2'], 'wait_timeout': 30.0},
                    ros_env, tmp_path, 'rep')
        assert wait_exit(rep, 60) == 0, output_of(rep)
        assert 'timed out' not in output_of(rep)
        # The last estimates and a diagnostics message that counts them all, once the input stopped
        # for longer than stale_periods / expected_rate (0.5 s): STALE.
        probe.spin_until(lambda: probe.last_diag()[2].get('estimated') == '201' and probe.last_diag()[0] == 3,
                         30, lambda: f'STALE diagnostics with 201 estimates; last {probe.last_diag()}')
        assert est.poll() is None, output_of(est)
        assert stop(est, signal.SIGINT) == 0, output_of(est)
    finally:
        probe.close()
        if est.poll() is None:
            stop(est)
        assert stop(rec, signal.SIGINT) == 0, output_of(rec)
    assert 'Traceback' not in output_of(est) + output_of(rec)

    recorded = read_rosbags(bag)
    measured = [deserialize_message(b, JointState) for b in recorded[TOPIC][1]]
    wrench = [deserialize_message(b, WrenchStamped) for b in recorded['/contact_estimator/wrench'][1]]
    adm = [deserialize_message(b, Vector3Stamped) for b in recorded['/contact_estimator/admissibility'][1]]
    state = [deserialize_message(b, JointState) for b in recorded['/contact_estimator/state'][1]]
    assert len(measured) == 201
    s_in = stamps_of(measured)
    # Exactly one estimate per input sample, carrying the input's stamp (and frame).
    for name, outs in (('wrench', wrench), ('admissibility', adm), ('state', state)):
        assert len(outs) == len(measured), f'{name}: {len(outs)} outputs for {len(measured)} inputs'
        assert np.array_equal(np.sort(stamps_of(outs)), s_in), f'{name}: stamps differ from the inputs'
        assert {m.header.frame_id for m in outs} == {'contact'}
    order = np.argsort(stamps_of(wrench))
    wrench = [wrench[i] for i in order]
    adm = [adm[i] for i in sorted(range(len(adm)), key=lambda i: stamps_of(adm)[i])]
    state = [state[i] for i in sorted(range(len(state)), key=lambda i: stamps_of(state)[i])]

    # Offline oracle: the same checkpoint, t = stamp - first stamp, batched predict.
    model = ContactModel.load(tiny_model)
    mat = lookup(load_materials(), 'material_3')
    t = (s_in - s_in[0]) * 1e-9
    pred = model.predict(mat, t)
    f_n = np.array([m.wrench.force.z for m in wrench])
    f_t = np.array([m.wrench.force.x for m in wrench])
    scale = np.max(np.abs(pred.f_n)) + 1e-9
    np.testing.assert_allclose(f_n, pred.f_n, rtol=1e-5, atol=1e-6 * scale)
    np.testing.assert_allclose(f_t, pred.f_t, rtol=1e-5, atol=1e-6 * scale)
    st = np.array([m.position for m in state])
    np.testing.assert_allclose(st, pred.state(), rtol=1e-5, atol=1e-7)
    # Cone rule on the published numbers, margin = mu|F_n| - |F_t|, bound = mu|F_n|.
    flag = np.array([m.vector.y for m in adm])
    margin = np.array([m.vector.x for m in adm])
    bound = np.array([m.vector.z for m in adm])
    assert set(np.unique(flag)) <= {0.0, 1.0}
    rule = np.abs(f_t) <= mat.mu * np.abs(f_n) + 0.01
    clear = np.abs(mat.mu * np.abs(f_n) - np.abs(f_t) + 0.01) > 1e-3 * scale   # off the float32 boundary
    assert np.array_equal((flag == 1.0)[clear], rule[clear])
    np.testing.assert_allclose(margin, mat.mu * np.abs(f_n) - np.abs(f_t), rtol=1e-5, atol=1e-5 * scale)
    np.testing.assert_allclose(bound, mat.mu * np.abs(f_n), rtol=1e-5, atol=1e-5 * scale)

    # Diagnostics: counts, model identity, latency present.
    diags = [deserialize_message(b, DiagnosticArray) for b in recorded['/diagnostics'][1]]
    assert diags, 'no diagnostics recorded'
    level, message, vals = diag_values(diags[-1])
    # Diagnostics tell the truth: the stream ended (STALE), and the tiny model (30 epochs) is far off
    # the measured v and z (normalised RMS error ~0.95 > mismatch_warn 0.4).
    assert level == 3 and f'no input on {TOPIC} for' in message, message
    assert 'model mismatch: recent normalised RMS error' in message, message
    assert vals['level'] == 'STALE' and float(vals['state_nrms_error_recent_v']) > 0.4, vals
    assert all(diag_values(d)[0] != 2 for d in diags), 'ERROR while the model was loaded'
    assert int(vals['received']) == 201 and int(vals['estimated']) == 201 and int(vals['dropped']) == 0
    assert vals['method'] == 'data' and vals['checkpoint_sha256'] == file_sha256(tiny_model)[:16]
    assert float(vals['processing_latency_p99_us']) > 0
    assert abs(float(vals['inadmissible_share']) - float(np.mean(flag == 0.0))) < 1e-6

    # Record -> train -> estimate: the recorded bag reads as contact data again (streams intact,
    # descriptors caught), trains a model, and that model predicts.
    from contact_estimator.config import deep_update, load_config
    from contact_estimator.data.contact_bag import read_contact_bag
    from contact_estimator.data.protocol import build_dataset
    from contact_estimator.training.config import training_config
    from contact_estimator.training.trainer import train_model
    data = read_contact_bag(bag)
    assert sorted(m.name for m in data.materials) == ['material_1', 'material_3']
    series = data.get('material_3')
    assert series.material == mat
    np.testing.assert_allclose(series.measured, np.array([m.position for m in measured]))
    np.testing.assert_allclose(series.t, t, atol=1e-9)
    cfg = deep_update(load_config('dataset'), {'time': {'t_end': 2.0}})
    ds = build_dataset(data, 'sparse', None, dataset_cfg=cfg)
    tc = training_config('quick', overrides={'schedule': {'stage1': {'epochs': 10}, 'stage2': {'epochs': 5},
                                                          'stage3': {'max_iter': 2}}})
    retrained = train_model(ds, 'data', tc, seed=0, progress=False)
    assert np.all(np.isfinite(retrained.predict('material_3', t).f_n))


def test_bad_input_missing_checkpoint_and_runtime_changes(ros_env, tmp_path, tiny_model, rclpy_context):
    from std_srvs.srv import Trigger

    from contact_estimator.models.contact_model import ContactModel
    from contact_estimator.physics.materials import Material
    missing = tmp_path / 'no_such_model.pt'
    corrupt = tmp_path / 'corrupt.pt'
    corrupt.write_bytes(b'this is not a checkpoint')
    est = start('estimator_node', 'contact_estimator',
                {'mode': 'trajectory', 'model_path': str(missing), 'material': 'material_3', 'input_topic': '/bad/measured_state',
                 'descriptor_topic': '/bad/descriptor', 'diagnostics_period': 0.2,
                 'expected_rate': 0.0},   # a few probe messages, not a stream: no rate or staleness rule
                ros_env, tmp_path, 'est_bad')
    probe = Probe(rclpy_context)
    model = ContactModel.load(tiny_model)
    try:
        probe.spin_until(lambda: probe.pub.get_subscription_count() >= 1, 45, 'the estimator subscription')
        # Missing checkpoint: node up, ERROR in diagnostics naming the reason; samples dropped as no_model.
        probe.spin_until(lambda: probe.diags, 20, 'diagnostics')
        level, message, _ = probe.last_diag()
        assert level == 2 and 'not found' in message and str(missing) in message, message
        t0 = 1_800_000_000_000_000_000
        probe.send(t0, [0.001, 0.0, 0.0])
        probe.send(t0 + 1, [0.001, 0.0, 0.0])
        probe.spin_until(lambda: probe.last_diag()[2].get('dropped_no_model') == '2', 20, 'no_model drops')
        # A corrupt checkpoint is refused with its reason; a valid one starts the estimation.
        res = probe.set_params(model_path=str(corrupt))
        assert not res.successful and 'not a readable' in res.reason, res.reason
        # A mismatched checkpoint (config altered after training): refused, reason names the hash.
        import torch
        ckpt = torch.load(tiny_model, map_location='cpu', weights_only=True)
        ckpt['config']['architecture']['state']['hidden'] = [8]
        tampered = tmp_path / 'tampered.pt'
        torch.save(ckpt, tampered)
        res = probe.set_params(model_path=str(tampered))
        assert not res.successful and 'config_hash' in res.reason, res.reason
        res = probe.set_params(model_path=str(tiny_model))
        assert res.successful, res.reason
        probe.spin_until(lambda: probe.last_diag()[0] == 0, 20, 'diagnostics OK after loading the model')

        ms = 1_000_000
        probe.send(t0, [0.001, 0.01, 0.0])                      # valid, t = 0
        probe.send(t0 + 10 * ms, [0.001, 0.01, 0.0])            # valid, t = 0.01
        probe.send(t0 + 20 * ms, [float('nan'), 0.0, 0.0])      # non_finite
        probe.send(t0 + 21 * ms, [0.0, float('inf'), 0.0])      # non_finite
        probe.send(t0 + 5 * ms, [0.001, 0.0, 0.0])              # out_of_order
        probe.send(t0 + 10 * ms, [0.001, 0.0, 0.0])             # duplicate
        probe.send(t0 + 30 * ms, [0.001, 0.0, 0.0], frame='world')   # wrong_frame
        probe.send(t0 + 31 * ms, [0.001, 0.0, 0.0], names=('a', 'b', 'c'))  # malformed
        probe.send(t0 + 32 * ms, [1.5e154, 0.0, 0.0])           # out_of_range (was: OverflowError, rc 1)
        probe.send(t0 + 33 * ms, [0.001, 1e300, 0.0])           # out_of_range
        probe.send(t0 + 34 * ms, [0.001, 0.0, 1e30])            # out_of_range (was: accepted, RMS 3.4e29)
        probe.send(t0 + 40 * ms, [0.001, 0.01, 0.0])            # valid, t = 0.04
        from diagnostic_msgs.msg import DiagnosticStatus
        probe.pub_desc.publish(DiagnosticStatus(name='material_unobtainium'))   # unknown material
        probe.spin_until(lambda: len(probe.wrench) >= 3, 20, '3 estimates')
        want = {'dropped_non_finite': '2', 'dropped_out_of_order': '1', 'dropped_duplicate': '1',
                'dropped_wrong_frame': '1', 'dropped_malformed': '1', 'descriptors_unknown_material': '1',
                'dropped_out_of_range': '3', 'estimated': '3', 'dropped_no_model': '2', 'received': '14'}
        probe.spin_until(lambda: all(probe.last_diag()[2].get(k) == v for k, v in want.items()), 20,
                         lambda: f'diagnostic counts {want}; last {probe.last_diag()}')
        assert [stamps_of([w])[0] - t0 for w in probe.wrench] == [0, 10 * ms, 40 * ms]
        # The running state error saw only the valid samples: finite, of the size of the model error.
        rms = [float(probe.last_diag()[2][f'state_rms_error_{n}']) for n in ('delta', 'v', 'z')]
        assert all(np.isfinite(rms)) and max(rms) < 1.0, rms
        mat3 = model.material('material_3')
        pred = model.predict(mat3, np.array([0.0, 0.01, 0.04]))
        np.testing.assert_allclose([w.wrench.force.z for w in probe.wrench], pred.f_n, rtol=1e-5, atol=1e-4)
        np.testing.assert_allclose([w.wrench.force.x for w in probe.wrench], pred.f_t, rtol=1e-5, atol=1e-4)

        # Unknown material name: refused, previous material stays. Explicit descriptor: takes effect now.
        res = probe.set_params(material='no_such_material')
        assert not res.successful and "unknown material 'no_such_material'" in res.reason, res.reason
        custom = {'k': 2500.0, 'sigma0': 150.0, 'mu': 0.42, 'v_s': 0.011}
        res = probe.set_params(material='custom_soft', **custom)
        assert res.successful, res.reason
        probe.send(t0 + 50 * ms, [0.001, 0.01, 0.0])
        probe.spin_until(lambda: len(probe.wrench) >= 4, 20, 'estimate with the explicit descriptor')
        pred = model.predict(custom, 0.05)
        assert abs(probe.wrench[3].wrench.force.z - float(pred.f_n)) <= 1e-5 * abs(float(pred.f_n)) + 1e-4
        other = model.predict(mat3, 0.05)
        assert abs(float(other.f_n) - float(pred.f_n)) > 1e-3, 'material change had no effect'
        # Reset: contact onset restarts; an earlier stamp is accepted again as t = 0.
        resp = probe.call(Trigger, '/contact_estimator/reset', Trigger.Request())
        assert resp.success
        probe.send(t0 + 1 * ms, [0.001, 0.01, 0.0])
        probe.spin_until(lambda: len(probe.wrench) >= 5, 20, 'estimate after reset')
        pred0 = model.predict(Material('custom_soft', c_n=1.0, **custom), 0.0)
        assert abs(probe.wrench[4].wrench.force.z - float(pred0.f_n)) <= 1e-5 * abs(float(pred0.f_n)) + 1e-4
        assert est.poll() is None, 'estimator died on bad input:\n' + output_of(est)
    finally:
        probe.close()
        rc = stop(est, signal.SIGINT)
    log = output_of(est)
    assert rc == 0, log
    assert 'Traceback' not in log, log
    for reason in ('non_finite', 'out_of_order', 'duplicate', 'wrong_frame', 'malformed', 'out_of_range'):
        assert f'dropped input ({reason},' in log, f'{reason} not logged:\n{log}'


def test_descriptor_set_one_parameter_at_a_time(ros_env, tmp_path, tiny_model, rclpy_context):
    """Ordinary SetParameters (what `ros2 param set` sends) sets k, sigma0, mu, v_s one at a time:
    each is accepted, the previous material stays (diagnostics say what is missing) until all four
    are > 0, then the descriptor applies. Was: each rejected while the other three were still 0."""
    from contact_estimator.models.contact_model import ContactModel
    est = start('estimator_node', 'contact_estimator',
                {'mode': 'trajectory', 'model_path': str(tiny_model), 'material': 'material_3', 'input_topic': '/one/measured_state',
                 'diagnostics_period': 0.2, 'expected_rate': 0.0}, ros_env, tmp_path, 'est_one')
    probe = Probe(rclpy_context, prefix='/one')
    model = ContactModel.load(tiny_model)
    custom = {'k': 2500.0, 'sigma0': 150.0, 'mu': 0.42, 'v_s': 0.011}
    t0, ms = 1_800_000_000_000_000_000, 1_000_000
    try:
        probe.spin_until(lambda: probe.pub.get_subscription_count() >= 1, 45, 'the estimator subscription')
        sent = 0
        for i, (key, value) in enumerate(custom.items()):
            res = probe.set_param(key, value)
            assert res.successful, (key, res.reason)
            missing = list(custom)[i + 1:]
            probe.send(t0 + sent * 10 * ms, [0.001, 0.01, 0.0])
            sent += 1
            probe.spin_until(lambda: len(probe.wrench) >= sent, 20, f'estimate after setting {key}')
            want = model.predict(custom if not missing else model.material('material_3'), (sent - 1) * 0.01)
            got = probe.wrench[-1].wrench.force.z
            assert abs(got - float(want.f_n)) <= 1e-5 * abs(float(want.f_n)) + 1e-4, (key, got, want.f_n)
            if missing:
                probe.spin_until(lambda: ', '.join(missing) + ' still 0' in probe.last_diag()[2].get(
                    'material_pending', ''), 20, f'pending descriptor in diagnostics after {key}')
                level, message, vals = probe.last_diag()
                assert level == 1 and 'still 0' in message and vals['material'] == 'material_3', message
        probe.spin_until(lambda: probe.last_diag()[2].get('material_pending') == '' and
                         probe.last_diag()[0] == 0, 20, 'the applied descriptor in diagnostics')
        assert probe.last_diag()[2]['material_descriptor'] == 'k=2500, sigma0=150, mu=0.42, v_s=0.011'
        # A value that can never be valid is still rejected, naming it; the descriptor stays.
        res = probe.set_param('mu', -0.5)
        assert not res.successful and 'mu must be finite and > 0' in res.reason, res.reason
        # Back to the name: all four to 0 again, one at a time.
        for key in custom:
            assert probe.set_param(key, 0.0).successful
        probe.spin_until(lambda: probe.last_diag()[2].get('material_descriptor', '').startswith('k=6000'), 20,
                         'material_3 from the name again')
    finally:
        probe.close()
        rc = stop(est, signal.SIGINT)
    assert rc == 0 and 'Traceback' not in output_of(est), output_of(est)


def test_estimator_help_and_bad_parameters(ros_env):
    proc = subprocess.run([PY, '-m', 'contact_estimator.ros.estimator_node', '--help'], env=ros_env,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert 'ROS node "contact_estimator"' in proc.stdout and 'max_abs_delta' in proc.stdout
    proc = subprocess.run([PY, '-m', 'contact_estimator.ros.estimator_node', '--ros-args', '-p',
                           'max_abs_v:=0.0'], env=ros_env, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 1 and 'max_abs_v must be finite and > 0' in proc.stderr, proc.stderr
    assert 'Traceback' not in proc.stderr
