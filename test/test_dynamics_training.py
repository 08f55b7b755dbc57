"""training.dynamics: the differentiable RK4 against a fine reference, windows that skip gaps,
a short multiple-shooting run that recovers c_n, pruning, and `trainer --method dynamics` on a
split bag (provenance: the bag's sha256)."""
import numpy as np
import pytest
import torch

from contact_estimator.config import file_sha256, load_config
from contact_estimator.data.contact_bag import write_contact_bag
from contact_estimator.data.series import MaterialSeries
from contact_estimator.data.synthetic import synthetic_contact_data
from contact_estimator.models.dynamics import DynamicsModel, load_dynamics, lugre_coefficients
from contact_estimator.physics.materials import load_materials
from contact_estimator.training import cli as train_cli
from contact_estimator.training.dynamics import build_windows, rk4_windows

from observer_helpers import stream, tiny_dynamics

torch.set_num_threads(1)


def test_rk4_windows_match_a_fine_reference():
    s, _ = stream('material_4', sigma=0.0)
    win = build_windows([s], ('delta', 'v'), 20, 40)
    model = DynamicsModel({'damping': 'linear', 'residual': False})
    rows = {k: v[win.mat] for k, v in lugre_coefficients(win.materials).items()}
    args = (model, rows, win.y0, win.f0, win.fm, win.f1, win.dt)
    ref = rk4_windows(*args, 64)
    err2 = float(((rk4_windows(*args, 2) - ref).abs() / win.scale[:, None, :]).max())
    assert err2 < 1e-2                       # h = dt/2: well below the 1e-2 noise
    # and the exact model reproduces the (exact) data
    assert float(((ref - win.target).abs() / win.scale[:, None, :]).max()) < 1e-3


def test_windows_skip_gaps_in_the_stamps():
    s, _ = stream('material_2', t_end=2.0)
    keep = np.ones(len(s.t), bool)
    keep[100] = False                        # one dropped sample
    gap = MaterialSeries(s.material, s.t[keep], s.measured[keep], s.f_ext[keep], s.true_state[keep])
    win = build_windows([gap], ('delta', 'v'), 20, 1)
    full = build_windows([s], ('delta', 'v'), 20, 1)
    assert win.y0.shape[0] == full.y0.shape[0] - 21
    assert torch.allclose(win.dt, torch.full_like(win.dt, 0.01))
    with pytest.raises(ValueError, match='no shooting window'):
        build_windows([gap], ('delta', 'v'), 5000, 1)


def test_short_training_recovers_the_damping():
    model, hist, series, _ = tiny_dynamics('linear', False)
    for s in series:
        c = float(model.c_hat(torch.tensor(s.material.descriptor()[None])).detach()[0])
        assert c == pytest.approx(s.material.c_n, rel=0.05)
    assert hist['loss'][-1] < hist['loss'][0]


def test_pruning_keeps_what_the_data_need():
    """On Hunt-Crossley data the residual (the dictionary holds the term) is kept: the training
    loss rises many times over without it."""
    model, hist, series, cfg = tiny_dynamics('monotone', True, 'hunt_crossley', stride=24, refit_iters=40)
    pruned = hist['pruned']
    assert all(name != 'residual' for name, _ in pruned['removed'])
    assert model.terms_in_use()['residual'] == [k[2:] for k in pruned['kept'] if k.startswith('r:')]
    assert {'r:x*y', 'r:|x|*y'} & set(pruned['kept'])          # the Hunt-Crossley terms stay
    assert pruned['rejected'][1] >= 1.0 + cfg['prune']['tol']  # what stays is needed
    assert all(r < 1.0 + cfg['prune']['tol'] for _, r in pruned['removed'])
    assert max(hist['substeps']) <= 16


def test_pruning_refits_a_correlated_term_before_it_keeps_it():
    """On quadratic-damping data y^3 stands in for part of y|y|: switched off without a refit the
    loss rises above the tolerance, refitted it does not, so the term goes (prune.refit_check) and
    y|y| stays; without the refit check (the same fitted model) y^3 is kept."""
    import copy
    from contact_estimator.training.dynamics import dynamics_config, fit, prune, training_series
    dcfg = load_config('dataset', 'dataset.quadratic')
    mats = [m for m in load_materials() if m.name in ('material_1', 'material_4', 'material_5')]
    series = training_series(synthetic_contact_data(mats, dcfg), 0.01, 'relative', 1)
    cfg = dynamics_config('quick', overrides={'architecture': {'damping': 'monotone', 'residual': False},
                                              'shooting': {'stride': 24}, 'optimiser': {'iters': 120},
                                              'prune': {'refit_iters': 30}})
    win = build_windows(series, ('delta', 'v'), int(cfg['shooting']['window']), int(cfg['shooting']['stride']))
    torch.manual_seed(0)
    model = DynamicsModel({**cfg['architecture'], 'mass': 1.0})
    fit(model, win, cfg, 0, progress=False)
    fitted = copy.deepcopy(model.state_dict())
    tol = cfg['prune']['tol']
    checked = {name: (before, after, gone) for name, before, after, gone in prune(model, win, cfg)['refit_checked']}
    before, after, gone = checked['a3']
    assert before >= 1.0 + tol > after and gone
    assert model.terms_in_use()['a2'] and not model.terms_in_use()['a3']
    assert checked['a2'][1] >= 1.0 + tol and not checked['a2'][2]       # y|y| is needed
    model.load_state_dict(fitted)
    plain = prune(model, win, {**cfg, 'prune': {**cfg['prune'], 'refit_check': False}})
    assert model.terms_in_use()['a3'] and plain['refit_checked'] == [] and plain['rejected'][0] == 'a3'


def test_trainer_cli_on_a_split_bag(tmp_path):
    mats = [m for m in load_materials() if m.name in ('material_1', 'material_4', 'material_3')]
    cfg = load_config('dataset', overrides={'time': {'t_end': 2.0}})
    data = synthetic_contact_data(mats, cfg, noise_sigma=0.01, seed=2)
    bag = write_contact_bag(tmp_path / 'bag', data, split_messages=1500)
    assert len(list(bag.glob('*.mcap'))) > 1
    out = tmp_path / 'dyn.pt'
    rc = train_cli.main(['--bag', str(bag), '--method', 'dynamics', '--preset', 'quick',
                         '--set', 'optimiser.iters=15', '--set', 'prune.refit_iters=10', '--out',
                         str(out), '--no-progress'])
    assert rc == 0
    model = load_dynamics(out)
    prov = model.checkpoint['provenance']
    assert prov['kind'] == 'bag' and prov['command'].endswith('--method dynamics')
    digest = __import__('hashlib').sha256(b''.join(p.read_bytes() for p in
                                                   sorted(bag.glob('*.mcap'), key=lambda p: int(p.stem.rsplit('_', 1)[1])))).hexdigest()
    assert prov['sha256'] == digest
    assert set(model.checkpoint['history']['c_hat']) == {'material_1', 'material_4'}   # train split only
    assert file_sha256(out)
    rc = train_cli.main(['--bag', str(bag), '--method', 'dynamics', '--scope', 'extrap', '--out', str(out)])
    assert rc == 2
