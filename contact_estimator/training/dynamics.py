"""Multiple-shooting trainer of the dynamics-form models (models/dynamics.py), torch.

Data: recorded topics only: per material stream the sample times, measured_state (the channels of
`shooting.channels`, default delta and v) and applied_force, from any bag (`read_contact_bag`:
the recorder's, `generate`'s, split bags) or synthetic data. Windows of W samples start every
`stride` samples; each is integrated from the measured state at its first sample (multiple
shooting: errors cannot accumulate over more than W steps) with a differentiable fixed-step RK4.
The loss is on the measured channels only, each normalised by that channel's std in its stream,
plus `lambda_res` times the mean squared residual weight. Windows that span a gap in the stamps
(a dropped sample: an interval off the stream's median period by more than 1 %) are skipped.

z: it does not feed back into (delta, v) and its ODE has nothing learnable, so the (delta, v) loss
does not depend on z; z is integrated only when it is a loss channel (z0 = the measured z).
F_ext between samples: the 4-point cubic midpoint (-F_{k-1} + 9F_k + 9F_{k+1} - F_{k+2})/16 (offline,
non-causal is fine), then the parabola through (F_k, F_mid, F_{k+1}); linear interpolation leaves
a force error of dt^2/8 F'' that biases c_hat on stiff materials.
Integrator: plain RK4, every window with the batch's largest substep count (n = max over windows
of ceil(|lambda| dt / lambda_h), at least min_substeps): one pass is cheaper than one pass per
substep count. torchode's Tsit5 was measured against it (bench/observer.py, docs/bench): RK4 at
h = dt/2 is about 2x faster at equal accuracy, so it is kept.
After training, `prune` removes optional terms the data do not need (backward elimination).
"""
import logging
import math
import sys
import time
from dataclasses import dataclass
from typing import List, Optional, Sequence

import numpy as np
import torch

from contact_estimator.config import load_config
from contact_estimator.data.series import MaterialSeries
from contact_estimator.models.dynamics import BASIS_NAMES, DynamicsModel
from contact_estimator.physics.lugre import F_REF, STATE_NAMES
from contact_estimator.physics.materials import TRAIN, Material

LOG = logging.getLogger(__name__)


def dynamics_config(preset: Optional[str] = None, path=None, overrides: Optional[dict] = None) -> dict:
    """config/dynamics.yaml, the preset's variant config/dynamics.<preset>.yaml (None or 'paper':
    none), the user's file, then overrides (unknown keys are errors naming the key)."""
    variant = None if preset in (None, 'paper') else f'dynamics.{preset}'
    return load_config('dynamics', variant, path, overrides=overrides)


@dataclass
class Windows:
    """Batched shooting windows (B windows of W steps, C loss channels)."""
    y0: torch.Tensor           # (B, C) measured state at each window's start
    target: torch.Tensor       # (B, W, C) measured states at steps 1..W
    f0: torch.Tensor           # (B, W) force at each interval's start
    fm: torch.Tensor           # (B, W) force at each interval's midpoint
    f1: torch.Tensor           # (B, W) force at each interval's end
    dt: torch.Tensor           # (B,) sample period of each window
    scale: torch.Tensor        # (B, C) per-stream channel std
    mat: torch.Tensor          # (B,) index into `materials`
    materials: List[Material]

    @property
    def descriptors(self) -> torch.Tensor:
        return torch.tensor(np.array([m.descriptor() for m in self.materials]), dtype=torch.float64)


def cubic_midpoints(f: np.ndarray) -> np.ndarray:
    """F at the midpoints of the T-1 intervals (4-point cubic inside, 3-point at the ends)."""
    fm = np.empty(len(f) - 1)
    if len(f) < 4:
        return 0.5 * (f[:-1] + f[1:])
    fm[1:-1] = (-f[:-3] + 9.0 * f[1:-2] + 9.0 * f[2:-1] - f[3:]) / 16.0
    fm[0] = (3.0 * f[0] + 6.0 * f[1] - f[2]) / 8.0
    fm[-1] = (-f[-3] + 6.0 * f[-2] + 3.0 * f[-1]) / 8.0
    return fm


