"""training.stages: the early-stopping rule, the physics-weight warm-up, the device argument."""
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
