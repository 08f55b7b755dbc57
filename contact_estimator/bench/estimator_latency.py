"""Benchmark of the live estimator over real DDS (FastDDS, loopback, isolated domain).

Two nodes are measured in the same run, each in its own process, each driven by the same in-process
driver with sensor_msgs/JointState samples:
  - `estimator`: the estimator node (contact_estimator.ros.estimator_node) with a checkpoint of the paper
    architecture (weights untrained: the inference cost depends on the architecture only);
  - `echo`: a bare rclpy node that answers every JointState with a WrenchStamped carrying the same
    header (the floor of what any rclpy node can do on this machine).
Phases per node:
  1. fixed rate: `rate_hz` (1 kHz) for `duration_s` (10 s; quick: 2 s), stamps = publish wall time;
     reports drops (inputs without an output), added latency p50/p99/max = output publish time (the
     output's DDS source timestamp) - input stamp, and the arrival latency at the driver;
  2. saturation: 3 bursts of `burst` samples published back to back (fewer than the reliable
     KEEP_LAST 1000 queues hold, so nothing is overwritten); throughput = outputs received per
     second from the first send to the last output (median of the bursts).
The estimator runs with its default executor (rclpy.experimental EventsExecutor); in the full run it
is measured with the SingleThreadedExecutor as well (`estimator_single_threaded`), and the echo node
with the EventsExecutor too (`echo_events`, ratios in `ratios_vs_echo_events`). The goal ratios use
the bare echo node (`echo`: rclpy.spin, the default executor).
Ratios against the echo node: throughput, p99 latency. Also single-sample ContactModel.predict time.
Goals (issue 6): 0 drops at 1 kHz, p99 added latency <= 1 ms, throughput >= 0.9x echo, inference <= 50 us.
"""
import os
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

from contact_estimator.ros.launch import NodeTimeout, start_process, stop_node

GOALS = {'drops_at_1khz': 0, 'p99_added_latency_us': 1000.0, 'throughput_vs_echo': 0.9,
         'single_sample_inference_us': 50.0}
IN_TOPIC = '/bench/measured_state'
OUT_TOPIC = '/bench/wrench'


# ---------------------------------------------------------------- the bare echo node (a subprocess)
def echo_main(events: bool = False) -> int:
    import rclpy
    from geometry_msgs.msg import WrenchStamped
    from rclpy.executors import ExternalShutdownException
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from sensor_msgs.msg import JointState
    rclpy.init()
    node = rclpy.create_node('bench_echo')
    qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
    pub = node.create_publisher(WrenchStamped, OUT_TOPIC, qos)

    spent = []

    def on_state(msg):
        t0 = time.perf_counter_ns()
        out = WrenchStamped()
        out.header = msg.header
        out.wrench.force.z = msg.position[0] if msg.position else 0.0
        pub.publish(out)
        spent.append((time.perf_counter_ns() - t0) * 1e-3)

    node.create_subscription(JointState, IN_TOPIC, on_state, qos)
    print('echo ready', flush=True)
    try:
        if events:
            from rclpy.experimental import EventsExecutor
            executor = EventsExecutor()
            executor.add_node(node)
            while rclpy.ok():   # (EventsExecutor.spin() ran no callbacks here; spin_once does)
                executor.spin_once(timeout_sec=0.05)
        else:
            rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if spent:     # the callback's own time (bench/estimator_observer.py reads it from the log)
            print(f'echo callback us p50 {np.percentile(spent, 50):.2f} p99 {np.percentile(spent, 99):.2f}', flush=True)
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


