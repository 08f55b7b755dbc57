"""training.stages: the early-stopping rule, the physics-weight warm-up, the device argument, the
stage-2 collocation curriculum, the UDE g stage's onset stencil."""
import pytest
import torch

from contact_estimator.data.protocol import build_dataset
from contact_estimator.training.config import training_config
from contact_estimator.models.device import resolve_device
from contact_estimator.training.stages import EarlyStopping
from contact_estimator.training.trainer import train_model


class _Net(torch.nn.Module):
    def __init__(self):
        super().__init__()
        self.w = torch.nn.Parameter(torch.zeros(1))


def _run(stopper, vals):
    """Feed a validation curve; the epoch at which the rule stops (None: ran through)."""
    net = _Net()
    for epoch, val in enumerate(vals):
        net.w.data.fill_(float(epoch))
        if stopper.update(epoch, val, net):
            return epoch
    return None


def test_early_stopping_patience_min_epochs_and_min_delta():
    plateau = [1.0, 0.9, 0.8] + [0.8] * 20
    assert _run(EarlyStopping({'patience': 5}), plateau) == 2 + 5
    # never before min_epochs
    assert _run(EarlyStopping({'patience': 5, 'min_epochs': 15}), plateau) == 14
    # tiny improvements do not reset the patience with min_delta, but the best weights follow them
    creep = [1.0 - 1e-4 * i for i in range(30)]
    assert _run(EarlyStopping({'patience': 5}), creep) is None
    s = EarlyStopping({'patience': 5, 'min_delta': 0.01})
    assert _run(s, creep) == 5
    assert s.best_epoch == 5 and float(s.best_state['w']) == 5.0


def test_physics_warmup_ramps_the_physics_weight(small):
    """With physics_warmup the stage-2 physics terms enter with weight ramp * weight: the logged
    total loss of the first epoch is data + contrastive + (1 / warmup) of the physics."""
    data, dcfg = small
    ds = build_dataset(data, 'sparse', 0.01, 'interp', seed=0, dataset_cfg=dcfg)

    def stage2(warmup):
        cfg = training_config('quick', overrides={'schedule': {
            'stage1': {'epochs': 3}, 'stage2': {'epochs': 2, 'physics_warmup': warmup},
            'stage3': {'max_iter': 0}}})
        return train_model(ds, 'pinn', cfg, seed=0, progress=False).history['stage2'], cfg

    h0, cfg = stage2(0)
    h4, _ = stage2(4)
    weight = cfg['loss']['physics']['weight']
    c0, c4 = h0['components'], h4['components']
    w = h4['weights_trace'][0]
    physics = sum(w[n] * c4[n][0] for n in ('r1', 'r2', 'r3')) * weight
    rest = c4['data'][0] + cfg['loss']['contrastive']['weight'] * c4['contrastive'][0]
    assert h4['loss'][0] == pytest.approx(rest + physics / 4, rel=1e-5)
    # first epoch: same weights as without warm-up (one full-batch step before the log differs)
    assert c4['data'][0] == pytest.approx(c0['data'][0], rel=1e-6)
    assert h0['loss'][0] > h4['loss'][0]


def test_resolve_device():
    assert resolve_device('cpu') == torch.device('cpu')
    assert resolve_device(None) == torch.device('cpu')
    assert resolve_device(torch.device('cpu')) == torch.device('cpu')
    for bad in ('gpu', 'meta', 'cuda:x', 3.5):
        with pytest.raises(ValueError, match='device'):
            resolve_device(bad)
    if not torch.cuda.is_available():
        with pytest.raises(ValueError, match=r'torch.cuda.is_available\(\) is False'):
            resolve_device('cuda')
    else:
        assert resolve_device('cuda').type == 'cuda'


