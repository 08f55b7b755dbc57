"""Training of the four model kinds with one three-stage schedule (ROS-free).

    train_model(dataset, method, train_cfg, seed, collocation='paper', progress=True) -> ContactModel

Methods: 'data' (MSE on the state channels), 'pinn' (+ adaptive-weighted R1..R3), 'pinn_penalty'
(+ friction-cone / negative-normal-force penalty), 'ude' (R2 with g_theta(v, e) in place of c_n v,
then a g-only stage on R2). Schedule (config/training.yaml `schedule`):
  stage 1  data only, AdamW, element-wise grad clipping, early stopping on val loss (best restored);
           the data scaler (output amplitudes) is trained here and frozen afterwards;
  stage 2  physics terms added (data-only models: the same stage without them);
  stage 3  L-BFGS (strong-Wolfe) on the stage-2 objective with the residual weights frozen;
  ude_g    UDE only: state net, embedding and scaling net frozen, only g_theta trained on R2.
Adam stages run full batch, or in mini-batches of schedule.stage{1,2}.batch_size (at least
min_batches per epoch), drawn at random or as blocks of consecutive stamps (`batching`, see
_Batches); L-BFGS is always full batch. Physics batches evaluate the net once per distinct
(material, stamp) point (_StencilPlan, runtime.stencil_dedup).

Determinism: torch.manual_seed(seed) + torch.use_deterministic_algorithms(True) during training;
bit-identical results need the same seed, the same torch build and the same thread count
(runtime.threads; CPU matmul reduction order depends on it).
"""
import copy
import logging
import math
import time
from contextlib import contextmanager
from typing import Dict, Optional, Union

import numpy as np
import torch
from torch import nn

from .config import deep_update, load_yaml
from .contact_model import ContactModel
from .dataset import Dataset, Samples
from .networks import ContactNet, DescriptorNormalizer
from .residuals import RESIDUAL_NAMES, AdaptiveResidualWeights, cone_penalty, lugre_residuals

log = logging.getLogger(__name__)

METHODS = ('data', 'pinn', 'pinn_penalty', 'ude')
COLLOCATIONS = ('paper', 'dense')
PRESETS = ('paper', 'demo', 'quick')
PHYSICS_METHODS = ('pinn', 'pinn_penalty', 'ude')


# ---------------------------------------------------------------------------------- config
def training_config(preset: Optional[str] = None, path=None, overrides: Optional[dict] = None) -> dict:
    """Resolved training config: base of `path` (default config/training.yaml) + preset + overrides."""
    raw = load_yaml(path or 'training')
    presets = raw.pop('presets', {}) or {}
    if preset is not None:
        if preset not in presets:
            raise ValueError(f'unknown training preset {preset!r}; known: {sorted(presets)}')
        raw = deep_update(raw, presets[preset])
        raw['preset'] = preset
    else:
        raw.setdefault('preset', 'paper')
    return deep_update(raw, overrides or {})


def resolve_config(train_cfg: Union[None, str, dict]) -> dict:
    """Accepts None (paper preset), a preset name, or a (possibly partial) config dict."""
    if train_cfg is None:
        return training_config('paper')
    if isinstance(train_cfg, str):
        return training_config(train_cfg)
    cfg = dict(train_cfg)
    preset = cfg.pop('preset', None)
    presets = cfg.pop('presets', None)
    base = training_config(preset if preset in (presets or {}) or preset in PRESETS else None)
    return deep_update(base, cfg)


@contextmanager
def _torch_runtime(cfg: dict, seed: int):
    rt = cfg.get('runtime', {})
    old_threads = torch.get_num_threads()
    old_det = torch.are_deterministic_algorithms_enabled()
    try:
        if rt.get('threads'):
            torch.set_num_threads(int(rt['threads']))
        if rt.get('deterministic', True):
            torch.use_deterministic_algorithms(True, warn_only=True)
        torch.manual_seed(int(seed))
        yield
    finally:
        torch.set_num_threads(old_threads)
        torch.use_deterministic_algorithms(old_det)


# ---------------------------------------------------------------------------------- data on tensors
TIME_QUANTUM = 1e-5        # s: sample stamps on this grid are identified by an integer tick


