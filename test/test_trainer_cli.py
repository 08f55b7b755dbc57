"""The trainer CLI (`contact-estimator train`): bag -> train -> save -> load, bad input, NaN samples,
--device."""
import hashlib

import numpy as np
import pytest

from contact_estimator.config import load_config
from contact_estimator.data.contact_bag import read_contact_bag, write_contact_bag
from contact_estimator.data.protocol import build_dataset
from contact_estimator.models.contact_model import ContactModel
from contact_estimator.training.cli import main as trainer_main
from contact_estimator.training.config import training_config
from contact_estimator.training.trainer import train_model

NAMES = ('material_1', 'material_4', 'material_7', 'material_3')


def _sha256(path):
    """The bag digest, independently: sha256 of the bag's MCAP files' bytes in split order."""
    h = hashlib.sha256()
    for f in sorted(path.glob('*.mcap'), key=lambda p: int(p.stem.rpartition('_')[2])):
        h.update(f.read_bytes())
    return h.hexdigest()

def test_bag_train_save_load_identical_and_cli(small, tmp_path):
    data, dcfg = small
    bag = write_contact_bag(tmp_path / 'contact_bag', data)
    read = read_contact_bag(bag)
    assert [m.name for m in read.materials] == [m.name for m in data.materials]
    overrides = {'schedule': {'stage1': {'epochs': 30}, 'stage2': {'epochs': 20},
                              'stage3': {'max_iter': 10}}}
    cfg = training_config('quick', overrides=overrides)
    ds = build_dataset(read, 'sparse', None, 'interp', seed=3, dataset_cfg=dcfg)
    model = train_model(ds, 'pinn_penalty', cfg, seed=3, progress=False)
    assert 'penalty' in model.history['stage2']['components']
    path = model.save(tmp_path / 'model.pt', provenance={'bag': str(bag)})
    loaded = ContactModel.load(path, expected_config=training_config('quick', overrides=overrides))
    assert loaded.extra['scalers']['mass'] == 1.0
    t = np.linspace(0.0, 2.0, 77)
    for mat in read.materials:
        a, b = model.predict(mat, t), loaded.predict(mat, t)
        for field in ('delta', 'v', 'z', 'f_n', 'f_t', 'margin', 'admissible'):
            np.testing.assert_array_equal(getattr(a, field), getattr(b, field))
    with pytest.raises(ValueError, match='schedule.stage1.epochs'):
        ContactModel.load(path, expected_config=training_config('quick'))

    # the CLI on the same bag, condition and seed trains the bit-identical model (deterministic)
    out = tmp_path / 'cli.pt'
    argv = ['--bag', str(bag), '--preset', 'quick', '--method', 'pinn_penalty', '--density', 'sparse',
            '--scope', 'interp', '--seed', '3', '--out', str(out), '--no-progress', '--device', 'cpu',
            '--set', 'schedule.stage1.epochs=30', '--set', 'schedule.stage2.epochs=20',
            '--set', 'schedule.stage3.max_iter=10']
    if dcfg['time']['t_end'] != load_config('dataset')['time']['t_end']:
        cfg_path = tmp_path / 'dataset.yaml'
        import yaml
        cfg_path.write_text(yaml.safe_dump(dcfg))
        argv += ['--dataset-config', str(cfg_path)]
    assert trainer_main(argv) == 0
    cli = ContactModel.load(out)
    assert cli.method == 'pinn_penalty'
    assert cli.config == model.config
    np.testing.assert_array_equal(cli.predict('material_4', t).state(),
                                  model.predict('material_4', t).state())
    prov = cli.provenance
    assert prov['kind'] == 'bag' and prov['path'] == str(bag.resolve())
    assert prov['sha256'] == _sha256(bag)
    assert prov['physics'] == {'mass': 1.0, 'cone_epsilon': 0.01, 'from': 'bag'}
    assert prov['condition']['density'] == 'sparse' and prov['seed'] == 3
    assert {m.name for m in cli.materials} == set(NAMES)
    # a different seed gives a different model
    assert trainer_main(argv[:argv.index('--seed')] + ['--seed', '4'] + argv[argv.index('--seed') + 2:]) == 0
    assert not np.array_equal(ContactModel.load(out).predict('material_4', t).delta,
                              model.predict('material_4', t).delta)

