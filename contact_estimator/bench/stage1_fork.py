"""Benchmark: study time saved by training stage 1 once per (condition, seed) and forking it.

Stage 1 (data only) is the same for every method and collocation of one (dataset, config, seed)
(training.train_stage1 -> Stage1Result; train_model(..., stage1=result) is bit-identical to the
unforked path). Measured here, per density (sigma 0.01, interp, seed 0, the default schedule, one
torch thread, process CPU seconds): stage 1 once, then every (method, collocation) of the study's
cell mix continued from it; PINN [paper] is also trained unforked, checked bit-identical and timed.
The study-wide saving uses the cells of config/study.yaml (study.cells.expand_cells):
    unforked = sum over cells of (stage1[density] + rest[density, method, collocation])
    forked   = sum over (condition, seed) of stage1[density] + sum over cells of rest[...]
with the interp measurements standing in for extrap (fewer rows in both parts alike).
quick=True: 4 materials, 2 s, the `quick` preset (a smoke run).
"""
import time

import numpy as np

from contact_estimator.config import deep_update, load_config
from contact_estimator.data.protocol import build_dataset
from contact_estimator.data.synthetic import synthetic_contact_data
from contact_estimator.physics.materials import load_materials
from contact_estimator.study.cells import expand_cells, load_study_config
from contact_estimator.training.config import PHYSICS_METHODS, training_config
from contact_estimator.training.trainer import train_model, train_stage1


def _cpu(fn):
    c0, t0 = time.process_time(), time.perf_counter()
    out = fn()
    return out, time.process_time() - c0, time.perf_counter() - t0


def _variants(study_cfg):
    """(method, collocation) of the study's cell mix, plus pinn_hard and the UDE."""
    grid = study_cfg['grid']
    methods = list(dict.fromkeys(list(grid['methods']) + ['pinn_hard']))
    out = []
    for m in methods:
        for coll in (grid.get('collocation') or ['paper']) if m in PHYSICS_METHODS else ['paper']:
            out.append((m, coll))
    out += [('ude', c) for c in (study_cfg.get('ude') or {}).get('collocation') or ['paper']]
    return out


def _density(data, dcfg, density, cfg, variants):
    ds = build_dataset(data, density, 0.01, 'interp', 0, dataset_cfg=dcfg)
    s1, s1_cpu, _ = _cpu(lambda: train_stage1(ds, cfg, 0, progress=False))
    rest = {}
    forked_pinn = None
    for method, coll in variants:
        model, cpu, _ = _cpu(lambda: train_model(ds, method, cfg, seed=0, collocation=coll,
                                                 progress=False, stage1=s1))
        rest[f'{method}/{coll}'] = round(cpu, 3)
        if (method, coll) == ('pinn', 'paper'):
            forked_pinn = model
    plain, plain_cpu, _ = _cpu(lambda: train_model(ds, 'pinn', cfg, seed=0, collocation='paper',
                                                   progress=False))
    t = np.linspace(0.0, float(ds.collocation.t.max()), 101)
    identical = all(np.array_equal(plain.predict(m, t).state(), forked_pinn.predict(m, t).state())
                    for m in ds.materials)
    return {'n_train': len(ds.train), 'stage1_cpu_s': round(s1_cpu, 3), 'rest_cpu_s': rest,
            'pinn_paper_unforked_cpu_s': round(plain_cpu, 3),
            'pinn_paper_forked_total_cpu_s': round(s1_cpu + rest.get('pinn/paper', 0.0), 3),
            'bit_identical': bool(identical)}


def _study_saving(study_cfg, per_density):
    cells = expand_cells(study_cfg)
    unforked = forked = 0.0
    conditions = set()
    for c in cells:
        if c['kind'] == 'classical':        # no training (study.classical)
            continue
        d = per_density[c['density']]
        coll = c['collocation'] if c['collocation'] != 'none' else 'paper'
        rest = d['rest_cpu_s'].get(f"{c['method']}/{coll}")
        if rest is None:
            raise ValueError(f"no measurement for {c['method']}/{coll}")
        unforked += d['stage1_cpu_s'] + rest
        forked += rest
        key = (c['density'], c['noise'], c['scope'], c['seed'])
        if key not in conditions:
            conditions.add(key)
            forked += d['stage1_cpu_s']
    return {'cells': len(cells), 'stage1_runs_unforked': len(cells),
            'stage1_runs_forked': len(conditions), 'unforked_cpu_s': round(unforked, 1),
            'forked_cpu_s': round(forked, 1), 'saved_cpu_s': round(unforked - forked, 1),
            'saved_pct': round(100.0 * (unforked - forked) / unforked, 2)}


def run(quick: bool = False) -> dict:
    study_cfg = load_study_config()
    dcfg = load_config('dataset')
    mats = load_materials()
    cfg = training_config('quick' if quick else None, overrides={'runtime': {'threads': 1}})
    if quick:
        mats = [m for m in mats if m.name in ('material_1', 'material_4', 'material_7', 'material_3')]
        dcfg = deep_update(dcfg, {'time': {'t_end': 2.0}})
    data = synthetic_contact_data(mats, dcfg)
    variants = _variants(study_cfg)
    out = {'preset': cfg.get('preset'), 'threads': 1, 'variants': [f'{m}/{c}' for m, c in variants]}
    per = {d: _density(data, dcfg, d, cfg, variants) for d in ('dense', 'sparse')}
    out.update(per)
    out['study'] = _study_saving(study_cfg, per)
    out['goal_met'] = all(p['bit_identical'] for p in per.values())
    return out
