"""observer.adaptive_noise: the online noise estimate (both estimators, the bias-corrected mean)
against the distribution it samples, and the EKF's warm-up rerun: the same state as a filter
given the learned R from the start, and what it is for, the bristle state at rest.

Oracles: the variance of simulated innovations (E[nu^2] = p + R), the non-adaptive ContactEKF with
R fixed, the ground truth sigma0 z of the stream."""
import math

import numpy as np
import pytest

from contact_estimator.config import load_config
from contact_estimator.observer import ContactEKF, ProcessModel, evalset, run_filter
from contact_estimator.observer.baselines import truth_process_model
from contact_estimator.observer.adaptive_noise import NoiseAdapter
from contact_estimator.observer.process import initial_noise_guess
from contact_estimator.physics.pushes import Onset

from observer_helpers import PAPER_PUSH, stream


def _feed(adapter, rng, r_true, p_prior, n, dt=0.01):
    """n innovations of a consistent filter: nu ~ N(0, p + R), the post-fit residual and variance
    of the scalar update with the true R (res = R / S nu, p_post = p R / S)."""
    s = p_prior + r_true
    for nu in rng.normal(0.0, math.sqrt(s), n):
        adapter.update(0, dt, nu, p_prior, r_true / s * nu, p_prior * r_true / s)


@pytest.mark.parametrize('estimator', ['innovation', 'residual'])
@pytest.mark.parametrize('start', [0.1, 30.0])
def test_estimate_converges_to_the_noise_from_either_side(estimator, start):
    r_true, p_prior = 4e-6, 1e-6
    a = NoiseAdapter([start * r_true], tau=2.0, estimator=estimator)
    _feed(a, np.random.default_rng(1), r_true, p_prior, 2000)
    assert 0.85 < a.R[0] / r_true < 1.15
    assert a.n == [2000]


def test_the_start_guess_weighs_guess_weight_samples():
    a = NoiseAdapter([1.0, 1.0], tau=2.0, guess_weight=1.0)
    a.update(0, 0.01, 3.0, 0.0, 0.0, 0.0)          # p_prior 0: weight 1, estimate nu^2 = 9
    assert a.R[0] == pytest.approx(0.5 * 1.0 + 0.5 * 9.0)
    a.update(0, 0.01, 0.0, 0.0, 0.0, 0.0)          # estimate 0
    assert a.R[0] == pytest.approx((2.0 / 3.0) * 5.0)
    for _ in range(1000):                          # past tau / dt samples: the exponential mean
        a.update(1, 0.01, 0.0, 0.0, 0.0, 0.0)
    before = a.R[1]
    assert 1e-6 < before < 1e-3                    # above the floor (1e-6 of the guess)
    a.update(1, 0.01, 2.0, 0.0, 0.0, 0.0)          # weight dt / tau = 0.005
    assert a.R[1] == pytest.approx(0.995 * before + 0.005 * 4.0)
    g = NoiseAdapter([1.0], tau=2.0, guess_weight=0.25)
    g.update(0, 0.01, 3.0, 0.0, 0.0, 0.0)
    assert g.R[0] == pytest.approx((0.25 * 1.0 + 9.0) / 1.25)
    with pytest.raises(ValueError, match='guess_weight'):
        NoiseAdapter([1.0], guess_weight=0.0)


def test_an_innovation_weighs_by_its_information_on_the_noise():
    """Var(nu^2) = 2 S^2: a sample whose predicted variance dwarfs R says little about R. In the
    first samples after a reset and at a contact onset p_prior is 100-5000x R on the evaluation
    streams; weighed as one sample each, those innovations had set the v noise estimate at 2.5x
    the truth after the warm-up of ramp02/material_7/s0.02 (from the true noise as the guess)."""
    a = NoiseAdapter([1.0])
    a.update(0, 0.01, 60.0, 1000.0, 0.0, 0.0)      # estimate 2600, weight (1 / 1001)^2
    assert a.R[0] == pytest.approx(1.0, rel=0.01)
    # a consistent filter whose every 10th predicted variance is 1000 R: within 20 % in every draw
    r_true = 4e-6
    for seed in range(20):
        rng, b = np.random.default_rng(seed), NoiseAdapter([3.0 * r_true])
        for i in range(300):
            p = 1000.0 * r_true if i % 10 == 0 else 0.1 * r_true
            b.update(0, 0.01, rng.normal(0.0, math.sqrt(p + r_true)), p, 0.0, 0.0)
        assert 0.8 < b.R[0] / r_true < 1.2, seed


