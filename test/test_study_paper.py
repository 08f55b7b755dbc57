"""The paper's numbers in config/study.yaml (`paper:`) against a verbatim excerpt of the paper
(test/data/paper_excerpt.txt: its Tables 1, 2, 3, 6, 7 and the sentences with numbers), parsed
here independently; and the percentages the study derives from them against those the paper
prints."""
import math
import re
from pathlib import Path

import pytest

from contact_estimator.config import load_yaml
from contact_estimator.study.paper import Paper, regime_key

EXCERPT = Path(__file__).resolve().parent / 'data' / 'paper_excerpt.txt'
METHODS = {'Data-only': 'data', 'PINN (no penalty)': 'pinn', 'PINN (+ penalty)': 'pinn_penalty'}
MATERIALS = {'Mat 1': 'material_1', 'Mat 2': 'material_2', 'Mat 3': 'material_3',
             'Mat 4': 'material_4', 'Mat 5': 'material_5', 'Mat 6': 'material_6',
             'Mat 9': 'material_9', 'Zero-shot avg.': 'zero_shot_avg',
             'Regular avg.': 'regular_avg'}


def excerpt_block(title: str):
    """The tab-separated rows under '# <title> (...)' up to the next '# ' line."""
    lines = EXCERPT.read_text().splitlines()
    start = next(i for i, ln in enumerate(lines) if ln.startswith(f'# {title} ('))
    out = []
    for ln in lines[start + 1:]:
        if ln.startswith('# '):
            break
        if '\t' in ln:
            out.append([c.strip() for c in ln.split('\t')])
    return out


def regime_of(label: str):
    density = 'dense' if label.startswith('Dense') else 'sparse'
    noise = 0.01 if 'Low Noise' in label or 'low noise' in label else 0.02
    return density, noise


def ablation_rows(title: str):
    """{(density, noise, method): [numbers as printed]} of Table 1 or Table 7."""
    rows, regime = {}, None
    for cells in excerpt_block(title)[1:]:
        if cells[0]:
            regime = regime_of(cells[0])
        else:
            rows[regime + (METHODS[cells[1]],)] = [c for c in cells[2:] if c]
    return rows


@pytest.fixture(scope='module')
def paper():
    return load_yaml('study')['paper']


def test_table7_is_transcribed_cell_for_cell(paper):
    printed = ablation_rows('Table 7')
    got = {(r['density'], r['noise'], r['method']): r for r in paper['table7']}
    assert set(got) == set(printed) and len(got) == 11
    for key, values in printed.items():
        cols = ['mae_delta', 'mae_v', 'mae_f_n', 'mae_f_t', 'rms_residual', 'violation_pct']
        assert [got[key][c] for c in cols] == [float(v) for v in values], key


def test_table1_repeats_table7(paper):
    t7 = {(r['density'], r['noise'], r['method']): r for r in paper['table7']}
    printed = ablation_rows('Table 1')
    assert len(printed) == 9
    for key, values in printed.items():
        row = t7[key]
        assert [row['mae_delta'], row['mae_f_n'], row['rms_residual'], row['violation_pct']] == \
            [float(v) for v in values], key


def test_table2_is_transcribed(paper):
    printed = {MATERIALS[c[0]]: [float(x) for x in c[3:6]] for c in excerpt_block('Table 2')[1:]}
    got = {r['material']: [r['mae_delta'], r['mae_v'], r['mae_f_n']] for r in paper['table2']}
    assert got == printed


def test_table3_is_transcribed_and_its_percentages_follow_from_its_values(paper):
    printed, regime = {}, None
    for cells in excerpt_block('Table 3')[1:]:
        if cells[0]:
            regime = 'extrap_avg' if cells[0].startswith('Extrap') else regime_key(*regime_of(cells[0]))
        printed[(regime, METHODS[cells[1]])] = cells[2:]
    got = {(r['regime'], r['method']): r for r in paper['table3']}
    assert set(got) == set(printed) and len(got) == 9
    p = Paper({'paper': paper})
    for key, (zs, ex) in printed.items():
        row = got[key]
        num = re.compile(r'([0-9.]+)(?: \(([−+][0-9.]+)%\))?')
        (zs_v, zs_pct), (ex_v, ex_pct) = num.match(zs).groups(), num.match(ex).groups()
        assert (row['zs_mae_delta'], row['extrap_mae_delta']) == (float(zs_v), float(ex_v))
        if zs_pct is None:
            assert 'zs_change_pct' not in row and key[1] == 'data'
            continue
        assert row['zs_change_pct'] == float(zs_pct.replace('−', '-'))
        assert row['extrap_change_pct'] == float(ex_pct.replace('−', '-'))
        # the printed percentage is what the values give, to its printed precision
        assert p.zero_shot_change_pct(*key) == pytest.approx(row['zs_change_pct'], abs=0.51)
        assert p.extrap_change_pct(*key) == pytest.approx(row['extrap_change_pct'], abs=0.051)


