"""The estimator's ROS-free core: material resolution, input range, onset clock, statistics, and the
diagnostics rules (ros/health.py: one test per level, with times passed in)."""
import math

import numpy as np
import pytest

from contact_estimator.physics.materials import load_materials, lookup
from contact_estimator.ros.estimator_core import (
    DEFAULT_LIMITS,
    DescriptorPending,
    EstimatorStats,
    InputLimits,
    OnsetClock,
    resolve_material,
)
from contact_estimator.ros.health import (
    ERROR,
    MISMATCH_MIN_SAMPLES,
    OK,
    RATE_JUDGED_AFTER_S,
    STALE,
    WARN,
    HealthRules,
    InputWatch,
    Observation,
    assess,
)
from contact_estimator.ros.stats import RateMeter, RunningError

ZERO = {'k': 0.0, 'sigma0': 0.0, 'mu': 0.0, 'v_s': 0.0}


def test_resolve_material_by_name_explicit_and_pending():
    mat3 = lookup(load_materials(), 'material_3')
    assert resolve_material('material_3', ZERO) == ('material_3', mat3)
    full = {'k': 2500.0, 'sigma0': 150.0, 'mu': 0.42, 'v_s': 0.011}
    assert resolve_material('soft', full) == ('soft', full)
    assert resolve_material('', full) == ('custom', full)
    # One value at a time (ros2 param set): pending, naming what is still missing; not an error.
    with pytest.raises(DescriptorPending) as info:
        resolve_material('material_3', dict(ZERO, k=2500.0))
    assert info.value.missing == ['sigma0', 'mu', 'v_s'] and 'sigma0, mu, v_s still 0' in str(info.value)
    with pytest.raises(DescriptorPending) as info:
        resolve_material('material_3', dict(full, v_s=0.0))
    assert info.value.missing == ['v_s']
    # Values that can never be valid are errors at once.
    for bad in (-1.0, float('nan'), float('inf')):
        with pytest.raises(ValueError, match='sigma0 must be finite and > 0'):
            resolve_material('material_3', dict(ZERO, sigma0=bad))
    with pytest.raises(ValueError, match="unknown material 'no_such'"):
        resolve_material('no_such', ZERO)
    with pytest.raises(ValueError, match='no material'):
        resolve_material('', ZERO)


def test_input_limits_defaults_cover_the_material_table_with_margin():
    """Every state the physics produces for the table is inside the bounds, with >= 20x margin."""
    from contact_estimator.config import load_config
    from contact_estimator.data.synthetic import synthetic_contact_data
    data = synthetic_contact_data(load_materials(), load_config('dataset'), noise_sigma=0.02, seed=0)
    peak = np.max([np.abs(s.measured).max(axis=0) for s in data.series], axis=0)
    limits = InputLimits()
    for i, name in enumerate(('delta', 'v', 'z')):
        assert peak[i] * 20 <= getattr(limits, name) == DEFAULT_LIMITS[name], (name, peak[i])
    assert limits.violation((0.4, -2.0, 0.01)) == ''
    text = limits.violation((1.5e154, 0.0, -1e30))
    assert '|delta|=1.5e+154 > 10' in text and '|z|=1e+30 > 1' in text and '|v|' not in text
    with pytest.raises(ValueError, match='max_abs_v must be finite and > 0'):
        InputLimits(v=0.0)


def test_regression_running_error_1_5e154_does_not_overflow():
    """A JointState position of 1.5e154 ended the estimator with OverflowError in RunningError.add."""
    err = RunningError(3, window=10)
    err.add((0.1, 0.2, 0.3), (0.0, 0.0, 0.0))
    err.add((1.5e154, 0.0, 0.0), (0.0, 0.0, 0.0))      # (m - p)**2 raised OverflowError here
    err.add((1e300, 0.0, 0.0), (0.0, 0.0, 0.0))
    assert err.count == 1 and err.skipped == 2
    np.testing.assert_allclose(err.rms(), [0.1, 0.2, 0.3])
    np.testing.assert_allclose(err.recent_rms(), [0.1, 0.2, 0.3])
    # Finite but huge squares: a running mean, never a sum that could overflow.
    big = RunningError(1)
    for _ in range(1000):
        big.add((1e154,), (0.0,))
    assert math.isfinite(big.rms()[0]) and abs(big.rms()[0] / 1e154 - 1.0) < 1e-12


