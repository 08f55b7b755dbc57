"""L-BFGS whose inverse-Hessian product is taken in compact (matrix) form.

torch.optim.LBFGS applies the curvature history with the two-loop recursion: a dot and an axpy
per stored pair, in both loops, each a separate pass over one n-vector. With the paper net
(118 295 parameters) and `history_size: 50` the history is 47 MB, larger than this machine's
32 MB L3, so those 200 small passes run at memory speed (5.0-5.7 ms per iteration, measured in
`bench stage_overhead`), more than half the sparse cells' objective floor per iteration.

`CompactLBFGS` keeps the same iteration, line search, stopping rules and state counters as
torch's (it subclasses it and reuses its parameter helpers and strong-Wolfe search) and changes
only how H·g is formed: the pairs sit as rows of one (2m, n) buffer, and

    H g = gamma g + [S  gamma Y] M [S^T g; gamma Y^T g],
    M = [[R^-T (D + gamma Y^T Y) R^-1, -R^-T], [-R^-1, 0]]

(Byrd, Nocedal & Schnabel 1994, the compact representation of the inverse BFGS matrix; R the
upper triangle of S^T Y, D its diagonal, gamma = s^T y / y^T y of the newest pair, torch's
H_diag). Per iteration that reads the history twice, as two matrix-vector products: [S Y]^T g
(the new pair's inner products with the old pairs follow from it and the last iteration's, as
differences) and the combination. The m x m algebra runs in float64. In exact arithmetic the
direction is the two-loop's; in float32 it agrees to rounding (test_lbfgs), so a long run
follows a different, equally valid trajectory. Measured (bench stage_overhead): 0.8-0.9x the
two-loop's time per direction in a tight loop, more inside a run (the objective evicts the
history from the L3 between directions), L-BFGS's own work per iteration 0.80-0.95x.
"""
import time

import torch
from torch.optim.lbfgs import _strong_wolfe

__all__ = ['CompactLBFGS', 'CompactMemory']

# torch.optim.LBFGS's curvature condition for storing a pair
_MIN_CURVATURE = 1e-10


class CompactMemory:
    """The newest m curvature pairs: steps s in rows 0..m-1 of one buffer, gradient changes y in
    rows m..2m-1, by slot (a ring: a new pair takes the oldest pair's slot), with their inner
    products by slot in float64 (sy[i, j] = s_i . y_j for i no newer than j; yy symmetric)."""

    def __init__(self, n: int, m: int, like: torch.Tensor):
        self.m = m
        self.buf = like.new_zeros(2 * m, n)
        self.sy = torch.zeros(m, m, dtype=torch.float64)
        self.yy = torch.zeros(m, m, dtype=torch.float64)
        self.order: list[int] = []          # slots, oldest first
        self.prev = (torch.zeros(m, dtype=torch.float64),) * 2   # products at the last g
        self.gamma = 1.0                     # torch's H_diag: 1 until a pair is stored

    def __len__(self) -> int:
        return len(self.order)

    def push(self, g, s, y, ys) -> tuple:
        """Stores (s, y) and returns (S^T g, Y^T g) by slot over the new history, from one read
        of the old history (`products`). The new pair's inner products with the old pairs are
        differences, s_i.y = s_i.g - s_i.g_prev and y_i.y = y_i.g - y_i.g_prev, with the
        products at g_prev kept from the last call (a matrix product with g and y as columns
        reads the history once too, but runs several times slower in torch's CPU BLAS)."""
        m = self.m
        prev_sg, prev_yg = self.prev
        sg, yg = self.products(g)
        slot = self.order.pop(0) if len(self.order) == m else len(self.order)
        old = torch.tensor(self.order, dtype=torch.long)
        self.sy[old, slot] = sg[old] - prev_sg[old]
        new_yy = yg[old] - prev_yg[old]
        self.yy[old, slot] = new_yy
        self.yy[slot, old] = new_yy
        self.buf[slot].copy_(s)
        self.buf[m + slot].copy_(y)
        yy_new = float(y.dot(y))
        self.sy[slot, slot] = float(ys)
        self.yy[slot, slot] = yy_new
        self.order.append(slot)
        self.gamma = float(ys) / yy_new
        sg[slot], yg[slot] = float(s.dot(g)), float(y.dot(g))
        self.prev = (sg, yg)
        return sg, yg

    def products(self, g) -> tuple:
        """(S^T g, Y^T g) by slot, float64 (one read of the history), kept for the next `push`."""
        c = (self.buf @ g).double()
        self.prev = (c[:self.m], c[self.m:])
        return self.prev

    def direction(self, g, sg, yg) -> torch.Tensor:
        """-H g from the products of `products`/`push` (one more pass over the history)."""
        gam = self.gamma
        if not self.order:
            return g.mul(-gam)
        o = torch.tensor(self.order, dtype=torch.long)
        r = self.sy[o][:, o].triu()
        a, b = sg[o].unsqueeze(1), yg[o].unsqueeze(1)
        p = torch.linalg.solve_triangular(r, a, upper=True)
        inner = (torch.diag(r.diagonal()) + gam * self.yy[o][:, o]) @ p - gam * b
        top = torch.linalg.solve_triangular(r.T, inner, upper=False)
        coef = torch.zeros(2 * self.m, dtype=torch.float64)
        coef[o] = top.squeeze(1)
        coef[self.m + o] = -gam * p.squeeze(1)
        return (coef.to(g.dtype) @ self.buf).add_(g, alpha=gam).neg_()

    def next_direction(self, g, g_prev, d, t) -> torch.Tensor:
        """torch.optim.LBFGS's memory update (the pair stored when s.y > 1e-10), then -H g."""
        y = g.sub(g_prev)
        s = d.mul(t)
        ys = y.dot(s)
        if ys > _MIN_CURVATURE:
            sg, yg = self.push(g, s, y, ys)
        else:
            sg, yg = self.products(g)
        return self.direction(g, sg, yg)


