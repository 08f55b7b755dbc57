"""`contact-estimator observer`: the online observer offline.

    contact-estimator observer eval [--quick] [--out docs/results/observer] [--readme README.md]
        the held-out evaluation (config/observer_eval.yaml): every method on every case, the
        Markdown table with the targets (PASS/FAIL), PNG plots, rows.json and summary.json.
        Models not given on the command line are trained first with the trainer command (run as
        a subprocess: this layer does not import the training code) and cached under --models.
    contact-estimator observer eval --report-only [--config ...] [--out ...] [--readme ...]
        the same tables and verdicts again from that run's rows.json (after a change of the
        targets; nothing is trained or simulated).
    contact-estimator observer run --bag BAG --model MODEL.pt [--out estimates.csv]
        the learned observer on every material stream of a contact bag (recorded measured_state
        + applied_force); prints the F_n / F_t MAE against the ground truth when the bag has it.
"""
import argparse
import json
import logging
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

LOG = logging.getLogger('observer')
EXIT_BAD_INPUT = 2
WORLD_FLAGS = {'none': 'lugre_model', 'quadratic': 'quadratic_model', 'hunt_crossley': 'hunt_crossley_model'}


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest='action', required=True)
    ev = sub.add_parser('eval', help='evaluate the observer and the baselines on the held-out set')
    ev.add_argument('--quick', action='store_true', help='the quick variant (a smoke run)')
    ev.add_argument('--config', default=None, help='evaluation config (default config/observer_eval.yaml)')
    ev.add_argument('--out', default='docs/results/observer', help='output folder (%(default)s)')
    ev.add_argument('--models', default='out/observer/models',
                    help='where trained models are cached (%(default)s)')
    for world, flag in WORLD_FLAGS.items():
        ev.add_argument(f'--{flag.replace("_", "-")}', default=None, metavar='PT',
                        help=f'dynamics checkpoint for the {world!r} data world (default: train/cache)')
    ev.add_argument('--pinn', default=None, metavar='PT', help='time-indexed PINN checkpoint '
                    '(default: train one with the config\'s preset on the paper push)')
    ev.add_argument('--no-pinn', action='store_true', help='leave the PINN row out')
    ev.add_argument('--readme', default=None, help='rewrite the summary block of this README')
    ev.add_argument('--report-only', action='store_true',
                    help="rebuild the targets, tables, summary and README block from --out's rows.json "
                         'and summary.json (after a change of the targets): nothing is trained or '
                         'simulated, the plots stay')
    run = sub.add_parser('run', help='run the learned observer on the streams of a contact bag')
    run.add_argument('--bag', required=True, help='contact bag folder (recorder or generate)')
    run.add_argument('--model', required=True, help='dynamics checkpoint (trainer --method dynamics)')
    run.add_argument('--noise-std', type=float, nargs=2, default=None, metavar=('DELTA', 'V'),
                     help='sensor 1 sigma of delta [m] and v [m/s] (default: estimated online, '
                          'as the node does, from observer.process.initial_noise_guess)')
    run.add_argument('--out', default=None, help='CSV of the estimates to write')
    return p


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    logging.basicConfig(level=logging.INFO, format='[observer] %(message)s')
    try:
        if args.action == 'eval':
            return run_report(args) if args.report_only else run_eval(args)
        return run_bag(args)
    except (ValueError, KeyError, FileNotFoundError, OSError, subprocess.CalledProcessError) as exc:
        print(f'contact-estimator observer: error: {exc}', file=sys.stderr)
        return EXIT_BAD_INPUT


def _train(cmd: list, out: Path) -> None:
    full = [sys.executable, '-m', 'contact_estimator.cli', 'trainer', *cmd, '--out', str(out),
            '--no-progress']
    LOG.info('training: %s', ' '.join(full[2:]))
    subprocess.run(full, check=True)


