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
    assert '## Verdict' in report
    for claim in ('sparse', 'penalty', 'zero_shot', 'extrap', 'ude'):
        assert load_yaml('study')['paper']['claims'][claim] in report
    assert report.count('Measured:') == 5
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


@pytest.mark.parametrize('folder', ['docs/results', 'docs/results/physics_weight10'])
def test_committed_report_renders_byte_identically_from_its_results(folder):
    """The committed report (its figure links: the PNGs committed next to it) is exactly what
    build_report makes of the committed results.json."""
    d = REPO / folder
    figures = sorted(d.glob('fig*.png'), key=lambda p: int(p.name[3:p.name.index('_')]))
    assert figures
    results = json.loads((d / 'results.json').read_text())
    assert build_report(results, figures) == (d / 'report.md').read_text()
