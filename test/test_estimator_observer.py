"""The estimator in observer mode (the default) over real DDS: a learned dynamics checkpoint on a
held-out material under a push no model was trained on, replayed from a contact bag (state and
applied force on their own topics, the state first, as the replay sends them). One estimate per
input on every output, its 1 sigma and the observer array; the live F_n MAE within 10 % of the
offline observer on the same stream; a time-indexed checkpoint set at run time is refused, and
so is the classical model (model_path '') while an explicit descriptor without c_prior is in use.

The outputs are collected by the project's recorder node (its own process, as `ros2 bag record`
would) and read back with the mcap library; the probe reads the diagnostics and sets parameters.
(The in-process probe that read the outputs here before lost part of ~/wrench in about 2 runs of 5:
its ~/wrench reader was KEEP_LAST depth 100, and its single-threaded executor falls hundreds of
samples behind the 400/s burst, so the reader dropped its oldest untaken samples, silently; the
"0 of 801" its failures reported was an f-string evaluated before the wait. The probe now
subscribes outputs with node_helpers.output_qos, deep enough for a whole stream.)

Oracles: observer.run_filter (the offline observer) with the same process model on the bag's
arrays, the ground truth k delta of the stream, raw k delta_meas. Every wait is bounded."""
import signal

import numpy as np
from node_helpers import (diag_values, output_of, read_mcap_independent, start, stamps_of, stop, wait_exit,
                          wait_for_text)
from observer_node_helpers import ObserverProbe, replay_params, shift_bag
from observer_helpers import tiny_dynamics

from contact_estimator.data.topics import DEFAULT_ONSET_NS
from contact_estimator.physics.materials import DESCRIPTOR_KEYS
from contact_estimator.ros.observer_core import OBSERVER_FIELDS


def _offline(model, s, std):
    from contact_estimator.observer import ContactEKF, ProcessModel, run_filter
    pm = ProcessModel.learned(model.process_coefficients(s.material), 0.3)
    return run_filter(ContactEKF(pm, ('delta', 'v'), noise_std=std[:2]), s.t, s.f_ext, s.measured)


def test_live_observer_matches_the_offline_observer_on_an_unseen_push(ros_env, tmp_path, rclpy_context,
                                                                        tiny_model):
    from contact_estimator.models.dynamics import save_dynamics
    model, _, series, cfg = tiny_dynamics()
    ckpt = save_dynamics(tmp_path / 'dyn.pt', model, cfg, [x.material for x in series])
    bag, s, std = shift_bag(tmp_path, 'material_3', t_end=8.0, seed=21)      # held out of training
    n = len(s.t)
    probe = ObserverProbe(rclpy_context, outputs=False)
    outputs = {name: f'/contact_estimator/{name}' for name in ('wrench', 'wrench_sigma', 'observer')}
    rec = start('recorder_node', 'contact_recorder',
                {'output': str(tmp_path / 'outputs'), 'topics': list(outputs.values()), 'discovery_period': 0.2,
                 'progress_period': 0.5}, ros_env, tmp_path, 'outputs')
    est = start('estimator_node', 'contact_estimator',
                {'model_path': str(ckpt), 'material': 'material_3', 'noise_delta': float(std[0]),
                 # the explicit descriptor of material_3: no damping c_n, the learned c_hat(e) is the prior
                 **{key: float(getattr(s.material, key)) for key in DESCRIPTOR_KEYS},
                 'noise_v': float(std[1]), 'expected_rate': 0.0, 'diagnostics_period': 0.5}, ros_env, tmp_path, 'obs')
    try:
        for topic in outputs.values():
            wait_for_text(rec, f'recording {topic}', 45)
        probe.spin_until(probe.outputs_matched, 45, 'the estimator outputs')    # the writers' side too
        rep = start('replay_node', 'contact_replay', replay_params(bag, 'material_3', 4.0), ros_env, tmp_path, 'rep')
        assert wait_exit(rep, 60) == 0 and 'timed out' not in output_of(rep), output_of(rep)
        probe.spin_until(lambda: probe.diags and diag_values(probe.diags[-1])[2].get('estimated') == str(n),
                         10, 'diagnostics counting every estimate')
        wait_for_text(rec, f'recorded {3 * n} messages', 30)
        # a time-indexed checkpoint at run time: refused with the reason, the dynamics model stays
        result = probe.set_param('model_path', str(tiny_model))
        assert not result.successful and 'time-indexed ContactModel' in result.reason, result.reason
        # the classical observer has no damping prior for an explicit descriptor: refused, the
        # dynamics model stays
        result = probe.set_param('model_path', '')
        assert not result.successful and 'damping prior' in result.reason, result.reason
        vals = diag_values(probe.diags[-1])[2]
        assert vals['method'] == 'dynamics' and vals['mode'] == 'observer' and vals['dropped'] == '0', vals
        assert est.poll() is None, output_of(est)
    finally:
        probe.close()
        rc = stop(est, signal.SIGINT)
        rc_rec = stop(rec, signal.SIGINT)
    assert rc == 0 and 'Traceback' not in output_of(est), output_of(est)
    assert rc_rec == 0, output_of(rec)
    from geometry_msgs.msg import WrenchStamped
    from rclpy.serialization import deserialize_message
    from std_msgs.msg import Float64MultiArray
    recorded = read_mcap_independent(tmp_path / 'outputs')
    got = {name: [deserialize_message(b, Float64MultiArray if name == 'observer' else WrenchStamped)
                  for b in recorded[topic][1]] for name, topic in outputs.items()}

    # exactly one estimate per input sample on every output, carrying its stamp
    stamps = DEFAULT_ONSET_NS + np.round(s.t * 1e9).astype(np.int64)
    for name, msgs in (('wrench', got['wrench']), ('wrench_sigma', got['wrench_sigma'])):
        assert len(msgs) == n and np.array_equal(stamps_of(msgs), stamps), name
    arr = np.array([m.data for m in got['observer']])
    assert arr.shape == (n, len(OBSERVER_FIELDS))
    assert got['observer'][0].layout.dim[0].label == ','.join(OBSERVER_FIELDS)
    assert np.array_equal(arr[:, 0].astype(np.int64) * 10**9 + arr[:, 1].astype(np.int64), stamps)

    m = s.material
    f_n = np.array([w.wrench.force.z for w in got['wrench']])
    sd_n = np.array([w.wrench.force.z for w in got['wrench_sigma']])
    off = _offline(model, s, std)
    truth = m.k * s.true_state[:, 0]
    live_mae, off_mae = np.mean(np.abs(f_n - truth)), np.mean(np.abs(off['f_n'] - truth))
    raw_mae = np.mean(np.abs(m.k * s.measured[:, 0] - truth))
    print(f'live F_n MAE {live_mae:.4f} N, offline {off_mae:.4f} N, raw k*delta_meas {raw_mae:.4f} N')
    assert abs(live_mae - off_mae) <= 0.1 * off_mae
    assert live_mae <= 0.5 * raw_mae
    np.testing.assert_allclose(sd_n, off['sigma_fn'], rtol=1e-6, atol=1e-9)
    col = {f: i for i, f in enumerate(OBSERVER_FIELDS)}
    np.testing.assert_allclose(arr[:, col['damping']], off['c'], rtol=1e-6)
    assert np.all((arr[:, col['p_admissible']] >= 0) & (arr[:, col['p_admissible']] <= 1))
    assert abs(arr[-1, col['damping']] / m.c_n - 1) <= 0.05       # identified online (c_n never given)
