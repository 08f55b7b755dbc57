"""Adaptive Tsitouras 5(4) Runge-Kutta (Tsit5), batched, float64, numpy.

One small public entry point, `solve_tsit5(f, y0, t_eval, rtol, atol)`, in the spirit of torchode:
the tableau, the step-size controller and the solution record are separate pieces below.
The batch shares one step size (the error norm is the worst over the batch), and steps are
shortened to land exactly on every requested output time (no interpolation error at outputs).
Tableau from Tsitouras (2011), with the corrected sign of the last error weight (see
SciML/OrdinaryDiffEq.jl#1654), as in torchode and diffrax.
"""
from dataclasses import dataclass
from typing import Callable

import numpy as np

# --- tableau -----------------------------------------------------------------------------------
C = np.array([0.0, 0.161, 0.327, 0.9, 0.9800255409045097, 1.0, 1.0])
A = [
    [],
    [0.161],
    [-0.008480655492356989, 0.335480655492357],
    [2.8971530571054935, -6.359448489975075, 4.3622954328695815],
    [5.325864828439257, -11.748883564062828, 7.4955393428898365, -0.09249506636175525],
    [5.86145544294642, -12.92096931784711, 8.159367898576159, -0.071584973281401,
     -0.02826905039406838],
    [0.09646076681806523, 0.01, 0.4798896504144996, 1.379008574103742, -3.290069515436081,
     2.324710524099774],
]
B = np.array(A[6] + [0.0])
B_ERR = np.array([0.00178001105222577714, 0.0008164344596567469, -0.007880878010261995,
                  0.1447110071732629, -0.5823571654525552, 0.45808210592918697, -1.0 / 66.0])
ORDER = 5


# --- step-size controller ----------------------------------------------------------------------
@dataclass
class IntegralController:
    rtol: float = 1e-8
    atol: float = 1e-8
    safety: float = 0.9
    factor_min: float = 0.2
    factor_max: float = 10.0

    def error_norm(self, err, y_old, y_new) -> float:
        scale = self.atol + self.rtol * np.maximum(np.abs(y_old), np.abs(y_new))
        # RMS over state components per batch item, worst item decides
        return float(np.max(np.sqrt(np.mean((err / scale) ** 2, axis=-1))))

    def factor(self, norm: float) -> float:
        if norm == 0.0:
            return self.factor_max
        return float(np.clip(self.safety * norm ** (-1.0 / ORDER), self.factor_min, self.factor_max))


# --- solution ----------------------------------------------------------------------------------
@dataclass
class Solution:
    t: np.ndarray          # (T,)
    y: np.ndarray          # (batch, T, dim)
    n_steps: int
    n_accepted: int
    n_f_evals: int
    success: bool
    message: str = ''


def _initial_step(f, t0, y0, f0, rtol, atol):
    """Hairer & Wanner's starting step heuristic (II.4)."""
    scale = atol + rtol * np.abs(y0)
    d0 = np.sqrt(np.mean((y0 / scale) ** 2))
    d1 = np.sqrt(np.mean((f0 / scale) ** 2))
    h0 = 1e-6 if d0 < 1e-5 or d1 < 1e-5 else 0.01 * d0 / d1
    y1 = y0 + h0 * f0
    d2 = np.sqrt(np.mean(((f(t0 + h0, y1) - f0) / scale) ** 2)) / h0
    h1 = max(1e-6, h0 * 1e-3) if max(d1, d2) <= 1e-15 else (0.01 / max(d1, d2)) ** (1.0 / ORDER)
    return min(100 * h0, h1)


def solve_tsit5(f: Callable[[float, np.ndarray], np.ndarray], y0: np.ndarray, t_eval: np.ndarray,
                rtol: float = 1e-8, atol: float = 1e-8, max_steps: int = 200000) -> Solution:
    """Integrate dy/dt = f(t, y) for y0 of shape (batch, dim), reporting y at every t_eval."""
    y = np.array(y0, dtype=np.float64)
    if y.ndim == 1:
        y = y[None]
    t_eval = np.asarray(t_eval, dtype=np.float64)
    if t_eval.ndim != 1 or len(t_eval) < 1 or np.any(np.diff(t_eval) <= 0):
        raise ValueError('t_eval must be a 1-D strictly increasing array')
    ctl = IntegralController(rtol=rtol, atol=atol)
    out = np.empty((y.shape[0], len(t_eval), y.shape[1]))
    out[:, 0] = y
    t = float(t_eval[0])
    k1 = f(t, y)
    n_f = 1
    h = _initial_step(f, t, y, k1, rtol, atol)
    n_f += 1
    n_steps = n_acc = 0
    i_out = 1
    t_end = float(t_eval[-1])
    stages = [None] * 7
    while i_out < len(t_eval):
        if n_steps >= max_steps:
            return Solution(t_eval, out, n_steps, n_acc, n_f, False,
                            f'max_steps={max_steps} reached at t={t:.6g}')
        t_target = float(t_eval[i_out])
        h_try = min(h, t_target - t)
        landing = h_try >= t_target - t - 1e-14 * max(1.0, abs(t_end))
        stages[0] = k1
        for s in range(1, 7):
            ys = y + h_try * sum(a * stages[j] for j, a in enumerate(A[s]))
            stages[s] = f(t + C[s] * h_try, ys)
        n_f += 6
        n_steps += 1
        y_new = y + h_try * sum(b * stages[j] for j, b in enumerate(B[:6]))
        err = h_try * sum(b * stages[j] for j, b in enumerate(B_ERR))
        norm = ctl.error_norm(err, y, y_new)
        if not np.isfinite(norm):
            h = h_try * ctl.factor_min
            continue
        if norm <= 1.0:
            n_acc += 1
            t = t_target if landing else t + h_try
            y = y_new
            k1 = stages[6]   # first-same-as-last: stage 7 is f(t + h, y_new)
            if landing:
                out[:, i_out] = y
                i_out += 1
            h_next = h_try * ctl.factor(norm)
            # a step shortened to land on an output time does not shrink the controller's proposal
            h = max(h, h_next) if h_try < h else h_next
        else:
            h = h_try * max(ctl.factor_min, ctl.factor(norm))
    return Solution(t_eval, out, n_steps, n_acc, n_f, True)