def time_ticks(t, quantum: float = TIME_QUANTUM) -> Optional[torch.Tensor]:
    """Integer ticks round(t / quantum) (int64) when every stamp lies on the quantum grid (within
    1e-3 quantum, computed in float64), else None."""
    t64 = np.asarray(t, dtype=np.float64) / quantum
    ticks = np.rint(t64)
    if len(t64) and np.max(np.abs(t64 - ticks)) > 1e-3:
        return None
    return torch.as_tensor(ticks.astype(np.int64))


class _Rows:
    """Samples as float32 tensors (+ integer time ticks when the stamps are on the tick grid)."""

    def __init__(self, s: Samples):
        self.mi = torch.as_tensor(np.asarray(s.material_index), dtype=torch.long)
        self.t = torch.as_tensor(np.asarray(s.t), dtype=torch.float32)
        self.y = torch.as_tensor(np.asarray(s.y), dtype=torch.float32)
        self.f_ext = torch.as_tensor(np.asarray(s.f_ext), dtype=torch.float32)
        self.tick = time_ticks(s.t)

    def __len__(self):
        return len(self.t)

    def take(self, idx) -> '_Rows':
        out = _Rows.__new__(_Rows)
        out.mi, out.t, out.y, out.f_ext = self.mi[idx], self.t[idx], self.y[idx], self.f_ext[idx]
        out.tick = None if self.tick is None else self.tick[idx]
        return out


class _StencilPlan:
    """Where the net must be evaluated for one physics batch, each point once.

    The residuals need the state at t - dt, t, t + dt of every collocation row, and the data loss at
    every training row. On a regular time grid with dt equal to (a multiple of) the sample spacing,
    t +/- dt of one row is t of another, and training rows are collocation rows (dense collocation),
    so most of these 3 N_coll (+ N_train) points coincide: the plan keeps the unique
    (material, tick) points and the index of each requested point into them. Same objective, up to
    float32 rounding of the evaluation times (evaluated at tick * quantum). `None` from `build` when
    the stamps are not on the tick grid or dt is not a whole number of ticks: the caller then
    evaluates all 3 N_coll (+ N_train) points.
    """

    def __init__(self, mi, t, index, n_coll):
        self.mi, self.t, self.index, self.n_coll = mi, t, index, n_coll

    @classmethod
    def build(cls, coll: '_Rows', train: Optional['_Rows'], dt: float,
              quantum: float = TIME_QUANTUM) -> Optional['_StencilPlan']:
        dtick = dt / quantum
        if coll.tick is None or (train is not None and train.tick is None) \
                or abs(dtick - round(dtick)) > 1e-6:
            return None
        dtick = int(round(dtick))
        ticks = [coll.tick - dtick, coll.tick, coll.tick + dtick]
        mis = [coll.mi] * 3
        if train is not None:
            ticks.append(train.tick)
            mis.append(train.mi)
        tick, mi = torch.cat(ticks), torch.cat(mis)
        lo = int(tick.min())
        span = int(tick.max()) - lo + 1
        keys = mi * span + (tick - lo)
        uniq, inverse = torch.unique(keys, sorted=True, return_inverse=True)
        u_mi = uniq // span
        u_t = ((uniq % span + lo).double() * quantum).float()
        return cls(u_mi, u_t, inverse, len(coll))

    @property
    def n_points(self) -> int:
        return len(self.t)


def _mass(cfg: dict) -> float:
    mass = cfg.get('loss', {}).get('physics', {}).get('mass')
    if mass is None:
        mass = load_yaml('dataset').get('physics', {}).get('mass', 1.0)
    return float(mass)


