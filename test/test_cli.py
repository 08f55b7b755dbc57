"""contact_estimator.cli: dispatch to a module's main(argv), aliases, one executable per
subcommand, help text for every flag, and clear errors (no tracebacks)."""
import argparse
import ast
import sys
import textwrap
from pathlib import Path

import pytest

from contact_estimator import cli

REPO = Path(__file__).resolve().parent.parent
CONTRACT = {
    'generate': 'contact_estimator.data.generate',
    'trainer': 'contact_estimator.training.cli',
    'study': 'contact_estimator.study.cli',
    'replay': 'contact_estimator.ros.replay_node',
    'estimator': 'contact_estimator.ros.estimator_node',
    'estimator_lifecycle': 'contact_estimator.ros.estimator_lifecycle',
    'recorder': 'contact_estimator.ros.recorder_node',
    'demo': 'contact_estimator.demo',
    'bench': 'contact_estimator.bench.runner',
    'bag': 'contact_estimator.bags.cli',
    'export': 'contact_estimator.models.export',
    'observer': 'contact_estimator.observer.cli',
}


def test_subcommands_follow_the_contract():
    assert {name: spec[0] for name, spec in cli.SUBCOMMANDS.items()} == CONTRACT
    assert cli.ALIASES == {'train': 'trainer', 'record': 'recorder'}


def test_every_subcommand_is_an_executable_of_the_same_name():
    """setup.py installs one console script per subcommand, named like it, on cli.<sub>_main."""
    tree = ast.parse((REPO / 'setup.py').read_text())
    listed = next(ast.literal_eval(node.value) for node in ast.walk(tree)
                  if isinstance(node, ast.Assign) and getattr(node.targets[0], 'id', '') == 'SUBCOMMANDS')
    assert tuple(listed) == tuple(cli.SUBCOMMANDS)
    for sub in cli.SUBCOMMANDS:
        assert callable(getattr(cli, f'{sub}_main', None)), f'cli.{sub}_main missing'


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
    assert cli.main(['recorde']) == 2
    assert "did you mean 'recorder'" in capsys.readouterr().err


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
    monkeypatch.setattr(cli, 'ALIASES', dict(cli.ALIASES, prb='probe'))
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


def test_alias_and_executable_dispatch_to_the_same_main(scratch_modules, monkeypatch):
    """An alias runs the subcommand under its real name; an executable names itself in argv[0]
    (the basename, as `ros2 run` calls lib/contact_estimator/SUB by its full path)."""
    import ce_probe_ok
    assert cli.main(['prb', 'x']) == 0
    monkeypatch.setattr(sys, 'argv', ['/ws/install/contact_estimator/lib/contact_estimator/probe'])
    assert cli.run_executable('probe', ['y', '--ros-args', '-p', 'a:=1']) == 0
    assert cli.run_executable('probe', ['--fail']) == 3
    assert ce_probe_ok.CALLS == [(['x'], 'contact-estimator probe'),
                                 (['y', '--ros-args', '-p', 'a:=1'], 'probe'), (['--fail'], 'probe')]


def _main_rc(argv):
    try:
        return cli.main(argv)
    except SystemExit as exc:  # argparse's --help exits from inside main
        return exc.code


def test_real_aliases_print_the_subcommands_help(capsys):
    for alias, sub in cli.ALIASES.items():
        assert _main_rc([sub, '--help']) == 0
        real = capsys.readouterr().out
        assert _main_rc([alias, '--help']) == 0
        assert capsys.readouterr().out == real and 'usage:' in real, alias


class _Captured(BaseException):
    """Raised by the patched parse_known_args: stops a main() right after it built its parser."""


def _parsers_of(sub, monkeypatch, capsys):
    """The argparse parsers a subcommand's main builds when asked for --help, and its output."""
    captured = []

    def capture(self, args=None, namespace=None):
        captured.append(self)
        raise _Captured

    main, problem = cli._load_main(sub)
    assert main is not None, problem
    with monkeypatch.context() as m:
        m.setattr(argparse.ArgumentParser, 'parse_known_args', capture)
        try:
            rc = cli._run(f'contact-estimator {sub}', main, ['--help'])
        except _Captured:
            rc = None
        except SystemExit as exc:
            rc = exc.code
    return captured, rc, capsys.readouterr().out


def _walk(parser):
    yield parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                yield from _walk(sub)


# Known gaps in modules this branch does not own (reported); strict: the mark fails once fixed.
HELP_GAPS = {}


@pytest.mark.parametrize('sub', [pytest.param(s, marks=pytest.mark.xfail(
    strict=True, reason=HELP_GAPS[s])) if s in HELP_GAPS else s for s in CONTRACT])
def test_every_flag_has_help_text(sub, monkeypatch, capsys):
    """Every option and positional of every argparse parser a subcommand builds has help=; a ROS
    node (no argparse) prints a parameter table in which every row has a description."""
    parsers, rc, out = _parsers_of(sub, monkeypatch, capsys)
    if not parsers:  # a ROS node: its own help text, the parameter table
        assert rc in (0, None), f'{sub} --help: rc {rc}'
        lines = out.splitlines()
        head = next(i for i, ln in enumerate(lines) if ln.split()[:1] == ['parameter'])
        rows = [ln for ln in lines[head + 1:] if ln.startswith('  ') and ln.strip()]
        assert rows, f'{sub} --help lists no parameters:\n{out}'
        bare = [ln.split()[0] for ln in rows if len(ln.split()) < 4]
        assert not bare, f'{sub}: parameters without a description: {bare}'
        return
    missing = []
    for parser in (p for top in parsers for p in _walk(top)):
        for action in parser._actions:
            if isinstance(action, (argparse._HelpAction, argparse._SubParsersAction)):
                continue
            if action.help is None or not str(action.help).strip():
                missing.append(f'{parser.prog}: {"/".join(action.option_strings) or action.dest}')
    assert not missing, f'argparse arguments without help text: {missing}'