def build_windows(series: Sequence[MaterialSeries], channels=('delta', 'v'), window: int = 20,
                  stride: int = 6) -> Windows:
    """Windows from recorded streams (measured state + applied force)."""
    idx = [STATE_NAMES.index(c) for c in channels]
    mats, parts = [], []
    for s in series:
        if s.material.name not in [m.name for m in mats]:
            mats.append(s.material)
        mi = [m.name for m in mats].index(s.material.name)
        T = len(s.t)
        if T < window + 1:
            continue
        dts = np.diff(s.t)
        dt_med = float(np.median(dts))
        ok = np.abs(dts / dt_med - 1.0) < 0.01
        y = s.measured[:, idx]
        fm = cubic_midpoints(s.f_ext)
        starts = np.arange(0, T - window, stride)
        starts = starts[[bool(ok[i:i + window].all()) for i in starts]]
        if not len(starts):
            continue
        rows = starts[:, None] + np.arange(window)[None, :]
        parts.append((y[starts], y[rows + 1], s.f_ext[rows], fm[rows], s.f_ext[rows + 1],
                      np.full(len(starts), dt_med), np.tile(np.std(y, axis=0), (len(starts), 1)),
                      np.full(len(starts), mi)))
    if not parts:
        raise ValueError(f'no shooting window of {window} samples fits the data')
    cat = [np.concatenate([p[j] for p in parts]) for j in range(8)]
    T_ = lambda a: torch.tensor(a, dtype=torch.float64)     # noqa: E731
    return Windows(*[T_(a) for a in cat[:7]], torch.tensor(cat[7], dtype=torch.long), mats)


def rk4_windows(model: DynamicsModel, rows: dict, y0, f0, fm, f1, dt, n_sub: int = 2):
    """Fixed-step RK4 over all windows at once (F_ext quadratic inside each interval); dt (B,) or
    a float. Returns (B, W, C)."""
    h = dt / n_sub
    q1, q2 = 4.0 * fm - 3.0 * f0 - f1, 2.0 * (f0 + f1 - 2.0 * fm)
    y, out = y0, []
    for k in range(f0.shape[1]):
        a0, b1, b2 = f0[:, k], q1[:, k], q2[:, k]
        for i in range(n_sub):
            u0, um, u1 = i / n_sub, (i + 0.5) / n_sub, (i + 1.0) / n_sub
            fa, fmid, fb = (a0 + u * (b1 + u * b2) for u in (u0, um, u1))
            k1 = model.rhs_coeff(y, fa, rows)
            k2 = model.rhs_coeff(y + (0.5 * h * k1.T).T, fmid, rows)
            k3 = model.rhs_coeff(y + (0.5 * h * k2.T).T, fmid, rows)
            k4 = model.rhs_coeff(y + (h * k3.T).T, fb, rows)
            y = y + ((h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4).T).T
        out.append(y)
    return torch.stack(out, 1)


def substeps(model: DynamicsModel, rows: dict, win: Windows, sh: dict) -> int:
    """RK4 substeps for the batch: |lambda| h <= lambda_h with |lambda| bounded by
    max(sqrt(k/m), dg/dv / m) at each window's largest measured |v| (a stiff learned damping, or
    a stiff truth, must not make the integrator unstable); the largest over the windows."""
    with torch.no_grad():
        if win.target.shape[-1] < 2:
            return int(sh['min_substeps'])
        vmax = torch.maximum(win.target[:, :, 1].abs().max(1).values, win.y0[:, 1].abs())
        y = vmax / rows['v_ref']
        dg = rows['c_hat'] + (2.0 * rows['a2'] * y + 3.0 * rows['a3'] * y * y) * F_REF / rows['v_ref']
        lam = torch.maximum(torch.sqrt(rows['k'] / model.mass), dg / model.mass)
        n = int(torch.ceil((win.dt * lam).max() / float(sh['lambda_h'])))
    return max(int(sh['min_substeps']), min(n, int(sh['max_substeps'])))