class _Problem:
    """Everything the losses need: material tensors, train/val/collocation rows, loss scales."""

    def __init__(self, dataset: Dataset, method: str, cfg: dict, collocation: str):
        mats = dataset.materials
        self.n_materials = len(mats)
        self.desc = torch.tensor(np.array([m.descriptor() for m in mats]), dtype=torch.float32)
        self.k = torch.tensor([m.k for m in mats], dtype=torch.float32)
        self.c_n = torch.tensor([m.c_n for m in mats], dtype=torch.float32)
        self.sigma0 = torch.tensor([m.sigma0 for m in mats], dtype=torch.float32)
        self.mu = torch.tensor([m.mu for m in mats], dtype=torch.float32)
        self.v_s = torch.tensor([m.v_s for m in mats], dtype=torch.float32)
        if len(dataset.train) == 0:
            raise ValueError('dataset has no training samples')
        self.train = _Rows(dataset.train)
        self.val = _Rows(dataset.val) if len(dataset.val) else None
        self.train_mats = torch.unique(self.train.mi)
        # per-material, per-channel std of the training targets: the data-loss normalisation
        scale = torch.ones(self.n_materials, 3)
        for m in self.train_mats.tolist():
            y = self.train.y[self.train.mi == m]
            s = y.std(dim=0, unbiased=False) if len(y) > 1 else y.abs().mean(dim=0)
            scale[m] = torch.clamp(s, min=1e-6)
        self.loss_scale = scale
        # stiffness prior of the output scaling (networks.ContactNet): k_ref = geometric mean k
        power = float(cfg.get('architecture', {}).get('output', {}).get('stiffness_power', 0.0))
        self.k_ref = torch.exp(torch.log(self.k[self.train_mats]).mean())
        prior = (self.k[self.train.mi] / self.k_ref) ** power
        # initial output amplitude (data scaler): max |y / prior| per channel over the training targets
        self.amp0 = torch.clamp((self.train.y[:, :2] * prior[:, None]).abs().max(dim=0).values,
                                min=1e-6)
        if collocation == 'paper':
            self.coll = self.train
            self.coll_is_train = True
        elif collocation == 'dense':
            self.coll = _Rows(dataset.collocation)
            self.coll_is_train = False
        else:
            raise ValueError(f'collocation must be one of {COLLOCATIONS}, got {collocation!r}')
        phys = cfg.get('loss', {}).get('physics', {})
        self.dt = float(phys.get('dt', 0.01))
        self.mass = _mass(cfg)