def dynamics_model(world: str, source: str, cfg: dict, models_dir: Path, given=None):
    """A checkpoint given, or the cached one when it still fits, else a freshly trained one."""
    from contact_estimator.config import load_config
    from contact_estimator.models.dynamics import load_dynamics
    if given:
        return load_dynamics(given)
    m = cfg['models']
    preset = m['dynamics_preset']
    expected = load_config('dynamics', None if preset == 'paper' else f'dynamics.{preset}')
    path = models_dir / f'dynamics_{world}_{preset}_s{m["noise"]:g}_seed{m["seed"]}.pt'
    want = load_config('dataset', source)['physics'].get('unmodelled')
    if path.exists():
        try:
            model = load_dynamics(path, expected_config=expected)
            if model.checkpoint['provenance'].get('physics', {}).get('unmodelled') == want:
                return model
            LOG.info('%s: trained on another unmodelled effect; retraining', path)
        except ValueError as exc:
            LOG.info('cached model does not fit (%s); retraining', exc)
    _train(['--synthetic', '--method', 'dynamics', '--preset', preset, '--dataset-config', source,
            '--noise', str(m['noise']), '--seed', str(m['seed'])], path)
    return load_dynamics(path, expected_config=expected)


def pinn_model(cfg: dict, models_dir: Path, given=None):
    from contact_estimator.models.contact_model import ContactModel
    if given:
        return ContactModel.load(given)
    m = cfg['models']
    path = models_dir / f'pinn_{m["pinn_preset"]}_s{m["noise"]:g}_seed{m["seed"]}.pt'
    if path.exists():
        try:
            return ContactModel.load(path)
        except ValueError as exc:
            LOG.info('cached PINN does not fit (%s); retraining', exc)
    _train(['--synthetic', '--method', 'pinn', '--preset', m['pinn_preset'], '--noise',
            str(m['noise']), '--seed', str(m['seed'])], path)
    return ContactModel.load(path)


def run_eval(args) -> int:
    import torch
    from contact_estimator.observer import evalset, evaluation, targets
    from contact_estimator.observer.process import ProcessModel, ProcessNoise
    torch.set_num_threads(1)
    t_start = time.perf_counter()
    cfg = evalset.eval_config(args.quick, args.config)
    out, models_dir = Path(args.out), Path(args.models)
    out.mkdir(parents=True, exist_ok=True)
    models, info = {}, {}
    for world, source in cfg['worlds'].items():
        if not source:
            continue
        models[world] = dynamics_model(world, source, cfg, models_dir, getattr(args, WORLD_FLAGS[world]))
        ck = models[world].checkpoint
        info[world] = {'path': ck['path'], 'config_hash': ck['config_hash'], 'terms': ck['terms'],
                       'train_seconds': round(ck['history'].get('seconds', 0.0), 1),
                       'pruned': ck['history'].get('pruned')}
    pinn = None if args.no_pinn else pinn_model(cfg, models_dir, args.pinn)
    cases = evalset.build_cases(cfg)
    t0 = time.perf_counter()
    streams = evalset.simulate_cases(cases, cfg)
    t_sim = time.perf_counter() - t0
    c_std = float(cfg['observer']['c_prior_std'])
    b_std = float(cfg['observer']['b_prior_std'])
    mats = {c.material.name: c.material for c in cases}
    learned = {w: {n: ProcessModel.learned(m.process_coefficients(mat), c_std, b_prior_std=b_std) for n, mat in mats.items()}
               for w, m in models.items()}
    priors = {w: {n: pm.c_prior / mats[n].c_n - 1.0 for n, pm in d.items()} for w, d in learned.items()}
    keep = {next((c.name for c in cases if c.profile.name == p and not c.late), None)
            for p in cfg['plots']} - {None}
    noise = ProcessNoise()
    t0 = time.perf_counter()
    rows, kept = evaluation.evaluate(streams, cfg, noise, {w: (lambda mat, d=d: d[mat.name])
                                                           for w, d in learned.items()},
                                     pinn, keep, _progress)
    t_eval = time.perf_counter() - t0
    wrong = _wrong_descriptor(streams, cfg, noise, learned['none'], mats) if 'none' in learned else {}
    checks = targets.check_all(rows, float(cfg['negligible_error']))
    summary = {'rows': rows, 'targets': checks, 'classical_bar': targets.classical_bar(rows),
               'models': info, 'learned_prior_error': priors, 'wrong_descriptor': wrong,
               'seconds': {'simulate': t_sim, 'evaluate': t_eval, 'total': time.perf_counter() - t_start},
               'quick': bool(args.quick), 'n_cases': len(rows), 'config': args.config}
    _write(out, summary, cfg, kept, args)
    return 0


