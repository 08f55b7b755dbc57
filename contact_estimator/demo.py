"""`contact-estimator demo` (`make demo`): the whole product end to end, on an isolated local DDS domain.

1. generate the synthetic dataset bag (contact-estimator generate: all materials of config/materials.yaml,
   the paper push);
2. train a small PINN (time-indexed, preset `demo`) and a dynamics model (trainer --method dynamics,
   preset `quick`) from that bag, or use --model / --dynamics-model CHECKPOINT (no training then);
3. write a bag of the held-out material under a push no model was trained on (contact from 0.5 s,
   other offset, amplitudes and frequencies up to 2.8 Hz);
4. live: replay it -> two estimators (mode observer with the dynamics model: the EKF on the measured
   state and the applied force; mode trajectory with the PINN, as node contact_estimator_trajectory)
   -> recorder (stamps shifted to now, at --rate);
5. stop everything with SIGINT, check every node exited with rc 0, and summarise from the recorded bag:
   messages in/out, F_n / F_t MAE against the ground truth (true_wrench) of the observer, the
   trajectory model and raw k*delta_meas / sigma0*z_meas on the same stream, the observer's damping
   estimate, admissibility share, latency.
Output under --out (default ./out/demo): bags, models, live bag, node logs, summary.json.
Exit status 0 only if every step succeeded.
"""
import argparse
import json
import os
import signal
import sys
import time
from contextlib import contextmanager
from pathlib import Path
from typing import List, Optional

import numpy as np

from contact_estimator.ros.launch import (
    NodeTimeout,
    node_output,
    start_node,
    stop_node,
    wait_for_output,
    wait_node,
)


class DemoError(RuntimeError):
    pass


def build_parser():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog='\n'.join(__doc__.splitlines()[1:]))
    p.add_argument('--out', default='out/demo', help='output folder (default %(default)s)')
    p.add_argument('--material', default='material_3', help='held-out material to stream (default %(default)s)')
    p.add_argument('--method', default='pinn', help='model to train (default %(default)s)')
    p.add_argument('--preset', default='demo', help='training preset (default %(default)s)')
    p.add_argument('--model', default=None, help='use this trajectory checkpoint instead of training one')
    p.add_argument('--dynamics-model', default=None,
                   help='use this dynamics checkpoint (trainer --method dynamics) instead of training one')
    p.add_argument('--rate', type=float, default=1.0, help='replay speed factor (default %(default)s)')
    p.add_argument('--timeout', type=float, default=120.0,
                   help='bound on the live part in seconds (default %(default)s)')
    return p


def step(n: int, text: str) -> None:
    print(f'[demo {n}/5] {text}', flush=True)


@contextmanager
def demo_domain():
    """The caller's isolated domain if it has one (tests), else a freshly reserved one."""
    from contact_estimator.ros.ros_env import isolated_env, reserved_domain
    if os.environ.get('ROS_AUTOMATIC_DISCOVERY_RANGE') == 'LOCALHOST' and os.environ.get('ROS_DOMAIN_ID'):
        yield isolated_env(int(os.environ['ROS_DOMAIN_ID']))
    else:
        with reserved_domain(apply_to_os_environ=True) as env:
            yield env


def _start(module: str, node: str, params: dict, env: dict, out: Path, tag: str):
    proc = start_node(module, node, params, env, out, tag)
    proc.tag = tag
    return proc


def _wait_for(proc, text: str, timeout: float) -> None:
    if not wait_for_output(proc, text, timeout):
        state = f'exited (rc {proc.returncode})' if proc.poll() is not None else 'still running'
        raise DemoError(f'{proc.tag}: "{text}" not seen within {timeout:.0f} s ({state}); '
                        f'see {proc.log_path}')


def _wait(proc, timeout: float, sig=None) -> int:
    """Exit code (after sending `sig`, if given) within `timeout` s, else DemoError (killed)."""
    try:
        return stop_node(proc, sig, timeout) if sig is not None else wait_node(proc, timeout)
    except NodeTimeout:
        raise DemoError(f'{proc.tag} did not finish within {timeout:.0f} s (killed); '
                        f'see {proc.log_path}') from None


