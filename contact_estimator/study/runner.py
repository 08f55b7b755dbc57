"""`contact-estimator study`: the factorial study of issue 5 (grid, parallel cells, resume, report).

    contact-estimator study [--config config/study.yaml] [--quick] [--workers N]
                            [--address auto|HOST:PORT] --out reports/<name>/

One *cell* = one trained model (density, noise, scope, method, collocation, seed), evaluated into
metric records (study.cell_task). Cells are independent: each is a Ray task (study.executor; an
embedded Ray instance on loopback sized by --workers, or the cluster at --address), one torch
thread each. results.json is rewritten after every finished cell, with the cell's figure arrays
(cells/<id>.npz) and trained model (cells/<id>.pt) written next to it; a rerun skips the cells
already there for the same config hash (resume). Then `study.report` writes report.md (tables
like the paper's Tables 1, 2, 3, 6, 7 and the verdict) and `study.figures` the PNGs.

results.json layout:
    schema, config_hash, config (effective study config incl. the resolved training config),
    versions, cells {cell_id: {status, wall_s, finished, worker, ...}}, failures {cell_id: error},
    records [{cell, config_hash, kind, density, noise, scope, method, collocation, seed, material,
              metric, value}]   (one record per condition x method x seed x metric [x material]),
    runs [{finished, wall_s, workers, executor, ran, ok, failed, skipped}]

config_hash covers everything that changes a cell's numbers (training config, dataset protocol,
material table, evaluation settings, package and torch versions) but not the grid lists, so a
study extended by seeds or conditions reuses the cells it already has.
"""
import os
import sys
import time
from collections import Counter
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Dict, List, Optional

from contact_estimator.study.cell_task import (CellOutcome, CellPayload, derivable, train_kwargs,
                                               worker_identity)
from contact_estimator.study.cells import (cell_code_hash, cell_code_kind, expand_cells,
                                           recorded_cell_code_hash, study_hash, versions)
from contact_estimator.study.executor import make_executor
from contact_estimator.study.results import SCHEMA, CellStore, load_results, write_results


@dataclass
class StudyPlan:
    """A study about to run: its config, hash, cells, and the results it resumes from."""
    cfg: dict
    out_dir: Path
    config_hash: str
    training_cfg: dict
    dataset_cfg: dict
    materials: list
    cells: List[dict]
    todo: List[dict]
    results: dict
    data: object = None           # data.series.ContactData: the noise-free ground truth

    @property
    def path(self) -> Path:
        return self.out_dir / 'results.json'

    @property
    def skipped(self) -> int:
        return len(self.cells) - len(self.todo)


@dataclass
class StudySummary:
    """What one run of run_study did."""
    cells: int
    skipped: int
    ran: int
    ok: int
    failed: int
    wall_s: float
    workers: int
    executor: str
    config_hash: str
    results: str
    report: Optional[str] = None

    @property
    def cells_per_min(self) -> Optional[float]:
        return self.ok / (self.wall_s / 60.0) if self.ok and self.wall_s > 0 else None

    def to_dict(self) -> dict:
        return dict(asdict(self), cells_per_min=self.cells_per_min)


# ----------------------------------------------------------------------------- phases
def open_results(path: Path, chash: str, log) -> dict:
    """results.json to resume from: the file if its config hash is `chash`, else a fresh one
    (a file of another hash is moved aside, never overwritten)."""
    results = load_results(path)
    if results is not None and results.get('config_hash') != chash:
        backup = path.parent / f"results.{results.get('config_hash', 'old')}.json"
        os.replace(path, backup)
        log(f'study: results.json has config hash {results.get("config_hash")} != {chash}: '
            f'moved to {backup.name}, starting afresh')
        results = None
    if results is None:
        results = {'schema': SCHEMA, 'config_hash': chash, 'cells': {}, 'failures': {},
                   'records': []}
    return results


def stale_cells(results: dict) -> Dict[str, str]:
    """{id: why} of the finished cells of `results` whose code (cells.CELL_CODE of their kind)
    is not this package's: changed since they ran, or not known."""
    out = {}
    for cid, info in (results.get('cells') or {}).items():
        if info.get('status') != 'ok':
            continue
        then, now = recorded_cell_code_hash(info), cell_code_hash(info.get('cell') or {})
        if then != now:
            out[cid] = (f'its code {then} is not {now}' if then else
                        f'its code is not known (commit {info.get("git_commit")}, code hash '
                        f'{info.get("code_hash")})')
    return out


