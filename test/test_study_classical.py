"""The classical rows of the study (study.classical over observer.baselines): in Tables 1 and 3
and the summary of the quick study, on the same test samples as the learned models; the raw row
against an independent recount; the known-parameter floor no worse than raw; the LS fit sees
only its training window."""
import json

import numpy as np
import pytest
from study_support import records

from contact_estimator.config import load_config
from contact_estimator.data.protocol import build_dataset
from contact_estimator.data.synthetic import synthetic_contact_data
from contact_estimator.physics.lugre import PhysicsConfig
from contact_estimator.physics.materials import TRAIN, load_materials
from contact_estimator.study import classical
from contact_estimator.study.cells import load_study_config
from contact_estimator.study.executor import trains
from contact_estimator.study.format import CLASSICAL, METHOD_NAMES
from contact_estimator.study.results import Results


@pytest.fixture(scope='module')
def results(quick_study):
    return json.loads((quick_study / 'results.json').read_text())


def _section(report: str, title_start: str) -> str:
    i = report.index(f'\n## {title_start}')
    return report[i:report.find('\n## ', i + 1)]


def test_classical_rows_stand_in_tables_1_and_3_and_the_summary(quick_study, results):
    report = (quick_study / 'report.md').read_text()
    R = Results(results)
    assert R.variants(CLASSICAL) == [(m, 'none') for m in CLASSICAL]
    t1, t3 = _section(report, 'Table 1 '), _section(report, 'Table 3 ')
    for method in CLASSICAL:
        name = METHOD_NAMES[method]
        for cond in R.conditions:          # every condition of the quick grid has its row
            assert f'| {cond[0]}, σ={cond[1]:g}, {cond[2]} | {name} |' in t1, (method, cond)
        assert f'| {name} |' in t3, method
    summary = _section(report, 'Summary')
    assert 'Where a learned model wins and where it loses' in summary
    for method in CLASSICAL:                   # the win/lose table: a row per classical estimator
        assert f'| {METHOD_NAMES[method]} | wins ' in summary, method


def test_classical_cells_train_nothing_and_wait_for_no_stage1(results):
    cells = {k: v for k, v in results['cells'].items() if v['cell']['kind'] == 'classical'}
    assert len(cells) == 10 and all(v['status'] == 'ok' for v in cells.values())
    assert all('checkpoint' not in v and v['net_evaluations'] == 0 for v in cells.values())
    assert not any(trains(dict(v['cell'])) for v in cells.values())


def _dataset(results, scope='interp'):
    cfg = load_study_config(quick=True)
    cell = next(v['cell'] for v in results['cells'].values()
                if v['cell']['kind'] == 'classical' and v['cell']['scope'] == scope)
    mats, dcfg = load_materials(), load_config('dataset')
    data = synthetic_contact_data(mats, dcfg)
    return cfg, cell, build_dataset(data, cell['density'], cell['noise'], cell['scope'],
                                    cell['seed'], dataset_cfg=dcfg)


def _pooled(results, cell_id, metric):
    return next(r['value'] for r in records(results, cell_id)
                if r['metric'] == metric and r['material'] is None)


def test_raw_row_matches_an_independent_recount(results):
    """Raw F_n / F_t MAE = mean |k (δ_meas − δ)|, |σ0 (z_meas − z)| over the test split, from a
    dataset built here (same seed: same noise draw)."""
    _cfg, cell, ds = _dataset(results)
    k = np.array([m.k for m in ds.materials])[ds.test.material_index]
    s0 = np.array([m.sigma0 for m in ds.materials])[ds.test.material_index]
    err = ds.test.y - ds.test.y_true
    cid = f"{cell['density']}_n{cell['noise']:g}_{cell['scope']}_raw_none_s{cell['seed']}"
    assert _pooled(results, cid, 'mae_f_n') == pytest.approx(np.mean(np.abs(k * err[:, 0])), rel=1e-9)
    assert _pooled(results, cid, 'mae_f_t') == pytest.approx(np.mean(np.abs(s0 * err[:, 2])), rel=1e-9)
    assert _pooled(results, cid, 'mae_v') == pytest.approx(np.mean(np.abs(err[:, 1])), rel=1e-9)