def unseen_push_bag(material: str, path: Path, t_end: float = 6.0, seed: int = 7) -> Path:
    """A contact bag of `material` under UNSEEN_PUSH (noise 0.01 relative), ground truth included."""
    from contact_estimator.data.contact_bag import write_contact_bag
    from contact_estimator.data.series import ContactData, MaterialSeries
    from contact_estimator.data.synthetic import noise_scale
    from contact_estimator.physics.forcing import Forcing
    from contact_estimator.physics.lugre import Unmodelled
    from contact_estimator.physics.materials import load_materials, lookup
    from contact_estimator.physics.pushes import Onset, simulate_rows
    m = lookup(load_materials(), material)
    push = Onset(Forcing(*UNSEEN_PUSH), 0.5)
    t = 0.01 * np.arange(int(round(t_end / 0.01)) + 1)
    truth = simulate_rows([(m, push, Unmodelled())], t, substeps=10)[0]
    meas = truth + np.random.default_rng(seed).standard_normal(truth.shape) * noise_scale(truth, 0.01, 'relative')
    series = MaterialSeries(m, t, meas, np.asarray(push(t), float), truth)
    source = {'kind': 'demo', 'push': 'unseen multi-sine from 0.5 s', 'noise': {'sigma': 0.01, 'mode': 'relative'}}
    return write_contact_bag(path, ContactData([series], source=source), overwrite=True)


# offset [N], (amplitude [N], frequency [Hz], phase [rad]): not the paper push the models learned
UNSEEN_PUSH = (90.0, ((60.0, 0.45, 0.3), (35.0, 1.9, 1.0), (15.0, 2.8, 2.0)))
TRAJECTORY_NODE = 'contact_estimator_trajectory'


def _estimators(models: dict, material: str, env: dict, out: Path) -> list:
    """The observer (dynamics model) and the trajectory estimator (PINN, renamed node)."""
    from contact_estimator.data.topics import topic_name
    common = {'material': material, 'input_topic': topic_name(material, 'measured_state'),
              'force_topic': topic_name(material, 'applied_force')}
    obs = _start('estimator_node', 'contact_estimator',
                 dict(common, mode='observer', model_path=str(models['dynamics'])), env, out, 'estimator')
    traj = start_node('estimator_node', TRAJECTORY_NODE,
                      dict(common, mode='trajectory', model_path=str(models['trajectory'])), env, out,
                      'estimator_trajectory', ('-r', f'__node:={TRAJECTORY_NODE}'))
    traj.tag = 'estimator_trajectory'
    return [obs, traj]


def run_live(push_bag: Path, models: dict, material: str, rate: float, out: Path, timeout: float) -> dict:
    """replay -> estimators -> recorder on an isolated domain; returns the recorded bag path + node info."""
    from contact_estimator.data.topics import topic_name
    measured, force = topic_name(material, 'measured_state'), topic_name(material, 'applied_force')
    live_bag = out / 'live_bag'
    procs = []
    with demo_domain() as env:
        print(f'  DDS: ROS_DOMAIN_ID={env["ROS_DOMAIN_ID"]}, discovery range LOCALHOST', flush=True)
        try:
            procs += _estimators(models, material, env, out)
            rec = _start('recorder_node', 'contact_recorder',
                         {'output': str(live_bag), 'overwrite': True, 'discovery_period': 0.2,
                          'topics': [f'/contact/{material}/*', '/contact_estimator/*', f'/{TRAJECTORY_NODE}/*',
                                     '/diagnostics']}, env, out, 'recorder')
            procs.append(rec)
            for topic in ('wrench', 'wrench_sigma', 'observer'):
                _wait_for(rec, f'recording /contact_estimator/{topic}', 60)
            _wait_for(rec, f'recording /{TRAJECTORY_NODE}/wrench', 60)
            rep = _start('replay_node', 'contact_replay',
                         {'source': 'bag', 'bag_path': str(push_bag), 'rate': float(rate),
                          'stamp_mode': 'shift', 'include_topics': [f'/contact/{material}/*'],
                          'wait_for_subscribers': ['*=1', f'{measured}=3', f'{force}=2'], 'wait_timeout': 30.0},
                         env, out, 'replay')
            procs.append(rep)
            t0 = time.monotonic()
            rc_rep = _wait(rep, timeout)
            wall = time.monotonic() - t0
            if rc_rep != 0:
                raise DemoError(f'replay exited with rc {rc_rep}; see {rep.log_path}')
            if 'timed out' in node_output(rep):
                raise DemoError(f'replay started before every subscriber was matched; see {rep.log_path}')
            time.sleep(1.5)   # last estimates in flight, one more diagnostics message
            rcs = {p.tag: _wait(p, 20.0, signal.SIGINT) for p in procs if p is not rep}
            bad = {k: v for k, v in rcs.items() if v != 0}
            if bad:
                raise DemoError(f'nodes exited with non-zero status {bad}; logs in {out}')
            for p in procs:
                if 'Traceback' in node_output(p):
                    raise DemoError(f'{p.tag} logged a traceback; see {p.log_path}')
        finally:
            for p in procs:
                if p.poll() is None:
                    p.kill()
                    p.wait(timeout=10)
    return {'live_bag': live_bag, 'replay_wall_s': wall, 'logs': [str(p.log_path) for p in procs]}


def _stamp(m) -> int:
    return m.header.stamp.sec * 10**9 + m.header.stamp.nanosec


