"""Training stages: the Adam stages, L-BFGS and the UDE g-only stage, with one optimiser factory."""
import copy
import logging
import math
import time
from contextlib import contextmanager

import torch
from torch import nn


from contact_estimator.physics.lugre import lugre_residuals
from contact_estimator.training.batches import Batches
from contact_estimator.training.lbfgs import CompactLBFGS
from contact_estimator.training.objective import Objective

log = logging.getLogger(__name__)

# schedule.stage3.direction: how L-BFGS applies its curvature history
LBFGS_DIRECTIONS = {'two_loop': torch.optim.LBFGS, 'compact': CompactLBFGS}
# schedule.stage3.history_size when the key is absent (config/training.yaml always sets it)
HISTORY_SIZE = 50


def lbfgs_class(st: dict):
    """The L-BFGS optimiser of a stage-3 config (schedule.stage3.direction), or a ValueError that
    names the key (train_model checks it before stage 1, not hours later at stage 3): the
    direction, history_size (>= 1 curvature pair) and restarts (>= 0)."""
    direction = st.get('direction', 'two_loop')
    if direction not in LBFGS_DIRECTIONS:
        raise ValueError(f'schedule.stage3.direction {direction!r}: expected one of '
                         f'{sorted(LBFGS_DIRECTIONS)}')
    restarts = st.get('restarts')                   # null: none, as stage 3 reads it
    for key, value, least in (('history_size', st.get('history_size', HISTORY_SIZE), 1),
                              ('restarts', 0 if restarts is None else restarts, 0)):
        if isinstance(value, bool) or not isinstance(value, int) or value < least:
            raise ValueError(f'schedule.stage3.{key} {value!r}: expected an integer >= {least}')
    return LBFGS_DIRECTIONS[direction]


@contextmanager
def torch_runtime(cfg: dict, seed: int):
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


def floats(d):
    return {k: float(v.detach()) if torch.is_tensor(v) else float(v) for k, v in d.items()}


def progress_bar(total, desc, progress):
    from tqdm import tqdm
    # disable=None: tqdm draws only on a TTY (steady logs otherwise)
    return tqdm(total=total, desc=desc, disable=None if progress else True, leave=False,
                dynamic_ncols=True, mininterval=0.5)


def trainable(net):
    return [p for p in net.parameters() if p.requires_grad]


def adamw(params, st: dict) -> torch.optim.AdamW:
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


class EarlyStopping:
    """Best-validation tracking of an Adam stage (best weights restored at the end).

    An epoch improves when val < best * (1 - min_delta); the stage stops after `patience` epochs
    without improvement, but never before epoch `min_epochs`. (patience 0/null: no early stopping
    and no best-weight restore: the stage's last weights are kept.)
    """

    def __init__(self, st: dict):
        self.patience = int(st.get('patience', 0) or 0)
        self.min_epochs = int(st.get('min_epochs', 0) or 0)
        self.min_delta = float(st.get('min_delta', 0.0) or 0.0)
        self.best, self.best_state, self.best_epoch, self.bad = math.inf, None, -1, 0

    def update(self, epoch: int, val: float, net) -> bool:
        """Record epoch's val loss; True when the stage should stop."""
        if val < self.best * (1.0 - self.min_delta):
            self.best, self.best_epoch, self.bad = val, epoch, 0
            self.best_state = copy.deepcopy(net.state_dict())
        else:
            if val < self.best:            # better, but not by min_delta: keep these weights
                self.best, self.best_epoch = val, epoch
                self.best_state = copy.deepcopy(net.state_dict())
            self.bad += 1
        return self.bad >= self.patience and epoch + 1 >= self.min_epochs


def _adam_step(obj: Objective, opt, params, clip, flags, batch, split: dict, failure: str) -> dict:
    """One mini-batch step (flags: physics, penalty); adds the seconds of the objective (loss
    terms + backward) and of the optimiser (clip + step) to `split`."""
    physics, penalty = flags
    ta = time.perf_counter()
    opt.zero_grad(set_to_none=True)
    terms = obj.terms(physics, penalty, update_weights=physics, batch=batch)
    loss = terms['total']
    if not torch.isfinite(loss):
        raise FloatingPointError(f'{failure}: {floats(terms)}')
    loss.backward()
    tb = time.perf_counter()
    if clip is not None:
        nn.utils.clip_grad_value_(params, float(clip))
    opt.step()
    split['objective_s'] += tb - ta
    split['optimizer_s'] += time.perf_counter() - tb
    return terms


