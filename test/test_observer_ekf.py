"""observer.ekf: the EKF converges on LuGre streams, its transition matrix is the exact Jacobian
of its discrete map, any dt works, channels and R are configurable, the outputs are consistent,
and the UKF comparison on an abrupt start."""
import functools
import math
from dataclasses import replace

import numpy as np
import pytest

from contact_estimator.observer import ContactEKF, ContactUKF, ProcessModel, run_filter
from contact_estimator.observer.process import ProcessNoise

from observer_helpers import ONSET_PUSH, material, ratios, stream


def _run(s, std, model, channels=('delta', 'v'), **kw):
    idx = [('delta', 'v', 'z').index(c) for c in channels]
    f = ContactEKF(model, channels, noise_std=std[idx], **kw)
    return run_filter(f, s.t, s.f_ext, s.measured), f


@pytest.mark.parametrize('name', ['material_1', 'material_5', 'material_9', 'outside_1', 'outside_3'])
@pytest.mark.parametrize('c0', [1.3, 0.7])
def test_converges_on_lugre_streams(name, c0):
    s, std = stream(name, forcing=ONSET_PUSH, t_end=5.5)
    m = s.material
    out, _ = _run(s, std, ProcessModel.lugre(m, c0 * m.c_n))
    rn, rt = ratios(s, out)
    assert rn <= 0.15 and rt <= 0.3
    i2 = np.searchsorted(s.t, 2.5)
    assert np.max(np.abs(out['c'][i2:] / m.c_n - 1)) <= 0.02
    # the reported 1 sigma is consistent with the actual error: conservative by up to ~4x on the
    # stiffest materials (Q dominates the tiny delta error there), never overconfident by > 3x
    e = (out['f_n'] - m.k * s.true_state[:, 0])[100:] / out['sigma_fn'][100:]
    assert 0.2 < np.std(e) < 3.0
    assert np.all(out['sigma_c'][i2:] > 0)


def _fd_jacobian(f, x0, dt, F0, F1, Fm, eps):
    def step(x):
        f.reset(x0=x, P0_diag=[0.0] * len(x))
        f.predict(dt, F0, F1, Fm)
        return np.array(f.x)
    J = np.zeros((len(x0), len(x0)))
    for j in range(len(x0)):
        xp, xm = list(x0), list(x0)
        xp[j] += eps[j]
        xm[j] -= eps[j]
        J[:, j] = (step(xp) - step(xm)) / (2 * eps[j])
    step(x0)
    return J, np.array(f.phi)


@pytest.mark.parametrize('n_params', [1, 2])
@pytest.mark.parametrize('learned', [False, True])
def test_transition_matrix_is_the_jacobian_of_the_step(n_params, learned):
    m = material('material_4')
    pm = ProcessModel(m.k, m.sigma0, m.mu, m.v_s, m.c_n, n_params=n_params, b2=30.0 if (learned or n_params == 2) else 0.0)
    if learned:
        pm.b3, pm.d_ref, pm.v_ref = 5.0, 100.0 / m.k, 1.0
        pm.res_w = (0.02, -0.01, 0.005, 0.003, -0.001, 0.002)
    f = ContactEKF(pm, ('delta', 'v'), noise_std=(1e-4, 1e-3))
    # no velocity reversal inside the step (there the z mean is split at the zero crossing and
    # the z row keeps the unsplit derivative: exact elsewhere); 2 substeps at this stiffness
    x0 = [0.02, 0.5, 0.002] + [0.1, -0.05][:n_params]
    J, phi = _fd_jacobian(f, x0, 0.01, 380.0, 400.0, 391.0, [1e-7, 1e-6, 1e-8, 1e-6, 1e-6][:3 + n_params])
    assert phi.shape == (3, 3 + n_params)
    np.testing.assert_allclose(phi, J[:3], rtol=1e-4, atol=1e-7)
    np.testing.assert_allclose(J[3:], np.eye(3 + n_params)[3:], atol=1e-9)


