"""bench single_material: the summary of a run and the reference-preset comparison (a second
training of ours with another preset on the same data, for the time ratio)."""
import pytest

from contact_estimator.bench import single_material as sm


def _ours(maes, le, cpu, preset='converged'):
    return {'f_n_mae': maes, 'le_baseline': le, 'cpu_s': cpu, 'preset': preset,
            'ratio_time_per_material_vs_baseline': 0.5, 'goal_met': all(le.values()),
            'stage3': {'n_iter': 10, 'stop_reason': 'x', 'rounds': 1}}


def test_summarise_counts_the_materials_and_names_the_worst_ratio():
    base = {'material_1': {'f_n_mae': 0.4}, 'material_2': {'f_n_mae': 2.0}}
    ours = _ours({'material_1': 0.44, 'material_2': 1.0}, {'material_1': False, 'material_2': True},
                 30.0)
    ours.update(time_vs_reference_preset=2.5, within_time_allowance=False)
    out = {'sparse': {'baseline_single_material': base, 'baseline_cpu_per_material_s': 9.0,
                      'ours_pinn_dense': ours,
                      'ours_pinn_dense_reference': _ours({'material_1': 0.8, 'material_2': 1.0},
                                                         {'material_1': False,
                                                          'material_2': True}, 12.0, 'paper')}}
    summ = sm.summarise(out)
    assert set(summ) == {'sparse_dense', 'sparse_dense_reference'}
    rec = summ['sparse_dense']
    assert rec['le_baseline'] == '1/2'
    assert rec['worst'] == {'material': 'material_1', 'ratio': 1.1}
    assert rec['ratios']['material_2'] == 0.5
    assert (rec['time_vs_reference_preset'], rec['within_time_allowance']) == (2.5, False)
    assert summ['sparse_dense_reference']['preset'] == 'paper'
    assert 'time_vs_reference_preset' not in summ['sparse_dense_reference']


def test_reference_preset_trains_ours_twice_on_the_same_data():
    """The same preset as reference: the same errors (deterministic training), a time ratio from
    the two process-CPU times, the allowance flag set from it."""
    out = sm.run(quick=True, densities=('dense',), collocations=('paper',),
                 reference_preset='quick')
    assert out['reference_preset'] == 'quick'
    dense = out['dense']
    ours, ref = dense['ours_pinn_paper'], dense['ours_pinn_paper_reference']
    assert ours['f_n_mae'] == ref['f_n_mae']
    assert ours['time_vs_reference_preset'] == pytest.approx(ours['cpu_s'] / ref['cpu_s'], abs=1e-3)
    assert ours['within_time_allowance'] == (ours['time_vs_reference_preset'] <= sm.TIME_ALLOWANCE)
    assert set(out['summary']) == {'dense_paper', 'dense_paper_reference'}
    assert out['summary']['dense_paper']['le_baseline'].endswith('/1')


def test_an_unknown_reference_preset_is_refused_before_any_training(capsys):
    with pytest.raises(ValueError, match="unknown training preset 'nope'"):
        sm.main(['--quick', '--reference-preset', 'nope'])


def test_summary_over_seeds_takes_medians_and_counts_the_seeds():
    def run(ours, base):
        return {'baseline_single_material': {'material_1': {'f_n_mae': base}},
                'ours_pinn_dense': {'f_n_mae': {'material_1': ours}}}
    out = {'sparse_seed0': run(0.41, 0.39), 'sparse_seed1': run(0.30, 0.50),
           'sparse_seed2': run(0.35, 0.40)}
    summ = sm.summarise_seeds(out, ('sparse',), (0, 1, 2))['sparse_dense']
    m1 = summ['materials']['material_1']
    assert (m1['ours_median'], m1['baseline_median'], m1['le_on_seeds']) == (0.35, 0.40, '2/3')
    assert m1['ratio_of_medians'] == 0.875
    assert summ['le_baseline_median'] == '1/1' and summ['seeds'] == [0, 1, 2]