def test_table6_is_transcribed_and_its_quality_numbers_follow(paper):
    printed = {MATERIALS[c[0]]: [float(x) for x in c[1:4]] for c in excerpt_block('Table 6')
               if c[0] in MATERIALS}
    got = {r['material']: [r['c_n'], r['c_n_hat'], r['rel_err_pct']] for r in paper['table6']}
    assert got == printed
    for c_n, c_hat, err in got.values():      # rel. error to 0.1 (Mat 2: 1.29 % printed 1.2)
        assert 100 * abs(c_hat - c_n) / c_n == pytest.approx(err, abs=0.1)
    text = EXCERPT.read_text()
    q = paper['table6_quality']
    assert f'CV(g_\\theta) = {q["cv_c_n_hat"]:g}' in text and f'= {q["corr_g"]:g}' in text
    # CV(g) = 0.49 is the coefficient of variation of the learned c_n over materials 1-5
    hats = [got[m][1] for m in q['materials']]
    mean = sum(hats) / len(hats)
    std = math.sqrt(sum((h - mean) ** 2 for h in hats) / (len(hats) - 1))
    assert round(std / mean, 2) == q['cv_c_n_hat']


def test_numbers_of_the_text_are_the_papers(paper):
    text = EXCERPT.read_text()
    a, t = paper['abstract'], paper['text']
    for phrase in (f'force errors reduce by up to {a["force_error_reduction_max_pct"]}%',
                   f'violations drop by up to {a["violation_reduction_max_pct"]}%',
                   'improves by {}–{}%'.format(*a['zero_shot_improvement_pct']),
                   f'performance within {a["supervised_match_within_pct"]}%',
                   'reduce error by {}–{}%'.format(*t['physics_delta_gain_pct']),
                   'violations by {}–{}% in sparse regimes'.format(*t['penalty_violation_reduction_pct']),
                   'a modest {}–{}% accuracy cost'.format(*t['penalty_accuracy_cost_pct']),
                   'degrades by ≈ {} –{}%'.format(*t['extrap_degradation_pct']),
                   f'$N={t["n_train"]["dense"]}$', f'$N \\approx {t["n_train"]["sparse"]}$',
                   f'after ${t["sparse_factor"]}\\times$ subsampling'):
        assert phrase in text, phrase
    w = t['residual_weights']
    for i in (1, 2, 3):
        assert f'\\lambda_{{R_{i}}} \\approx {w[f"r{i}"]}' in text


def test_the_headline_percentages_follow_from_the_tables(paper):
    """The abstract's 53 % and 68 % are the largest F_n-MAE reduction against data-only and the
    largest violation reduction PINN -> PINN + penalty of Table 7; §3.1's 58-68 % the sparse ones."""
    p = Paper({'paper': paper})
    force, cond, method = p.max_force_reduction()
    assert round(force) == paper['abstract']['force_error_reduction_max_pct']
    assert cond == ('dense', 0.01, 'interp') and method == 'pinn'   # a dense cell, not a sparse one
    assert round(p.max_force_reduction(('sparse',))[0]) == 43
    viol, cond = p.max_penalty_reduction()
    assert round(viol) == paper['abstract']['violation_reduction_max_pct'] and cond[0] == 'sparse'
    sparse = sorted(round(p.penalty_reduction_pct(c)) for c in p.interp_conditions()
                    if c[0] == 'sparse')
    assert sparse == paper['text']['penalty_violation_reduction_pct']
    # the 8-9 % accuracy cost: δ- and F_n-MAE of the sparse low-noise pair
    cond = ('sparse', 0.01, 'interp')
    assert [round(p.penalty_cost_pct(cond, m)) for m in ('mae_delta', 'mae_f_n')] == [8, 9]
    # an absent cell is None: dense high-noise PINN + penalty (omitted), any extrapolation F_n
    assert p.ablation(('dense', 0.02, 'interp'), 'pinn_penalty', 'paper', 'mae_delta') is None
    assert p.ablation(('dense', 0.01, 'extrap'), 'data', 'none', 'mae_f_n') is None
    assert p.ablation(('dense', 0.01, 'extrap'), 'data', 'none', 'mae_delta') == 0.0785
    assert p.ablation(('dense', 0.01, 'interp'), 'pinn', 'dense', 'mae_delta') is None
