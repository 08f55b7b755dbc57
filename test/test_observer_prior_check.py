"""observer.prior_check: a learned prior that the first contact contradicts is re-centred once, and
the estimate is then the one a prior near the truth gives; a prior that fits is never touched."""
import numpy as np
import pytest

from contact_estimator.observer import ContactEKF, PriorCheck, ProcessModel, run_filter
from contact_estimator.physics.materials import Material

from observer_helpers import ONSET_PUSH, stream

# off the table's c_n-k trend (the validation set's outside_7): a descriptor-based prior misses it
OFF_TREND = Material('off_trend', 6000.0, 30.0, 400.0, 0.6, 0.008, 'zero_shot')


def _c(s, std, c0, **kw):
    f = ContactEKF(ProcessModel.lugre(OFF_TREND, c0 * OFF_TREND.c_n), noise_std=std[:2], **kw)
    return run_filter(f, s.t, s.f_ext, s.measured)['c'], f


@pytest.mark.parametrize('seed', range(4))
def test_a_far_prior_ends_where_a_near_one_does(seed):
    """The prior 4.25x c_n (4.8 prior sd; sigma 0.02, contact at 0.5 s): without the check the
    far start stays in the estimate (measured 0.39-0.50 % of c apart from 2.5 s on); with it the
    estimate is the one from a prior 1.3x c_n (measured within 0.01-0.04 %; bound 0.1 %)."""
    s, std = stream(OFF_TREND, sigma=0.02, seed=seed, t_end=5.0, forcing=ONSET_PUSH)
    after = s.t >= 2.5
    near, f_near = _c(s, std, 1.3)
    far, f_far = _c(s, std, 4.25)
    far_off, _ = _c(s, std, 4.25, prior_check_sd=0)
    assert f_far.check.recentred == 1 and f_far.check.last_distance > 4.0     # log 4.25 / 0.3 = 4.8
    assert f_near.check.recentred == 0 and f_near.check.last_distance < 1.5    # log 1.3 / 0.3 = 0.87
    gap = lambda c: np.max(np.abs(c[after] / near[after] - 1.0))
    assert gap(far) < 1e-3
    assert gap(far_off) > 2.5e-3


def test_the_default_threshold_recentres_a_prior_one_to_two_sd_off():
    """A prior 1.45x c_n (1.24 prior sd): re-centred at the default threshold, 1 prior sd (chosen
    on the validation set, docs/results/observer_val/prior_sweep.md), and then within 0.1 % of the
    estimate from a prior 1.3x c_n (measured 0.04 %); left alone at 2."""
    s, std = stream(OFF_TREND, sigma=0.02, seed=2, t_end=5.0, forcing=ONSET_PUSH)
    after = s.t >= 2.5
    near, _ = _c(s, std, 1.3)
    c1, f1 = _c(s, std, 1.45)
    c2, f2 = _c(s, std, 1.45, prior_check_sd=2.0)
    assert f1.check.k_sd == 1.0 and f1.check.recentred == 1 and 1.0 < f1.check.last_distance < 2.0
    assert f2.check.recentred == 0
    gap = lambda c: np.max(np.abs(c[after] / near[after] - 1.0))
    assert gap(c1) < 1e-3 and not np.array_equal(c1, c2)


def test_a_prior_that_fits_is_never_touched():
    s, std = stream(OFF_TREND, sigma=0.02, seed=0, t_end=5.0, forcing=ONSET_PUSH)
    f = ContactEKF(ProcessModel.lugre(OFF_TREND, 1.3 * OFF_TREND.c_n), noise_std=std[:2])
    g = ContactEKF(ProcessModel.lugre(OFF_TREND, 1.3 * OFF_TREND.c_n), noise_std=std[:2], prior_check_sd=0)
    a, b = run_filter(f, s.t, s.f_ext, s.measured), run_filter(g, s.t, s.f_ext, s.measured)
    assert f.check.recentred == 0 and f.check.t_onset is not None
    assert all(np.array_equal(a[k], b[k], equal_nan=True) for k in a)
    assert f.x == g.x and f.P == g.P


@pytest.mark.parametrize('adaptive_R', [False, True])
def test_the_rerun_is_the_filter_started_with_the_recentred_prior(adaptive_R):
    """Oracle: after the rerun the estimates are those of a filter that had the re-centred prior
    from its start (the anchor lies before the onset, where theta has learned nothing), with the
    noise given and with it estimated (the warm-up rerun comes first)."""
    s, std = stream(OFF_TREND, sigma=0.02, seed=1, t_end=4.0, forcing=ONSET_PUSH)
    c, f = _c(s, std, 4.25, adaptive_R=adaptive_R)
    assert f.check.recentred == 1
    c_fresh, g = _c(s, std, 4.25, adaptive_R=adaptive_R, prior_check_sd=0, theta0=f.theta0)
    i = np.searchsorted(s.t, 1.1)       # onset at the contact (0.5 s), the check 0.5 s later
    assert np.max(np.abs(c[i:] / c_fresh[i:] - 1.0)) < 1e-4      # far start: 3e-3 apart
    assert np.allclose(f.x, g.x, rtol=1e-4, atol=1e-9)


def test_the_check_runs_once_per_reset_and_rearms_on_reset():
    s, std = stream(OFF_TREND, sigma=0.02, seed=2, t_end=3.0, forcing=ONSET_PUSH)
    f = ContactEKF(ProcessModel.lugre(OFF_TREND, 4.25 * OFF_TREND.c_n), noise_std=std[:2])
    run_filter(f, s.t, s.f_ext, s.measured)
    assert f.check.recentred == 1 and not f.check.armed
    f.theta0 = [0.0]           # a new stream: reset() re-arms the check
    run_filter(f, s.t, s.f_ext, s.measured)
    assert f.check.recentred == 2


@pytest.mark.parametrize('kw, name', [({'window': 0.0}, 'window'), ({'k_sd': -1.0}, 'k_sd'),
                                      ({'anchor_every': float('nan')}, 'anchor_every'),
                                      ({'onset_ratio': 1.0}, 'onset_ratio')])
def test_bad_settings_are_refused_by_name(kw, name):
    with pytest.raises(ValueError, match=name):
        PriorCheck(**kw)
