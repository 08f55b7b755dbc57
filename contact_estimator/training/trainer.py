"""Training of the five model kinds with one three-stage schedule (ROS-free).

    train_model(dataset, method, train_cfg, seed, collocation='paper', progress=True,
                device='cpu', stage1=None) -> ContactModel
    train_stage1(dataset, train_cfg, seed, progress=True, device='cpu') -> Stage1Result
    hard_cone_from(pinn_model, dataset, train_cfg) -> ContactModel   (pinn_hard without training)

Methods: 'data' (MSE on the state channels), 'pinn' (+ adaptive-weighted R1..R3), 'pinn_penalty'
(+ friction-cone / negative-normal-force penalty), 'pinn_hard' (PINN whose friction cone holds by
construction: networks.cone_project), 'ude' (R2 with g_theta(v, e) in place of c_n v, then a
g-only stage on R2). Schedule (config/training.yaml `schedule`):
  stage 1  data only, AdamW, element-wise grad clipping, early stopping on val loss (best restored);
           the data scaler (output amplitudes) is trained here and frozen afterwards;
  stage 2  physics terms added (data-only models: the same stage without them), on the model's
           collocation or on schedule.stage2.collocation (stage2_collocation: a curriculum);
  stage 3  L-BFGS (strong-Wolfe) on the stage-2 objective with the residual weights frozen;
  ude_g    UDE only: state net, embedding and scaling net frozen, only g_theta trained on R2.
Adam stages run full batch, or in mini-batches of schedule.stage{1,2}.batch_size (at least
min_batches per epoch), drawn at random or as blocks of consecutive stamps (`batching`, see
Batches); L-BFGS is always full batch. Physics batches evaluate the net once per distinct
(material, stamp) point (StencilPlan, runtime.stencil_dedup).

Stage 1 is the same for every method and collocation of one (dataset, config, seed): the base net
(embedding, scaling, state net) is initialised and trained on the data alone; method heads come
after it (the UDE's g_theta, initialised from the RNG state right after the base net, and the hard
cone). `train_stage1` runs it once; `train_model(..., stage1=result)` continues from it and gives
bit-identical results to `train_model` without it (which runs the same `train_stage1` itself).

Determinism: torch.manual_seed(seed) + torch.use_deterministic_algorithms(True) during training;
bit-identical results need the same seed, the same torch build, the same device and the same
thread count (runtime.threads; CPU matmul reduction order depends on it).
"""
import copy
import hashlib
import json
import logging
import time
from dataclasses import dataclass, field
from typing import Dict, Optional

import numpy as np
import torch

from contact_estimator.config import config_hash
from contact_estimator.data.protocol import Dataset
from contact_estimator.models.contact_model import ContactModel
from contact_estimator.models.device import resolve_device
from contact_estimator.models.networks import ContactNet, DescriptorNormalizer
from contact_estimator.models.residuals import RESIDUAL_NAMES
from contact_estimator.training.config import (
    COLLOCATIONS,
    HARD_CONE_METHODS,
    METHODS,
    PHYSICS_METHODS,
    resolve_config,
)
from contact_estimator.training.objective import Objective, Problem
from contact_estimator.training.stages import (
    adam_stage,
    lbfgs_class,
    lbfgs_stage,
    torch_runtime,
    ude_g_stage,
)

log = logging.getLogger(__name__)


# ---------------------------------------------------------------------------------- stage 1
@dataclass
class Stage1Result:
    """The trained base net of stage 1, shareable by every method and collocation of one
    (dataset, config, seed). Plain tensors and dicts only: picklable (Ray, multiprocessing)."""
    key: str                               # stage1_key(dataset, cfg, seed)
    state_dict: Dict[str, torch.Tensor]    # base net weights after stage 1 (CPU tensors)
    rng_state: torch.Tensor                # torch CPU RNG right after the base net's init
    history: dict                          # the stage-1 history (loss, val, best_epoch, seconds)
    seed: int
    threads: int                           # torch threads it ran with (numbers depend on it)
    device: str                            # device type it ran on
    info: dict = field(default_factory=dict)


def _digest(*arrays) -> str:
    h = hashlib.sha256()
    for a in arrays:
        a = np.ascontiguousarray(a)
        h.update(str((a.dtype.str, a.shape)).encode())
        h.update(a.tobytes())
    return h.hexdigest()


