"""The quick study end to end (real training in spawned workers), its report, and resume."""
import json
import math

import numpy as np
import pytest
import yaml

from contact_estimator import study
from contact_estimator.config import load_config, load_yaml
from contact_estimator.data.protocol import build_dataset
from contact_estimator.data.synthetic import synthetic_contact_data
from contact_estimator.physics.lugre import cone_violation
from contact_estimator.physics.materials import load_materials
from contact_estimator.study.report import TABLE_TITLES

STATE_METRICS = ('mae_delta', 'mae_v', 'mae_f_n', 'mae_f_t', 'rms_r1', 'rms_r2', 'rms_r3',
                 'rms_residual', 'violation_rate', 'violation_rate_truth', 'nmae_delta',
                 'zs_mae_delta', 'zs_nmae_delta', 'zs_gap_nmae_delta', 'train_wall_s')
UDE_METRICS = ('ude_c_n_hat', 'ude_rel_err', 'ude_b', 'ude_c', 'ude_cv_g', 'ude_corr')


@pytest.fixture(scope='module')
def quick_study(tmp_path_factory):
    out = tmp_path_factory.mktemp('study') / 'quick'
    rc = study.main(['--quick', '--workers', '2', '--no-progress', '--out', str(out)])
    assert rc == 0
    return out


def _records(results, cell):
    return [r for r in results['records'] if r['cell'] == cell]


def test_quick_study_covers_every_cell_of_its_grid(quick_study):
    results = json.loads((quick_study / 'results.json').read_text())
    cfg = study.load_study_config(quick=True)
    cells = study.expand_cells(cfg)
    assert len(cells) >= 7 and {c['method'] for c in cells} == {'data', 'pinn', 'pinn_penalty', 'ude'}
    assert {c['scope'] for c in cells} == {'interp', 'extrap'}
    assert results['failures'] == {}
    assert results['config']['quick'] is True and results['versions']['torch']
    # the run log: one run that trained every cell
    assert [(r['ok'], r['failed'], r['skipped']) for r in results['runs']] == [(len(cells), 0, 0)]
    assert results['runs'][0]['wall_s'] > 0
    zs_names = [m.name for m in load_materials() if m.split == 'zero_shot']
    all_names = [m.name for m in load_materials()]
    for cell in cells:
        info = results['cells'][cell['id']]
        assert info['status'] == 'ok' and info['torch_threads'] == 1
        recs = _records(results, cell['id'])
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


def test_truth_floor_matches_an_independent_recount(quick_study):
    """violation_rate_truth of a cell == the cone rule applied to the exact forces of its test split."""
    results = json.loads((quick_study / 'results.json').read_text())
    cell = next(c for c in study.expand_cells(study.load_study_config(quick=True))
                if c['method'] == 'data' and c['scope'] == 'interp')
    mats = load_materials()
    dcfg = load_config('dataset')
    ds = build_dataset(synthetic_contact_data(mats, dcfg), cell['density'], cell['noise'],
                       cell['scope'], cell['seed'], dataset_cfg=dcfg)
    k = np.array([m.k for m in ds.materials])[ds.test.material_index]
    s0 = np.array([m.sigma0 for m in ds.materials])[ds.test.material_index]
    mu = np.array([m.mu for m in ds.materials])[ds.test.material_index]
    expected = float(np.mean(cone_violation(k * ds.test.y_true[:, 0], s0 * ds.test.y_true[:, 2], mu)))
    got = next(r['value'] for r in _records(results, cell['id'])
               if r['metric'] == 'violation_rate_truth' and r['material'] is None)
    assert got == pytest.approx(expected, abs=1e-12)
    counted = next(r['value'] for r in _records(results, cell['id'])
                   if r['metric'] == 'violation_rate_truth' and r['material'] is None)
    assert 0 < counted < 0.05    # the reduced LuGre truth violates only near delta = 0


