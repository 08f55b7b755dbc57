"""models.contact_model.ContactModel: prediction API, UDE recovery, checkpoints and refusals.

Oracles: hand-computed forces and margins; the numpy path against the torch modules.
"""
import numpy as np
import pytest
import torch

from contact_estimator.models.contact_model import ContactModel, config_differences
from contact_estimator.models.networks import ContactNet
from contact_estimator.physics.materials import load_materials, lookup
from contact_estimator.training.config import training_config

MATERIALS = load_materials()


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


def test_backend_torch_on_a_device_agrees_with_numpy_or_is_refused_with_the_reason():
    model = _untrained_model()
    t = np.linspace(0, 5, 33)
    ref = model.predict('material_2', t).state()
    assert model.to('cpu') is model
    np.testing.assert_allclose(model.predict('material_2', t, backend='torch').state(), ref,
                               rtol=1e-4, atol=1e-6)
    with pytest.raises(ValueError, match="device must be 'cpu' or 'cuda"):
        model.to('tpu')
    if not torch.cuda.is_available():     # this machine's CPU build: the reason, not a crash
        with pytest.raises(ValueError, match='torch.cuda.is_available'):
            model.to('cuda')
    else:                                 # a GPU: the same numbers within float32 rounding
        gpu = model.to('cuda').predict('material_2', t, backend='torch').state()
        np.testing.assert_allclose(gpu, ref, rtol=1e-4, atol=1e-6)
        model.to('cpu')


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
    assert rec['a'] == pytest.approx(coeff, rel=1e-4)
    assert abs(rec['b']) < 1e-6 * coeff and abs(rec['c']) < 1e-3 * coeff
    assert rec['rel_err'] == pytest.approx(abs(coeff - mat.c_n) / mat.c_n, rel=1e-5)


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
