"""Benchmark: per-material accuracy of our one-model-for-all-materials PINN against a
single-material PINN of the same state net (a DeepXDE-style baseline, implemented here in torch).

The baseline (bench.single_material_baseline), one model per training material (DeepXDE's usual
recipe for one ODE system):
  net      the same state net as ours (config/training.yaml architecture.state and .fourier:
           11 Fourier features of t -> 256-256-96-64-32 swish -> 3, tanh), no material input;
           delta, v scaled by amplitude_factor * max |y_train| of that material, z by z_factor v_s
  data     that material's training rows of the same Dataset as ours (dense: ~350 observations,
           sparse: ~35), MSE / std(target) per channel
  physics  R1, R2, R3 (physics.lugre.lugre_residuals, central differences, true c_n) at every
           stamp of the material's 10 ms grid (DeepXDE's domain points, here the full grid;
           the rows before ours' loss.physics.onset_until take its onset_dt, off the grid),
           normalised like ours (R1, R3 / v scale, R2 / (k * delta scale)), weighted like ours:
           loss.physics.weight (100) x the paper's converged residual weights RESIDUAL_WEIGHTS
  schedule full-batch Adam (ADAM_LR, ADAM_STEPS), then L-BFGS with a strong-Wolfe line search
           (LBFGS_ITERS); one torch thread, seed 0 (`--seeds` for several: each its own noise
           draw, split and initialisation, with a summary over them)
Ours: train_model on all ten materials (seven trained), the default schedule, PINN with the paper
and the dense collocation, one torch thread. Reported per density and per training material:
test-split F_n MAE [N] against the noise-free ground truth (k * |delta - delta_true| on the same
test rows for both), wall and process CPU time per model and per material (ours: time / trained
materials; the ratio against the baseline is taken on CPU time, robust to a shared machine), and
whether ours is <= the baseline on every training material (`goal_met`).
With a reference preset (`--reference-preset paper`), ours is trained a second time with that
preset on the same data and seed: `time_vs_reference_preset` is our process CPU over the reference
run's (the issue's allowance: TIME_ALLOWANCE), so the cost of a preset is measured in the same run.
`summary` gives per density and collocation the materials where ours <= the baseline, the worst
ratio and the time ratios (`summarise`).
quick=True: material_2 only, short schedules, a smoke run (not for reporting).
"""
import time

import numpy as np
import torch

from contact_estimator.config import deep_update, load_config, parse_overrides
from contact_estimator.data.protocol import build_dataset
from contact_estimator.data.synthetic import synthetic_contact_data
from contact_estimator.bench.single_material_baseline import (
    ADAM_LR, ADAM_STEPS, LBFGS_ITERS, RESIDUAL_WEIGHTS, SEED, _fn_mae_single, _material_rows,
    train_single)
from contact_estimator.physics.materials import load_materials
from contact_estimator.training.config import training_config
from contact_estimator.training.stages import HISTORY_SIZE, lbfgs_class
from contact_estimator.training.trainer import train_model

NOISE = 0.01
TIME_ALLOWANCE = 2.0    # our time may grow by at most this factor over the reference preset


def _fn_mae_ours(model, ds, index):
    t, _, _ = _material_rows(ds.test, index)
    truth = ds.test.y_true[ds.test.material_index == index]
    pred = model.predict(ds.materials[index], t)
    return float(np.mean(np.abs(pred.f_n.astype(np.float64) - ds.materials[index].k * truth[:, 0])))


def _ours(ds, cfg, collocation, trained, seed=SEED):
    t0, c0 = time.perf_counter(), time.process_time()
    model = train_model(ds, 'pinn', cfg, seed=seed, collocation=collocation, progress=False)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    per = {ds.materials[i].name: round(_fn_mae_ours(model, ds, i), 4) for i in trained}
    n = len(ds.train_materials)
    h3 = model.history['stage3']
    return {'wall_s': round(wall, 2), 'cpu_s': round(cpu, 2), 'trained_materials': n,
            'stage3': {'n_iter': h3.get('n_iter'), 'stop_reason': h3.get('stop_reason'),
                       'rounds': len(h3.get('rounds', []))},
            'cpu_per_material_s': round(cpu / n, 3), 'f_n_mae': per}