def test_report_has_every_table_verdict_and_figures(quick_study):
    report = (quick_study / 'report.md').read_text()
    for title in TABLE_TITLES.values():
        assert f'## {title}' in report
    assert '## Verdict' in report
    for claim in ('sparse', 'penalty', 'zero_shot', 'extrap', 'ude'):
        text = load_yaml('study')['paper']['claims'][claim]
        assert text in report
    assert report.count('Measured:') == 5
    # the table cells hold measured numbers: Table 1's first data row has a finite MAE
    rows = [ln for ln in report.splitlines() if ln.startswith('| sparse, σ=0.01, interp | data-only')]
    assert rows and float(rows[0].split('|')[3].split()[0]) > 0
    for name in ('fig1_ablation.png', 'fig2_zero_shot_material_3.png', 'fig3_ude_g.png',
                 'fig4_zero_shot_material_6.png', 'fig5_zero_shot_material_9.png'):
        path = quick_study / name
        assert path.read_bytes()[:8] == b'\x89PNG\r\n\x1a\n', name
        assert f'({name})' in report


def test_resume_skips_done_cells_and_reruns_only_missing_ones(quick_study):
    path = quick_study / 'results.json'
    before = json.loads(path.read_text())
    cfg = study.load_study_config(quick=True)
    summary = study.run_study(cfg, quick_study, workers=2, progress=False,
                                     make_report=False, log=lambda *a: None)
    assert summary['ran'] == 0 and summary['skipped'] == summary['cells']
    assert json.loads(path.read_text())['records'] == before['records']
    # drop one finished cell: the rerun trains exactly that cell and leaves the others untouched
    victim = next(c for c in study.expand_cells(cfg) if c['method'] == 'data'
                  and c['scope'] == 'extrap')['id']
    trimmed = dict(before)
    trimmed['cells'] = {k: v for k, v in before['cells'].items() if k != victim}
    trimmed['records'] = [r for r in before['records'] if r['cell'] != victim]
    path.write_text(json.dumps(trimmed))
    summary = study.run_study(cfg, quick_study, workers=1, progress=False,
                                     make_report=False, log=lambda *a: None)
    assert summary['ran'] == 1 and summary['ok'] == 1 and summary['skipped'] == summary['cells'] - 1
    after = json.loads(path.read_text())
    assert after['cells'][victim]['status'] == 'ok'
    others = [r for r in after['records'] if r['cell'] != victim]
    assert others == [r for r in before['records'] if r['cell'] != victim]
    assert len(_records(after, victim)) == len(_records(before, victim))
    assert [r['ok'] for r in after['runs']][-1] == 1     # the resumed run is logged too


def test_config_hash_ignores_the_grid_but_not_training(tmp_path):
    cfg = study.load_study_config(quick=True)
    mats = load_materials()
    dcfg = load_config('dataset')
    tcfg = study.resolve_training_config(cfg['training'])
    from contact_estimator.config import config_hash
    h0 = config_hash(study.hash_basis(cfg, tcfg, dcfg, mats))
    bigger = dict(cfg, grid=dict(cfg['grid'], seeds=[0, 1, 2]))
    assert config_hash(study.hash_basis(bigger, tcfg, dcfg, mats)) == h0
    assert len(study.expand_cells(bigger)) == 3 * len(study.expand_cells(cfg))
    tcfg2 = study.resolve_training_config({'preset': 'quick',
                                                  'overrides': {'runtime': {'threads': 2}}})
    assert config_hash(study.hash_basis(cfg, tcfg2, dcfg, mats)) != h0


def test_bad_config_is_refused_with_a_clear_error(tmp_path, capsys):
    cfg = load_yaml('study')
    cfg['grid']['methods'] = ['data', 'transformer']
    path = tmp_path / 'bad.yaml'
    path.write_text(yaml.safe_dump(cfg))
    assert study.main(['--config', str(path), '--out', str(tmp_path / 'o')]) == 2
    assert 'transformer' in capsys.readouterr().err
    assert study.main(['--report-only', '--out', str(tmp_path / 'nothing')]) == 2