@pytest.mark.parametrize('n_params', [1, 2])
def test_accel_partials_match_finite_differences(n_params):
    pm = ProcessModel(5000.0, 300.0, 0.5, 0.008, 100.0, b2=20.0, b3=3.0, n_params=n_params,
                      res_w=(0.03, -0.02, 0.01, 0.004, -0.002, 0.005), d_ref=0.02, v_ref=1.4)
    d, v, r1, r2, F = 0.03, -0.2, 1.1, 0.9, 150.0
    a, ad, av, g1, g2 = pm.accel(d, v, r1, r2, F)
    h = 1e-7
    num = lambda i, dx: (pm.accel(*[x + dx if k == i else x for k, x in enumerate((d, v, r1, r2, F))])[0]
                         - pm.accel(*[x - dx if k == i else x for k, x in enumerate((d, v, r1, r2, F))])[0]) / (2 * dx)
    assert ad == pytest.approx(num(0, h), rel=1e-6)
    assert av == pytest.approx(num(1, h), rel=1e-6)
    # d/d theta = rho d/d rho
    assert g1 == pytest.approx(r1 * num(2, h), rel=1e-6)
    assert g2 == pytest.approx(r2 * num(3, h), rel=1e-6)
    if n_params == 2:    # the effect's scale multiplies the nonlinear damping and the residual
        assert pm.accel(d, v, r1, 0.0, F)[0] == pytest.approx((-r1 * 100.0 * v - 5000.0 * d + F) / 1.0)
    assert a == pytest.approx(pm.accel_array(np.array([d]), np.array([v]), r1, r2, F)[0])


def test_any_dt_1khz_and_jitter():
    m = material('material_8')
    s, std = stream('material_8', t_end=3.0, dt=0.001, seed=4, forcing=ONSET_PUSH)
    out, _ = _run(s, std, ProcessModel.lugre(m, 1.3 * m.c_n))
    rn, rt = ratios(s, out)
    assert rn < 0.15 and rt < 0.3 and abs(out['c'][-1] / m.c_n - 1) < 0.02
    rng = np.random.default_rng(1)
    t = np.concatenate([[0.0], np.cumsum(rng.uniform(0.005, 0.015, 500))])
    s2, std2 = stream('material_8', seed=9, forcing=ONSET_PUSH, t=t)
    out2, _ = _run(s2, std2, ProcessModel.lugre(m, 1.3 * m.c_n))
    rn, rt = ratios(s2, out2)
    assert rn < 0.15 and rt < 0.3 and abs(out2['c'][-1] / m.c_n - 1) < 0.02


def test_channels_configurable_and_adaptive_R():
    s, std = stream('material_3', seed=8)
    m = s.material
    out, _ = _run(s, std, ProcessModel.lugre(m, m.c_n), channels=('delta', 'v', 'z'))
    assert np.nanmean(out['n_meas'][1:]) == 3
    # with z measured, F_t beats raw sigma0 z_meas
    assert ratios(s, out)[1] < 0.5
    # adaptive R from a 3x wrong guess converges towards the true noise
    f = ContactEKF(ProcessModel.lugre(m, m.c_n), ('delta', 'v'), noise_std=3 * std[:2],
                   adaptive_R=True, tau_R=1.0)
    run_filter(f, s.t, s.f_ext, s.measured)
    est = np.sqrt(f.R) / std[:2]
    assert np.all((est > 0.7) & (est < 1.4))
    # a missing sample (NaN) is skipped, not fatal
    meas = s.measured.copy()
    meas[200, 0] = np.nan
    f = ContactEKF(ProcessModel.lugre(m, m.c_n), ('delta', 'v'), noise_std=std[:2])
    out = run_filter(f, s.t, s.f_ext, meas)
    assert out['n_meas'][200] == 1 and np.isfinite(out['f_n']).all()


def test_bad_configuration_is_refused_with_the_reason():
    pm = ProcessModel.lugre(material('material_2'), 70.0)
    with pytest.raises(ValueError, match='channels'):
        ContactEKF(pm, ('delta', 'F'), noise_std=(1.0, 1.0))
    with pytest.raises(ValueError, match='noise_std'):
        ContactEKF(pm, ('delta', 'v'))
    with pytest.raises(ValueError, match='noise_std'):
        ContactEKF(pm, ('delta', 'v'), noise_std=(1e-4, 0.0))
    with pytest.raises(ValueError, match='c_prior'):
        ProcessModel(1000.0, 80.0, 0.3, 0.015, -1.0)
    f = ContactEKF(pm, ('delta', 'v'), noise_std=(1e-4, 1e-3))
    f.update(0.01, 0.0, 0.0, (0.0, 0.0))
    before = (list(f.x), [row[:] for row in f.P])
    for dt, f0, f1 in ((0.0, 0.0, 0.0), (-0.01, 0.0, 0.0), (math.nan, 0.0, 0.0), (0.01, 0.0, math.inf)):
        with pytest.raises(ValueError, match='dt must be finite and > 0'):
            f.update(dt, f0, f1, (0.0, 0.0))
    assert (f.x, f.P) == before                      # a refused sample changes nothing
    assert math.isfinite(f.update(0.01, 0.0, 1.0, (0.0, 0.0)).f_n)


