"""Benchmark: where a cell's training time goes against its compute floor, stage by stage.

The study's wall time is about 5x its compute floor (bench study_time: the state-net row evaluations
times the bare forward + backward of one row, bench.training._bare_row_us). This area splits one
cell's training into its stages and sets each against the floor of the rows it evaluated:
    stage 1 (data only, Adam mini-batches), stage 2 (physics, Adam mini-batches), stage 3 (L-BFGS,
    full batch),
times L-BFGS's direction at the net's size and history (`lbfgs_direction`: torch's two-loop and
the compact form of training.lbfgs both read the whole curvature history twice every
iteration, memory traffic the floor does not count),
and times one full-batch objective step (forward + backward of every loss term) of dense data
against the floor of its rows, so that the cost of the net itself is told apart from the fixed
cost of a step (autograd, AdamW, the embedding and scaling nets, losses: a few ms whatever the
batch). One thread, the process alone; the bare row time is the median of five measurements
spread over the run (it moves by tens of per cent on a shared host).

Each stage's seconds are split (training.stages records them): the objective (loss terms +
backward) against the floor of its rows, the optimiser step, validation / early stopping, the rest.

Full mode: the sigma 0.01, interp PINN [paper] cells of seed 0 on sparse and on dense data with
the study's training preset (`converged`; `paper`: 1000 L-BFGS iterations, the committed run of
2026-12-24), once per schedule.stage3.direction (`two_loop`, torch.optim.LBFGS, then `compact`),
and the dense objective step. Quick mode: the sparse cell with the quick preset (a smoke run).
"""
import statistics
import time

import torch

from contact_estimator.bench.training import _bare_row_us
from contact_estimator.config import deep_update, load_yaml
from contact_estimator.data.protocol import build_dataset
from contact_estimator.data.synthetic import synthetic_contact_data
from contact_estimator.models.networks import ContactNet
from contact_estimator.physics.materials import load_materials
from contact_estimator.training.config import training_config
from contact_estimator.training.lbfgs import CompactMemory
from contact_estimator.training.objective import Objective, Problem
from contact_estimator.training.stages import HISTORY_SIZE
from contact_estimator.training.trainer import train_model

STAGES = ('stage1', 'stage2', 'stage3')


def _datasets(densities) -> dict:
    """The sigma 0.01, interp datasets of seed 0 per density, from one ground truth."""
    dcfg = load_yaml('dataset')
    truth = synthetic_contact_data(load_materials(), dcfg)
    return {d: build_dataset(truth, d, 0.01, 'interp', seed=0, dataset_cfg=dcfg) for d in densities}


