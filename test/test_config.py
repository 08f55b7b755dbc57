"""contact_estimator.config: the one loader — variants (`extends:`), strict keys, digests."""
import hashlib

import pytest
import yaml

from contact_estimator.config import (
    ConfigKeyError,
    file_sha256,
    files_sha256,
    load_config,
    load_yaml,
    merge_strict,
)
from contact_estimator.study.cells import load_study_config
from contact_estimator.training.cli import main as trainer_main
from contact_estimator.training.config import training_config


def test_variant_files_extend_the_default():
    base = load_config('training')
    quick = load_config('training', 'training.quick')
    assert base['preset'] == 'paper' and quick['preset'] == 'quick'
    assert quick['architecture']['state']['hidden'] == [64, 64, 32]
    assert quick['schedule']['stage1']['batch_size'] is None         # null overrides a number
    assert quick['schedule']['stage2']['weight_decay'] == base['schedule']['stage2']['weight_decay']
    assert training_config('quick') == quick and training_config('paper') == base
    assert load_study_config(quick=True)['grid']['seeds'] == [0]
    assert load_study_config()['grid']['seeds'] == [0, 1, 2]


def test_every_shipped_variant_resolves_and_every_training_variant_is_a_preset():
    """Each config/training.<name>.yaml is the preset <name> (listed in PRESETS, `preset: <name>`),
    and each study variant resolves with a training preset that exists."""
    from contact_estimator.config import config_path
    from contact_estimator.training.config import PRESETS
    folder = config_path('training').parent
    names = sorted(p.name.split('.')[1] for p in folder.glob('training.*.yaml'))
    assert names and set(names) == set(PRESETS) - {'paper'}
    for name in names:
        assert training_config(name)['preset'] == name
    converged = training_config('converged')['schedule']['stage3']
    assert converged['restarts'] > 0 and training_config()['schedule']['stage3']['restarts'] == 0
    studies = sorted(folder.glob('study.*.yaml'))
    assert studies
    for path in studies:
        cfg = load_study_config(path)
        training_config(cfg['training']['preset'], overrides=cfg['training']['overrides'])


def test_unknown_keys_are_refused_with_their_name_and_origin(tmp_path):
    with pytest.raises(ConfigKeyError, match=r"'schedule\.stage1\.epochz'"):
        training_config('quick', overrides={'schedule': {'stage1': {'epochz': 3}}})
    user = tmp_path / 'mine.yaml'
    user.write_text(yaml.safe_dump({'extends': 'training.quick', 'loss': {'physic': {'weight': 1}}}))
    with pytest.raises(ConfigKeyError, match=r"mine\.yaml: unknown config key 'loss\.physic'"):
        load_config('training', str(user))
    bad_study = tmp_path / 'study_bad.yaml'
    bad_study.write_text(yaml.safe_dump({'grid': {'seedz': [0]}}))
    with pytest.raises(ConfigKeyError, match='grid.seedz'):
        load_study_config(str(bad_study))
    # the study's training overrides are an open subtree (training keys, checked by the trainer)
    ok = tmp_path / 'study_ok.yaml'
    ok.write_text(yaml.safe_dump({'training': {'overrides': {'loss': {'physics': {'weight': 10.0}}}}}))
    assert load_study_config(str(ok))['training']['overrides']['loss']['physics']['weight'] == 10.0


def test_a_user_file_without_extends_holds_overrides_of_the_default(tmp_path):
    user = tmp_path / 'fewer_epochs.yaml'
    user.write_text('schedule:\n  stage2:\n    epochs: 7\n')
    cfg = load_config('training', str(user))
    assert cfg['schedule']['stage2']['epochs'] == 7
    assert cfg['schedule']['stage1'] == load_yaml('training')['schedule']['stage1']
    # the chain is applied after the preset: preset quick, then the user's file
    both = training_config('quick', path=str(user))
    assert both['schedule']['stage2']['epochs'] == 7 and both['preset'] == 'quick'


def test_extends_loops_and_wrong_merges_are_errors(tmp_path):
    a, b = tmp_path / 'a.yaml', tmp_path / 'b.yaml'
    a.write_text(f'extends: {b}\n')
    b.write_text(f'extends: {a}\n')
    with pytest.raises(ValueError, match='loop'):
        load_config('training', str(a))
    assert merge_strict({'x': None}, {'x': {'free': 1}}) == {'x': {'free': 1}}
    with pytest.raises(ConfigKeyError, match="'y'"):
        merge_strict({'x': 1}, {'y': 2}, origin='test')


def test_trainer_set_with_a_misspelt_key_fails_before_training(tmp_path, capsys):
    out = tmp_path / 'm.pt'
    rc = trainer_main(['--synthetic', '--method', 'data', '--preset', 'quick', '--out', str(out),
                       '--no-progress', '--set', 'schedule.stage1.epochz=5'])
    assert rc == 2 and not out.exists()
    assert "unknown config key 'schedule.stage1.epochz'" in capsys.readouterr().err


def test_file_digests_match_hashlib(tmp_path):
    a, b = tmp_path / 'x_0.mcap', tmp_path / 'x_1.mcap'
    a.write_bytes(b'abc' * 1000)
    b.write_bytes(b'defg')
    total, files = files_sha256([a, b])
    assert total == hashlib.sha256(a.read_bytes() + b.read_bytes()).hexdigest()
    assert files[1] == {'name': 'x_1.mcap', 'sha256': hashlib.sha256(b'defg').hexdigest(), 'size': 4}
    assert file_sha256(a) == hashlib.sha256(a.read_bytes()).hexdigest()


def test_parse_overrides_nests_keys_and_reads_values():
    """KEY=VALUE strings (train --set, bench single_material --override) as one nested overrides
    dict."""
    from contact_estimator.config import parse_overrides
    assert parse_overrides(['schedule.stage2.lr=5e-4', 'schedule.stage2.collocation=paper',
                            'schedule.stage2.epochs=400', 'schedule.stage3.restarts=null',
                            'loss.physics.adaptive.bounds.r2=[0.1, 0.5]']) == {
        'schedule': {'stage2': {'lr': 5e-4, 'collocation': 'paper', 'epochs': 400},
                     'stage3': {'restarts': None}},
        'loss': {'physics': {'adaptive': {'bounds': {'r2': [0.1, 0.5]}}}}}
    assert parse_overrides([]) == {}
    for bad in ('schedule.stage2.lr', '=3', '.=1'):
        with pytest.raises(ValueError, match='expected KEY=VALUE'):
            parse_overrides([bad])
    with pytest.raises(ValueError, match='is set to a value above'):
        parse_overrides(['schedule.stage2=1', 'schedule.stage2.lr=2'])
