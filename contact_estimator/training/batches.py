"""Training rows as tensors, the stencil plan of physics batches, mini-batches of an epoch."""
import math
from typing import Optional

import numpy as np
import torch

from contact_estimator.data.protocol import Samples

# ---------------------------------------------------------------------------------- data on tensors
TIME_QUANTUM = 1e-5        # s: sample stamps on this grid are identified by an integer tick


def time_ticks(t, quantum: float = TIME_QUANTUM) -> Optional[torch.Tensor]:
    """Integer ticks round(t / quantum) (int64) when every stamp lies on the quantum grid (within
    1e-3 quantum, computed in float64), else None."""
    t64 = np.asarray(t, dtype=np.float64) / quantum
    ticks = np.rint(t64)
    if len(t64) and np.max(np.abs(t64 - ticks)) > 1e-3:
        return None
    return torch.as_tensor(ticks.astype(np.int64))


class Rows:
    """Samples as float32 tensors (+ integer time ticks when the stamps are on the tick grid)."""

    def __init__(self, s: Samples, device=None):
        def tensor(values, dtype):
            return torch.as_tensor(np.asarray(values), dtype=dtype, device=device)
        self.mi = tensor(s.material_index, torch.long)
        self.t = tensor(s.t, torch.float32)
        self.y = tensor(s.y, torch.float32)
        self.f_ext = tensor(s.f_ext, torch.float32)
        tick = time_ticks(s.t)
        self.tick = None if tick is None else tick.to(device)

    def __len__(self):
        return len(self.t)

    def take(self, idx) -> 'Rows':
        if isinstance(idx, torch.Tensor):
            idx = idx.to(self.t.device)
        out = Rows.__new__(Rows)
        out.mi, out.t, out.y, out.f_ext = self.mi[idx], self.t[idx], self.y[idx], self.f_ext[idx]
        out.tick = None if self.tick is None else self.tick[idx]
        return out


class StencilPlan:
    """Where the net must be evaluated for one physics batch, each point once.

    The residuals need the state at t - dt, t, t + dt of every collocation row, and the data loss at
    every training row. On a regular time grid with dt equal to (a multiple of) the sample spacing,
    t +/- dt of one row is t of another, and training rows are collocation rows (dense collocation),
    so most of these 3 N_coll (+ N_train) points coincide: the plan keeps the unique
    (material, tick) points and the index of each requested point into them. Same objective, up to
    float32 rounding of the evaluation times (evaluated at tick * quantum). `None` from `build` when
    the stamps are not on the tick grid or dt is not a whole number of ticks: the caller then
    evaluates all 3 N_coll (+ N_train) points.
    """

    def __init__(self, mi, t, index, n_coll):
        self.mi, self.t, self.index, self.n_coll = mi, t, index, n_coll

    @classmethod
    def build(cls, coll: 'Rows', train: Optional['Rows'], dt: float,
              quantum: float = TIME_QUANTUM, onset=None) -> Optional['StencilPlan']:
        """onset: (mask of the collocation rows, their step) for rows whose step is not dt
        (Problem.onset: loss.physics.onset_until); None: dt for every row."""
        steps = [dt] if onset is None else [dt, onset[1]]
        dticks = [s / quantum for s in steps]
        if coll.tick is None or (train is not None and train.tick is None) \
                or any(abs(d - round(d)) > 1e-6 for d in dticks):
            return None
        dtick = int(round(dticks[0]))
        if onset is not None:
            dtick = torch.where(onset[0].to(coll.tick.device), int(round(dticks[1])), dtick)
        ticks = [coll.tick - dtick, coll.tick, coll.tick + dtick]
        mis = [coll.mi] * 3
        if train is not None:
            ticks.append(train.tick)
            mis.append(train.mi)
        tick, mi = torch.cat(ticks), torch.cat(mis)
        lo = int(tick.min())
        span = int(tick.max()) - lo + 1
        keys = mi * span + (tick - lo)
        uniq, inverse = torch.unique(keys, sorted=True, return_inverse=True)
        u_mi = uniq // span
        u_t = ((uniq % span + lo).double() * quantum).float()   # float64 exists on cpu and cuda
        return cls(u_mi, u_t, inverse, len(coll))

    @property
    def n_points(self) -> int:
        return len(self.t)


