"""Estimator node over real DDS: replay(synthetic) -> estimator -> recorder, and bad input.

Oracles: the offline `ContactModel.predict` of the same checkpoint on the same inputs (the node must
put exactly those numbers on the wire), the Coulomb cone rule |F_t| <= mu |F_n| + 0.01 N evaluated on
the published forces, and bags read back with rosbags. Every wait is bounded.
"""
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_nodes_replay_record import output_of, read_rosbags, start, stop, wait_exit, wait_for_text  # noqa: E402

TOPIC = '/contact/material_3/measured_state'


@pytest.fixture(scope='module')
def tiny_model(tmp_path_factory):
    """A small data-only model trained here (seconds): 3 training materials + material_3 held out."""
    from contact_estimator.config import deep_update, load_config
    from contact_estimator.data.protocol import build_dataset
    from contact_estimator.data.synthetic import synthetic_contact_data
    from contact_estimator.physics.materials import load_materials
    from contact_estimator.training.config import training_config
    from contact_estimator.training.trainer import train_model
    mats = [m for m in load_materials() if m.name in ('material_1', 'material_2', 'material_3', 'material_4')]
    cfg = deep_update(load_config('dataset'), {'time': {'t_end': 2.0}})
    data = synthetic_contact_data(mats, cfg, noise_sigma=0.01, seed=1)
    ds = build_dataset(data, 'sparse', None, dataset_cfg=cfg)
    tc = training_config('quick', overrides={'schedule': {'stage1': {'epochs': 30}, 'stage2': {'epochs': 10},
                                                          'stage3': {'max_iter': 3}}})
    model = train_model(ds, 'data', tc, seed=0, progress=False)
    path = tmp_path_factory.mktemp('model') / 'tiny.pt'
    model.save(path, {'note': 'test_nodes_estimator tiny model'})
    return path


def stamps_of(msgs):
    return np.array([m.header.stamp.sec * 10**9 + m.header.stamp.nanosec for m in msgs], dtype=np.int64)


def diag_values(arr):
    status = arr.status[0]
    level = status.level
    level = level[0] if isinstance(level, (bytes, bytearray)) else int(level)
    return level, status.message, {kv.key: kv.value for kv in status.values}


def test_replay_estimator_recorder_pipeline(ros_env, tmp_path, tiny_model):
    from diagnostic_msgs.msg import DiagnosticArray
    from geometry_msgs.msg import Vector3Stamped, WrenchStamped
    from rclpy.serialization import deserialize_message
    from sensor_msgs.msg import JointState

    from contact_estimator.models.contact_model import ContactModel
    from contact_estimator.physics.materials import load_materials, lookup
    from contact_estimator.ros.estimator_node import file_sha256

    bag = tmp_path / 'live_bag'
    est = start('estimator_node', 'contact_estimator',
                {'model_path': str(tiny_model), 'material': 'material_3', 'input_topic': TOPIC},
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
        time.sleep(1.5)   # the last estimates and one more diagnostics message
        assert est.poll() is None, output_of(est)
        assert stop(est, signal.SIGINT) == 0, output_of(est)
    finally:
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
    level, _msg, vals = diag_values(diags[-1])
    assert level == 0, diags[-1]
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


class Probe:
    """In-process test node: publishes raw input, collects outputs, calls parameter services."""

    def __init__(self, context, prefix='/bad'):
        import rclpy
        from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
        from geometry_msgs.msg import WrenchStamped
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
        from sensor_msgs.msg import JointState
        self.node = rclpy.create_node('bad_input_probe', context=context)
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)
        qos = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)
        self.pub = self.node.create_publisher(JointState, f'{prefix}/measured_state', qos)
        self.pub_desc = self.node.create_publisher(
            DiagnosticStatus, f'{prefix}/descriptor',
            QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE,
                       durability=DurabilityPolicy.TRANSIENT_LOCAL))
        self.wrench, self.diags = [], []
        self.node.create_subscription(WrenchStamped, '/contact_estimator/wrench', self.wrench.append, qos)
        self.node.create_subscription(DiagnosticArray, '/diagnostics', self.diags.append, 100)

    def spin_until(self, cond, timeout, what):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if cond():
                return
            self.executor.spin_once(timeout_sec=0.05)
        pytest.fail(f'timed out after {timeout} s waiting for {what}')

    def call(self, srv_type, name, request, timeout=20.0):
        client = self.node.create_client(srv_type, name)
        self.spin_until(lambda: client.service_is_ready(), timeout, f'service {name}')
        future = client.call_async(request)
        self.spin_until(future.done, timeout, f'response of {name}')
        self.node.destroy_client(client)
        return future.result()

    def set_params(self, **values):
        from rcl_interfaces.srv import SetParametersAtomically
        from rclpy.parameter import Parameter
        req = SetParametersAtomically.Request()
        req.parameters = [Parameter(k, value=v).to_parameter_msg() for k, v in values.items()]
        return self.call(SetParametersAtomically, '/contact_estimator/set_parameters_atomically', req).result

    def send(self, stamp_ns, values, frame='contact', names=('delta', 'v', 'z')):
        from contact_estimator.ros.messages import joint_state
        msg = joint_state(stamp_ns, values, frame)
        msg.name = list(names)
        self.pub.publish(msg)

    def last_diag(self):
        return diag_values(self.diags[-1]) if self.diags else (None, '', {})

    def close(self):
        self.executor.shutdown()
        self.node.destroy_node()


