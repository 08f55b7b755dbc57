"""Benchmark of model training and inference.

quick=False: every method ('data', 'pinn', 'pinn_penalty', 'pinn_hard', 'ude') trained with the
             default schedule (config/training.yaml, base) on the full synthetic study data
             (10 materials, dense, noise 0.01, interp, seed 0, paper collocation), one after
             another in this process.
quick=True : the `quick` preset on a 4-material, 2-second data set (a smoke run, not for reporting).
Reported per model: wall time of the whole schedule and of each stage, epochs / L-BFGS iterations
run and why L-BFGS stopped, converged residual weights, UDE c_n recovery, the share of test
samples outside the friction cone (|F_t| > mu |F_n|, no epsilon); the baseline in the same run is
the data-only model (ratio = model time / data-only time). Goal (issue 4): <= 30 s per model
(wall). cpu_s (process CPU time) is reported next to wall_s: on a shared machine wall >> cpu
shows the process was starved of cores, not slow.
Inference: single-sample ContactModel.predict latency (numpy and torch backends; goal <= 50 us)
and a 501-sample batch, against a bare torch forward of the same net in the same run.
"""
import time

import numpy as np
import torch

from contact_estimator.config import deep_update, load_yaml
from contact_estimator.data.protocol import build_dataset
from contact_estimator.data.synthetic import synthetic_contact_data
from contact_estimator.physics.materials import load_materials
from contact_estimator.study.metrics import state_nmae, truth_scales
from contact_estimator.training.config import METHODS, training_config
from contact_estimator.training.trainer import train_model

GOAL_TRAIN_S = 30.0
GOAL_PREDICT_US = 50.0


def _data(quick: bool):
    mats = load_materials()
    dcfg = load_yaml('dataset')
    if quick:
        mats = [m for m in mats if m.name in ('material_1', 'material_4', 'material_7', 'material_3')]
        dcfg = deep_update(dcfg, {'time': {'t_end': 2.0}})
    data = synthetic_contact_data(mats, dcfg)
    ds = build_dataset(data, 'dense', 0.01, 'interp', seed=0, dataset_cfg=dcfg)
    return ds, truth_scales(ds)


def _nmae(model, ds, samples, scales):
    err = state_nmae(model, ds.materials, samples, scales)
    return None if err is None else [round(float(x), 4) for x in err]


def _outside_cone(model, ds) -> float:
    """Share of test samples with |F_t| > mu |F_n| (strict, no epsilon)."""
    n = bad = 0
    for i, mat in enumerate(ds.materials):
        sel = ds.test.material_index == i
        if np.any(sel):
            p = model.predict(mat, ds.test.t[sel])
            bad += int(np.sum(np.abs(p.f_t) > mat.mu * np.abs(p.f_n)))
            n += int(np.sum(sel))
    return round(bad / max(n, 1), 5)


def _latency_us(fn, n):
    """Wall-clock median / p90 per call, and the mean process CPU time per call (robust to a
    machine shared with other processes)."""
    fn()
    times = np.empty(n)
    c0 = time.process_time()
    for i in range(n):
        t0 = time.perf_counter()
        fn()
        times[i] = time.perf_counter() - t0
    cpu = (time.process_time() - c0) / n
    return {'median_us': round(float(np.median(times)) * 1e6, 2),
            'p90_us': round(float(np.percentile(times, 90)) * 1e6, 2),
            'cpu_mean_us': round(cpu * 1e6, 2)}


def _bare_row_us(cfg: dict, rows: int = 512, reps: int = 40) -> float:
    """Microseconds per row of one forward + backward of the state net alone (1 thread)."""
    from contact_estimator.models.networks import ContactNet
    old = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        full = ContactNet(cfg['architecture'])
        net = full.state
        e, phi = torch.randn(rows, full.embedding.dim), torch.randn(rows, full.time.dim)
        for _ in range(3):
            net(e, phi).pow(2).sum().backward()
        t0 = time.perf_counter()
        for _ in range(reps):
            net.zero_grad(set_to_none=True)
            net(e, phi).pow(2).sum().backward()
        return (time.perf_counter() - t0) / reps / rows * 1e6
    finally:
        torch.set_num_threads(old)


