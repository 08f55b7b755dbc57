"""training.trainer: PINN vs data-only on sparse data, UDE c_n recovery, determinism of mini-batch
training, the device argument.

Small data (conftest `small`: 3 training materials + 1 held-out, 2 s of contact) and the `quick`
preset keep this file fast; errors are measured against the physics ground truth (y_true), never
hard-coded.
"""
import numpy as np
import pytest

from contact_estimator.data.protocol import build_dataset
from contact_estimator.study.metrics import state_nmae, truth_scales
from contact_estimator.training.config import training_config
from contact_estimator.training.trainer import train_model, train_stage1


def nmae(model, ds, samples):
    """Mean over materials of MAE / std(truth over the whole trajectory), per channel."""
    return state_nmae(model, ds.materials, samples, truth_scales(ds))

def test_pinn_beats_data_only_on_sparse_data(small):
    """Sparse data (~15 samples per material), dense collocation, quick preset with 600 L-BFGS
    iterations, seeds 0-2 (same seed -> same noise, split and initialisation for both models).

    Measured (torch 2.13 CPU), test nMAE of (delta, v) PINN / data-only: 0.16, 0.75, 0.82 (seeds
    0, 1, 2; 0.70 for seed 3). With the plain quick preset (200 L-BFGS iterations) the PINN is not
    better on every seed (1.19 for seed 1): the physics needs the longer final optimisation.
    """
    data, dcfg = small
    cfg = training_config('quick', overrides={'schedule': {'stage3': {'max_iter': 600}}})
    ratios = []
    for seed in (0, 1, 2):
        ds = build_dataset(data, 'sparse', 0.01, 'interp', seed=seed, dataset_cfg=dcfg)
        data_model = train_model(ds, 'data', cfg, seed=seed, collocation='dense', progress=False)
        pinn = train_model(ds, 'pinn', cfg, seed=seed, collocation='dense', progress=False)
        err_data = nmae(data_model, ds, ds.test)
        err_pinn = nmae(pinn, ds, ds.test)
        ratios.append(err_pinn[:2].mean() / err_data[:2].mean())
        print(f'seed {seed}: sparse test nMAE data {err_data} pinn {err_pinn} ratio {ratios[-1]:.3f}')
        # delta and v: the channels the physics (R1, R2) pins down; better on every seed
        assert ratios[-1] < 0.95, (seed, err_pinn, err_data)
    assert np.mean(ratios) < 0.8, ratios
    h = pinn.history
    assert set(h['residual_weights']) == {'r1', 'r2', 'r3'}
    assert h['residual_weights']['r1'] == pytest.approx(1.0, rel=1e-3)
    assert 0.15 <= h['residual_weights']['r2'] <= 0.40
    assert h['stage3']['stop_reason'] and h['stage3']['n_iter'] > 0
    assert h['stage2']['weights_trace'] and 'r2' in h['stage2']['components']
    assert 'penalty' not in h['stage2']['components']
    assert data_model.history['stage2']['components'].keys() == {'data', 'contrastive'}

def test_lbfgs_restarts_after_a_stall_and_lowers_the_loss():
    """An L-BFGS round that stops on tolerance_change (its line search stalled in float32) is
    restarted with a fresh history while max_iter is not spent (schedule.stage3.restarts).

    Measured (quick preset, dense data of materials 1, 3, 4 over 1 s, seed 0, 1 thread): with the
    default tolerance_change 1e-9 a round stalls only where the line search reaches float32
    resolution, which depends on the CPU's float32 kernels: at 253 of 400 iterations on the AMX
    host of earlier sessions, not within 400 on an AMD EPYC (2026-12-24). With 1e-6 (here): the
    first round stops after 3 iterations (loss 0.070), the restarts go on for 357 and 1 (0.0052).
    """
    from contact_estimator.config import deep_update, load_config
    from contact_estimator.data.synthetic import synthetic_contact_data
    from contact_estimator.physics.materials import load_materials
    mats = [m for m in load_materials() if m.name in ('material_1', 'material_3', 'material_4')]
    dcfg = deep_update(load_config('dataset'), {'time': {'t_end': 1.0}})
    ds = build_dataset(synthetic_contact_data(mats, dcfg), 'dense', 0.01, 'interp', seed=0,
                       dataset_cfg=dcfg)

    def stage3(restarts, s1=None):
        cfg = training_config('quick', overrides={'schedule': {'stage3': {
            'max_iter': 400, 'restarts': restarts, 'tolerance_change': 1e-6}}})
        s1 = s1 or train_stage1(ds, cfg, seed=0, progress=False)
        return s1, train_model(ds, 'pinn', cfg, seed=0, progress=False, stage1=s1).history['stage3']
    s1, plain = stage3(0)
    _, again = stage3(3, s1)
    print(plain['stop_reason'], plain['rounds'], again['stop_reason'], again['rounds'])
    assert len(plain['rounds']) == 1 and plain['n_iter'] < 400
    assert 'tolerance_change' in plain['stop_reason'] and 'restart' not in plain['stop_reason']
    rounds = again['rounds']
    assert rounds[0] == plain['rounds'][0]                   # the same first round
    assert len(rounds) >= 2 and 'restart' in again['stop_reason']
    assert sum(r['n_iter'] for r in rounds) == again['n_iter'] <= 400
    assert all(b['loss'] < a['loss'] for a, b in zip(rounds, rounds[1:]))
    assert again['loss_after'] < plain['loss_after']


