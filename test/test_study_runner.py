"""run_study: resume by config hash (a rerun trains the missing cells to the same numbers), and a
clean stop on SIGTERM / SIGINT that keeps every finished cell."""
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile

import pytest
import yaml
from study_support import alive, comparable, descendants, records, state_dicts_equal, wait_for

from contact_estimator import study
from contact_estimator.study.runner import open_results


def _silent(*a):
    pass


def test_resume_skips_done_cells_without_starting_ray(quick_study, tmp_path):
    out = tmp_path / 'resume'
    shutil.copytree(quick_study, out)
    before = json.loads((out / 'results.json').read_text())
    cfg = study.load_study_config(quick=True)
    summary = study.run_study(cfg, out, workers=2, progress=False, make_report=False, log=_silent)
    assert summary.ran == 0 and summary.skipped == summary.cells == 19   # 9 trained, 10 classical
    after = json.loads((out / 'results.json').read_text())
    assert after['records'] == before['records'] and after['runs'] == before['runs']


def test_resume_reruns_only_missing_cells_with_the_same_numbers(quick_study, tmp_path):
    """Two finished cells dropped: the rerun trains exactly those two, bit for bit as the first
    run did (records and model weights), and leaves the others untouched."""
    out = tmp_path / 'rerun'
    shutil.copytree(quick_study, out)
    path = out / 'results.json'
    before = json.loads(path.read_text())
    cfg = study.load_study_config(quick=True)
    victims = [c['id'] for c in study.expand_cells(cfg)
               if c['method'] in ('data', 'pinn') and c['scope'] == 'extrap']
    trimmed = dict(before, cells={k: v for k, v in before['cells'].items() if k not in victims},
                   records=[r for r in before['records'] if r['cell'] not in victims])
    path.write_text(json.dumps(trimmed))
    for v in victims:
        (out / 'cells' / f'{v}.pt').unlink()
    summary = study.run_study(cfg, out, workers=2, progress=False, make_report=False, log=_silent)
    assert (summary.ran, summary.ok, summary.skipped, summary.executor) == (2, 2, 17, 'ray')
    after = json.loads(path.read_text())
    assert comparable(after) == comparable(before)
    others = [r for r in after['records'] if r['cell'] not in victims]
    assert others == [r for r in before['records'] if r['cell'] not in victims]
    for v in victims:
        assert after['cells'][v]['status'] == 'ok' and after['cells'][v]['worker']['node_id']
        assert len(records(after, v)) == len(records(before, v))
        assert state_dicts_equal(out / 'cells' / f'{v}.pt', quick_study / 'cells' / f'{v}.pt')
    assert [r['ok'] for r in after['runs']] == [19, 2]     # the resumed run is logged too


def test_results_of_another_config_hash_are_moved_aside(tmp_path):
    path = tmp_path / 'results.json'
    path.write_text(json.dumps({'config_hash': 'old', 'cells': {'x': {}}, 'records': []}))
    fresh = open_results(path, 'new', _silent)
    assert fresh['config_hash'] == 'new' and fresh['cells'] == {} and not path.exists()
    assert json.loads((tmp_path / 'results.old.json').read_text())['cells'] == {'x': {}}


def test_bad_executor_options_are_refused(tmp_path, capsys):
    base = ['--quick', '--out', str(tmp_path)]
    assert study.main(base + ['--workers', '0']) == 2
    assert '--workers must be >= 1' in capsys.readouterr().err
    assert study.main(base + ['--address', 'nowhere']) == 2
    assert 'auto or HOST:PORT' in capsys.readouterr().err
    import torch
    if not torch.cuda.is_available():                       # here: refused before Ray starts
        assert study.main(base + ['--device', 'cuda']) == 2
        assert 'finds no CUDA device on this machine' in capsys.readouterr().err


# Eight cheap cells (data-only, eight seeds), two at a time: one finishes, the others are running
# or queued when the signal comes (with four, a loaded machine (load 10) once finished them all
# before the signal arrived).
SMALL = {'extends': 'study.quick', 'grid': {'methods': ['data'], 'scopes': ['interp'],
                                            'seeds': list(range(8))}, 'ude': {'conditions': []},
         'classical': {'methods': []}}


@pytest.mark.parametrize('sig', [signal.SIGTERM, signal.SIGINT], ids=['SIGTERM', 'SIGINT'])
def test_a_signal_cancels_the_outstanding_cells_and_keeps_the_finished_ones(tmp_path, sig,
                                                                            ros_env):
    cfg_path = tmp_path / 'small.yaml'
    cfg_path.write_text(yaml.safe_dump(SMALL))
    out = tmp_path / 'out'
    tmp = tempfile.mkdtemp(prefix='cesig-', dir='/tmp')      # the run's TMPDIR: Ray's temp in it
    try:
        env = dict(os.environ, TMPDIR=tmp, PYTHONUNBUFFERED='1')
        # SIGINT at its default in the child, as in a terminal: a suite started in the background
        # (`make test &`) inherits SIGINT ignored, and Python then leaves it ignored
        proc = subprocess.Popen([sys.executable, '-m', 'contact_estimator.cli', 'study', '--config',
                                 str(cfg_path), '--workers', '2', '--no-progress', '--out', str(out)],
                                env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
        try:
            def one_done():
                try:
                    res = json.loads((out / 'results.json').read_text())
                except (OSError, ValueError):
                    return None
                return [k for k, v in res['cells'].items() if v['status'] == 'ok']
            done = wait_for(one_done, timeout=240, poll=0.2, what='a finished cell')
            children = descendants(proc.pid)          # Ray's processes of this run
            assert children and [n for n in os.listdir(tmp) if n.startswith('ce-ray-')]
            proc.send_signal(sig)
            output, _ = proc.communicate(timeout=60)
        finally:
            if proc.poll() is None:               # a failure above: stop the run and its Ray
                stray = descendants(proc.pid)
                proc.kill()
                proc.communicate()
                for pid in alive(stray):
                    os.kill(pid, signal.SIGKILL)
        assert proc.returncode == 130, output
        assert 'interrupted; finished cells are in results.json' in output
        res = json.loads((out / 'results.json').read_text())
        ok = [k for k, v in res['cells'].items() if v['status'] == 'ok']
        assert set(done) <= set(ok) and len(ok) < 8 and res['failures'] == {}
        assert all(records(res, k) for k in ok)
        wait_for(lambda: not alive(children), timeout=30, what='every Ray process of the run gone')
        assert [n for n in os.listdir(tmp) if n.startswith('ce-ray-')] == []   # Ray's temp dir removed
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
