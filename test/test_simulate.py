"""Physics ground truth against independent oracles (test/oracles.py).

- delta, v: the closed-form solution of the linear subsystem (homogeneous + particular);
- z: a second, independent integration (torchode's Dopri5 at rtol=atol=1e-12, float64, batched).
"""
import numpy as np
import pytest
from oracles import (
    damping_regime,
    forcing_value,
    linear_response,
    max_rel_error,
    torchode_reference,
)

from contact_estimator.config import load_config
from contact_estimator.physics.lugre import (
    PhysicsConfig,
    cone_margin,
    cone_violation,
    contact_forces,
    simulate,
)
from contact_estimator.physics.materials import Material, load_materials

MATERIALS = load_materials()


@pytest.fixture(scope='module')
def cfg():
    return PhysicsConfig.from_config(load_config('dataset'))


@pytest.fixture(scope='module')
def traj(cfg):
    return simulate(MATERIALS, cfg)


@pytest.fixture(scope='module')
def reference_z(cfg):
    import torch
    threads = torch.get_num_threads()
    torch.set_num_threads(1)   # tiny tensors: threading only adds overhead
    try:
        ys, status, stats = torchode_reference(MATERIALS, cfg.mass, cfg.forcing.offset,
                                               cfg.forcing.terms, cfg.time_grid(),
                                               method='dopri5', rtol=1e-12, atol=1e-12)
    finally:
        torch.set_num_threads(threads)
    return ys, status, stats


def test_time_grid_forcing_and_initial_state(cfg, traj):
    assert len(traj.t) == 501 and traj.t[0] == 0.0 and abs(traj.t[-1] - 5.0) < 1e-12
    np.testing.assert_allclose(np.diff(traj.t), 0.01, rtol=0, atol=1e-12)
    terms = [(200.0, 0.3), (100.0, 0.8), (50.0, 1.5)]
    np.testing.assert_allclose(traj.f_ext, forcing_value(traj.t, 150.0, terms), rtol=0, atol=1e-9)
    assert traj.state.shape == (10, 501, 3)
    assert np.all(traj.state[:, 0] == 0.0)


@pytest.mark.parametrize('index', range(len(MATERIALS)), ids=[m.name for m in MATERIALS])
def test_delta_v_match_closed_form(cfg, traj, index):
    mat = MATERIALS[index]
    delta, v, _ = linear_response(traj.t, mat.k, mat.c_n, cfg.mass, cfg.forcing.offset,
                                  cfg.forcing.terms)
    assert max_rel_error(traj.state[index, :, 0], delta) <= 1e-6
    assert max_rel_error(traj.state[index, :, 1], v) <= 1e-6


def test_closed_form_oracle_solves_the_ode():
    """The oracle itself: starts at rest and satisfies m a + c v + k delta = F in every regime."""
    t = np.linspace(0.0, 5.0, 2001)
    terms = [(200.0, 0.3, 0.0), (100.0, 0.8, 0.4), (50.0, 1.5, 0.0)]
    cases = {'underdamped': (1000.0, 40.0, 1.0), 'overdamped': (1000.0, 400.0, 1.0),
             'critical': (1000.0, 2.0 * np.sqrt(1000.0), 1.0)}
    for regime, (k, c, m) in cases.items():
        assert damping_regime(k, c, m) == regime
        d, v, a = linear_response(t, k, c, m, 150.0, terms)
        assert abs(d[0]) < 1e-15 and abs(v[0]) < 1e-12
        force = forcing_value(t, 150.0, terms)
        np.testing.assert_allclose(m * a + c * v + k * d, force, rtol=0,
                                   atol=1e-9 * np.max(np.abs(force)))
        # v = delta' and a = v' (central differences, independent of the formulas): their
        # error vanishes at second order in h, i.e. the oracle's derivatives are the true ones
        errors = []
        for h in (1e-4, 1e-5):
            tf = np.arange(0.0, 1.0, h)
            df, vf, af = linear_response(tf, k, c, m, 150.0, terms)
            errors.append((np.max(np.abs((df[2:] - df[:-2]) / (2 * h) - vf[1:-1])),
                           np.max(np.abs((vf[2:] - vf[:-2]) / (2 * h) - af[1:-1]))))
        for coarse, fine in zip(*errors):
            assert fine < coarse / 50, (regime, errors)
        assert errors[1][0] < 2e-6 * np.max(np.abs(v)), (regime, errors)