def test_margin_and_probability_of_admissibility():
    s, std = stream('material_2', seed=2)
    m = s.material
    out, _ = _run(s, std, ProcessModel.lugre(m, m.c_n))
    np.testing.assert_allclose(out['margin'], m.mu * np.abs(out['f_n']) - np.abs(out['f_t']))
    assert np.all((out['p_admissible'] >= 0) & (out['p_admissible'] <= 1))
    p = 0.5 * (1 + np.vectorize(math.erf)(out['margin'] / out['sigma_margin'] / math.sqrt(2)))
    np.testing.assert_allclose(out['p_admissible'], p)
    # the truth is admissible throughout (the reduced LuGre z is bounded by v_s): p is high
    assert np.mean(out['p_admissible'][50:] > 0.5) > 0.95


def test_two_parameters_identify_linear_and_quadratic_damping():
    """With the quadratic effect in the truth and the structure known, both coefficients start
    30 % off and are identified online (a multi-sine excites both)."""
    from contact_estimator.observer.baselines import truth_process_model
    from contact_estimator.physics.lugre import Unmodelled
    eff = Unmodelled('quadratic')
    s, std = stream('material_7', forcing=ONSET_PUSH, t_end=10.5, effect=eff)
    m = s.material
    exact = truth_process_model(m, eff)
    pm = ProcessModel(m.k, m.sigma0, m.mu, m.v_s, 1.3 * m.c_n, b2=0.7 * exact.b2, n_params=2)
    out, _ = _run(s, std, pm)
    assert abs(out['c'][-1] / m.c_n - 1) < 0.05
    assert abs(0.7 * out['effect'][-1] - 1) < 0.1      # the effect's scale: 1/0.7 identified
    assert ratios(s, out)[0] < 0.15


def test_abrupt_start_ekf_and_ukf():
    """The paper push starts with a 150 N step at t = 0; on the stiff material_5 with c 30 % high
    (k 15000, c 260: overdamped, near critical) both filters identify c within 2 % (EKF 0.6 %).
    This was the EKF's known failure (c 8 % off, F_n 0.41x raw) until overdamped substeps were
    held to the accuracy bound (ContactEKF._n_sub): its open-loop prediction was biased, not its
    linearisation."""
    s, std = stream('material_5')
    m = s.material
    e, _ = _run(s, std, ProcessModel.lugre(m, 1.3 * m.c_n))
    f = ContactUKF(ProcessModel.lugre(m, 1.3 * m.c_n), ('delta', 'v'), noise_std=std[:2])
    u = run_filter(f, s.t, s.f_ext, s.measured)
    i2 = np.searchsorted(s.t, 2.0)
    assert np.max(np.abs(u['c'][i2:] / m.c_n - 1)) <= 0.02
    assert ratios(s, u)[0] <= 0.15
    assert np.max(np.abs(e['c'][i2:] / m.c_n - 1)) <= 0.02
    assert ratios(s, e)[0] <= 0.15


def test_process_noise_tied_to_the_measurement_noise():
    pm = ProcessModel.lugre(material('material_5'), 200.0)
    qa, qz, qth = ProcessNoise().densities(pm, 1e-5, 1e-4)
    # force equivalent: min(k r_delta, m r_v / dt) = min(0.15, 0.01) N
    assert qa == pytest.approx((0.01 * 0.01) ** 2 * 0.01)
    assert qth == pytest.approx(0.001 ** 2) and qz == pytest.approx((0.05 * 0.002) ** 2)
    assert ProcessNoise(q_force=2.0).densities(pm, 1e-5)[0] == 2.0


