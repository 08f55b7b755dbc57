"""Benchmark of the live estimator in observer mode over real DDS (FastDDS, loopback, isolated domain).

The driver of bench/estimator_latency.py, extended with the applied force: per sample it publishes a
geometry_msgs/WrenchStamped on /bench/applied_force, then the sensor_msgs/JointState with the same
stamp (the publish wall time), values from a material_3 stream under a multi-sine push (1 kHz
samples, noise 0.01 relative). Two nodes in the same run, each in its own process:
  - `echo`: the bare rclpy node of estimator_latency (JointState in, WrenchStamped out; its callback
    time is measured inside it and logged at exit);
  - `observer`: the estimator node in mode observer (classical LuGre EKF, default executor), which
    matches each state to its force by stamp (zero-order hold) before the EKF update.
Per node: 1 kHz for `duration_s` (10 s; quick 2 s): drops (inputs without an output, plus the
node's own drop counters), added latency p50/p99; saturation bursts (throughput). Also the observer
update itself: inside the node (its diagnostics `observer_update_p50_us` / `_p99_us`: ObserverMode
.estimate per sample) and in this process (ObserverMode.estimate over the same 1 kHz stream).
Ratios against the echo node of the same run: throughput, p99 added latency, and the observer
update against the echo callback. Goals (issue #10): 0 drops at 1 kHz for 10 s, observer update
<= 50 us per sample.
"""
import os
import re
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from contact_estimator.bench.estimator_latency import IN_TOPIC, OUT_TOPIC, Driver, _measure, _stop
from contact_estimator.ros.launch import start_process

GOALS = {'drops_at_1khz': 0, 'observer_update_us': 50.0}
FORCE_TOPIC = '/bench/applied_force'
DIAG_TOPIC = '/bench/diagnostics'


def bench_stream(t_end: float = 10.0, dt: float = 1e-3):
    """(t, measured (T, 3), F_ext, noise std) of material_3 under a 0.5-2.6 Hz multi-sine."""
    from contact_estimator.data.synthetic import noise_scale
    from contact_estimator.physics.forcing import Forcing
    from contact_estimator.physics.lugre import Unmodelled
    from contact_estimator.physics.materials import load_materials, lookup
    from contact_estimator.physics.pushes import simulate_rows
    m = lookup(load_materials(), 'material_3')
    push = Forcing(90.0, ((60.0, 0.45, 0.3), (35.0, 1.9, 1.0), (15.0, 2.6, 2.0)))
    t = dt * np.arange(int(round(t_end / dt)) + 1)
    truth = simulate_rows([(m, push, Unmodelled())], t, substeps=2)[0]
    std = noise_scale(truth, 0.01, 'relative')
    meas = truth + np.random.default_rng(0).standard_normal(truth.shape) * std
    return t, meas, np.asarray(push(t), float), std


class ForceDriver(Driver):
    """Driver that publishes the applied force before each state sample, and keeps the node's
    last diagnostics."""

    def __init__(self, context, measured, force):
        super().__init__(context)
        from diagnostic_msgs.msg import DiagnosticArray
        from geometry_msgs.msg import WrenchStamped
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        self.Wrench = WrenchStamped
        qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
        self.force_pub = self.node.create_publisher(WrenchStamped, FORCE_TOPIC, qos)
        self.measured, self.force = measured.tolist(), force.tolist()
        self.diag = {}
        self.node.create_subscription(DiagnosticArray, DIAG_TOPIC, self.on_diag, 10)

    def on_diag(self, arr):
        if arr.status:
            self.diag = {kv.key: kv.value for kv in arr.status[0].values}

    def sample(self, stamp_ns: int, i: int):
        k = i % len(self.force)
        f = self.Wrench()
        f.header.stamp.sec, f.header.stamp.nanosec = divmod(stamp_ns, 1_000_000_000)
        f.header.frame_id = 'contact'
        f.wrench.force.z = self.force[k]
        self.force_pub.publish(f)
        msg = super().sample(stamp_ns, i)
        msg.position = self.measured[k]
        return msg


def _in_process_update_us(t, meas, force, std, n: int):
    from contact_estimator.physics.materials import load_materials, lookup
    from contact_estimator.ros.observer_core import ClassicalPrior, ObserverMode, ObserverSettings
    mode = ObserverMode(ClassicalPrior(), ObserverSettings(noise={'delta': std[0], 'v': std[1], 'z': 0.0}))
    mat = lookup(load_materials(), 'material_3')
    rows, tl, fl = meas.tolist(), t.tolist(), force.tolist()
    times = np.empty(min(n, len(tl)))
    for i in range(len(times)):
        t0 = time.perf_counter()
        mode.estimate(mat, tl[i], rows[i], fl[i])
        times[i] = time.perf_counter() - t0
    return {'median_us': round(float(np.median(times[1:])) * 1e6, 2),
            'p99_us': round(float(np.percentile(times[1:], 99)) * 1e6, 2), 'samples': len(times) - 1}