@pytest.mark.parametrize('regime,c_n,mass', [('overdamped', 400.0, 1.0),
                                             ('critical', 2.0 * np.sqrt(1000.0 * 0.5), 0.5)])
def test_delta_v_closed_form_other_damping_regimes(regime, c_n, mass):
    mat = Material('test_material', k=1000.0, c_n=c_n, sigma0=80.0, mu=0.3, v_s=0.015)
    assert damping_regime(mat.k, mat.c_n, mass) == regime
    cfg = PhysicsConfig(mass=mass)
    tr = simulate([mat], cfg)
    delta, v, _ = linear_response(tr.t, mat.k, mat.c_n, mass, cfg.forcing.offset, cfg.forcing.terms)
    assert max_rel_error(tr.state[0, :, 0], delta) <= 1e-6
    assert max_rel_error(tr.state[0, :, 1], v) <= 1e-6


def test_z_matches_independent_dopri5(traj, reference_z):
    ys, status, _stats = reference_z
    assert np.all(status == 0), f'torchode reference failed: status {status}'
    np.testing.assert_allclose(ys[:, :, :2], traj.state[:, :, :2], rtol=0,
                               atol=1e-6 * np.max(np.abs(traj.state[:, :, :2])))
    err = np.max(np.abs(ys[:, :, 2] - traj.state[:, :, 2]), axis=1)
    assert np.all(err <= 1e-6), dict(zip([m.name for m in MATERIALS], err))
    # the bristle state stays inside its bound |z| < v_s (dz/dt = v - |v| z / v_s from z=0)
    v_s = np.array([m.v_s for m in MATERIALS])[:, None]
    assert np.all(np.abs(traj.state[:, :, 2]) <= v_s * (1 + 1e-9))
    # and the stiff z dynamics actually saturate: |z| reaches ~v_s for every material
    assert np.all(np.max(np.abs(traj.state[:, :, 2]), axis=1) > 0.99 * v_s[:, 0])


def test_solver_stats_sane(cfg, traj):
    sol = traj.solution
    assert sol.success and sol.message == ''
    assert 0 < sol.n_accepted <= sol.n_steps < cfg.max_steps
    # FSAL Tsit5: 1 initial evaluation + 1 for the starting step heuristic + 6 per step
    assert sol.n_f_evals == 2 + 6 * sol.n_steps
    assert (sol.n_steps - sol.n_accepted) / sol.n_steps < 0.2
    # every output time is a step end: at least one step per output interval
    assert sol.n_accepted >= len(traj.t) - 1
    # a looser tolerance needs fewer steps, a tighter one more
    loose = simulate(MATERIALS, PhysicsConfig(rtol=1e-6, atol=1e-6))
    tight = simulate(MATERIALS, PhysicsConfig(rtol=1e-10, atol=1e-10))
    assert loose.solution.n_steps < sol.n_steps < tight.solution.n_steps
    # and converges: the tight solution is within the default's claimed accuracy
    assert np.max(np.abs(tight.state - traj.state)) < 1e-6


def test_forces_and_cone(traj):
    k = np.array([m.k for m in MATERIALS])[:, None]
    sigma0 = np.array([m.sigma0 for m in MATERIALS])[:, None]
    np.testing.assert_array_equal(traj.f_n, k * traj.state[:, :, 0])
    np.testing.assert_array_equal(traj.f_t, sigma0 * traj.state[:, :, 2])
    f_n, f_t = contact_forces(np.array([0.01, 0.0, 0.002]), 1000.0, 80.0)
    assert f_n == pytest.approx(10.0) and f_t == pytest.approx(0.16)
    assert cone_margin(10.0, 2.0, 0.3) == pytest.approx(1.0)
    assert not cone_violation(10.0, 3.005, 0.3)      # within epsilon 0.01 N
    assert cone_violation(10.0, 3.02, 0.3)
    assert cone_violation(-10.0, -3.02, 0.3)         # |.| on both sides