def shooting_loss(model: DynamicsModel, win: Windows, cfg: dict):
    """(total, data, penalty, substeps) of the shooting windows."""
    co = model.coefficients(win.descriptors)
    rows = {k: v[win.mat] for k, v in co.items()}
    n_sub = substeps(model, rows, win, cfg['shooting'])
    pred = rk4_windows(model, rows, win.y0, win.f0, win.fm, win.f1, win.dt, n_sub)
    data = (((pred - win.target) / win.scale[:, None, :]) ** 2).mean()
    pen = ((co['w'] * model.basis_scale) ** 2).mean() if model.residual is not None \
        else torch.zeros((), dtype=torch.float64)
    return data + float(cfg['loss']['lambda_res']) * pen, data, pen, n_sub


def _progress(total: int, enabled: bool):
    if enabled and sys.stderr.isatty():
        from tqdm import tqdm
        return tqdm(total=total, desc='dynamics', leave=False, dynamic_ncols=True, mininterval=0.5)
    return None


def _cosine(i: int, n: int, lr: float, lr_final: float) -> float:
    """Cosine decay factor from 1 to lr_final / lr over n iterations."""
    f = lr_final / lr
    return f + (1.0 - f) * 0.5 * (1.0 + math.cos(math.pi * min(i, n) / max(n, 1)))


def fit(model: DynamicsModel, win: Windows, cfg: dict, seed: int = 0, progress: bool = True) -> dict:
    """Adam with cosine-decayed learning rate, full batch. Returns the history."""
    opt_cfg = cfg['optimiser']
    torch.manual_seed(int(seed))
    model.encoder.fit_statistics(win.descriptors.numpy())
    if win.y0.shape[1] >= 2:
        model.fit_basis_scale(win.y0[:, 0], win.y0[:, 1], win.descriptors[win.mat, 0])
    lr = float(opt_cfg['lr'])
    res = list(model.residual.parameters()) if model.residual is not None else []
    rest = [p for p in model.parameters() if all(p is not q for q in res)]
    groups = [{'params': rest, 'lr': lr}]
    if res:   # Adam moves every weight by ~lr per step: a slower residual head keeps r small early
        groups.append({'params': res, 'lr': lr * float(opt_cfg['residual_lr_factor'])})
    opt = torch.optim.Adam(groups, weight_decay=float(opt_cfg['weight_decay']))
    iters = int(opt_cfg['iters'])
    sched = torch.optim.lr_scheduler.LambdaLR(opt, lambda i: _cosine(i, iters, lr, float(opt_cfg['lr_final'])))
    hist = {'loss': [], 'data': [], 'penalty': [], 'substeps': []}
    bar, every, t0 = _progress(iters, progress), int(cfg.get('log_every', 25)), time.perf_counter()
    for it in range(iters):
        opt.zero_grad()
        loss, data, pen, n_sub = shooting_loss(model, win, cfg)
        hist['substeps'].append(n_sub)
        if not torch.isfinite(loss):
            raise FloatingPointError(f'dynamics training: non-finite loss at iteration {it}')
        loss.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), float(opt_cfg['grad_clip']))
        opt.step()
        sched.step()
        for key, val in (('loss', loss), ('data', data), ('penalty', pen)):
            hist[key].append(float(val.detach()))
        if bar is not None:
            bar.update(1)
        elif it % every == 0 or it == iters - 1:
            LOG.info('it %d/%d loss %.5g data %.5g penalty %.3g', it + 1, iters, hist['loss'][-1],
                     hist['data'][-1], hist['penalty'][-1])
    if bar is not None:
        bar.close()
    hist.update(seconds=time.perf_counter() - t0, n_windows=int(win.y0.shape[0]),
                threads=torch.get_num_threads(), iters=iters)
    return hist


def _terms(model: DynamicsModel):
    """[(name, mask buffer, index)] of the optional terms in use."""
    out = []
    if model.damping.h_nl is not None:
        out += [('a2', model.a_mask, 0), ('a3', model.a_mask, 1)]
    if model.residual is not None:
        out += [(f'r:{n}', model.w_mask, j) for j, n in enumerate(BASIS_NAMES)]
    return [t for t in out if float(t[1][t[2]]) > 0]


