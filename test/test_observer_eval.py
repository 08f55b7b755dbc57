"""observer.evalset / evaluation / targets / eval_tables and `contact-estimator observer`: a tiny
evaluation set end to end (checkpoints given on the command line), the targets' verdicts agree
with the rows, the table, plots and README block are written; the evaluation set is
deterministic and held out; `observer run` on a bag."""
import json
import textwrap

import numpy as np
import pytest

from contact_estimator.config import load_config
from contact_estimator.data.contact_bag import read_contact_bag, write_contact_bag
from contact_estimator.data.synthetic import synthetic_contact_data
from contact_estimator.models.dynamics import load_dynamics, save_dynamics
from contact_estimator.observer import cli as obs_cli
from contact_estimator.observer import eval_tables as report
from contact_estimator.observer import evalset
from contact_estimator.observer.ekf import ContactEKF, run_filter
from contact_estimator.observer.process import ProcessModel, initial_noise_guess
from contact_estimator.observer.targets import TARGETS, check, check_all
from contact_estimator.physics.lugre import PhysicsConfig
from contact_estimator.physics.materials import load_materials

from observer_helpers import tiny_dynamics

TINY = textwrap.dedent('''\
    extends: observer_eval
    time: {t_end: 6.0}
    profiles:
      multisine: {count: 1}
      step: {count: 1}
      ramp: {count: 1}
    late_start: {count: 1, at: 3.0}
    materials:
      held_out: [material_3, outside_1]
      training: [material_1, material_4]
    noise: {sigmas: [0.01]}
    worlds: {quadratic: null, hunt_crossley: null}
    plots: [multisine00]
    ''')


@pytest.fixture(scope='module')
def tiny_eval(tmp_path_factory, tiny_model):
    tmp = tmp_path_factory.mktemp('obs_eval')
    (tmp / 'tiny.yaml').write_text(TINY)
    model, hist, series, cfg = tiny_dynamics('linear', False)
    ck = save_dynamics(tmp / 'dyn.pt', model, cfg, [s.material for s in series], hist,
                       {'physics': {'unmodelled': {'kind': 'none'}}})
    readme = tmp / 'README.md'
    readme.write_text(f'# x\n\n{report.README_BEGIN}\nold\n{report.README_END}\n')
    rc = obs_cli.main(['eval', '--config', str(tmp / 'tiny.yaml'), '--out', str(tmp / 'out'),
                       '--lugre-model', str(ck), '--pinn', str(tiny_model), '--readme', str(readme)])
    return rc, tmp


def test_eval_writes_table_plots_and_readme_block(tiny_eval):
    rc, tmp = tiny_eval
    assert rc == 0
    out = tmp / 'out'
    rows = json.loads((out / 'rows.json').read_text())
    summary = json.loads((out / 'summary.json').read_text())
    assert len(rows) == 3 * 2 + 2 == summary['n_cases']     # 3 profiles x 2 materials + 2 late
    table = (out / 'eval_table.md').read_text()
    assert table.count('\n| multisine00/') + table.count('\n| step00/') + table.count('\n| ramp00/') == 8
    assert '| **worst** |' in table and '## Targets' in table
    for key in ('learned', 'learned_auto', 'ekf_true_c', 'ekf_lugre', 'ls_sim', 'savgol', 'pinn'):
        assert all(f'{key}_fn' in r and np.isfinite(r[f'{key}_fn']) for r in rows)
    # the node's default (noise estimated) is its own filter, with the bars checked on it too
    assert any(r['learned_auto_fn'] != r['learned_fn'] for r in rows)
    assert all(np.isfinite(r['learned_auto_cmax']) for r in rows)
    # its floor: the true model adapting with the noise estimated the same way, a filter of its own
    assert all(np.isfinite(r['ekf_true_adapt_auto_cmax']) for r in rows)
    assert any(r['ekf_true_adapt_auto_fn'] != r['ekf_true_adapt_fn'] for r in rows)
    keys = [c['key'] for c in summary['targets']]
    assert {'fn_raw_auto', 'ft_raw_auto', 'damping_auto'} <= set(keys)
    assert (out / 'multisine00.png').read_bytes()[:8] == b'\x89PNG\r\n\x1a\n'
    block = (out / 'summary.md').read_text().strip()
    assert block in (tmp / 'README.md').read_text() and 'old' not in (tmp / 'README.md').read_text()
    assert 'noise estimated (the node default)' in block and 'learned, noise est. F_n' in block
    assert summary['wrong_descriptor']['n'] >= 1