def _density(data, dcfg, density, cfg, names, quick, collocations=('paper', 'dense'),
             ref_cfg=None, seed=SEED):
    ds = build_dataset(data, density, NOISE, 'interp', seed, dataset_cfg=dcfg)
    trained = [i for i, m in enumerate(ds.materials) if m.name in names]
    dt, weight = float(cfg['loss']['physics']['dt']), float(cfg['loss']['physics']['weight'])
    steps, iters = (1500, 100) if quick else (ADAM_STEPS, LBFGS_ITERS)
    base = {}
    for i in trained:
        net, wall, cpu = train_single(ds, i, cfg['architecture'], steps, iters, dt, weight, seed,
                                      _onset(cfg))
        base[ds.materials[i].name] = {'f_n_mae': round(_fn_mae_single(net, ds, i), 4),
                                      'wall_s': round(wall, 2), 'cpu_s': round(cpu, 2),
                                      'n_observations': int(np.sum(ds.train.material_index == i))}
    cpu_per = float(np.mean([b['cpu_s'] for b in base.values()]))
    out = {'baseline_single_material': base, 'baseline_cpu_per_material_s': round(cpu_per, 3)}
    every = [i for i, m in enumerate(ds.materials) if m.split == 'train']
    for coll in collocations:
        runs = {'': cfg} if ref_cfg is None else {'': cfg, '_reference': ref_cfg}
        for suffix, run_cfg in runs.items():
            ours = _ours(ds, run_cfg, coll, every, seed)
            ours['preset'] = run_cfg.get('preset')
            ratio = ours['cpu_per_material_s'] / cpu_per
            ours['ratio_time_per_material_vs_baseline'] = round(ratio, 4)
            ours['le_baseline'] = {n: ours['f_n_mae'][n] <= base[n]['f_n_mae'] for n in base}
            ours['goal_met'] = all(ours['le_baseline'].values())
            out[f'ours_pinn_{coll}{suffix}'] = ours
        if ref_cfg is not None:
            ours, ref = out[f'ours_pinn_{coll}'], out[f'ours_pinn_{coll}_reference']
            ours['time_vs_reference_preset'] = round(ours['cpu_s'] / ref['cpu_s'], 3)
            ours['within_time_allowance'] = ours['time_vs_reference_preset'] <= TIME_ALLOWANCE
    return out


def _onset(cfg: dict):
    """(onset_until, onset_dt) of ours' config: the baseline differences like ours."""
    phys = cfg['loss']['physics']
    return float(phys.get('onset_until', 0.0)), float(phys.get('onset_dt', phys['dt']))


def summarise(out: dict) -> dict:
    """Per density (and seed) and collocation of a run's output: how many training materials ours
    is <= the single-material baseline on, the worst ratio (ours / baseline F_n MAE, with its
    material), the CPU time per material against the baseline and, with a reference preset,
    against it."""
    summ = {}
    for name, runs in out.items():
        if not (isinstance(runs, dict) and 'baseline_single_material' in runs):
            continue
        base = runs['baseline_single_material']
        for key, ours in runs.items():
            if not key.startswith('ours_pinn_'):
                continue
            ratios = {n: round(ours['f_n_mae'][n] / base[n]['f_n_mae'], 3) for n in base}
            worst = max(ratios, key=ratios.get)
            rec = {'preset': ours.get('preset'),
                   'le_baseline': f"{sum(ours['le_baseline'].values())}/{len(base)}",
                   'worst': {'material': worst, 'ratio': ratios[worst]}, 'ratios': ratios,
                   'time_per_material_vs_baseline': ours['ratio_time_per_material_vs_baseline'],
                   'stage3': ours.get('stage3'), 'goal_met': ours['goal_met']}
            for extra in ('time_vs_reference_preset', 'within_time_allowance'):
                if extra in ours:
                    rec[extra] = ours[extra]
            summ[f"{name}_{key[len('ours_pinn_'):]}"] = rec
    return summ