def test_stage2_collocation_curriculum(small):
    """schedule.stage2.collocation `paper` with a dense-collocation model: stage 2 is the paper
    collocation's stage 2 (the same batches and losses, bit for bit), stage 3 runs on the dense
    collocation (its L-BFGS starts from the dense objective at those weights, not the paper one);
    null is the model's own collocation; another value is refused before stage 1."""
    data, dcfg = small
    ds = build_dataset(data, 'sparse', 0.01, 'interp', seed=0, dataset_cfg=dcfg)

    def run(collocation, stage2_collocation):
        cfg = training_config('quick', overrides={'schedule': {
            'stage1': {'epochs': 3}, 'stage2': {'epochs': 3, 'collocation': stage2_collocation},
            'stage3': {'max_iter': 4}}})
        return train_model(ds, 'pinn', cfg, seed=0, collocation=collocation,
                           progress=False).history

    paper, dense, curriculum = run('paper', None), run('dense', None), run('dense', 'paper')
    assert paper['stage2']['collocation'] == 'paper' and dense['stage2']['collocation'] == 'dense'
    assert curriculum['stage2']['collocation'] == 'paper'
    assert curriculum['stage2']['loss'] == paper['stage2']['loss']
    assert curriculum['stage2']['loss'] != dense['stage2']['loss']
    assert curriculum['n_collocation'] == dense['n_collocation'] > paper['n_collocation']
    # stage 3 evaluates the dense objective at the stage-2 weights of the paper run
    assert curriculum['stage3']['loss_before'] != pytest.approx(paper['stage3']['loss_before'],
                                                                rel=1e-4)
    # the net points per objective evaluation (the L-BFGS closures + the loss before and after):
    # stage 2 the paper collocation's, stage 3 the dense collocation's
    assert curriculum['stage2']['net_evaluations'] == paper['stage2']['net_evaluations']

    def per_eval(h):
        return h['stage3']['net_evaluations'] / (h['stage3']['func_evals'] + 2)
    assert per_eval(curriculum) == per_eval(dense) > 3 * per_eval(paper)
    with pytest.raises(ValueError, match='schedule.stage2.collocation'):
        run('dense', 'everywhere')


def test_ude_g_stage_takes_the_onset_step(small, monkeypatch):
    """The UDE's g_theta stage differences R2 with the onset stencil (loss.physics.onset_until /
    onset_dt) as the objective does: the net is evaluated at t -/+ h with h = onset_dt on the
    rows before onset_until and dt after, and R2 is differenced with that h (the real functions,
    wrapped to record their arguments; lugre_residuals' per-row step is tested against a hand
    oracle in test_lugre_residuals). The untrained net is too smooth for the loss itself to
    tell 2 ms from 10 ms."""
    from contact_estimator.models.networks import ContactNet
    from contact_estimator.training import stages
    from contact_estimator.training.objective import Objective, Problem
    data, dcfg = small
    ds = build_dataset(data, 'dense', 0.01, 'interp', seed=0, dataset_cfg=dcfg)
    seen = {}
    real_residuals = stages.lugre_residuals

    def residuals(*args, **kw):
        seen['dt'] = args[3]
        return real_residuals(*args, **kw)
    monkeypatch.setattr(stages, 'lugre_residuals', residuals)
    for until, want in ((0.1, 0.002), (0.0, 0.01)):
        cfg = training_config('quick', overrides={'loss': {'physics': {'onset_until': until,
                                                                       'onset_dt': 0.002}}})
        prob = Problem(ds, 'ude', cfg, 'dense')
        obj = Objective(ContactNet(cfg['architecture'], ude=True), prob, 'ude', cfg)
        real_predict = obj.predict

        def predict(mt, mi, t, real_predict=real_predict):
            seen['t'] = t.clone()
            return real_predict(mt, mi, t)
        obj.predict = predict
        stages.ude_g_stage(obj, {'epochs': 1, 'lr': 1e-3}, False, 1)
        c = prob.coll
        h = torch.where(c.t < until, want, 0.01)
        assert int((h == 0.002).sum()) == (10 * len(set(c.mi.tolist())) if until else 0)
        assert torch.equal(seen['t'], torch.cat([c.t - h, c.t, c.t + h]))
        assert torch.equal(torch.as_tensor(seen['dt']).expand_as(h), h)
