"""results.json of a study: reading, writing, records, and the index `Results` the report reads."""
import json
import math
import os
from collections import defaultdict
from pathlib import Path
from typing import Dict, List, Optional

import numpy as np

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


def records_of(result: dict, chash: str) -> List[dict]:
    cell = result['cell']
    base = {'cell': cell['id'], 'config_hash': chash, 'kind': cell['kind'],
            'density': cell['density'], 'noise': cell['noise'], 'scope': cell['scope'],
            'method': cell['method'], 'collocation': cell['collocation'], 'seed': cell['seed']}
    return [dict(base, material=mat, metric=metric, value=_clean(value))
            for metric, value, mat in result['records']]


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

    def variants(self, methods=('data', 'pinn', 'pinn_penalty')):
        """(method, collocation) pairs present in the records, in table order."""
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