class Batches:
    """Mini-batches of one epoch (each epoch covers every row once). Deterministic by seed.

    n = max(ceil(N_train / batch_size), min_batches) batches per epoch; batch_size null/0: one full
    batch (min_batches ignored).
    mode 'random': a permutation of the training rows in n chunks and, for dense collocation, the
      collocation rows permuted in as many chunks.
    mode 'blocks': the rows (sorted by material and time) cut into blocks of `block_length`
      consecutive rows; a permutation of the blocks in n chunks. With dense collocation the blocks
      are cut from the collocation rows and each batch's training rows are those at its collocation
      points. A block's neighbouring stamps are mostly in the block, so the stencil plan evaluates
      about (L + 2) / L points per row instead of 3 (the same rows per epoch, fewer net evaluations).
    physics=False (a data-only stage): only the training rows are batched (each batch is
      (rows, rows)), so a data-only stage draws the same batches whatever the collocation: stage 1
      is the same for every method and collocation of one (dataset, seed) and can be shared
      (trainer.train_stage1). Indices are drawn on the CPU (one generator for every device).
    """

    def __init__(self, prob, batch_size, seed: int, min_batches: int = 1,
                 mode: str = 'random', block_length: int = 8, physics: bool = True):
        if mode not in ('random', 'blocks'):
            raise ValueError(f"batching mode must be 'random' or 'blocks', got {mode!r}")
        self.p = prob
        n = len(prob.train)
        n_batches = 1 if not batch_size else min(max(int(math.ceil(n / int(batch_size))),
                                                     int(min_batches or 1)), n)
        self.full = n_batches <= 1
        self.n = 1 if self.full else n_batches
        self.gen = torch.Generator().manual_seed(int(seed) + 1_000_003)
        self.mode = mode
        self.block_length = max(1, int(block_length))
        self.train_only = bool(prob.coll_is_train or not physics)
        self._coll_of_train = None
        if mode == 'blocks' and not self.train_only:
            self._coll_of_train = self._locate(prob.train, prob.coll)
            if self._coll_of_train is None:
                self.mode = 'random'        # training rows not among the collocation points

    @staticmethod
    def _locate(train: 'Rows', coll: 'Rows'):
        """Index of each training row among the collocation rows (same material and tick)."""
        if train.tick is None or coll.tick is None:
            return None
        t_tick, c_tick = train.tick.cpu(), coll.tick.cpu()
        span = int(max(int(t_tick.max()), int(c_tick.max()))) + 1
        ck = coll.mi.cpu() * span + c_tick
        order = torch.argsort(ck)
        tk = train.mi.cpu() * span + t_tick
        pos = torch.searchsorted(ck[order], tk).clamp(max=len(ck) - 1)
        idx = order[pos]
        if not torch.equal(ck[idx], tk):
            return None
        return idx

    def _block_chunks(self, rows: 'Rows'):
        """Row indices of n batches of whole blocks (rows sorted by material, time)."""
        order = torch.argsort(rows.mi.cpu().double() * 1e6 + rows.t.cpu().double(), stable=True)
        blocks = order.split(self.block_length)
        perm = torch.randperm(len(blocks), generator=self.gen)
        per = int(math.ceil(len(blocks) / self.n))
        return [torch.cat([blocks[j] for j in perm[i:i + per].tolist()])
                for i in range(0, len(blocks), per)]

    def epoch(self):
        if self.full:
            yield None
            return
        p = self.p
        if self.mode == 'blocks':
            if self.train_only:
                for idx in self._block_chunks(p.train):
                    rows = p.train.take(idx)
                    yield rows, rows
                return
            member = torch.full((len(p.coll),), -1, dtype=torch.long)
            chunks = self._block_chunks(p.coll)
            for b, cidx in enumerate(chunks):
                member[cidx] = b
            train_batch = member[self._coll_of_train]
            for b, cidx in enumerate(chunks):
                yield p.train.take(torch.nonzero(train_batch == b).flatten()), p.coll.take(cidx)
            return
        tr_chunks = torch.randperm(len(p.train), generator=self.gen).chunk(self.n)
        if self.train_only:
            for idx in tr_chunks:
                rows = p.train.take(idx)
                yield rows, rows
        else:
            co_chunks = torch.randperm(len(p.coll), generator=self.gen).chunk(self.n)
            for idx, cidx in zip(tr_chunks, co_chunks):
                yield p.train.take(idx), p.coll.take(cidx)
