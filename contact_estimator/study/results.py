"""results.json of a study: reading, writing, records, and the index `Results` the report reads."""
import json
import math
import os
import time
from collections import defaultdict
from pathlib import Path
from typing import Dict, List, Optional

import numpy as np

from contact_estimator.study.cells import cell_code_hash
from contact_estimator.study.format import LEARNED
from contact_estimator.study.metrics import mean_std

SCHEMA = 'contact_estimator.study/1'


# ----------------------------------------------------------------------------- results.json
def load_results(path: Path) -> Optional[dict]:
    if not path.exists():
        return None
    try:
        return json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise ValueError(f'{path} is not valid JSON ({exc}); move it away to start afresh') from exc


def write_results(path: Path, results: dict) -> None:
    tmp = path.with_suffix('.json.tmp')
    tmp.write_text(json.dumps(results, indent=1, default=json_default))
    os.replace(tmp, path)


def json_default(o):
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    return str(o)


def _clean(value):
    return None if value is None or not math.isfinite(value) else value


def records_of(outcome, chash: str) -> List[dict]:
    """results.json records of a cell outcome (study.cell_task.CellOutcome)."""
    cell = outcome.cell
    base = {'cell': cell['id'], 'config_hash': chash, 'kind': cell['kind'],
            'density': cell['density'], 'noise': cell['noise'], 'scope': cell['scope'],
            'method': cell['method'], 'collocation': cell['collocation'], 'seed': cell['seed']}
    return [dict(base, material=mat, metric=metric, value=_clean(value))
            for metric, value, mat in outcome.records]


def write_bytes(path: Path, data: bytes) -> None:
    tmp = path.with_name(path.name + '.tmp')
    tmp.write_bytes(data)
    os.replace(tmp, path)


class CellStore:
    """Writes each finished cell where the head keeps the study: its records and entry into
    results.json (rewritten at once: an interrupted study keeps every finished cell), its figure
    arrays to cells/<id>.npz and its trained model to cells/<id>.pt. A cell computed by a worker
    with other code or versions than the head (`head` identity) is refused as failed."""

    def __init__(self, out_dir: Path, results: dict, chash: str, head: dict, log=print):
        self.out_dir, self.results, self.chash, self.head, self.log = out_dir, results, chash, head, log
        self.path = out_dir / 'results.json'
        self.commit = (results.get('versions') or {}).get('git_commit')
        self.n_ok = self.n_failed = 0

    def record(self, outcome) -> None:
        from contact_estimator.study.cell_task import failed_outcome, identity_mismatch
        if outcome.ok:
            mismatch = identity_mismatch(outcome.where, self.head)
            if mismatch:
                outcome = failed_outcome(outcome.cell, mismatch, outcome.wall_s, '', outcome.where)
        cid = outcome.cell_id
        self.results['records'] = [r for r in self.results['records'] if r['cell'] != cid]
        if outcome.ok:
            self._store_ok(outcome)
        else:
            self._store_failed(outcome)
        write_results(self.path, self.results)

    def _worker(self, outcome) -> dict:
        return {k: outcome.where.get(k) for k in ('host', 'node_id', 'pid')}

    def _store_ok(self, outcome) -> None:
        cid = outcome.cell_id
        self.n_ok += 1
        self.results['records'].extend(records_of(outcome, self.chash))
        cells_dir = self.out_dir / 'cells'
        if outcome.arrays:
            np.savez_compressed(cells_dir / f'{cid}.npz', **outcome.arrays)
        entry = {'status': 'ok', 'wall_s': round(outcome.wall_s, 3),
                 'finished': time.strftime('%Y-%m-%dT%H:%M:%S'), 'git_commit': self.commit,
                 'code_hash': outcome.where.get('code_hash'),
                 # the code of its kind (head side: the worker's code_hash equals the head's)
                 'cell_code_hash': cell_code_hash(outcome.cell),
                 'cell': {k: v for k, v in outcome.cell.items() if k != 'id'}, **outcome.info,
                 'worker': self._worker(outcome)}
        if outcome.checkpoint is not None:
            write_bytes(cells_dir / f'{cid}.pt', outcome.checkpoint)
            entry['checkpoint'] = f'cells/{cid}.pt'
        self.results['cells'][cid] = entry
        self.results['failures'].pop(cid, None)

    def _store_failed(self, outcome) -> None:
        cid = outcome.cell_id
        self.n_failed += 1
        self.results['failures'][cid] = outcome.error
        self.results['cells'][cid] = {'status': 'failed', 'wall_s': round(outcome.wall_s, 3),
                                      'error': outcome.error, 'worker': self._worker(outcome)}
        self.log(f'study: cell {cid} FAILED: {outcome.error}\n{outcome.traceback}')


