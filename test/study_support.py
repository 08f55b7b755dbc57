"""Helpers of the study tests: results builders, a multi-node Ray cluster on loopback, and the
sockets and processes a test started (read from /proc: no tool outside Python needed)."""
import contextlib
import os
import shutil
import socket
import tempfile
import time
from pathlib import Path

from contact_estimator.config import load_yaml
from contact_estimator.physics.materials import load_materials

QUICK_ARGS = ['--quick', '--workers', '2', '--no-progress']


# ----------------------------------------------------------------------------- results
def records(results, cell):
    return [r for r in results['records'] if r['cell'] == cell]


def values_by_cell(results):
    """{cell: {(metric, material): value}} of the records (what two runs must agree on)."""
    out = {}
    for r in results['records']:
        out.setdefault(r['cell'], {})[(r['metric'], r['material'])] = r['value']
    return out


def comparable(results, cells=None):
    """The numbers of a results.json, without what legitimately differs between runs (wall
    times, where a cell ran, when)."""
    vals = values_by_cell(results)
    for cell in vals:
        vals[cell].pop(('train_wall_s', None), None)
    return {c: v for c, v in vals.items() if cells is None or c in cells}


def state_dicts_equal(path_a: Path, path_b: Path) -> bool:
    import torch
    a = torch.load(path_a, map_location='cpu', weights_only=True)['state_dict']
    b = torch.load(path_b, map_location='cpu', weights_only=True)['state_dict']
    return a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)


def synthetic_results(mae, viol, zs_gap, ude_err, seeds=(0, 1, 2)):
    """results.json-shaped dict from per-(density, scope, method) values (noise 0.01, paper coll):
    δ-MAE `value`, F_n-MAE 100 × value, zero-shot δ-MAE value × (1 + zs_gap), per seed jittered
    by ±1 %."""
    cfg = load_yaml('study')
    cfg['materials'] = [m.to_dict() for m in load_materials()]
    recs = []

    def rec(density, scope, method, coll, metric, value, seed, material=None):
        recs.append({'cell': f'{density}_{scope}_{method}_{coll}_s{seed}', 'config_hash': 'h',
                     'kind': 'ablation', 'density': density, 'noise': 0.01, 'scope': scope,
                     'method': method, 'collocation': coll, 'seed': seed, 'material': material,
                     'metric': metric, 'value': value})
    for key, value in mae.items():
        density, scope, method = key[:3]
        coll = key[3] if len(key) > 3 else ('none' if method == 'data' else 'paper')
        for i, seed in enumerate(seeds):
            jitter = 1 + 0.01 * (i - 1)
            rec(density, scope, method, coll, 'mae_delta', value * jitter, seed)
            rec(density, scope, method, coll, 'mae_f_n', 100 * value * jitter, seed)
            rec(density, scope, method, coll, 'zs_mae_delta', value * jitter * (1 + zs_gap), seed)
            rec(density, scope, method, coll, 'violation_rate', viol.get(method, 0.01) * jitter, seed)
            rec(density, scope, method, coll, 'violation_rate_truth', 0.002, seed)
            rec(density, scope, method, coll, 'zs_gap_nmae_delta', zs_gap, seed)
    for seed in seeds:
        rec('dense', 'interp', 'ude', 'paper', 'mae_delta', 0.01, seed)
        for m in cfg['materials']:
            rec('dense', 'interp', 'ude', 'paper', 'ude_rel_err', ude_err[m['split']], seed,
                m['name'])
    return {'config_hash': 'h', 'config': cfg, 'records': recs, 'cells': {}}


def grid(values):
    return {(d, s, m): values[(d, s)][m] for d in ('dense', 'sparse') for s in ('interp', 'extrap')
            for m in ('data', 'pinn', 'pinn_penalty')}


# ----------------------------------------------------------------------------- processes
def descendants(pid: int):
    """Every live descendant pid of `pid` (from /proc)."""
    children = {}
    for d in os.listdir('/proc'):
        if d.isdigit():
            try:
                with open(f'/proc/{d}/stat') as f:
                    ppid = int(f.read().rsplit(')', 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                continue
            children.setdefault(ppid, []).append(int(d))
    out, stack = [], [pid]
    while stack:
        for c in children.get(stack.pop(), []):
            out.append(c)
            stack.append(c)
    return out


def cmdline(pid: int) -> str:
    try:
        with open(f'/proc/{pid}/cmdline', 'rb') as f:
            return f.read().replace(b'\0', b' ').decode(errors='replace').strip()
    except OSError:
        return ''


def alive(pids):
    return [p for p in pids if os.path.exists(f'/proc/{p}') and cmdline(p)]


def wait_for(condition, timeout: float, poll: float = 0.1, what: str = 'condition'):
    """Poll `condition()` until it is truthy (returns its value) or fail after `timeout` s."""
    deadline = time.monotonic() + timeout
    while True:
        value = condition()
        if value:
            return value
        if time.monotonic() > deadline:
            raise TimeoutError(f'{what} not reached within {timeout} s')
        time.sleep(poll)


# ----------------------------------------------------------------------------- Ray cluster
# Faster node-death detection than Ray's default (about 15 s) for the node-failure test.
FAST_HEALTH_CHECK = {'health_check_period_ms': 500, 'health_check_timeout_ms': 500,
                     'health_check_failure_threshold': 3}


@contextlib.contextmanager
def loopback_cluster(n_workers=2, worker_cpus=1, system_config=None):
    """A real multi-node Ray cluster on this machine (ray.cluster_utils.Cluster): a head with no
    CPU (the driver's node) and `n_workers` raylets of `worker_cpus` CPUs, every node on
    127.0.0.1, with a temp dir of its own (RAY_TMPDIR: the cluster's address file goes there, not
    to the shared /tmp/ray). Always shut down, also on failure. Yields (cluster, worker nodes)."""
    from contact_estimator.study.ray_session import import_ray
    ray = import_ray(loopback=True)
    from ray.cluster_utils import Cluster
    temp = tempfile.mkdtemp(prefix='ce-rayc-', dir='/tmp')
    (Path(temp) / 'ray').mkdir()
    old_tmp = os.environ.get('RAY_TMPDIR')
    os.environ['RAY_TMPDIR'] = temp
    cluster = None
    try:
        head = dict(num_cpus=0, node_ip_address='127.0.0.1', temp_dir=temp, include_dashboard=False)
        if system_config:
            head['_system_config'] = system_config
        cluster = Cluster(initialize_head=True, head_node_args=head)
        workers = [cluster.add_node(num_cpus=worker_cpus, node_ip_address='127.0.0.1')
                   for _ in range(n_workers)]
        cluster.wait_for_nodes(timeout=60)
        yield cluster, workers
    finally:
        try:
            if ray.is_initialized():
                ray.shutdown()
            if cluster is not None:
                cluster.shutdown()
        finally:
            if old_tmp is None:
                os.environ.pop('RAY_TMPDIR', None)
            else:
                os.environ['RAY_TMPDIR'] = old_tmp
            shutil.rmtree(temp, ignore_errors=True)


def raylet_pid(node) -> int:
    return node.all_processes['raylet'][0].process.pid


def running_cell_pids(node):
    """Worker processes of `node` executing a cell right now (Ray titles them ray::ray_cell)."""
    return [p for p in descendants(raylet_pid(node)) if cmdline(p).startswith('ray::ray_cell')]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]