def test_known_parameter_simulation_is_no_worse_than_raw_or_the_fit(results):
    R = Results(results)
    for cond in R.conditions:
        for metric in ('mae_f_n', 'mae_f_t', 'mae_delta', 'zs_mae_f_n'):
            known = R.ms(cond, 'known_sim', 'none', metric)[0]
            raw = R.ms(cond, 'raw', 'none', metric)[0]
            fit = R.ms(cond, 'lsq_sim', 'none', metric)[0]
            assert known <= raw and known <= fit, (cond, metric, known, raw, fit)
        # the fitted model beats the raw measurement on forces (the issue: 0.20-0.26 N vs 1.25 N)
        assert R.ms(cond, 'lsq_sim', 'none', 'mae_f_n')[0] < R.ms(cond, 'raw', 'none', 'mae_f_n')[0]


def _stream(ds, cell, cfg, name):
    return classical.streams_of(ds, cell, cfg)[name]


def test_the_lsq_row_is_the_baselines_fit_and_extrapolation_fits_the_window_only(results):
    from contact_estimator.observer import baselines as bl
    cfg, cell, ds = _dataset(results, 'interp')
    mat = next(m for m in ds.materials if m.split == TRAIN)
    ctx = {'settings': classical.settings(cfg), 'mass': ds.mass, 'effect': None}
    t, y, f, window, std = _stream(ds, cell, cfg, mat.name)
    assert window.all()
    ours = classical.estimate('lsq_sim', mat, (t, y, f, window, std), ctx)
    ref = bl.ls_fit_simulate(mat, t, y, f, 0, ds.mass)
    np.testing.assert_allclose(ours['f_n'], ref['f_n'], rtol=1e-12, atol=1e-12)
    # extrapolation: measurements after the split time do not change the fit (they would in interp)
    cfg, cell, ds = _dataset(results, 'extrap')
    t, y, f, window, std = _stream(ds, cell, cfg, mat.name)
    assert 0 < window.sum() < len(t)
    spoiled = y.copy()
    spoiled[~window, 1] += np.linspace(0, 5, (~window).sum())
    a = classical.estimate('lsq_sim', mat, (t, y, f, window, std), ctx)['f_n']
    b = classical.estimate('lsq_sim', mat, (t, spoiled, f, window, std), ctx)['f_n']
    c = classical.estimate('lsq_sim', mat, (t, spoiled, f, np.ones_like(window), std), ctx)['f_n']
    np.testing.assert_array_equal(a, b)
    assert np.max(np.abs(c - a)) > 1e-3 * np.max(np.abs(a))


def test_stream_estimate_answers_on_the_stream_stamps_only(results):
    cfg, cell, ds = _dataset(results)
    phys = PhysicsConfig.from_config(load_config('dataset'))
    model = classical.classical_model(ds, dict(cell, method='raw'), cfg, phys)
    mat = ds.materials[0]
    t = ds.collocation.t[ds.collocation.material_index == 0]
    np.testing.assert_array_equal(model.predict(mat, t[:5]).delta,
                                  ds.collocation.y[ds.collocation.material_index == 0][:5, 0])
    with pytest.raises(ValueError, match='time stamps only'):
        model.predict(mat, [t[1] + 0.3 * (t[2] - t[1])])


def test_an_unknown_classical_estimator_is_refused_by_name():
    with pytest.raises(ValueError, match='kalman'):
        classical.settings({'classical': {'methods': ['raw', 'kalman']}})
    with pytest.raises(ValueError, match='window'):
        classical.settings({'classical': {'methods': [], 'window': 3}})


def test_the_verdict_says_where_a_learned_model_wins_and_where_it_loses(results):
    """With the raw row made 1000x worse in the interpolation condition only, the text says the
    learned model wins against it there (and only there) and still loses elsewhere."""
    from contact_estimator.study.tables_classical import classical_text, versus
    spoiled = dict(results, records=[
        dict(r, value=r['value'] * 1000) if (r['method'] == 'raw' and r['scope'] == 'interp'
                                            and r['value'] is not None) else r
        for r in results['records']])
    R = Results(spoiled)
    wins, losses = versus(R, ('raw', 'none'), 'mae_f_n')
    assert [c[2] for c in wins] == ['interp'] and [c[2] for c in losses] == ['extrap']
    text = classical_text(R)
    assert 'against raw measurement wins only in sparse σ=0.01 interp' in text
    assert 'loses to causal Savitzky–Golay' in text
    assert 'wins only' not in classical_text(Results(results))
