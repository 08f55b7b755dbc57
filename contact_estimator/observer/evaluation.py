"""Evaluation of the observer and its baselines on the held-out set (numpy; the trained models
come in as plain callables/objects, so this module imports no torch and no training code).

Methods on the same noisy streams (z unmeasured in every filter; raw and SG use the measured z,
as the issue defines them): raw, causal SG, LS c_n fit + simulation, the EKF with the true c_n
(the floor: with the true process model, the effect included), the classical LuGre EKF (c 30 % off), the learned observer (the EKF with the learned
process model of the case's data world, prior c_hat(e)), the time-indexed PINN when given, and
the damping target's floor (`ekf_true_adapt`: the true process model adapting what the learned
observer adapts, from the truth: where it leaves c_n the stream cannot identify the damping), and
the learned observer as the node runs it by default (`learned_auto`: the noise not given but
estimated online from observer.process.initial_noise_guess, observer.adaptive_noise) with its own
floor (`ekf_true_adapt_auto`: that true model with the noise estimated the same way).
Per case: F_n and F_t MAE as ratios to raw, the damping error from 2 s after contact, NIS
consistency; `summarise` checks the issue's targets (PASS/FAIL, worst case, the floor beside).
"""
import functools
import math
from typing import Callable, Dict, Optional

import numpy as np

from contact_estimator.observer import baselines as bl
from contact_estimator.observer.ekf import run_filter
from contact_estimator.observer.evalset import EvalStream
from contact_estimator.observer.nis import window_flags
from contact_estimator.observer.process import ProcessModel, ProcessNoise

FILTERS = ('ekf_true_c', 'ekf_lugre', 'learned', 'learned_auto')
ADAPTING = ('ekf_lugre', 'learned', 'ekf_true_adapt', 'learned_auto', 'ekf_true_adapt_auto')


def _settings(cfg: dict):
    obs = cfg['observer']
    return tuple(obs['channels']), float(obs['c_prior_std']), float(obs['nis_alpha'])


def _check_sd(cfg: dict) -> float:
    """The prior check's threshold of every adapting filter (the node's prior_check_sd)."""
    return float(cfg['observer']['prior_check_sd'])


def classical_ekf(es: EvalStream, cfg: dict, noise: ProcessNoise) -> dict:
    ch, c_std, _ = _settings(cfg)
    m, c = es.series.material, es.case
    pm = ProcessModel.lugre(m, c.c0_factor * m.c_n, c_std)
    f = bl.observer_ekf(pm, ch, es.noise_std, noise, prior_check_sd=_check_sd(cfg))
    return run_filter(f, es.series.t, es.series.f_ext, es.series.measured, c.start)


def learned_ekf(es: EvalStream, cfg: dict, noise: ProcessNoise, process_for: Callable,
                descriptor_of=None, estimated_noise: bool = False) -> dict:
    """The learned observer; process_for(material) -> ProcessModel (the learned process model of
    the case's world); descriptor_of: the material it is told (default the stream's own);
    estimated_noise: the noise learned online from the start guess (the node's default) instead
    of given."""
    ch = _settings(cfg)[0]
    pm = process_for(descriptor_of or es.series.material)
    f = bl.observer_ekf(pm, ch, es.noise_std, noise, estimated_noise, _check_sd(cfg))
    return run_filter(f, es.series.t, es.series.f_ext, es.series.measured, es.case.start)


def run_methods(es: EvalStream, cfg: dict, noise: ProcessNoise, process_for: Optional[Callable],
                pinn=None) -> Dict[str, dict]:
    s, c = es.series, es.case
    ch = _settings(cfg)[0]
    out = {'raw': bl.raw(s.material, s.measured), 'savgol': bl.savgol(s.material, s.measured),
           'ls_sim': bl.ls_fit_simulate(s.material, s.t, s.measured, s.f_ext, c.start),
           'ekf_true_c': bl.true_c_ekf(s.material, s.t, s.measured, s.f_ext, es.noise_std, noise,
                                       ch, c.start, effect=c.effect),
           'ekf_lugre': classical_ekf(es, cfg, noise)}
    if process_for is not None:     # the damping target's floor (identifiability), beside the learned
        floor = functools.partial(bl.true_structure_ekf, s.material, s.t, s.measured, s.f_ext, es.noise_std,
                                  noise, ch, c.start, effect=c.effect, c_prior_std=_settings(cfg)[1],
                                  prior_check_sd=_check_sd(cfg))
        out['ekf_true_adapt'] = floor()
        out['ekf_true_adapt_auto'] = floor(estimated_noise=True)      # its twin for the noise estimated
        out['learned'] = learned_ekf(es, cfg, noise, process_for)
        out['learned_auto'] = learned_ekf(es, cfg, noise, process_for, estimated_noise=True)
    if pinn is not None:
        out['pinn'] = bl.time_indexed(pinn, s.material, s.t, c.profile.t_contact)
    return out