def _refit(model: DynamicsModel, win: Windows, cfg: dict, seed: int, progress: bool = False) -> dict:
    """prune.refit_iters Adam iterations at prune.refit_lr on the terms in use (SINDy's refit)."""
    rc = {**cfg, 'optimiser': {**cfg['optimiser'], 'iters': int(cfg['prune']['refit_iters']),
                               'lr': float(cfg['prune']['refit_lr'])}}
    with torch.enable_grad():
        return fit(model, win, rc, seed, progress)


@torch.no_grad()
def prune(model: DynamicsModel, win: Windows, cfg: dict, seed: int = 0) -> dict:
    """Greedy backward elimination of single terms (SINDy-style sequential thresholding): the
    whole residual first, then, round by round, the one term (a2, a3, each dictionary function)
    whose removal raises the training shooting data loss least, while that rise is below
    prune.tol. On data the LuGre structure explains the extra terms only fit noise and go, so the
    learned process model is not less exact than the classical one; with an effect, spurious terms
    go too (a conservative x^2 force of 0.1 N biases F_n by 0.1 N: ~0.2x raw on stiff materials).
    prune.refit_check: the best candidate of a round that fails the tolerance is refitted without
    it (prune.refit_iters) and removed if the refitted loss is within the tolerance (correlated
    terms such as y|y| and y^3 on one push stand in for each other, so the loss without one,
    not refitted, overstates what it is needed for); otherwise its weights are restored.
    Returns {'removed': [(name, ratio)], 'kept': [names], 'rejected': (name, ratio) of the last
    round, 'refit_checked': [(name, ratio unrefitted, ratio refitted, removed)]}."""
    import copy
    tol = float(cfg['prune']['tol'])
    refit_check = bool(cfg['prune'].get('refit_check', False)) and int(cfg['prune']['refit_iters']) > 0
    checked = []
    base = float(shooting_loss(model, win, cfg)[1].detach())
    removed, rejected = [], None
    if model.residual is not None and float(model.w_mask.sum()) > 0:
        old = model.w_mask.clone()
        model.w_mask.zero_()
        loss = float(shooting_loss(model, win, cfg)[1].detach())
        if loss / base < 1.0 + tol:
            removed.append(('residual', loss / base))
            base = loss
        else:
            model.w_mask.copy_(old)
    while True:
        trials = []
        for name, buf, j in _terms(model):
            buf[j] = 0.0
            trials.append((float(shooting_loss(model, win, cfg)[1].detach()) / base, name, buf, j))
            buf[j] = 1.0
        if not trials:
            break
        ratio, name, buf, j = min(trials, key=lambda x: x[0])
        if ratio >= 1.0 + tol and refit_check:
            state = copy.deepcopy(model.state_dict())
            buf[j] = 0.0
            _refit(model, win, cfg, seed)
            refitted = float(shooting_loss(model, win, cfg)[1].detach()) / base
            checked.append((name, ratio, refitted, refitted < 1.0 + tol))
            if refitted < 1.0 + tol:
                removed.append((name, refitted))
                base *= refitted
                continue
            model.load_state_dict(state)
            ratio = refitted
        if ratio >= 1.0 + tol:
            rejected = (name, ratio)
            break
        buf[j] = 0.0
        removed.append((name, ratio))
        base *= ratio
    return {'removed': removed, 'kept': [t[0] for t in _terms(model)], 'rejected': rejected,
            'refit_checked': checked}


def train_dynamics(series: Sequence[MaterialSeries], cfg: dict, seed: int = 0, mass: float = 1.0,
                   progress: bool = True):
    """Train (and, if prune.enabled, prune) a DynamicsModel on the streams. Returns (model, history)."""
    threads = cfg.get('runtime', {}).get('threads')
    old = torch.get_num_threads()
    if threads:
        torch.set_num_threads(int(threads))
    try:
        sh = cfg['shooting']
        win = build_windows(series, sh['channels'], int(sh['window']), int(sh['stride']))
        torch.manual_seed(int(seed))       # the initial weights too: reproducible in any call order
        model = DynamicsModel({**cfg['architecture'], 'mass': float(mass)})
        hist = fit(model, win, cfg, seed, progress)
        if cfg['prune']['enabled']:
            hist['pruned'] = prune(model, win, cfg, seed)
            refit = int(cfg['prune']['refit_iters'])
            if hist['pruned']['removed'] and hist['pruned']['kept'] and refit > 0:
                # refit the terms that stay (SINDy's least-squares refit after thresholding)
                hist['refit'] = {k: v for k, v in _refit(model, win, cfg, seed, progress).items()
                                 if k in ('seconds', 'iters')}
                hist['refit']['loss'] = float(shooting_loss(model, win, cfg)[1].detach())
        hist['c_hat'] = {m.name: float(c) for m, c in
                         zip(win.materials, model.c_hat(win.descriptors).detach().numpy())}
        hist['terms'] = model.terms_in_use()
    finally:
        torch.set_num_threads(old)
    return model, hist


