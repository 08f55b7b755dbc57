"""Benchmark: would training the cells of one study group as a batched ensemble cut the per-step
cost of small batches (issue #11 item 6: study wall time against the compute floor)?

One Adam step of a sparse-data cell carries ~90 rows; its cost is mostly per-operation overhead,
not arithmetic. Measured here on the paper's state net (Table 5: 43 -> 256 -> 256 -> 96 -> 64 -> 32
-> 3, swish, tanh; the bulk of the net's FLOPs), forward + backward of a mean-square loss, one
torch thread, per step of E cells with B rows each:
- sequential: E separate nets, one after the other (what the study does today);
- vmap: torch.func.stack_module_state + vmap(grad(functional_call)) over the E nets;
- bmm: the E nets' stacked weights, one torch.baddbmm per layer (a hand-written ensemble);
- one net, E x B rows: the same arithmetic as one batch (what an ideal ensemble could reach);
- and the per-row cost at a large batch (the compute floor's row cost, as bench study_time).
Ratios against `sequential` in the same run. quick=True: fewer repetitions.
"""
import copy
import time

import torch
from torch.func import functional_call, grad, stack_module_state, vmap

from contact_estimator.models.networks import ContactNet
from contact_estimator.training.config import training_config


def _best_ms(fn, reps: int, rounds: int = 3) -> float:
    for _ in range(max(3, reps // 10)):
        fn()
    best = float('inf')
    for _ in range(rounds):
        t0 = time.perf_counter()
        for _ in range(reps):
            fn()
        best = min(best, (time.perf_counter() - t0) / reps * 1e3)
    return best


def _variants(E: int, B: int):
    torch.manual_seed(0)
    proto = ContactNet(training_config()['architecture']).state
    nets = [copy.deepcopy(proto) for _ in range(E)]
    for n in nets:
        for p in n.parameters():
            p.data.normal_(0.0, 0.05)
    d_e, d_t = nets[0].net[0].in_features - 11, 11
    x_e, x_t = torch.randn(B, d_e), torch.randn(B, d_t)

    def sequential():
        for n in nets:
            for p in n.parameters():
                p.grad = None
            n(x_e, x_t).pow(2).mean().backward()

    params, buffers = stack_module_state(nets)
    base = copy.deepcopy(nets[0]).to('meta')

    def loss(p, b, xe, xt):
        return functional_call(base, (p, b), (xe, xt)).pow(2).mean()
    g = vmap(grad(loss), in_dims=(0, 0, None, None))

    def vmapped():
        g(params, buffers, x_e, x_t)

    linears = [m for m in nets[0].net if isinstance(m, torch.nn.Linear)]
    idx = [i for i, m in enumerate(nets[0].net) if isinstance(m, torch.nn.Linear)]
    Ws = [torch.stack([n.net[i].weight.detach().T.clone() for n in nets]).requires_grad_() for i in idx]
    bs = [torch.stack([n.net[i].bias.detach().clone() for n in nets])[:, None, :].requires_grad_()
          for i in idx]
    x = torch.cat([x_e, x_t], 1)[None].expand(E, B, d_e + d_t).contiguous()

    def bmm():
        for w in Ws + bs:
            w.grad = None
        h = x
        for j, (w, b) in enumerate(zip(Ws, bs)):
            h = torch.baddbmm(b, h, w)
            h = torch.nn.functional.silu(h) if j < len(linears) - 1 else torch.tanh(h)
        h.pow(2).mean().backward()

    xe_all, xt_all = x_e.repeat(E, 1), x_t.repeat(E, 1)

    def one_net():
        for p in nets[0].parameters():
            p.grad = None
        nets[0](xe_all, xt_all).pow(2).mean().backward()

    big = 8192
    xe_big, xt_big = torch.randn(big, d_e), torch.randn(big, d_t)

    def floor_batch():
        for p in nets[0].parameters():
            p.grad = None
        nets[0](xe_big, xt_big).pow(2).mean().backward()
    return {'sequential': sequential, 'vmap': vmapped, 'bmm': bmm, 'one_net_ExB_rows': one_net}, \
        floor_batch, big


def run(quick: bool = False) -> dict:
    old = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        reps = 20 if quick else 200
        out = {'threads': 1, 'net': 'state net of the paper architecture (config/training.yaml)',
               'cases': []}
        for E, B in ((6, 90), (3, 90), (6, 256)):
            fns, floor_fn, big = _variants(E, B)
            ms = {k: round(_best_ms(f, reps), 4) for k, f in fns.items()}
            floor_row_us = _best_ms(floor_fn, max(3, reps // 20)) * 1e3 / big
            rows = E * B
            out['cases'].append({
                'cells': E, 'rows_per_cell': B, 'ms_per_step': ms,
                'ratio_vs_sequential': {k: round(v / ms['sequential'], 3) for k, v in ms.items()},
                'us_per_row': {k: round(v * 1e3 / rows, 3) for k, v in ms.items()},
                'floor_us_per_row_at_8192': round(floor_row_us, 3),
                'sequential_vs_floor': round(ms['sequential'] * 1e3 / rows / floor_row_us, 2),
                'best_ensemble_vs_floor': round(min(ms['vmap'], ms['bmm']) * 1e3 / rows / floor_row_us, 2)})
        c = out['cases'][0]
        out['verdict'] = (f"6 cells x 90 rows: vmap {c['ratio_vs_sequential']['vmap']}x, bmm "
                          f"{c['ratio_vs_sequential']['bmm']}x, one net with all rows "
                          f"{c['ratio_vs_sequential']['one_net_ExB_rows']}x the sequential steps; "
                          f"sequential {c['sequential_vs_floor']}x the floor's row cost, the best "
                          f"ensemble {c['best_ensemble_vs_floor']}x")
        return out
    finally:
        torch.set_num_threads(old)