def _mae(a, b, sel) -> float:
    return float(np.mean(np.abs(a[sel] - b[sel])))


def case_row(es: EvalStream, res: Dict[str, dict], cfg: dict) -> dict:
    """The metrics of one case (ratios to raw; c errors from 2 s after contact)."""
    s, c = es.series, es.case
    m = s.material
    sel = np.arange(len(s.t)) >= c.start
    fn, ft = m.k * s.true_state[:, 0], m.sigma0 * s.true_state[:, 2]
    row = {'case': c.name, 'profile': c.profile.name, 'kind': c.profile.kind, 'material': m.name,
           'group': c.group, 'sigma': c.sigma, 'world': c.world, 'late': c.late}
    raw_n, raw_t = _mae(res['raw']['f_n'], fn, sel), _mae(res['raw']['f_t'], ft, sel)
    row.update(raw_fn_mae=raw_n, raw_ft_mae=raw_t)
    t_ref = max(c.profile.t_contact, s.t[c.start])
    i2 = int(np.searchsorted(s.t, t_ref + 2.0 - 1e-9))
    alpha = _settings(cfg)[2]
    for name, r in res.items():
        if name == 'raw':
            continue
        row[f'{name}_fn_mae'] = _mae(r['f_n'], fn, sel)
        row[f'{name}_fn'] = row[f'{name}_fn_mae'] / raw_n
        row[f'{name}_ft'] = _mae(r['f_t'], ft, sel) / raw_t
        if name in ADAPTING and 'c' in r:
            err = np.abs(r['c'][i2:] / m.c_n - 1.0)
            row[f'{name}_c2'], row[f'{name}_cmax'] = float(err[0]), float(np.max(err))
            row[f'{name}_sc2'] = float(r['sigma_c'][i2] / r['c'][i2])
        if name in FILTERS:
            flags = window_flags(s.t, r['nis'], r['n_meas'], 1.0, alpha, t0=s.t[c.start])
            after = [f for t0, f in flags if t0 >= t_ref + 1.0 - 1e-9]
            row[f'{name}_nis_windows'], row[f'{name}_nis_oob'] = len(after), int(sum(after))
            e = (r['f_n'] - fn)[sel][1:] / r['sigma_fn'][sel][1:]
            row[f'{name}_zscore_std'] = float(np.std(e))
    if 'learned' in res:
        adm = np.abs(ft) <= m.mu * np.abs(fn) + 0.01
        row['learned_brier'] = float(np.mean((res['learned']['p_admissible'][sel] - adm[sel]) ** 2))
    return row


def evaluate(streams: Dict[str, EvalStream], cfg: dict, noise: ProcessNoise,
             process_for_world: Dict[str, Callable], pinn=None, keep=(), progress=None):
    """Rows for every case; the per-method series of the cases named in `keep` (for plots)."""
    rows, kept = [], {}
    for i, (name, es) in enumerate(streams.items()):
        res = run_methods(es, cfg, noise, process_for_world.get(es.case.world), pinn)
        rows.append(case_row(es, res, cfg))
        if name in keep:
            kept[name] = (es, res)
        if progress is not None:
            progress(i + 1, len(streams), name)
    return rows, kept


def wrong_descriptor(es: EvalStream, cfg: dict, noise: ProcessNoise, process_for: Callable,
                     wrong) -> float:
    """Seconds from contact to the sliding NIS monitor's first alarm when the learned observer is
    told the wrong material's descriptor (inf: never)."""
    from contact_estimator.observer.nis import first_alarm
    r = learned_ekf(es, cfg, noise, process_for, descriptor_of=wrong)
    return first_alarm(es.series.t, r['nis'], r['n_meas'], es.case.profile.t_contact, 1.0,
                       _settings(cfg)[2])


def finite_max(values) -> float:
    vals = [v for v in values if v is not None and not (isinstance(v, float) and math.isnan(v))]
    return max(vals) if vals else math.nan
