"""The estimator's observer mode without ROS (ros/observer_core.py): the zero-order hold of the
applied force at each state stamp (whichever topic arrives first), stale force, the observer fed
sample by sample equals the offline observer (observer.run_filter) on the same stream, checkpoints
of the other mode are refused with the reason, and the observer's diagnostics rules.

Oracles: observer.run_filter (the observer package's own offline driver) on the stream's arrays,
the zero-order-hold definition evaluated by hand, the documented rules (ros/health.py)."""
import math

import numpy as np
import pytest

from contact_estimator.observer import ContactEKF, ProcessModel, run_filter
from contact_estimator.physics.forcing import Forcing
from contact_estimator.physics.pushes import Onset
from contact_estimator.ros.estimator_core import load_model
from contact_estimator.ros.health import ERROR, OK, WARN, HealthRules, Observation, assess
from contact_estimator.ros.observer_core import (
    ClassicalPrior,
    DynamicsPrior,
    ForceSync,
    ObserverMode,
    ObserverSettings,
    load_prior,
)

from observer_helpers import material, stream

MS = 1_000_000
SHIFT = Onset(Forcing(90.0, ((60.0, 0.45, 0.3), (35.0, 1.9, 1.0), (15.0, 2.8, 2.0))), 0.5)


def test_force_is_held_at_the_state_stamp_whichever_arrives_first():
    sync = ForceSync(max_age_s=0.05)
    # state first (the replay's order): it waits for a force stamped at or after it
    assert sync.add_state(10 * MS, 'a', 0.0) == []
    reason, out = sync.add_force(10 * MS, 1.5)
    assert reason == '' and [(h.item, h.force, h.age_s, h.stale) for h in out] == [('a', 1.5, 0.0, False)]
    # force first: released at once with the force of its stamp
    assert sync.add_force(20 * MS, 2.5) == ('', [])
    [h] = sync.add_state(20 * MS, 'b', 0.0)
    assert (h.item, h.force, h.stale) == ('b', 2.5, False)
    # a slower force topic: the newest force at or before the stamp is held (zero-order hold)
    assert sync.add_force(40 * MS, 4.5)[0] == ''
    [h] = sync.add_state(30 * MS, 'c', 0.0)
    assert (h.force, h.age_s, h.stale) == (2.5, pytest.approx(0.01), False)
    # out-of-order and duplicate force stamps are refused, the held force stays
    assert sync.add_force(35 * MS, 9.0)[0] == 'out_of_order'
    assert sync.add_force(40 * MS, 9.0)[0] == 'duplicate'


def test_stale_or_missing_force_and_the_steady_time_flush():
    sync = ForceSync(max_age_s=0.05)
    [h] = sync.add_state(0, 'first', 0.0) or sync.flush(1.0)
    assert h.stale and h.force is None and math.isinf(h.age_s)
    sync.add_force(10 * MS, 1.0)
    # the force stops: a sample waits until the stream is force_max_age past it, then it is stale
    assert sync.add_state(70 * MS, 's70', 0.0) == []
    out = sync.add_state(130 * MS, 's130', 0.0)
    assert [(h.item, h.stale, round(h.age_s, 3)) for h in out] == [('s70', True, 0.06)]
    # or once it has waited force_max_age of steady time (the node's diagnostics timer)
    assert sync.flush(0.04) == []
    [h] = sync.flush(0.06)
    assert h.item == 's130' and h.stale
    with pytest.raises(ValueError, match='force_max_age'):
        ForceSync(0.0)


def _feed(mode, s, order='state_first'):
    """Feed a stream through ForceSync + ObserverMode as the node does; estimates by sample index."""
    sync = ForceSync(0.05)
    stamps = np.round(s.t * 1e9).astype(np.int64)
    out = {}

    def run(released):
        for h in released:
            assert not h.stale
            i = h.item
            out[i] = mode.estimate(s.material, stamps[i] * 1e-9, list(s.measured[i]), h.force)

    for i, st in enumerate(stamps.tolist()):
        if order == 'state_first':
            run(sync.add_state(st, i, 0.0))
            run(sync.add_force(st, float(s.f_ext[i]))[1])
        else:
            run(sync.add_force(st, float(s.f_ext[i]))[1])
            run(sync.add_state(st, i, 0.0))
    return [out[i] for i in range(len(stamps))]