# ----------------------------------------------------------------------------- verdict logic
def _synthetic_results(mae, viol, zs_gap, ude_err, seeds=(0, 1, 2)):
    """results.json-shaped dict from per-(density, scope, method) values (noise 0.01, paper coll)."""
    cfg = load_yaml('study')
    cfg['materials'] = [m.to_dict() for m in load_materials()]
    recs = []

    def rec(density, scope, method, coll, metric, value, seed, material=None):
        recs.append({'cell': f'{density}_{scope}_{method}_{coll}_s{seed}', 'config_hash': 'h',
                     'kind': 'ablation', 'density': density, 'noise': 0.01, 'scope': scope,
                     'method': method, 'collocation': coll, 'seed': seed, 'material': material,
                     'metric': metric, 'value': value})
    for key, value in mae.items():
        density, scope, method = key[:3]
        coll = key[3] if len(key) > 3 else ('none' if method == 'data' else 'paper')
        for i, seed in enumerate(seeds):
            jitter = 1 + 0.01 * (i - 1)
            rec(density, scope, method, coll, 'mae_delta', value * jitter, seed)
            rec(density, scope, method, coll, 'violation_rate', viol.get(method, 0.01) * jitter, seed)
            rec(density, scope, method, coll, 'violation_rate_truth', 0.002, seed)
            rec(density, scope, method, coll, 'zs_gap_nmae_delta', zs_gap, seed)
    for seed in seeds:
        rec('dense', 'interp', 'ude', 'paper', 'mae_delta', 0.01, seed)
        for m in cfg['materials']:
            rec('dense', 'interp', 'ude', 'paper', 'ude_rel_err', ude_err[m['split']], seed,
                m['name'])
    return {'config_hash': 'h', 'config': cfg, 'records': recs, 'cells': {}}


def _grid(values):
    return {(d, s, m): values[(d, s)][m] for d in ('dense', 'sparse') for s in ('interp', 'extrap')
            for m in ('data', 'pinn', 'pinn_penalty')}


def test_verdicts_follow_the_measured_numbers():
    from contact_estimator.study.report import build_report
    from contact_estimator.study.results import Results
    from contact_estimator.study.verdicts import verdicts
    paper_like = _grid({('dense', 'interp'): {'data': 1.0, 'pinn': 0.95, 'pinn_penalty': 0.97},
                        ('sparse', 'interp'): {'data': 2.0, 'pinn': 1.4, 'pinn_penalty': 1.45},
                        ('dense', 'extrap'): {'data': 3.0, 'pinn': 3.0, 'pinn_penalty': 3.05},
                        ('sparse', 'extrap'): {'data': 4.0, 'pinn': 4.1, 'pinn_penalty': 4.1}})
    res = _synthetic_results(paper_like, {'data': 0.03, 'pinn': 0.02, 'pinn_penalty': 0.007},
                             zs_gap=0.03, ude_err={'train': 0.05, 'zero_shot': 0.12})
    got = {v['claim']: v['status'] for v in verdicts(Results(res))}
    assert got == {'sparse': 'reproduced', 'penalty': 'reproduced', 'zero_shot': 'reproduced',
                   'extrap': 'reproduced', 'ude': 'reproduced'}
    # penalty: (0.02 - 0.007) / 0.02 = 65 % reduction appears in the measured text
    pen = next(v for v in verdicts(Results(res)) if v['claim'] == 'penalty')
    assert '65.0 %' in pen['measured']
    assert 'reproduced' in build_report(res)

    opposite = _grid({('dense', 'interp'): {'data': 1.0, 'pinn': 0.5, 'pinn_penalty': 0.5},
                      ('sparse', 'interp'): {'data': 2.0, 'pinn': 2.2, 'pinn_penalty': 2.2},
                      ('dense', 'extrap'): {'data': 3.0, 'pinn': 1.5, 'pinn_penalty': 1.5},
                      ('sparse', 'extrap'): {'data': 4.0, 'pinn': 2.0, 'pinn_penalty': 2.0}})
    res = _synthetic_results(opposite, {'data': 0.03, 'pinn': 0.02, 'pinn_penalty': 0.025},
                             zs_gap=0.6, ude_err={'train': 0.5, 'zero_shot': 0.9})
    got = {v['claim']: v['status'] for v in verdicts(Results(res))}
    assert got == {'sparse': 'refuted', 'penalty': 'refuted', 'zero_shot': 'refuted',
                   'extrap': 'refuted', 'ude': 'refuted'}
    res = _synthetic_results(paper_like, {'data': 0.03, 'pinn': 0.02, 'pinn_penalty': 0.014},
                             zs_gap=0.1, ude_err={'train': 0.1, 'zero_shot': 0.4})
    got = {v['claim']: v['status'] for v in verdicts(Results(res))}
    assert got['penalty'] == 'partly' and got['zero_shot'] == 'partly' and got['ude'] == 'partly'


