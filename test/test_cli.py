"""contact_estimator.cli: dispatch to a module's main(argv), and clear errors (no tracebacks)."""
import sys
import textwrap

import pytest

from contact_estimator import cli

CONTRACT = {
    'generate': 'contact_estimator.data.generate',
    'train': 'contact_estimator.training.cli',
    'study': 'contact_estimator.study.cli',
    'replay': 'contact_estimator.ros.replay_node',
    'estimator': 'contact_estimator.ros.estimator_node',
    'record': 'contact_estimator.ros.recorder_node',
    'demo': 'contact_estimator.demo',
    'bench': 'contact_estimator.bench.runner',
}


def test_subcommands_follow_the_contract():
    assert {name: spec[0] for name, spec in cli.SUBCOMMANDS.items()} == CONTRACT


def test_top_level_help_lists_every_subcommand(capsys):
    assert cli.main(['--help']) == 0
    out = capsys.readouterr().out
    for name in CONTRACT:
        assert any(line.split()[:1] == [name] and len(line.split()) > 3 for line in out.splitlines()), name
    assert cli.main([]) == 2  # no subcommand: usage on stderr, usage error
    assert 'usage:' in capsys.readouterr().err


def test_unknown_subcommand_suggests_the_close_one(capsys):
    assert cli.main(['trian', '--x']) == 2
    err = capsys.readouterr().err
    assert "unknown subcommand 'trian'" in err and "did you mean 'train'" in err


@pytest.fixture
def scratch_modules(tmp_path, monkeypatch):
    """Real modules on disk, registered as extra subcommands for the duration of a test."""
    (tmp_path / 'ce_probe_ok.py').write_text(textwrap.dedent('''
        import sys
        CALLS = []
        def main(argv=None):
            CALLS.append((list(argv), sys.argv[0]))
            return 3 if argv == ['--fail'] else 0
    '''))
    (tmp_path / 'ce_probe_needs_dep.py').write_text('import ce_no_such_dependency_xyz\n'
                                                    'def main(argv=None):\n    return 0\n')
    (tmp_path / 'ce_probe_no_main.py').write_text('VALUE = 1\n')
    monkeypatch.syspath_prepend(str(tmp_path))
    table = dict(cli.SUBCOMMANDS)
    table['probe'] = ('ce_probe_ok', 'probe', False)
    table['needsdep'] = ('ce_probe_needs_dep', 'probe', False)
    table['nomain'] = ('ce_probe_no_main', 'probe', False)
    table['missing'] = ('contact_estimator.ce_no_such_module', 'probe', False)
    monkeypatch.setattr(cli, 'SUBCOMMANDS', table)
    yield
    for name in ('ce_probe_ok', 'ce_probe_needs_dep', 'ce_probe_no_main'):
        sys.modules.pop(name, None)


def test_dispatch_passes_remaining_argv_and_returns_rc(scratch_modules):
    import ce_probe_ok
    argv0 = sys.argv[0]
    assert cli.main(['probe', 'a', '--b', '--ros-args', '-p', 'x:=1']) == 0
    assert cli.main(['probe', '--fail']) == 3
    assert ce_probe_ok.CALLS == [(['a', '--b', '--ros-args', '-p', 'x:=1'], 'contact-estimator probe'),
                                 (['--fail'], 'contact-estimator probe')]
    assert sys.argv[0] == argv0  # restored


def test_missing_module_and_missing_dependency_are_named(scratch_modules, capsys):
    assert cli.main(['missing', '--help']) == 1
    err = capsys.readouterr().err
    assert 'contact_estimator.ce_no_such_module' in err and 'Traceback' not in err
    assert cli.main(['needsdep']) == 1
    err = capsys.readouterr().err
    assert "'ce_no_such_dependency_xyz'" in err and 'ce_probe_needs_dep' in err
    assert cli.main(['nomain']) == 1
    assert 'has no main(argv)' in capsys.readouterr().err