def _mae(est, truth) -> dict:
    """F_n / F_t MAE of {stamp: (F_n, F_t)} against {stamp: true WrenchStamped}, and the count."""
    keys = [k for k in est if k in truth]
    if not keys:
        return {'f_n': float('nan'), 'f_t': float('nan'), 'samples': 0}
    en = np.array([est[k][0] - truth[k].wrench.force.z for k in keys])
    et = np.array([est[k][1] - truth[k].wrench.force.x for k in keys])
    return {'f_n': float(np.mean(np.abs(en))), 'f_t': float(np.mean(np.abs(et))), 'samples': len(keys)}


def _last_diagnostics(diags, prefix: str) -> dict:
    last = {}
    for _, arr in diags:
        for st in arr.status:
            if st.name.startswith(prefix + ':'):
                last = {kv.key: kv.value for kv in st.values}
    return last


def summarize(live_bag: Path, material: str) -> dict:
    """Numbers of the run, from the recorded bag (independent of the nodes' own bookkeeping)."""
    from diagnostic_msgs.msg import DiagnosticArray
    from geometry_msgs.msg import Vector3Stamped, WrenchStamped
    from rclpy.serialization import deserialize_message
    from sensor_msgs.msg import JointState

    from contact_estimator.bags.reader import BagReader
    from contact_estimator.data.topics import topic_name
    from contact_estimator.physics.materials import load_materials, lookup
    msgs = {}
    for raw in BagReader(live_bag).messages():
        msgs.setdefault(raw.topic, []).append(raw)

    def decode(topic, cls):
        return [(r, deserialize_message(r.data, cls)) for r in msgs.get(topic, [])]

    mat = lookup(load_materials(), material)
    measured = decode(topic_name(material, 'measured_state'), JointState)
    truth = {_stamp(m): m for _, m in decode(topic_name(material, 'true_wrench'), WrenchStamped)}
    wrench = decode('/contact_estimator/wrench', WrenchStamped)
    traj = decode(f'/{TRAJECTORY_NODE}/wrench', WrenchStamped)
    adm = decode('/contact_estimator/admissibility', Vector3Stamped)
    diags = decode('/diagnostics', DiagnosticArray)
    in_stamps = sorted(_stamp(m) for _, m in measured)
    obs = _mae({_stamp(m): (m.wrench.force.z, m.wrench.force.x) for _, m in wrench}, truth)
    raw = _mae({_stamp(m): (mat.k * m.position[0], mat.sigma0 * m.position[2]) for _, m in measured}, truth)
    trj = _mae({_stamp(m): (m.wrench.force.z, m.wrench.force.x) for _, m in traj}, truth)
    # Added latency on the recorder's clock: the estimate's receipt minus its input's receipt.
    in_log = {_stamp(m): r.log_time_ns for r, m in measured}
    e2e = np.array([(r.log_time_ns - in_log[_stamp(m)]) * 1e-3 for r, m in wrench if _stamp(m) in in_log])
    flags = np.array([m.vector.y for _, m in adm])
    last = _last_diagnostics(diags, 'contact_estimator')

    def pct(a, q):
        return float(np.percentile(a, q)) if len(a) else float('nan')

    return {
        'messages_in': len(measured), 'estimates_out': len(wrench), 'trajectory_estimates_out': len(traj),
        'one_estimate_per_input': sorted(_stamp(m) for _, m in wrench) == in_stamps
        and sorted(_stamp(m) for _, m in traj) == in_stamps,
        'admissibility_out': len(adm),
        'force_mae_n': obs['f_n'], 'force_mae_t': obs['f_t'], 'matched_with_truth': obs['samples'],
        'raw_mae_n': raw['f_n'], 'raw_mae_t': raw['f_t'],
        'trajectory_mae_n': trj['f_n'], 'trajectory_mae_t': trj['f_t'],
        'force_n_mean_abs': float(np.mean([abs(t.wrench.force.z) for t in truth.values()])) if truth else float('nan'),
        'damping_estimate': last.get('damping'), 'damping_sigma': last.get('damping_sigma'), 'true_c_n': mat.c_n,
        'admissible_share': float(np.mean(flags == 1.0)) if len(flags) else float('nan'),
        'estimator_processing_latency_us': {'p50': float(last.get('processing_latency_p50_us', 'nan')),
                                            'p99': float(last.get('processing_latency_p99_us', 'nan'))},
        'end_to_end_latency_us': {'p50': pct(e2e, 50), 'p99': pct(e2e, 99),
                                  'what': 'recorder receipt of the input sample -> recorder receipt of its estimate'},
        'estimator_diagnostics': last,
        'trajectory_diagnostics': _last_diagnostics(diags, TRAJECTORY_NODE),
    }