def test_unrolled_covariance_equals_the_matrix_product():
    m = material('material_4')
    for n_params in (1, 2):
        pm = ProcessModel(m.k, m.sigma0, m.mu, m.v_s, m.c_n, b2=30.0, n_params=n_params)
        f = ContactEKF(pm, ('delta', 'v'), noise_std=(1e-4, 1e-3))
        rng = np.random.default_rng(0)
        A = rng.normal(size=(3 + n_params, 3 + n_params))
        f.reset(x0=[0.02, 0.5, 0.002] + [0.1] * n_params)
        f.P = (A @ A.T * 1e-4).tolist()
        P0 = [row[:] for row in f.P]
        f.predict(0.01, 380.0, 400.0, 391.0)
        n, dt = 3 + n_params, 0.01
        Phi = np.eye(n)
        Phi[:3] = np.array(f.phi)              # the step's Jacobian rows; theta rows identity
        Q = np.zeros((n, n))
        Q[:2, :2] = f.qa * np.array([[dt ** 3 / 3.0, dt * dt / 2.0], [dt * dt / 2.0, dt]])
        Q[2, 2] = f.qz * dt
        Q[3:, 3:] = np.eye(n_params) * f._qth_step * dt
        np.testing.assert_allclose(np.array(f.P), Phi @ np.array(P0) @ Phi.T + Q, rtol=1e-10,
                                   atol=1e-18)


def test_substeps_follow_the_stiffening_of_nonlinear_damping():
    """A staircase with two-sample rises on quadratic damping (k 3000, c_n 160; 0.6 m/s after a
    258 N step): the true process model's EKF keeps c within 1 % and its NIS per sample bounded.
    With the substep count chosen at the step's start only (v = 0: 2 substeps), RK4 was unstable
    at the end's damping (NIS 16 700, c 23 % off)."""
    from contact_estimator.observer.baselines import truth_process_model
    from contact_estimator.physics.lugre import Unmodelled
    from contact_estimator.physics.materials import Material
    from contact_estimator.physics.pushes import PiecewiseLinear
    m = Material('stiffening', 3000.0, 160.0, 300.0, 0.5, 0.005, 'zero_shot')
    eff = Unmodelled('quadratic')
    push = PiecewiseLinear((0.0, 0.5, 0.52, 2.5, 2.52, 4.5, 4.52, 6.0),
                           (0.0, 0.0, 120.0, 120.0, 378.0, 378.0, 36.0, 36.0))
    s, std = stream(m, forcing=push, t_end=6.0, effect=eff)
    pm = replace(truth_process_model(m, eff), n_params=2, c_prior_std=0.3)
    out, _ = _run(s, std, pm)
    after = s.t >= 1.0
    assert np.max(np.abs(out['c'][after] / m.c_n - 1)) < 0.01
    assert np.max(out['nis'][after]) < 60.0
    assert ratios(s, out)[0] < 0.15


def test_force_interpolation_exact_on_grid_corners_and_smooth_at_inflections():
    """ForceInterpolator against the force itself (the oracle): exact on piecewise-linear commands
    with knots on the sample grid (single corners, two-sample rises, 3-sample ramps), and at the
    inflection of a smooth onset within the cubic's own error (not the linear fallback's)."""
    from contact_estimator.observer.force import ForceInterpolator
    from contact_estimator.physics.pushes import Onset, PiecewiseLinear
    dt = 0.01
    t = dt * np.arange(301)

    def errors(force):
        f = np.asarray(force(t), float)
        fi = ForceInterpolator('cubic')
        err = []
        for i in range(1, len(t)):
            fm = fi.mid(dt, f[i - 1], f[i])
            fm = 0.5 * (f[i - 1] + f[i]) if fm is None else fm
            err.append(abs(fm - float(force(t[i - 1] + dt / 2))))
        return np.array(err)

    stairs = PiecewiseLinear((0.0, 0.5, 0.52, 1.0, 1.01, 1.5, 1.53, 2.0, 2.5, 3.0),
                             (0.0, 0.0, 120.0, 120.0, 378.0, 378.0, 36.0, 50.0, 10.0, 10.0))
    assert errors(stairs).max() < 1e-9 * 378.0
    onset = Onset(lambda _t: 90.0, 0.5)        # 0.2 s C2 fade-in to 90 N
    e = errors(onset)
    mid_rise = slice(53, 70)                  # past the start's kink, around the inflection
    assert e[mid_rise].max() < 0.01           # the cubic: ~0.007 N; linear there: 0.06 N


