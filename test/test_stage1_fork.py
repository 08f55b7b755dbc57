"""training.trainer.train_stage1: one stage 1 shared by every method and collocation of a
(dataset, config, seed); the forked models are bit-identical to the unforked ones."""
import pickle

import numpy as np
import pytest
import torch

from contact_estimator.data.protocol import build_dataset
from contact_estimator.training.config import training_config
from contact_estimator.training.trainer import Stage1Result, train_model, train_stage1

SHORT = {'schedule': {'stage1': {'epochs': 25}, 'stage2': {'epochs': 15},
                      'stage3': {'max_iter': 8}, 'ude_g': {'epochs': 10}}}


@pytest.fixture(scope='module')
def setting(small):
    data, dcfg = small
    ds = build_dataset(data, 'sparse', 0.01, 'interp', seed=2, dataset_cfg=dcfg)
    return ds, training_config('quick', overrides=SHORT)


def _same(a, b, t):
    for mat in a.materials:
        np.testing.assert_array_equal(a.predict(mat, t).state(), b.predict(mat, t).state())
    sa, sb = a.net.state_dict(), b.net.state_dict()
    assert sa.keys() == sb.keys()
    for k in sa:
        assert torch.equal(sa[k], sb[k]), k


@pytest.mark.parametrize('method,collocation', [('data', 'paper'), ('pinn', 'dense'),
                                                ('pinn_hard', 'paper'), ('ude', 'dense')])
def test_forked_models_are_bit_identical(setting, method, collocation):
    ds, cfg = setting
    s1 = train_stage1(ds, cfg, seed=2, progress=False)
    s1 = pickle.loads(pickle.dumps(s1))              # it travels to workers (Ray, spawn)
    forked = train_model(ds, method, cfg, seed=2, collocation=collocation, progress=False,
                         stage1=s1)
    plain = train_model(ds, method, cfg, seed=2, collocation=collocation, progress=False)
    _same(forked, plain, np.linspace(0.0, 2.0, 41))
    hf, hp = forked.history, plain.history
    assert hf['stage1_shared'] and not hp['stage1_shared']
    assert hf['stage1']['loss'] == hp['stage1']['loss'] == s1.history['loss']
    assert hf['stage2']['loss'] == hp['stage2']['loss']
    assert hf['stage_seconds']['stage1'] == 0.0 < hp['stage_seconds']['stage1']
    assert hp['net_evaluations'] - hf['net_evaluations'] == s1.history['net_evaluations'] > 0


def test_stage1_result_is_refused_for_another_setting(setting, small):
    ds, cfg = setting
    s1 = train_stage1(ds, cfg, seed=2, progress=False)
    assert isinstance(s1, Stage1Result) and all(v.device.type == 'cpu' for v in s1.state_dict.values())
    with pytest.raises(ValueError, match='seed'):
        train_model(ds, 'pinn', cfg, seed=3, progress=False, stage1=s1)
    other = build_dataset(small[0], 'sparse', 0.01, 'interp', seed=3, dataset_cfg=small[1])
    with pytest.raises(ValueError, match='other data or with another stage-1 config'):
        train_model(other, 'pinn', cfg, seed=2, progress=False, stage1=s1)
    lr = training_config('quick', overrides={**SHORT, 'schedule': {**SHORT['schedule'],
                                                                  'stage1': {'epochs': 25, 'lr': 1e-2}}})
    with pytest.raises(ValueError, match='stage-1 config'):
        train_model(ds, 'pinn', lr, seed=2, progress=False, stage1=s1)
    # stage 2 settings are not stage 1's: the same result serves them
    longer = training_config('quick', overrides={**SHORT, 'schedule': {**SHORT['schedule'],
                                                                      'stage2': {'epochs': 3}}})
    m = train_model(ds, 'pinn', longer, seed=2, progress=False, stage1=s1)
    assert m.history['stage2']['epochs_run'] == 3
    with pytest.raises(ValueError, match='Stage1Result'):
        train_model(ds, 'pinn', cfg, seed=2, progress=False, stage1={'weights': 1})
