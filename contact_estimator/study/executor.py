"""Where the study's cells run: `RayExecutor`, each cell a Ray task.

It streams a `CellOutcome` per cell as it finishes, in completion order; leaving the stream early
(an error, SIGINT, SIGTERM: KeyboardInterrupt) abandons the cells still outstanding, and what has
finished has already been handed to the caller (the runner writes it to results.json). The
outstanding cells are not `ray.cancel`-ed: in Ray 2.x a cancel that races a task's completion
aborts the driver ("Check failed: it != submissible_tasks_.end()", ray-project/ray#54798; it
failed our SIGTERM test in CI). They stop when the session ends instead: `ray.shutdown()` kills
an embedded instance's workers, and on a cluster the tasks of a driver that disconnects are
killed with it (their owner is gone).

With `share_stage1` (the default) the cells are grouped by their stage-1 group (density, noise,
scope, seed: cell_task.group_key): one Ray task trains the group's stage 1, and each cell of the
group is a task that takes its result as an argument — Ray starts a cell when its stage 1 is done
(on any node; the result travels as an object). Without it, every cell trains its own stage 1.
Classical cells (study.classical) train nothing and run at once, outside the groups.

With `derive_hard_cone` (the default; under cone_training 'output' only) a pinn_hard cell whose
PINN cell (same group and collocation) runs in the same study is not trained: the PINN cell's
task derives it right after training (training.hard_cone_from on the PINN's checkpoint: the same
weights, bit for bit, with the cone at the output) and returns both outcomes, saving one PINN
training per group and collocation. In a resumed study, a pinn_hard cell whose PINN cell finished
in an earlier run is derived from that cell's checkpoint (cells/<id>.pt, read by the runner:
`done`), in tasks submitted before the rest.

An executor is a context manager (start / stop what runs the cells) with `map(payload, cells)`,
`slots` (cells at once), `describe()` and `name`; run_study takes any such object, e.g. the
benchmark's baseline (bench.study.SpawnPoolExecutor, the process pool the study used before Ray:
measured no faster on the `--quick` study, so the study itself has no other executor).
"""
from typing import Dict, Iterable, Iterator, List, Optional

from contact_estimator.study.cell_task import (
    CellOutcome,
    CellPayload,
    derivable,
    failed_outcome,
    group_key,
    run_cell,
    run_stage1,
)
from contact_estimator.study.ray_session import ClusterInfo, import_ray, ray_session

POLL_S = 1.0           # ray.wait timeout: signal handlers run at least this often
MAX_RETRIES = 3        # Ray reruns a cell whose worker or node died (not an exception in it)


# ----------------------------------------------------------------------------- Ray
def ray_cell(cell: dict, payload: CellPayload, stage1=None, pinn=None) -> CellOutcome:
    """The Ray task of one cell: run_cell (from its group's stage 1 and, for a derived pinn_hard
    cell, its PINN cell's outcome, both resolved by Ray), tagged with the node that ran it."""
    import ray
    outcome = run_cell(cell, payload, stage1, pinn)
    outcome.where['node_id'] = ray.get_runtime_context().get_node_id()
    return outcome


def ray_cell_and_hard(cell: dict, payload: CellPayload, stage1, hard_cell: dict):
    """The Ray task of a PINN cell and of the pinn_hard cell derived from it (two returns): the
    derived cell runs as soon as its PINN is trained, in the same worker (as a task of its own it
    would wait for a free CPU at the back of the queue)."""
    import ray
    outcome = run_cell(cell, payload, stage1)
    hard = run_cell(hard_cell, payload, None, outcome)
    outcome.where['node_id'] = hard.where['node_id'] = ray.get_runtime_context().get_node_id()
    return outcome, hard


def ray_stage1(cell: dict, payload: CellPayload):
    """The Ray task of one stage-1 group."""
    return run_stage1(cell, payload)


def trains(cell: dict) -> bool:
    """Whether a cell trains a model (a classical cell does not: no stage 1 to wait for)."""
    return cell.get('kind') != 'classical'


def stage1_groups(cells: Iterable[dict]) -> Dict[str, List[dict]]:
    """{stage-1 group: its cells}, groups and cells in the order given."""
    groups: Dict[str, List[dict]] = {}
    for cell in cells:
        groups.setdefault(group_key(cell), []).append(cell)
    return groups