def adam_stage(obj: Objective, st: dict, name: str, physics: bool, penalty: bool,
                progress: bool, log_every: int, early_stopping: bool, seed: int = 0) -> dict:
    net = obj.net
    params = trainable(net)
    epochs = int(st.get('epochs', 0))
    hist = {'epochs': epochs, 'epochs_run': 0, 'loss': [], 'val': [], 'components': {},
            'weights_trace': [], 'stopped_early': False}
    if epochs <= 0 or not params:
        return hist
    opt = adamw(params, st)
    clip = st.get('clip_value')
    batches = Batches(obj.p, st.get('batch_size'), seed, min_batches=st.get('min_batches', 1),
                      mode=st.get('batching', 'random'), block_length=st.get('block_length', 8),
                      physics=physics)
    stopper = EarlyStopping(st) if early_stopping and int(st.get('patience', 0) or 0) > 0 else None
    warmup = int(st.get('physics_warmup', 0) or 0) if physics else 0
    evals0 = obj.n_evals
    # where the stage's time goes (bench stage_overhead): the objective (loss terms + backward),
    # the optimiser (clip + step), validation / early stopping; the rest is the loop's bookkeeping
    split = {'objective_s': 0.0, 'optimizer_s': 0.0, 'validation_s': 0.0}
    clock = time.perf_counter
    t0 = clock()
    bar = progress_bar(epochs, name, progress)
    try:
        for epoch in range(epochs):
            sums, n_steps = {}, 0
            obj.phys_ramp = min(1.0, (epoch + 1) / warmup) if warmup else 1.0
            for batch in batches.epoch():
                n_steps += 1
                terms = _adam_step(obj, opt, params, clip, (physics, penalty), batch, split,
                                   f'{name}: non-finite loss at epoch {epoch}')
                for key, value in terms.items():
                    sums[key] = sums.get(key, 0.0) + float(value.detach())
            sums = {key: value / n_steps for key, value in sums.items()}
            terms = sums
            hist['loss'].append(sums['total'])
            for key, value in sums.items():
                if key != 'total':
                    hist['components'].setdefault(key, []).append(value)
            tv = clock()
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
            stop = stopper is not None and val is not None and stopper.update(epoch, val, net) \
                and epoch + 1 < epochs
            split['validation_s'] += clock() - tv
            if stop:
                hist['stopped_early'] = True
                break
    finally:
        bar.close()
        obj.phys_ramp = 1.0
    if stopper is not None and stopper.best_state is not None:
        net.load_state_dict(stopper.best_state)
        hist['best_epoch'], hist['best_val'] = stopper.best_epoch, stopper.best
    hist['seconds'] = clock() - t0
    hist.update(split)
    hist['net_evaluations'] = obj.n_evals - evals0
    hist['final'] = floats({k: v for k, v in obj.terms(physics, penalty).items()}) if params else {}
    if physics:
        hist['weights'] = obj.weights.weights()
    return hist


def _lbfgs_stop_reason(diverged, grad_max, tol_grad, n_iter, max_iter, func_evals, max_eval,
                       tol_change, restarts) -> str:
    if diverged:
        reason = 'diverged (non-finite or higher loss): pre-L-BFGS weights restored'
    elif grad_max <= tol_grad:
        reason = f'gradient tolerance (max |grad| {grad_max:.3g} <= {tol_grad:g})'
    elif n_iter >= max_iter:
        reason = f'max_iter ({max_iter}) reached'
    elif func_evals >= max_eval:
        reason = f'max_eval ({max_eval}) reached'
    else:
        reason = f'loss/step change below tolerance_change {tol_change:g}'
    return reason + (f' after {restarts} restart(s)' if restarts > 0 else '')


def _lbfgs_closure(obj: Objective, params, flags, evals: dict, bar):
    """The L-BFGS closure of the objective (flags: physics, penalty) over `params` (the
    optimiser's: their gradients are cleared as its zero_grad(set_to_none=True) would): counts the
    evaluations in `evals` and adds the seconds spent in it (loss terms + backward) to
    evals['objective_s']."""
    physics, penalty = flags

    def closure():
        t_in = time.perf_counter()
        try:
            for p in params:
                p.grad = None
            loss = obj.terms(physics, penalty)['total']
            if not torch.isfinite(loss):
                evals['nonfinite'] = True
                # a huge finite value makes the line search back off instead of propagating NaN
                return loss.detach().new_tensor(1e30).requires_grad_()
            loss.backward()
            evals['n'] += 1
            evals['last'] = float(loss.detach())
            if evals['n'] % 5 == 0:
                bar.set_postfix({'loss': f'{evals["last"]:.4g}'}, refresh=False)
            bar.update(1)
            return loss
        finally:
            evals['objective_s'] += time.perf_counter() - t_in
    return closure


