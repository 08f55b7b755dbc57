"""models.networks: Fourier features, the paper's layer sizes, and what a model may see."""
import math

import numpy as np
import pytest
import torch

from contact_estimator.models.contact_model import ContactModel
from contact_estimator.models.networks import DESCRIPTOR_DIM, ContactNet, FourierTime, parse_omegas
from contact_estimator.physics.materials import (
    DESCRIPTOR_KEYS,
    PARAMETER_KEYS,
    Material,
    load_materials,
)
from contact_estimator.training.config import training_config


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


def test_c_n_is_no_input_of_the_nets():
    """The UDE must discover c_n: the descriptor (the nets' only material input) excludes it, and a
    model's prediction does not change when only c_n of a material changes."""
    assert 'c_n' in PARAMETER_KEYS and 'c_n' not in DESCRIPTOR_KEYS
    assert DESCRIPTOR_DIM == len(DESCRIPTOR_KEYS)
    cfg = training_config('quick')
    torch.manual_seed(0)
    model = ContactModel(ContactNet(cfg['architecture'], ude=True), 'ude', cfg, load_materials())
    base = load_materials()[1]
    other = Material(**{**base.to_dict(), 'c_n': 3.0 * base.c_n})
    t = np.linspace(0.0, 5.0, 51)
    np.testing.assert_array_equal(model.predict(base, t).state(), model.predict(other, t).state())
    assert model.damping_coefficient(base) == model.damping_coefficient(other)
    first = model.net.embedding.net[0]
    assert first.in_features == len(DESCRIPTOR_KEYS)