def summarise_seeds(out: dict, densities, seeds) -> dict:
    """Over the seeds (each its own noise draw, split and initialisation for both models): per
    density, collocation and material the F_n MAE of ours and of the baseline per seed, their
    medians, and on how many seeds ours <= the baseline; `le_baseline_median`: the materials where
    ours' median <= the baseline's."""
    summ = {}
    for density in densities:
        runs = [out[f'{density}_seed{s}'] for s in seeds]
        base_names = list(runs[0]['baseline_single_material'])
        for key in (k for k in runs[0] if k.startswith('ours_pinn_')):
            per = {}
            for n in base_names:
                ours = [r[key]['f_n_mae'][n] for r in runs]
                base = [r['baseline_single_material'][n]['f_n_mae'] for r in runs]
                per[n] = {'ours': ours, 'baseline': base,
                          'ours_median': round(float(np.median(ours)), 4),
                          'baseline_median': round(float(np.median(base)), 4),
                          'le_on_seeds': f'{sum(o <= b for o, b in zip(ours, base))}/{len(seeds)}'}
                ratio = per[n]['ours_median'] / per[n]['baseline_median']
                per[n]['ratio_of_medians'] = round(ratio, 3)
            n_le = sum(v['ours_median'] <= v['baseline_median'] for v in per.values())
            summ[f"{density}_{key[len('ours_pinn_'):]}"] = {
                'seeds': list(seeds), 'le_baseline_median': f'{n_le}/{len(per)}',
                'worst_ratio_of_medians': max(v['ratio_of_medians'] for v in per.values()),
                'materials': per}
    return summ


def _record(cfg, ref_cfg, names, seeds, quick, overrides) -> dict:
    """The settings of a run, recorded at the top of its JSON."""
    return {'noise': NOISE, 'seed': seeds[0] if len(seeds) == 1 else list(seeds),
            'threads': 1, 'preset': cfg.get('preset'),
            'ours_stage3_max_iter': int(cfg['schedule']['stage3']['max_iter']),
            'ours_stage3_restarts': int(cfg['schedule']['stage3'].get('restarts', 0) or 0),
            'ours_stage3_direction': cfg['schedule']['stage3'].get('direction', 'two_loop'),
            'ours_stage3_history_size': int(cfg['schedule']['stage3'].get('history_size',
                                                                          HISTORY_SIZE)),
            'ours_stage3_tolerance_change': float(cfg['schedule']['stage3']['tolerance_change']),
            'ours_collocation_materials': cfg['loss']['physics'].get('collocation_materials',
                                                                     'all'),
            'ours_stage2_collocation': cfg['schedule']['stage2'].get('collocation'),
            'ours_overrides': overrides or {},
            'reference_preset': None if ref_cfg is None else ref_cfg.get('preset'),
            'baseline_materials': list(names),
            'baseline': {'adam_lr': ADAM_LR, 'adam_steps': 1500 if quick else ADAM_STEPS,
                         'lbfgs_iters': 100 if quick else LBFGS_ITERS,
                         'physics_weight': float(cfg['loss']['physics']['weight']),
                         'residual_weights': list(RESIDUAL_WEIGHTS),
                         'collocation': 'every grid stamp',
                         'onset_until_dt': list(_onset(cfg))}}


def run(quick: bool = False, materials=None, densities=('dense', 'sparse'),
        collocations=('paper', 'dense'), stage3_max_iter=None, preset=None,
        reference_preset=None, seeds=(SEED,), collocation_materials=None,
        stage3_direction=None, stage3_history_size=None, stage3_tolerance_change=None,
        overrides=None) -> dict:
    """`materials`: the baseline's materials (default: every training material; ours is always
    trained on all and reported on every training material); `stage3_max_iter`: our L-BFGS
    iterations (default: the training config's); `preset`: our training preset (default: the
    paper configuration; quick=True: `quick`); `reference_preset`: a second training of ours
    with that preset beside each run (e.g. 'paper'), for the time ratio, with its own config's
    collocation grids; `collocation_materials`: our dense collocation's grids ('all', the default,
    or 'training': loss.physics.collocation_materials); `stage3_direction`: our L-BFGS's
    schedule.stage3.direction (default: the config's, two_loop); `stage3_history_size`: our
    L-BFGS's curvature pairs (schedule.stage3.history_size; default: the config's, 50);
    `stage3_tolerance_change`: our L-BFGS's schedule.stage3.tolerance_change (the stall that
    ends a round; default: the config's, 1e-9); `overrides`: any other keys of our training
    config as a nested dict (parse_overrides; an unknown key fails before any training), applied
    after the flags above and recorded as `ours_overrides`;
    `seeds`: one seed (default 0): results under the density's name; several: under
    `<density>_seed<s>`, with `summary_over_seeds` (summarise_seeds)."""
    old = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        dcfg = load_config('dataset')
        mats = load_materials()
        over = {'runtime': {'threads': 1}}
        stage3 = {key: cast(value) for key, cast, value in (
            ('max_iter', int, stage3_max_iter), ('direction', str, stage3_direction),
            ('history_size', int, stage3_history_size),
            ('tolerance_change', float, stage3_tolerance_change)) if value is not None}
        if stage3:
            over['schedule'] = {'stage3': stage3}
        if collocation_materials is not None:
            over['loss'] = {'physics': {'collocation_materials': str(collocation_materials)}}
        if overrides:
            over = deep_update(over, overrides)
        cfg = training_config('quick' if quick else preset, overrides=over)
        lbfgs_class(cfg['schedule']['stage3'])      # a bad stage 3 fails before any training
        ref_cfg = None
        if reference_preset is not None:
            ref_cfg = training_config(reference_preset, overrides={'runtime': {'threads': 1}})
        if quick:
            mats = [m for m in mats if m.name in ('material_1', 'material_2', 'material_3')]
            dcfg = deep_update(dcfg, {'time': {'t_end': 2.0}})
        data = synthetic_contact_data(mats, dcfg)
        names = materials or (['material_2'] if quick else
                              [m.name for m in mats if m.split == 'train'])
        seeds = tuple(int(x) for x in seeds)
        out = _record(cfg, ref_cfg, names, seeds, quick, overrides)
        keys = []
        for seed in seeds:
            for density in densities:
                key = density if len(seeds) == 1 else f'{density}_seed{seed}'
                out[key] = _density(data, dcfg, density, cfg, names, quick, collocations, ref_cfg,
                                    seed)
                keys.append(key)
        out['goal_met'] = all(out[k][f'ours_pinn_{c}']['goal_met']
                              for k in keys for c in collocations)
        out['summary'] = summarise(out)
        if len(seeds) > 1:
            out['summary_over_seeds'] = summarise_seeds(out, densities, seeds)
        return out
    finally:
        torch.set_num_threads(old)