# ---------------------------------------------------------------------------------- losses
class _Objective:
    def __init__(self, net: ContactNet, prob: _Problem, method: str, cfg: dict):
        self.net, self.p, self.method = net, prob, method
        loss = cfg.get('loss', {})
        con = loss.get('contrastive', {})
        self.con_weight = float(con.get('weight', 0.1))
        self.con_margin = float(con.get('margin', 2.0))
        pen = loss.get('penalty', {})
        self.pen = dict(lambda_ineq=float(pen.get('lambda_ineq', 0.5)),
                        lambda_friction=float(pen.get('lambda_friction', 1.5)),
                        lambda_neg=float(pen.get('lambda_neg', 0.02)))
        self.phys_weight = float(loss.get('physics', {}).get('weight', 1.0))
        # evaluate each (material, time) point of a physics batch once (see _StencilPlan)
        self.dedup = bool(cfg.get('runtime', {}).get('stencil_dedup', True))
        self._full_plan = None
        self.n_evals = 0               # state-net evaluations (rows through the net), for benchmarks
        ad = loss.get('physics', {}).get('adaptive', {})
        bounds = AdaptiveResidualWeights().bounds
        bounds.update({k: tuple(float(x) for x in v) for k, v in (ad.get('bounds') or {}).items()})
        self.weights = AdaptiveResidualWeights(beta=float(ad.get('beta', 0.95)),
                                               eps=float(ad.get('eps', 1e-8)), bounds=bounds)

    def plan(self, tr: _Rows, c: _Rows, full: bool) -> Optional[_StencilPlan]:
        """The stencil plan of a physics batch (cached for the full batch); None: no dedup."""
        if not self.dedup:
            return None
        if full:
            if self._full_plan is None:
                self._full_plan = [_StencilPlan.build(c, None if self.p.coll_is_train else tr,
                                                      self.p.dt)]
            return self._full_plan[0]
        return _StencilPlan.build(c, None if self.p.coll_is_train else tr, self.p.dt)

    def contrastive(self, e_all):
        e = e_all[self.p.train_mats]
        if len(e) < 2:
            return e_all.sum() * 0.0
        d = torch.cdist(e, e)
        iu = torch.triu_indices(len(e), len(e), offset=1)
        return torch.relu(self.con_margin - d[iu[0], iu[1]]).pow(2).mean()

    def data_loss(self, pred, rows: _Rows):
        if len(rows) == 0:                 # a collocation-only batch (dense collocation, blocks)
            return pred.sum() * 0.0
        return (((pred - rows.y) / self.p.loss_scale[rows.mi]) ** 2).mean()

    def terms(self, physics: bool, penalty: bool, update_weights: bool = False,
              batch=None) -> Dict[str, torch.Tensor]:
        """Loss terms on the full data, or on `batch` = (train rows, collocation rows)."""
        p, net = self.p, self.net
        e_all, scale_all = net.material_terms(p.desc)
        out = {'contrastive': self.contrastive(e_all)}
        tr, c = (p.train, p.coll) if batch is None else batch
        if not physics:
            pred = net.forward_rows(e_all[tr.mi], scale_all[tr.mi], tr.t)
            self.n_evals += len(tr)
            out['data'] = self.data_loss(pred, tr)
            out['total'] = out['data'] + self.con_weight * out['contrastive']
            return out
        n = len(c)
        plan = self.plan(tr, c, full=batch is None)
        if plan is not None:
            y_unique = net.forward_rows(e_all[plan.mi], scale_all[plan.mi], plan.t)
            y_all = y_unique[plan.index]
            self.n_evals += plan.n_points
        else:
            mi3 = c.mi.repeat(3)
            t3 = torch.cat([c.t - p.dt, c.t, c.t + p.dt])
            parts = [t3]
            if not p.coll_is_train:
                parts.append(tr.t)
                mi_all = torch.cat([mi3, tr.mi])
            else:
                mi_all = mi3
            t_all = torch.cat(parts)
            y_all = net.forward_rows(e_all[mi_all], scale_all[mi_all], t_all)
            self.n_evals += len(t_all)
        s_minus, s_0, s_plus = y_all[:n], y_all[n:2 * n], y_all[2 * n:3 * n]
        pred_train = s_0 if p.coll_is_train else y_all[3 * n:]
        out['data'] = self.data_loss(pred_train, tr)
        sc = scale_all[c.mi].detach()
        k = p.k[c.mi]
        if self.method == 'ude':
            damping = net.g(s_0[:, 1], e_all[c.mi])
            r1, r2, r3 = lugre_residuals(s_minus, s_0, s_plus, p.dt, k, None, p.v_s[c.mi], p.mass,
                                         c.f_ext, damping=damping)
        else:
            r1, r2, r3 = lugre_residuals(s_minus, s_0, s_plus, p.dt, k, p.c_n[c.mi], p.v_s[c.mi],
                                         p.mass, c.f_ext)
        f_scale = k * sc[:, 0]
        res = {'r1': r1 / sc[:, 1], 'r2': r2 / f_scale, 'r3': r3 / sc[:, 1]}
        if update_weights:
            self.weights.update(res)
        w = self.weights.weights()
        total = out['data'] + self.con_weight * out['contrastive']
        for name in RESIDUAL_NAMES:
            out[name] = res[name].pow(2).mean()
            total = total + self.phys_weight * w[name] * out[name]
        if penalty:
            f_n = k * s_0[:, 0] / f_scale
            f_t = p.sigma0[c.mi] * s_0[:, 2] / f_scale
            out['penalty'] = cone_penalty(f_n, f_t, p.mu[c.mi], **self.pen)
            total = total + out['penalty']
        out['total'] = total
        return out

    def val_loss(self):
        if self.p.val is None:
            return None
        with torch.no_grad():
            e_all, scale_all = self.net.material_terms(self.p.desc)
            v = self.p.val
            return float(self.data_loss(self.net.forward_rows(e_all[v.mi], scale_all[v.mi], v.t), v))


def _floats(d):
    return {k: float(v.detach()) if torch.is_tensor(v) else float(v) for k, v in d.items()}


def _bar(total, desc, progress):
    from tqdm import tqdm
    return tqdm(total=total, desc=desc, disable=not progress, leave=False, dynamic_ncols=True,
                mininterval=0.5)


def _trainable(net):
    return [p for p in net.parameters() if p.requires_grad]


def _adamw(params, st: dict) -> torch.optim.AdamW:
    """AdamW of a stage config; the fused CPU kernel (one pass over all parameters: 0.29 ms vs
    0.93 ms per step for the paper net, measured) unless `fused: false`."""
    kw = dict(lr=float(st['lr']), betas=tuple(st.get('betas', (0.9, 0.999))),
              weight_decay=float(st.get('weight_decay', 0.0)))
    if st.get('fused', True):
        try:
            return torch.optim.AdamW(params, fused=True, **kw)
        except (RuntimeError, TypeError):       # a torch build without the fused CPU kernel
            pass
    return torch.optim.AdamW(params, **kw)


