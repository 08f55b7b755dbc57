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
Batches); L-BFGS is always full batch. Physics batches evaluate the net once per distinct
(material, stamp) point (StencilPlan, runtime.stencil_dedup).

Determinism: torch.manual_seed(seed) + torch.use_deterministic_algorithms(True) during training;
bit-identical results need the same seed, the same torch build and the same thread count
(runtime.threads; CPU matmul reduction order depends on it).
"""
import logging
import time

import torch

from contact_estimator.data.protocol import Dataset
from contact_estimator.models.contact_model import ContactModel
from contact_estimator.models.networks import ContactNet, DescriptorNormalizer
from contact_estimator.models.residuals import RESIDUAL_NAMES
from contact_estimator.training.config import COLLOCATIONS, METHODS, PHYSICS_METHODS, resolve_config
from contact_estimator.training.objective import Objective, Problem
from contact_estimator.training.stages import adam_stage, lbfgs_stage, torch_runtime, ude_g_stage

log = logging.getLogger(__name__)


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
    with torch_runtime(cfg, seed):
        prob = Problem(dataset, method, cfg, collocation)
        net = ContactNet(cfg['architecture'], ude=(method == 'ude'))
        train_desc = prob.desc[prob.train_mats]
        mean, std = DescriptorNormalizer.statistics(train_desc)
        net.embedding.normalizer.mean.copy_(mean)
        net.embedding.normalizer.std.copy_(std)
        with torch.no_grad():
            net.log_amp.copy_(torch.log(prob.amp0 * net.amplitude_factor))
            net.k_ref.copy_(prob.k_ref)
        obj = Objective(net, prob, method, cfg)
        physics = method in PHYSICS_METHODS
        penalty = method == 'pinn_penalty'
        net.train()
        history = {'method': method, 'collocation': collocation, 'seed': int(seed),
                   'n_train': len(prob.train), 'n_collocation': len(prob.coll) if physics else 0,
                   'threads': torch.get_num_threads()}
        if net.g is not None:
            net.g.requires_grad_(False)          # g_theta unused by stage 1
        history['stage1'] = adam_stage(obj, sched.get('stage1', {}), 'stage1 data', False, False,
                                        progress, log_every, early_stopping=True, seed=seed)
        if net.g is not None:
            net.g.requires_grad_(True)
        net.log_amp.requires_grad_(False)        # data scaler frozen after stage 1
        history['stage2'] = adam_stage(obj, sched.get('stage2', {}), 'stage2 physics' if physics
                                        else 'stage2 data', physics, penalty, progress, log_every,
                                        early_stopping=False, seed=seed + 1)
        history['stage3'] = lbfgs_stage(obj, sched.get('stage3', {}), physics, penalty, progress)
        if method == 'ude':
            history['ude_g'] = ude_g_stage(obj, sched.get('ude_g', {}), progress, log_every)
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
    summary = summary_line(model)
    history['summary'] = summary
    if progress:
        print(summary, flush=True)
    else:
        log.info(summary)
    return model


def summary_line(model: ContactModel) -> str:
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