def main(argv=None) -> int:
    import argparse
    import json
    import sys
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument('--materials', nargs='+', default=None,
                   help='materials of the single-material baseline (default: every training one)')
    p.add_argument('--density', nargs='+', default=['dense', 'sparse'],
                   choices=['dense', 'sparse'], help='data densities (default: both)')
    p.add_argument('--collocations', nargs='+', default=['paper', 'dense'],
                   choices=['paper', 'dense'], help="our PINN's collocations (default: both)")
    p.add_argument('--stage3-max-iter', type=int, default=None, metavar='N',
                   help="our PINN's L-BFGS iterations (default: config/training.yaml's)")
    p.add_argument('--preset', default=None, metavar='NAME',
                   help="our PINN's training preset (default: config/training.yaml)")
    p.add_argument('--reference-preset', default=None, metavar='NAME',
                   help='train ours a second time with this preset (e.g. paper) and report the '
                        'time ratio against it')
    p.add_argument('--seeds', nargs='+', type=int, default=[SEED], metavar='S',
                   help='seeds (noise draw, split and initialisation of both models; default 0); '
                        'several: a summary over them')
    p.add_argument('--collocation-materials', default=None, choices=['all', 'training'],
                   help="our dense collocation's grids: every material's (all, the default) or "
                        "the training materials' only")
    p.add_argument('--stage3-direction', default=None, choices=['two_loop', 'compact'],
                   help="our L-BFGS's direction form (schedule.stage3.direction; default: the "
                        "config's, two_loop)")
    p.add_argument('--stage3-history-size', type=int, default=None, metavar='M',
                   help="our L-BFGS's curvature pairs (schedule.stage3.history_size; default: "
                        "the config's, 50)")
    p.add_argument('--stage3-tolerance-change', type=float, default=None, metavar='X',
                   help="our L-BFGS's stall tolerance that ends a round (schedule.stage3."
                        "tolerance_change; default: the config's, 1e-9)")
    p.add_argument('--override', action='append', default=[], metavar='KEY=VALUE',
                   help="any key of our training config, e.g. schedule.stage2.collocation=paper "
                        "(repeatable; recorded as ours_overrides)")
    p.add_argument('--quick', action='store_true', help='a smoke run (short schedules)')
    args = p.parse_args(argv)
    overrides = parse_overrides(args.override)
    if args.reference_preset is not None:
        training_config(args.reference_preset)     # an unknown preset fails before any training
    json.dump(run(args.quick, args.materials, tuple(args.density), tuple(args.collocations),
                  args.stage3_max_iter, args.preset, args.reference_preset, tuple(args.seeds),
                  args.collocation_materials, args.stage3_direction, args.stage3_history_size,
                  args.stage3_tolerance_change, overrides),
              sys.stdout, indent=1)
    print()
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