def test_the_reset_transient_leaves_the_noise_estimate_alone():
    cfg = load_config('observer_eval', overrides={'time': {'t_end': 3.0}})
    name = 'ramp02/material_7/s0.02/quadratic'
    es = evalset.simulate_cases([c for c in evalset.build_cases(cfg) if c.name == name], cfg)[name]
    s, ns = es.series, es.noise_std[[0, 1]]
    pm = truth_process_model(s.material, es.case.effect, 1.0)
    f = ContactEKF(pm, ('delta', 'v'), noise_std=ns, adaptive_R=True)
    run_filter(f, s.t[:31], s.f_ext[:31], s.measured[:31])     # the warm-up: 30 updates
    assert np.all(np.abs(np.sqrt(f.R) / ns - 1.0) < 0.3), np.sqrt(f.R) / ns


def test_bad_settings_are_refused_with_the_reason():
    with pytest.raises(ValueError, match='noise estimator'):
        NoiseAdapter([1.0], estimator='mehra')
    with pytest.raises(ValueError, match='tau_R'):
        NoiseAdapter([1.0], tau=0.0)


def test_warmup_rerun_equals_the_filter_given_the_learned_noise():
    s, std = stream('material_5', sigma=0.02, seed=4, t_end=1.0, forcing=Onset(PAPER_PUSH, 0.3))
    m = s.material
    pm = ProcessModel.lugre(m, 1.3 * m.c_n)
    w = 30
    f = ContactEKF(pm, ('delta', 'v'), noise_std=initial_noise_guess(pm, ('delta', 'v')),
                   adaptive_R=True, warmup=w)
    run_filter(f, s.t[:w + 1], s.f_ext[:w + 1], s.measured[:w + 1])
    assert f.warm.n == 0 and f.adapter.n == [w, w]
    g = ContactEKF(pm, ('delta', 'v'), noise_std=np.sqrt(f.R))
    run_filter(g, s.t[:w + 1], s.f_ext[:w + 1], s.measured[:w + 1])
    np.testing.assert_allclose(f.x, g.x, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(np.array(f.P), np.array(g.P), rtol=1e-10, atol=1e-30)
    # and after it the noise goes on adapting
    r_before = list(f.R)
    run_filter(f, s.t[w:], s.f_ext[w:], s.measured[w:])
    assert f.R != r_before


def test_warmup_keeps_the_bristle_state_at_rest():
    """Before contact (F = 0, at rest) the adaptive filter with an underestimated v noise follows
    it in its first samples and z integrates that (0.13 and 0.29 N of F_t error on two of these
    seeds without the rerun). Measured: pre-contact F_t MAE summed over the six streams 0.51 N
    without the rerun, 0.16 N with it, 0.11 N with the noise given."""
    err = {'given': 0.0, 'off': 0.0, 'rerun': 0.0}
    for name in ('material_1', 'outside_1'):
        for seed in (1, 2, 3):
            s, std = stream(name, sigma=0.02, seed=seed, t_end=4.0, forcing=Onset(PAPER_PUSH, 2.0))
            m = s.material
            pm = ProcessModel.lugre(m, 1.3 * m.c_n)
            guess = initial_noise_guess(pm, ('delta', 'v'))
            assert guess[1] < 0.3 * std[1]          # the v noise underestimated
            pre, ft = s.t < 2.0, m.sigma0 * s.true_state[:, 2]
            for key, kw in (('given', dict(noise_std=std[:2])),
                            ('off', dict(noise_std=guess, adaptive_R=True, warmup=0)),
                            ('rerun', dict(noise_std=guess, adaptive_R=True))):
                out = run_filter(ContactEKF(pm, ('delta', 'v'), **kw), s.t, s.f_ext, s.measured)
                err[key] += np.abs(out['f_t'] - ft)[pre].mean()
    assert err['rerun'] < 0.5 * err['off']
    assert err['rerun'] < 2.0 * err['given']
