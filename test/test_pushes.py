"""physics.pushes and the unmodelled-effect option: the fixed-step batch simulation against the
adaptive Tsit5 of physics.lugre.simulate, the pushes' shapes, and the dataset option (off by
default, on through the variant configs, refused when malformed)."""
import numpy as np
import pytest

from contact_estimator.config import ConfigKeyError, load_config
from contact_estimator.physics import (F_REF, OMEGA_REF, Forcing, Onset, PhysicsConfig,
                                       PiecewiseLinear, Unmodelled, load_materials, simulate,
                                       simulate_rows)


@pytest.mark.parametrize('kind', ['none', 'quadratic', 'hunt_crossley'])
def test_simulate_rows_matches_adaptive_tsit5(kind):
    mats = [m for m in load_materials() if m.name in ('material_1', 'material_5', 'material_9')]
    eff = Unmodelled(kind)
    t = np.arange(0, 3.0001, 0.01)
    ref = simulate(mats, PhysicsConfig(rtol=1e-10, atol=1e-10, unmodelled=eff), t).state
    got = simulate_rows([(m, Forcing(), eff) for m in mats], t, substeps=10)
    err = np.max(np.abs(got - ref) / np.std(ref, axis=1, keepdims=True))
    assert err < 1e-3          # the evaluation's noise is >= 1e-2 of the std


def test_effect_changes_the_truth_as_documented():
    m = [x for x in load_materials() if x.name == 'material_4'][0]
    quad = Unmodelled('quadratic', beta=0.5)
    c2 = float(quad.coefficient(m.k, m.c_n))
    v_c = F_REF * OMEGA_REF / m.k          # at this velocity the quadratic force is beta c_n v
    assert c2 * v_c * v_c == pytest.approx(0.5 * m.c_n * v_c)
    hc = Unmodelled('hunt_crossley', alpha=0.2)
    assert float(hc.coefficient(m.k, m.c_n)) == pytest.approx(0.3 * m.k)
    assert hc.force(3000.0, -0.01, 0.5) == 0.0        # no pull: max(delta, 0)
    t = np.arange(0, 2.0001, 0.01)
    base = simulate_rows([(m, Forcing(), Unmodelled())], t)[0]
    for eff in (quad, hc):
        other = simulate_rows([(m, Forcing(), eff)], t)[0]
        rel = np.max(np.abs(other[:, 0] - base[:, 0])) / np.std(base[:, 0])
        assert 0.01 < rel < 1.0       # visible, not dominant


def test_pushes_shapes():
    pl = PiecewiseLinear((0.0, 1.0, 1.02, 3.0), (10.0, 10.0, 50.0, 50.0))
    assert pl(0.5) == 10.0 and pl(1.01) == pytest.approx(30.0) and pl(5.0) == 50.0
    on = Onset(pl, 2.0, 0.2)
    assert on(1.99) == 0.0 and on(2.1) == pytest.approx(0.5 * pl(0.1)) and on(2.5) == pl(0.5)
    with pytest.raises(ValueError):
        PiecewiseLinear((0.0, 1.0), (1.0,))
    with pytest.raises(ValueError, match='substeps'):
        simulate_rows([], np.arange(3.0), substeps=0)


def test_dataset_option_default_off_and_variants():
    assert PhysicsConfig.from_config(load_config('dataset')).unmodelled.kind == 'none'
    q = PhysicsConfig.from_config(load_config('dataset', 'dataset.quadratic')).unmodelled
    hc = PhysicsConfig.from_config(load_config('dataset', 'dataset.hunt_crossley')).unmodelled
    assert (q.kind, q.beta) == ('quadratic', 0.5) and (hc.kind, hc.alpha) == ('hunt_crossley', 0.2)
    with pytest.raises(ValueError, match='unmodelled.kind'):
        PhysicsConfig.from_config(load_config('dataset', overrides={'physics': {'unmodelled': {'kind': 'cubic'}}}))
    with pytest.raises(ValueError, match='beta'):
        Unmodelled('quadratic', beta=-1.0)
    with pytest.raises(ConfigKeyError, match='gamma'):
        load_config('dataset', overrides={'physics': {'unmodelled': {'gamma': 1.0}}})