# ----------------------------------------------------------------------------- aggregation
class Results:
    """Index of results.json records by (condition, method, collocation, metric, material)."""

    def __init__(self, results: dict):
        self.raw = results
        self.cfg = results.get('config') or {}
        chash = results.get('config_hash')
        self.index = defaultdict(dict)
        for r in results.get('records', []):
            if chash is not None and r.get('config_hash') != chash:
                continue
            key = (r['density'], float(r['noise']), r['scope'], r['method'], r['collocation'],
                   r['metric'], r.get('material'))
            self.index[key][int(r['seed'])] = (float('nan') if r['value'] is None
                                                else float(r['value']))
        self.conditions = sorted({(k[0], k[1], k[2]) for k in self.index},
                                 key=lambda c: (order_index(c[2], ('interp', 'extrap')),
                                                order_index(c[0], ('dense', 'sparse')), c[1]))
        self.seeds = sorted({s for v in self.index.values() for s in v})

    def values(self, cond, method, coll, metric, material=None) -> Dict[int, float]:
        return self.index.get((cond[0], float(cond[1]), cond[2], method, coll, metric, material), {})

    def ms(self, cond, method, coll, metric, material=None, scale=1.0):
        vals = self.values(cond, method, coll, metric, material)
        m, s, n = mean_std([v * scale for v in vals.values()])
        return m, s, n

    def has(self, cond, method, coll) -> bool:
        return bool(self.values(cond, method, coll, 'mae_delta'))

    def variants(self, methods=LEARNED):
        """(method, collocation) pairs of `methods` present in the records, in table order."""
        present = {(k[3], k[4]) for k in self.index}
        out = []
        for m in methods:
            for c in ('none', 'paper', 'dense'):
                if (m, c) in present:
                    out.append((m, c))
        return out

    def paired(self, cond, a, b, metric, fn, material=None):
        """mean ± std over seeds of fn(value_a, value_b) for seeds present in both variants."""
        va, vb = self.values(cond, *a, metric, material), self.values(cond, *b, metric, material)
        vals = [fn(va[s], vb[s]) for s in sorted(set(va) & set(vb))]
        return mean_std(vals)


def order_index(value, order):
    return order.index(value) if value in order else len(order)


def physics_gain(R: Results, cond, variant, metric='mae_delta'):
    """Relative δ-MAE reduction of `variant` against data-only (per seed, mean ± std)."""
    return R.paired(cond, ('data', 'none'), variant, metric,
                    lambda a, b: (a - b) / a if a else float('nan'))


def zero_shot_names(R: Results) -> List[str]:
    mats = R.cfg.get('materials') or []
    names = [m['name'] for m in mats if m.get('split') == 'zero_shot']
    if names:
        return names
    return sorted({k[6] for k in R.index if k[5] == 'zs_mae_delta' and k[6]})


def ude_conditions(R: Results):
    return [(c, coll) for c in R.conditions for coll in ('paper', 'dense')
            if R.values(c, 'ude', coll, 'mae_delta')]


def material_rows(R: Results):
    mats = R.cfg.get('materials') or []
    return [(m['name'], m.get('c_n'), m.get('split')) for m in mats]
