"""The single-material baseline of bench single_material: a DeepXDE-style PINN of one material
(the same state net as ours, no material input), trained full batch on that material's
observations and its 10 ms grid (Adam, then L-BFGS with a strong-Wolfe line search)."""
import time

import numpy as np
import torch

from contact_estimator.models.networks import FourierTime, mlp, parse_omegas
from contact_estimator.physics.lugre import lugre_residuals

ADAM_LR = 1e-3
ADAM_STEPS = 10000
LBFGS_ITERS = 500
RESIDUAL_WEIGHTS = (1.0, 0.25, 0.35)     # the paper's converged lambda_R1, R2, R3 (Section 2.4)
SEED = 0


class SingleMaterialPINN(torch.nn.Module):
    """The state net of one material: Fourier features of t -> (delta, v, z)."""

    def __init__(self, arch: dict, amp, v_s: float):
        super().__init__()
        ft, st, out = arch['fourier'], arch['state'], arch.get('output', {})
        self.time = FourierTime(parse_omegas(ft['omegas']), float(ft['t_scale']))
        hidden = list(st['hidden'])
        self.net = mlp([self.time.dim, *hidden, 3], [st['activation']] * len(hidden) + ['tanh'])
        scale = [float(out.get('amplitude_factor', 2.0)) * float(a) for a in amp]
        scale.append(float(out.get('z_factor', 1.2)) * float(v_s))
        self.register_buffer('scale', torch.tensor(scale, dtype=torch.float32))

    def forward(self, t):
        return self.net(self.time(t)) * self.scale


def _material_rows(samples, index):
    sel = samples.material_index == index
    return samples.t[sel], samples.y[sel], samples.f_ext[sel]


class _Problem:
    """One material's observations and residual grid as tensors (grid = the collocation rows)."""

    def __init__(self, ds, index, dt, onset=(0.0, None)):
        mat = ds.materials[index]
        t_obs, y_obs, _ = _material_rows(ds.train, index)
        t_grid, _, f_grid = _material_rows(ds.collocation, index)
        order = np.argsort(t_grid)
        t_grid, f_grid = t_grid[order], f_grid[order]
        stamps = np.concatenate([[t_grid[0] - dt], t_grid, [t_grid[-1] + dt]])
        self.t = torch.tensor(stamps, dtype=torch.float32)
        # observation stamps are grid stamps: their index into `stamps`
        self.obs = torch.tensor(np.searchsorted(stamps, t_obs - 1e-9), dtype=torch.long)
        if not np.allclose(stamps[self.obs.numpy()], t_obs, atol=1e-7):
            raise ValueError(f'{mat.name}: observation stamps are not on the 10 ms grid')
        self.y = torch.tensor(y_obs, dtype=torch.float32)
        self.y_std = torch.clamp(self.y.std(dim=0, unbiased=False), min=1e-6)
        self.f = torch.tensor(f_grid, dtype=torch.float32)
        self.amp = np.maximum(np.abs(y_obs[:, :2]).max(axis=0), 1e-6)
        self.mat, self.dt, self.mass = mat, dt, float(ds.mass)
        if not np.allclose(np.diff(t_grid), dt, atol=1e-7):
            raise ValueError(f'{mat.name}: the baseline differences on its grid, so dt ({dt}) '
                             'must be the grid spacing')
        # ours' onset stencil (loss.physics.onset_until / onset_dt): the grid rows before
        # onset_until take t -/+ onset_dt, evaluated off the grid
        until, h = onset
        fine = np.flatnonzero(t_grid < until) if until > 0 else np.zeros(0, dtype=int)
        self.fine = torch.tensor(fine, dtype=torch.long)
        t_f = torch.tensor(t_grid[fine], dtype=torch.float32)
        self.t_fine = torch.cat([t_f - h, t_f + h]) if len(fine) else t_f
        self.steps = torch.full((len(t_grid),), float(dt))
        if len(fine):
            self.steps[self.fine] = float(h)


def _loss(net, pb: _Problem, weight: float):
    y = net(pb.t)
    data = (((y[pb.obs] - pb.y) / pb.y_std) ** 2).mean()
    m = pb.mat
    s_minus, s_plus, dt = y[:-2], y[2:], pb.dt
    if len(pb.fine):
        y_f = net(pb.t_fine)
        s_minus = s_minus.index_put((pb.fine,), y_f[:len(pb.fine)])
        s_plus = s_plus.index_put((pb.fine,), y_f[len(pb.fine):])
        dt = pb.steps
    r1, r2, r3 = lugre_residuals(s_minus, y[1:-1], s_plus, dt, m.k, m.c_n, m.v_s, pb.mass, pb.f)
    sc = net.scale
    w1, w2, w3 = RESIDUAL_WEIGHTS
    phys = w1 * ((r1 / sc[1]) ** 2).mean() + w2 * ((r2 / (m.k * sc[0])) ** 2).mean() \
        + w3 * ((r3 / sc[1]) ** 2).mean()
    return data + weight * phys


def train_single(ds, index: int, arch: dict, adam_steps: int, lbfgs_iters: int, dt: float,
                 weight: float, seed: int = SEED, onset=(0.0, None)):
    """The baseline for material `index` of ds: (net, wall seconds, CPU seconds); onset: ours'
    (loss.physics.onset_until, onset_dt)."""
    t0, c0 = time.perf_counter(), time.process_time()
    torch.manual_seed(seed)
    pb = _Problem(ds, index, dt, onset)
    net = SingleMaterialPINN(arch, pb.amp, pb.mat.v_s)
    opt = torch.optim.Adam(net.parameters(), lr=ADAM_LR)
    for _ in range(adam_steps):
        opt.zero_grad(set_to_none=True)
        loss = _loss(net, pb, weight)
        loss.backward()
        opt.step()
    if lbfgs_iters:
        lbfgs = torch.optim.LBFGS(net.parameters(), lr=1.0, max_iter=lbfgs_iters,
                                  history_size=50, line_search_fn='strong_wolfe')

        def closure():
            lbfgs.zero_grad(set_to_none=True)
            value = _loss(net, pb, weight)
            value.backward()
            return value
        lbfgs.step(closure)
    return net.eval(), time.perf_counter() - t0, time.process_time() - c0


def _fn_mae_single(net, ds, index):
    t, _, _ = _material_rows(ds.test, index)
    truth = ds.test.y_true[ds.test.material_index == index]
    with torch.no_grad():
        delta = net(torch.tensor(t, dtype=torch.float32))[:, 0].numpy().astype(np.float64)
    return float(ds.materials[index].k * np.mean(np.abs(delta - truth[:, 0])))
