"""`contact-estimator demo` (`make demo`): the whole product end to end, on an isolated local DDS domain.

1. generate the synthetic dataset bag (contact-estimator generate: all materials of config/materials.yaml);
2. train a small PINN from that bag (contact-estimator train, preset `demo` of config/training.yaml),
   or use --model CHECKPOINT (then no training: the summary says so);
3. start estimator and recorder, then replay the held-out material's topics from the dataset bag
   (stamps shifted to now, at --rate; the default 0.5 streams the 5-s series over ~10 s);
4. stop everything with SIGINT, check every node exited with rc 0, and summarise from the recorded bag:
   messages in/out, force MAE against the ground truth (true_wrench), admissibility share, latency.
Output under --out (default ./out/demo): dataset bag, model, live bag, node logs, summary.json.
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
    p.add_argument('--model', default=None, help='use this checkpoint instead of training one')
    p.add_argument('--rate', type=float, default=0.5, help='replay speed factor (default %(default)s)')
    p.add_argument('--timeout', type=float, default=120.0,
                   help='bound on the live part in seconds (default %(default)s)')
    return p


def step(n: int, text: str) -> None:
    print(f'[demo {n}/4] {text}', flush=True)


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


def run_live(dataset: Path, model: Path, material: str, rate: float, out: Path, timeout: float) -> dict:
    """replay -> estimator -> recorder on an isolated domain; returns the recorded bag path + node info."""
    from contact_estimator.data.topics import topic_name
    measured = topic_name(material, 'measured_state')
    live_bag = out / 'live_bag'
    procs = []
    with demo_domain() as env:
        print(f'  DDS: ROS_DOMAIN_ID={env["ROS_DOMAIN_ID"]}, discovery range LOCALHOST', flush=True)
        try:
            est = _start('estimator_node', 'contact_estimator',
                         {'mode': 'trajectory', 'model_path': str(model), 'material': material, 'input_topic': measured},
                         env, out, 'estimator')
            procs.append(est)
            rec = _start('recorder_node', 'contact_recorder',
                         {'output': str(live_bag), 'overwrite': True, 'discovery_period': 0.2,
                          'topics': [f'/contact/{material}/*', '/contact_estimator/*', '/diagnostics']},
                         env, out, 'recorder')
            procs.append(rec)
            for topic in ('wrench', 'admissibility', 'state'):
                _wait_for(rec, f'recording /contact_estimator/{topic}', 60)
            rep = _start('replay_node', 'contact_replay',
                         {'source': 'bag', 'bag_path': str(dataset), 'rate': float(rate),
                          'stamp_mode': 'shift', 'include_topics': [f'/contact/{material}/*'],
                          'wait_for_subscribers': ['*=1', f'{measured}=2'], 'wait_timeout': 30.0},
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
            rcs = {'estimator': _wait(est, 20.0, signal.SIGINT),
                   'recorder': _wait(rec, 20.0, signal.SIGINT)}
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


def summarize(live_bag: Path, material: str) -> dict:
    """Numbers of the run, from the recorded bag (independent of the nodes' own bookkeeping)."""
    from diagnostic_msgs.msg import DiagnosticArray
    from geometry_msgs.msg import Vector3Stamped, WrenchStamped
    from rclpy.serialization import deserialize_message
    from sensor_msgs.msg import JointState

    from contact_estimator.bags.reader import BagReader
    from contact_estimator.data.topics import topic_name
    reader = BagReader(live_bag)
    msgs = {}
    for raw in reader.messages():
        msgs.setdefault(raw.topic, []).append(raw)

    def decode(topic, cls):
        return [(r, deserialize_message(r.data, cls)) for r in msgs.get(topic, [])]

    def stamp(m):
        return m.header.stamp.sec * 10**9 + m.header.stamp.nanosec

    measured = decode(topic_name(material, 'measured_state'), JointState)
    truth = {stamp(m): m for _, m in decode(topic_name(material, 'true_wrench'), WrenchStamped)}
    wrench = decode('/contact_estimator/wrench', WrenchStamped)
    adm = decode('/contact_estimator/admissibility', Vector3Stamped)
    diags = decode('/diagnostics', DiagnosticArray)
    in_stamps = {stamp(m) for _, m in measured}
    est_stamps = [stamp(m) for _, m in wrench]
    matched = [(m, truth[stamp(m)]) for _, m in wrench if stamp(m) in truth]
    err_n = np.array([m.wrench.force.z - t.wrench.force.z for m, t in matched])
    err_t = np.array([m.wrench.force.x - t.wrench.force.x for m, t in matched])
    ref_n = np.array([abs(t.wrench.force.z) for _, t in matched])
    # Added latency on the recorder's clock: the estimate's receipt minus its input's receipt.
    in_log = {stamp(m): r.log_time_ns for r, m in measured}
    e2e = np.array([(r.log_time_ns - in_log[stamp(m)]) * 1e-3 for r, m in wrench if stamp(m) in in_log])
    flags = np.array([m.vector.y for _, m in adm])
    last = {}
    for _, arr in diags:
        for st in arr.status:
            if st.name.startswith('contact_estimator'):
                last = {kv.key: kv.value for kv in st.values}

    def pct(a, q):
        return float(np.percentile(a, q)) if len(a) else float('nan')

    return {
        'messages_in': len(measured),
        'estimates_out': len(wrench),
        'one_estimate_per_input': sorted(est_stamps) == sorted(in_stamps) and len(est_stamps) == len(in_stamps),
        'admissibility_out': len(adm),
        'force_mae_n': float(np.mean(np.abs(err_n))) if len(err_n) else float('nan'),
        'force_mae_t': float(np.mean(np.abs(err_t))) if len(err_t) else float('nan'),
        'force_n_mean_abs': float(np.mean(ref_n)) if len(ref_n) else float('nan'),
        'matched_with_truth': len(matched),
        'admissible_share': float(np.mean(flags == 1.0)) if len(flags) else float('nan'),
        'estimator_processing_latency_us': {'p50': float(last.get('processing_latency_p50_us', 'nan')),
                                            'p99': float(last.get('processing_latency_p99_us', 'nan'))},
        'end_to_end_latency_us': {'p50': pct(e2e, 50), 'p99': pct(e2e, 99),
                                  'what': 'recorder receipt of the input sample -> recorder receipt of its estimate'},
        'estimator_diagnostics': last,
    }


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
        if args.model:
            model = Path(args.model).resolve()
            step(2, f'using the given checkpoint {model} (no training in this run)')
            if not model.is_file():
                raise DemoError(f'--model {model} not found')
            trained = False
        else:
            from contact_estimator.training import cli as trainer_cli
            model = out / f'model_{args.method}.pt'
            step(2, f'training a {args.method} model (preset {args.preset}) -> {model}')
            t0 = time.perf_counter()
            rc = trainer_cli.main(['--bag', str(dataset), '--method', args.method, '--preset', args.preset,
                                   '--out', str(model)])
            if rc != 0:
                raise DemoError(f'training failed (rc {rc})')
            print(f'  trained in {time.perf_counter() - t0:.1f} s', flush=True)
            trained = True
        step(3, f'live: replay {args.material} -> estimator -> recorder (rate {args.rate})')
        live = run_live(dataset, model, args.material, args.rate, out, args.timeout)
        step(4, 'summary')
        summary = summarize(live['live_bag'], args.material)
    except DemoError as exc:
        print(f'contact-estimator demo: FAILED: {exc}', file=sys.stderr)
        return 1
    summary.update({'dataset_bag': str(dataset), 'model': str(model), 'model_trained_in_this_run': trained,
                    'live_bag': str(live['live_bag']), 'logs': live['logs'], 'material': args.material,
                    'replay_wall_s': live['replay_wall_s'], 'total_s': time.perf_counter() - t_start})
    (out / 'summary.json').write_text(json.dumps(summary, indent=2, default=str))
    lat, e2e = summary['estimator_processing_latency_us'], summary['end_to_end_latency_us']
    print(f'''
  material            {args.material} (held out from training)
  messages in         {summary["messages_in"]} measured samples over {live["replay_wall_s"]:.1f} s
  estimates out       {summary["estimates_out"]} wrenches, {summary["admissibility_out"]} cone flags \
({"one per input" if summary["one_estimate_per_input"] else "NOT one per input"})
  force MAE           F_n {summary["force_mae_n"]:.3f} N, F_t {summary["force_mae_t"]:.3f} N \
(mean |F_n| {summary["force_n_mean_abs"]:.1f} N; vs true_wrench, {summary["matched_with_truth"]} samples)
  admissible share    {summary["admissible_share"]:.3f}
  latency             estimator p50 {lat["p50"]:.0f} us / p99 {lat["p99"]:.0f} us; \
input -> estimate (recorder clock) p50 {e2e["p50"]:.0f} us / p99 {e2e["p99"]:.0f} us
  dataset bag         {dataset}
  model               {model}{"" if trained else " (given, not trained here)"}
  live bag            {live["live_bag"]}
  summary             {out / "summary.json"}''', flush=True)
    ok = summary['messages_in'] > 0 and summary['one_estimate_per_input']
    if not ok:
        print('contact-estimator demo: FAILED: estimates do not match the inputs one to one', file=sys.stderr)
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