def run(quick: bool = False) -> dict:
    ds, scales = _data(quick)
    cfg = training_config('quick' if quick else 'paper')
    out = {'preset': cfg.get('preset'), 'threads': cfg.get('runtime', {}).get('threads'),
           'n_train': len(ds.train), 'n_materials': len(ds.materials), 'collocation': 'paper',
           'models': {}}
    models = {}
    for method in METHODS:
        t0, c0 = time.perf_counter(), time.process_time()
        model = train_model(ds, method, cfg, seed=0, collocation='paper', progress=False)
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        h = model.history
        rec = {'wall_s': round(wall, 3), 'cpu_s': round(cpu, 3),
               'stage_s': h['stage_seconds'],
               'stage1_epochs': h['stage1'].get('epochs_run'),
               'stage1_early_stop': h['stage1'].get('stopped_early'),
               'stage2_epochs': h['stage2'].get('epochs_run'),
               'lbfgs_iters': h['stage3'].get('n_iter'), 'lbfgs_evals': h['stage3'].get('func_evals'),
               'lbfgs_stop': h['stage3'].get('stop_reason'),
               'net_evaluations': h['net_evaluations'],
               'val_loss': h.get('val_loss'), 'test_nmae': _nmae(model, ds, ds.test, scales),
               'zero_shot_nmae': _nmae(model, ds, ds.zero_shot, scales),
               'test_outside_cone': _outside_cone(model, ds),
               'goal_met': wall <= GOAL_TRAIN_S}
        if 'residual_weights' in h:
            rec['residual_weights'] = {k: round(v, 4) for k, v in h['residual_weights'].items()}
        if method == 'ude':
            rec['ude_recovery'] = {m.name: {'c_n_true': m.c_n,
                                            'c_n_hat': round(model.recover_c_n(m)['c_n_hat'], 2)}
                                   for m in ds.materials}
        out['models'][method] = rec
        models[method] = model
    # data-only and PINN again with 2 torch threads (on a quiet 2-core machine; on a busy one
    # OpenMP barriers make 2 threads much slower)
    base = out['models']['data']['wall_s']
    for method in ('data', 'pinn'):
        t0, c0 = time.perf_counter(), time.process_time()
        train_model(ds, method, deep_update(cfg, {'runtime': {'threads': 2}}), seed=0, progress=False)
        rec = {'wall_s': round(time.perf_counter() - t0, 3), 'cpu_s': round(time.process_time() - c0, 3)}
        rec['ratio_vs_data'] = round(rec['wall_s'] / base, 3)
        rec['ratio_vs_1_thread'] = round(rec['wall_s'] / out['models'][method]['wall_s'], 3)
        rec['goal_met'] = rec['wall_s'] <= GOAL_TRAIN_S
        out[f'{method}_threads2'] = rec
    for rec in out['models'].values():
        rec['ratio_vs_data'] = round(rec['wall_s'] / base, 3) if base > 0 else None
    # compute floor: the schedule's state-net evaluations x the time of one bare forward + backward
    # of the same net per row (batch 512, 1 thread, this run): no optimiser, no loss, no overhead
    floor_us = _bare_row_us(cfg)
    out['bare_net_fwd_bwd_us_per_row'] = round(floor_us, 3)
    for rec in out['models'].values():
        rec['compute_floor_s'] = round(rec['net_evaluations'] * floor_us * 1e-6, 2)
        rec['ratio_wall_vs_floor'] = round(rec['wall_s'] / max(rec['compute_floor_s'], 1e-9), 3)
    # inference latency
    model = models['pinn']
    mat = ds.materials[0]
    n = 2000 if quick else 20000
    t_grid = np.linspace(0.0, 5.0, 501)
    net = model.net
    with torch.no_grad():
        e, scale = net.material_terms(torch.tensor(mat.descriptor(), dtype=torch.float32).reshape(1, 4))
    one = torch.tensor([1.234])

    def bare_torch():
        with torch.no_grad():
            return net.forward_rows(e, scale, one)

    out['inference'] = {
        'single_numpy': _latency_us(lambda: model.predict(mat, 1.234), n),
        'single_torch': _latency_us(lambda: model.predict(mat, 1.234, backend='torch'), n // 4),
        'baseline_bare_torch_forward': _latency_us(bare_torch, n // 4),
        'batch501_numpy': _latency_us(lambda: model.predict(mat, t_grid), n // 20),
        'batch501_torch': _latency_us(lambda: model.predict(mat, t_grid, backend='torch'), n // 20),
    }
    inf = out['inference']
    inf['ratio_numpy_vs_bare_torch'] = round(inf['single_numpy']['median_us']
                                             / inf['baseline_bare_torch_forward']['median_us'], 3)
    inf['goal_met'] = inf['single_numpy']['median_us'] <= GOAL_PREDICT_US
    out['goal_met'] = all(r['goal_met'] for r in out['models'].values()) and inf['goal_met']
    return out