def _echo_callback_us(log: Path) -> dict:
    m = re.search(r'echo callback us p50 ([\d.]+) p99 ([\d.]+)', log.read_text(errors='replace'))
    return {'p50': float(m.group(1)), 'p99': float(m.group(2))} if m else {}


def _observer_cmd(std) -> list:
    return [sys.executable, '-m', 'contact_estimator.ros.estimator_node', '--ros-args',
            '-p', 'mode:=observer', '-p', 'material:=material_3', '-p', f'input_topic:={IN_TOPIC}',
            '-p', f'force_topic:={FORCE_TOPIC}', '-p', f'wrench_topic:={OUT_TOPIC}',
            '-p', f'noise_delta:={float(std[0])}', '-p', f'noise_v:={float(std[1])}',
            '-p', 'expected_rate:=1000.0', '-p', 'admissibility_topic:=/bench/admissibility',
            '-p', 'state_topic:=/bench/state', '-p', 'wrench_sigma_topic:=/bench/wrench_sigma',
            '-p', 'observer_topic:=/bench/observer', '-p', f'diagnostics_topic:={DIAG_TOPIC}',
            '-p', 'diagnostics_period:=0.5']


def _node_drops(diag: dict) -> dict:
    return {k: int(v) for k, v in diag.items() if k.startswith('dropped') and v.isdigit()}


def _summary(results: dict) -> None:
    obs, echo = results['observer'], results['echo']

    def ratio(a, b):
        return round(a / b, 3) if a and b else None
    upd = results['observer_update_in_node_us'].get('p50')
    results['ratios_vs_echo'] = {
        'throughput': ratio(obs['saturation'].get('throughput_per_s'), echo['saturation'].get('throughput_per_s')),
        'p99_added_latency': ratio(obs['fixed_rate']['added_latency_us']['p99'],
                                   echo['fixed_rate']['added_latency_us']['p99']),
        'observer_update_vs_echo_callback': ratio(upd, results['echo_callback_us'].get('p50'))}
    drops = obs['fixed_rate']['drops'] + sum(v for k, v in obs['node_drops'].items() if k != 'dropped')
    results['goal_met'] = {'drops_at_1khz': drops == 0,
                           'observer_update_le_50us': upd is not None and upd <= GOALS['observer_update_us']}
    results['goals'] = GOALS


def run(quick: bool = False) -> dict:
    import rclpy
    from rclpy.context import Context

    from contact_estimator.ros.ros_env import assert_isolated, isolated_env, reserved_domain
    rate_hz, duration_s, burst = 1000.0, (2.0 if quick else 10.0), 900
    own = None
    if os.environ.get('ROS_AUTOMATIC_DISCOVERY_RANGE') != 'LOCALHOST' or 'ROS_DOMAIN_ID' not in os.environ:
        own = reserved_domain(apply_to_os_environ=True)
        own.__enter__()
    try:
        assert_isolated()
        env = isolated_env(int(os.environ['ROS_DOMAIN_ID']))
        root = str(Path(__file__).resolve().parents[2])
        env['PYTHONPATH'] = os.pathsep.join(filter(None, [root, env.get('PYTHONPATH')]))
        tmp = Path(tempfile.mkdtemp(prefix='bench_observer_'))
        t, meas, force, std = bench_stream()
        results = {'rate_hz': rate_hz, 'duration_s': duration_s, 'burst': burst, 'quick': quick,
                   'cpu_count': os.cpu_count(), 'stream': 'material_3, multi-sine 90 N +- 110 N to 2.6 Hz, '
                   '1 kHz, noise 0.01 relative; observer: classical LuGre EKF (delta, v measured)',
                   'observer_update_in_process_us': _in_process_update_us(t, meas, force, std,
                                                                          2000 if quick else 10000)}
        ctx = Context()
        rclpy.init(context=ctx)
        driver = ForceDriver(ctx, meas, force)
        nodes = {'echo': [sys.executable, '-m', 'contact_estimator.bench.estimator_latency', '--echo'],
                 'observer': _observer_cmd(std)}
        try:
            for name, cmd in nodes.items():
                proc = start_process(cmd, env, tmp / f'{name}.log')
                driver.diag = {}
                try:
                    res = _measure(driver, rate_hz, duration_s, burst)
                    if name == 'observer':
                        driver.spin_until(lambda: False, 1.2)      # a diagnostics message after the last phase
                        res['node_drops'] = _node_drops(driver.diag)
                        results['observer_update_in_node_us'] = {
                            'p50': float(driver.diag.get('observer_update_p50_us', 'nan')),
                            'p99': float(driver.diag.get('observer_update_p99_us', 'nan'))}
                finally:
                    res['exit_code'] = _stop(proc)
                results[name] = res
        finally:
            driver.close()
            ctx.try_shutdown()
        results['echo_callback_us'] = _echo_callback_us(tmp / 'echo.log')
        _summary(results)
        results['logs'] = str(tmp)
        return results
    finally:
        if own is not None:
            own.__exit__(None, None, None)


if __name__ == '__main__':
    import json
    print(json.dumps(run(quick='--quick' in sys.argv), indent=2))
