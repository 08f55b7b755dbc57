"""Study metrics against hand-computed values on small arrays."""
import math

import numpy as np
import pytest
import torch

from contact_estimator.physics.lugre import cone_violation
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
    assert cone_violation(f_n, f_t, mu).tolist() == [False, False, True, True]
    assert metrics.violation_rate(f_n, f_t, mu) == pytest.approx(0.5)
    assert metrics.violation_rate(f_n, f_t, mu, epsilon=0.05) == pytest.approx(0.0)


def test_ratios_and_reductions():
    assert metrics.relative_gap(1.05, 1.0) == pytest.approx(0.05)
    assert math.isnan(metrics.relative_gap(1.0, 0.0))


def test_mean_std_over_seeds():
    m, s, n = metrics.mean_std([1.0, 2.0, 3.0, float('nan')])
    assert (m, n) == (pytest.approx(2.0), 3)
    assert s == pytest.approx(1.0)     # sample std (ddof=1) of 1, 2, 3
    assert metrics.mean_std([5.0]) == (5.0, 0.0, 1)
    m, s, n = metrics.mean_std([])
    assert n == 0 and math.isnan(m)


def test_state_nmae_hand_values():
    """Truth = prediction + known offsets: per-material MAE / the given scale, averaged over materials."""
    from contact_estimator.data.protocol import Samples
    from contact_estimator.models.contact_model import ContactModel
    from contact_estimator.models.networks import ContactNet
    from contact_estimator.physics.materials import load_materials
    from contact_estimator.training.config import training_config
    cfg = training_config('quick')
    torch.manual_seed(3)
    MATERIALS = load_materials()
    model = ContactModel(ContactNet(cfg['architecture']), 'data', cfg, MATERIALS)
    mats = MATERIALS[:2]
    t = np.array([0.1, 0.2, 0.3, 0.4])
    rows, mi, ts, expect = [], [], [], []
    scales = {mats[0].name: np.array([0.5, 2.0, 0.01]), mats[1].name: np.array([0.1, 1.0, 0.02])}
    for i, (mat, off) in enumerate(zip(mats, (np.array([1e-3, 2e-3, 0.0]), np.array([0.0, 1e-2, 5e-3])))):
        pred = model.predict_state(mat, t).astype(np.float64)
        sign = np.where(np.arange(len(t)) % 2 == 0, 1.0, -1.0)[:, None]
        truth = pred + sign * off
        rows.append(truth)
        mi.append(np.full(len(t), i))
        ts.append(t)
        expect.append(off / scales[mat.name])
    samples = Samples(np.concatenate(mi), np.concatenate(ts), np.concatenate(rows),
                      np.zeros(2 * len(t)), np.concatenate(rows))
    np.testing.assert_allclose(metrics.state_nmae(model, mats, samples, scales), np.mean(expect, axis=0), rtol=1e-4)
    empty = samples.subset(np.zeros(len(samples), bool))
    assert metrics.state_nmae(model, mats, empty, scales) is None


def test_rms_residuals_pooled_hand_values():
    out = metrics.rms_residuals([3.0, 0.0], [4.0, 0.0], [0.0, 0.0])
    assert out['rms_r1'] == pytest.approx(math.sqrt(4.5))
    assert out['rms_r2'] == pytest.approx(math.sqrt(8.0))
    assert out['rms_r3'] == 0.0
    assert out['rms_residual'] == pytest.approx(math.sqrt(25.0 / 6))