def run_report(args) -> int:
    """`eval --report-only`: the verdicts and tables of an earlier run, from its rows."""
    from contact_estimator.observer import evalset, targets
    out = Path(args.out)
    try:
        rows = json.loads((out / 'rows.json').read_text())
        summary = json.loads((out / 'summary.json').read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise ValueError(f'--report-only needs the rows.json and summary.json of an earlier '
                         f'`observer eval --out {out}`: {exc}') from exc
    if not isinstance(rows, list) or len(rows) != summary.get('n_cases'):
        raise ValueError(f'{out}: rows.json has {len(rows) if isinstance(rows, list) else "no"} rows, '
                         f'summary.json says {summary.get("n_cases")} cases; rerun the evaluation')
    if summary.get('quick', False) != bool(args.quick) or summary.get('config', args.config) != args.config:
        raise ValueError(f'{out} was written with --config {summary.get("config")}'
                         f'{" --quick" if summary.get("quick") else ""}; pass the same options')
    cfg = evalset.eval_config(args.quick, args.config)
    summary.update(rows=rows, targets=targets.check_all(rows, float(cfg['negligible_error'])),
                   classical_bar=targets.classical_bar(rows), config=args.config)
    _write(out, summary, cfg, {}, args)
    return 0


def _progress(i, n, name):
    if i == 1 or i % 20 == 0 or i == n:
        LOG.info('case %d/%d %s', i, n, name)


def _wrong_descriptor(streams, cfg, noise, learned_none, mats) -> dict:
    """Learned observer told the opposite end of the table (material_1 on streams with k >= 4000,
    material_5 otherwise) on every LuGre sigma-0.01 stream: seconds to the first NIS alarm."""
    from contact_estimator.observer.evaluation import wrong_descriptor
    from contact_estimator.physics.materials import load_materials, lookup
    table = load_materials()
    lat = {}
    for name, es in streams.items():
        c = es.case
        if c.world != 'none' or c.sigma != 0.01 or c.late:
            continue
        wrong = lookup(table, 'material_1' if c.material.k >= 4000 else 'material_5')
        procs = dict(learned_none)
        if wrong.name not in procs:
            continue
        lat[name] = wrong_descriptor(es, cfg, noise, lambda m, p=procs: p[m.name], wrong)
    vals = np.array(list(lat.values())) if lat else np.array([np.inf])
    return {'n': len(lat), 'latency_max_s': float(vals.max()), 'latency_median_s': float(np.median(vals)),
            'flagged_within_1s': int(np.sum(vals <= 1.0))}


def _write(out: Path, summary: dict, cfg: dict, kept: dict, args) -> None:
    from contact_estimator.observer import eval_tables as report
    for name, (es, res) in kept.items():
        report.plot_case(out / f"{es.case.profile.name}.png", es, res)
    worlds = ', '.join(f"{w}: terms {i['terms']}" for w, i in summary['models'].items())
    prior = summary['learned_prior_error'].get('none', {})
    header = '\n'.join([
        '# Observer evaluation' + (' (quick: a smoke run, not for reporting)' if summary['quick'] else ''),
        '', f"Regenerate: `contact-estimator observer eval{' --quick' if summary['quick'] else ''}"
        f"{f' --config {args.config}' if args.config else ''}{' --no-pinn' if args.no_pinn else ''} "
        f"--out {args.out}` "
        f"({summary['n_cases']} cases, {summary['seconds']['total']:.0f} s on this machine). "
        + (f'Config: {args.config}.' if args.config else
           'Config: config/observer_eval.yaml; nothing in it is used for training or tuning.'),
        '', f'Learned models (one per data world, trained on the paper push of the 7 '
        f'training materials): {worlds}.', '',
        'Learned prior c_hat(e) vs c_n (LuGre model): ' + ', '.join(
            f'{n} {100 * v:+.1f} %' for n, v in sorted(prior.items())) + '.'])
    w = summary.get('wrong_descriptor') or {}
    if w.get('n'):
        summary['notes'] = [f"Wrong descriptor (material_1 on streams with k >= 4000, material_5 "
                            f"otherwise; {w['n']} LuGre sigma-0.01 streams): the sliding 1-s NIS "
                            f"monitor flags {w['flagged_within_1s']}/{w['n']} within 1 s of contact "
                            f"(median {w['latency_median_s']:.2f} s, worst {w['latency_max_s']:.2f} s)."]
    report.write_markdown(out / 'eval_table.md', summary, header)
    (out / 'summary.md').write_text(report.summary_markdown(summary) + '\n')
    (out / 'rows.json').write_text(json.dumps(summary['rows'], indent=1, default=_json))
    (out / 'summary.json').write_text(json.dumps({k: v for k, v in summary.items() if k != 'rows'},
                                                 indent=1, default=_json))
    if args.readme and not report.update_readme(Path(args.readme), report.summary_markdown(summary)):
        LOG.warning('%s has no observer-eval summary block; not updated', args.readme)
    LOG.info('wrote %s', out / 'eval_table.md')
    for c in summary['targets']:
        if c['n']:
            LOG.info('%s %s: %d/%d, worst %.4g (%s); where reachable %s (%d own failures)',
                     c['verdict'], c['key'], c['n_pass'], c['n'], c['worst'], c['worst_case'],
                     c['verdict_reachable'], c['n_own_fails'])


def _json(x):
    if isinstance(x, (np.floating, np.integer)):
        return x.item()
    if isinstance(x, float):
        return None
    return str(x)


def run_bag(args) -> int:
    from contact_estimator.data.contact_bag import read_contact_bag
    from contact_estimator.models.dynamics import load_dynamics
    from contact_estimator.observer.ekf import ContactEKF, run_filter
    from contact_estimator.observer.process import ProcessModel, initial_noise_guess
    model = load_dynamics(args.model)
    data = read_contact_bag(args.bag)
    lines = ['material,t,f_n,f_t,sigma_fn,sigma_ft,margin,p_admissible,c,sigma_c,nis']
    for s in data.series:
        pm = ProcessModel.learned(model.process_coefficients(s.material))
        std = args.noise_std or initial_noise_guess(pm, ('delta', 'v'))
        f = ContactEKF(pm, ('delta', 'v'), noise_std=std, adaptive_R=args.noise_std is None)
        o = run_filter(f, s.t, s.f_ext, s.measured)
        msg = f'{s.material.name}: {len(s.t)} samples, c {o["c"][-1]:.1f} +- {o["sigma_c"][-1]:.1f} N s/m'
        if s.true_state is not None:
            fn, ft = s.material.k * s.true_state[:, 0], s.material.sigma0 * s.true_state[:, 2]
            msg += (f', F_n MAE {np.mean(np.abs(o["f_n"] - fn)):.3g} N (raw '
                    f'{np.mean(np.abs(s.material.k * s.measured[:, 0] - fn)):.3g}), F_t MAE '
                    f'{np.mean(np.abs(o["f_t"] - ft)):.3g} N')
        print(msg)
        for i in range(len(s.t)):
            lines.append(','.join([s.material.name] + [f'{o[k][i]:.9g}' if k in o else f'{s.t[i]:.6f}'
                                   for k in ('t', 'f_n', 'f_t', 'sigma_fn', 'sigma_ft', 'margin',
                                             'p_admissible', 'c', 'sigma_c', 'nis')]))
    if args.out:
        Path(args.out).write_text('\n'.join(lines) + '\n')
        print(f'wrote {args.out}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
