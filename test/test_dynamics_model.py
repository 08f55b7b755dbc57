"""models.dynamics: the dynamics-form model keeps the LuGre structure, its residual starts at
zero and its damping is monotone, its closed-form export equals the torch right-hand side, and its
checkpoints are self-describing and refused with the reason when they do not fit."""
import numpy as np
import pytest
import torch

from contact_estimator.models.dynamics import (BASIS_NAMES, DynamicsModel, basis_torch,
                                               load_dynamics, lugre_coefficients, save_dynamics)
from contact_estimator.observer.process import BASIS_NAMES as NP_BASIS_NAMES
from contact_estimator.observer.process import ProcessModel, residual_basis, residual_basis_array
from contact_estimator.physics.lugre import Unmodelled, lugre_rhs
from contact_estimator.physics.materials import load_materials

from observer_helpers import material

TABLE = load_materials()


def _model(**arch):
    torch.manual_seed(0)
    model = DynamicsModel(arch)
    model.encoder.fit_statistics(np.array([m.descriptor() for m in TABLE]))
    return model


def test_rhs_is_lugre_when_damping_linear_and_residual_zero():
    mats = [material('material_1'), material('material_5'), material('outside_3')]
    model = _model()
    co = lugre_coefficients(mats)
    rng = np.random.default_rng(0)
    s = torch.tensor(rng.normal(size=(3, 3)) * [0.01, 0.1, 0.001], dtype=torch.float64)
    F = torch.tensor([100.0, -20.0, 300.0], dtype=torch.float64)
    got = model.rhs_coeff(s, F, co).numpy()
    for i, m in enumerate(mats):   # oracle: the ground truth's own right-hand side
        exp = lugre_rhs(0.0, s[i].numpy()[None], m.k, m.c_n, m.v_s, 1.0, lambda t, f=F[i].item(): f)
        np.testing.assert_allclose(got[i], exp[0], rtol=1e-12)


def test_residual_starts_at_zero_and_damping_is_monotone():
    model = _model()
    co = model.coefficients(np.array([m.descriptor() for m in TABLE]))
    assert torch.all(co['w'] == 0)
    v = torch.linspace(-2, 2, 201, dtype=torch.float64)
    a = torch.full_like(v, 0.3)
    g = model.damping.force(v, torch.full_like(v, 50.0), a, a, torch.full_like(v, 0.5))
    assert torch.all(torch.diff(g) > 0)
    with pytest.raises(ValueError, match='damping'):
        DynamicsModel({'damping': 'cubic'})
    with pytest.raises(ValueError, match='architecture'):
        DynamicsModel({'hidden': 3})


def test_export_equals_the_torch_rhs_and_the_basis_twins_agree():
    model = _model()
    with torch.no_grad():     # make every term non-zero
        model.residual[-1].bias.uniform_(-0.5, 0.5)
        model.damping.h_nl[-1].bias.fill_(-1.0)
    m = material('material_3')
    pm = ProcessModel.learned(model.process_coefficients(m))
    assert pm.n_params == 2 and pm.b2 > 0 and len(pm.res_w) == 6
    co = model.coefficients(np.array([m.descriptor()]))
    for d, v in [(0.01, 0.1), (-0.005, -0.3), (0.02, 0.0)]:
        s = torch.tensor([[d, v, 0.0]], dtype=torch.float64)
        acc_t = model.rhs_coeff(s, torch.tensor([120.0], dtype=torch.float64), co)[0, 1].item()
        assert pm.accel(d, v, 1.0, 1.0, 120.0)[0] == pytest.approx(acc_t, rel=1e-9)
    assert BASIS_NAMES == NP_BASIS_NAMES
    x, y = np.array([-0.7, 0.0, 1.3]), np.array([0.4, -2.0, 0.1])
    np.testing.assert_allclose(basis_torch(torch.tensor(x), torch.tensor(y)).numpy(),
                               residual_basis_array(x, y))
    np.testing.assert_allclose(residual_basis(1.3, 0.1)[0], residual_basis_array(x, y)[2])


def test_hunt_crossley_is_in_the_dictionary():
    """The Hunt-Crossley term -lambda max(delta, 0) v is exactly w (x y + |x| y)."""
    from contact_estimator.observer.baselines import truth_process_model
    m = material('material_7')
    eff = Unmodelled('hunt_crossley')
    pm = truth_process_model(m, eff)
    for d, v in [(0.02, 0.3), (-0.01, 0.2), (0.05, -0.1)]:
        exp = lugre_rhs(0.0, np.array([[d, v, 0.0]]), m.k, m.c_n, m.v_s, 1.0, lambda t: 50.0, eff,
                        eff.coefficient(m.k, m.c_n))[0, 1]
        assert pm.accel(d, v, 1.0, 1.0, 50.0)[0] == pytest.approx(exp, rel=1e-12)


