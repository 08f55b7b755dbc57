"""Networks, physics residuals, cone penalty, adaptive weights and the ContactModel API.

Oracles: the ground-truth trajectories of the physics module (own Tsit5, float64) for the
residuals; hand-computed forces for the penalty and the predictions.
"""
import math

import numpy as np
import pytest
import torch

from contact_estimator.models.contact_model import ContactModel, config_differences
from contact_estimator.models.networks import ContactNet, FourierTime, parse_omegas
from contact_estimator.models.residuals import (
    AdaptiveResidualWeights,
    central_difference,
    cone_penalty,
    lugre_residuals,
)
from contact_estimator.physics.lugre import PhysicsConfig, simulate
from contact_estimator.physics.materials import load_materials, lookup
from contact_estimator.training.config import training_config

MATERIALS = load_materials()
PHYS = PhysicsConfig.from_config()


def _truth_at(materials, t_center, h):
    """Ground truth at t - h, t, t + h (one simulation over the merged grid)."""
    grid = np.unique(np.concatenate([t_center - h, t_center, t_center + h]))
    traj = simulate(materials, PHYS, t_eval=np.concatenate([[0.0], grid]) if grid[0] > 0 else grid)
    idx = {round(float(x), 9): i for i, x in enumerate(traj.t)}

    def at(tt):
        return traj.state[:, [idx[round(float(x), 9)] for x in tt], :]
    return at(t_center - h), at(t_center), at(t_center + h), PHYS.forcing(t_center)


def _residual_rms(materials, h, c_n_factor=1.0, k_factor=1.0):
    t = np.linspace(0.2, 4.8, 231)
    sm, s0, sp, f = _truth_at(materials, t, h)
    out = []
    for i, m in enumerate(materials):
        r = lugre_residuals(torch.tensor(sm[i]), torch.tensor(s0[i]), torch.tensor(sp[i]), h,
                            m.k * k_factor, m.c_n * c_n_factor, m.v_s, PHYS.mass, torch.tensor(f))
        out.append([float(torch.sqrt(torch.mean(x ** 2))) for x in r])
    return np.array(out)   # (materials, 3)


def test_residuals_vanish_on_ground_truth_to_truncation_order():
    mats = [lookup(MATERIALS, n) for n in ('material_1', 'material_5', 'material_7')]
    r_h = _residual_rms(mats, 0.01)
    r_h2 = _residual_rms(mats, 0.005)
    # scale of each residual: RMS of the terms it balances
    traj = simulate(mats, PHYS)
    v_rms = np.sqrt(np.mean(traj.state[:, :, 1] ** 2, axis=1))
    f_rms = np.sqrt(np.mean(traj.f_ext ** 2))
    # R1, R2 are smooth: small relative to their scale and second order in h (ratio ~ 4)
    assert np.all(r_h[:, 0] / v_rms < 2e-3), r_h[:, 0] / v_rms
    assert np.all(r_h[:, 1] / f_rms < 2e-3), r_h[:, 1] / f_rms
    ratio = r_h[:, :2] / r_h2[:, :2]
    assert np.all((ratio > 3.0) & (ratio < 5.0)), ratio
    # R3: z switches within ~v_s/|v| (a few ms), so its FD error is larger but still shrinks with h
    assert np.all(r_h2[:, 2] < r_h[:, 2])
    assert np.all(r_h[:, 2] / v_rms < 0.3), r_h[:, 2] / v_rms


@pytest.mark.parametrize('which', ['c_n', 'k'])
def test_residuals_grow_when_parameters_perturbed(which):
    mats = [lookup(MATERIALS, 'material_2'), lookup(MATERIALS, 'material_8')]
    exact = _residual_rms(mats, 0.01)
    kwargs = {'c_n_factor': 1.2} if which == 'c_n' else {'k_factor': 1.2}
    perturbed = _residual_rms(mats, 0.01, **kwargs)
    # R2 grows by orders of magnitude beyond the truncation error; R1, R3 do not involve c_n, k
    assert np.all(perturbed[:, 1] > 50 * exact[:, 1]), (perturbed, exact)
    np.testing.assert_allclose(perturbed[:, [0, 2]], exact[:, [0, 2]])
    # and the residual is the perturbation itself: 0.2 c_n v (or 0.2 k delta)
    traj = simulate(mats, PHYS, t_eval=np.concatenate([[0.0], np.linspace(0.2, 4.8, 231)]))
    state = traj.state[:, 1:]
    for i, m in enumerate(mats):
        term = 0.2 * (m.c_n * state[i, :, 1] if which == 'c_n' else m.k * state[i, :, 0])
        assert perturbed[i, 1] == pytest.approx(np.sqrt(np.mean(term ** 2)), rel=0.02)