def test_onset_clock():
    clock = OnsetClock()
    assert clock.refusal(5) == ('', '') and clock.t(5) == 0.0
    clock.accept(5)
    assert clock.t(5 + 10**9) == 1.0
    assert clock.refusal(5)[0] == 'duplicate' and clock.refusal(4)[0] == 'out_of_order'
    clock.accept(7)
    assert clock.since_onset() == 2e-9
    clock.reset()
    assert clock.refusal(1) == ('', '') and clock.since_onset() == 0.0


def test_stats_drops_since_last_status_and_values():
    stats = EstimatorStats(100)
    stats.drop('out_of_range')
    assert stats.new_drops()['out_of_range'] == 1
    assert not any(stats.new_drops().values())          # counted since the last call only
    vals = stats.values({}, '', 'material_3', None, '', 0.0, 0.0)
    assert vals['dropped'] == 1 and vals['dropped_out_of_range'] == 1 and vals['state_error_skipped'] == 0


RULES = HealthRules(expected_rate=100.0, stale_periods=50.0, min_rate_ratio=0.8, mismatch_warn=0.4)
FLOWING = dict(rate_hz=100.0, input_span_s=2.0, silence_s=0.01, input_topic='/in', publishers=1)


def test_level_ok_when_input_flows_at_the_expected_rate():
    assert assess(RULES, Observation(**FLOWING)) == (OK, 'estimating (100.0 Hz)')
    # Faster than expected is fine; a stream just started is not judged on its rate yet.
    assert assess(RULES, Observation(**dict(FLOWING, rate_hz=400.0)))[0] == OK
    assert assess(RULES, Observation(**dict(FLOWING, rate_hz=5.0, input_span_s=RATE_JUDGED_AFTER_S / 2)))[0] == OK


def test_level_error_without_model_or_material():
    level, message = assess(RULES, Observation(**dict(FLOWING, error='model not loaded: x')))
    assert (level, message) == (ERROR, 'model not loaded: x')
    # ERROR wins over STALE, and the message says both.
    level, message = assess(RULES, Observation(error='no material', silence_s=9.0, input_topic='/in'))
    assert level == ERROR and message.startswith('no material; no input on /in for 9.0 s'), message


def test_level_stale_when_no_input_for_n_periods():
    """The issue: input stopped for 4 s and diagnostics said OK; 0 of 50 messages and OK (0.0 Hz)."""
    assert RULES.stale_after_s == 0.5
    level, message = assess(RULES, Observation(**dict(FLOWING, silence_s=4.0, rate_hz=0.0)))
    assert level == STALE and 'no input on /in for 4.0 s (expected 100 Hz, stale after 0.5 s)' in message
    assert '1 publisher(s) on it' in message
    assert assess(RULES, Observation(**dict(FLOWING, silence_s=0.49)))[0] == OK
    # expected_rate 0: event-driven input, no staleness or rate rule.
    off = HealthRules(expected_rate=0.0)
    assert assess(off, Observation(**dict(FLOWING, silence_s=1e6, rate_hz=0.0)))[0] == OK


def test_input_watch_counts_silence_in_the_node_clock_and_in_steady_time_when_it_stops():
    watch = InputWatch(clock_s=100.0, steady_s=0.0)
    assert watch.silence(100.2, 0.2) == pytest.approx(0.2)         # nothing came since start
    watch.tick(100.3, 0.3)
    assert watch.silence(101.3, 0.4) == pytest.approx(1.0)         # sim time ran 1 s in 0.1 s
    # Sim time stops (replay ended, no /clock): silence grows in steady time.
    watch.tick(101.4, 0.5)
    assert watch.silence(101.4, 0.6) == 0.0          # the clock moved since the last look
    assert watch.silence(101.4, 3.6) == pytest.approx(3.0) and watch.clock_stopped_s(3.6) == pytest.approx(3.0)
    # A paused clock while input still comes: not silent.
    watch.tick(101.4, 3.7)
    assert watch.silence(101.4, 3.8) == pytest.approx(0.1)
    watch.restart(200.0, 10.0)
    assert watch.silence(200.0, 10.0) == 0.0 and watch.inputs == 0