class _Batches:
    """Mini-batches of one epoch (each epoch covers every row once). Deterministic by seed.

    n = max(ceil(N_train / batch_size), min_batches) batches per epoch; batch_size null/0: one full
    batch (min_batches ignored).
    mode 'random': a permutation of the training rows in n chunks and, for dense collocation, the
      collocation rows permuted in as many chunks.
    mode 'blocks': the rows (sorted by material and time) cut into blocks of `block_length`
      consecutive rows; a permutation of the blocks in n chunks. With dense collocation the blocks
      are cut from the collocation rows and each batch's training rows are those at its collocation
      points. A block's neighbouring stamps are mostly in the block, so the stencil plan evaluates
      about (L + 2) / L points per row instead of 3 (the same rows per epoch, fewer net evaluations).
    """

    def __init__(self, prob: '_Problem', batch_size, seed: int, min_batches: int = 1,
                 mode: str = 'random', block_length: int = 8):
        if mode not in ('random', 'blocks'):
            raise ValueError(f"batching mode must be 'random' or 'blocks', got {mode!r}")
        self.p = prob
        n = len(prob.train)
        n_batches = 1 if not batch_size else min(max(int(math.ceil(n / int(batch_size))),
                                                     int(min_batches or 1)), n)
        self.full = n_batches <= 1
        self.n = 1 if self.full else n_batches
        self.gen = torch.Generator().manual_seed(int(seed) + 1_000_003)
        self.mode = mode
        self.block_length = max(1, int(block_length))
        self._coll_of_train = None
        if mode == 'blocks' and not prob.coll_is_train:
            self._coll_of_train = self._locate(prob.train, prob.coll)
            if self._coll_of_train is None:
                self.mode = 'random'        # training rows not among the collocation points

    @staticmethod
    def _locate(train: '_Rows', coll: '_Rows'):
        """Index of each training row among the collocation rows (same material and tick)."""
        if train.tick is None or coll.tick is None:
            return None
        span = int(max(int(train.tick.max()), int(coll.tick.max()))) + 1
        ck = coll.mi * span + coll.tick
        order = torch.argsort(ck)
        tk = train.mi * span + train.tick
        pos = torch.searchsorted(ck[order], tk).clamp(max=len(ck) - 1)
        idx = order[pos]
        if not torch.equal(ck[idx], tk):
            return None
        return idx

    def _block_chunks(self, rows: '_Rows'):
        """Row indices of n batches of whole blocks (rows sorted by material, time)."""
        order = torch.argsort(rows.mi.double() * 1e6 + rows.t.double(), stable=True)
        blocks = order.split(self.block_length)
        perm = torch.randperm(len(blocks), generator=self.gen)
        per = int(math.ceil(len(blocks) / self.n))
        return [torch.cat([blocks[j] for j in perm[i:i + per].tolist()])
                for i in range(0, len(blocks), per)]

    def epoch(self):
        if self.full:
            yield None
            return
        p = self.p
        if self.mode == 'blocks':
            if p.coll_is_train:
                for idx in self._block_chunks(p.train):
                    rows = p.train.take(idx)
                    yield rows, rows
                return
            member = torch.full((len(p.coll),), -1, dtype=torch.long)
            chunks = self._block_chunks(p.coll)
            for b, cidx in enumerate(chunks):
                member[cidx] = b
            train_batch = member[self._coll_of_train]
            for b, cidx in enumerate(chunks):
                yield p.train.take(torch.nonzero(train_batch == b).flatten()), p.coll.take(cidx)
            return
        tr_chunks = torch.randperm(len(p.train), generator=self.gen).chunk(self.n)
        if p.coll_is_train:
            for idx in tr_chunks:
                rows = p.train.take(idx)
                yield rows, rows
        else:
            co_chunks = torch.randperm(len(p.coll), generator=self.gen).chunk(self.n)
            for idx, cidx in zip(tr_chunks, co_chunks):
                yield p.train.take(idx), p.coll.take(cidx)


