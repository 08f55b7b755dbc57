"""training.batches: the stencil plan (each stencil point evaluated once) and the mini-batches."""
import numpy as np
import pytest
import torch

from contact_estimator.data.protocol import build_dataset
from contact_estimator.training.config import training_config


@pytest.mark.parametrize('collocation', ['paper', 'dense'])
def test_stencil_plan_gives_the_same_objective_with_fewer_evaluations(small, collocation):
    """The deduplicated evaluation (StencilPlan) against the plain one: 3 evaluations per
    collocation row (t - dt, t, t + dt) plus one per training row, an independent code path."""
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


def test_data_only_batches_are_the_same_for_every_collocation(small):
    """A data-only stage batches the training rows alone (physics=False): the same batches for
    paper and dense collocation, epoch after epoch (what lets stage 1 be shared)."""
    from contact_estimator.training.batches import Batches
    from contact_estimator.training.objective import Problem
    data, dcfg = small
    ds = build_dataset(data, 'dense', 0.01, 'interp', seed=0, dataset_cfg=dcfg)
    cfg = training_config('quick')
    paper, dense = Problem(ds, 'data', cfg, 'paper'), Problem(ds, 'data', cfg, 'dense')
    assert len(dense.coll) > len(dense.train)
    for mode in ('random', 'blocks'):
        a = Batches(paper, 100, seed=2, mode=mode, physics=False)
        b = Batches(dense, 100, seed=2, mode=mode, physics=False)
        for _ in range(2):
            ea, eb = list(a.epoch()), list(b.epoch())
            assert len(ea) == len(eb) == a.n
            for (ta, ca), (tb, cb) in zip(ea, eb):
                assert ca is ta and cb is tb
                assert torch.equal(ta.t, tb.t) and torch.equal(ta.mi, tb.mi)
    # a physics stage of dense collocation batches the collocation rows too
    tr, co = next(iter(Batches(dense, 100, seed=2, physics=True).epoch()))
    assert len(co) > len(tr)


def test_dense_collocation_of_the_training_materials_only(small):
    """loss.physics.collocation_materials: `all` (default) collocates every stamp of every
    material of the dataset, the held-out material's too; `training` only the materials with
    training rows, and the stencil plan then evaluates only their grids. Counted here from the
    raw series, not from the dataset's collocation rows."""
    from contact_estimator.config import deep_update
    from contact_estimator.training.objective import Objective, Problem
    from contact_estimator.models.networks import ContactNet
    data, dcfg = small
    ds = build_dataset(data, 'sparse', 0.01, 'interp', seed=0, dataset_cfg=dcfg)
    cfg = training_config('quick')
    grid = len(data.series[0].t)
    trained = sorted(set(ds.train.material_index.tolist()))
    held_out = [i for i, m in enumerate(ds.materials) if i not in trained]
    assert held_out and len(trained) == 3
    every = Problem(ds, 'pinn', cfg, 'dense')
    assert len(every.coll) == len(ds.materials) * grid
    only = Problem(ds, 'pinn', deep_update(cfg, {'loss': {'physics': {
        'collocation_materials': 'training'}}}), 'dense')
    assert len(only.coll) == len(trained) * grid
    assert sorted(set(only.coll.mi.tolist())) == trained
    for i in trained:                 # the same rows of each training material, in order
        a, b = every.coll.mi == i, only.coll.mi == i
        assert torch.equal(every.coll.t[a], only.coll.t[b])
        assert torch.equal(every.coll.f_ext[a], only.coll.f_ext[b])
    net = ContactNet(cfg['architecture'])
    plan = Objective(net, only, 'pinn', cfg).plan(only.train, only.coll, True)
    assert len(trained) * grid <= plan.n_points <= len(trained) * (grid + 2)
    with pytest.raises(ValueError, match='collocation_materials'):
        Problem(ds, 'pinn', deep_update(cfg, {'loss': {'physics': {
            'collocation_materials': 'held_out'}}}), 'dense')


@pytest.mark.parametrize('collocation', ['paper', 'dense'])
def test_onset_stencil_takes_its_step_before_onset_until(small, collocation):
    """loss.physics.onset_until / onset_dt: the collocation rows before onset_until take the
    onset step. Against an oracle written out here (the net at t -/+ h, R1 by hand), on the
    deduplicated and the plain evaluation; at onset_until 0 every row takes dt."""
    from contact_estimator.models.networks import ContactNet
    from contact_estimator.training.objective import Objective, Problem
    data, dcfg = small
    ds = build_dataset(data, 'dense', 0.01, 'interp', seed=0, dataset_cfg=dcfg)
    cfg = training_config('quick', overrides={'loss': {'physics': {'onset_until': 0.1,
                                                                   'onset_dt': 0.002}}})
    torch.manual_seed(0)
    prob = Problem(ds, 'pinn', cfg, collocation)
    net = ContactNet(cfg['architecture'])
    dedup, plain = Objective(net, prob, 'pinn', cfg), Objective(net, prob, 'pinn', cfg)
    plain.dedup = False
    c = prob.coll
    h = torch.where(c.t < 0.1, 0.002, 0.01)
    assert 0 < int((h == 0.002).sum()) < len(c)
    with torch.no_grad():
        e, scale = net.material_terms(prob.desc)
        cone = net.cone_factor(prob.desc)

        def state(t):
            return net.forward_rows(e[c.mi], scale[c.mi], t, cone[c.mi])
        def r1_rows(h):
            s_minus, s_0, s_plus = state(c.t - h), state(c.t), state(c.t + h)
            return ((s_plus[:, 0] - s_minus[:, 0]) / (2 * h) - s_0[:, 1]) / scale[c.mi, 1]
        oracle, coarse = r1_rows(h), r1_rows(torch.full_like(h, 0.01))
        early = c.t < 0.1
        # the untrained net is smooth: the steps differ clearly on the early rows only
        assert float((oracle - coarse)[early].abs().max()) > 1e-3 * float(oracle.abs().max())
        for obj in (dedup, plain):
            np.testing.assert_allclose(float(obj.terms(True, False)['r1']),
                                       float(oracle.pow(2).mean()), rtol=1e-4)
            obj.p.onset_until = 0.0          # the paper's scheme: dt everywhere
            assert obj.p.stencil(c) == 0.01
            obj._full_plan = None
            np.testing.assert_allclose(float(obj.terms(True, False)['r1']),
                                       float(coarse.pow(2).mean()), rtol=1e-4)
            obj.p.onset_until, obj._full_plan = 0.1, None


def test_a_bad_onset_stencil_is_refused(small):
    from contact_estimator.training.objective import Problem
    data, dcfg = small
    ds = build_dataset(data, 'dense', 0.01, 'interp', seed=0, dataset_cfg=dcfg)
    for bad in ({'onset_dt': 0.0, 'onset_until': 0.1}, {'onset_until': -1.0}):
        cfg = training_config('quick', overrides={'loss': {'physics': bad}})
        with pytest.raises(ValueError, match='loss.physics'):
            Problem(ds, 'pinn', cfg, 'paper')
