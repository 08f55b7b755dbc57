"""Benchmark: does every model fit on every seed under one default schedule (issue 11 item 2)?

The study's fit diagnostic (study.verdicts.diagnostics): a model did not fit when its
interpolation test nMAE delta (per material MAE / std of the true delta, averaged over the
training materials) is above 0.5. Measured here per schedule candidate, density, method,
collocation and seed on the study's ground truth (noise-free synthetic data of
config/materials.yaml, sigma 0.01, interp), one torch thread, stage 1 trained once per
(candidate, density, seed) and forked for the methods (training.train_stage1; bit-identical to
the unforked path). Besides the fit count it reports the dense-data gain the study's verdict 1
uses: 1 - median_seeds(MAE delta PINN [paper]) / median_seeds(MAE delta data-only).

Candidates (CANDIDATES, overrides of config/training.yaml): `before` is the schedule of the
first study (paper stage-1 lr 1e-4, L-BFGS 300 iterations); `default` is config/training.yaml as
it is. A run appends one JSON line per model to a .jsonl file (resumable, two processes may
share the machine's cores); `summary(records)` gives the per-seed tables and gains.

    python -m contact_estimator.bench.fit_schedule --candidates before default \
        --density sparse --methods pinn --collocations paper --seeds 1 2 --out FILE.jsonl
    python -m contact_estimator.bench.fit_schedule --summary FILE.jsonl [...] > docs/bench/X.json

quick=True (bench runner): 4 materials, 2 s, the `quick` preset, seed 0 (a smoke run).
"""
import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

from contact_estimator.config import deep_update, load_config
from contact_estimator.data.protocol import build_dataset
from contact_estimator.data.synthetic import synthetic_contact_data
from contact_estimator.physics.materials import load_materials
from contact_estimator.training.config import PHYSICS_METHODS, training_config
from contact_estimator.training.trainer import train_model, train_stage1

FIT_THRESHOLD = 0.5          # study.verdicts.diagnostics
NOISE = 0.01
METHODS = ('data', 'pinn', 'pinn_penalty', 'pinn_hard', 'ude')
BEFORE = {'schedule': {'stage1': {'lr': 1.0e-4, 'patience': 150},
                       'stage2': {'physics_warmup': 0},
                       'stage3': {'max_iter': 300, 'line_search': 'strong_wolfe'}}}
CANDIDATES = {
    'before': BEFORE,
    'default': {},
    'lr1e-3': deep_update(BEFORE, {'schedule': {'stage1': {'lr': 1.0e-3}}}),
    'lr1e-3_lbfgs1000': deep_update(BEFORE, {'schedule': {'stage1': {'lr': 1.0e-3},
                                                          'stage3': {'max_iter': 1000}}}),
    'no_stage1_stop': deep_update(BEFORE, {'schedule': {'stage1': {'patience': 0}}}),
    'warmup200': deep_update(BEFORE, {'schedule': {'stage2': {'physics_warmup': 200}}}),
    'weight10': deep_update(BEFORE, {'loss': {'physics': {'weight': 10.0}}}),
    'lbfgs_no_line_search': deep_update(BEFORE, {'schedule': {'stage3': {'line_search': None}}}),
}


def ground_truth(quick: bool = False):
    dcfg = load_config('dataset')
    mats = load_materials()
    if quick:
        mats = [m for m in mats if m.name in ('material_1', 'material_4', 'material_7', 'material_3')]
        dcfg = deep_update(dcfg, {'time': {'t_end': 2.0}})
    return synthetic_contact_data(mats, dcfg, noise_sigma=0.0), dcfg


def test_metrics(model, ds) -> dict:
    """Test-split nMAE delta (the study's per-material mean), pooled MAE delta and F_n [N]."""
    coll, test = ds.collocation, ds.test
    nmae, err_d, err_fn, per_fn = [], [], [], {}
    for i, mat in enumerate(ds.materials):
        sel = test.material_index == i
        if not np.any(sel):
            continue
        truth = test.y_true[sel, 0].astype(np.float64)
        pred = model.predict(mat, test.t[sel])
        d = np.abs(np.asarray(pred.delta, dtype=np.float64) - truth)
        scale = float(np.std(coll.y_true[coll.material_index == i, 0]))
        nmae.append(float(np.mean(d)) / scale)
        err_d.append(d)
        err_fn.append(np.abs(np.asarray(pred.f_n, dtype=np.float64) - mat.k * truth))
        per_fn[mat.name] = round(float(np.mean(err_fn[-1])), 4)
    return {'nmae_delta': float(np.mean(nmae)), 'mae_delta': float(np.mean(np.concatenate(err_d))),
            'mae_f_n': float(np.mean(np.concatenate(err_fn))), 'mae_f_n_per_material': per_fn}