@pytest.mark.parametrize('c_n', [250.0, 400.0, 2000.0])
def test_open_loop_prediction_matches_the_closed_form_when_overdamped(c_n):
    """predict() alone (no correction) against the closed-form response of the linear oscillator
    (oracles.linear_response) under a multi-sine push, 100 Hz, k 15000: near critical damping
    (c 250: eigenvalues -100 and -150 /s), overdamped (400) and strongly overdamped (2000). With
    overdamped steps held only to RK4's stability (|lambda h| <= 2) the velocity was off by up
    to 28 % of its amplitude near critical damping and 8 % at c 400 (now 0.14 % and 0.008 %)."""
    from oracles import linear_response
    from contact_estimator.physics.materials import Material
    m = Material('overdamped', 15000.0, c_n, 700.0, 0.8, 0.002, 'zero_shot')
    terms = ((40.0, 1.5, 0.3), (25.0, 3.0, 1.1))
    t = np.arange(0.0, 2.0 + 1e-9, 0.01)
    d, v, _ = linear_response(t, m.k, c_n, 1.0, 100.0, terms)
    force = 100.0 + sum(a * np.sin(2 * np.pi * f * t + p) for a, f, p in terms)
    f = ContactEKF(ProcessModel.lugre(m, c_n, c_prior_std=1e-9), ('delta', 'v'),
                   noise_std=np.array([1e-6, 1e-4]), noise=ProcessNoise(rw_theta=0.0))
    f.reset([0.0, 0.0])
    f.x[0] = f.x[1] = 0.0
    err = []
    for i in range(1, len(t)):
        f.predict(t[i] - t[i - 1], force[i - 1], force[i],
                  fm=100.0 + sum(a * np.sin(2 * np.pi * fr * (t[i] - 0.005) + p)
                                 for a, fr, p in terms))
        err.append(abs(f.x[1] - v[i]))
    assert max(err) < 2e-3 * np.max(np.abs(v))


@pytest.mark.parametrize('rw_excitation,grows', [(3.0, False), (0.0, True)])
def test_the_damping_walk_does_not_widen_its_covariance_at_rest(rw_excitation, grows):
    """ProcessNoise.rw_excitation: at rest (v = 0: no information on the damping) 1 s of
    prediction leaves P_theta unchanged; with the walk always on (0) it grows by rw^2 t."""
    m = material('material_4')
    noise = ProcessNoise(rw_excitation=rw_excitation)
    f = ContactEKF(ProcessModel.lugre(m, m.c_n), ('delta', 'v'), noise_std=np.array([1e-5, 1e-4]),
                   noise=noise)
    f.reset([0.0, 0.0])
    p0 = f.P[3][3]
    for _ in range(100):
        f.predict(0.01, 0.0, 0.0)
    assert f.x[1] == 0.0
    assert f.P[3][3] - p0 == pytest.approx(noise.rw_theta ** 2 * 1.0 if grows else 0.0, abs=1e-12)
    share = ProcessNoise.excitation(1.5e-4, f.v_excite)      # v at 1.5 of its noise std (1e-4)
    assert ProcessNoise.excitation(3.1e-4, f.v_excite) == 1.0
    assert share == pytest.approx(1.0 if grows else 0.5)


@functools.lru_cache(maxsize=1)
def _held_out_staircase():
    """(stream, true F_t, raw F_t MAE) of the held-out evaluation's step01/material_1/s0.01/none."""
    from contact_estimator.observer.evalset import build_cases, eval_config, simulate_cases
    cfg = eval_config()
    name = 'step01/material_1/s0.01/none'
    es = simulate_cases([c for c in build_cases(cfg) if c.name == name], cfg)[name]
    s = es.series
    truth = s.material.sigma0 * s.true_state[:, 2]
    return es, truth, np.mean(np.abs(s.material.sigma0 * s.measured[:, 2] - truth))


