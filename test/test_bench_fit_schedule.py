"""bench fit_schedule: the fit diagnostic and the dense-data gain it reports, on hand-made records
(the study's rule: nMAE delta > 0.5 did not fit; gain = 1 - median PINN / median data-only)."""
import json

import pytest

from contact_estimator.bench.fit_schedule import (
    CANDIDATES,
    before_after,
    study_records,
    summary,
)
from contact_estimator.training.config import training_config


def _rec(cand, dens, method, seed, nmae, mae):
    return {'candidate': cand, 'density': dens, 'method': method, 'collocation': 'paper',
            'seed': seed, 'nmae_delta': nmae, 'mae_delta': mae, 'mae_f_n': 10 * mae,
            'fits': nmae <= 0.5, 'seconds': 1.0, 'stage1_best_epoch': 3, 'lbfgs_stop': 'x'}


def test_summary_counts_unfit_seeds_and_takes_the_gain_of_seed_medians():
    recs = [_rec('before', 'sparse', 'pinn', s, n, m)
            for s, n, m in ((0, 0.03, 2.0), (1, 0.77, 36.0), (2, 0.82, 35.0))]
    recs += [_rec('before', 'sparse', 'data', s, 0.05, m) for s, m in ((0, 4.0), (1, 2.0), (2, 3.0))]
    recs += [_rec('default', 'sparse', 'pinn', s, 0.01, m) for s, m in ((0, 1.0), (1, 1.5), (2, 0.5))]
    recs += [_rec('default', 'sparse', 'data', s, 0.03, 2.0) for s in (0, 1, 2)]
    summ = summary(recs)
    assert summ['before']['sparse']['not_fit'] == ['pinn/paper seed 1 (0.77)',
                                                   'pinn/paper seed 2 (0.82)']
    assert summ['before']['sparse']['pinn_gain_mae_delta_pct'] == round(100 * (1 - 35 / 3), 1)
    assert summ['default']['sparse']['not_fit'] == []
    assert summ['default']['sparse']['pinn_gain_mae_delta_pct'] == pytest.approx(50.0)
    ba = before_after(summ)['sparse']
    assert ba['nmae_delta_before_after']['pinn/paper']['1'] == [0.77, 0.01]
    assert ba['pinn_gain_pct_before_after'] == [pytest.approx(-1066.7), 50.0]


def test_study_records_read_the_pooled_interp_cells(tmp_path):
    base = {'density': 'sparse', 'noise': 0.01, 'scope': 'interp', 'method': 'data',
            'collocation': 'none', 'seed': 1, 'material': None}
    records = [dict(base, metric='nmae_delta', value=0.9), dict(base, metric='mae_delta', value=0.03),
               dict(base, metric='mae_f_n', value=100.0),
               dict(base, metric='nmae_delta', value=0.1, material='material_1'),
               dict(base, metric='nmae_delta', value=0.1, scope='extrap')]
    path = tmp_path / 'results.json'
    path.write_text(json.dumps({'records': records}))
    [rec] = list(study_records(path))
    assert (rec['method'], rec['collocation'], rec['seed'], rec['fits']) == ('data', 'paper', 1, False)
    assert rec['mae_delta'] == 0.03


def test_before_candidate_is_the_first_study_schedule():
    cfg = training_config(None, overrides=CANDIDATES['before'])
    st = cfg['schedule']
    assert (st['stage1']['lr'], st['stage1']['patience'], st['stage3']['max_iter']) == (1e-4, 150, 300)
    assert training_config(None, overrides=CANDIDATES['default']) == training_config(None)
