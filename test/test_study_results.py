"""results.json of the quick study (real training on an embedded Ray instance): every cell's
records, the truth floor against an independent recount, and the trained models it keeps."""
import json
import math

import numpy as np
import pytest
from study_support import records

from contact_estimator import study
from contact_estimator.config import load_config
from contact_estimator.data.protocol import build_dataset
from contact_estimator.data.synthetic import synthetic_contact_data
from contact_estimator.models.contact_model import ContactModel
from contact_estimator.physics.lugre import cone_violation
from contact_estimator.physics.materials import load_materials
from contact_estimator.study.cells import code_hash
from contact_estimator.study.format import CLASSICAL

STATE_METRICS = ('mae_delta', 'mae_v', 'mae_f_n', 'mae_f_t', 'rms_r1', 'rms_r2', 'rms_r3',
                 'rms_residual', 'violation_rate', 'violation_rate_truth', 'nmae_delta',
                 'zs_mae_delta', 'zs_nmae_delta', 'zs_gap_nmae_delta', 'train_wall_s')
UDE_METRICS = ('ude_c_n_hat', 'ude_rel_err', 'ude_b', 'ude_c', 'ude_cv_g', 'ude_corr')


@pytest.fixture(scope='module')
def results(quick_study):
    return json.loads((quick_study / 'results.json').read_text())


@pytest.fixture(scope='module')
def grid_cells():
    return study.expand_cells(study.load_study_config(quick=True))


@pytest.fixture(scope='module')
def cells(grid_cells):
    """The cells that train a model (the classical ones: test_study_classical.py)."""
    return [c for c in grid_cells if c['kind'] != 'classical']


def test_quick_study_covers_every_cell_of_its_grid(results, cells, grid_cells):
    assert len(cells) >= 9 and {c['method'] for c in cells} == {'data', 'pinn', 'pinn_penalty',
                                                             'pinn_hard', 'ude'}
    assert {c['method'] for c in grid_cells if c['kind'] == 'classical'} == set(CLASSICAL)
    assert {c['scope'] for c in cells} == {'interp', 'extrap'}
    assert results['failures'] == {}
    assert results['config']['quick'] is True and results['versions']['torch']
    # the run log: one run that ran every cell, on the embedded Ray instance
    assert [(r['ok'], r['failed'], r['skipped']) for r in results['runs']] == \
        [(len(grid_cells), 0, 0)]
    assert results['runs'][0]['wall_s'] > 0 and results['runs'][0]['workers'] == 2
    assert results['runs'][0]['executor'].startswith('embedded Ray on 127.0.0.1: 1 node(s), 2 CPU')
    zs_names = [m.name for m in load_materials() if m.split == 'zero_shot']
    all_names = [m.name for m in load_materials()]
    for cell in cells:
        info = results['cells'][cell['id']]
        assert info['status'] == 'ok' and info['torch_threads'] == 1
        assert info['code_hash'] == code_hash() and info['worker']['node_id']
        recs = records(results, cell['id'])
        assert all(r['config_hash'] == results['config_hash'] for r in recs)
        pooled = {r['metric']: r['value'] for r in recs if r['material'] is None}
        for metric in STATE_METRICS:
            assert metric in pooled and math.isfinite(pooled[metric]), (cell['id'], metric)
        assert pooled['mae_delta'] > 0 and 0 <= pooled['violation_rate'] <= 1
        zs = {r['material'] for r in recs if r['metric'] == 'zs_mae_delta' and r['material']}
        assert zs == set(zs_names)
        if cell['method'] == 'ude':
            for metric in UDE_METRICS:
                mats = {r['material'] for r in recs if r['metric'] == metric}
                assert mats == set(all_names), metric
        if cell['method'] in ('pinn', 'pinn_penalty', 'ude'):
            assert 'residual_weight_r2' in pooled


def test_truth_floor_matches_an_independent_recount(results, cells):
    """violation_rate_truth of a cell == the cone rule applied to the exact forces of its test split."""
    cell = next(c for c in cells if c['method'] == 'data' and c['scope'] == 'interp')
    mats = load_materials()
    dcfg = load_config('dataset')
    ds = build_dataset(synthetic_contact_data(mats, dcfg), cell['density'], cell['noise'],
                       cell['scope'], cell['seed'], dataset_cfg=dcfg)
    k = np.array([m.k for m in ds.materials])[ds.test.material_index]
    s0 = np.array([m.sigma0 for m in ds.materials])[ds.test.material_index]
    mu = np.array([m.mu for m in ds.materials])[ds.test.material_index]
    expected = float(np.mean(cone_violation(k * ds.test.y_true[:, 0], s0 * ds.test.y_true[:, 2], mu)))
    got = next(r['value'] for r in records(results, cell['id'])
               if r['metric'] == 'violation_rate_truth' and r['material'] is None)
    assert got == pytest.approx(expected, abs=1e-12)
    assert 0 < got < 0.05    # the reduced LuGre truth violates only near delta = 0


def test_every_cell_keeps_its_trained_model_and_it_predicts_the_figures(quick_study, results,
                                                                      cells):
    """cells/<id>.pt (written by the head from the worker's bytes) loads as a ContactModel whose
    predictions are the figure arrays the worker computed."""
    for cell in cells:
        assert results['cells'][cell['id']]['checkpoint'] == f'cells/{cell["id"]}.pt'
        model = ContactModel.load(quick_study / 'cells' / f'{cell["id"]}.pt')
        assert model.method == cell['method']
        assert model.provenance == {'study_config_hash': results['config_hash'], 'cell': cell['id']}
    fig = next(c for c in cells if c['method'] == 'pinn' and c['scope'] == 'interp')
    arrays = np.load(quick_study / 'cells' / f'{fig["id"]}.npz')
    model = ContactModel.load(quick_study / 'cells' / f'{fig["id"]}.pt')
    name = str(arrays['zs_names'][0])
    pred = model.predict(model.material(name), arrays['t'].astype(np.float64))
    # float32: the worker (other threads, another reduction order) and this process agree to a
    # few ulp of the channel's scale (measured: 2.9e-9 apart at a value of 1.1e-4, AMD EPYC)
    want = arrays['zs_pred'][0][:, 0]
    np.testing.assert_allclose(pred.delta, want, rtol=1e-5, atol=1e-6 * float(np.abs(want).max()))
