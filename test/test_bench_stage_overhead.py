"""bench stage_overhead (quick): one cell's stages against the floor of the rows each evaluated,
and a full-batch objective step against the floor of its rows."""
import pytest

from contact_estimator.bench import stage_overhead


def test_stage_ratios_are_each_stage_against_its_own_rows():
    out = stage_overhead.run(quick=True)
    row_us = out['bare_row_us']['median']
    assert len(out['bare_row_us']['measurements']) == 5 and row_us > 0
    assert set(out['cells']) == {'sparse'}
    cell = out['cells']['sparse']
    stages = cell['stages']
    assert set(stages) == set(stage_overhead.STAGES)
    for st in stages.values():
        assert st['net_evaluations'] > 0 and st['seconds_wall'] > 0
        assert st['floor_s'] == pytest.approx(st['net_evaluations'] * row_us * 1e-6, abs=1e-3)
        assert st['ratio_vs_floor'] == pytest.approx(st['seconds_wall'] / st['floor_s'], rel=0.02)
        # the split: the objective is timed inside the stage, above its own floor (the bare row
        # is the net alone), and the parts add up to the stage's seconds
        assert 0 < st['objective_s'] <= st['seconds_wall']
        assert st['objective_vs_floor'] == pytest.approx(st['objective_s'] / st['floor_s'], rel=0.02)
        parts = [st['objective_s'], st['rest_s']] + [st.get(k, 0.0) for k in ('optimizer_s',
                                                                            'validation_s')]
        assert sum(parts) == pytest.approx(st['seconds_wall'], rel=0.01, abs=1e-3)
        assert sum(st['share'].values()) == pytest.approx(1.0, abs=0.01)
    assert stages['stage1']['optimizer_s'] > 0 and stages['stage1']['validation_s'] > 0
    assert 'optimizer_s' not in stages['stage3']
    # the stages' rows are the cell's rows, and the stages run inside the cell's time
    assert sum(st['net_evaluations'] for st in stages.values()) == cell['net_evaluations']
    # (each figure is rounded: the sum may exceed the cell's rounded time by the rounding alone)
    assert sum(st['seconds_wall'] for st in stages.values()) <= cell['cell_wall_s'] + 0.01
    assert stages['stage3']['n_iter'] > 0 and stages['stage3']['rest_ms_per_iteration'] > 0
    d = out['lbfgs_direction']
    assert d['params'] > 0 and d['history_size'] == 50
    assert d['history_mb'] == pytest.approx(2 * 50 * d['params'] * 4 / 1e6, abs=0.1)
    # the two-loop reads the history twice: more time than one product that reads it once
    assert d['two_loop_ms'] > d['one_gemv_ms'] > 0 and d['compact_ms'] > 0
    assert d['compact_vs_two_loop'] == pytest.approx(d['compact_ms'] / d['two_loop_ms'], rel=0.01)
    # the cells ran with each schedule.stage3.direction; `cells` is the first (two_loop)
    assert out['stage3_direction'] == 'two_loop'
    assert set(out['cells_by_direction']) == {'two_loop', 'compact'}
    assert out['cells_by_direction']['two_loop'] == out['cells']
    # the floor with L-BFGS's least history traffic: two reads per iteration at one product's speed
    st3 = cell['stages']['stage3']
    assert st3['history_reads_floor_s'] == pytest.approx(
        st3['n_iter'] * 2 * d['one_gemv_ms'] * 1e-3, rel=0.01)
    assert st3['ratio_vs_floor_with_history'] < st3['ratio_vs_floor']
    assert cell['cell_floor_with_history_s'] == pytest.approx(
        cell['cell_floor_s'] + st3['history_reads_floor_s'], abs=0.02)
    compact = out['cells_by_direction']['compact']['sparse']
    c3 = compact['stages']['stage3']
    assert c3['n_iter'] > 0
    # the compact direction is timed inside the run, a part of L-BFGS's own work
    assert 'direction_s' not in st3 and 0 < c3['direction_s'] < c3['seconds_wall']
    assert 0 < c3['direction_ms_per_iteration'] < c3['own_ms_per_iteration']
    assert c3['own_ms_per_iteration'] == pytest.approx(
        (c3['seconds_wall'] - c3['objective_s']) / c3['n_iter'] * 1e3, rel=0.01)
    assert compact['net_evaluations'] > 0 and compact['cell_wall_s'] > 0
    step = out['dense_full_batch_step']
    assert step['rows'] > cell['n_train'] and step['ms'] > 0
    assert step['ratio_vs_floor'] == pytest.approx(step['ms'] / step['floor_ms'], rel=0.02)
