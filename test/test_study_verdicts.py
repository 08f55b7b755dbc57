"""The verdict rules of the paper's claims (the abstract's headline numbers and the sections'
bands) and the fit diagnostics, on constructed results."""
from study_support import grid, synthetic_results

from contact_estimator.study.report import build_report
from contact_estimator.study.results import Results
from contact_estimator.study.verdicts import diagnostics, verdicts

PAPER_LIKE = grid({('dense', 'interp'): {'data': 1.0, 'pinn': 0.95, 'pinn_penalty': 0.97},
                   ('sparse', 'interp'): {'data': 2.0, 'pinn': 1.1, 'pinn_penalty': 1.15},
                   ('dense', 'extrap'): {'data': 3.0, 'pinn': 3.0, 'pinn_penalty': 3.05},
                   ('sparse', 'extrap'): {'data': 4.0, 'pinn': 4.1, 'pinn_penalty': 4.1}})


UDE_OK = {'train': 0.05, 'zero_shot': 0.12}


def statuses(res):
    return {v.claim: v.status for v in verdicts(Results(res))}


def test_paper_like_numbers_reproduce_every_claim():
    res = synthetic_results(PAPER_LIKE, {'data': 0.03, 'pinn': 0.02, 'pinn_penalty': 0.007},
                            zs_gap=0.03, ude_err={'train': 0.05, 'zero_shot': 0.12})
    assert statuses(res) == {'sparse': 'reproduced', 'force': 'reproduced',
                             'penalty': 'reproduced', 'hard': 'not measured',
                             'zero_shot_gain': 'reproduced', 'zero_shot': 'reproduced',
                             'extrap': 'reproduced', 'ude': 'reproduced'}
    # penalty: (0.02 - 0.007) / 0.02 = 65 % reduction appears in the measured text
    pen = next(v for v in verdicts(Results(res)) if v.claim == 'penalty')
    assert '65.0 %' in pen.measured
    # force: (2.0 - 1.1) / 2.0 = 45 % F_n reduction (sparse), against the paper's 53 %
    force = next(v for v in verdicts(Results(res)) if v.claim == 'force')
    assert force.ours.startswith('up to 45.0 %') and '53 %' in force.paper
    report = build_report(res)
    assert 'reproduced' in report and report.count('Measured:') == 8 and 'n/a' not in report


def test_opposite_numbers_refute_every_claim():
    opposite = grid({('dense', 'interp'): {'data': 1.0, 'pinn': 0.5, 'pinn_penalty': 0.5},
                     ('sparse', 'interp'): {'data': 2.0, 'pinn': 2.2, 'pinn_penalty': 2.2},
                     ('dense', 'extrap'): {'data': 3.0, 'pinn': 1.5, 'pinn_penalty': 1.5},
                     ('sparse', 'extrap'): {'data': 4.0, 'pinn': 2.0, 'pinn_penalty': 2.0}})
    res = synthetic_results(opposite, {'data': 0.03, 'pinn': 0.02, 'pinn_penalty': 0.025},
                            zs_gap=0.6, ude_err={'train': 0.5, 'zero_shot': 0.9})
    data_zs = {(r['density'], r['scope'], r['seed']): r['value'] for r in res['records']
               if r['metric'] == 'zs_mae_delta' and r['method'] == 'data'}
    for r in res['records']:          # physics transfers worse to the unseen materials
        if r['metric'] == 'zs_mae_delta' and r['method'] != 'data':
            r['value'] = 1.5 * data_zs[(r['density'], r['scope'], r['seed'])]
    assert statuses(res) == {'sparse': 'refuted', 'force': 'refuted', 'penalty': 'refuted',
                             'hard': 'not measured', 'zero_shot_gain': 'refuted',
                             'zero_shot': 'refuted', 'extrap': 'refuted', 'ude': 'refuted'}


