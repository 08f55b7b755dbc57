"""observer.baselines: causal SG weights by hand, the least-squares damping fit by hand and on
data, raw, the floor (the EKF with the true process model, the effects included), and the
time-indexed model's clock."""
import numpy as np
import pytest

from contact_estimator.observer import baselines as bl
from contact_estimator.physics.lugre import Unmodelled

from observer_helpers import ONSET_PUSH, ratios, stream


def test_savgol_causal_hand_checked():
    # order 1, window 3, evaluated at the newest sample: (5 y_n + 2 y_{n-1} - y_{n-2}) / 6
    np.testing.assert_allclose(bl.savgol_causal_weights(3, 1), [-1 / 6, 2 / 6, 5 / 6])
    t = np.arange(40.0)
    y = 2 + 0.5 * t - 0.01 * t ** 2
    np.testing.assert_allclose(bl.savgol_causal(y, 9, 2), y, atol=1e-9)   # exact on its order
    y2 = y.copy()
    y2[30:] += 100.0
    np.testing.assert_allclose(bl.savgol_causal(y2, 9, 2)[:30], y[:30], atol=1e-9)   # causal


def test_least_squares_damping_fit():
    t = np.linspace(0, 1, 101)
    v, dvdt, d = np.sin(3 * t), 3 * np.cos(3 * t), 0.1 * t
    F = dvdt + 50.0 * v + 100.0 * d + (np.gradient(v, t) - dvdt)   # m dv/dt = -c v - k d + F
    assert bl.fit_damping_ls(t, d, v, F, 100.0) == pytest.approx(50.0, rel=1e-3)
    s, _ = stream('material_7', sigma=0.0)
    assert bl.fit_damping_ls(s.t, s.true_state[:, 0], s.true_state[:, 1], s.f_ext, s.material.k) \
        == pytest.approx(s.material.c_n, rel=0.02)
    s, _ = stream('material_7')
    res = bl.ls_fit_simulate(s.material, s.t, s.measured, s.f_ext)
    assert abs(res['c'][0] / s.material.c_n - 1) < 0.05


@pytest.mark.parametrize('kind', ['none', 'quadratic', 'hunt_crossley'])
def test_raw_and_the_floor(kind):
    eff = Unmodelled(kind)
    s, std = stream('material_6', seed=6, forcing=ONSET_PUSH, t_end=5.5, effect=eff)
    r = bl.raw(s.material, s.measured)
    np.testing.assert_allclose(r['f_n'], s.material.k * s.measured[:, 0])
    np.testing.assert_allclose(r['f_t'], s.material.sigma0 * s.measured[:, 2])
    floor = bl.true_c_ekf(s.material, s.t, s.measured, s.f_ext, std, effect=eff)
    assert np.allclose(floor['c'][1:], s.material.c_n)
    rn, rt = ratios(s, floor)
    assert rn < 0.15 and rt < 0.3
    if kind != 'none':   # the LuGre floor without the effect is far worse: the effect matters
        lugre = bl.true_c_ekf(s.material, s.t, s.measured, s.f_ext, std)
        assert ratios(s, lugre)[0] > 2 * rn


def test_time_indexed_model_gets_the_time_since_contact():
    class Clock:
        def predict(self, material, t):
            return type('P', (), {'f_n': 100.0 + np.asarray(t), 'f_t': 2 * np.asarray(t)})()
    s, _ = stream('material_2', t_end=2.0)
    out = bl.time_indexed(Clock(), s.material, s.t, 0.5)
    assert np.all(out['f_n'][s.t < 0.5] == 0)
    np.testing.assert_allclose(out['f_n'][s.t >= 0.5], 100.0 + s.t[s.t >= 0.5] - 0.5)


@pytest.mark.parametrize('kind', ['none', 'quadratic', 'hunt_crossley'])
def test_damping_floor_adapts_what_the_learned_observer_adapts(kind):
    """The damping target's floor: the true process model with c (and the effect's scale) adapted
    from the truth keeps c within 1 % on an exciting push; without the effect in its model
    (the LuGre structure on effect data) the same filter leaves c_n."""
    eff = Unmodelled(kind)
    s, std = stream('material_6', seed=6, forcing=ONSET_PUSH, t_end=10.5, effect=eff)
    m = s.material
    floor = bl.true_structure_ekf(m, s.t, s.measured, s.f_ext, std, effect=eff)
    after = s.t >= 2.5
    assert np.max(np.abs(floor['c'][after] / m.c_n - 1)) < 0.01
    assert np.isnan(floor['effect'][-1]) == (kind == 'none')
    if kind != 'none':
        lugre = bl.true_structure_ekf(m, s.t, s.measured, s.f_ext, std)
        assert np.max(np.abs(lugre['c'][after] / m.c_n - 1)) > 0.05