def plan_study(cfg: dict, out_dir, log=print, keep_stale: bool = False) -> StudyPlan:
    """The cells to run: those of the grid not finished in out_dir/results.json, and (unless
    keep_stale) the finished ones computed with other code for their kind (stale_cells)."""
    out_dir = Path(out_dir)
    (out_dir / 'cells').mkdir(parents=True, exist_ok=True)
    chash, training_cfg, dataset_cfg, materials = study_hash(cfg)
    cells = expand_cells(cfg)
    results = open_results(out_dir / 'results.json', chash, log)
    results.update({'config': dict(cfg, training_resolved=training_cfg, dataset=dataset_cfg,
                                   materials=[m.to_dict() for m in materials]),
                    'versions': versions(), 'grid_cells': [c['id'] for c in cells]})
    done = {cid for cid, info in results['cells'].items() if info.get('status') == 'ok'}
    stale = stale_cells(results)
    if stale:
        kinds = Counter(cell_code_kind(results['cells'][cid]['cell']) for cid in stale)
        what = ', '.join(f'{n} {kind}' for kind, n in sorted(kinds.items()))
        example = next(iter(stale.items()))
        if keep_stale:
            log(f'study: keeping {len(stale)} finished cells computed with other code ({what}; '
                f'e.g. {example[0]}: {example[1]}); the report lists their code')
        else:
            log(f'study: {len(stale)} finished cells were computed with other code ({what}; e.g. '
                f'{example[0]}: {example[1]}): they run again (--keep-stale keeps them)')
            done -= set(stale)
    from contact_estimator.data.synthetic import synthetic_contact_data
    data = synthetic_contact_data(materials, dataset_cfg, noise_sigma=0.0)
    results['truth'] = truth_summary(data)
    return StudyPlan(cfg, out_dir, chash, training_cfg, dataset_cfg, materials, cells,
                     [c for c in cells if c['id'] not in done], results, data)


def truth_summary(data) -> dict:
    """What the report says about the ground truth: per material the share of samples with
    δ < 0 (loss of contact) and the time span of those samples, with the mass of the data."""
    share, span = {}, []
    for mat, series in zip(data.materials, data.series):
        neg = series.true_state[:, 0] < 0
        share[mat.name] = round(float(neg.mean()), 4)
        if neg.any():
            span += [float(series.t[neg].min()), float(series.t[neg].max())]
    return {'mass': data.mass, 'delta_negative_share': share,
            'delta_negative_t': [round(min(span), 3), round(max(span), 3)] if span else []}


def make_payload(plan: StudyPlan, device: str) -> CellPayload:
    data = plan.data
    return CellPayload(cfg=plan.cfg, data=data, dataset_cfg=plan.dataset_cfg,
                       training_cfg=plan.training_cfg, config_hash=plan.config_hash, device=device)


def done_pinns(plan: StudyPlan) -> Dict[str, CellOutcome]:
    """{id: outcome with checkpoint} of the PINN cells finished in an earlier run that a pinn_hard
    cell to run can be derived from (its checkpoint still in cells/)."""
    cells = plan.results.get('cells') or {}
    done = [dict(info['cell'], id=cid) for cid, info in cells.items()
            if info.get('status') == 'ok' and info['cell'].get('method') == 'pinn'
            and (plan.out_dir / 'cells' / f'{cid}.pt').is_file()]
    todo = {c['id'] for c in plan.todo}
    wanted = {pid for pid in derivable(plan.todo, done).values() if pid not in todo}
    return {c['id']: CellOutcome(cell=c, status='ok', wall_s=0.0,
                                 checkpoint=(plan.out_dir / 'cells' / f"{c['id']}.pt").read_bytes())
            for c in done if c['id'] in wanted}


def execute(plan: StudyPlan, executor, store: CellStore, device: str, progress: bool, log) -> None:
    """Run the plan's cells on `executor`, storing each outcome as it arrives."""
    payload = make_payload(plan, device)
    bar = progress_bar_cells(len(plan.todo), progress)
    done = done_pinns(plan) if getattr(executor, 'derive_hard_cone', False) else {}
    stream = executor.map(payload, plan.todo, done) if done else executor.map(payload, plan.todo)
    try:
        for outcome in stream:
            store.record(outcome)
            bar.set_postfix_str(f'{outcome.cell_id} {outcome.wall_s:.0f}s', refresh=False)
            bar.update(1)
            if isinstance(bar, NoBar):
                log(f'study: [{store.n_ok + store.n_failed}/{len(plan.todo)}] {outcome.cell_id} '
                    f'{outcome.status} in {outcome.wall_s:.1f} s')
    finally:
        stream.close()      # on an interrupt: the session's end stops the outstanding cells
        bar.close()


