"""One cell of the study, wherever it runs (a Ray worker on any node, a local process, in-process),
and the shared stage 1 of a group of cells.

A cell depends only on its arguments: the cell dict, a `CellPayload` (the study config, the
noise-free ground truth, the resolved dataset and training configs) and optionally the
`Stage1Outcome` of its group, never on the worker's working directory or on files only the head
has. What it produces comes back in a `CellOutcome`: metric records, figure arrays and the trained
model's checkpoint (bytes); the head writes the files.

Stage 1 (data-only pretraining) is the same for every method and collocation of one (density,
noise, scope, seed): `run_stage1` trains it once (training.train_stage1) and every cell of the
group continues from it (train_model(..., stage1=...)), bit-identical to training it in the cell.
"""
import io
import os
import platform
import socket
import time
import traceback
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any, Dict, Iterable, List, Optional, Tuple

DEVICES = ('cpu', 'cuda')


@dataclass(frozen=True)
class CellPayload:
    """What every cell of one study shares (sent once per study, e.g. as one Ray object)."""
    cfg: dict                 # the study config
    data: Any                 # data.series.ContactData: the noise-free ground truth
    dataset_cfg: dict
    training_cfg: dict        # resolved training config
    config_hash: str          # the study's config hash (recorded in the checkpoints)
    device: str = 'cpu'


@dataclass
class CellOutcome:
    """The result of one cell: `ok` with records, arrays, checkpoint and info, or failed with the
    error. `where` says which worker ran it (host, pid, code hash, versions; node_id on Ray)."""
    cell: dict
    status: str
    wall_s: float
    records: List[Tuple[str, float, Optional[str]]] = field(default_factory=list)
    arrays: Dict[str, Any] = field(default_factory=dict)
    info: Dict[str, Any] = field(default_factory=dict)
    checkpoint: Optional[bytes] = None
    error: Optional[str] = None
    traceback: str = ''
    where: Dict[str, Any] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return self.status == 'ok'

    @property
    def cell_id(self) -> str:
        return self.cell['id']


def failed_outcome(cell: dict, error: str, wall_s: float = 0.0, tb: str = '',
                   where: Optional[dict] = None) -> CellOutcome:
    return CellOutcome(cell=cell, status='failed', wall_s=wall_s, error=error, traceback=tb,
                       where=dict(where or {}))


@lru_cache(maxsize=1)
def _code_identity() -> Tuple[Tuple[str, str], ...]:
    import numpy as np
    import torch

    from contact_estimator import __version__
    from contact_estimator.study.cells import code_hash
    return (('code_hash', code_hash()), ('contact_estimator', __version__),
            ('torch', torch.__version__), ('numpy', np.__version__),
            ('python', platform.python_version()))


def worker_identity() -> Dict[str, Any]:
    """Who computes: host, pid, and what decides the numbers (code hash and versions)."""
    return dict(_code_identity(), host=socket.gethostname(), pid=os.getpid())


IDENTITY_KEYS = ('code_hash', 'contact_estimator', 'torch', 'numpy')


def identity_mismatch(where: dict, head: dict) -> Optional[str]:
    """Why a worker's numbers would not be the head's (None: same code and versions)."""
    diffs = [f'{k} {where.get(k)!r} (head {head.get(k)!r})' for k in IDENTITY_KEYS
             if where.get(k) != head.get(k)]
    if not diffs:
        return None
    return (f'worker {where.get("host")} (pid {where.get("pid")}) runs other code than the head: '
            + ', '.join(diffs) + '; install the same contact_estimator and torch on every node')


def train_kwargs(device: str) -> dict:
    """The device keywords of train_model / train_stage1; a clear error for an unknown device
    (train_model itself refuses cuda where torch has none)."""
    if device not in DEVICES:
        raise ValueError(f'device must be one of {DEVICES}, got {device!r}')
    return {'device': device}


def group_key(cell: dict) -> str:
    """The stage-1 group of a cell: every method and collocation of one (density, noise, scope,
    seed) shares its data, so its stage 1."""
    return f"{cell['density']}_n{cell['noise']:g}_{cell['scope']}_s{cell['seed']}"


