"""physics.lugre.lugre_residuals: the one implementation of R1, R2, R3 (numpy and torch).

Oracles: the ground-truth trajectories of the physics module (own Tsit5, float64); hand values.
"""
import numpy as np
import pytest
import torch

from contact_estimator.config import load_config
from contact_estimator.physics.lugre import (
    PhysicsConfig,
    central_difference,
    lugre_residuals,
    simulate,
)
from contact_estimator.physics.materials import load_materials, lookup

MATERIALS = load_materials()
PHYS = PhysicsConfig.from_config(load_config('dataset'))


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
        r = lugre_residuals(sm[i], s0[i], sp[i], h, m.k * k_factor, m.c_n * c_n_factor, m.v_s,
                            PHYS.mass, f)
        out.append([float(np.sqrt(np.mean(x ** 2))) for x in r])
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
    np.testing.assert_allclose(central_difference(f(t - h), f(t + h), h).numpy(), (6 * t - 1).numpy(),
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


def test_numpy_and_torch_give_the_same_residuals():
    """One implementation for both array kinds: float64 torch and numpy agree to the last bit."""
    mats = [lookup(MATERIALS, 'material_6')]
    sm, s0, sp, f = _truth_at(mats, np.linspace(0.3, 4.7, 45), 0.01)
    m = mats[0]
    r_np = lugre_residuals(sm[0], s0[0], sp[0], 0.01, m.k, m.c_n, m.v_s, PHYS.mass, f)
    r_t = lugre_residuals(torch.tensor(sm[0]), torch.tensor(s0[0]), torch.tensor(sp[0]), 0.01,
                          m.k, m.c_n, m.v_s, PHYS.mass, torch.tensor(f))
    for a, b in zip(r_np, r_t):
        np.testing.assert_array_equal(a, b.numpy())


def test_residual_hand_values():
    """Two rows by hand: d/dt by (x+ - x-) / (2 dt), R1..R3 from the definitions."""
    dt = 0.1
    minus = np.array([[0.0, 1.0, 0.001], [1.0, -2.0, 0.0]])
    state = np.array([[0.1, 1.5, 0.002], [0.8, -2.5, 0.004]])
    plus = np.array([[0.3, 2.0, 0.005], [0.5, -3.0, 0.002]])
    k, c_n, v_s, mass, f_ext = 100.0, 10.0, 0.01, 2.0, np.array([50.0, -20.0])
    r1, r2, r3 = lugre_residuals(minus, state, plus, dt, k, c_n, v_s, mass, f_ext)
    d = (plus - minus) / (2 * dt)
    np.testing.assert_allclose(r1, [1.5 - 1.5, -2.5 - (-2.5)], atol=1e-12)
    np.testing.assert_allclose(r2, [mass * d[0, 1] + c_n * 1.5 + k * 0.1 - 50.0,
                                    mass * d[1, 1] + c_n * -2.5 + k * 0.8 + 20.0])
    np.testing.assert_allclose(r3, [d[0, 2] - 1.5 + 1.5 * 0.002 / v_s,
                                    d[1, 2] + 2.5 + 2.5 * 0.004 / v_s])
    assert r1[0] == pytest.approx(0.0) and d[0, 0] == pytest.approx(1.5)


def test_residuals_vanish_on_exact_polynomial_motion():
    # delta = t^2 (so v = 2t exactly for central differences); R1 must be 0 to round-off.
    t = np.linspace(0.1, 1.0, 10)
    dt = 0.01

    def st(tt):
        return np.stack([tt ** 2, 2 * tt, np.zeros_like(tt)], axis=1)
    r1, _, _ = lugre_residuals(st(t - dt), st(t), st(t + dt), dt, k=1.0, c_n=1.0, v_s=1.0,
                               mass=1.0, f_ext=0.0)
    assert np.max(np.abs(r1)) < 1e-12


def test_a_step_per_row_equals_the_scalar_step_row_by_row():
    """dt as an (N,) array (the onset stencil: training.objective.Problem.stencil): each row's
    residuals equal those of the scalar step it was given, numpy and torch alike."""
    mats = [lookup(MATERIALS, 'material_5')]
    m = mats[0]
    t = np.linspace(0.3, 4.7, 12)
    steps = np.where(np.arange(len(t)) % 3 == 0, 0.001, 0.01)
    rows = {}
    for h in (0.001, 0.01):
        sm, s0, sp, f = _truth_at(mats, t, h)
        rows[h] = (sm[0], s0[0], sp[0], f)
    pick = [np.where((steps == 0.001)[:, None], rows[0.001][i], rows[0.01][i]) for i in range(3)]
    f = rows[0.01][3]
    per_row = lugre_residuals(*pick, steps, m.k, m.c_n, m.v_s, PHYS.mass, f)
    per_row_t = lugre_residuals(*[torch.tensor(x) for x in pick], torch.tensor(steps), m.k, m.c_n,
                                m.v_s, PHYS.mass, torch.tensor(f))
    for h in (0.001, 0.01):
        sel = steps == h
        scalar = lugre_residuals(*rows[h][:3], h, m.k, m.c_n, m.v_s, PHYS.mass, f)
        for a, b, c in zip(per_row, per_row_t, scalar):
            np.testing.assert_array_equal(a[sel], c[sel])
            np.testing.assert_array_equal(b.numpy()[sel], c[sel])


def test_the_onset_is_unresolved_at_10_ms_and_resolved_at_1_ms():
    """Why loss.physics.onset_until exists: in the first 50 ms of contact (the response to the
    push's 150 N step, ringing at sqrt(k/m)) the ground truth's own R1 at the paper's 10 ms step
    is orders of magnitude above its level later on; a 1 ms step brings it down by ~h^2."""
    m = lookup(MATERIALS, 'material_5')
    onset, later = np.array([0.01, 0.02, 0.03, 0.04, 0.05]), np.linspace(0.6, 4.6, 41)
    rms = {}
    for name, t in (('onset', onset), ('later', later)):
        for h in (0.01, 0.001):
            sm, s0, sp, f = _truth_at([m], t, h)
            r1 = lugre_residuals(sm[0], s0[0], sp[0], h, m.k, m.c_n, m.v_s, PHYS.mass, f)[0]
            rms[name, h] = float(np.sqrt(np.mean(r1 ** 2)))
    assert rms['onset', 0.01] > 100 * rms['later', 0.01]
    assert rms['onset', 0.01] > 50 * rms['onset', 0.001]
