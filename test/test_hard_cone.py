"""Method pinn_hard: the friction cone |F_t| <= mu |F_n| holds by construction (no epsilon), for
every material of the table and outside it, on both prediction paths, after save/load."""
import numpy as np
import pytest
import torch

from contact_estimator.data.protocol import build_dataset
from contact_estimator.models.contact_model import ContactModel
from contact_estimator.models.networks import cone_project
from contact_estimator.physics.materials import Material, load_materials
from contact_estimator.training.config import HARD_CONE_METHODS, PHYSICS_METHODS, training_config
from contact_estimator.training.trainer import hard_cone_from, train_model

T_DENSE = np.linspace(-1.0, 7.0, 4001)       # 2 ms steps, beyond the 0-2 s training window


def _outside_table(n=20, seed=0):
    """Random materials outside the table's ranges (k 1e2-1e5 N/m, sigma0 5-5e3 N/m, mu 0.02-1.5,
    v_s 1e-4-0.1 m/s, log-uniform)."""
    rng = np.random.default_rng(seed)
    lo, hi = np.log([1e2, 5.0, 0.02, 1e-4]), np.log([1e5, 5e3, 1.5, 0.1])
    draws = np.exp(rng.uniform(lo, hi, size=(n, 4)))
    base = load_materials()[0].to_dict()
    return [Material(**{**base, 'name': f'outside_{i}', 'k': k, 'sigma0': s0, 'mu': mu, 'v_s': vs})
            for i, (k, s0, mu, vs) in enumerate(draws)]


def _violations(model, materials, backend):
    """Samples with |F_t| > mu |F_n| (no epsilon; mu in float64 and in float32), plus those
    predict itself calls inadmissible or gives a negative margin."""
    n = 0
    for mat in materials:
        p = model.predict(mat, T_DENSE, backend=backend)
        n += int(np.sum(np.abs(p.f_t) > mat.mu * np.abs(p.f_n)))
        n += int(np.sum(np.abs(p.f_t) > np.float32(mat.mu) * np.abs(p.f_n)))
        n += int(np.sum(~p.admissible)) + int(np.sum(p.margin < 0))
    return n


def test_cone_project_bounds_any_raw_state():
    torch.manual_seed(0)
    delta = torch.cat([torch.randn(4000) * 10.0 ** torch.randint(-12, 1, (4000,)), torch.zeros(5)])
    z_raw = torch.randn(4005) * 10.0 ** torch.randint(-6, 7, (4005,)).float()
    mu, k, s0 = torch.rand(4005) + 0.01, torch.rand(4005) * 1e4 + 10, torch.rand(4005) * 1e3 + 1
    bound = (1 - 1e-3) * mu * k / s0
    for z in (cone_project(delta, z_raw, bound),
              torch.from_numpy(cone_project(delta.numpy(), z_raw.numpy(), bound.numpy()))):
        assert torch.all(torch.abs(s0 * z) <= mu * torch.abs(k * delta))
        assert torch.all(z[-5:] == 0)                      # delta = 0: no friction force
    # the bound passes no gradient to delta (unless asked to): friction terms cannot move F_n
    for bound_gradient in (False, True):
        d = torch.tensor([0.01, -0.02], requires_grad=True)
        z = torch.tensor([0.5, 0.5], requires_grad=True)
        cone_project(d, z, torch.tensor([100.0, 100.0]), bound_gradient).sum().backward()
        assert torch.all(z.grad > 0)
        assert (d.grad is not None and torch.all(d.grad != 0)) == bound_gradient
    # deep inside the cone the projection leaves z as it is
    small = cone_project(torch.tensor([0.01]), torch.tensor([1e-6]), torch.tensor([1.0]))
    assert float(small) == pytest.approx(1e-6, rel=1e-6)


