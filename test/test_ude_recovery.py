"""models.recovery.ude_recovery: c_n from a damping curve g(v), against hand values."""
import numpy as np
import pytest

from contact_estimator.models.recovery import ude_recovery


def test_ude_recovery_exact_linear_curve():
    v = np.linspace(-0.3, 0.3, 61)
    out = ude_recovery(v, 110.0 * v, c_n=100.0)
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
    out = ude_recovery(v, g, c_n=200.0)
    assert slope == pytest.approx(220.0)
    assert out['c_n_hat'] == pytest.approx(220.0)
    assert out['rel_err'] == pytest.approx(0.1)
    assert out['a'] == pytest.approx(50.0) and out['c'] == pytest.approx(200.0)
    assert abs(out['b']) < 1e-9
    # local slopes g/v: 250, 100, 100, 250 -> mean 175, population std 75
    assert out['cv_g'] == pytest.approx(75.0 / 175.0)
    assert 0.9 < out['corr'] < 1.0