def test_ude_recovers_damping_of_training_materials(small):
    data, dcfg = small
    ds = build_dataset(data, 'dense', 0.0, 'interp', seed=0, dataset_cfg=dcfg)
    cfg = training_config('quick', overrides={'schedule': {'stage3': {'max_iter': 400}}})
    model = train_model(ds, 'ude', cfg, seed=0, collocation='paper', progress=False)
    rec = {m.name: model.recover_c_n(m) for m in ds.train_materials}
    print({k: (round(r['c_n_hat'], 2), r['c_n_true']) for k, r in rec.items()})
    # stated tolerance on this reduced schedule (noiseless dense data, 2 s): 8 % for material_1 and
    # material_4, 20 % for every training material. Measured (seed 0, torch 2.13 CPU): 38.1 / 40,
    # 157.8 / 150, 101.1 / 90 (4.8 %, 5.2 %, 12.3 %); the error concentrates in the initial
    # 10-20 Hz contact transient, above the Fourier basis' 4 Hz.
    for name in ('material_1', 'material_4'):
        assert rec[name]['rel_err'] < 0.08, rec[name]
    assert all(r['rel_err'] < 0.20 for r in rec.values()), rec
    assert model.history['ude_g']['epochs'] > 0

def test_minibatch_training_deterministic_and_covers_dense_collocation(small):
    data, dcfg = small
    ds = build_dataset(data, 'dense', 0.01, 'interp', seed=1, dataset_cfg=dcfg)
    over = {'schedule': {'stage1': {'epochs': 4, 'batch_size': 100},
                         'stage2': {'epochs': 3, 'batch_size': 100}, 'stage3': {'max_iter': 3}}}
    cfg = training_config('quick', overrides=over)
    a = train_model(ds, 'pinn', cfg, seed=5, collocation='dense', progress=False)
    b = train_model(ds, 'pinn', cfg, seed=5, collocation='dense', progress=False)
    t = np.linspace(0, 2, 41)
    np.testing.assert_array_equal(a.predict('material_3', t).state(), b.predict('material_3', t).state())
    assert a.history['stage2']['loss'] == b.history['stage2']['loss']
    assert a.history['n_collocation'] == len(ds.collocation) > len(ds.train)
    assert a.history['net_evaluations'] == b.history['net_evaluations'] > 0
    assert set(a.history['stage_seconds']) == {'stage1', 'stage2', 'stage3'}
    # mini-batches change the optimisation path (so they are really used)
    full = train_model(ds, 'pinn', training_config('quick', overrides={'schedule': {
        'stage1': {'epochs': 4}, 'stage2': {'epochs': 3}, 'stage3': {'max_iter': 3}}}),
        seed=5, collocation='dense', progress=False)
    assert full.history['stage1']['loss'] != a.history['stage1']['loss']


def test_device_argument(small):
    """device='cpu' (explicit, or a torch.device) is the default path, bit for bit; 'cuda' without
    a GPU is refused before any training; with a GPU the model trains there and comes back on the
    CPU with about the CPU's numbers."""
    import torch
    data, dcfg = small
    ds = build_dataset(data, 'sparse', 0.01, 'interp', seed=0, dataset_cfg=dcfg)
    cfg = training_config('quick', overrides={'schedule': {'stage1': {'epochs': 8},
                                                           'stage2': {'epochs': 4},
                                                           'stage3': {'max_iter': 4}}})
    t = np.linspace(0.0, 2.0, 21)
    ref = train_model(ds, 'pinn', cfg, seed=0, progress=False)
    for device in ('cpu', torch.device('cpu')):
        m = train_model(ds, 'pinn', cfg, seed=0, progress=False, device=device)
        np.testing.assert_array_equal(m.predict('material_1', t).state(),
                                      ref.predict('material_1', t).state())
        assert m.history['device'] == 'cpu'
    if not torch.cuda.is_available():
        with pytest.raises(ValueError, match=r'torch.cuda.is_available\(\) is False'):
            train_model(ds, 'pinn', cfg, seed=0, progress=False, device='cuda')
        return
    gpu = train_model(ds, 'pinn', cfg, seed=0, progress=False, device='cuda')
    assert all(p.device.type == 'cpu' for p in gpu.net.parameters())
    a, b = gpu.predict('material_1', t).state(), ref.predict('material_1', t).state()
    np.testing.assert_allclose(a, b, atol=1e-2 * float(np.abs(b).max()))
