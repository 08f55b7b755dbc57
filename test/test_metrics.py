"""Study metrics against hand-computed values on small arrays."""
import math

import numpy as np
import pytest

from contact_estimator.study import metrics


def test_mae_and_rms_hand_values():
    assert metrics.mae([1.0, 2.0, 4.0], [1.5, 2.0, 1.0]) == pytest.approx((0.5 + 0 + 3) / 3)
    assert metrics.rms([3.0, -4.0]) == pytest.approx(math.sqrt((9 + 16) / 2))
    assert math.isnan(metrics.mae([], []))
    with pytest.raises(ValueError, match='shape mismatch'):
        metrics.mae([1.0, 2.0], [1.0])


def test_state_force_mae_uses_k_and_sigma0_per_row():
    true = np.array([[0.01, 1.0, 0.001], [0.02, -1.0, -0.002]])
    k = np.array([1000.0, 2000.0])
    sigma0 = np.array([100.0, 300.0])
    # true F_n = [10, 40], true F_t = [0.1, -0.6]
    out = metrics.state_force_mae(pred_delta=[0.011, 0.02], pred_v=[1.5, -1.0],
                                  pred_f_n=[12.0, 37.0], pred_f_t=[0.1, -0.2],
                                  true_state=true, k=k, sigma0=sigma0)
    assert out['mae_delta'] == pytest.approx(0.0005)
    assert out['mae_v'] == pytest.approx(0.25)
    assert out['mae_f_n'] == pytest.approx((2 + 3) / 2)
    assert out['mae_f_t'] == pytest.approx(0.4 / 2)
    assert metrics.normalized_mae([1.0, 3.0], [2.0, 2.0], 4.0) == pytest.approx(0.25)
    with pytest.raises(ValueError, match='scale'):
        metrics.normalized_mae([1.0], [1.0], 0.0)


def test_violation_rate_epsilon_rule():
    mu = np.array([0.5, 0.5, 0.5, 0.5])
    f_n = np.array([10.0, 10.0, -10.0, 0.0])
    # bound |F_t| <= 5 + 0.01: 5.0 inside, 5.005 inside (within eps), -5.02 outside (|F_n| used), 0.02 outside
    f_t = np.array([5.0, 5.005, -5.02, 0.02])
    assert metrics.violations(f_n, f_t, mu).tolist() == [False, False, True, True]
    assert metrics.violation_rate(f_n, f_t, mu) == pytest.approx(0.5)
    assert metrics.violation_rate(f_n, f_t, mu, epsilon=0.05) == pytest.approx(0.0)


def test_fd_residuals_hand_values():
    dt = 0.01
    state = np.array([[0.1, 2.0, 0.004]])
    minus = np.array([[0.08, 1.0, 0.003]])
    plus = np.array([[0.12, 3.0, 0.006]])
    # d delta/dt = 0.04/0.02 = 2, dv/dt = 2/0.02 = 100, dz/dt = 0.003/0.02 = 0.15
    r1, r2, r3 = metrics.fd_residuals(minus, state, plus, dt, f_ext=[50.0], k=100.0, c_n=10.0,
                                      v_s=0.01, mass=2.0)
    assert r1[0] == pytest.approx(2.0 - 2.0)
    assert r2[0] == pytest.approx(2.0 * 100 + 10.0 * 2.0 + 100.0 * 0.1 - 50.0)   # 180
    assert r3[0] == pytest.approx(0.15 - 2.0 + 2.0 * 0.004 / 0.01)              # -1.05
    out = metrics.rms_residuals([3.0, 0.0], [4.0, 0.0], [0.0, 0.0])
    assert out['rms_r1'] == pytest.approx(math.sqrt(4.5))
    assert out['rms_r2'] == pytest.approx(math.sqrt(8.0))
    assert out['rms_r3'] == 0.0
    assert out['rms_residual'] == pytest.approx(math.sqrt(25.0 / 6))


def test_fd_residuals_vanish_on_exact_polynomial_motion():
    # delta = t^2 (so v = 2t exactly for central differences); R1 must be 0 to round-off.
    t = np.linspace(0.1, 1.0, 10)
    dt = 0.01

    def st(tt):
        return np.stack([tt ** 2, 2 * tt, np.zeros_like(tt)], axis=1)
    r1, _, _ = metrics.fd_residuals(st(t - dt), st(t), st(t + dt), dt, f_ext=0.0, k=1.0, c_n=1.0,
                                    v_s=1.0)
    assert np.max(np.abs(r1)) < 1e-12


def test_ratios_and_reductions():
    assert metrics.relative_gap(1.05, 1.0) == pytest.approx(0.05)
    assert metrics.percent_reduction(0.10, 0.04) == pytest.approx(60.0)
    assert metrics.relative_improvement(2.0, 1.5) == pytest.approx(0.25)
    assert math.isnan(metrics.percent_reduction(0.0, 0.1))
    assert math.isnan(metrics.relative_gap(1.0, 0.0))


def test_ude_recovery_exact_linear_curve():
    v = np.linspace(-0.3, 0.3, 61)
    out = metrics.ude_recovery(v, 110.0 * v, c_n=100.0)
    assert out['c_n_hat'] == pytest.approx(110.0)
    assert out['rel_err'] == pytest.approx(0.10)
    assert out['a'] == pytest.approx(110.0)
    assert abs(out['b']) < 1e-8 and abs(out['c']) < 1e-6
    assert out['cv_g'] == pytest.approx(0.0, abs=1e-12)
    assert out['corr'] == pytest.approx(1.0)


def test_ude_recovery_cubic_hand_values():
    # g = 50 v + 200 v^3 on v = (-1, -0.5, 0.5, 1): the cubic fit is exact (a=50, b=0, c=200);
    # the straight-line slope is sum(v g)/sum(v^2) (symmetric grid, zero intercept):
    v = np.array([-1.0, -0.5, 0.5, 1.0])
    g = 50 * v + 200 * v ** 3
    slope = np.sum(v * g) / np.sum(v ** 2)     # (2*250 + 2*0.5*50) / 2.5 = 220
    out = metrics.ude_recovery(v, g, c_n=200.0)
    assert slope == pytest.approx(220.0)
    assert out['c_n_hat'] == pytest.approx(220.0)
    assert out['rel_err'] == pytest.approx(0.1)
    assert out['a'] == pytest.approx(50.0) and out['c'] == pytest.approx(200.0)
    assert abs(out['b']) < 1e-9
    # local slopes g/v: 250, 100, 100, 250 -> mean 175, population std 75
    assert out['cv_g'] == pytest.approx(75.0 / 175.0)
    assert 0.9 < out['corr'] < 1.0


def test_mean_std_over_seeds():
    m, s, n = metrics.mean_std([1.0, 2.0, 3.0, float('nan')])
    assert (m, n) == (pytest.approx(2.0), 3)
    assert s == pytest.approx(1.0)     # sample std (ddof=1) of 1, 2, 3
    assert metrics.mean_std([5.0]) == (5.0, 0.0, 1)
    m, s, n = metrics.mean_std([])
    assert n == 0 and math.isnan(m)
