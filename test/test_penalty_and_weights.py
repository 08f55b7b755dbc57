"""models.residuals: the friction-cone penalty and the adaptive residual weights (hand values)."""
import pytest
import torch

from contact_estimator.models.residuals import AdaptiveResidualWeights, cone_penalty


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
