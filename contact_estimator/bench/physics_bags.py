"""Benchmark: ground-truth integration and bag throughput.

physics: time to integrate all materials of the table on the default grid (median of several
         runs; goal <= 1 s) and solver steps, vs torchode's Tsit5 (batched, float64, same
         tolerances, same output grid) as baseline ratio, with both solutions' max error against
         the closed-form delta of the linear subsystem.
bags:    a contact bag of ~100k messages (quick: ~20k): write rate (write_contact_bag: mcap_ros2
         encoding; write_raw of pre-encoded bytes), read rate raw (BagReader.messages) and decoded
         (BagReader.decoded with mcap_ros2; read_contact_bag's vectorised path), vs the mcap
         package's reader and rosbags' AnyReader (+ deserialize) as baselines. Goal: >= 100k msg/s
         raw read.
bags_log: a recorder-style 1 kHz log, 1 h (quick: 1 min), split files, each case in a fresh
         process: raw and decoded msg/s, peak RSS, the project's reader against the mcap library's
         readers measured in the same run, and recovery of the log cut mid-file (bench/_bag_log.py).
         Goals: read_contact_bag of 1 h <= 500 MB peak RSS; the library's CPU time >= the project's
         (else the project's in-chunk loop would be pointless).
"""
import os
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

GOAL_INTEGRATE_S = 1.0
GOAL_READ_MSG_S = 100_000


def _timed(fn, repeat=1):
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def _closed_form_delta(t, mat, cfg):
    """Closed-form delta(t) from rest (underdamped/overdamped), for the error column only."""
    m, k, c = cfg.mass, mat.k, mat.c_n
    d = np.full_like(t, cfg.forcing.offset / k)
    d0 = cfg.forcing.offset / k
    v0 = 0.0
    for a, f, p in cfg.forcing.terms:
        w = 2 * np.pi * f
        x = a / complex(k - m * w * w, c * w)
        d = d + np.imag(x * np.exp(1j * (w * t + p)))
        d0 += float(np.imag(x * np.exp(1j * p)))
        v0 += float(np.imag(1j * w * x * np.exp(1j * p)))
    alpha, w0sq = c / (2 * m), k / m
    d0, v0 = -d0, -v0
    if alpha * alpha < w0sq:
        wd = np.sqrt(w0sq - alpha * alpha)
        d = d + np.exp(-alpha * t) * (d0 * np.cos(wd * t) + (v0 + alpha * d0) / wd * np.sin(wd * t))
    else:
        s = np.sqrt(alpha * alpha - w0sq)
        r1, r2 = -alpha - s, -alpha + s
        c1 = (v0 - r2 * d0) / (r1 - r2)
        d = d + c1 * np.exp(r1 * t) + (d0 - c1) * np.exp(r2 * t)
    return d


def bench_physics(quick: bool) -> dict:
    import torch
    import torchode as to

    from contact_estimator.config import load_config
    from contact_estimator.physics.lugre import PhysicsConfig, simulate
    from contact_estimator.physics.materials import load_materials
    mats = load_materials()
    cfg = PhysicsConfig.from_config(load_config('dataset'))
    simulate(mats, cfg)                                   # warm-up (imports, caches)
    ours_s, traj = _timed(lambda: simulate(mats, cfg), repeat=3 if quick else 7)
    t = traj.t
    exact = np.stack([_closed_form_delta(t, m, cfg) for m in mats])
    scale = np.max(np.abs(exact), axis=1)
    ours_err = float(np.max(np.max(np.abs(traj.state[:, :, 0] - exact), axis=1) / scale))

    dt = torch.float64
    k = torch.tensor([m.k for m in mats], dtype=dt)
    c = torch.tensor([m.c_n for m in mats], dtype=dt)
    inv_vs = 1.0 / torch.tensor([m.v_s for m in mats], dtype=dt)
    amp = torch.tensor([a for a, _, _ in cfg.forcing.terms], dtype=dt)
    omega = torch.tensor([2 * np.pi * f for _, f, _ in cfg.forcing.terms], dtype=dt)
    phase = torch.tensor([p for _, _, p in cfg.forcing.terms], dtype=dt)

    def f(tt, y):
        force = cfg.forcing.offset + torch.sin(tt[:, None] * omega + phase) @ amp
        out = torch.empty_like(y)
        out[:, 0] = y[:, 1]
        out[:, 1] = (force - c * y[:, 1] - k * y[:, 0]) / cfg.mass
        out[:, 2] = y[:, 1] - torch.abs(y[:, 1]) * y[:, 2] * inv_vs
        return out

    term = to.ODETerm(f)
    solver = to.AutoDiffAdjoint(to.Tsit5(term=term),
                                to.IntegralController(atol=cfg.atol, rtol=cfg.rtol, term=term),
                                max_steps=cfg.max_steps)
    problem = to.InitialValueProblem(y0=torch.zeros((len(mats), 3), dtype=dt),
                                     t_eval=torch.tensor(t, dtype=dt).repeat(len(mats), 1))
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        with torch.inference_mode():
            base_s, sol = _timed(lambda: solver.solve(problem), repeat=1 if quick else 3)
    finally:
        torch.set_num_threads(threads)
    base_err = float(np.max(np.max(np.abs(sol.ys.numpy()[:, :, 0] - exact), axis=1) / scale))
    base_steps = sol.stats['n_steps'].numpy()
    return {
        'materials': len(mats), 'samples': len(t), 'rtol': cfg.rtol, 'atol': cfg.atol,
        'integrate_all_s_median': round(ours_s, 4),
        'goal_s': GOAL_INTEGRATE_S, 'goal_met': ours_s <= GOAL_INTEGRATE_S,
        'solver_steps': traj.solution.n_steps, 'solver_accepted': traj.solution.n_accepted,
        'solver_f_evals': traj.solution.n_f_evals,
        'max_rel_err_delta_vs_closed_form': ours_err,
        'baseline': 'torchode Tsit5 (batched, float64, same rtol/atol and output grid, 1 thread)',
        'baseline_s': round(base_s, 4),
        'baseline_steps_max': int(base_steps.max()), 'baseline_steps_sum': int(base_steps.sum()),
        'baseline_max_rel_err_delta': base_err,
        'speedup_vs_baseline': round(base_s / ours_s, 2),
    }


