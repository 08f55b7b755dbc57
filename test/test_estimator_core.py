"""The estimator's ROS-free core: material resolution, input range, onset clock, statistics."""
import math

import numpy as np
import pytest

from contact_estimator.physics.materials import load_materials, lookup
from contact_estimator.ros.estimator_core import (
    DEFAULT_LIMITS,
    ERROR,
    OK,
    WARN,
    DescriptorPending,
    EstimatorStats,
    InputLimits,
    OnsetClock,
    resolve_material,
)
from contact_estimator.ros.stats import RunningError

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


def test_stats_status_levels():
    stats = EstimatorStats(100)
    assert stats.status('model not loaded: x', '', 0.0) == (ERROR, 'model not loaded: x')
    assert stats.status('', '', 10.0) == (OK, 'estimating (10.0 Hz)')
    stats.drop('out_of_range')
    level, message = stats.status('', 'explicit material descriptor incomplete: mu still 0', 0.0)
    assert level == WARN and 'out_of_range=1' in message and 'mu still 0' in message
    assert stats.status('', '', 0.0)[0] == OK      # drops count since the last status only
    vals = stats.values({}, '', 'material_3', None, '', 0.0)
    assert vals['dropped'] == 1 and vals['dropped_out_of_range'] == 1 and vals['state_error_skipped'] == 0