def test_central_difference_is_second_order_exact_on_quadratics():
    t = torch.linspace(0, 1, 11, dtype=torch.float64)
    h = 0.1
    f = lambda x: 3 * x ** 2 - x + 2  # noqa: E731
    np.testing.assert_allclose(central_difference(f(t + h), f(t - h), h).numpy(), (6 * t - 1).numpy(),
                               atol=1e-12)


def test_ude_damping_replaces_cn_term():
    mats = [lookup(MATERIALS, 'material_4')]
    sm, s0, sp, f = _truth_at(mats, np.linspace(0.5, 4.5, 81), 0.01)
    m = mats[0]
    args = (torch.tensor(sm[0]), torch.tensor(s0[0]), torch.tensor(sp[0]), 0.01)
    with_cn = lugre_residuals(*args, m.k, m.c_n, m.v_s, PHYS.mass, torch.tensor(f))
    with_g = lugre_residuals(*args, m.k, None, m.v_s, PHYS.mass, torch.tensor(f),
                             damping=m.c_n * torch.tensor(s0[0][:, 1]))
    for a, b in zip(with_cn, with_g):
        torch.testing.assert_close(a, b)


def test_cone_penalty_zero_inside_positive_outside():
    mu = torch.tensor([0.5, 0.5, 0.5])
    f_n = torch.tensor([10.0, 2.0, 0.1])
    inside = torch.tensor([4.9, -1.0, 0.0])
    assert float(cone_penalty(f_n, inside, mu)) == 0.0
    outside = torch.tensor([6.0, -1.0, 0.0])   # |F_t| - mu F_n = 1 in the first row
    expected = 0.5 * (1.5 * (1.0 ** 2) / 3)
    assert float(cone_penalty(f_n, outside, mu)) == pytest.approx(expected)
    # negative normal force is penalised on its own (inside the cone in |.| terms)
    neg = cone_penalty(torch.tensor([-2.0]), torch.tensor([0.0]), torch.tensor([0.5]))
    assert float(neg) == pytest.approx(0.5 * 0.02 * 4.0)
    # and the penalty grows with the violation
    more = torch.tensor([8.0, -1.0, 0.0])
    assert float(cone_penalty(f_n, more, mu)) > float(cone_penalty(f_n, outside, mu))


def test_adaptive_weights_ema_and_clamps():
    w = AdaptiveResidualWeights(beta=0.95)
    r = {'r1': torch.ones(10), 'r2': torch.full((10,), 10.0), 'r3': torch.full((10,), 0.3)}
    first = w.update(r)
    assert first == {'r1': pytest.approx(1.0), 'r2': 0.40, 'r3': pytest.approx(0.3)}
    r['r3'] = torch.full((10,), 1.3)
    w.update(r)
    assert w.ratios['r3'] == pytest.approx(0.95 * 0.3 + 0.05 * 1.3)
    r['r2'] = torch.full((10,), 1e-3)
    for _ in range(200):
        w.update(r)
    assert w.weights()['r2'] == 0.15
    r['r3'] = torch.full((10,), 1e3)
    for _ in range(200):
        w.update(r)
    assert w.weights()['r3'] == 10.0


def test_fourier_features_and_omega_parsing():
    omegas = parse_omegas(['pi', '2pi', '3*pi', 4.0, '8pi'])
    assert omegas == pytest.approx([math.pi, 2 * math.pi, 3 * math.pi, 4.0, 8 * math.pi])
    ft = FourierTime(omegas, t_scale=5.0)
    phi = ft(torch.tensor([0.0, 0.25]))
    assert phi.shape == (2, 11) and ft.dim == 11
    assert float(phi[1, 0]) == pytest.approx(0.05)
    assert float(phi[1, 1]) == pytest.approx(math.sin(math.pi * 0.25), abs=1e-6)
    assert float(phi[1, 6]) == pytest.approx(math.cos(math.pi * 0.25), abs=1e-6)


