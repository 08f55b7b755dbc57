"""observer.nis: chi-square quantiles against exact values, the sliding monitor's false-alarm
rate, and detection of a wrong material by the NIS of a real filter run."""
import numpy as np
import pytest

from contact_estimator.observer import ContactEKF, NISMonitor, ProcessModel, chi2_quantile, first_alarm, run_filter, window_flags

from observer_helpers import ONSET_PUSH, material, stream


def test_wilson_hilferty_quantiles_against_exact_values():
    # exact values: scipy.stats.chi2.ppf (tabulated here)
    assert chi2_quantile(0.5, 200) == pytest.approx(199.33, rel=2e-3)
    assert chi2_quantile(0.9995, 200) == pytest.approx(272.4, rel=5e-3)
    assert chi2_quantile(0.0005, 200) == pytest.approx(140.66, rel=2e-3)
    assert chi2_quantile(0.9995, 20) == pytest.approx(47.498, rel=1e-2)


def test_monitor_false_alarms_and_detection():
    mon = NISMonitor(window=1.0, alpha=1e-3)
    rng = np.random.default_rng(0)
    flags = [mon.update(0.01 * i, float(rng.chisquare(2)), 2)[0] for i in range(3000)]
    assert np.mean(flags) < 0.01
    flags = [mon.update(30 + 0.01 * i, 10.0, 2)[0] for i in range(100)]
    assert any(flags[:50])
    with pytest.raises(ValueError):
        NISMonitor(window=0.0)


def test_nis_band_right_vs_wrong_material():
    s, std = stream('material_5', t_end=10.0, seed=11, forcing=ONSET_PUSH)
    m = s.material
    f = ContactEKF(ProcessModel.lugre(m, 1.3 * m.c_n), ('delta', 'v'), noise_std=std[:2])
    right = run_filter(f, s.t, s.f_ext, s.measured)
    flags = window_flags(s.t, right['nis'], right['n_meas'], 1.0, 1e-3)
    assert sum(fl for t0, fl in flags if t0 >= 1.0) <= 1    # the first window holds the 30 %-off start
    wrong = material('material_1')
    f = ContactEKF(ProcessModel.lugre(wrong, wrong.c_n), ('delta', 'v'), noise_std=std[:2])
    out = run_filter(f, s.t, s.f_ext, s.measured)
    assert first_alarm(s.t, out['nis'], out['n_meas'], 0.5) <= 1.0