# ---------------------------------------------------------------- driver
class Driver:
    def __init__(self, context):
        import rclpy
        from geometry_msgs.msg import WrenchStamped
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        from sensor_msgs.msg import JointState
        self.JointState = JointState
        self.node = rclpy.create_node('bench_driver', context=context)
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)
        qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
        self.pub = self.node.create_publisher(JointState, IN_TOPIC, qos)
        self.sub = self.node.create_subscription(WrenchStamped, OUT_TOPIC, self.on_out, qos)
        self.received = {}
        self.lock = threading.Lock()

    def on_out(self, msg, info):
        now = time.time_ns()
        stamp = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
        with self.lock:
            self.received[stamp] = (info['source_timestamp'], now)

    def spin_until(self, cond, timeout):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and not cond():
            self.executor.spin_once(timeout_sec=0.02)
        return cond()

    def sample(self, stamp_ns: int, i: int):
        msg = self.JointState()
        msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(stamp_ns, 1_000_000_000)
        msg.header.frame_id = 'contact'
        msg.name = ['delta', 'v', 'z']
        msg.position = [1e-3 * np.sin(i * 0.01), 1e-2 * np.cos(i * 0.01), 1e-3]
        return msg

    def run_phase(self, n: int, period_s: float, settle_s: float = 2.0):
        """Publish n samples (period 0: back to back) from a thread; spin the outputs here."""
        self.received = {}
        sent = []
        done = threading.Event()

        def publisher():
            t_next = time.perf_counter()
            last = 0
            for i in range(n):
                if period_s > 0:
                    t_next += period_s
                    while True:
                        dt = t_next - time.perf_counter()
                        if dt <= 0:
                            break
                        time.sleep(dt if dt > 0.0003 else 0)
                stamp = time.time_ns()
                if stamp <= last:
                    stamp = last + 1
                last = stamp
                self.pub.publish(self.sample(stamp, i))
                sent.append(stamp)
            done.set()

        th = threading.Thread(target=publisher, daemon=True)
        t0 = time.perf_counter()
        th.start()
        while not done.is_set():
            self.executor.spin_once(timeout_sec=0.005)
        self.spin_until(lambda: len(self.received) >= n, settle_s + n * 0.002)
        th.join(timeout=5)
        with self.lock:
            got = dict(self.received)
        t_last = max((v[1] for v in got.values()), default=0)
        return sent, got, t0, t_last

    def close(self):
        self.executor.shutdown()
        self.node.destroy_node()


def _stats(sent, got, t_first_ns=None):
    hits = [s for s in sent if s in got]
    added = np.array([(got[s][0] - s) * 1e-3 for s in hits])
    arrival = np.array([(got[s][1] - s) * 1e-3 for s in hits])

    def pct(a, q):
        return round(float(np.percentile(a, q)), 2) if len(a) else None
    out = {'sent': len(sent), 'received': len(hits), 'drops': len(sent) - len(hits),
           'added_latency_us': {'p50': pct(added, 50), 'p99': pct(added, 99), 'max': pct(added, 100)},
           'arrival_latency_us': {'p50': pct(arrival, 50), 'p99': pct(arrival, 99)}}
    if hits and t_first_ns is not None:
        span = (max(got[s][1] for s in hits) - t_first_ns) * 1e-9
        out['throughput_per_s'] = round(len(hits) / span, 1) if span > 0 else None
    return out


def _measure(driver, rate_hz, duration_s, burst):
    if not driver.spin_until(lambda: driver.pub.get_subscription_count() >= 1, 60):
        raise RuntimeError('the node under test never subscribed to ' + IN_TOPIC)
    if not driver.spin_until(lambda: driver.sub.get_publisher_count() >= 1, 30):
        raise RuntimeError('the node under test never published ' + OUT_TOPIC)
    # warm-up (first-call costs, discovery of the reverse path)
    driver.run_phase(200, 0.002)
    n = int(rate_hz * duration_s)
    sent, got, _, _ = driver.run_phase(n, 1.0 / rate_hz)
    fixed = _stats(sent, got)
    fixed['achieved_send_rate_hz'] = round((len(sent) - 1) / ((sent[-1] - sent[0]) * 1e-9), 1) if len(sent) > 1 else None
    bursts = []
    for _ in range(3):
        sent, got, _, _ = driver.run_phase(burst, 0.0, settle_s=5.0)
        bursts.append(_stats(sent, got, t_first_ns=sent[0] if sent else None))
        driver.spin_until(lambda: False, 0.3)
    tps = [b.get('throughput_per_s') or 0.0 for b in bursts]
    sat = dict(bursts[int(np.argsort(tps)[1])])
    sat['throughput_per_s_bursts'] = tps
    sat['drops_total'] = sum(b['drops'] for b in bursts)
    return {'fixed_rate': fixed, 'saturation': sat}


def _stop(proc):
    try:
        return stop_node(proc)
    except NodeTimeout:
        return proc.returncode


def _inference_us(model_path, n=3000):
    from contact_estimator.models.contact_model import ContactModel
    model = ContactModel.load(model_path)
    mat = model.material('material_3')
    out = {}
    for backend in ('numpy', 'torch'):
        model.predict(mat, 0.0, backend=backend)
        times = np.empty(n)
        for i in range(n):
            t = (i % 500) * 0.01
            t0 = time.perf_counter()
            model.predict(mat, t, backend=backend)
            times[i] = time.perf_counter() - t0
        out[backend] = {'median_us': round(float(np.median(times)) * 1e6, 2),
                        'p99_us': round(float(np.percentile(times, 99)) * 1e6, 2)}
    return out


def _paper_checkpoint(folder: Path) -> Path:
    """ContactModel with the paper architecture (untrained weights) saved as a real checkpoint."""
    from contact_estimator.models.contact_model import ContactModel
    from contact_estimator.models.networks import ContactNet
    from contact_estimator.physics.materials import load_materials
    from contact_estimator.training.config import training_config
    cfg = training_config('paper')
    model = ContactModel(ContactNet(cfg['architecture']), 'pinn', cfg, load_materials())
    return model.save(folder / 'bench_paper_arch.pt', {'note': 'benchmark: paper architecture, untrained'})