def test_paper_architecture_sizes():
    cfg = training_config('paper')
    net = ContactNet(cfg['architecture'], ude=True)
    lin = lambda seq: [(m.in_features, m.out_features) for m in seq if isinstance(m, torch.nn.Linear)]  # noqa
    assert lin(net.embedding.net) == [(4, 64), (64, 64), (64, 32)]
    assert lin(net.scaling.net) == [(32, 32), (32, 16), (16, 2)]
    assert lin(net.state.net) == [(43, 256), (256, 256), (256, 96), (96, 64), (64, 32), (32, 3)]
    assert lin(net.g.h) == [(32, 32), (32, 16), (16, 1)]
    assert float(net.g.log_s.detach()) == pytest.approx(math.log(100.0))
    assert isinstance(net.state.net[-1], torch.nn.Tanh)
    assert isinstance(net.embedding.net[-1], torch.nn.Tanh)
    assert isinstance(net.scaling.net[-1], torch.nn.Softplus)


def _untrained_model(ude=False):
    cfg = training_config('quick')
    torch.manual_seed(3)
    net = ContactNet(cfg['architecture'], ude=ude)
    with torch.no_grad():
        net.log_amp.copy_(torch.log(torch.tensor([0.3, 1.5])))
    return ContactModel(net, 'ude' if ude else 'data', cfg, MATERIALS)


def test_predict_shapes_forces_and_backends_agree():
    model = _untrained_model()
    mat = lookup(MATERIALS, 'material_4')
    t = np.linspace(0, 5, 57)
    p = model.predict(mat, t)
    for name in ('delta', 'v', 'z', 'f_n', 'f_t', 'margin'):
        arr = getattr(p, name)
        assert arr.shape == (57,) and arr.dtype == np.float32, name
    assert p.admissible.dtype == bool
    np.testing.assert_allclose(p.f_n, mat.k * p.delta, rtol=1e-6)
    np.testing.assert_allclose(p.f_t, mat.sigma0 * p.z, rtol=1e-6)
    np.testing.assert_allclose(p.margin, mat.mu * np.abs(p.f_n) - np.abs(p.f_t), rtol=1e-5, atol=1e-6)
    np.testing.assert_array_equal(p.admissible, np.abs(p.f_t) <= mat.mu * np.abs(p.f_n) + 0.01)
    torch_state = model.predict(mat, t, backend='torch').state()
    np.testing.assert_allclose(p.state(), torch_state, rtol=1e-4, atol=1e-6)
    # scalar t -> 0-d arrays equal to the batched row; descriptor mapping and name accepted
    one = model.predict(mat, float(t[9]))
    assert one.delta.shape == () and float(one.delta) == pytest.approx(float(p.delta[9]), rel=1e-5)
    desc = {'k': mat.k, 'sigma0': mat.sigma0, 'mu': mat.mu, 'v_s': mat.v_s}
    np.testing.assert_array_equal(model.predict(desc, t).delta, p.delta)
    np.testing.assert_array_equal(model.predict('material_4', t).delta, p.delta)
    # |z| <= z_factor v_s by construction of the output scaling
    assert np.all(np.abs(p.z) <= 1.2 * mat.v_s + 1e-9)


def test_state_nmae_hand_values():
    """Truth = prediction + known offsets: per-material MAE / std(truth), averaged over materials."""
    from contact_estimator.data.protocol import Samples
    model = _untrained_model()
    mats = MATERIALS[:2]
    t = np.array([0.1, 0.2, 0.3, 0.4])
    rows, mi, ts, expect = [], [], [], []
    for i, (mat, off) in enumerate(zip(mats, (np.array([1e-3, 2e-3, 0.0]), np.array([0.0, 1e-2, 5e-3])))):
        pred = model.predict_state(mat, t).astype(np.float64)
        sign = np.where(np.arange(len(t)) % 2 == 0, 1.0, -1.0)[:, None]
        truth = pred + sign * off
        rows.append(truth)
        mi.append(np.full(len(t), i))
        ts.append(t)
        expect.append(off / np.std(truth, axis=0))
    samples = Samples(np.concatenate(mi), np.concatenate(ts), np.concatenate(rows),
                      np.zeros(2 * len(t)), np.concatenate(rows))
    np.testing.assert_allclose(model.state_nmae(mats, samples), np.mean(expect, axis=0), rtol=1e-4)
    empty = samples.subset(np.zeros(len(samples), bool))
    assert model.state_nmae(mats, empty) is None


