"""Training: PINN vs data-only on sparse data, UDE c_n recovery, bag -> train -> save -> load.

Small data (3 training materials + 1 held-out, 2 s of contact) and the `quick` preset keep this
file fast; errors are measured against the physics ground truth (y_true), never hard-coded.
"""
import hashlib

import numpy as np
import pytest

from contact_estimator.config import deep_update, load_config
from contact_estimator.data.contact_bag import read_contact_bag, write_contact_bag
from contact_estimator.data.protocol import build_dataset
from contact_estimator.data.synthetic import synthetic_contact_data
from contact_estimator.models.contact_model import ContactModel
from contact_estimator.physics.materials import load_materials
from contact_estimator.study.metrics import state_nmae, truth_scales
from contact_estimator.training.cli import main as trainer_main
from contact_estimator.training.config import training_config
from contact_estimator.training.trainer import train_model

NAMES = ('material_1', 'material_4', 'material_7', 'material_3')


@pytest.fixture(scope='module')
def small():
    mats = [m for m in load_materials() if m.name in NAMES]
    dcfg = deep_update(load_config('dataset'), {'time': {'t_end': 2.0}})
    return synthetic_contact_data(mats, dcfg), dcfg


def nmae(model, ds, samples):
    """Mean over materials of MAE / std(truth over the whole trajectory), per channel."""
    return state_nmae(model, ds.materials, samples, truth_scales(ds))


def test_pinn_beats_data_only_on_sparse_data(small):
    """Sparse data (~15 samples per material), dense collocation, quick preset with 600 L-BFGS
    iterations, seeds 0-2 (same seed -> same noise, split and initialisation for both models).

    Measured (torch 2.13 CPU), test nMAE of (delta, v) PINN / data-only: 0.16, 0.75, 0.82 (seeds
    0, 1, 2; 0.70 for seed 3). With the plain quick preset (200 L-BFGS iterations) the PINN is not
    better on every seed (1.19 for seed 1): the physics needs the longer final optimisation.
    """
    data, dcfg = small
    cfg = training_config('quick', overrides={'schedule': {'stage3': {'max_iter': 600}}})
    ratios = []
    for seed in (0, 1, 2):
        ds = build_dataset(data, 'sparse', 0.01, 'interp', seed=seed, dataset_cfg=dcfg)
        data_model = train_model(ds, 'data', cfg, seed=seed, collocation='dense', progress=False)
        pinn = train_model(ds, 'pinn', cfg, seed=seed, collocation='dense', progress=False)
        err_data = nmae(data_model, ds, ds.test)
        err_pinn = nmae(pinn, ds, ds.test)
        ratios.append(err_pinn[:2].mean() / err_data[:2].mean())
        print(f'seed {seed}: sparse test nMAE data {err_data} pinn {err_pinn} ratio {ratios[-1]:.3f}')
        # delta and v: the channels the physics (R1, R2) pins down; better on every seed
        assert ratios[-1] < 0.95, (seed, err_pinn, err_data)
    assert np.mean(ratios) < 0.8, ratios
    h = pinn.history
    assert set(h['residual_weights']) == {'r1', 'r2', 'r3'}
    assert h['residual_weights']['r1'] == pytest.approx(1.0, rel=1e-3)
    assert 0.15 <= h['residual_weights']['r2'] <= 0.40
    assert h['stage3']['stop_reason'] and h['stage3']['n_iter'] > 0
    assert h['stage2']['weights_trace'] and 'r2' in h['stage2']['components']
    assert 'penalty' not in h['stage2']['components']
    assert data_model.history['stage2']['components'].keys() == {'data', 'contrastive'}


def test_ude_recovers_damping_of_training_materials(small):
    data, dcfg = small
    ds = build_dataset(data, 'dense', 0.0, 'interp', seed=0, dataset_cfg=dcfg)
    cfg = training_config('quick', overrides={'schedule': {'stage3': {'max_iter': 400}}})
    model = train_model(ds, 'ude', cfg, seed=0, collocation='paper', progress=False)
    rec = {m.name: model.recover_c_n(m) for m in ds.train_materials}
    print({k: (round(r['c_n_hat'], 2), r['c_n_true']) for k, r in rec.items()})
    # stated tolerance on this reduced schedule (noiseless dense data, 2 s): 8 % for material_1 and
    # material_4, 20 % for every training material. Measured (seed 0, torch 2.13 CPU): 38.1 / 40,
    # 157.8 / 150, 101.1 / 90 (4.8 %, 5.2 %, 12.3 %); the error concentrates in the initial
    # 10-20 Hz contact transient, above the Fourier basis' 4 Hz.
    for name in ('material_1', 'material_4'):
        assert rec[name]['rel_err'] < 0.08, rec[name]
    assert all(r['rel_err'] < 0.20 for r in rec.values()), rec
    assert model.history['ude_g']['epochs'] > 0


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
            '--scope', 'interp', '--seed', '3', '--out', str(out), '--no-progress',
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