def run(quick: bool = False) -> dict:
    import rclpy
    from rclpy.context import Context

    from contact_estimator.ros.ros_env import assert_isolated, isolated_env, reserved_domain
    rate_hz = 1000.0
    duration_s = 2.0 if quick else 10.0
    burst = 900
    own_domain = None
    if os.environ.get('ROS_AUTOMATIC_DISCOVERY_RANGE') != 'LOCALHOST' or 'ROS_DOMAIN_ID' not in os.environ:
        own_domain = reserved_domain(apply_to_os_environ=True)
        own_domain.__enter__()
    try:
        assert_isolated()
        env = isolated_env(int(os.environ['ROS_DOMAIN_ID']))
        root = str(Path(__file__).resolve().parents[2])
        env['PYTHONPATH'] = os.pathsep.join(filter(None, [root, env.get('PYTHONPATH')]))
        tmp = Path(tempfile.mkdtemp(prefix='bench_estimator_'))
        model_path = _paper_checkpoint(tmp)
        results = {'rate_hz': rate_hz, 'duration_s': duration_s, 'burst': burst, 'quick': quick,
                   'cpu_count': os.cpu_count(), 'model': 'paper architecture (untrained weights)'}
        results['single_sample_inference'] = _inference_us(model_path, 1000 if quick else 3000)
        ctx = Context()
        rclpy.init(context=ctx)
        driver = Driver(ctx)
        try:
            est_cmd = [sys.executable, '-m', 'contact_estimator.ros.estimator_node', '--ros-args',
                       '-p', 'mode:=trajectory', '-p', f'model_path:={model_path}', '-p', 'material:=material_3',
                       '-p', f'input_topic:={IN_TOPIC}', '-p', f'wrench_topic:={OUT_TOPIC}',
                       '-p', 'admissibility_topic:=/bench/admissibility',
                       '-p', 'state_topic:=/bench/state', '-p', 'diagnostics_topic:=/bench/diagnostics']
            nodes = {
                'echo': [sys.executable, '-m', 'contact_estimator.bench.estimator_latency', '--echo'],
                'estimator': est_cmd,
            }
            if not quick:
                nodes['estimator_single_threaded'] = est_cmd + ['-p', 'executor:=single_threaded']
                nodes['echo_events'] = nodes['echo'] + ['--events']
            for name, cmd in nodes.items():
                proc = start_process(cmd, env, tmp / f'{name}.log')
                try:
                    res = _measure(driver, rate_hz, duration_s, burst)
                finally:
                    rc = _stop(proc)
                res['exit_code'] = rc
                results[name] = res
        finally:
            driver.close()
            ctx.try_shutdown()
        est, echo = results['estimator'], results['echo']

        def ratio(a, b):
            return round(a / b, 3) if a and b else None
        if 'echo_events' in results:
            ev = results['echo_events']
            results['ratios_vs_echo_events'] = {
                'throughput': ratio(est['saturation'].get('throughput_per_s'),
                                    ev['saturation'].get('throughput_per_s')),
                'p99_added_latency': ratio(est['fixed_rate']['added_latency_us']['p99'],
                                           ev['fixed_rate']['added_latency_us']['p99'])}
        results['ratios'] = {
            'throughput_vs_echo': ratio(est['saturation'].get('throughput_per_s'),
                                        echo['saturation'].get('throughput_per_s')),
            'p99_added_latency_vs_echo': ratio(est['fixed_rate']['added_latency_us']['p99'],
                                               echo['fixed_rate']['added_latency_us']['p99']),
        }
        p99 = est['fixed_rate']['added_latency_us']['p99']
        inf = results['single_sample_inference']['numpy']['median_us']
        results['goal_met'] = {
            'drops_at_1khz': est['fixed_rate']['drops'] == 0,
            'p99_added_latency_le_1ms': p99 is not None and p99 <= GOALS['p99_added_latency_us'],
            'throughput_ge_0.9x_echo': (results['ratios']['throughput_vs_echo'] or 0) >= GOALS['throughput_vs_echo'],
            'single_sample_inference_le_50us': inf <= GOALS['single_sample_inference_us'],
        }
        results['goals'] = GOALS
        results['logs'] = str(tmp)
        return results
    finally:
        if own_domain is not None:
            own_domain.__exit__(None, None, None)


if __name__ == '__main__':
    if '--echo' in sys.argv:
        sys.exit(echo_main(events='--events' in sys.argv))
    import json
    print(json.dumps(run(quick='--quick' in sys.argv), indent=2))