def test_collocation_materials_applies_to_ours_not_the_reference():
    """--collocation-materials training: ours collocates the training materials' grids only (a
    different objective from the reference's, which keeps its own config's grids: all)."""
    out = sm.run(quick=True, densities=('sparse',), collocations=('dense',),
                 reference_preset='quick', collocation_materials='training')
    assert out['ours_collocation_materials'] == 'training'
    ours, ref = out['sparse']['ours_pinn_dense'], out['sparse']['ours_pinn_dense_reference']
    assert set(ours['f_n_mae']) == set(ref['f_n_mae'])
    assert ours['f_n_mae'] != ref['f_n_mae']


def test_stage3_direction_applies_to_ours():
    """--stage3-direction compact: our L-BFGS runs CompactLBFGS (recorded), on the same data as
    the default's, and reaches its own numbers; the baseline is untouched by it."""
    kw = dict(quick=True, densities=('sparse',), collocations=('dense',))
    out = sm.run(stage3_direction='compact', **kw)
    assert out['ours_stage3_direction'] == 'compact'
    ours = out['sparse']['ours_pinn_dense']
    assert set(ours['f_n_mae']) >= {'material_2'}
    assert all(0 < v < 50 for v in ours['f_n_mae'].values())
    assert out['summary']['sparse_dense']['stage3']['n_iter'] > 0


def test_stage3_history_size_applies_to_ours_not_the_reference():
    """--stage3-history-size: ours keeps that many curvature pairs (recorded) and so takes
    another L-BFGS trajectory than the reference, which keeps its own config's (50): on the same
    data, seed and preset the two differ; a size below 1 is refused before any training."""
    with pytest.raises(ValueError, match='schedule.stage3.history_size 0: expected an integer'):
        sm.run(quick=True, stage3_history_size=0)
    out = sm.run(quick=True, densities=('sparse',), collocations=('dense',),
                 reference_preset='quick', stage3_history_size=2)
    assert out['ours_stage3_history_size'] == 2
    ours, ref = out['sparse']['ours_pinn_dense'], out['sparse']['ours_pinn_dense_reference']
    assert set(ours['f_n_mae']) == set(ref['f_n_mae'])
    assert ours['f_n_mae'] != ref['f_n_mae']


def test_stage3_tolerance_change_applies_to_ours():
    """--stage3-tolerance-change: recorded, and a tolerance of 1 (every step a stall) ends our
    L-BFGS's first round at its first iteration, where the config's 1e-9 runs to max_iter."""
    kw = dict(quick=True, densities=('sparse',), collocations=('dense',))
    out = sm.run(stage3_tolerance_change=1.0, **kw)
    assert out['ours_stage3_tolerance_change'] == 1.0
    stage3 = out['summary']['sparse_dense']['stage3']
    assert stage3['n_iter'] <= 2 and 'below tolerance_change 1' in stage3['stop_reason']
    default = sm.run(**kw)
    assert default['ours_stage3_tolerance_change'] == 1e-9
    assert default['summary']['sparse_dense']['stage3']['n_iter'] > stage3['n_iter']


def test_overrides_apply_to_ours_not_the_reference():
    """--override schedule.stage2.collocation=paper: recorded; ours (dense collocation) runs its
    stage 2 on the training stamps, so its numbers differ from the reference's (quick preset
    without it); an unknown key is refused before any training."""
    from contact_estimator.config import ConfigKeyError, parse_overrides
    with pytest.raises(ConfigKeyError, match='no_such_key'):
        sm.run(quick=True, overrides={'schedule': {'stage2': {'no_such_key': 1}}})
    over = parse_overrides(['schedule.stage2.collocation=paper'])
    out = sm.run(quick=True, densities=('sparse',), collocations=('dense',),
                 reference_preset='quick', overrides=over)
    assert out['ours_overrides'] == over and out['ours_stage2_collocation'] == 'paper'
    ours, ref = out['sparse']['ours_pinn_dense'], out['sparse']['ours_pinn_dense_reference']
    assert set(ours['f_n_mae']) == set(ref['f_n_mae'])
    assert ours['f_n_mae'] != ref['f_n_mae']