def test_predict_rejects_bad_input():
    model = _untrained_model()
    with pytest.raises(ValueError, match='lacks'):
        model.predict({'k': 1.0, 'mu': 0.3}, [0.0])
    with pytest.raises(ValueError, match='finite'):
        model.predict({'k': -1.0, 'sigma0': 1.0, 'mu': 0.3, 'v_s': 0.01}, [0.0])
    with pytest.raises(ValueError, match='NaN'):
        model.predict('material_1', [0.0, float('nan')])
    with pytest.raises(KeyError, match='material_99'):
        model.predict('material_99', [0.0])
    with pytest.raises(ValueError, match='not a UDE'):
        model.ude_g('material_1', [0.1])


def test_ude_g_is_linear_and_recovery_reads_its_slope():
    model = _untrained_model(ude=True)
    mat = lookup(MATERIALS, 'material_2')
    coeff = model.damping_coefficient(mat)
    v = np.array([-0.3, 0.0, 0.1, 0.3])
    np.testing.assert_allclose(model.ude_g(mat, v), coeff * v, rtol=1e-6)
    rec = model.recover_c_n(mat)
    assert rec['c_n_hat'] == pytest.approx(coeff, rel=1e-5)
    assert rec['cubic']['a'] == pytest.approx(coeff, rel=1e-4)
    assert abs(rec['cubic']['b']) < 1e-6 * coeff and abs(rec['cubic']['c']) < 1e-3 * coeff
    assert rec['rel_error'] == pytest.approx(abs(coeff - mat.c_n) / mat.c_n, rel=1e-5)


def test_save_load_roundtrip_and_refusals(tmp_path):
    model = _untrained_model(ude=True)
    path = model.save(tmp_path / 'm.pt', provenance={'kind': 'test'})
    loaded = ContactModel.load(path)
    t = np.linspace(0, 5, 101)
    for mat in MATERIALS[:3]:
        np.testing.assert_array_equal(loaded.predict(mat, t).state(), model.predict(mat, t).state())
        assert loaded.damping_coefficient(mat) == model.damping_coefficient(mat)
    assert loaded.provenance == {'kind': 'test'} and loaded.method == 'ude'
    # an expected config that differs is refused, naming the field
    other = training_config('quick', overrides={'schedule': {'stage2': {'epochs': 7}}})
    with pytest.raises(ValueError, match=r'schedule\.stage2\.epochs'):
        ContactModel.load(path, expected_config=other)
    ContactModel.load(path, expected_config=model.config)   # the same config is accepted
    # another package version / format version / tampered config are refused with the reason
    ckpt = torch.load(path, weights_only=True)
    for field, value, match in (('package_version', '0.0.1', 'package_version'),
                                ('format_version', 99, 'format_version')):
        bad = dict(ckpt, **{field: value})
        torch.save(bad, tmp_path / 'bad.pt')
        with pytest.raises(ValueError, match=match):
            ContactModel.load(tmp_path / 'bad.pt')
    tampered = dict(ckpt, config=dict(ckpt['config'], log_every=3))
    torch.save(tampered, tmp_path / 'bad.pt')
    with pytest.raises(ValueError, match='config_hash'):
        ContactModel.load(tmp_path / 'bad.pt')
    (tmp_path / 'junk.pt').write_bytes(b'not a checkpoint')
    with pytest.raises(ValueError, match='not a readable'):
        ContactModel.load(tmp_path / 'junk.pt')
    assert config_differences({'a': {'b': 1}}, {'a': {'b': 2}}) == ["a.b: checkpoint 1 != expected 2"]
