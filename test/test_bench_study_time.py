"""bench study_time: the committed run's CPU and wall time against its compute floor, and no
wall-time ratio when its run log covers only some of its cells (a study resumed across sessions)."""
import json

import pytest

from contact_estimator.bench.study_time import committed_run


def _results(tmp_path, logged_ok: int):
    cells = {f'c{i}': {'status': 'ok', 'net_evaluations': 1_000_000, 'cpu_s': 20.0,
                       'stage1_shared': False} for i in range(4)}
    runs = [{'ok': logged_ok, 'failed': 0, 'wall_s': 50.0, 'workers': 2, 'load': [0.1, 1.9]}]
    path = tmp_path / 'results.json'
    path.write_text(json.dumps({'cells': cells, 'runs': runs}))
    return path


def test_committed_run_against_its_floor(tmp_path):
    out = committed_run(10.0, _results(tmp_path, 4))      # 4e6 rows x 10 us = 40 s of net
    assert out['floor_shared_s'] == pytest.approx(20.0)   # over 2 workers
    assert out['ratio_cpu_vs_floor'] == pytest.approx(2.0)
    assert out['ratio_wall_vs_floor_shared'] == pytest.approx(2.5)
    assert out['ratio_wall_slots_vs_cpu'] == pytest.approx(1.25)


def test_a_run_log_of_some_cells_gives_no_wall_ratio(tmp_path):
    out = committed_run(10.0, _results(tmp_path, 1))
    assert out['ratio_cpu_vs_floor'] == pytest.approx(2.0)
    assert out['ratio_wall_vs_floor_shared'] is None and out['ratio_wall_slots_vs_cpu'] is None
    assert 'covers 1 of its 4 cells' in out['note']