@pytest.mark.parametrize('order', ['state_first', 'force_first'])
def test_observer_mode_equals_the_offline_observer(order):
    s, std = stream('material_3', forcing=SHIFT, t_end=4.0, seed=7)
    settings = ObserverSettings(noise={'delta': std[0], 'v': std[1], 'z': 0.0})
    live = _feed(ObserverMode(ClassicalPrior(), settings), s, order)
    m = s.material
    offline = run_filter(ContactEKF(ProcessModel.lugre(m, m.c_n), ('delta', 'v'), noise_std=std[:2]),
                         s.t, s.f_ext, s.measured)
    np.testing.assert_allclose([e.f_n for e in live], offline['f_n'], rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose([e.obs.sigma_fn for e in live], offline['sigma_fn'], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose([e.obs.c for e in live], offline['c'], rtol=1e-9)
    assert all(not e.out_of_band for e in live)          # the right model: NIS in its band


def test_learned_prior_and_checkpoints_of_the_other_mode(tmp_path, tiny_model):
    from contact_estimator.models.dynamics import save_dynamics
    from observer_helpers import tiny_dynamics
    model, _, series, cfg = tiny_dynamics()
    path = save_dynamics(tmp_path / 'dyn.pt', model, cfg, [x.material for x in series])
    prior, info = load_model(str(path), 'numpy', 'observer')
    assert isinstance(prior, DynamicsPrior) and info['method'] == 'dynamics' and info['checkpoint_sha256']
    m = material('material_9')                           # zero-shot: the prior is c_hat(e)
    pm = prior.process_model(m, 0.0, 0.3)
    assert pm.c_prior == pytest.approx(model.process_coefficients(m)['c_prior'])
    # an explicit descriptor (no c_n) works with a learned prior, not with the classical one
    desc = {'k': m.k, 'sigma0': m.sigma0, 'mu': m.mu, 'v_s': m.v_s}
    assert prior.process_model(desc, 0.0, 0.3).c_prior == pytest.approx(pm.c_prior)
    with pytest.raises(ValueError, match='needs a damping prior: set c_prior'):
        ClassicalPrior().process_model(desc, 0.0, 0.3)
    assert ClassicalPrior().process_model(desc, 42.0, 0.3).c_prior == 42.0
    # each mode refuses the other's checkpoint, naming why and what to do
    with pytest.raises(ValueError, match='time-indexed ContactModel checkpoint.*set mode:=trajectory'):
        load_prior(str(tiny_model))
    with pytest.raises(ValueError, match='dynamics checkpoint.*set mode:=observer'):
        load_model(str(path), 'numpy', 'trajectory')
    assert isinstance(load_prior(''), ClassicalPrior)


def test_observer_rules_nis_band_and_input_silence():
    rules = HealthRules(expected_rate=100.0, stale_periods=50.0, error_periods=100.0)
    flowing = dict(rate_hz=100.0, input_span_s=5.0, silence_s=0.0, input_topic='/s',
                   force_topic='/f', force_silence_s=0.0)
    assert assess(rules, Observation(**flowing))[0] == OK
    level, message = assess(rules, Observation(**flowing, nis=(900.0, 200, 145.0, 265.0, 1.0)))
    assert level == WARN and 'normalised innovation squared 900.0 over the last 1 s (dof 200) outside ' \
        'its chi-square band [145.0, 265.0]' in message
    level, message = assess(rules, Observation(**dict(flowing, force_silence_s=1.2)))
    assert level == ERROR and 'no input on /f for 1.2 s (ERROR after 1 s' in message
    level, message = assess(rules, Observation(**dict(flowing, silence_s=3.0, force_silence_s=3.0)))
    assert level == ERROR and message.startswith('no input on /s for 3.0 s, /f for 3.0 s')
    # below error_periods: the STALE rule as before; error_periods 0 (trajectory mode): never ERROR
    assert assess(rules, Observation(**dict(flowing, silence_s=0.7)))[0] == 3
    assert assess(HealthRules(), Observation(**dict(flowing, silence_s=30.0)))[0] == 3


def test_the_damping_walk_parameters_reach_the_filter():
    """damping_walk / damping_walk_excitation (node parameters) set the EKF's random walk of the
    damping and its pause at rest; the observer with the defaults equals the offline EKF with the
    default ProcessNoise (test above); a negative value is refused naming the parameter."""
    from contact_estimator.ros.estimator_params import PARAM_BY_NAME, observer_settings
    s, std = stream('material_3', forcing=SHIFT, t_end=1.0, seed=7)
    runs = {}
    for walk, excitation in ((0.001, 3.0), (0.0, 3.0), (0.002, 0.0)):
        settings = ObserverSettings(noise={'delta': std[0], 'v': std[1], 'z': 0.0},
                                    damping_walk=walk, damping_walk_excitation=excitation)
        mode = ObserverMode(ClassicalPrior(), settings)
        runs[(walk, excitation)] = _feed(mode, s, 'state_first')
        f = mode.filter
        assert f.qth == pytest.approx(walk ** 2)
        assert (f.v_excite > 0) == (excitation > 0)
    assert [e.obs.c for e in runs[(0.0, 3.0)]] != [e.obs.c for e in runs[(0.001, 3.0)]]
    p = {q.name: q.default for q in PARAM_BY_NAME.values()}
    assert observer_settings(p).process_noise().rw_theta == 0.001
    for name in ('damping_walk', 'damping_walk_excitation'):
        with pytest.raises(ValueError, match=f'parameter {name} out of range'):
            observer_settings(dict(p, **{name: -1.0}))


def test_the_noise_estimator_parameters_reach_the_filter():
    """noise_estimator / noise_warmup / noise_guess_weight (node parameters) reach the EKF when its
    noise is estimated (noise_* 0, the default); the warm-up runs once (it is 0 after it); bad
    values are refused naming the parameter."""
    from contact_estimator.ros.estimator_params import PARAM_BY_NAME, observer_settings
    s, _ = stream('material_3', forcing=SHIFT, t_end=1.0, seed=7)
    p = {q.name: q.default for q in PARAM_BY_NAME.values()}
    runs = {}
    for estimator, warmup, weight in (('innovation', 30, 1.0), ('innovation', 0, 1.0), ('residual', 0, 1.0),
                                      ('innovation', 30, 0.1)):
        mode = ObserverMode(ClassicalPrior(), observer_settings(dict(p, noise_estimator=estimator,
                                                                     noise_warmup=warmup,
                                                                     noise_guess_weight=weight)))
        runs[(estimator, warmup, weight)] = [e.obs.f_t for e in _feed(mode, s, 'state_first')]
        f = mode.filter
        assert f.adaptive_R and f.adapter.innovation == (estimator == 'innovation')
        assert f.adapter.guess_weight == weight
        assert f.warm.n == 0 and f.adapter.n == [len(s.t) - 1] * 2     # the rerun adapts nothing
    assert runs[('innovation', 30, 1.0)] != runs[('innovation', 0, 1.0)] != runs[('residual', 0, 1.0)]
    assert runs[('innovation', 30, 1.0)] != runs[('innovation', 30, 0.1)]
    with pytest.raises(ValueError, match='parameter noise_estimator must be one of'):
        observer_settings(dict(p, noise_estimator='kalman'))
    with pytest.raises(ValueError, match='parameter noise_warmup out of range'):
        observer_settings(dict(p, noise_warmup=-1))
    with pytest.raises(ValueError, match='parameter noise_guess_weight out of range'):
        observer_settings(dict(p, noise_guess_weight=0.0))


def test_the_prior_check_parameter_reaches_the_filter():
    """prior_check_sd (node parameter): a c_prior 4x c_n of the stream is re-centred once into the
    contact, and the damping estimate differs from the run without the check (0 = off); a negative
    value is refused naming the parameter."""
    from contact_estimator.ros.estimator_params import PARAM_BY_NAME, observer_settings
    s, std = stream('material_3', forcing=SHIFT, t_end=2.0, seed=7)
    p = {q.name: q.default for q in PARAM_BY_NAME.values()}
    runs = {}
    for k_sd in (2.0, 0.0):
        settings = observer_settings(dict(p, noise_delta=float(std[0]), noise_v=float(std[1]),
                                          c_prior=4.0 * s.material.c_n, prior_check_sd=k_sd))
        mode = ObserverMode(ClassicalPrior(), settings)
        runs[k_sd] = [e.obs.c for e in _feed(mode, s, 'state_first')]
        f = mode.filter
        assert f.check.recentred == (1 if k_sd else 0)
        assert (f.check.window is None) == (k_sd == 0) and (not k_sd or f.check.k_sd == k_sd)
    assert runs[2.0] != runs[0.0]
    with pytest.raises(ValueError, match='parameter prior_check_sd out of range'):
        observer_settings(dict(p, prior_check_sd=-1.0))
