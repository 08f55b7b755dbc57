"""report.md: every table, verdict and figure of the quick study; the committed reports under
docs/results re-render byte for byte from their results.json."""
import json
import shutil
from pathlib import Path

import pytest

from contact_estimator import study
from contact_estimator.config import load_yaml
from contact_estimator.study.report import TABLE_TITLES, build_report

REPO = Path(__file__).resolve().parent.parent


def test_report_has_every_table_verdict_and_figures(quick_study):
    report = (quick_study / 'report.md').read_text()
    for title in TABLE_TITLES.values():
        assert f'## {title}' in report
    for section in ('## Summary', '### Verdicts', '## Method', '## Verdicts in detail',
                    '### Fit diagnostics', '### Every seed in the sparse conditions', '## Run'):
        assert f'\n{section}\n' in report, section
    # the one-page summary comes first: Fig. 1 and the verdicts before the method and the tables
    assert report.index('(fig1_ablation.png)') < report.index('### Verdicts') < \
        report.index('## Method') < report.index('## Table 1 ')
    for claim in ('sparse', 'force', 'penalty', 'zero_shot_gain', 'zero_shot', 'extrap', 'ude'):
        assert load_yaml('study')['paper']['claims'][claim] in report
    assert report.count('Measured:') == 8
    assert 'n/a' not in report
    # the table cells hold measured numbers: Table 1's first data row has a finite MAE
    rows = [ln for ln in report.splitlines() if ln.startswith('| sparse, σ=0.01, interp | data-only')]
    assert rows and float(rows[0].split('|')[3].split()[0]) > 0
    for name in ('fig1_ablation.png', 'fig2_zero_shot_material_3.png', 'fig3_ude_g.png',
                 'fig4_zero_shot_material_6.png', 'fig5_zero_shot_material_9.png'):
        path = quick_study / name
        assert path.read_bytes()[:8] == b'\x89PNG\r\n\x1a\n', name
        assert f'({name})' in report


def test_report_only_rewrites_the_same_report(quick_study, tmp_path):
    out = tmp_path / 'copy'
    shutil.copytree(quick_study, out)
    (out / 'report.md').unlink()
    assert study.main(['--report-only', '--out', str(out)]) == 0
    assert (out / 'report.md').read_text() == (quick_study / 'report.md').read_text()


@pytest.mark.parametrize('folder', ['docs/results', 'docs/results/physics_weight10', 'docs/results/rerun',
                                    'docs/results/converged'])
def test_committed_report_renders_byte_identically_from_its_results(folder):
    """The committed report (its figure links: the PNGs committed next to it) is exactly what
    build_report makes of the committed results.json."""
    d = REPO / folder
    figures = sorted(d.glob('fig*.png'), key=lambda p: int(p.name[3:p.name.index('_')]))
    assert figures
    results = json.loads((d / 'results.json').read_text())
    assert build_report(results, figures) == (d / 'report.md').read_text()


def _row(report: str, *lead):
    """The cells of the first table row of `report` that starts with the cells `lead`."""
    start = '| ' + ' | '.join(lead) + ' |'
    line = next(ln for ln in report.splitlines() if ln.startswith(start))
    return [c.strip() for c in line.strip('|').split('|')]


def _section(report: str, title_start: str) -> str:
    i = report.index(f'\n## {title_start}')
    j = report.find('\n## ', i + 1)
    return report[i:j if j > 0 else None]


@pytest.mark.parametrize('folder', ['docs/results', 'docs/results/converged'])
def test_the_paper_value_stands_beside_every_cell_the_paper_reports(folder):
    """Every transcribed number of the paper's Tables 1/7, 2, 3 and 6 is in the paper column of
    the matching row of the committed report (the first round's and the default run's); models
    and cells the paper lacks read '—'."""
    report = (REPO / folder / 'report.md').read_text()
    paper = load_yaml('study')['paper']
    names = {'data': 'data-only', 'pinn': 'PINN [paper]', 'pinn_penalty': 'PINN+penalty [paper]'}
    t1 = _section(report, 'Table 1 ')
    for r in paper['table7']:
        cells = _row(t1, f'{r["density"]}, σ={r["noise"]:g}, interp', names[r['method']])
        assert cells[3::2][:5] == [f'{r[m]:g}' for m in ('mae_delta', 'mae_v', 'mae_f_n',
                                                          'mae_f_t', 'rms_residual')]
        assert cells[13] == f'{r["violation_pct"]:g} %'
    dense_coll = _row(t1, 'sparse, σ=0.01, interp', 'PINN [dense]')
    assert dense_coll[3::2] == ['—'] * 6
    omitted = _row(t1, 'dense, σ=0.02, interp', 'PINN+penalty [paper]')   # omitted in the paper
    assert omitted[3::2] == ['—'] * 6
    t2 = _section(report, 'Table 2 ')
    for r in paper['table2']:
        label = r['material'] if r['material'].startswith('material') else \
            r['material'].replace('_avg', ' avg.').replace('_', '-')
        cells = _row(t2, label, 'PINN [paper]')
        assert cells[3::2] == [f'{r[m]:g}' for m in ('mae_delta', 'mae_v', 'mae_f_n')], label
    t3 = _section(report, 'Table 3 ')
    for r in paper['table3']:
        lead = ('extrap. avg. (all extrap conditions)' if r['regime'] == 'extrap_avg' else
                '{}, σ={}'.format(*r['regime'].split('_')))
        cells = _row(t3, lead, names[r['method']])
        assert (cells[3], cells[8]) == (f'{r["zs_mae_delta"]:g}', f'{r["extrap_mae_delta"]:g}')
        if 'zs_change_pct' in r:
            assert (cells[5], cells[10]) == (f'{r["zs_change_pct"]:g} %',
                                             f'{r["extrap_change_pct"]:g} %')
    t6 = _section(report, 'Table 6 ')
    for r in paper['table6']:
        cells = _row(t6, r['material'])
        assert (cells[4], cells[6]) == (f'{r["c_n_hat"]:g}', f'{r["rel_err_pct"]:g} %')
    assert _row(t6, 'material_6')[4] == '—'
    assert 'n/a' not in report
