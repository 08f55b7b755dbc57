"""data.protocol.build_dataset: the study's split, density, scope and noise protocol (counts by hand)."""
import itertools
import math

import numpy as np
import pytest

from contact_estimator.config import load_config
from contact_estimator.data.protocol import build_dataset
from contact_estimator.data.series import ContactData, MaterialSeries
from contact_estimator.data.synthetic import noise_scale, synthetic_contact_data
from contact_estimator.physics.materials import TRAIN, ZERO_SHOT, load_materials

MATERIALS = load_materials()
CFG = load_config('dataset')
NOISE_LEVELS = load_config('study')['grid']['noise']      # the paper's sigma 0.01, 0.02
CONDITIONS = list(itertools.product(('dense', 'sparse'), NOISE_LEVELS,
                                    ('interp', 'extrap')))


@pytest.fixture(scope='module')
def clean():
    return synthetic_contact_data(MATERIALS, CFG, noise_sigma=0.0)


def expected_counts(n_window, n_future, density, cfg=CFG):
    """The protocol, from the config: 70/15/15 of the window, sparse = every 10th train sample."""
    f_tr, f_va = cfg['split']['train'], cfg['split']['val']
    n_tr, n_va = int(round(f_tr * n_window)), int(round(f_va * n_window))
    n_te = n_window - n_tr - n_va
    if density == 'sparse':
        n_tr = math.ceil(n_tr / cfg['split']['sparse_factor'])
    return n_tr, n_va, n_te


def test_protocol_numbers_of_the_default_config(clean):
    # 501 samples on [0, 5] s; 301 of them in the extrapolation training window [0, 3] s
    t = clean.series[0].t
    assert len(t) == 501 and int(np.sum(t <= 3.0 + 1e-9)) == 301
    assert expected_counts(501, 0, 'dense') == (351, 75, 75)
    assert expected_counts(501, 0, 'sparse') == (36, 75, 75)
    assert expected_counts(301, 200, 'dense')[:2] == (211, 45)
    assert expected_counts(301, 200, 'sparse')[:2] == (22, 45)


@pytest.mark.parametrize('density,sigma,scope', CONDITIONS,
                         ids=[f'{d}-{s}-{c}' for d, s, c in CONDITIONS])
def test_split_counts_per_condition(clean, density, sigma, scope):
    ds = build_dataset(clean, density=density, noise_sigma=sigma, scope=scope, seed=1, dataset_cfg=CFG)
    n_train_mats = sum(m.split == TRAIN for m in MATERIALS)
    n_zero_mats = sum(m.split == ZERO_SHOT for m in MATERIALS)
    assert n_train_mats == 7 and n_zero_mats == 3
    t = clean.series[0].t
    window = t <= 3.0 + 1e-9 if scope == 'extrap' else np.ones(len(t), bool)
    n_tr, n_va, n_te = expected_counts(int(window.sum()), int((~window).sum()), density)
    if scope == 'extrap':
        n_te = int((~window).sum())           # test = the whole unseen future window
    for idx, mat in enumerate(ds.materials):
        if mat.split != TRAIN:
            continue
        sel = [s.material_index == idx for s in (ds.train, ds.val, ds.test)]
        assert [int(x.sum()) for x in sel] == [n_tr, n_va, n_te], mat.name
        tr, va, te = (s.t[m] for s, m in zip((ds.train, ds.val, ds.test), sel))
        # disjoint, inside their windows
        assert not (set(tr) & set(va)) and not (set(tr) & set(te)) and not (set(va) & set(te))
        if scope == 'extrap':
            assert tr.max() <= 3.0 + 1e-9 and va.max() <= 3.0 + 1e-9 and te.min() > 3.0
        else:
            if density == 'dense':
                assert len(set(tr) | set(va) | set(te)) == len(t)
    assert len(ds.train) == n_train_mats * n_tr
    assert len(ds.val) == n_train_mats * n_va
    assert len(ds.test) == n_train_mats * n_te
    n_zero_each = int((~window).sum()) if scope == 'extrap' else len(t)
    assert len(ds.zero_shot) == n_zero_mats * n_zero_each
    assert len(ds.collocation) == len(MATERIALS) * len(t)
    c = ds.condition
    assert (c['n_train'], c['n_val'], c['n_test'], c['n_zero_shot']) == \
        (len(ds.train), len(ds.val), len(ds.test), len(ds.zero_shot))
    assert c['density'] == density and c['scope'] == scope and c['noise_sigma'] == sigma