def _adam_stage(obj: _Objective, st: dict, name: str, physics: bool, penalty: bool,
                progress: bool, log_every: int, early_stopping: bool, seed: int = 0) -> dict:
    net = obj.net
    params = _trainable(net)
    epochs = int(st.get('epochs', 0))
    hist = {'epochs': epochs, 'epochs_run': 0, 'loss': [], 'val': [], 'components': {},
            'weights_trace': [], 'stopped_early': False}
    if epochs <= 0 or not params:
        return hist
    opt = _adamw(params, st)
    clip = st.get('clip_value')
    patience = int(st.get('patience', 0) or 0)
    batches = _Batches(obj.p, st.get('batch_size'), seed, min_batches=st.get('min_batches', 1),
                       mode=st.get('batching', 'random'), block_length=st.get('block_length', 8))
    best, best_state, best_epoch, bad = math.inf, None, -1, 0
    evals0 = obj.n_evals
    t0 = time.perf_counter()
    bar = _bar(epochs, name, progress)
    try:
        for epoch in range(epochs):
            sums, n_steps = {}, 0
            for batch in batches.epoch():
                n_steps += 1
                opt.zero_grad(set_to_none=True)
                terms = obj.terms(physics, penalty, update_weights=physics, batch=batch)
                loss = terms['total']
                if not torch.isfinite(loss):
                    raise FloatingPointError(f'{name}: non-finite loss at epoch {epoch}: '
                                             f'{_floats(terms)}')
                loss.backward()
                if clip is not None:
                    nn.utils.clip_grad_value_(params, float(clip))
                opt.step()
                for key, value in terms.items():
                    sums[key] = sums.get(key, 0.0) + float(value.detach())
            sums = {key: value / n_steps for key, value in sums.items()}
            terms = sums
            hist['loss'].append(sums['total'])
            for key, value in sums.items():
                if key != 'total':
                    hist['components'].setdefault(key, []).append(value)
            val = obj.val_loss() if early_stopping else None
            if val is not None:
                hist['val'].append(val)
            hist['epochs_run'] = epoch + 1
            if physics and (epoch % log_every == 0 or epoch == epochs - 1):
                hist['weights_trace'].append({'epoch': epoch, **obj.weights.weights()})
            if epoch % log_every == 0 or epoch == epochs - 1:
                post = {k: f'{v:.3g}' for k, v in terms.items() if k != 'contrastive'}
                if val is not None:
                    post['val'] = f'{val:.3g}'
                bar.set_postfix(post, refresh=False)
            bar.update(1)
            if early_stopping and val is not None and patience > 0:
                if val < best:
                    best, best_epoch, bad = val, epoch, 0
                    best_state = copy.deepcopy(net.state_dict())
                else:
                    bad += 1
                    if bad >= patience:
                        hist['stopped_early'] = True
                        break
    finally:
        bar.close()
    if best_state is not None:
        net.load_state_dict(best_state)
        hist['best_epoch'], hist['best_val'] = best_epoch, best
    hist['seconds'] = time.perf_counter() - t0
    hist['net_evaluations'] = obj.n_evals - evals0
    hist['final'] = _floats({k: v for k, v in obj.terms(physics, penalty).items()}) if params else {}
    if physics:
        hist['weights'] = obj.weights.weights()
    return hist


def _lbfgs_stage(obj: _Objective, st: dict, physics: bool, penalty: bool, progress: bool) -> dict:
    net = obj.net
    params = _trainable(net)
    max_iter = int(st.get('max_iter', 0))
    hist = {'max_iter': max_iter}
    if max_iter <= 0 or not params:
        hist['stop_reason'] = 'skipped'
        return hist
    tol_grad = float(st.get('tolerance_grad', 1e-6))
    tol_change = float(st.get('tolerance_change', 1e-9))
    max_eval = int(st.get('max_eval', int(max_iter * 1.25)))
    opt = torch.optim.LBFGS(params, lr=float(st.get('lr', 1.0)), max_iter=max_iter, max_eval=max_eval,
                            tolerance_grad=tol_grad, tolerance_change=tol_change,
                            history_size=int(st.get('history_size', 50)),
                            line_search_fn=st.get('line_search', 'strong_wolfe'))
    backup = copy.deepcopy(net.state_dict())
    bar = _bar(max_eval, 'stage3 L-BFGS', progress)
    evals = {'n': 0, 'last': math.nan, 'nonfinite': False}

    def closure():
        opt.zero_grad(set_to_none=True)
        loss = obj.terms(physics, penalty)['total']
        if not torch.isfinite(loss):
            evals['nonfinite'] = True
            # a huge finite value makes the line search back off instead of propagating NaN
            loss = loss.detach().new_tensor(1e30).requires_grad_()
            return loss
        loss.backward()
        evals['n'] += 1
        evals['last'] = float(loss.detach())
        if evals['n'] % 5 == 0:
            bar.set_postfix({'loss': f'{evals["last"]:.4g}'}, refresh=False)
        bar.update(1)
        return loss

    t0 = time.perf_counter()
    with torch.no_grad():
        before = float(obj.terms(physics, penalty)['total'])
    evals0 = obj.n_evals
    try:
        opt.step(closure)
    finally:
        bar.close()
    with torch.no_grad():
        after_terms = _floats(obj.terms(physics, penalty))
    state = opt.state[opt._params[0]]
    n_iter = int(state.get('n_iter', 0))
    func_evals = int(state.get('func_evals', evals['n']))
    grads = [p.grad.abs().max() for p in params if p.grad is not None]
    grad_max = float(max(grads)) if grads else 0.0
    if not math.isfinite(after_terms['total']) or after_terms['total'] > before:
        net.load_state_dict(backup)
        reason = 'diverged (non-finite or higher loss): pre-L-BFGS weights restored'
    elif grad_max <= tol_grad:
        reason = f'gradient tolerance (max |grad| {grad_max:.3g} <= {tol_grad:g})'
    elif n_iter >= max_iter:
        reason = f'max_iter ({max_iter}) reached'
    elif func_evals >= max_eval:
        reason = f'max_eval ({max_eval}) reached'
    else:
        reason = f'loss/step change below tolerance_change {tol_change:g}'
    hist.update(stop_reason=reason, n_iter=n_iter, func_evals=func_evals, loss_before=before,
                loss_after=after_terms['total'], final=after_terms, grad_max=grad_max,
                nonfinite_evals=evals['nonfinite'], seconds=time.perf_counter() - t0,
                net_evaluations=obj.n_evals - evals0)
    log.info('L-BFGS stopped: %s (%d iterations, %d evaluations, loss %.4g -> %.4g)',
             reason, n_iter, func_evals, before, after_terms['total'])
    return hist