def stage1_key(dataset: Dataset, cfg: dict, seed: int) -> str:
    """What stage 1 depends on: training and validation rows, material descriptors, the
    architecture, the contrastive loss, schedule.stage1, runtime.deterministic and the seed."""
    rows = [dataset.train, dataset.val]
    data = _digest(np.array([m.descriptor() for m in dataset.materials]),
                   *[np.asarray(getattr(r, k)) for r in rows
                     for k in ('material_index', 't', 'y')])
    parts = {'architecture': cfg.get('architecture'),
             'contrastive': cfg.get('loss', {}).get('contrastive'),
             'stage1': cfg.get('schedule', {}).get('stage1'),
             'deterministic': cfg.get('runtime', {}).get('deterministic', True),
             'seed': int(seed), 'data': data, 'materials': [m.name for m in dataset.materials]}
    return hashlib.sha256(json.dumps(parts, sort_keys=True, default=str).encode()).hexdigest()[:16]


def _base_net(prob: Problem, cfg: dict) -> ContactNet:
    """The base net (no method heads), initialised from the torch RNG, with the descriptor
    statistics, initial data scaler and stiffness reference of the training materials."""
    net = ContactNet(cfg['architecture'])
    mean, std = DescriptorNormalizer.statistics(prob.desc[prob.train_mats].cpu())
    net.embedding.normalizer.mean.copy_(mean)
    net.embedding.normalizer.std.copy_(std)
    with torch.no_grad():
        net.log_amp.copy_(torch.log(prob.amp0.cpu() * net.amplitude_factor))
        net.k_ref.copy_(prob.k_ref.cpu())
    return net


def _run_stage1(dataset: Dataset, cfg: dict, seed: int, progress: bool,
                dev: torch.device) -> Stage1Result:
    """Stage 1 inside an active torch_runtime(cfg, seed)."""
    prob = Problem(dataset, 'data', cfg, 'paper', dev)
    net = _base_net(prob, cfg)
    rng = torch.get_rng_state()
    net.to(dev).train()
    obj = Objective(net, prob, 'data', cfg)
    log_every = max(1, int(cfg.get('log_every', 10)))
    hist = adam_stage(obj, cfg.get('schedule', {}).get('stage1', {}), 'stage1 data', False, False,
                      progress, log_every, early_stopping=True, seed=seed)
    hist['net_evaluations'] = int(hist.get('net_evaluations', 0))
    return Stage1Result(key=stage1_key(dataset, cfg, seed),
                        state_dict={k: v.detach().cpu().clone() for k, v in net.state_dict().items()},
                        rng_state=rng, history=hist, seed=int(seed),
                        threads=torch.get_num_threads(), device=dev.type)


def train_stage1(dataset: Dataset, train_cfg=None, seed: int = 0, progress: bool = True,
                 device='cpu') -> Stage1Result:
    """Stage 1 (data only) of `train_model`, once for every method and collocation of this
    (dataset, config, seed): pass the result as `train_model(..., stage1=result)`."""
    cfg = resolve_config(train_cfg)
    lbfgs_class(cfg['schedule'].get('stage3') or {})     # the config's stage 3 is checked too
    dev = resolve_device(device)
    with torch_runtime(cfg, seed):
        return _run_stage1(dataset, cfg, seed, progress, dev)


def _check_stage1(s1: Stage1Result, dataset: Dataset, cfg: dict, seed: int, dev: torch.device):
    if not isinstance(s1, Stage1Result):
        raise ValueError(f'stage1 must be a Stage1Result (from train_stage1), got {type(s1).__name__}')
    if s1.seed != int(seed):
        raise ValueError(f'stage1 result is of seed {s1.seed}, this model has seed {seed}')
    key = stage1_key(dataset, cfg, seed)
    if s1.key != key:
        raise ValueError(f'stage1 result (key {s1.key}) was trained on other data or with another '
                         f'stage-1 config than this model (key {key}): architecture, '
                         'loss.contrastive, schedule.stage1, runtime.deterministic and the rows '
                         'must be the same')
    if s1.threads != torch.get_num_threads() or s1.device != dev.type:
        raise ValueError(f'stage1 result ran with {s1.threads} thread(s) on {s1.device}; this run '
                         f'has {torch.get_num_threads()} on {dev.type}: the numbers would differ')