def _train(kind: str, args, dataset: Path, out: Path) -> tuple:
    """(checkpoint, trained here?) of the trajectory ('pinn') or dynamics model."""
    given = args.model if kind == 'trajectory' else args.dynamics_model
    if given:
        path = Path(given).resolve()
        step(2, f'using the given {kind} checkpoint {path} (no training in this run)')
        if not path.is_file():
            raise DemoError(f'--{"model" if kind == "trajectory" else "dynamics-model"} {path} not found')
        return path, False
    from contact_estimator.training import cli as trainer_cli
    method, preset = (args.method, args.preset) if kind == 'trajectory' else ('dynamics', 'quick')
    path = out / f'model_{method}.pt'
    step(2, f'training a {method} model (preset {preset}) -> {path}')
    t0 = time.perf_counter()
    rc = trainer_cli.main(['--bag', str(dataset), '--method', method, '--preset', preset, '--out', str(path)])
    if rc != 0:
        raise DemoError(f'training {method} failed (rc {rc})')
    print(f'  trained in {time.perf_counter() - t0:.1f} s', flush=True)
    return path, True


def _print(summary: dict, args, live: dict, out: Path) -> None:
    s, lat, e2e = summary, summary['estimator_processing_latency_us'], summary['end_to_end_latency_us']
    print(f'''
  material            {args.material} (held out from training), a push no model was trained on
  messages in         {s["messages_in"]} measured samples over {live["replay_wall_s"]:.1f} s
  estimates out       observer {s["estimates_out"]}, trajectory {s["trajectory_estimates_out"]} \
({"one per input" if s["one_estimate_per_input"] else "NOT one per input"})
  F_n MAE             observer {s["force_mae_n"]:.3f} N | raw k*delta_meas {s["raw_mae_n"]:.3f} N | \
trajectory (PINN) {s["trajectory_mae_n"]:.3f} N   (mean |F_n| {s["force_n_mean_abs"]:.1f} N)
  F_t MAE             observer {s["force_mae_t"]:.3f} N | raw sigma0*z_meas {s["raw_mae_t"]:.3f} N | \
trajectory (PINN) {s["trajectory_mae_t"]:.3f} N
  damping             online {s["damping_estimate"]} +- {s["damping_sigma"]} N s/m (true c_n {s["true_c_n"]:g})
  admissible share    {s["admissible_share"]:.3f}
  latency             observer p50 {lat["p50"]:.0f} us / p99 {lat["p99"]:.0f} us; \
input -> estimate (recorder clock) p50 {e2e["p50"]:.0f} us / p99 {e2e["p99"]:.0f} us
  live bag            {live["live_bag"]}
  summary             {out / "summary.json"}''', flush=True)


def main(argv: Optional[List[str]] = None) -> int:
    args = build_parser().parse_args(argv)
    out = Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    dataset = out / 'dataset_bag'
    t_start = time.perf_counter()
    try:
        if args.rate <= 0:
            raise DemoError(f'--rate must be > 0, got {args.rate}')
        from contact_estimator.data import generate
        step(1, f'generating the dataset bag {dataset}')
        if generate.main(['--out', str(dataset), '--force']) != 0:
            raise DemoError('dataset generation failed')
        models, trained = {}, {}
        for kind in ('trajectory', 'dynamics'):
            models[kind], trained[kind] = _train(kind, args, dataset, out)
        push_bag = unseen_push_bag(args.material, out / 'unseen_push_bag')
        step(3, f'{args.material} under a push no model was trained on -> {push_bag}')
        step(4, f'live: replay -> estimator (observer) + {TRAJECTORY_NODE} -> recorder (rate {args.rate})')
        live = run_live(push_bag, models, args.material, args.rate, out, args.timeout)
        step(5, 'summary')
        summary = summarize(live['live_bag'], args.material)
    except DemoError as exc:
        print(f'contact-estimator demo: FAILED: {exc}', file=sys.stderr)
        return 1
    summary.update({'dataset_bag': str(dataset), 'unseen_push_bag': str(push_bag),
                    'models': {k: str(v) for k, v in models.items()}, 'model': str(models['trajectory']),
                    'models_trained_in_this_run': trained, 'model_trained_in_this_run': trained['trajectory'],
                    'live_bag': str(live['live_bag']), 'logs': live['logs'], 'material': args.material,
                    'replay_wall_s': live['replay_wall_s'], 'total_s': time.perf_counter() - t_start})
    (out / 'summary.json').write_text(json.dumps(summary, indent=2, default=str))
    _print(summary, args, live, out)
    ok = summary['messages_in'] > 0 and summary['one_estimate_per_input']
    if not ok:
        print('contact-estimator demo: FAILED: estimates do not match the inputs one to one', file=sys.stderr)
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
