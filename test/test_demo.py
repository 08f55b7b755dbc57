"""`contact-estimator demo` end to end (with a given model: the training step is the trainer's own)."""
import subprocess
import sys
from pathlib import Path

import numpy as np
import yaml
from node_helpers import read_rosbags, stamps_of


def test_demo_live_part_with_given_model(ros_env, tmp_path, tiny_model):
    """`contact-estimator demo --model M --dynamics-model D`: generate -> unseen-push bag ->
    replay/estimators (observer + trajectory)/recorder -> summary, rc 0. (The training steps of the
    demo are the trainer's own, tested with the models.)"""
    from contact_estimator.models.dynamics import save_dynamics
    from observer_helpers import tiny_dynamics
    model, _, series, cfg = tiny_dynamics()
    dyn = save_dynamics(tmp_path / 'dyn.pt', model, cfg, [x.material for x in series])
    out = tmp_path / 'demo'
    proc = subprocess.run([sys.executable, '-m', 'contact_estimator.demo', '--model', str(tiny_model),
                           '--dynamics-model', str(dyn), '--rate', '4', '--out', str(out)], env=ros_env,
                          capture_output=True, text=True, timeout=240)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    summary = yaml.safe_load((out / 'summary.json').read_text())
    assert summary['messages_in'] == 601 and summary['estimates_out'] == 601
    assert summary['trajectory_estimates_out'] == 601
    assert summary['one_estimate_per_input'] and summary['matched_with_truth'] == 601
    assert summary['models_trained_in_this_run'] == {'trajectory': False, 'dynamics': False}
    assert 'no training in this run' in proc.stdout
    assert np.isfinite(summary['force_mae_n']) and 0.0 <= summary['admissible_share'] <= 1.0
    # the observer meets the bars on a push no model saw (F_n <= 0.15x raw k*delta_meas,
    # damping within 2 %; measured 0.018x and 0.01 % with the node's default adaptive noise before
    # its start guess changed on 2026-12-24; a bug that stopped the damping update under adaptive
    # noise gave 0.43x and 2.2 %); the
    # time-indexed model cannot see the push
    assert summary['force_mae_n'] <= 0.15 * summary['raw_mae_n'], summary
    assert abs(float(summary['damping_estimate']) / summary['true_c_n'] - 1) <= 0.02, summary
    assert 0.5 * summary['raw_mae_n'] < summary['trajectory_mae_n']
    assert 'F_n MAE             observer' in proc.stdout
    # The summary's MAE is the one computed independently from the recorded bag with rosbags.
    from geometry_msgs.msg import WrenchStamped
    from rclpy.serialization import deserialize_message
    rec = read_rosbags(Path(summary['live_bag']))
    est = {stamps_of([m])[0]: m for m in (deserialize_message(b, WrenchStamped)
                                           for b in rec['/contact_estimator/wrench'][1])}
    truth = [deserialize_message(b, WrenchStamped) for b in rec['/contact/material_3/true_wrench'][1]]
    mae = np.mean([abs(est[stamps_of([t])[0]].wrench.force.z - t.wrench.force.z) for t in truth])
    assert abs(mae - summary['force_mae_n']) < 1e-6 * max(1.0, mae)