def test_dense_collocation_evidence_turns_a_refutation_into_partly():
    from contact_estimator.study.results import Results
    from contact_estimator.study.verdicts import verdicts
    mae = _grid({('dense', 'interp'): {'data': 1.0, 'pinn': 0.5, 'pinn_penalty': 0.5},
                 ('sparse', 'interp'): {'data': 2.0, 'pinn': 2.2, 'pinn_penalty': 2.2},
                 ('dense', 'extrap'): {'data': 3.0, 'pinn': 3.0, 'pinn_penalty': 3.0},
                 ('sparse', 'extrap'): {'data': 4.0, 'pinn': 4.0, 'pinn_penalty': 4.0}})
    base = {v['claim']: v['status'] for v in verdicts(Results(_synthetic_results(
        mae, {'pinn': 0.02, 'pinn_penalty': 0.007}, 0.0, {'train': 0.05, 'zero_shot': 0.05})))}
    assert base['sparse'] == 'refuted' and base['extrap'] == 'reproduced'
    # PINN with dense collocation: large gain when sparse (and in extrapolation)
    mae.update({('dense', 'interp', 'pinn', 'dense'): 0.9, ('sparse', 'interp', 'pinn', 'dense'): 0.2,
                ('dense', 'extrap', 'pinn', 'dense'): 1.5, ('sparse', 'extrap', 'pinn', 'dense'): 2.0})
    items = verdicts(Results(_synthetic_results(mae, {'pinn': 0.02, 'pinn_penalty': 0.007}, 0.0,
                                                {'train': 0.05, 'zero_shot': 0.05})))
    got = {v['claim']: v for v in items}
    assert got['sparse']['status'] == 'partly' and 'PINN [dense]' in got['sparse']['measured']
    assert got['extrap']['status'] == 'partly'


def test_fit_diagnostics_flag_one_failed_seed_that_the_mean_hides():
    from contact_estimator.study.results import Results
    from contact_estimator.study.verdicts import diagnostics
    mae = _grid({(d, s): {'data': 1.0, 'pinn': 1.0, 'pinn_penalty': 1.0}
                 for d in ('dense', 'sparse') for s in ('interp', 'extrap')})
    res = _synthetic_results(mae, {}, 0.0, {'train': 0.05, 'zero_shot': 0.05})
    for r in res['records']:          # nMAE: seeds 0, 2 fit (0.05), seed 1 of sparse PINN does not
        if r['metric'] == 'mae_delta':
            bad = (r['density'], r['scope'], r['method'], r['seed']) == ('sparse', 'interp', 'pinn', 1)
            res['records'].append(dict(r, metric='nmae_delta', value=0.9 if bad else 0.05))
    text = diagnostics(Results(res))
    assert 'seed 1 0.9' in text and '1 of 3' in text
    assert text.count('| sparse') == 1          # only that model; its mean (0.33) is below 0.5
    for r in res['records']:
        if r['metric'] == 'nmae_delta':
            r['value'] = 0.05
    assert diagnostics(Results(res)).startswith('Every model fits')


def test_variant_study_extends_the_default_config():
    cfg = study.load_study_config('study.physics_weight10')
    base = study.load_study_config()
    assert cfg['grid']['scopes'] == ['interp'] and cfg['grid']['methods'] == ['data', 'pinn']
    assert cfg['training']['overrides']['loss']['physics']['weight'] == 10.0
    assert cfg['evaluation'] == base['evaluation'] and cfg['verdict'] == base['verdict']
    assert 'extends' not in cfg and cfg['quick'] is False
    tcfg = study.resolve_training_config(cfg['training'])
    assert tcfg['loss']['physics']['weight'] == 10.0
    assert study.study_hash(cfg)[0] != study.study_hash(base)[0]
    assert len(study.expand_cells(cfg)) == 2 * 2 * 2 * 3