def test_hard_cone_model_never_leaves_the_cone(small, tmp_path):
    assert 'pinn_hard' in HARD_CONE_METHODS and 'pinn_hard' in PHYSICS_METHODS
    data, dcfg = small
    ds = build_dataset(data, 'sparse', 0.02, 'interp', seed=0, dataset_cfg=dcfg)
    cfg = training_config('quick', overrides={'schedule': {'stage1': {'epochs': 60},
                                                           'stage2': {'epochs': 40},
                                                           'stage3': {'max_iter': 20}}})
    model = train_model(ds, 'pinn_hard', cfg, seed=0, progress=False)
    assert model.net.hard_cone
    materials = load_materials() + _outside_table()
    for backend in ('numpy', 'torch'):
        assert _violations(model, materials, backend) == 0, backend
    # scalar (single-sample numpy) path
    for mat in materials[:12]:
        for t in (0.0, 0.5, 1.94, 1.95, 2.65):
            p = model.predict(mat, t)
            assert abs(float(p.f_t)) <= mat.mu * abs(float(p.f_n))
    # the same net without the cone does leave it (so the check above can fail)
    model.net.hard_cone = False
    raw = ContactModel(model.net, 'pinn', model.config, model.materials)
    assert _violations(raw, materials, 'numpy') > 0
    model.net.hard_cone = True
    # checkpoint round trip: the loaded model is a hard-cone model with the same predictions
    loaded = ContactModel.load(model.save(tmp_path / 'hard.pt'))
    assert loaded.method == 'pinn_hard' and loaded.net.hard_cone
    for mat in load_materials():
        a, b = model.predict(mat, T_DENSE), loaded.predict(mat, T_DENSE)
        np.testing.assert_array_equal(a.state(), b.state())
        np.testing.assert_allclose(loaded.predict(mat, T_DENSE, backend='torch').state(), b.state(),
                                   rtol=1e-4, atol=1e-6 * float(np.abs(b.state()).max()))
    assert _violations(loaded, materials, 'numpy') == 0


def test_hard_cone_training_modes(small):
    """cone_training 'output' (default): trained as the PINN (same weights, bit for bit), only the
    delivered output is projected; 'through': stages 2-3 see the projection (other weights), and
    the delivered model is inside the cone either way."""
    data, dcfg = small
    ds = build_dataset(data, 'sparse', 0.01, 'interp', seed=1, dataset_cfg=dcfg)
    short = {'schedule': {'stage1': {'epochs': 20}, 'stage2': {'epochs': 10},
                          'stage3': {'max_iter': 5}}}
    cfg = training_config('quick', overrides=short)
    pinn = train_model(ds, 'pinn', cfg, seed=1, progress=False)
    hard = train_model(ds, 'pinn_hard', cfg, seed=1, progress=False)
    for k, v in pinn.net.state_dict().items():
        assert torch.equal(v, hard.net.state_dict()[k]), k
    assert hard.history['stage2']['loss'] == pinn.history['stage2']['loss']
    # so the pinn_hard of a trained PINN needs no training (the study derives it): the same
    # model, the same validation loss, the same predictions
    derived = hard_cone_from(pinn, ds, cfg)
    assert derived.method == 'pinn_hard' and derived.net.hard_cone
    assert derived.history['val_loss'] == hard.history['val_loss'] != pinn.history['val_loss']
    for name in ('material_1', 'material_3'):
        a, b = hard.predict(name, np.linspace(0.0, 2.0, 201)), derived.predict(name, np.linspace(0.0, 2.0, 201))
        for ch in ('delta', 'v', 'z', 'f_n', 'f_t'):
            np.testing.assert_array_equal(getattr(a, ch), getattr(b, ch))
    with pytest.raises(ValueError, match='needs a trained pinn'):
        hard_cone_from(hard, ds, cfg)
    through = train_model(ds, 'pinn_hard', training_config('quick', overrides={
        **short, 'architecture': {'output': {'cone_training': 'through'}}}), seed=1, progress=False)
    assert through.history['stage2']['loss'] != pinn.history['stage2']['loss']
    t = np.linspace(0.0, 2.0, 201)
    for model in (hard, through):
        assert _violations(model, load_materials(), 'numpy') == 0
    a, b = pinn.predict('material_1', t), hard.predict('material_1', t)
    np.testing.assert_array_equal(a.delta, b.delta)
    assert np.all(np.abs(b.z) <= np.abs(a.z) * (1 + 1e-6))     # tanh only shrinks
    with pytest.raises(ValueError, match='cone_training'):
        train_model(ds, 'pinn_hard', training_config('quick', overrides={
            **short, 'architecture': {'output': {'cone_training': 'soft'}}}), seed=1,
            progress=False)
    with pytest.raises(ValueError, match="'through' trains other weights"):
        hard_cone_from(pinn, ds, training_config('quick', overrides={
            **short, 'architecture': {'output': {'cone_training': 'through'}}}))