def full_batch_step(ds, cfg: dict, reps: int) -> dict:
    """Seconds of one full-batch PINN objective step (forward + backward) and its rows."""
    prob = Problem(ds, 'pinn', cfg, 'paper')
    torch.manual_seed(0)
    net = ContactNet(cfg['architecture'])
    net.k_ref.copy_(prob.k_ref)
    obj = Objective(net, prob, 'pinn', cfg)
    params = list(net.parameters())

    def step():
        for p in params:
            p.grad = None
        obj.terms(physics=True, penalty=False)['total'].backward()
    for _ in range(3):
        step()
    n0, t0 = obj.n_evals, time.process_time()
    for _ in range(reps):
        step()
    return {'rows': (obj.n_evals - n0) // reps, 'seconds': (time.process_time() - t0) / reps}


def lbfgs_direction(n_params: int, history: int, reps: int) -> dict:
    """ms per iteration of L-BFGS's direction at the net's parameter count and the configured
    history: torch.optim.LBFGS's two-loop recursion (a dot and an axpy per stored pair, both
    loops), the compact form (training.lbfgs.CompactMemory: a new pair stored in the full ring,
    then two matrix-vector products over the history), and one matrix-vector product over the
    2 x history vectors (the least memory traffic: reads them once). A full history is
    2 x history x n_params float32: it does not fit a core's cache, so all three are bound by
    memory bandwidth, which the floor of net rows does not count."""
    gen = torch.Generator().manual_seed(0)
    dirs = [torch.randn(n_params, generator=gen) for _ in range(history)]
    # each step s signed so that s.y > 0: a pair L-BFGS stores (random pairs fail it half the
    # time, and a rejected pair would time the compact form without its ring update)
    stps = [torch.randn(n_params, generator=gen) for _ in range(history)]
    stps = [s if float(d.dot(s)) > 0 else -s for d, s in zip(dirs, stps)]
    ro = [1.0 / d.dot(s) for d, s in zip(dirs, stps)]
    g = torch.randn(n_params, generator=gen)
    stacked = torch.stack(dirs + stps)
    mem = CompactMemory(n_params, history, g)
    g_prev, d = g - dirs[0], stps[0]          # y = dirs[0], s = stps[0]: a pair that is stored
    for y, s in zip(dirs, stps):
        mem.next_direction(g_prev + y, g_prev, s, 1.0)
    if len(mem) != history:
        raise RuntimeError(f'lbfgs_direction: {len(mem)} of {history} pairs stored')

    def two_loop():
        al = [None] * history
        q = g.neg()
        for i in range(history - 1, -1, -1):
            al[i] = stps[i].dot(q) * ro[i]
            q.add_(dirs[i], alpha=-al[i])
        r = q
        for i in range(history):
            be_i = dirs[i].dot(r) * ro[i]
            r.add_(stps[i], alpha=al[i] - be_i)

    def compact():
        mem.next_direction(g, g_prev, d, 1.0)

    def gemv():
        stacked @ g

    out = {'params': n_params, 'history_size': history,
           'history_mb': round(2 * history * n_params * 4 / 1e6, 1)}
    times = {name: [] for name in ('two_loop', 'compact', 'one_gemv')}
    for _ in range(5):                  # interleaved rounds: the host's bandwidth drifts
        for name, fn in (('two_loop', two_loop), ('compact', compact), ('one_gemv', gemv)):
            fn()
            t0 = time.perf_counter()
            for _ in range(reps):
                fn()
            times[name].append((time.perf_counter() - t0) / reps * 1e3)
    for name, ts in times.items():
        out[f'{name}_ms'] = _sig(statistics.median(ts))
    # each loop reads every stored vector once: twice the history per direction (MB / ms = GB/s)
    out['two_loop_gb_per_s'] = _sig(2 * out['history_mb'] / out['two_loop_ms'], 3)
    out['compact_vs_two_loop'] = round(out['compact_ms'] / out['two_loop_ms'], 3)
    return out


def _sig(x: float, digits: int = 4) -> float:
    """x to `digits` significant figures: a quick run's stages last milliseconds, where rounding
    to fixed decimals left the JSON's ratio off its own seconds / floor by several per cent."""
    return float(f'{x:.{digits}g}')


def _stages(hist: dict, row_us: float) -> dict:
    out = {}
    for name in STAGES:
        st = hist.get(name) or {}
        ev = int(st.get('net_evaluations') or 0)
        sec = float(st.get('seconds') or 0.0)
        floor = ev * row_us * 1e-6
        # the split of the stage's seconds (training.stages): the objective (loss terms +
        # backward) against the floor of its rows, and each part as a share of the stage
        parts = {'objective': float(st.get('objective_s') or 0.0)}
        if st.get('optimizer_s') is not None:     # the Adam stages: optimiser and validation
            parts['optimizer'] = float(st['optimizer_s'])
            parts['validation'] = float(st.get('validation_s') or 0.0)
        if st.get('direction_s') is not None:     # L-BFGS with the compact direction times it
            parts['direction'] = float(st['direction_s'])
        # the rest; in L-BFGS its direction, line search and the loss around each round
        parts['rest'] = max(sec - sum(parts.values()), 0.0)
        row = {'seconds_wall': _sig(sec), 'net_evaluations': ev, 'floor_s': _sig(floor),
               'ratio_vs_floor': round(sec / floor, 2) if floor else None,
               'objective_vs_floor': round(parts['objective'] / floor, 2) if floor else None,
               **{f'{k}_s': _sig(v) for k, v in parts.items()}}
        if st.get('n_iter'):
            row['n_iter'], row['func_evals'] = int(st['n_iter']), int(st.get('func_evals') or 0)
            row['rest_ms_per_iteration'] = _sig(parts['rest'] / int(st['n_iter']) * 1e3)
            # L-BFGS's own work, whatever of it is timed apart: the stage less its objective
            row['own_ms_per_iteration'] = _sig((sec - parts['objective']) / int(st['n_iter']) * 1e3)
            if 'direction' in parts:
                row['direction_ms_per_iteration'] = _sig(parts['direction'] / int(st['n_iter'])
                                                         * 1e3)
        row['share'] = {k: round(v / sec, 3) if sec else None for k, v in parts.items()}
        out[name] = row
    return out


def _with_history(cell: dict, read_ms: float) -> None:
    """Adds L-BFGS's least memory traffic to the cell's floor: each iteration reads the
    curvature history twice (its products with the gradient, then their combination: in either
    direction form), each read at the speed of one matrix-vector product over it (`read_ms`).
    The issue's floor (net rows) stays the goal's; this one tells what of the rest is the
    optimiser's own minimum."""
    st = cell['stages']['stage3']
    hist_s = int(st.get('n_iter') or 0) * 2 * read_ms * 1e-3
    st['history_reads_floor_s'] = _sig(hist_s)
    st['ratio_vs_floor_with_history'] = (round(st['seconds_wall'] / (st['floor_s'] + hist_s), 2)
                                         if st['floor_s'] else None)
    cell['cell_floor_with_history_s'] = round(cell['cell_floor_s'] + hist_s, 2)
    cell['ratio_cell_cpu_vs_floor_with_history'] = (
        round(cell['cell_cpu_s'] / cell['cell_floor_with_history_s'], 2)
        if cell['cell_floor_with_history_s'] else None)


def run(quick: bool = False, preset: str = 'converged', directions=('two_loop', 'compact')) -> dict:
    """`directions`: schedule.stage3.direction of the cells (each cell trained once per value,
    in this run: `cells` holds the first, `cells_by_direction` all of them)."""
    old = torch.get_num_threads()
    torch.set_num_threads(1)
    densities = ('sparse',) if quick else ('sparse', 'dense')
    trained = {}
    try:
        cfg = training_config('quick' if quick else preset, overrides={'runtime': {'threads': 1}})
        rows_us = [_bare_row_us(cfg)]
        data = _datasets(('sparse', 'dense'))
        for direction in directions:
            cfg_d = deep_update(cfg, {'schedule': {'stage3': {'direction': direction}}})
            for density in densities:
                t0, c0 = time.perf_counter(), time.process_time()
                model = train_model(data[density], 'pinn', cfg_d, seed=0, collocation='paper',
                                    progress=False)
                trained[direction, density] = (model.history, time.perf_counter() - t0,
                                               time.process_time() - c0)
                rows_us.append(_bare_row_us(cfg))
        step = full_batch_step(data['dense'], cfg, 3 if quick else 20)
        n_params = sum(p.numel() for p in ContactNet(cfg['architecture']).parameters())
        history = int(cfg['schedule']['stage3'].get('history_size', HISTORY_SIZE))
        direction_ms = lbfgs_direction(n_params, history, 5 if quick else 50)
        rows_us += [_bare_row_us(cfg) for _ in range(4 - len(trained))]
    finally:
        torch.set_num_threads(old)
    row_us = statistics.median(rows_us)
    by_direction = {}
    for (direction, density), (hist, wall, cpu) in trained.items():
        n_ev = int(hist.get('net_evaluations') or 0)
        floor_all = n_ev * row_us * 1e-6
        by_direction.setdefault(direction, {})[density] = {
            'cell': f'{density}, sigma 0.01, interp, pinn [paper], seed 0',
            'n_train': len(data[density].train), 'cell_wall_s': round(wall, 2),
            'cell_cpu_s': round(cpu, 2), 'net_evaluations': n_ev,
            'cell_floor_s': round(floor_all, 2),
            'ratio_cell_cpu_vs_floor': round(cpu / floor_all, 2) if floor_all else None,
            'stages': _stages(hist, row_us)}
        _with_history(by_direction[direction][density], direction_ms['one_gemv_ms'])
    s1, s2 = cfg['schedule']['stage1'], cfg['schedule']['stage2']
    step_floor = step['rows'] * row_us * 1e-6
    return {
        'preset': cfg.get('preset'), 'threads': 1,
        'batching': {'stage1': {k: s1.get(k) for k in ('batch_size', 'min_batches')},
                     'stage2': {k: s2.get(k) for k in ('batch_size', 'min_batches')}},
        'bare_row_us': {'measurements': [round(x, 3) for x in rows_us], 'median': round(row_us, 3)},
        'cells': by_direction[directions[0]], 'stage3_direction': directions[0],
        'cells_by_direction': by_direction,
        'dense_full_batch_step': {'rows': step['rows'], 'ms': _sig(step['seconds'] * 1e3),
                                  'floor_ms': _sig(step_floor * 1e3),
                                  'ratio_vs_floor': round(step['seconds'] / step_floor, 2)},
        'lbfgs_direction': direction_ms,
        'note': 'stage seconds are wall time of the process alone (1 thread: wall ~ CPU); the '
                'floor is the net rows of the stage times the bare row time; objective_s: loss '
                'terms + backward (the L-BFGS closure), optimizer_s: clip + AdamW step, '
                'validation_s: validation loss + early stopping each epoch, rest_s: the rest '
                '(L-BFGS: its direction, line search and the loss before/after each round; '
                'direction_s: the compact direction, timed inside the run, out of the rest); '
                'cells_by_direction: the cells once per schedule.stage3.direction, in this run; '
                '*_with_history: the floor plus two reads of the curvature history per L-BFGS '
                'iteration at the speed of one matrix-vector product over it',
    }


if __name__ == '__main__':  # pragma: no cover
    import json
    import sys
    preset = sys.argv[sys.argv.index('--preset') + 1] if '--preset' in sys.argv else 'converged'
    directions = (tuple(sys.argv[sys.argv.index('--directions') + 1].split(','))
                  if '--directions' in sys.argv else ('two_loop', 'compact'))
    print(json.dumps(run(quick='--quick' in sys.argv, preset=preset, directions=directions),
                     indent=2))