def log_run(plan: StudyPlan, store: CellStore, wall: float, executor, load_start) -> None:
    """The run log: wall time of each (resumed) run, for benchmarks and the report, with the
    machine's 1-minute load average at its start and end (a shared machine slows the cells)."""
    plan.results.setdefault('runs', []).append({
        'finished': time.strftime('%Y-%m-%dT%H:%M:%S'), 'wall_s': round(wall, 1),
        'workers': executor.slots, 'executor': executor.describe(),
        'ran': store.n_ok + store.n_failed, 'ok': store.n_ok, 'failed': store.n_failed,
        'skipped': plan.skipped, 'share_stage1': bool(plan.cfg.get('share_stage1', True)),
        'load': [load_start, round(os.getloadavg()[0], 2)]})
    write_results(plan.path, plan.results)


def write_report_files(results: dict, out_dir: Path, figures: bool) -> str:
    from contact_estimator.study.report import write_report
    fig_paths = []
    if figures:
        from contact_estimator.study.figures import make_figures
        fig_paths = make_figures(results, out_dir)
    return str(write_report(results, out_dir, figures=fig_paths))


# ----------------------------------------------------------------------------- the study
def check_device(device: str, address: Optional[str]) -> None:
    """Refuse a device the cells cannot train on here (on an embedded instance: this machine)."""
    train_kwargs(device)
    if device == 'cuda' and address is None:
        import torch
        if not torch.cuda.is_available():
            raise ValueError('--device cuda: torch finds no CUDA device on this machine '
                             '(torch.cuda.is_available() is False)')


def run_study(cfg: dict, out_dir, workers: Optional[int] = None, progress: bool = True,
              make_report: bool = True, figures: bool = True, log=print,
              address: Optional[str] = None, device: str = 'cpu',
              gpu_share: Optional[float] = None, executor=None,
              keep_stale: bool = False) -> StudySummary:
    """Run (or resume) the study of `cfg` into `out_dir`: on an embedded Ray instance of
    `workers` CPUs, on the Ray cluster at `address`, or on `executor` (see study.executor).
    A resume runs again the finished cells whose code changed since (keep_stale: keeps them)."""
    check_device(device, address)  # an unusable device is refused before anything starts
    workers = int(workers if workers is not None else cfg.get('workers', 2))
    share = float(gpu_share if gpu_share is not None else cfg.get('gpu_share', 0.5))
    runner = executor or make_executor(workers, address, device, share,
                                       share_stage1=bool(cfg.get('share_stage1', True)),
                                       derive_hard_cone=bool(cfg.get('derive_hard_cone', True)))
    plan = plan_study(cfg, out_dir, log, keep_stale)
    store = CellStore(plan.out_dir, plan.results, plan.config_hash, worker_identity(), log)
    write_results(plan.path, plan.results)
    t0 = time.perf_counter()
    if plan.todo:
        with runner:
            log(f'study: {len(plan.cells)} cells, {plan.skipped} already done (config hash '
                f'{plan.config_hash}), {len(plan.todo)} to run on {runner.describe()}')
            t0, load_start = time.perf_counter(), round(os.getloadavg()[0], 2)
            execute(plan, runner, store, device, progress, log)
            wall = time.perf_counter() - t0
        log_run(plan, store, wall, runner, load_start)
    else:
        wall = time.perf_counter() - t0
        log(f'study: all {len(plan.cells)} cells already done (config hash {plan.config_hash})')
    summary = StudySummary(cells=len(plan.cells), skipped=plan.skipped,
                           ran=store.n_ok + store.n_failed, ok=store.n_ok, failed=store.n_failed,
                           wall_s=wall, workers=runner.slots, executor=runner.name,
                           config_hash=plan.config_hash, results=str(plan.path))
    if make_report:
        summary.report = write_report_files(plan.results, plan.out_dir, figures)
    rate = summary.cells_per_min
    log(f'study: {summary.ok} cells ran, {summary.failed} failed, {summary.skipped} skipped in '
        f'{wall:.1f} s' + (f' ({rate:.2f} cells/min)' if rate else '')
        + (f'; report {summary.report}' if make_report else ''))
    return summary


# ----------------------------------------------------------------------------- progress
class NoBar:
    def update(self, n=1):
        pass

    def set_postfix_str(self, *a, **k):
        pass

    def close(self):
        pass


def progress_bar_cells(total, enabled):
    """tqdm over the cells, shown on a terminal only (disable=None: tqdm itself turns off when
    stderr is not a TTY; the runner logs a line per cell either way); NoBar without progress."""
    if not enabled:
        return NoBar()
    from tqdm import tqdm
    return tqdm(total=total, desc='study cells', unit='cell', dynamic_ncols=True, file=sys.stderr,
                disable=None)