class CompactLBFGS(torch.optim.LBFGS):
    """torch.optim.LBFGS (same arguments, iteration, strong-Wolfe search, stopping rules and
    `n_iter` / `func_evals` state) with the inverse-Hessian product in compact form; the state's
    `direction_s` adds up the seconds spent forming the directions."""

    def _search(self, closure, loss, flat_grad, t, d, gtd, evals_left, last):
        """The step along d as torch's: strong Wolfe, or a fixed step re-evaluated unless it is
        the last iteration. Returns (loss, flat_grad, t, evaluations)."""
        group = self.param_groups[0]
        if group['line_search_fn'] is not None:
            if group['line_search_fn'] != 'strong_wolfe':
                raise RuntimeError("only 'strong_wolfe' is supported")
            x_init = self._clone_param()

            def obj_func(x, t, d):
                return self._directional_evaluate(closure, x, t, d)

            loss, flat_grad, t, evals = _strong_wolfe(obj_func, x_init, t, d, loss, flat_grad,
                                                      gtd, max_ls=evals_left)
            self._add_grad(t, d)
            return loss, flat_grad, t, evals
        self._add_grad(t, d)
        if last:
            return loss, flat_grad, t, 0
        with torch.enable_grad():
            loss = float(closure().detach())
        return loss, self._gather_flat_grad(), t, 1

    @torch.no_grad()
    def step(self, closure):  # type: ignore[override]
        closure = torch.enable_grad()(closure)
        group = self.param_groups[0]
        lr, max_iter, max_eval = float(group['lr']), group['max_iter'], group['max_eval']
        tol_grad, tol_change = group['tolerance_grad'], group['tolerance_change']
        state = self.state[self._params[0]]
        state.setdefault('func_evals', 0)
        state.setdefault('n_iter', 0)
        state.setdefault('direction_s', 0.0)     # seconds spent on the directions (benchmarks)
        orig_loss = closure()
        loss = float(orig_loss)
        current_evals = 1
        state['func_evals'] += 1
        flat_grad = self._gather_flat_grad()
        if flat_grad.abs().max() <= tol_grad:
            return orig_loss
        d, t, mem = state.get('d'), state.get('t'), state.get('memory')
        prev_flat_grad = state.get('prev_flat_grad')
        prev_loss = state.get('prev_loss')
        n_iter = 0
        while n_iter < max_iter:
            n_iter += 1
            state['n_iter'] += 1
            t_dir = time.perf_counter()
            if state['n_iter'] == 1:
                mem = CompactMemory(flat_grad.numel(), group['history_size'], flat_grad)
                d = flat_grad.neg()
            else:
                d = mem.next_direction(flat_grad, prev_flat_grad, d, t)
            state['direction_s'] += time.perf_counter() - t_dir
            if prev_flat_grad is None:
                prev_flat_grad = flat_grad.clone(memory_format=torch.contiguous_format)
            else:
                prev_flat_grad.copy_(flat_grad)
            prev_loss = loss
            t = min(1.0, 1.0 / flat_grad.abs().sum()) * lr if state['n_iter'] == 1 else lr
            gtd = flat_grad.dot(d)
            if gtd > -tol_change:
                break
            loss, flat_grad, t, ls_evals = self._search(closure, loss, flat_grad, t, d, gtd,
                                                        max_eval - current_evals,
                                                        n_iter == max_iter)
            current_evals += ls_evals
            state['func_evals'] += ls_evals
            if n_iter == max_iter or current_evals >= max_eval \
                    or flat_grad.abs().max() <= tol_grad \
                    or d.mul(t).abs().max() <= tol_change or abs(loss - prev_loss) < tol_change:
                break
        state.update(d=d, t=t, memory=mem, prev_flat_grad=prev_flat_grad, prev_loss=prev_loss)
        return orig_loss