# ---------------------------------------------------------------------------------- entry point
def train_model(dataset: Dataset, method: str, train_cfg=None, seed: int = 0,
                collocation: str = 'paper', progress: bool = True, device='cpu',
                stage1: Optional[Stage1Result] = None) -> ContactModel:
    """Train one model on `dataset` (see the module docstring); `device` 'cpu' (default) or
    'cuda[:N]'; `stage1` a train_stage1 result of the same (dataset, config, seed) to continue
    from instead of running stage 1. Returns a ContactModel (on the CPU; .history)."""
    if method not in METHODS:
        raise ValueError(f'method must be one of {METHODS}, got {method!r}')
    if collocation not in COLLOCATIONS:
        raise ValueError(f'collocation must be one of {COLLOCATIONS}, got {collocation!r}')
    cfg = resolve_config(train_cfg)
    lbfgs_class(cfg['schedule'].get('stage3') or {})     # a bad direction fails before stage 1
    coll2 = stage2_collocation(cfg, collocation)
    dev = resolve_device(device)
    t_start = time.perf_counter()
    with torch_runtime(cfg, seed):
        shared = stage1 is not None
        if shared:
            _check_stage1(stage1, dataset, cfg, seed, dev)
        else:
            stage1 = _run_stage1(dataset, cfg, seed, progress, dev)
        prob = Problem(dataset, method, cfg, collocation, dev)
        probs = (prob if coll2 == collocation else Problem(dataset, method, cfg, coll2, dev), prob)
        net, obj, history = _continue(stage1, probs, method, cfg, seed, progress, dev)
        history.update(collocation=collocation, stage1_shared=shared, device=str(dev))
    _finish_history(history, shared, t_start)
    scalers = {'loss_scale': prob.loss_scale.cpu().tolist(), 'mass': prob.mass}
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


def stage2_collocation(cfg: dict, collocation: str) -> str:
    """The collocation of stage 2's physics batches: schedule.stage2.collocation, or the model's
    own (null). Stage 3 (and ude_g) always run on the model's collocation, so `paper` here with a
    dense-collocation model is a curriculum: the Adam stage on the training stamps, L-BFGS on
    every stamp. A ValueError names the key before stage 1."""
    coll2 = (cfg.get('schedule', {}).get('stage2') or {}).get('collocation')
    if coll2 is None:
        return collocation
    if coll2 not in COLLOCATIONS:
        raise ValueError(f'schedule.stage2.collocation {coll2!r}: expected null or one of '
                         f'{list(COLLOCATIONS)}')
    return coll2


def _continue(stage1: Stage1Result, probs, method: str, cfg: dict, seed: int,
              progress: bool, dev: torch.device):
    """Stages 2, 3 (and ude_g) from a stage-1 result; probs = (stage 2's problem, the model's
    problem: stage 3 and ude_g); the net comes back on the CPU."""
    prob2, prob = probs
    sched = cfg.get('schedule', {})
    log_every = max(1, int(cfg.get('log_every', 10)))
    net = ContactNet(cfg['architecture'])
    net.load_state_dict(stage1.state_dict)
    torch.set_rng_state(stage1.rng_state)            # the RNG right after the base net's init
    if method == 'ude':
        net.attach_ude()
    hard = method in HARD_CONE_METHODS
    net.hard_cone = hard and cone_training(cfg) == 'through'
    net.log_amp.requires_grad_(False)                # data scaler frozen after stage 1
    net.to(dev).train()
    obj = Objective(net, prob2, method, cfg)
    physics = method in PHYSICS_METHODS
    penalty = method == 'pinn_penalty'
    history = {'method': method, 'seed': int(seed), 'n_train': len(prob.train),
               'n_collocation': len(prob.coll) if physics else 0,
               'threads': torch.get_num_threads(), 'stage1': copy.deepcopy(stage1.history)}
    history['stage2'] = adam_stage(obj, sched.get('stage2', {}), 'stage2 physics' if physics
                                   else 'stage2 data', physics, penalty, progress, log_every,
                                   early_stopping=False, seed=seed + 1)
    if physics:
        history['stage2']['collocation'] = 'paper' if prob2.coll_is_train else 'dense'
    obj.set_problem(prob)
    history['stage3'] = lbfgs_stage(obj, sched.get('stage3', {}), physics, penalty, progress)
    if method == 'ude':
        history['ude_g'] = ude_g_stage(obj, sched.get('ude_g', {}), progress, log_every)
    net.log_amp.requires_grad_(False)
    net.hard_cone = hard                             # the model as delivered: cone at the output
    net.eval()
    history['val_loss'] = obj.val_loss()
    if physics:
        history['residual_weights'] = obj.weights.weights()
        history['residual_ratios'] = obj.weights.ratios
    return net.to('cpu'), obj, history