def test_a_staircase_keeps_f_t_better_when_the_walk_pauses_in_the_dwells():
    """A staircase of the held-out observer evaluation (step01, material_1, sigma 0.01, LuGre
    data), the filter with the true model adapting c from the truth (the damping floor): with the
    walk always on, c wanders in the dwells and z, frozen at v = 0, keeps the error (F_t 0.68x
    raw); with the dwell-aware walk 0.43x. The damping stays within 0.5 % either way."""
    from contact_estimator.observer.baselines import truth_process_model
    es, truth, raw = _held_out_staircase()
    s = es.series
    ft, c_err = {}, {}
    for rw_excitation in (0.0, 3.0):
        pm = replace(truth_process_model(s.material, es.case.effect), c_prior_std=0.3)
        f = ContactEKF(pm, ('delta', 'v'), noise_std=es.noise_std[:2],
                       noise=ProcessNoise(rw_excitation=rw_excitation))
        out = run_filter(f, s.t, s.f_ext, s.measured)
        ft[rw_excitation] = np.mean(np.abs(out['f_t'] - truth)) / raw
        after = s.t >= es.case.profile.t_contact + 2.0
        c_err[rw_excitation] = np.max(np.abs(out['c'][after] / s.material.c_n - 1))
    assert ft[3.0] < 0.7 * ft[0.0]
    assert max(c_err.values()) < 0.005


def test_f_t_on_a_staircase_needs_the_damping_within_a_tenth_of_a_percent():
    """Why the F_t target's reachable verdict also takes the adapting floor (observer.targets): on
    this staircase (held-out step01, material_1, sigma 0.01, LuGre data) the true-c EKF meets
    F_t <= 0.3x raw with c exact (0.115x), but not with c pinned 0.1 % low (0.89x), and 0.3 % off
    gives 2.3-2.4x; the stream identifies c online only to 0.19 % (every adapting filter 0.42-0.48x)."""
    from contact_estimator.observer.baselines import truth_process_model
    es, truth, raw = _held_out_staircase()
    s = es.series
    pm = replace(truth_process_model(s.material, es.case.effect), c_prior_std=1e-9)
    ft = {}
    for off in (0.0, -0.001, -0.003, 0.003):
        f = ContactEKF(pm.with_prior(pm.c_prior * (1.0 + off)), ('delta', 'v'), noise_std=es.noise_std[:2],
                       noise=ProcessNoise(rw_theta=0.0))
        ft[off] = np.mean(np.abs(run_filter(f, s.t, s.f_ext, s.measured)['f_t'] - truth)) / raw
    assert ft[0.0] < 0.2
    assert ft[-0.001] > 0.3 * 2
    assert min(ft[-0.003], ft[0.003]) > 1.5