def test_report_only_rebuilds_the_tables_from_the_rows(tiny_eval, capsys):
    """`observer eval --report-only` writes the same table, summary and README block from rows.json
    (nothing simulated); another configuration than the run's is refused with the reason."""
    _, tmp = tiny_eval
    out = tmp / 'out'
    names = ('eval_table.md', 'summary.md', 'summary.json')
    before = {n: (out / n).read_text() for n in names}
    summary = json.loads(before['summary.json'])
    summary['targets'] = []
    (out / 'summary.json').write_text(json.dumps(summary))
    (out / 'eval_table.md').write_text('stale')
    args = ['eval', '--config', str(tmp / 'tiny.yaml'), '--out', str(out), '--report-only']
    assert obs_cli.main(args + ['--readme', str(tmp / 'README.md')]) == 0
    assert {n: (out / n).read_text() for n in names} == before
    assert (out / 'summary.md').read_text().strip() in (tmp / 'README.md').read_text()
    assert obs_cli.main(args[:1] + args[3:] + ['--quick']) == 2
    assert 'pass the same options' in capsys.readouterr().err
    assert obs_cli.main(['eval', '--out', str(tmp / 'nothing_here'), '--report-only']) == 2
    assert 'rows.json' in capsys.readouterr().err


def test_verdicts_agree_with_the_rows(tiny_eval):
    _, tmp = tiny_eval
    rows = json.loads((tmp / 'out' / 'rows.json').read_text())
    for t, res in zip(TARGETS, check_all(rows)):
        vals = [t.value(r) for r in rows if t.applies(r) and t.value(r) is not None]
        if not vals:
            assert res['verdict'] == 'n/a'
            continue
        assert res['verdict'] == ('PASS' if max(vals) <= t.limit else 'FAIL')
        assert res['n_pass'] == sum(v <= t.limit for v in vals) and res['worst'] == max(vals)
    # the raw baseline, independently: relative noise sigma x std of the true channel
    r0 = rows[0]
    assert r0['raw_fn_mae'] > 0 and r0['learned_fn_mae'] < r0['raw_fn_mae']