def test_in_between_numbers_are_partly():
    res = synthetic_results(PAPER_LIKE, {'data': 0.03, 'pinn': 0.02, 'pinn_penalty': 0.014},
                            zs_gap=0.1, ude_err={'train': 0.1, 'zero_shot': 0.4})
    got = statuses(res)
    assert got['penalty'] == 'partly' and got['zero_shot'] == 'partly' and got['ude'] == 'partly'


def test_dense_collocation_evidence_turns_a_refutation_into_partly():
    mae = grid({('dense', 'interp'): {'data': 1.0, 'pinn': 0.5, 'pinn_penalty': 0.5},
                ('sparse', 'interp'): {'data': 2.0, 'pinn': 2.2, 'pinn_penalty': 2.2},
                ('dense', 'extrap'): {'data': 3.0, 'pinn': 3.0, 'pinn_penalty': 3.0},
                ('sparse', 'extrap'): {'data': 4.0, 'pinn': 4.0, 'pinn_penalty': 4.0}})
    viol, ude = {'pinn': 0.02, 'pinn_penalty': 0.007}, {'train': 0.05, 'zero_shot': 0.05}
    base = statuses(synthetic_results(mae, viol, 0.0, ude))
    assert base['sparse'] == 'refuted' and base['extrap'] == 'reproduced'
    # PINN with dense collocation: large gain when sparse (and in extrapolation)
    mae.update({('dense', 'interp', 'pinn', 'dense'): 0.9, ('sparse', 'interp', 'pinn', 'dense'): 0.2,
                ('dense', 'extrap', 'pinn', 'dense'): 1.5, ('sparse', 'extrap', 'pinn', 'dense'): 2.0})
    got = {v.claim: v for v in verdicts(Results(synthetic_results(mae, viol, 0.0, ude)))}
    assert got['sparse'].status == 'partly' and 'PINN [dense]' in got['sparse'].measured
    assert got['extrap'].status == 'partly'


def test_no_ude_cells_is_not_measured():
    res = synthetic_results(PAPER_LIKE, {}, 0.0, {'train': 0.05, 'zero_shot': 0.05})
    res['records'] = [r for r in res['records'] if r['method'] != 'ude']
    ude = next(v for v in verdicts(Results(res)) if v.claim == 'ude')
    assert (ude.status, ude.measured) == ('not measured', 'no UDE cells')


def test_fit_diagnostics_flag_one_failed_seed_that_the_mean_hides():
    mae = grid({(d, s): {'data': 1.0, 'pinn': 1.0, 'pinn_penalty': 1.0}
                for d in ('dense', 'sparse') for s in ('interp', 'extrap')})
    res = synthetic_results(mae, {}, 0.0, {'train': 0.05, 'zero_shot': 0.05})
    for r in list(res['records']):   # nMAE: seeds 0, 2 fit (0.05), seed 1 of sparse PINN does not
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


def test_hard_cone_verdict_reads_its_cost_against_the_penalty_and_its_violations():
    mae = dict(PAPER_LIKE)
    for (d, s) in (('dense', 'interp'), ('sparse', 'interp'), ('dense', 'extrap'), ('sparse', 'extrap')):
        mae[(d, s, 'pinn_hard', 'paper')] = mae[(d, s, 'pinn_penalty')] * (1.3 if d == 'sparse' else 1.0)
    viol = {'data': 0.03, 'pinn': 0.02, 'pinn_penalty': 0.007, 'pinn_hard': 0.0}
    hard = next(v for v in verdicts(Results(synthetic_results(mae, viol, 0.03, UDE_OK)))
                if v.claim == 'hard')
    assert hard.status == 'reproduced' and '+30.0 %' in hard.ours and '0.00 %' in hard.ours
    for key in list(mae):                           # as good as the penalty: refuted
        if key[2] == 'pinn_hard':
            mae[key] = mae[key[:3][:2] + ('pinn_penalty',)]
    hard = next(v for v in verdicts(Results(synthetic_results(mae, viol, 0.03, UDE_OK)))
                if v.claim == 'hard')
    assert hard.status == 'refuted'