@pytest.mark.parametrize('scope', ('interp', 'extrap'))
def test_zero_shot_materials_never_in_train_or_val(clean, scope):
    for density in ('dense', 'sparse'):
        ds = build_dataset(clean, density=density, noise_sigma=0.01, scope=scope, seed=0, dataset_cfg=CFG)
        names = [m.name for m in ds.materials]
        held_out = {names.index(n) for n in ('material_3', 'material_6', 'material_9')}
        for split in (ds.train, ds.val, ds.test):
            assert not set(split.material_index.tolist()) & held_out
        assert set(ds.zero_shot.material_index.tolist()) == held_out
        assert {m.name for m in ds.zero_shot_materials} == {'material_3', 'material_6',
                                                            'material_9'}
        assert len(ds.train_materials) == 7


@pytest.mark.parametrize('mode', ('relative', 'absolute'))
@pytest.mark.parametrize('sigma', NOISE_LEVELS)
def test_noise_level_and_mode(clean, mode, sigma):
    data = synthetic_contact_data(MATERIALS, CFG, noise_sigma=sigma, noise_mode=mode, seed=3)
    z_scores = []
    for s, c in zip(data.series, clean.series):
        np.testing.assert_array_equal(s.true_state, c.true_state)
        resid = s.measured - s.true_state
        expected = np.full(3, sigma) if mode == 'absolute' else sigma * np.std(s.true_state, axis=0)
        np.testing.assert_allclose(noise_scale(s.true_state, sigma, mode), expected)
        z_scores.append(resid / expected)
        # per material and channel: 501 samples -> std within ~4 standard errors
        np.testing.assert_allclose(np.std(resid, axis=0), expected, rtol=0.13)
    pooled = np.concatenate(z_scores)              # 5010 x 3 standardized residuals
    assert np.all(np.abs(np.std(pooled, axis=0) - 1.0) < 0.04)
    assert np.all(np.abs(np.mean(pooled, axis=0)) < 0.06)
    assert data.source['noise'] == {'sigma': sigma, 'mode': mode, 'seed': 3}
    # build_dataset's fresh noise follows the same law
    ds = build_dataset(clean, density='dense', noise_sigma=sigma, scope='interp', seed=5,
                       noise_mode=mode, dataset_cfg=CFG)
    scale = np.stack([noise_scale(c.true_state, sigma, mode) for c in clean.series])
    z = (ds.collocation.y - ds.collocation.y_true) / scale[ds.collocation.material_index]
    assert np.all(np.abs(np.std(z, axis=0) - 1.0) < 0.04)


def test_absolute_noise_swamps_z_relative_does_not(clean):
    """Why relative is the default: absolute sigma=0.01 is larger than z itself (|z| <= v_s)."""
    v_s = np.array([m.v_s for m in MATERIALS])
    z_std = np.array([np.std(s.true_state[:, 2]) for s in clean.series])
    assert np.all(0.01 > 0.5 * z_std) and np.all(v_s <= 0.015)
    assert CFG['noise']['mode'] == 'relative'


def test_noise_none_uses_recorded_measurements_and_zero_is_exact(clean):
    noisy = synthetic_contact_data(MATERIALS, CFG, noise_sigma=0.02, seed=9)
    ds = build_dataset(noisy, density='dense', noise_sigma=None, scope='interp', seed=0, dataset_cfg=CFG)
    for idx, s in enumerate(noisy.series):
        sel = ds.collocation.material_index == idx
        np.testing.assert_array_equal(ds.collocation.y[sel], s.measured)
    exact = build_dataset(noisy, density='dense', noise_sigma=0.0, scope='interp', seed=0, dataset_cfg=CFG)
    np.testing.assert_array_equal(exact.train.y, exact.train.y_true)


