"""bench single_material's baseline (bench.single_material_baseline): its loss against a
closed-form oracle. A sinusoid of 100 rad/s stands in for the net's delta: its central
difference with step h is the derivative times sin(w h) / (w h), so R1 is known exactly for any
step per row (0.84 at the 10 ms grid spacing, 0.99 at 2 ms). With ours' onset stencil
(loss.physics.onset_until / onset_dt) the grid rows before onset_until take onset_dt."""
import numpy as np
import pytest
import torch

from contact_estimator.bench import single_material_baseline as smb
from contact_estimator.data.protocol import build_dataset

W = 100.0                                   # rad/s
LEVEL = np.array([0.12, 0.0, 0.002])        # delta, v, z: level
AMP = np.array([0.01, 0.0, 0.0])            # and amplitude of sin(W t); v = 0: R1 = d delta/dt
SCALE = np.array([0.1, 1.0, 0.01])


class Sinusoid(torch.nn.Module):
    def __init__(self):
        super().__init__()
        self.register_buffer('scale', torch.tensor(SCALE, dtype=torch.float32))

    def forward(self, t):
        s = torch.sin(W * t.double())[:, None]
        return (torch.tensor(LEVEL) + torch.tensor(AMP) * s).float()


def _expected(pb, steps):
    """data + R1 term (weight 1, the other residual weights 0) in closed form (float64)."""
    t = pb.t.numpy().astype(np.float64)
    y = LEVEL + AMP * np.sin(W * t)[:, None]
    data = np.mean(((y[pb.obs.numpy()] - pb.y.numpy()) / pb.y_std.numpy()) ** 2)
    tc = t[1:-1]
    d_delta = AMP[0] * W * np.cos(W * tc) * np.sin(W * steps) / (W * steps)
    return data + np.mean((d_delta / SCALE[1]) ** 2)


def _steps(grid, onset):
    return np.where(grid < onset[0], onset[1], 0.01) if onset[0] > 0 else np.full(len(grid), 0.01)


@pytest.mark.parametrize('onset', [(0.0, None), (0.1, 0.002)])
def test_baseline_loss_equals_the_closed_form(small, onset, monkeypatch):
    data, dcfg = small
    ds = build_dataset(data, 'dense', 0.01, 'interp', seed=0, dataset_cfg=dcfg)
    index = next(i for i, m in enumerate(ds.materials) if m.split == 'train')
    pb = smb._Problem(ds, index, 0.01, onset)
    grid = pb.t.numpy()[1:-1].astype(np.float64)
    assert (_steps(grid, onset) == 0.002).sum() == (10 if onset[0] > 0 else 0)   # 0 ... 90 ms
    monkeypatch.setattr(smb, 'RESIDUAL_WEIGHTS', (1.0, 0.0, 0.0))
    with torch.no_grad():
        got = float(smb._loss(Sinusoid(), pb, 1.0))
    np.testing.assert_allclose(got, _expected(pb, _steps(grid, onset)), rtol=2e-4)
    # the other scheme's closed form is well apart: the test tells the two apart
    other = (0.0, None) if onset[0] > 0 else (0.1, 0.002)
    assert abs(_expected(pb, _steps(grid, other)) - got) > 1e-3 * got     # 5x the rtol above


def test_baseline_refuses_a_step_other_than_its_grid(small):
    data, dcfg = small
    ds = build_dataset(data, 'dense', 0.01, 'interp', seed=0, dataset_cfg=dcfg)
    with pytest.raises(ValueError, match='grid spacing'):
        smb._Problem(ds, 0, 0.002)