def _ude_g_stage(obj: _Objective, st: dict, progress: bool, log_every: int) -> dict:
    """Only g_theta trained on R2 (the state predictions are frozen and computed once)."""
    net, p = obj.net, obj.p
    epochs = int(st.get('epochs', 0))
    hist = {'epochs': epochs, 'loss': []}
    for param in net.parameters():
        param.requires_grad_(False)
    for param in net.g.parameters():
        param.requires_grad_(True)
    c = p.coll
    n = len(c)
    with torch.no_grad():
        e_all, scale_all = net.material_terms(p.desc)
        t3 = torch.cat([c.t - p.dt, c.t, c.t + p.dt])
        mi3 = c.mi.repeat(3)
        y_all = net.forward_rows(e_all[mi3], scale_all[mi3], t3)
        s_minus, s_0, s_plus = y_all[:n], y_all[n:2 * n], y_all[2 * n:]
        k = p.k[c.mi]
        f_scale = k * scale_all[c.mi, 0]
        # R2 without the damping term: m dv/dt + k delta - F_ext
        _, r2_rest, _ = lugre_residuals(s_minus, s_0, s_plus, p.dt, k, None, p.v_s[c.mi], p.mass,
                                        c.f_ext, damping=torch.zeros(n))
        e_rows = e_all[c.mi]
        v = s_0[:, 1]
    params = list(net.g.parameters())
    opt = _adamw(params, st)
    clip_norm = st.get('clip_norm')
    t0 = time.perf_counter()
    bar = _bar(epochs, 'ude g_theta', progress)
    try:
        for epoch in range(epochs):
            opt.zero_grad(set_to_none=True)
            loss = ((r2_rest + net.g(v, e_rows)) / f_scale).pow(2).mean()
            loss.backward()
            if clip_norm is not None:
                nn.utils.clip_grad_norm_(params, float(clip_norm))
            opt.step()
            hist['loss'].append(float(loss.detach()))
            if epoch % log_every == 0:
                bar.set_postfix({'r2': f'{float(loss.detach()):.3g}'}, refresh=False)
            bar.update(1)
    finally:
        bar.close()
    for param in net.parameters():
        param.requires_grad_(True)
    hist['seconds'] = time.perf_counter() - t0
    hist['final_r2'] = hist['loss'][-1] if hist['loss'] else None
    with torch.no_grad():
        coeff = net.g.coefficient(e_all)
    hist['coefficients'] = coeff.tolist()
    hist['s'] = float(torch.exp(net.g.log_s.detach()))
    return hist


