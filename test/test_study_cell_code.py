"""The code of a cell (study.cells.CELL_CODE of its kind): recorded per finished cell, what a
trained cell really runs, and a resume that runs again the cells whose code changed."""
import json
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from contact_estimator import study
from contact_estimator.study import cells as sc
from contact_estimator.study.runner import plan_study


def _silent(*a):
    pass


def test_every_finished_cell_records_the_code_of_its_kind(quick_study):
    results = json.loads((quick_study / 'results.json').read_text())
    kinds = set()
    for info in results['cells'].values():
        assert info['cell_code_hash'] == sc.cell_code_hash(info['cell'])
        kinds.add(sc.cell_code_kind(info['cell']))
    assert kinds == {'trained', 'classical'}
    trained = sc.cell_code_hash({'method': 'pinn'})
    assert trained != sc.cell_code_hash({'kind': 'classical', 'method': 'raw'})
    assert sc.cell_code_hash({'kind': 'classical'}) == sc.code_hash()   # classical: all of it


def test_a_resume_runs_again_the_cells_whose_code_changed(quick_study, tmp_path):
    """One trained and one classical cell recorded with other code: a resume plans exactly those
    two (and says so); --keep-stale keeps them."""
    out = tmp_path / 'stale'
    shutil.copytree(quick_study, out)
    path = out / 'results.json'
    results = json.loads(path.read_text())
    trained = next(c for c, i in results['cells'].items() if i['cell']['method'] == 'pinn')
    classical = next(c for c, i in results['cells'].items() if i['cell'].get('kind') == 'classical')
    for cid in (trained, classical):
        results['cells'][cid]['cell_code_hash'] = '000000000000'
    path.write_text(json.dumps(results))
    cfg = study.load_study_config(quick=True)
    lines = []
    plan = plan_study(cfg, out, lines.append)
    assert sorted(c['id'] for c in plan.todo) == sorted([trained, classical])
    assert any('2 finished cells were computed with other code (1 classical, 1 trained' in x
               for x in lines)
    assert plan_study(cfg, out, _silent, keep_stale=True).todo == []
    assert plan_study(study.load_study_config(quick=True), quick_study, _silent).todo == []


def _head_is_the_tree():
    if sc.code_hash_at('HEAD') is None:
        pytest.skip('not a git checkout')
    if sc.code_hash_at('HEAD') != sc.code_hash():
        pytest.skip('the numeric code differs from HEAD (uncommitted changes)')
    return subprocess.run(['git', 'rev-parse', '--short', 'HEAD'], capture_output=True, text=True,
                          cwd=sc._package_root(), check=True).stdout.strip()


def test_a_cell_recorded_before_the_per_kind_hash_takes_it_from_its_commit():
    """Older results.json entries have the commit and the code hash of all numeric code only:
    the per-kind hash is read from the commit's files, if the commit's code is what ran."""
    commit = _head_is_the_tree()
    info = {'status': 'ok', 'git_commit': commit, 'code_hash': sc.code_hash(),
            'cell': {'method': 'pinn'}}
    assert sc.code_hash_at(commit) == sc.code_hash()
    assert sc.recorded_cell_code_hash(info) == sc.cell_code_hash(info['cell'])
    # a tree changed since the commit (its code hash is not the commit's): not known, so stale
    assert sc.recorded_cell_code_hash(dict(info, code_hash='0' * 12)) is None
    assert sc.recorded_cell_code_hash(dict(info, git_commit='0' * 40)) is None
    from contact_estimator.study.runner import stale_cells
    stale = stale_cells({'cells': {'a': info, 'b': dict(info, code_hash='0' * 12)}})
    assert list(stale) == ['b'] and 'not known' in stale['b']


def test_a_trained_cell_runs_no_code_outside_its_kind(tmp_path):
    """A data-only and a PINN cell of the quick study, trained in a fresh process under a profile
    hook: no function of the numeric code outside CELL_CODE['trained'] (the observer, the
    classical estimators) runs, so changing those cannot change a trained cell's numbers."""
    script = textwrap.dedent(f'''
        import sys
        from contact_estimator import study
        from contact_estimator.study.cell_task import run_cell
        from contact_estimator.study.runner import make_payload, plan_study
        cfg = study.load_study_config(quick=True)
        plan = plan_study(cfg, {str(tmp_path)!r}, lambda *a: None)
        payload = make_payload(plan, 'cpu')
        ran = set()

        def hook(frame, event, arg):
            if event == 'call':
                ran.add(frame.f_code.co_filename)
        for method in ('data', 'pinn'):
            cell = next(c for c in plan.cells if c['method'] == method)
            sys.setprofile(hook)
            out = run_cell(cell, payload)
            sys.setprofile(None)
            assert out.ok, out.error
        print('\\n'.join(sorted(ran)))
    ''')
    run = subprocess.run([sys.executable, '-c', script], capture_output=True, text=True,
                         timeout=600)
    assert run.returncode == 0, run.stderr[-2000:]
    ran = [Path(f).resolve() for f in run.stdout.split()]
    files = lambda modules: {p.resolve() for p in sc.numeric_sources(modules)}   # noqa: E731
    outside = files(sc.NUMERIC_CODE) - files(sc.CELL_CODE['trained'])
    assert outside and any(p.name == 'trainer.py' for p in ran)
    assert [p for p in ran if p in outside] == []
