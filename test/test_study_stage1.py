"""The shared stage 1: one stage-1 training per (density, noise, scope, seed), continued by every
cell of the group on Ray, with the numbers of cells that train their own; pinn_hard cells derived
from their PINN cell with the numbers of one trained; a stage 1 that fails fails its group only."""
import json

import yaml
from study_support import comparable, state_dicts_equal

from contact_estimator import study
from contact_estimator.study.cell_task import group_key
from contact_estimator.study.executor import make_executor
from contact_estimator.study.run_log import stage1_sharing
from contact_estimator.study.runner import make_payload, plan_study


def _silent(*a):
    pass


def test_the_quick_study_trains_each_stage1_once_for_its_group(quick_study):
    results = json.loads((quick_study / 'results.json').read_text())
    cells = [c for c in results['cells'].values() if c['status'] == 'ok' and
             c['cell']['kind'] != 'classical' and not c.get('derived_from')]   # no stage 1 of their own
    assert cells and all(c['stage1_shared'] for c in cells)
    groups = {c['stage1_group'] for c in cells}
    assert groups == {group_key(c['cell']) for c in cells} and len(groups) == 2   # interp, extrap
    for g in groups:            # every cell of a group continued from the same stage 1
        assert len({c['stage1_s'] for c in cells if c['stage1_group'] == g}) == 1
    # every pinn_hard cell is derived from the PINN cell of its group and collocation (not trained)
    derived = {i: c['derived_from'] for i, c in results['cells'].items() if c.get('derived_from')}
    hard = {i: c['cell'] for i, c in results['cells'].items() if c['cell']['method'] == 'pinn_hard'}
    assert hard and sorted(derived) == sorted(hard)
    for i, h in hard.items():
        pinn = results['cells'][derived[i]]['cell']
        assert pinn['method'] == 'pinn' and group_key(pinn) == group_key(h)
        assert pinn['collocation'] == h['collocation']
        # in the PINN's own task (the same worker process), not queued behind the other cells
        assert results['cells'][i]['worker'] == results['cells'][derived[i]]['worker']
    s1 = stage1_sharing(results)
    assert not any(results['cells'][i]['stage1_shared'] or results['cells'][i]['net_evaluations']
                   for i in derived)
    assert (s1['trainings'], s1['cells']) == (2, len(cells))
    assert s1['seconds'] < s1['unshared_seconds']
    report = (quick_study / 'report.md').read_text()
    assert 'stage-1 trainings for' in report
    assert f'{len(derived)} pinn_hard cells derived from the PINN cell' in report


def test_shared_stage1_gives_the_numbers_of_cells_that_train_their_own(quick_study, tmp_path):
    """Two cells of the quick study's interp group, each training its own stage 1 (--no-share-
    stage1), pinn_hard without its PINN so trained, not derived: the same records and the same
    weights as the shared run (whose pinn_hard is derived from its PINN)."""
    cfg_path = tmp_path / 'two.yaml'
    cfg_path.write_text(yaml.safe_dump({'extends': 'study.quick', 'ude': {'conditions': []},
                                        'classical': {'methods': []},
                                        'grid': {'methods': ['data', 'pinn_hard'],
                                                 'scopes': ['interp']}}))
    out = tmp_path / 'own'
    assert study.main(['--config', str(cfg_path), '--no-share-stage1', '--workers', '2',
                       '--no-progress', '--no-figures', '--out', str(out)]) == 0
    own = json.loads((out / 'results.json').read_text())
    shared = json.loads((quick_study / 'results.json').read_text())
    ids = sorted(own['cells'])
    assert len(ids) == 2 and not any(own['cells'][i]['stage1_shared'] for i in ids)
    assert not any(own['cells'][i].get('derived_from') for i in ids)
    assert any(shared['cells'][i].get('derived_from') for i in ids)
    assert comparable(own, ids) == comparable(shared, ids)
    for i in ids:
        assert state_dicts_equal(out / 'cells' / f'{i}.pt', quick_study / 'cells' / f'{i}.pt')


def test_a_failed_stage1_fails_its_group_and_the_rest_goes_on(tmp_path):
    cfg = study.load_study_config(quick=True)
    cfg['grid'].update(methods=['data'], scopes=['interp'])
    cfg['ude']['conditions'] = []
    plan = plan_study(cfg, tmp_path, _silent)
    good = plan.cells[0]
    bad = [dict(good, density='bogus', method=m, id=f'bogus_{m}') for m in ('data', 'pinn')]
    with make_executor(workers=2) as executor:
        outcomes = {o.cell_id: o for o in executor.map(make_payload(plan, 'cpu'), [good] + bad)}
    assert outcomes[good['id']].ok
    for cell in bad:
        o = outcomes[cell['id']]
        assert o.status == 'failed'
        assert o.error.startswith(f'stage 1 of group {group_key(cell)} failed: ValueError')
        assert 'bogus' in o.error


def test_a_resumed_study_derives_pinn_hard_from_the_pinn_cell_of_an_earlier_run(quick_study, tmp_path):
    """The PINN cell done in a first run, pinn_hard added to the grid and the study resumed in the
    same folder: the pinn_hard cell is derived from the PINN's checkpoint on disk, with the records
    and weights of the quick study's (trained in the same run as its PINN)."""
    out = tmp_path / 'resumed'
    for methods in (['pinn'], ['pinn', 'pinn_hard']):
        cfg_path = tmp_path / f'{len(methods)}.yaml'
        cfg_path.write_text(yaml.safe_dump({'extends': 'study.quick', 'ude': {'conditions': []},
                                            'classical': {'methods': []},
                                            'grid': {'methods': methods, 'scopes': ['interp']}}))
        assert study.main(['--config', str(cfg_path), '--workers', '2', '--no-progress',
                           '--no-figures', '--out', str(out)]) == 0
    res = json.loads((out / 'results.json').read_text())
    shared = json.loads((quick_study / 'results.json').read_text())
    (hard,) = [i for i, c in res['cells'].items() if c['cell']['method'] == 'pinn_hard']
    (pinn,) = [i for i, c in res['cells'].items() if c['cell']['method'] == 'pinn']
    assert res['cells'][hard]['derived_from'] == pinn and len(res['runs']) == 2
    assert comparable(res, [hard, pinn]) == comparable(shared, [hard, pinn])
    assert state_dicts_equal(out / 'cells' / f'{hard}.pt', quick_study / 'cells' / f'{hard}.pt')