def _fake_contact_data(n_materials: int, n_samples: int):
    from contact_estimator.data.series import ContactData, MaterialSeries
    from contact_estimator.physics.materials import load_materials
    rng = np.random.default_rng(0)
    mats = load_materials()[:n_materials]
    t = 0.01 * np.arange(n_samples)
    series = [MaterialSeries(m, t.copy(), rng.standard_normal((n_samples, 3)),
                             rng.standard_normal(n_samples), rng.standard_normal((n_samples, 3)))
              for m in mats]
    return ContactData(series, {'kind': 'benchmark'})


def _timed2(fn, repeat=1):
    """(median wall s, median process CPU s, result): CPU time is robust to other load."""
    walls, cpus, out = [], [], None
    for _ in range(repeat):
        w0, c0 = time.perf_counter(), time.process_time()
        out = fn()
        cpus.append(time.process_time() - c0)
        walls.append(time.perf_counter() - w0)
    return statistics.median(walls), statistics.median(cpus), out


def _baselines(res: dict, bag: Path, topics, repeat: int, quick: bool) -> None:
    """The mcap package's reader and rosbags' AnyReader (+ deserialize) on the same bag."""
    from mcap.reader import make_reader
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore
    mcap_file = bag / 'enc_0.mcap'

    def mcap_raw():
        with open(mcap_file, 'rb') as fh:
            return sum(1 for _ in make_reader(fh).iter_messages())
    res['baseline_mcap_raw'] = _timed2(mcap_raw, repeat)
    store = get_typestore(Stores.ROS2_JAZZY)

    def rosbags_raw():
        with AnyReader([bag], default_typestore=store) as r:
            return sum(1 for _ in r.messages())
    res['baseline_rosbags_raw'] = _timed2(rosbags_raw, repeat=1 if quick else 3)

    def rosbags_decoded():
        with AnyReader([bag], default_typestore=store) as r:
            conns = [c for c in r.connections if c.topic in topics]
            return sum(1 for c, _, d in r.messages(connections=conns)
                       if r.deserialize(d, c.msgtype) is not None)
    res['baseline_rosbags_decoded'] = _timed2(rosbags_decoded, repeat=1 if quick else 3)


def _bag_summary(res: dict, n: int, size: int) -> dict:
    """Rates (msg/s by wall and CPU time) of every case, goals and ratios to the baselines."""
    counts = {'write_contact_bag': n, 'write_raw': n, 'read_raw': n, 'read_contact_bag': n,
              'baseline_mcap_raw': n, 'baseline_rosbags_raw': n}
    out = {'messages': n, 'bag_mb': round(size / 1e6, 2), 'compression': 'zstd',
           'load_average_1min': round(os.getloadavg()[0], 2), 'rates_msg_s': {}}
    for key, (wall, cpu, result) in res.items():
        k = counts.get(key, result if isinstance(result, int) else n)
        out['rates_msg_s'][key] = {'wall': round(k / wall) if wall > 0 else None,
                                   'cpu': round(k / cpu) if cpu > 0 else None}
    r = out['rates_msg_s']
    out['read_raw_goal_msg_s'] = GOAL_READ_MSG_S
    out['goal_met'] = r['read_raw']['wall'] >= GOAL_READ_MSG_S
    out['goal_met_cpu'] = r['read_raw']['cpu'] >= GOAL_READ_MSG_S
    out['read_contact_bag_s'] = round(res['read_contact_bag'][0], 4)
    for name, ours, base in (('raw_read_vs_mcap_reader', 'read_raw', 'baseline_mcap_raw'),
                             ('raw_read_vs_rosbags', 'read_raw', 'baseline_rosbags_raw'),
                             ('vectorised_decode_vs_rosbags_decode',
                              'decode_vectorised_joint_state', 'baseline_rosbags_decoded'),
                             ('mcap_ros2_decode_vs_rosbags_decode', 'read_decoded_mcap_ros2',
                              'baseline_rosbags_decoded')):
        out[name] = round(r[ours]['cpu'] / r[base]['cpu'], 2)
    return out