def derivable(cells: List[dict], done: Iterable[dict] = ()) -> Dict[str, str]:
    """{pinn_hard cell id: id of the PINN cell it is derived from} for the pinn_hard cells of
    `cells` whose PINN (same group and collocation) is among `cells` or the `done` cells."""
    pinns = {(group_key(c), c['collocation']): c['id'] for c in list(done) + list(cells)
             if c.get('method') == 'pinn'}
    return {c['id']: pinns[(group_key(c), c['collocation'])] for c in cells
            if c.get('method') == 'pinn_hard' and (group_key(c), c['collocation']) in pinns}


@dataclass
class Stage1Outcome:
    """The shared stage 1 of a group: `result` (training.Stage1Result) or the error."""
    group: str
    wall_s: float
    result: Any = None
    error: Optional[str] = None
    cpu_s: float = 0.0        # CPU seconds of the process that trained it

    @property
    def ok(self) -> bool:
        return self.result is not None


def _dataset(cell: dict, payload: CellPayload):
    from contact_estimator.data.protocol import build_dataset
    return build_dataset(payload.data, cell['density'], cell['noise'], cell['scope'], cell['seed'],
                         dataset_cfg=payload.dataset_cfg)


class _OneThread:
    """One torch thread inside (results depend on the thread count), restored afterwards."""

    def __enter__(self):
        import torch
        self.threads = torch.get_num_threads()
        torch.set_num_threads(1)

    def __exit__(self, *exc):
        import torch
        torch.set_num_threads(self.threads)


def run_stage1(cell: dict, payload: CellPayload) -> Stage1Outcome:
    """Stage 1 of the group of `cell` (any cell of it); never raises."""
    from contact_estimator.training.trainer import train_stage1
    t0, c0 = time.perf_counter(), time.process_time()
    try:
        with _OneThread():
            result = train_stage1(_dataset(cell, payload), payload.training_cfg, cell['seed'],
                                  progress=False, **train_kwargs(payload.device))
        return Stage1Outcome(group_key(cell), time.perf_counter() - t0, result,
                             cpu_s=time.process_time() - c0)
    except Exception as exc:  # noqa: BLE001 - every cell of the group reports it
        return Stage1Outcome(group_key(cell), time.perf_counter() - t0,
                             error=f'{type(exc).__name__}: {exc}')


def run_cell(cell: dict, payload: CellPayload, stage1: Optional[Stage1Outcome] = None,
             pinn: Optional[CellOutcome] = None) -> CellOutcome:
    """Train + evaluate one cell (from its group's shared stage 1 if given); never raises (a
    failed cell is an outcome, the study goes on). `pinn`: for a pinn_hard cell, the outcome of
    the PINN cell of the same group and collocation: the model is derived from its checkpoint
    (training.hard_cone_from; cone_training 'output' only), not trained again."""
    t0 = time.perf_counter()
    where = worker_identity()
    if stage1 is not None and not stage1.ok:
        return failed_outcome(cell, f'stage 1 of group {stage1.group} failed: {stage1.error}',
                              0.0, '', where)
    if pinn is not None and pinn.status != 'ok':
        return failed_outcome(cell, f'its PINN cell {pinn.cell.get("id")} failed: {pinn.error}',
                              0.0, '', where)
    try:
        if cell.get('kind') == 'classical':       # no training: study.classical
            return _classical(cell, payload, t0, where)
        with _OneThread():
            return _train_and_evaluate(cell, payload, t0, where, stage1, pinn)
    except Exception as exc:  # noqa: BLE001 - reported with its traceback in results.json
        return failed_outcome(cell, f'{type(exc).__name__}: {exc}', time.perf_counter() - t0,
                              traceback.format_exc(), where)


