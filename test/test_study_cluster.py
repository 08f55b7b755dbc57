"""The study on a real multi-node Ray cluster on this machine (a head and two one-CPU raylets,
every socket on 127.0.0.1): cells run on both nodes with the embedded run's numbers, and a node
killed mid-study loses nothing (Ray reruns its cell elsewhere)."""
import json
import os
import threading

from proc_sockets import inet_sockets, off_loopback
from study_support import (
    FAST_HEALTH_CHECK,
    comparable,
    descendants,
    loopback_cluster,
    raylet_pid,
    running_cell_pids,
    state_dicts_equal,
    wait_for,
)

from contact_estimator import study


def _silent(*a):
    pass


def _finished(path):
    try:
        res = json.loads(path.read_text())
    except (OSError, ValueError):
        return []
    return [k for k, v in res['cells'].items() if v['status'] == 'ok']


def test_quick_study_on_two_nodes_matches_the_embedded_run(quick_study, tmp_path, monkeypatch):
    out = tmp_path / 'cluster'
    cfg = study.load_study_config(quick=True)
    elsewhere = tmp_path / 'elsewhere'        # the nodes and their workers start in an empty
    elsewhere.mkdir()                         # folder: a cell reads nothing relative to it
    monkeypatch.chdir(elsewhere)
    with loopback_cluster(n_workers=2) as (cluster, workers):
        summary = study.run_study(cfg, out, progress=False, figures=False, log=_silent,
                                  address=cluster.address)
        # while the cluster is up (idle workers included): every socket on loopback
        rows = inet_sockets([os.getpid()] + descendants(os.getpid()))
        assert len(rows) > 20 and off_loopback(rows) == []
        worker_ids = {w.node_id for w in workers}
    assert (summary.ok, summary.failed, summary.workers) == (19, 0, 2)  # 9 trained, 10 classical
    res = json.loads((out / 'results.json').read_text())
    used = {info['worker']['node_id'] for info in res['cells'].values()}
    assert len(used) == 2 and used == worker_ids          # both raylets ran cells, not the head
    assert 'Ray cluster 127.0.0.1:' in res['runs'][0]['executor']
    embedded = json.loads((quick_study / 'results.json').read_text())
    assert comparable(res) == comparable(embedded)         # determinism: the same numbers
    assert list(elsewhere.iterdir()) == []
    trained = [cid for cid, info in res['cells'].items() if info['cell']['kind'] != 'classical']
    assert len(trained) == 9
    for cid in trained:
        assert state_dicts_equal(out / 'cells' / f'{cid}.pt', quick_study / 'cells' / f'{cid}.pt')


def test_a_node_killed_mid_study_loses_no_cell(quick_study, tmp_path):
    """Four cells on two one-CPU nodes; once one has finished, the second node is removed (every
    process of it killed) while it trains a cell: Ray reruns that cell on the surviving node, every
    cell finishes, and what results.json held at the kill is still there."""
    out = tmp_path / 'kill'
    cfg = study.load_study_config(quick=True)
    cfg['grid'] = dict(cfg['grid'], methods=['data', 'pinn'])
    cfg['ude'] = dict(cfg['ude'], conditions=[])
    cfg['classical'] = dict(cfg['classical'], methods=[])      # trained cells only
    path = out / 'results.json'
    killed = {}
    with loopback_cluster(n_workers=2, system_config=FAST_HEALTH_CHECK) as (cluster, workers):
        victim = workers[-1]

        def busy_after_a_finished_cell():
            done = _finished(path)
            return done and running_cell_pids(victim) and done

        def kill_when_busy():
            try:
                wait_for(busy_after_a_finished_cell, timeout=300, poll=0.05,
                         what='a finished cell and a cell running on the victim node')
                killed['before'] = json.loads(path.read_text())
                killed['raylet'] = raylet_pid(victim)
                cluster.remove_node(victim, allow_graceful=False)
            except Exception as exc:  # noqa: BLE001 - reported by the assertions below
                killed['error'] = exc
        killer = threading.Thread(target=kill_when_busy, daemon=True)
        killer.start()
        summary = study.run_study(cfg, out, progress=False, make_report=False, log=_silent,
                                  address=cluster.address)
        killer.join(timeout=60)
    assert 'error' not in killed, killed
    assert not os.path.exists(f'/proc/{killed["raylet"]}')
    assert (summary.ok, summary.failed, summary.ran) == (4, 0, 4)
    res = json.loads((out / 'results.json').read_text())
    assert res['failures'] == {} and all(c['status'] == 'ok' for c in res['cells'].values())
    before = killed['before']
    assert before['cells']
    for cid, info in before['cells'].items():                  # nothing lost
        assert res['cells'][cid] == info
    assert all(r in res['records'] for r in before['records'])
    # the cell that was running on the victim finished on the surviving node
    survivors = {info['worker']['node_id'] for cid, info in res['cells'].items()
                 if cid not in before['cells']}
    assert victim.node_id not in survivors
    assert comparable(res) == comparable(json.loads((quick_study / 'results.json').read_text()),
                                         cells=set(res['cells']))