@pytest.mark.parametrize('posterior', [True, False])
@pytest.mark.parametrize('adaptive_R', [False, True])
@pytest.mark.parametrize('v,partial', [(0.0, False), (2e-4, False), (5e-4, True), (1e-3, False)])
def test_partial_update_of_theta_is_the_joseph_form_of_the_scaled_gain(v, partial, adaptive_R, posterior):
    """ContactEKF.correct: the theta rows take the gain e K with e = min(1, (|v| - 3 sd(v)) /
    v_excite) clipped at 0 (v noise 1e-4, v_excite 3e-4), v and sd(v) after this sample's v
    measurement (posterior False: the predicted ones); mean and covariance equal the
    sequential Joseph form (I - B K H) P (I - B K H)^T + B K R K^T B, B = diag(1, 1, 1, e, e),
    in numpy. With adaptive R too (R adapts after each channel's update: the same x and P; the
    adaptation once overwrote e with the delta residual, and the node, whose noise defaults to
    adaptive, then hardly learned the damping)."""
    m = material('material_4')
    pm = replace(ProcessModel.lugre(m, m.c_n), b2=500.0, n_params=2)
    std = np.array([1e-5, 1e-4])
    f = ContactEKF(pm, ('delta', 'v'), noise_std=std, adaptive_R=adaptive_R, excitation_posterior=posterior)
    rng = np.random.default_rng(3)
    A = np.array([1e-5, 3e-5, 1e-4, 0.3, 0.3])[:, None] * rng.normal(size=(5, 5))
    P0 = A @ A.T + np.diag([1e-11, 1e-10, 1e-9, 0.01, 0.01])
    x0 = np.array([1e-3, v, 2e-4, 0.1, -0.2])
    f.x, f.P = x0.tolist(), P0.tolist()
    f._t_since_reset = 1.0                     # past the start-up gate
    y = np.array([1e-3 + 2e-5, v - 1.5e-4])
    f.correct(y, 0.01)
    v_gate, p_gate = v, P0[1, 1]
    if posterior:      # the scalar update of v alone, with the R before this sample
        gain = P0[1, 1] / (P0[1, 1] + std[1] ** 2)
        v_gate, p_gate = v + gain * (y[1] - v), P0[1, 1] * (1.0 - gain)
    e = min(1.0, max(0.0, abs(v_gate) - 3.0 * math.sqrt(p_gate)) / 3e-4)
    assert (0.0 < e < 1.0) == partial
    B = np.diag([1.0, 1.0, 1.0, e, e])
    x, P = x0.copy(), P0.copy()
    for j, i in enumerate((0, 1)):             # sequential scalar updates, the oracle's own way
        H = np.zeros((1, 5))
        H[0, i] = 1.0
        S = (H @ P @ H.T)[0, 0] + std[j] ** 2
        K = B @ (P @ H.T / S)
        x = x + (K * (y[j] - x[i])).ravel()
        IKH = np.eye(5) - K @ H
        P = IKH @ P @ IKH.T + K @ K.T * std[j] ** 2
    np.testing.assert_allclose(f.x, x, rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(np.array(f.P), P, rtol=1e-7, atol=1e-12 * np.abs(P).max())
    if e == 0.0:
        assert f.x[3:] == [0.1, -0.2] and np.allclose(np.array(f.P)[3:, 3:], P0[3:, 3:], rtol=1e-12)


@pytest.mark.parametrize('name', ['material_5', 'material_9', 'outside_3'])
def test_a_wide_damping_prior_is_still_identified(name):
    """The partial update's gate reads the velocity after this sample's v measurement. On the
    prediction alone, the damping's own uncertainty (c_prior_std 1.0, the prior 2x c_n) made the
    velocity look insignificant in the very transients that identify the damping: c stayed at the
    prior or ran to the bound (measured 49 %, 100 %, 100 % off from 2.5 s); now 0.30-0.34 %, as
    with the default prior spread 0.3."""
    m = material(name)
    s, std = stream(name, t_end=5.0, dt=0.01, forcing=ONSET_PUSH)
    err = {}
    for posterior in (True, False):
        f = ContactEKF(ProcessModel.lugre(m, 2.0 * m.c_n, c_prior_std=1.0), ('delta', 'v'),
                       noise_std=std[:2], excitation_posterior=posterior)
        out = run_filter(f, s.t, s.f_ext, s.measured)
        err[posterior] = np.max(np.abs(out['c'][s.t >= 2.5] / m.c_n - 1.0))
    assert err[True] < 0.01
    assert err[False] > 0.2


@pytest.mark.parametrize('excitation_update', [True, False])
def test_measurement_noise_at_rest_leaves_the_damping_prior(excitation_update):
    """Before contact (F = 0, true state 0, 1 s of noisy delta and v at 100 Hz, stiff material
    with an effect) nothing is known about the damping. The partial update keeps theta's prior
    (mean 0, sd 0.3) on every noise draw; the full update reads the noise as motion and narrows
    it (measured: sd 0.10-0.26 on these 5 draws, theta up to 0.38)."""
    m = material('outside_3')
    pm = replace(ProcessModel.lugre(m, 0.5 * m.c_n), b2=3000.0, n_params=2)
    std = np.array([1.4e-4, 3.5e-4])         # sigma 0.02 of a 130 N / 0.02 m/s stream
    sds, thetas = [], []
    for seed in range(5):
        rng = np.random.default_rng(seed)
        f = ContactEKF(pm, ('delta', 'v'), noise_std=std, excitation_update=excitation_update)
        meas = rng.normal(size=(101, 2)) * std
        run_filter(f, np.arange(101) * 0.01, np.zeros(101), np.column_stack([meas, np.zeros(101)]))
        sds.append(math.sqrt(f.P[3][3]))
        thetas.append(max(abs(a) for a in f.x[3:]))
    if excitation_update:
        assert min(sds) > 0.299 and max(thetas) < 0.005
    else:
        assert max(sds) < 0.27 and max(thetas) > 0.1