def test_level_warn_below_the_expected_rate():
    level, message = assess(RULES, Observation(**dict(FLOWING, rate_hz=42.0)))
    assert level == WARN and message == 'input rate 42.0 Hz < 80 Hz (0.8 x expected 100 Hz)'
    assert assess(RULES, Observation(**dict(FLOWING, rate_hz=81.0)))[0] == OK


def test_level_warn_on_model_mismatch_above_the_threshold():
    obs = dict(FLOWING, nrms=(0.05, 0.61, float('nan')), nrms_samples=MISMATCH_MIN_SAMPLES)
    level, message = assess(RULES, Observation(**obs))
    assert level == WARN and 'model mismatch: recent normalised RMS error v=0.61 > 0.4' in message
    assert 'delta' not in message
    assert assess(RULES, Observation(**dict(obs, nrms_samples=MISMATCH_MIN_SAMPLES - 1)))[0] == OK
    assert assess(RULES, Observation(**dict(obs, nrms=(0.39, 0.39, 0.39))))[0] == OK
    assert assess(HealthRules(mismatch_warn=0.0), Observation(**obs))[0] == OK      # rule off


def test_level_warn_on_drops_pending_descriptor_and_incompatible_qos():
    level, message = assess(RULES, Observation(**dict(FLOWING, new_drops={'out_of_range': 1, 'duplicate': 0})))
    assert (level, message) == (WARN, 'dropped input: out_of_range=1')
    level, message = assess(RULES, Observation(**dict(FLOWING, pending='explicit material descriptor incomplete: mu still 0')))
    assert level == WARN and 'mu still 0' in message
    level, message = assess(RULES, Observation(**dict(FLOWING, incompatible={'/in': 'Best effort publisher and reliable subscription'})))
    assert level == WARN and 'a publisher of /in offers incompatible QoS' in message
    assert 'qos_overrides./in.subscription' in message


def test_health_rules_refuse_values_that_cannot_work():
    for kwargs, text in (({'expected_rate': -1.0}, 'expected_rate must be finite and >= 0'),
                         ({'stale_periods': 0.0}, 'stale_periods must be finite and > 0'),
                         ({'min_rate_ratio': 1.5}, r'min_rate_ratio must be finite and in \[0, 1\]'),
                         ({'mismatch_warn': float('nan')}, 'mismatch_warn must be finite and >= 0')):
        with pytest.raises(ValueError, match=text):
            HealthRules(**kwargs)


def test_rate_meter_and_normalised_error():
    meter = RateMeter(2.0)
    for i in range(101):
        meter.tick(10.0 + i * 0.01)
    assert meter.rate(11.0) == pytest.approx(100.0) and meter.span(11.0) == pytest.approx(1.0)
    assert meter.rate(20.0) == 0.0 and meter.span(20.0) == 0.0
    err = RunningError(3, window=10)
    for _ in range(10):
        err.add((1.0, 2.0, 0.0), (0.5, 2.0, 0.0))
    nrms = err.recent_nrms()
    assert nrms[0] == pytest.approx(0.5) and nrms[1] == 0.0 and math.isnan(nrms[2])
    assert err.recent_count == 10


def test_device_parameter_applies_to_backend_torch_only():
    from contact_estimator.ros.estimator_params import PARAMS, check_params
    p = {q.name: q.default for q in PARAMS}
    p.update(mode='trajectory')
    check_params(p)                                        # defaults: backend numpy, device cpu
    with pytest.raises(ValueError, match="device 'cuda' applies to backend torch"):
        check_params(dict(p, device='cuda'))
    check_params(dict(p, backend='torch'))
    import torch
    if not torch.cuda.is_available():
        with pytest.raises(ValueError, match='torch.cuda.is_available'):
            check_params(dict(p, backend='torch', device='cuda'))