def test_cli_bad_input(tmp_path, real_bags_dir, capsys):
    base = ['--method', 'data', '--preset', 'quick', '--out', str(tmp_path / 'x.pt')]
    assert trainer_main(['--bag', str(tmp_path / 'missing')] + base) == 2
    assert 'bag not found' in capsys.readouterr().err
    # a real rosbag2 bag without contact topics: the reader's error, propagated
    assert trainer_main(['--bag', str(real_bags_dir / 'talker.mcap')] + base) == 2
    err = capsys.readouterr().err
    assert 'error' in err and 'contact' in err
    assert trainer_main(['--synthetic', '--set', 'oops'] + base) == 2
    assert 'KEY=VALUE' in capsys.readouterr().err
    import torch
    if not torch.cuda.is_available():       # --device cuda without a GPU: refused, nothing written
        assert trainer_main(['--synthetic', '--device', 'cuda'] + base) == 2
        assert 'torch.cuda.is_available() is False' in capsys.readouterr().err
    assert trainer_main(['--synthetic', '--device', 'tpu'] + base) == 2
    assert "device must be 'cpu' or 'cuda" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        trainer_main(['--synthetic', '--method', 'nope', '--out', 'x.pt'])
    from contact_estimator.training.cli import strip_ros_args
    assert strip_ros_args(['--seed', '1', '--ros-args', '-p', 'a:=1', '--', '--out', 'y']) == \
        ['--seed', '1', '--out', 'y']
    assert not (tmp_path / 'x.pt').exists()

def _bag_with_nan(path, data):
    """A recorder-style bag (measured_state/applied_force/descriptor) with one NaN sample."""
    from contact_estimator.bags.writer import BagWriter
    from contact_estimator.data import contact_bag as ct
    onset = 10**15
    with BagWriter(path) as w:
        for s in data.series:
            names = {k: ct.topic_name(s.material.name, k)
                     for k in ('descriptor', 'measured_state', 'applied_force')}
            for kind, topic in names.items():
                w.add_topic(topic, ct.KINDS[kind], ct.qos_for(kind))
            w.write(names['descriptor'], ct.descriptor_msg(s.material), onset - 1000)
            values = s.measured.copy()
            if s.material.split == 'train':
                values[7, 1] = np.nan
            for t, v, f in zip(s.t, values, s.f_ext):
                stamp = onset + int(round(t * 1e9))
                w.write(names['measured_state'], ct.joint_state_msg(stamp, v), stamp + 5)
                w.write(names['applied_force'], ct.wrench_msg(stamp, float(f)), stamp + 5)
    return path

def test_cli_nan_samples_fail_or_are_dropped_and_counted(small, tmp_path, capsys):
    data, dcfg = small
    from contact_estimator.data.series import ContactData as CD
    two = CD([data.get('material_1'), data.get('material_3')], data.source)
    bag = _bag_with_nan(tmp_path / 'nan_bag', two)
    out = tmp_path / 'm.pt'
    argv = ['--bag', str(bag), '--preset', 'quick', '--method', 'data', '--out', str(out),
            '--no-progress', '--set', 'schedule.stage1.epochs=5', '--set', 'schedule.stage2.epochs=5',
            '--set', 'schedule.stage3.max_iter=2']
    assert trainer_main(argv) == 2
    err = capsys.readouterr().err
    assert 'NaN' in err and 'material_1' in err and not out.exists()
    assert trainer_main(argv + ['--on-invalid', 'drop']) == 0
    model = ContactModel.load(out)
    dropped = model.provenance['dropped']
    assert dropped['material_1']['NaN/Inf values'] == 1, dropped
    assert model.provenance['condition']['n_train'] + model.provenance['condition']['n_val'] \
        + model.provenance['condition']['n_test'] == len(data.get('material_1').t) - 1