def bench_bags(quick: bool) -> dict:
    from contact_estimator.bags.cdr import decode_joint_states
    from contact_estimator.bags.reader import BagReader
    from contact_estimator.bags.writer import BagWriter
    from contact_estimator.data import contact_bag as ct
    from contact_estimator.data import topics as topic_defs
    from contact_estimator.physics.lugre import STATE_NAMES

    n_mat, n_samples = 10, (500 if quick else 2500)       # x 4 topics (+ 10 descriptors)
    data = _fake_contact_data(n_mat, n_samples)
    repeat = 2 if quick else 5
    res = {}
    with tempfile.TemporaryDirectory(prefix='bench_bags_') as tmp:
        tmp = Path(tmp)
        res['write_contact_bag'] = _timed2(
            lambda: ct.write_contact_bag(tmp / 'enc', data, overwrite=True), repeat=1 if quick else 3)
        reader = BagReader(tmp / 'enc')
        n = reader.message_count
        raws = list(reader.messages())

        def write_raw():
            with BagWriter(tmp / 'raw', overwrite=True) as w:
                for name, info in reader.topics.items():
                    w.add_topic(name, info.type, info.offered_qos_profiles)
                for r in raws:
                    w.write_raw(r.topic, r.data, r.log_time_ns, r.publish_time_ns)
        res['write_raw'] = _timed2(write_raw, repeat=1 if quick else 3)

        def writer_encode():      # BagWriter.write: every message through mcap_ros2's encoder
            k = min(n, 20_000)
            with BagWriter(tmp / 'gen', overwrite=True) as w:
                w.add_topic('/js', topic_defs.JOINT_STATE)
                for i in range(k):
                    w.write('/js', topic_defs.joint_state_msg(i, (0.1, 0.2, 0.3)), i)
            return k
        res['write_mcap_ros2_encode'] = _timed2(writer_encode)

        res['read_raw'] = _timed2(lambda: sum(1 for _ in BagReader(tmp / 'enc').messages()),
                                  repeat)
        topics = [t for t in reader.topics if t.endswith('measured_state')]
        js = [r.data for r in raws if r.topic in set(topics)]
        dec_n = min(len(js), 20_000)

        def decoded_generic():
            it = BagReader(tmp / 'enc').decoded(topics)
            return sum(1 for _ in zip(range(dec_n), it))
        res['read_decoded_mcap_ros2'] = _timed2(decoded_generic, repeat=1 if quick else 3)
        res['decode_vectorised_joint_state'] = _timed2(
            lambda: len(decode_joint_states(js, STATE_NAMES)[0]), repeat)
        res['read_contact_bag'] = _timed2(lambda: ct.read_contact_bag(tmp / 'enc'), repeat)
        assert len(res['read_contact_bag'][2].series) == n_mat

        _baselines(res, tmp / 'enc', topics, repeat, quick)
        size = (tmp / 'enc' / 'enc_0.mcap').stat().st_size
    return _bag_summary(res, n, size)

GOAL_LOG_RSS_MB = 500


def bench_bags_log(quick: bool) -> dict:
    from contact_estimator.bench._bag_log import bench_log
    with tempfile.TemporaryDirectory(prefix='bench_bag_log_') as tmp:
        out = bench_log(quick, Path(tmp))
    out['load_average_1min'] = round(os.getloadavg()[0], 2)
    rss = out['cases']['own_contact']['peak_rss_mb']
    out['goal_read_contact_bag_peak_rss_mb'] = GOAL_LOG_RSS_MB
    out['goal_met'] = rss <= GOAL_LOG_RSS_MB and all(
        r >= 1.0 for r in out['library_cpu_over_own'].values())
    return out


def run(quick: bool = False) -> dict:
    return {'physics': bench_physics(quick), 'bags': bench_bags(quick),
            'bags_log': bench_bags_log(quick)}


if __name__ == '__main__':  # pragma: no cover
    import json
    import sys
    print(json.dumps(run(quick='--quick' in sys.argv), indent=2))