# ---------------------------------------------------------------------------------- entry point
def train_model(dataset: Dataset, method: str, train_cfg=None, seed: int = 0,
                collocation: str = 'paper', progress: bool = True) -> ContactModel:
    """Train one model on `dataset` (see the module docstring). Returns a ContactModel (.history)."""
    if method not in METHODS:
        raise ValueError(f'method must be one of {METHODS}, got {method!r}')
    if collocation not in COLLOCATIONS:
        raise ValueError(f'collocation must be one of {COLLOCATIONS}, got {collocation!r}')
    cfg = resolve_config(train_cfg)
    sched = cfg.get('schedule', {})
    log_every = max(1, int(cfg.get('log_every', 10)))
    t_start = time.perf_counter()
    with _torch_runtime(cfg, seed):
        prob = _Problem(dataset, method, cfg, collocation)
        net = ContactNet(cfg['architecture'], ude=(method == 'ude'))
        train_desc = prob.desc[prob.train_mats]
        mean, std = DescriptorNormalizer.statistics(train_desc)
        net.embedding.normalizer.mean.copy_(mean)
        net.embedding.normalizer.std.copy_(std)
        with torch.no_grad():
            net.log_amp.copy_(torch.log(prob.amp0 * net.amplitude_factor))
            net.k_ref.copy_(prob.k_ref)
        obj = _Objective(net, prob, method, cfg)
        physics = method in PHYSICS_METHODS
        penalty = method == 'pinn_penalty'
        net.train()
        history = {'method': method, 'collocation': collocation, 'seed': int(seed),
                   'n_train': len(prob.train), 'n_collocation': len(prob.coll) if physics else 0,
                   'threads': torch.get_num_threads()}
        if net.g is not None:
            net.g.requires_grad_(False)          # g_theta unused by stage 1
        history['stage1'] = _adam_stage(obj, sched.get('stage1', {}), 'stage1 data', False, False,
                                        progress, log_every, early_stopping=True, seed=seed)
        if net.g is not None:
            net.g.requires_grad_(True)
        net.log_amp.requires_grad_(False)        # data scaler frozen after stage 1
        history['stage2'] = _adam_stage(obj, sched.get('stage2', {}), 'stage2 physics' if physics
                                        else 'stage2 data', physics, penalty, progress, log_every,
                                        early_stopping=False, seed=seed + 1)
        history['stage3'] = _lbfgs_stage(obj, sched.get('stage3', {}), physics, penalty, progress)
        if method == 'ude':
            history['ude_g'] = _ude_g_stage(obj, sched.get('ude_g', {}), progress, log_every)
        net.log_amp.requires_grad_(False)
        net.eval()
        val = obj.val_loss()
        if physics:
            history['residual_weights'] = obj.weights.weights()
            history['residual_ratios'] = obj.weights.ratios
    history['val_loss'] = val
    stages = [k for k in ('stage1', 'stage2', 'stage3', 'ude_g') if k in history]
    history['stage_seconds'] = {k: round(float(history[k].get('seconds', 0.0)), 3) for k in stages}
    history['net_evaluations'] = int(sum(int(history[k].get('net_evaluations', 0)) for k in stages))
    history['seconds'] = time.perf_counter() - t_start
    scalers = {'loss_scale': prob.loss_scale.tolist(), 'mass': prob.mass}
    model = ContactModel(net, method, cfg, dataset.materials, history, dict(dataset.condition),
                         extra={'scalers': scalers})
    model.provenance = dict(dataset.source)
    summary = _summary(model)
    history['summary'] = summary
    if progress:
        print(summary, flush=True)
    else:
        log.info(summary)
    return model


def _summary(model: ContactModel) -> str:
    h = model.history
    parts = [f'trained {model.method} ({h["collocation"]}, seed {h["seed"]}) in {h["seconds"]:.1f}s:',
             f'stage1 {h["stage1"].get("epochs_run", 0)} ep'
             + (' (early stop)' if h['stage1'].get('stopped_early') else ''),
             f'stage2 {h["stage2"].get("epochs_run", 0)} ep',
             f'L-BFGS {h["stage3"].get("n_iter", 0)} it [{h["stage3"].get("stop_reason")}]']
    if h.get('val_loss') is not None:
        parts.append(f'val {h["val_loss"]:.4g}')
    if 'residual_weights' in h:
        w = h['residual_weights']
        parts.append('weights ' + '/'.join(f'{w[n]:.3g}' for n in RESIDUAL_NAMES))
    if 'ude_g' in h:
        parts.append(f'g-stage R2 {h["ude_g"].get("final_r2") or 0:.3g}')
    return ' '.join(parts)