class RayExecutor:
    """Each cell a Ray task (1 CPU, or 1 CPU and `gpu_share` of a GPU with device cuda) on an
    embedded instance (address None, `workers` CPUs) or on the cluster at `address`."""
    name = 'ray'

    def __init__(self, address: Optional[str] = None, workers: int = 2, device: str = 'cpu',
                 gpu_share: float = 0.5, max_retries: int = MAX_RETRIES, share_stage1: bool = True,
                 derive_hard_cone: bool = True):
        self.address, self.workers, self.device = address, int(workers), device
        self.share_stage1 = bool(share_stage1)
        self.derive_hard_cone = bool(derive_hard_cone)
        self.gpu_share = float(gpu_share) if device == 'cuda' else 0.0
        self.max_retries = int(max_retries)
        self.info: Optional[ClusterInfo] = None
        self._session = None

    def __enter__(self) -> 'RayExecutor':
        self._session = ray_session(self.address, self.workers,
                                    gpus=None if self.device == 'cuda' else 0)
        self.info = self._session.__enter__()
        if self.device == 'cuda' and not self.info.gpus:
            self.__exit__(None, None, None)
            raise ValueError('--device cuda: the Ray instance has no GPU')
        return self

    def __exit__(self, *exc) -> None:
        if self._session is not None:
            session, self._session = self._session, None
            session.__exit__(*exc)

    @property
    def slots(self) -> int:
        """Cells that run at once."""
        return max(1, int(self.info.cpus)) if self.info else self.workers

    def describe(self) -> str:
        return self.info.describe() if self.info else 'ray'

    def submit(self, ray, payload_ref, cells: List[dict], derive: bool = False,
               done: Optional[Dict[str, CellOutcome]] = None) -> Dict:
        """Submit the cells (after their groups' stage-1 tasks; with `derive`, each derivable
        pinn_hard cell in its PINN cell's task, or, its PINN finished earlier, from that outcome
        of `done`, first); {cell ref: cell}."""
        opts = dict(num_cpus=1, num_gpus=self.gpu_share, max_retries=self.max_retries)
        task = ray.remote(ray_cell).options(**opts)
        done = done or {}
        derived = derivable(cells, [o.cell for o in done.values()]) if derive else {}
        if self.share_stage1:
            s1_task = ray.remote(ray_stage1).options(**opts)
            groups = stage1_groups(c for c in cells if trains(c))
            s1 = {g: s1_task.remote(members[0], payload_ref) for g, members in groups.items()}
        out = {}
        # first the cells derived from a PINN finished earlier (seconds each, nothing to wait for)
        for cell in (c for c in cells if derived.get(c['id']) in done):
            out[task.remote(cell, payload_ref, None, done[derived[cell['id']]])] = cell
        hard_of = {}            # PINN cell id: the pinn_hard cell derived in the PINN's task
        for cell in cells:
            pid = derived.get(cell['id'])
            if pid is not None and pid not in done:
                hard_of[pid] = cell
        pair = ray.remote(ray_cell_and_hard).options(**opts, num_returns=2)
        for cell in (c for c in cells if c['id'] not in derived):
            stage1 = s1[group_key(cell)] if self.share_stage1 and trains(cell) else None
            if cell['id'] in hard_of:      # the PINN and, in the same task, its pinn_hard
                ref, ref_hard = pair.remote(cell, payload_ref, stage1, hard_of[cell['id']])
                out[ref], out[ref_hard] = cell, hard_of[cell['id']]
            else:
                out[task.remote(cell, payload_ref, stage1)] = cell
        return out

    def map(self, payload: CellPayload, cells: Iterable[dict],
            done: Optional[Dict[str, CellOutcome]] = None) -> Iterator[CellOutcome]:
        """The outcomes of `cells` as they finish; `done`: outcomes (with checkpoints) of PINN
        cells finished in an earlier run, to derive pinn_hard cells from."""
        from contact_estimator.training.trainer import cone_training
        ray = import_ray(loopback=self.address is None)
        ref = ray.put(payload)          # the ground truth travels once, as an object
        derive = self.derive_hard_cone and cone_training(payload.training_cfg) == 'output'
        pending = self.submit(ray, ref, list(cells), derive, done)
        while pending:          # leaving early: the session's end stops what is outstanding
            ready, _ = ray.wait(list(pending), num_returns=1, timeout=POLL_S)
            for ref_ready in ready:
                yield self._outcome(ray, ref_ready, pending.pop(ref_ready))

    @staticmethod
    def _outcome(ray, ref, cell: dict) -> CellOutcome:
        try:
            return ray.get(ref, timeout=60)
        except (ray.exceptions.RayError, TimeoutError) as exc:   # retries exhausted, node lost
            return failed_outcome(cell, f'{type(exc).__name__}: {str(exc).splitlines()[0]}')


def make_executor(workers: int = 2, address: Optional[str] = None, device: str = 'cpu',
                  gpu_share: float = 0.5, share_stage1: bool = True,
                  derive_hard_cone: bool = True) -> RayExecutor:
    if workers < 1:
        raise ValueError(f'--workers must be >= 1, got {workers}')
    if device == 'cuda' and not 0 < gpu_share <= 1:
        raise ValueError(f'--gpu-share must be in (0, 1], got {gpu_share}')
    return RayExecutor(address, workers, device, gpu_share, share_stage1=share_stage1,
                       derive_hard_cone=derive_hard_cone)