def test_bad_input_missing_checkpoint_and_runtime_changes(ros_env, tmp_path, tiny_model, rclpy_context):
    from std_srvs.srv import Trigger

    from contact_estimator.models.contact_model import ContactModel
    from contact_estimator.physics.materials import Material
    missing = tmp_path / 'no_such_model.pt'
    corrupt = tmp_path / 'corrupt.pt'
    corrupt.write_bytes(b'this is not a checkpoint')
    est = start('estimator_node', 'contact_estimator',
                {'model_path': str(missing), 'material': 'material_3', 'input_topic': '/bad/measured_state',
                 'descriptor_topic': '/bad/descriptor', 'diagnostics_period': 0.2}, ros_env, tmp_path, 'est_bad')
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
        probe.send(t0 + 40 * ms, [0.001, 0.01, 0.0])            # valid, t = 0.04
        from diagnostic_msgs.msg import DiagnosticStatus
        probe.pub_desc.publish(DiagnosticStatus(name='material_unobtainium'))   # unknown material
        probe.spin_until(lambda: len(probe.wrench) >= 3, 20, '3 estimates')
        want = {'dropped_non_finite': '2', 'dropped_out_of_order': '1', 'dropped_duplicate': '1',
                'dropped_wrong_frame': '1', 'dropped_malformed': '1', 'descriptors_unknown_material': '1',
                'estimated': '3', 'dropped_no_model': '2', 'received': '11'}
        probe.spin_until(lambda: all(probe.last_diag()[2].get(k) == v for k, v in want.items()), 20,
                         f'diagnostic counts {want}; last {probe.last_diag()}')
        assert [stamps_of([w])[0] - t0 for w in probe.wrench] == [0, 10 * ms, 40 * ms]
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
    for reason in ('non_finite', 'out_of_order', 'duplicate', 'wrong_frame', 'malformed'):
        assert f'dropped input ({reason},' in log, f'{reason} not logged:\n{log}'


def test_demo_live_part_with_given_model(ros_env, tmp_path, tiny_model):
    """`contact-estimator demo --model M`: generate -> replay/estimator/recorder -> summary, rc 0.
    (The training step of the demo is the trainer's own, tested with the models.)"""
    out = tmp_path / 'demo'
    proc = subprocess.run([sys.executable, '-m', 'contact_estimator.demo', '--model', str(tiny_model),
                           '--rate', '4', '--out', str(out)], env=ros_env, capture_output=True, text=True,
                          timeout=240)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    summary = yaml.safe_load((out / 'summary.json').read_text())
    assert summary['messages_in'] == 501 and summary['estimates_out'] == 501
    assert summary['one_estimate_per_input'] and summary['matched_with_truth'] == 501
    assert summary['model_trained_in_this_run'] is False and 'not trained here' in proc.stdout
    assert np.isfinite(summary['force_mae_n']) and 0.0 <= summary['admissible_share'] <= 1.0
    # The summary's MAE is the one computed independently from the recorded bag with rosbags.
    from geometry_msgs.msg import WrenchStamped
    from rclpy.serialization import deserialize_message
    rec = read_rosbags(Path(summary['live_bag']))
    est = {stamps_of([m])[0]: m for m in (deserialize_message(b, WrenchStamped)
                                           for b in rec['/contact_estimator/wrench'][1])}
    truth = [deserialize_message(b, WrenchStamped) for b in rec['/contact/material_3/true_wrench'][1]]
    mae = np.mean([abs(est[stamps_of([t])[0]].wrench.force.z - t.wrench.force.z) for t in truth])
    assert abs(mae - summary['force_mae_n']) < 1e-6 * max(1.0, mae)