def _record(model, ds, base: dict, seconds: float) -> dict:
    h = model.history
    s1, s3 = h.get('stage1', {}), h.get('stage3', {})
    m = test_metrics(model, ds)
    rec = dict(base, mae_f_n_per_material=m.pop('mae_f_n_per_material'),
               **{k: round(v, 6) for k, v in m.items()})
    rec.update(fits=rec['nmae_delta'] <= FIT_THRESHOLD, seconds=round(seconds, 2),
               stage1_best_epoch=s1.get('best_epoch'), stage1_stopped_early=s1.get('stopped_early'),
               lbfgs_stop=s3.get('stop_reason'), lbfgs_iters=s3.get('n_iter'))
    return rec


def measure(candidate: str, density: str, seed: int, variants, data, dcfg, quick=False):
    """One JSON-able record per (method, collocation) of `variants`; stage 1 shared."""
    cfg = training_config('quick' if quick else None,
                          overrides=deep_update({'runtime': {'threads': 1}}, CANDIDATES[candidate]))
    ds = build_dataset(data, density, NOISE, 'interp', seed, dataset_cfg=dcfg)
    t0 = time.process_time()
    s1 = train_stage1(ds, cfg, seed, progress=False)
    s1_s = time.process_time() - t0
    for method, coll in variants:
        t0 = time.process_time()
        model = train_model(ds, method, cfg, seed=seed, collocation=coll, progress=False, stage1=s1)
        base = {'candidate': candidate, 'density': density, 'seed': int(seed), 'method': method,
                'collocation': coll, 'stage1_s': round(s1_s, 2)}
        yield _record(model, ds, base, time.process_time() - t0)


def variants_of(methods, collocations):
    return [(m, c) for m in methods for c in (collocations if m in PHYSICS_METHODS else ['paper'])]


def summary(records) -> dict:
    """Per candidate and density: per-seed nMAE delta of every (method, collocation), cells that
    did not fit, and the dense-data gain of PINN [paper] over data-only (seed medians)."""
    out = {}
    for r in records:
        c = out.setdefault(r['candidate'], {}).setdefault(r['density'], {'per_seed': {},
                                                                          'not_fit': []})
        key = f"{r['method']}/{r['collocation']}"
        c['per_seed'].setdefault(key, {})[str(r['seed'])] = {
            k: r[k] for k in ('nmae_delta', 'mae_delta', 'mae_f_n', 'seconds', 'stage1_best_epoch',
                              'lbfgs_stop')}
        if not r['fits']:
            c['not_fit'].append(f"{key} seed {r['seed']} ({r['nmae_delta']:.3g})")
    for cand in out.values():
        for dens in cand.values():
            ps = dens['per_seed']
            dens['cells'] = sum(len(v) for v in ps.values())
            if 'data/paper' in ps and 'pinn/paper' in ps:
                seeds = sorted(set(ps['data/paper']) & set(ps['pinn/paper']))
                md = float(np.median([ps['data/paper'][s]['mae_delta'] for s in seeds]))
                mp = float(np.median([ps['pinn/paper'][s]['mae_delta'] for s in seeds]))
                dens['pinn_gain_mae_delta_pct'] = round(100.0 * (1.0 - mp / md), 1)
                dens['gain_seeds'] = seeds
    return out


def before_after(summ: dict, before: str = 'before', after: str = 'default') -> dict:
    """{density: {method/collocation: {seed: [nMAE delta before, after]}}} where both exist,
    and the dense/sparse PINN gains of both candidates."""
    out = {}
    for dens, a in summ.get(after, {}).items():
        b = summ.get(before, {}).get(dens, {})
        rows = {}
        for key, seeds in a['per_seed'].items():
            rows[key] = {sd: [b.get('per_seed', {}).get(key, {}).get(sd, {}).get('nmae_delta'),
                              v['nmae_delta']] for sd, v in sorted(seeds.items())}
        out[dens] = {'nmae_delta_before_after': rows,
                     'not_fit_before': b.get('not_fit'), 'not_fit_after': a['not_fit'],
                     'pinn_gain_pct_before_after': [b.get('pinn_gain_mae_delta_pct'),
                                                    a.get('pinn_gain_mae_delta_pct')],
                     'gain_seeds_before_after': [b.get('gain_seeds'), a.get('gain_seeds')]}
    return out