CONE_TRAINING = ('output', 'through')


def hard_cone_from(pinn: ContactModel, dataset: Dataset, train_cfg=None) -> ContactModel:
    """The 'pinn_hard' model of a trained 'pinn' under architecture.output.cone_training 'output'
    (the default), without training: that method trains exactly as the PINN (the same weights, bit
    for bit: test_hard_cone), so only the delivered output differs (the cone projection) and with
    it the validation loss. `dataset` and `train_cfg`: those the PINN was trained with (checked by
    config hash). The study derives its pinn_hard cells this way instead of training the PINN twice."""
    cfg = resolve_config(train_cfg)
    if pinn.method != 'pinn':
        raise ValueError(f'hard_cone_from: needs a trained pinn, got method {pinn.method!r}')
    if cone_training(cfg) != 'output':
        raise ValueError("hard_cone_from: cone_training 'through' trains other weights than the PINN; "
                         "train pinn_hard itself")
    if config_hash(pinn.config) != config_hash(cfg):
        raise ValueError('hard_cone_from: the PINN was trained with another training config')
    history = copy.deepcopy(pinn.history)
    with torch_runtime(cfg, int(history.get('seed', 0))):
        net = ContactNet(cfg['architecture'], hard_cone=True)
        net.load_state_dict(pinn.net.state_dict(), strict=True)
        net.eval()
        obj = Objective(net, Problem(dataset, 'pinn_hard', cfg, history.get('collocation', 'paper')),
                        'pinn_hard', cfg)
        history['val_loss'] = obj.val_loss()
    history.update(method='pinn_hard', derived_from='pinn')
    model = ContactModel(net, 'pinn_hard', cfg, dataset.materials, history, dict(dataset.condition),
                         extra=copy.deepcopy(pinn.extra))
    model.provenance = dict(pinn.provenance)
    history['summary'] = summary_line(model) + ' (derived from the pinn: same weights, cone at the output)'
    return model


def cone_training(cfg: dict) -> str:
    """architecture.output.cone_training of a hard-cone method: 'output' (trained as the PINN,
    the cone projects the delivered model's output) or 'through' (every loss term of stages 2-3
    sees the projected state)."""
    mode = cfg.get('architecture', {}).get('output', {}).get('cone_training', 'output')
    if mode not in CONE_TRAINING:
        raise ValueError(f'architecture.output.cone_training must be one of {CONE_TRAINING}, '
                         f'got {mode!r}')
    return mode


def _finish_history(history: dict, shared: bool, t_start: float):
    """Stage seconds and net evaluations of this call (a shared stage 1 counts 0 here; its own
    seconds stay in history['stage1']['seconds'])."""
    stages = [k for k in ('stage1', 'stage2', 'stage3', 'ude_g') if k in history]
    secs = {k: round(float(history[k].get('seconds', 0.0)), 3) for k in stages}
    evals = {k: int(history[k].get('net_evaluations', 0)) for k in stages}
    if shared:
        secs['stage1'], evals['stage1'] = 0.0, 0
    history['stage_seconds'] = secs
    history['net_evaluations'] = int(sum(evals.values()))
    history['seconds'] = time.perf_counter() - t_start


def summary_line(model: ContactModel) -> str:
    h = model.history
    parts = [f'trained {model.method} ({h["collocation"]}, seed {h["seed"]}) in {h["seconds"]:.1f}s:',
             f'stage1 {h["stage1"].get("epochs_run", 0)} ep'
             + (' (early stop)' if h['stage1'].get('stopped_early') else '')
             + (' (shared)' if h.get('stage1_shared') else ''),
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