def test_minibatch_training_deterministic_and_covers_dense_collocation(small):
    data, dcfg = small
    ds = build_dataset(data, 'dense', 0.01, 'interp', seed=1, dataset_cfg=dcfg)
    over = {'schedule': {'stage1': {'epochs': 4, 'batch_size': 100},
                         'stage2': {'epochs': 3, 'batch_size': 100}, 'stage3': {'max_iter': 3}}}
    cfg = training_config('quick', overrides=over)
    a = train_model(ds, 'pinn', cfg, seed=5, collocation='dense', progress=False)
    b = train_model(ds, 'pinn', cfg, seed=5, collocation='dense', progress=False)
    t = np.linspace(0, 2, 41)
    np.testing.assert_array_equal(a.predict('material_3', t).state(), b.predict('material_3', t).state())
    assert a.history['stage2']['loss'] == b.history['stage2']['loss']
    assert a.history['n_collocation'] == len(ds.collocation) > len(ds.train)
    assert a.history['net_evaluations'] == b.history['net_evaluations'] > 0
    assert set(a.history['stage_seconds']) == {'stage1', 'stage2', 'stage3'}
    # mini-batches change the optimisation path (so they are really used)
    full = train_model(ds, 'pinn', training_config('quick', overrides={'schedule': {
        'stage1': {'epochs': 4}, 'stage2': {'epochs': 3}, 'stage3': {'max_iter': 3}}}),
        seed=5, collocation='dense', progress=False)
    assert full.history['stage1']['loss'] != a.history['stage1']['loss']


@pytest.mark.parametrize('collocation', ['paper', 'dense'])
def test_stencil_plan_gives_the_same_objective_with_fewer_evaluations(small, collocation):
    """The deduplicated evaluation (StencilPlan) against the plain one: 3 evaluations per
    collocation row (t - dt, t, t + dt) plus one per training row, an independent code path."""
    import torch

    from contact_estimator.models.networks import ContactNet
    from contact_estimator.training.batches import StencilPlan
    from contact_estimator.training.objective import Objective, Problem
    data, dcfg = small
    ds = build_dataset(data, 'dense', 0.01, 'interp', seed=0, dataset_cfg=dcfg)
    cfg = training_config('quick')
    torch.manual_seed(0)
    prob = Problem(ds, 'pinn_penalty', cfg, collocation)
    net = ContactNet(cfg['architecture'])
    dedup, plain = Objective(net, prob, 'pinn_penalty', cfg), Objective(net, prob, 'pinn_penalty', cfg)
    plain.dedup = False
    a, b = dedup.terms(True, True), plain.terms(True, True)
    assert set(a) == set(b)
    for key in a:
        np.testing.assert_allclose(float(a[key].detach()), float(b[key].detach()), rtol=2e-4, err_msg=key)
    plan = dedup.plan(prob.train, prob.coll, True)
    n_requested = 3 * len(prob.coll) + (0 if prob.coll_is_train else len(prob.train))
    grid = len(data.series[0].t)
    # every grid point of every material it touches once, plus the two stamps outside [0, t_end]
    n_mats = len(np.unique(prob.coll.mi.numpy()))
    assert plan.n_points <= n_mats * (grid + 2) < n_requested / 1.5
    # gradients agree too
    net.zero_grad()
    a['total'].backward()
    g_a = [p.grad.clone() for p in net.parameters() if p.grad is not None]
    net.zero_grad()
    plain.terms(True, True)['total'].backward()
    g_b = [p.grad.clone() for p in net.parameters() if p.grad is not None]
    for x, y in zip(g_a, g_b):
        np.testing.assert_allclose(x.numpy(), y.numpy(), rtol=2e-3, atol=1e-6 * float(y.abs().max()))
    # off-grid stamps: no plan (the caller falls back to the plain evaluation)
    off = prob.coll.take(torch.arange(len(prob.coll)))
    off.tick = None
    assert StencilPlan.build(off, None, prob.dt) is None


@pytest.mark.parametrize('collocation', ['paper', 'dense'])
def test_block_batches_cover_every_row_once_per_epoch(small, collocation):
    from contact_estimator.training.batches import Batches
    from contact_estimator.training.objective import Problem
    data, dcfg = small
    ds = build_dataset(data, 'dense', 0.01, 'interp', seed=0, dataset_cfg=dcfg)
    prob = Problem(ds, 'pinn', training_config('quick'), collocation)
    batches = Batches(prob, 100, seed=3, mode='blocks', block_length=8)
    assert batches.mode == 'blocks' and batches.n == int(np.ceil(len(prob.train) / 100))
    seen_train, seen_coll, n = [], [], 0
    for tr, c in batches.epoch():
        n += 1
        key = lambda rows: (rows.mi * 10 ** 7 + rows.tick).tolist()
        seen_train += key(tr)
        seen_coll += key(c)
        if collocation == 'dense':      # a batch's data rows sit at its collocation points
            assert set(key(tr)) <= set(key(c))
    assert n <= batches.n
    all_train = (prob.train.mi * 10 ** 7 + prob.train.tick).tolist()
    all_coll = (prob.coll.mi * 10 ** 7 + prob.coll.tick).tolist()
    assert sorted(seen_train) == sorted(all_train)
    assert sorted(seen_coll) == sorted(all_coll)
    # min_batches: small data gets at least that many optimiser steps per epoch
    few = Batches(prob, 10 ** 6, seed=3, min_batches=4)
    assert Batches(prob, None, seed=3, min_batches=4).full     # null batch size: full batch
    assert not few.full and few.n == 4 and len(list(few.epoch())) == 4
    with pytest.raises(ValueError, match='batching mode'):
        Batches(prob, 100, seed=3, mode='shuffled')