def lbfgs_stage(obj: Objective, st: dict, physics: bool, penalty: bool, progress: bool) -> dict:
    net = obj.net
    params = trainable(net)
    max_iter = int(st.get('max_iter', 0))
    hist = {'max_iter': max_iter}
    if max_iter <= 0 or not params:
        hist['stop_reason'] = 'skipped'
        return hist
    tol_grad = float(st.get('tolerance_grad', 1e-6))
    tol_change = float(st.get('tolerance_change', 1e-9))
    max_eval = int(st.get('max_eval', int(max_iter * 1.25)))
    restarts = int(st.get('restarts', 0) or 0)
    lbfgs = lbfgs_class(st)

    def optimiser(iters, evals_left):
        return lbfgs(
            params, lr=float(st.get('lr', 1.0)), max_iter=iters, max_eval=evals_left,
            tolerance_grad=tol_grad, tolerance_change=tol_change,
            history_size=int(st.get('history_size', HISTORY_SIZE)),
            line_search_fn=st.get('line_search', 'strong_wolfe'))
    backup = copy.deepcopy(net.state_dict())
    bar = progress_bar(max_eval, 'stage3 L-BFGS', progress)
    evals = {'n': 0, 'last': math.nan, 'nonfinite': False, 'objective_s': 0.0}
    closure = _lbfgs_closure(obj, params, (physics, penalty), evals, bar)

    t0 = time.perf_counter()
    with torch.no_grad():
        before = float(obj.terms(physics, penalty)['total'])
    evals0 = obj.n_evals
    n_iter = func_evals = 0
    direction_s = None
    rounds = []
    try:
        # a round stops on tolerance_change when a line search stalls at float32 resolution; a
        # restart (fresh curvature history) goes on while iterations are left (`restarts`)
        for _ in range(restarts + 1):
            opt = optimiser(max_iter - n_iter, max_eval - func_evals)
            start = rounds[-1]['loss'] if rounds else before
            opt.step(closure)
            state = opt.state[opt._params[0]]
            it, fe = int(state.get('n_iter', 0)), int(state.get('func_evals', 0))
            if 'direction_s' in state:      # CompactLBFGS times its directions
                direction_s = (direction_s or 0.0) + float(state['direction_s'])
            n_iter, func_evals = n_iter + it, func_evals + fe
            with torch.no_grad():     # at the accepted step (the last evaluation may be a trial)
                loss = float(obj.terms(physics, penalty)['total'])
            rounds.append({'n_iter': it, 'loss': loss})
            if n_iter >= max_iter or func_evals >= max_eval or it <= 1 \
                    or not loss < start or evals['nonfinite']:
                break
    finally:
        bar.close()
    with torch.no_grad():
        after_terms = floats(obj.terms(physics, penalty))
    grads = [p.grad.abs().max() for p in params if p.grad is not None]
    grad_max = float(max(grads)) if grads else 0.0
    diverged = not math.isfinite(after_terms['total']) or after_terms['total'] > before
    if diverged:
        net.load_state_dict(backup)
    reason = _lbfgs_stop_reason(diverged, grad_max, tol_grad, n_iter, max_iter, func_evals,
                                max_eval, tol_change, len(rounds) - 1)
    hist.update(stop_reason=reason, n_iter=n_iter, func_evals=func_evals, loss_before=before,
                loss_after=after_terms['total'], final=after_terms, grad_max=grad_max,
                nonfinite_evals=evals['nonfinite'], seconds=time.perf_counter() - t0,
                objective_s=evals['objective_s'],
                net_evaluations=obj.n_evals - evals0, rounds=rounds)
    if direction_s is not None:
        hist['direction_s'] = direction_s
    log.info('L-BFGS stopped: %s (%d iterations, %d evaluations, loss %.4g -> %.4g)',
             reason, n_iter, func_evals, before, after_terms['total'])
    return hist


def ude_g_stage(obj: Objective, st: dict, progress: bool, log_every: int) -> dict:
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
        mt = obj.material_terms()
        e_all, scale_all = mt[0], mt[1]
        h = p.stencil(c)
        t3 = torch.cat([c.t - h, c.t, c.t + h])
        y_all = obj.predict(mt, c.mi.repeat(3), t3)
        s_minus, s_0, s_plus = y_all[:n], y_all[n:2 * n], y_all[2 * n:]
        k = p.k[c.mi]
        f_scale = k * scale_all[c.mi, 0]
        # R2 without the damping term: m dv/dt + k delta - F_ext
        _, r2_rest, _ = lugre_residuals(s_minus, s_0, s_plus, h, k, None, p.v_s[c.mi], p.mass,
                                        c.f_ext, damping=torch.zeros(n, device=p.device))
        e_rows = e_all[c.mi]
        v = s_0[:, 1]
    params = list(net.g.parameters())
    opt = adamw(params, st)
    clip_norm = st.get('clip_norm')
    t0 = time.perf_counter()
    bar = progress_bar(epochs, 'ude g_theta', progress)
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
