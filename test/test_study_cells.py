"""The study grid: its config, config hash, cells and the code hash the workers must share."""
import pytest
import yaml

from contact_estimator import study
from contact_estimator.config import config_hash, load_config, load_yaml
from contact_estimator.physics.materials import load_materials
from contact_estimator.study.cells import HASH_NEUTRAL_TRAINING, code_hash, numeric_sources


def test_config_hash_ignores_the_grid_but_not_training():
    cfg = study.load_study_config(quick=True)
    mats = load_materials()
    dcfg = load_config('dataset')
    tcfg = study.resolve_training_config(cfg['training'])
    h0 = config_hash(study.hash_basis(cfg, tcfg, dcfg, mats))
    bigger = dict(cfg, grid=dict(cfg['grid'], seeds=[0, 1, 2]))
    assert config_hash(study.hash_basis(bigger, tcfg, dcfg, mats)) == h0
    assert len(study.expand_cells(bigger)) == 3 * len(study.expand_cells(cfg))
    tcfg2 = study.resolve_training_config({'preset': 'quick',
                                           'overrides': {'runtime': {'threads': 2}}})
    assert config_hash(study.hash_basis(cfg, tcfg2, dcfg, mats)) != h0


@pytest.mark.parametrize('path,other', [(('loss', 'physics', 'collocation_materials'), 'training'),
                                        (('schedule', 'stage3', 'direction'), 'compact')])
def test_a_key_added_at_its_neutral_value_leaves_the_hash_as_it_was(path, other):
    """Keys that came after the committed runs (loss.physics.collocation_materials,
    schedule.stage3.direction): at the value those runs had (`all`, `two_loop`) the hash is the
    one without the key; at another value it is another; the config passed in is not
    modified."""
    import copy
    cfg = study.load_study_config()
    mats, dcfg = load_materials(), load_config('dataset')
    tcfg = study.resolve_training_config(cfg['training'])

    def at(c):
        for key in path[:-1]:
            c = c[key]
        return c
    neutral = HASH_NEUTRAL_TRAINING[path]
    assert at(tcfg)[path[-1]] == neutral
    without = copy.deepcopy(tcfg)
    del at(without)[path[-1]]
    h = config_hash(study.hash_basis(cfg, tcfg, dcfg, mats))
    assert h == config_hash(study.hash_basis(cfg, without, dcfg, mats))
    assert at(tcfg)[path[-1]] == neutral
    changed = copy.deepcopy(tcfg)
    at(changed)[path[-1]] = other
    assert config_hash(study.hash_basis(cfg, changed, dcfg, mats)) != h
    # the committed default run's hash (docs/results/converged) is the default config's
    import json
    from pathlib import Path
    committed = json.loads((Path(__file__).resolve().parents[1] / 'docs' / 'results' /
                            'converged' / 'results.json').read_text())
    assert committed['config_hash'] == study.study_hash(cfg)[0]


def test_cells_run_seed_by_seed_with_the_ude_first_and_unique_ids():
    cfg = study.load_study_config()
    cells = study.expand_cells(cfg)
    ids = [c['id'] for c in cells]
    # 8 conditions x (7 learned variants + 5 classical estimators) x 3 seeds + 6 UDE
    assert len(ids) == len(set(ids)) == 8 * (7 + 5) * 3 + 6
    seeds = [c['seed'] for c in cells]
    assert seeds == sorted(seeds)                      # an interrupted run holds whole seeds
    first = [c for c in cells if c['seed'] == 0]
    assert [c['method'] for c in first[:2]] == ['ude', 'ude']
    assert all(c['collocation'] == 'none' for c in cells if c['method'] == 'data')
    assert study.cell_id(cells[0]) == cells[0]['id'] == 'dense_n0.01_interp_ude_paper_s0'


def test_bad_config_is_refused_with_a_clear_error(tmp_path, capsys):
    cfg = load_yaml('study')
    cfg['grid']['methods'] = ['data', 'transformer']
    path = tmp_path / 'bad.yaml'
    path.write_text(yaml.safe_dump(cfg))
    assert study.main(['--config', str(path), '--out', str(tmp_path / 'o')]) == 2
    assert 'transformer' in capsys.readouterr().err
    assert study.main(['--report-only', '--out', str(tmp_path / 'nothing')]) == 2


def test_list_cells_prints_the_grid(tmp_path, capsys):
    assert study.main(['--quick', '--list-cells', '--out', str(tmp_path)]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[-1] == f'19 cells, 0 done in {tmp_path}'      # 9 trained, 10 classical
    assert out[0] == 'sparse_n0.01_interp_ude_paper_s0'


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


def test_code_hash_covers_the_numeric_code_and_nothing_else():
    names = {p.name for p in numeric_sources()}
    assert {'trainer.py', 'lugre.py', 'protocol.py', 'cell_task.py', 'evaluate.py',
            'metrics.py', 'config.py', 'classical.py'} <= names
    study_files = {p.name for p in numeric_sources() if p.parent.name == 'study'}
    assert not study_files & {'report.py', 'verdicts.py', 'runner.py', 'executor.py'}
    assert code_hash() == code_hash() and len(code_hash()) == 12