def test_checkpoint_round_trip_and_refusals(tmp_path):
    model = _model(damping='monotone', residual=True)
    cfg = {'architecture': dict(model.arch), 'note': 'test'}
    path = save_dynamics(tmp_path / 'dyn.pt', model, cfg, TABLE[:3], {'seconds': 1.0}, {'kind': 'test'})
    back = load_dynamics(path, expected_config=cfg)
    d = material('outside_1').descriptor()
    assert back.process_coefficients(d) == model.process_coefficients(d)
    assert back.checkpoint['provenance'] == {'kind': 'test'}
    with pytest.raises(ValueError, match='differs from the expected config: note'):
        load_dynamics(path, expected_config={**cfg, 'note': 'other'})
    blob = torch.load(path, weights_only=True)
    for key, value, msg in (('format', 'contact_estimator.model', 'ContactModel.load'),
                            ('format_version', 99, 'format_version'),
                            ('package_version', '0.0.0', 'package_version'),
                            ('config', {'note': 'altered'}, 'altered')):
        torch.save({**blob, key: value}, tmp_path / 'bad.pt')
        with pytest.raises(ValueError, match=msg):
            load_dynamics(tmp_path / 'bad.pt')
    sd = dict(blob['state_dict'])
    sd.pop('w_mask')
    torch.save({**blob, 'state_dict': sd}, tmp_path / 'bad.pt')
    with pytest.raises(ValueError, match='do not fit'):
        load_dynamics(tmp_path / 'bad.pt')
    (tmp_path / 'junk.pt').write_bytes(b'not a checkpoint')
    with pytest.raises(ValueError, match='not a readable'):
        load_dynamics(tmp_path / 'junk.pt')
    with pytest.raises(FileNotFoundError):
        load_dynamics(tmp_path / 'missing.pt')


def test_damping_ratio_and_reference_residual_scales(tmp_path):
    """damping_scale critical multiplies c_hat by sqrt(k / k_ref) and divides a2, a3 by it (every
    damping term in units of the critical damping), k_ref the table's geometric-mean k; the
    residual's velocity scale is F_REF / sqrt(k_ref m) for every material under 'reference'. A
    checkpoint without the keys (written before them) loads with the earlier scales."""
    from contact_estimator.physics.lugre import F_REF
    new = _model()
    old = _model(damping_scale='fixed', residual_v_scale='material')
    old.load_state_dict(new.state_dict())
    with torch.no_grad():
        new.damping.h_nl[-1].bias.fill_(-1.0)
        old.damping.h_nl[-1].bias.fill_(-1.0)
    mats = [material(n) for n in ('material_1', 'material_5', 'outside_1', 'outside_3')]
    desc = np.array([m.descriptor() for m in mats])
    k = desc[:, 0]
    k_ref = float(np.exp(np.mean(np.log([m.k for m in TABLE]))))
    assert float(new.k_ref()) == pytest.approx(k_ref, rel=1e-12)
    cn, co = new.coefficients(desc), old.coefficients(desc)
    r = np.sqrt(k / k_ref)
    np.testing.assert_allclose(cn['c_hat'].detach().numpy(), co['c_hat'].detach().numpy() * r,
                               rtol=1e-12)
    for a in ('a2', 'a3'):
        np.testing.assert_allclose(cn[a].detach().numpy(), co[a].detach().numpy() / r, rtol=1e-12)
    np.testing.assert_allclose(cn['v_res'].numpy(), F_REF / np.sqrt(k_ref) * np.ones(4), rtol=1e-12)
    np.testing.assert_allclose(co['v_res'].numpy(), F_REF / np.sqrt(k), rtol=1e-12)
    for key in ('damping_scale', 'residual_v_scale'):
        with pytest.raises(ValueError, match=key):
            DynamicsModel({key: 'other'})
    # a checkpoint of the earlier format: its architecture block has neither key
    cfg = {'architecture': dict(old.arch)}
    path = save_dynamics(tmp_path / 'old.pt', old, cfg, TABLE[:3])
    blob = torch.load(path, weights_only=True)
    arch = {k: v for k, v in blob['architecture'].items()
            if k not in ('damping_scale', 'residual_v_scale')}
    torch.save({**blob, 'architecture': arch}, path)
    back = load_dynamics(path)
    assert (back.arch['damping_scale'], back.arch['residual_v_scale']) == ('fixed', 'material')
    assert back.process_coefficients(mats[3]) == old.process_coefficients(mats[3])