def test_deterministic_by_seed(clean):
    a = build_dataset(clean, density='sparse', noise_sigma=0.01, scope='extrap', seed=4, dataset_cfg=CFG)
    b = build_dataset(clean, density='sparse', noise_sigma=0.01, scope='extrap', seed=4, dataset_cfg=CFG)
    c = build_dataset(clean, density='sparse', noise_sigma=0.01, scope='extrap', seed=5, dataset_cfg=CFG)
    for split in ('train', 'val', 'test', 'zero_shot'):
        sa, sb = getattr(a, split), getattr(b, split)
        np.testing.assert_array_equal(sa.t, sb.t)
        np.testing.assert_array_equal(sa.y, sb.y)
        np.testing.assert_array_equal(sa.material_index, sb.material_index)
    assert not np.array_equal(a.train.t, c.train.t)
    assert not np.array_equal(a.val.y, c.val.y)
    d1 = synthetic_contact_data(MATERIALS[:2], CFG, noise_sigma=0.01, seed=1)
    d2 = synthetic_contact_data(MATERIALS[:2], CFG, noise_sigma=0.01, seed=1)
    d3 = synthetic_contact_data(MATERIALS[:2], CFG, noise_sigma=0.01, seed=2)
    np.testing.assert_array_equal(d1.series[1].measured, d2.series[1].measured)
    assert not np.array_equal(d1.series[1].measured, d3.series[1].measured)


def test_targets_and_forces_consistent(clean):
    ds = build_dataset(clean, density='dense', noise_sigma=0.01, scope='interp', seed=0, dataset_cfg=CFG)
    for split in (ds.train, ds.val, ds.test, ds.zero_shot):
        for idx, s in enumerate(clean.series):
            sel = split.material_index == idx
            rows = np.searchsorted(s.t, split.t[sel])
            np.testing.assert_array_equal(split.y_true[sel], s.true_state[rows])
            np.testing.assert_array_equal(split.f_ext[sel], s.f_ext[rows])
    f_n, f_t = ds.forces(ds.test)
    k = np.array([m.k for m in ds.materials])[ds.test.material_index]
    np.testing.assert_allclose(f_n, k * ds.test.y_true[:, 0])
    assert f_t.shape == f_n.shape


def test_bad_arguments_and_bad_data(clean):
    with pytest.raises(ValueError, match='density'):
        build_dataset(clean, density='medium', dataset_cfg=CFG)
    with pytest.raises(ValueError, match='scope'):
        build_dataset(clean, scope='future', dataset_cfg=CFG)
    with pytest.raises(ValueError, match='noise mode'):
        synthetic_contact_data(MATERIALS[:1], CFG, noise_sigma=0.01, noise_mode='weird')
    s = clean.series[0]
    bad = MaterialSeries(s.material, s.t.copy(), s.measured.copy(), s.f_ext.copy())
    bad.measured[10, 1] = np.nan
    with pytest.raises(ValueError, match='NaN'):
        ContactData([bad]).validate()
    bad = MaterialSeries(s.material, s.t.copy(), s.measured.copy(), s.f_ext.copy())
    bad.t[20] = bad.t[19]
    with pytest.raises(ValueError, match='strictly increasing'):
        ContactData([bad]).validate()
    only_zero = ContactData([c for c in clean.series if c.material.split == ZERO_SHOT])
    with pytest.raises(ValueError, match='no training material'):
        build_dataset(only_zero, dataset_cfg=CFG)
    no_truth = ContactData([MaterialSeries(s.material, s.t, s.measured, s.f_ext)])
    with pytest.raises(ValueError, match='ground-truth'):
        build_dataset(no_truth, noise_sigma=0.01, dataset_cfg=CFG)