def study_records(path, candidate: str = 'before', noise: float = NOISE):
    """Fit records of a committed study's results.json (interp, `noise`), as `candidate`: the
    first study ran the `before` schedule with the same code path (its sparse PINN [paper] seeds
    1, 2 re-measured here are bit-identical: nMAE delta 0.774559, 0.820212)."""
    res = json.loads(Path(path).read_text())
    cells = {}
    for r in res['records']:
        if r['material'] is None and r['noise'] == noise and r['scope'] == 'interp' \
                and r['metric'] in ('nmae_delta', 'mae_delta', 'mae_f_n'):
            coll = 'paper' if r['collocation'] == 'none' else r['collocation']
            key = (r['density'], r['method'], coll, int(r['seed']))
            cells.setdefault(key, {})[r['metric']] = r['value']
    for (density, method, coll, seed), m in sorted(cells.items()):
        yield {'candidate': candidate, 'density': density, 'seed': seed, 'method': method,
               'collocation': coll, 'source': str(path), 'fits': m['nmae_delta'] <= FIT_THRESHOLD,
               'seconds': None, 'stage1_best_epoch': None, 'lbfgs_stop': None,
               **{k: round(v, 6) for k, v in m.items()}}


def run(quick: bool = False) -> dict:
    """The bench runner's smoke run: `default` on seed 0, every method (both collocations)."""
    data, dcfg = ground_truth(quick)
    recs = [r for d in ('dense', 'sparse')
            for r in measure('default', d, 0, variants_of(METHODS, ('paper', 'dense')), data, dcfg,
                             quick)]
    res = summary(recs)
    res['goal_met'] = not any(d['not_fit'] for c in res.values() for d in c.values())
    return res


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument('--candidates', nargs='+', default=['default'], choices=sorted(CANDIDATES),
                   help='schedule candidates to train (default: %(default)s)')
    p.add_argument('--density', nargs='+', default=['sparse'], choices=['dense', 'sparse'],
                   help='data densities (default: %(default)s)')
    p.add_argument('--methods', nargs='+', default=list(METHODS), choices=METHODS,
                   help='model kinds (default: all)')
    p.add_argument('--collocations', nargs='+', default=['paper', 'dense'],
                   choices=['paper', 'dense'], help='collocations of the physics methods')
    p.add_argument('--seeds', nargs='+', type=int, default=[0, 1, 2, 3, 4], help='seeds')
    p.add_argument('--out', help='.jsonl file the records are appended to')
    p.add_argument('--summary', nargs='+', metavar='JSONL',
                   help='print the summary of these record files and exit')
    p.add_argument('--study', default=None, metavar='RESULTS_JSON',
                   help='with --summary: add the `before` records of this study results.json '
                        '(where a .jsonl has no record of the same cell)')
    args = p.parse_args(argv)
    if args.summary:
        recs = [json.loads(line) for f in args.summary for line in Path(f).read_text().splitlines()
                if line.strip()]
        have = {(r['candidate'], r['density'], r['method'], r['collocation'], r['seed'])
                for r in recs}
        if args.study:
            recs += [r for r in study_records(args.study) if (r['candidate'], r['density'],
                     r['method'], r['collocation'], r['seed']) not in have]
        summ = summary(recs)
        print(json.dumps({'before_after': before_after(summ), 'candidates': summ}, indent=1))
        return 0
    data, dcfg = ground_truth()
    for cand in args.candidates:
        for dens in args.density:
            for seed in args.seeds:
                for rec in measure(cand, dens, seed, variants_of(args.methods, args.collocations),
                                   data, dcfg):
                    line = json.dumps(rec)
                    print(line, flush=True)
                    if args.out:
                        with open(args.out, 'a') as fh:
                            fh.write(line + '\n')
    return 0


if __name__ == '__main__':
    sys.exit(main())