def test_the_reachable_verdict_excuses_only_failures_at_the_floor():
    """A failure counts as the floor's only when the floor (true model) fails the limit too and the
    learned observer is within 1.1x of it; otherwise it is the observer's own and fails both."""
    t = next(x for x in TARGETS if x.key == 'ft_raw')
    base = {'world': 'none', 'late': True, 'kind': 'multisine'}
    rows = [dict(base, case='ok', learned_ft=0.1, ekf_true_c_ft=0.05),
            dict(base, case='at_floor', learned_ft=1.05, ekf_true_c_ft=1.0),
            dict(base, case='floor_ok', learned_ft=0.4, ekf_true_c_ft=0.2)]
    res = check(t, rows)
    assert res['verdict'] == 'FAIL' and res['n_pass'] == 1
    assert res['verdict_reachable'] == 'FAIL' and res['own_fails'] == ['floor_ok']
    res = check(t, rows[:2])
    assert res['verdict'] == 'FAIL' and res['verdict_reachable'] == 'PASS' and res['n_own_fails'] == 0
    far = dict(base, case='far_above_floor', learned_ft=1.2, ekf_true_c_ft=1.0)   # 1.2 > 1.1 x 1.0
    assert check(t, rows[:2] + [far])['own_fails'] == ['far_above_floor']
    # the adapting floor (true model adapting c from the truth) excuses a failure the pinned one
    # does not: the damping identified online is not close enough for F_t on a staircase
    adapt = dict(base, case='adapting_floor', learned_ft=0.42, ekf_true_c_ft=0.12, ekf_true_adapt_ft=0.41)
    res = check(t, [adapt])
    assert res['verdict'] == 'FAIL' and res['verdict_reachable'] == 'PASS'
    assert res['fails_floor_above_limit'] == 0 and res['fails_floor_adapt_above_limit'] == 1
    assert check(t, [dict(adapt, learned_ft=0.46)])['own_fails'] == ['adapting_floor']   # > 1.1 x 0.41
    # the node-default bars (noise estimated) take the floor that estimates the noise too
    auto = next(x for x in TARGETS if x.key == 'damping_auto')
    r = dict(base, case='auto', learned_auto_cmax=0.03, ekf_true_adapt_cmax=0.01, ekf_true_adapt_auto_cmax=0.028)
    assert check(auto, [r])['verdict_reachable'] == 'PASS'
    assert check(auto, [dict(r, ekf_true_adapt_auto_cmax=0.025)])['own_fails'] == ['auto']   # > 1.1 x
    auto = next(x for x in TARGETS if x.key == 'ft_raw_auto')
    r = dict(base, case='auto', learned_auto_ft=0.36, ekf_true_c_ft=0.1, ekf_true_adapt_ft=0.32,
             ekf_true_adapt_auto_ft=0.34)
    assert check(auto, [r])['verdict_reachable'] == 'PASS'
    assert check(auto, [dict(r, ekf_true_adapt_auto_ft=0.2)])['own_fails'] == ['auto']      # not the given one
    vs = next(x for x in TARGETS if x.key == 'vs_ekf_lugre')      # no floor: every failure is own
    r = dict(base, case='c', learned_fn_mae=2.0, ekf_lugre_fn_mae=1.0)
    assert check(vs, [r])['verdict_reachable'] == 'FAIL'
    # a comparison's adapting floor: the true model adapting the damping, as a ratio to the same
    # estimator; above the limit with the learned within 1.1x of it excuses the failure
    vs = next(x for x in TARGETS if x.key == 'vs_ekf_effect')
    r = dict(base, world='quadratic', case='c', learned_fn=0.03, learned_fn_mae=0.68, ekf_lugre_fn_mae=1.0,
             ekf_true_adapt_fn_mae=0.66)
    res = check(vs, [r])
    assert res['verdict'] == 'FAIL' and res['verdict_reachable'] == 'PASS'
    assert res['fails_floor_adapt_above_limit'] == 1
    assert check(vs, [dict(r, ekf_true_adapt_fn_mae=0.45)])['own_fails'] == ['c']    # floor within
    assert check(vs, [dict(r, ekf_true_adapt_fn_mae=0.6)])['own_fails'] == ['c']     # 0.68 > 1.1 x 0.6


def test_evaluation_set_is_deterministic_and_shifted():
    cfg = evalset.eval_config()
    a, b = evalset.build_cases(cfg), evalset.build_cases(cfg)
    assert [c.name for c in a] == [c.name for c in b] and len(a) >= 20 * 2 * 2 * 3
    profiles = evalset.build_profiles(cfg)
    ms = [p for p in profiles if p.kind == 'multisine']
    assert len(ms) >= 20 and {p.kind for p in profiles} == {'multisine', 'step', 'ramp'}
    freqs = [f for p in ms for _, f, _ in p.forcing.profile.terms]
    assert max(freqs) <= 3.0 and max(freqs) > 1.5
    assert all(p.forcing(p.t_contact - 0.01) == 0.0 and p.t_contact >= 0.5 for p in profiles)
    groups = {c.group for c in a}
    assert groups == {'train', 'zero_shot', 'outside'}
    outside = {c.material.name for c in a if c.group == 'outside'}
    assert len(outside) >= 3
    # held out from training: the paper push is not among the profiles
    paper = PhysicsConfig.from_config(load_config('dataset')).forcing
    assert all(p.forcing.profile != paper for p in ms)


def test_eval_truth_is_the_physics(tmp_path):
    """The evaluation streams' truth is the physics' own simulation (oracle: physics.simulate)."""
    from contact_estimator.physics.lugre import simulate
    cfg = load_config('observer_eval', overrides={'time': {'t_end': 3.0}})
    case = evalset.build_cases(cfg)[0]
    es = evalset.simulate_cases([case], cfg)[case.name]
    ref = simulate([case.material], PhysicsConfig(forcing=case.profile.forcing, rtol=1e-10, atol=1e-10),
                   es.series.t).state[0]
    assert np.max(np.abs(es.series.true_state - ref) / np.std(ref, axis=0)) < 1e-3
    assert np.allclose(np.std(es.series.measured - es.series.true_state, axis=0) / es.noise_std, 1, atol=0.1)


