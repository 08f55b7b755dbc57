"""UDE parameter recovery: what a learned damping curve g(v) says about the damping c_n (numpy).

`ude_recovery(v, g, c_n)` is the one implementation (the study's Table 7 and
`ContactModel.recover_c_n` both use it):
    c_n_hat   least-squares slope of g against v through the origin, sum(v g) / sum(v^2)
              (g(0) = 0 for a damping force),
    rel_err   |c_n_hat - c_n| / c_n (when the true c_n is given),
    a, b, c   least-squares cubic g ~ a v + b v^2 + c v^3 (no intercept): b, c measure non-linearity,
    cv_g      coefficient of variation std/|mean| of the local slope g(v)/v over |v| >= 10 % of
              max|v| (0 for a perfectly linear g), population std,
    corr      Pearson correlation of g(v) with c_n v over the grid (when c_n is given).
"""
from typing import Dict, Optional

import numpy as np


def ude_recovery(v, g, c_n: Optional[float] = None, linear_floor: float = 0.1) -> Dict[str, float]:
    v = np.asarray(v, dtype=np.float64).ravel()
    g = np.asarray(g, dtype=np.float64).ravel()
    if v.shape != g.shape or v.size < 4:
        raise ValueError(f'ude_recovery: need matching v, g with >= 4 points, got {v.shape}, {g.shape}')
    slope = float(np.dot(v, g) / np.dot(v, v))
    design = np.stack([v, v ** 2, v ** 3], axis=1)
    (a, b, c), *_ = np.linalg.lstsq(design, g, rcond=None)
    keep = np.abs(v) >= linear_floor * np.max(np.abs(v))
    local = g[keep] / v[keep]
    mean_local = float(np.mean(local))
    cv = float(np.std(local) / abs(mean_local)) if mean_local != 0 else float('nan')
    out = {'c_n_hat': float(slope), 'a': float(a), 'b': float(b), 'c': float(c), 'cv_g': cv}
    if c_n is not None:
        c_n = float(c_n)
        out['rel_err'] = abs(float(slope) - c_n) / c_n
        ref = c_n * v
        out['corr'] = float(np.corrcoef(g, ref)[0, 1]) if np.std(g) > 0 else float('nan')
    return out