def training_series(data, noise: Optional[float], noise_mode: str, seed: int) -> List[MaterialSeries]:
    """The training materials' streams of ContactData; noise a number: fresh measurement noise of
    that level on the ground truth (requires it), None: the recorded measurements."""
    from contact_estimator.data.synthetic import add_noise
    rng = np.random.default_rng([int(seed), 611953])
    out = []
    for s in data.series:
        if s.material.split != TRAIN:
            continue
        if noise is not None:
            if s.true_state is None:
                raise ValueError(f'{s.material.name}: --noise asks for fresh noise on the ground '
                                 'truth, but the data holds no ground-truth state')
            meas = add_noise(s.true_state, noise, noise_mode, rng) if noise > 0 else s.true_state
            s = MaterialSeries(s.material, s.t, meas, s.f_ext, s.true_state)
        out.append(s)
    if not out:
        raise ValueError('the data hold no training material (split: train)')
    return out


def run_cli(args, overrides: dict) -> int:
    """`contact-estimator trainer --method dynamics ...` (arguments of training.cli.build_parser,
    `overrides` its parsed --set; --density, --scope and --collocation do not apply and are
    refused when set)."""
    from contact_estimator.data.contact_bag import read_contact_bag
    from contact_estimator.data.synthetic import synthetic_contact_data
    from contact_estimator.models.dynamics import save_dynamics
    from contact_estimator.physics.materials import load_materials
    for flag, value, default in (('--density', args.density, 'dense'), ('--scope', args.scope, 'interp'),
                                 ('--collocation', args.collocation, None)):
        if value != default:
            raise ValueError(f'{flag} does not apply to --method dynamics')
    if args.noise is not None and (args.noise < 0 or args.noise != args.noise):
        raise ValueError(f'--noise must be >= 0, got {args.noise}')
    dataset_cfg = load_config('dataset', args.dataset_config)
    cfg = dynamics_config(args.preset, args.config, overrides)
    if args.threads is not None:
        cfg['runtime']['threads'] = int(args.threads)
    if args.bag:
        data = read_contact_bag(args.bag, on_invalid=args.on_invalid, physics=dataset_cfg.get('physics'))
        provenance = dict(data.source)
    else:
        data = synthetic_contact_data(load_materials(), dataset_cfg)
        provenance = {'kind': 'synthetic', 'source': data.source,
                      'physics': dataset_cfg.get('physics'), 'forcing': dataset_cfg.get('forcing')}
    data.validate()
    series = training_series(data, args.noise, dataset_cfg.get('noise', {}).get('mode', 'relative'),
                             args.seed)
    LOG.info('dynamics: %d training streams (%s), %d samples each', len(series),
             ', '.join(s.material.name for s in series), len(series[0].t))
    model, hist = train_dynamics(series, cfg, args.seed, data.mass, progress=not args.no_progress)
    provenance.update(noise=args.noise, seed=args.seed, preset=args.preset,
                      command='contact-estimator trainer --method dynamics')
    out = save_dynamics(args.out, model, cfg, data.materials, hist, provenance)
    LOG.info('trained dynamics (%s) in %.1fs on %d windows: loss %.4g, terms %s, pruned %s; '
             'c_hat %s', cfg['architecture']['damping'], hist['seconds'], hist['n_windows'],
             hist['loss'][-1], hist['terms'], hist.get('pruned'),
             {k: round(v, 1) for k, v in hist['c_hat'].items()})
    LOG.info('wrote %s', out)
    return 0