def _train_and_evaluate(cell: dict, payload: CellPayload, t0: float, where: dict,
                        stage1: Optional[Stage1Outcome], pinn: Optional[CellOutcome] = None
                        ) -> CellOutcome:
    import torch

    from contact_estimator.physics.lugre import PhysicsConfig
    from contact_estimator.study.evaluate import evaluate_model
    from contact_estimator.training.trainer import hard_cone_from, train_model
    c0 = time.process_time()
    ds = _dataset(cell, payload)
    coll = cell['collocation'] if cell['collocation'] != 'none' else 'paper'
    t_train = time.perf_counter()
    if pinn is not None:
        from contact_estimator.models.contact_model import ContactModel
        if derivable([cell], [pinn.cell]) != {cell['id']: pinn.cell.get('id')}:
            raise ValueError(f'cell {cell["id"]} cannot be derived from cell {pinn.cell.get("id")}')
        base = ContactModel.from_checkpoint(torch.load(io.BytesIO(pinn.checkpoint), map_location='cpu',
                                                       weights_only=True), payload.training_cfg)
        model = hard_cone_from(base, ds, payload.training_cfg)
    else:
        model = train_model(ds, cell['method'], payload.training_cfg, seed=cell['seed'],
                            collocation=coll, progress=False, **train_kwargs(payload.device),
                            stage1=None if stage1 is None else stage1.result)
    train_s = time.perf_counter() - t_train
    phys = PhysicsConfig.from_config(payload.dataset_cfg)
    recs, arrays = evaluate_model(model, ds, payload.data, phys, cell, payload.cfg)
    recs.append(('train_wall_s', train_s, None))
    h = model.history
    s1 = h.get('stage1') or {}
    info = {'n_train': ds.condition['n_train'], 'n_test': ds.condition['n_test'],
            'n_zero_shot': ds.condition['n_zero_shot'], 'torch_threads': torch.get_num_threads(),
            'train_s': round(train_s, 3),
            'stage_s': h['stage_seconds'], 'net_evaluations': h['net_evaluations'],
            'stage1_group': group_key(cell), 'stage1_shared': bool(h.get('stage1_shared')),
            'stage1_s': round(float(s1.get('seconds', 0.0)), 3),
            'stage1_evaluations': int(s1.get('net_evaluations', 0)),
            # CPU seconds of this cell (its own stage 1 included when not shared) and of the
            # shared stage 1 it continued from
            'cpu_s': round(time.process_time() - c0, 3),
            'stage1_cpu_s': round(stage1.cpu_s, 3) if stage1 is not None else None,
            'derived_from': None}
    if pinn is not None:        # derived: no training of its own (the PINN cell counts that)
        info.update(stage_s={}, net_evaluations=0, stage1_shared=False, stage1_s=0.0,
                    stage1_evaluations=0, stage1_cpu_s=None, derived_from=pinn.cell.get('id'))
    buf = io.BytesIO()
    torch.save(model.to_checkpoint({'study_config_hash': payload.config_hash, 'cell': cell['id']}),
               buf)
    return CellOutcome(cell=cell, status='ok', wall_s=time.perf_counter() - t0, records=recs,
                       arrays=arrays, info=info, checkpoint=buf.getvalue(), where=where)


def _classical(cell: dict, payload: CellPayload, t0: float, where: dict) -> CellOutcome:
    """A classical cell (study.classical): its estimates on the cell's dataset, evaluated like a
    trained model; no training, no checkpoint."""
    from contact_estimator.physics.lugre import PhysicsConfig
    from contact_estimator.study.classical import classical_model
    from contact_estimator.study.evaluate import evaluate_model
    c0 = time.process_time()
    ds = _dataset(cell, payload)
    phys = PhysicsConfig.from_config(payload.dataset_cfg)
    model = classical_model(ds, cell, payload.cfg, phys)
    recs, _arrays = evaluate_model(model, ds, payload.data, phys, cell, payload.cfg)
    info = {'n_test': ds.condition['n_test'], 'n_zero_shot': ds.condition['n_zero_shot'],
            'stage1_group': None, 'net_evaluations': 0,
            'cpu_s': round(time.process_time() - c0, 3)}
    return CellOutcome(cell=cell, status='ok', wall_s=time.perf_counter() - t0, records=recs,
                       info=info, where=where)
