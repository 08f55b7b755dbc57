"""Consistency of an observer from its normalised innovations (NIS): a sliding chi-square band
(the model-mismatch signal a node WARNs on) and tumbling-window summaries (python floats).

Over a window, sum NIS ~ chi2(dof) with dof = the number of scalar measurements in it (variable
dt and dropped channels are handled). A window is out of band when the sum leaves
[chi2_{alpha/2}(dof), chi2_{1-alpha/2}(dof)]; quantiles by Wilson-Hilferty (no scipy).
"""
import math
from collections import deque
from statistics import NormalDist

import numpy as np

_ND = NormalDist()


def chi2_quantile(p: float, dof: float) -> float:
    """Wilson-Hilferty chi-square quantile (relative error < 0.1 % at dof 200, < 0.5 % at 100,
    ~2 % in the 0.05 % lower tail at dof 20; checked against exact values in the tests)."""
    zq = _ND.inv_cdf(p)
    a = 2.0 / (9.0 * dof)
    return dof * max(1.0 - a + zq * math.sqrt(a), 0.0) ** 3


class NISMonitor:
    """Sliding window of `window` seconds; reports once `min_fill` of it is covered (a partly
    filled window uses its own dof, so a gross mismatch is flagged well before a full window)."""

    def __init__(self, window: float = 1.0, alpha: float = 1e-3, min_fill: float = 0.25):
        if not (window > 0 and 0 < alpha < 1 and 0 < min_fill <= 1):
            raise ValueError('NISMonitor: window > 0, 0 < alpha < 1, 0 < min_fill <= 1')
        self.window, self.alpha, self.min_fill = float(window), float(alpha), float(min_fill)
        self.buf = deque()
        self.sum, self.dof = 0.0, 0
        self._band = {}

    def band(self, dof: int):
        if dof not in self._band:
            self._band[dof] = (chi2_quantile(0.5 * self.alpha, dof),
                               chi2_quantile(1.0 - 0.5 * self.alpha, dof))
        return self._band[dof]

    def update(self, t: float, nis: float, n: int):
        """Add one sample; returns (out_of_band, nis_sum, dof)."""
        self.buf.append((t, nis, n))
        self.sum += nis
        self.dof += n
        while self.buf and self.buf[0][0] <= t - self.window:
            _, a, b = self.buf.popleft()
            self.sum -= a
            self.dof -= b
        if self.dof <= 0 or t - self.buf[0][0] < self.min_fill * self.window - 1e-12:
            return False, self.sum, self.dof
        lo, hi = self.band(self.dof)
        return (self.sum < lo or self.sum > hi), self.sum, self.dof


def window_flags(t, nis, n, window: float = 1.0, alpha: float = 1e-3, t0=None):
    """Tumbling windows from t0: [(t_start, out_of_band)] for every full window."""
    t, nis, n = np.asarray(t), np.asarray(nis, dtype=float), np.asarray(n)
    t0 = t[0] if t0 is None else t0
    mon = NISMonitor(window, alpha)
    flags = []
    for lo_t in np.arange(t0, t[-1] + 1e-9, window):
        if lo_t + window > t[-1] + 1e-9:
            break
        sel = (t >= lo_t - 1e-9) & (t < lo_t + window - 1e-9) & np.isfinite(nis)
        if sel.sum() < 2:
            continue
        lo, hi = mon.band(int(np.sum(n[sel])))
        s = float(np.sum(nis[sel]))
        flags.append((float(lo_t), bool(s < lo or s > hi)))
    return flags


def first_alarm(t, nis, n, t_from: float, window: float = 1.0, alpha: float = 1e-3,
                min_fill: float = 0.25) -> float:
    """Seconds from t_from to the first out-of-band flag of the sliding monitor (inf if none)."""
    mon = NISMonitor(window, alpha, min_fill)
    for ti, a, b in zip(np.asarray(t).tolist(), np.asarray(nis).tolist(), np.asarray(n).tolist()):
        if ti < t_from or a != a:
            continue
        if mon.update(ti, a, int(b))[0]:
            return ti - t_from
    return math.inf