def test_observer_run_on_a_bag(tmp_path, capsys):
    mats = [m for m in load_materials() if m.name in ('material_4',)]
    data = synthetic_contact_data(mats, load_config('dataset'), noise_sigma=0.01, seed=5)
    bag = write_contact_bag(tmp_path / 'bag', data)
    model, hist, series, cfg = tiny_dynamics('linear', False)
    ck = save_dynamics(tmp_path / 'dyn.pt', model, cfg, [s.material for s in series], hist, {})
    rc = obs_cli.main(['run', '--bag', str(bag), '--model', str(ck), '--out', str(tmp_path / 'e.csv')])
    assert rc == 0
    out = capsys.readouterr().out
    assert 'material_4' in out and 'F_n MAE' in out
    lines = (tmp_path / 'e.csv').read_text().splitlines()
    assert len(lines) == 1 + len(data.series[0].t)
    # without --noise-std it is the node's default: R adapted from initial_noise_guess
    s = read_contact_bag(bag).series[0]
    pm = ProcessModel.learned(load_dynamics(ck).process_coefficients(s.material))
    ref = run_filter(ContactEKF(pm, ('delta', 'v'), noise_std=initial_noise_guess(pm, ('delta', 'v')),
                                adaptive_R=True), s.t, s.f_ext, s.measured)
    col = lines[0].split(',').index('f_n')
    f_n = np.array([float(line.split(',')[col]) for line in lines[1:]])
    assert np.allclose(f_n, ref['f_n'], rtol=1e-8, atol=1e-9 * np.max(np.abs(ref['f_n'])))
    assert obs_cli.main(['run', '--bag', str(bag), '--model', str(tmp_path / 'missing.pt')]) == 2


def test_the_validation_set_shares_nothing_drawn_with_the_evaluation_set():
    """config/observer_val.yaml, where the observer's settings are chosen: other profiles, contact
    times and noise seeds, other materials outside the table; the same training materials."""
    ev, va = evalset.eval_config(), evalset.eval_config(False, 'config/observer_val.yaml')
    assert va['materials']['training'] == ev['materials']['training']
    pe, pv = evalset.build_profiles(ev), evalset.build_profiles(va)
    assert not {repr(p.forcing.profile) for p in pe} & {repr(p.forcing.profile) for p in pv}
    assert [p.t_contact for p in pe] != [p.t_contact for p in pv]
    out = lambda cfg: {(d['k'], d['c_n']) for d in cfg['materials']['outside']}    # noqa: E731
    assert out(ev) and out(va) and not out(ev) & out(va)
    ce, cv = evalset.build_cases(ev), evalset.build_cases(va)
    assert {c.material.name for c in cv if c.group == 'outside'} == \
        {d['name'] for d in va['materials']['outside']}
    assert not {tuple(c.seed) for c in ce} & {tuple(c.seed) for c in cv}


def test_the_prior_check_threshold_reaches_every_adapting_filter(tmp_path, monkeypatch):
    """observer.prior_check_sd of the evaluation config is the threshold of every filter that
    adapts (the classical EKF, both floors, the learned observer and its noise-estimating twin),
    as the node's prior_check_sd is of its one filter; the pinned true-c floor keeps the default."""
    from contact_estimator.observer import baselines as bl
    from contact_estimator.observer import evaluation
    from contact_estimator.observer.process import ProcessNoise
    (tmp_path / 'check.yaml').write_text(TINY + 'observer: {prior_check_sd: 0.5}\n')
    cfg = evalset.eval_config(False, str(tmp_path / 'check.yaml'))
    case = evalset.build_cases(cfg)[0]
    es = evalset.simulate_cases([case], cfg)[case.name]
    made, make = [], bl.observer_ekf
    monkeypatch.setattr(bl, 'observer_ekf', lambda *a, **kw: made.append(make(*a, **kw)) or made[-1])
    evaluation.run_methods(es, cfg, ProcessNoise(), lambda m: ProcessModel.lugre(m, 1.3 * m.c_n))
    assert sorted(f.check.k_sd for f in made) == [0.5] * 5 + [1.0]
    classical = made[1]         # started 30 % off (0.87-1.19 prior sd): re-centred at 0.5 sd
    assert classical.model.c_prior != es.series.material.c_n and classical.check.recentred == 1
