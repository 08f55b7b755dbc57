"""The observer's per-sample output (`Estimate`) and the offline driver `run_filter` (shared by
the EKF and the UKF)."""
from dataclasses import dataclass

import numpy as np


@dataclass
class Estimate:
    """Per-sample outputs of the observer. effect / sigma_effect: the online scale of the learned
    effect (1 = as learned; NaN unless two parameters adapt)."""
    f_n: float
    f_t: float
    sigma_fn: float
    sigma_ft: float
    margin: float
    sigma_margin: float
    p_admissible: float
    c: float
    sigma_c: float
    effect: float
    sigma_effect: float
    nis: float
    n_meas: int


ESTIMATE_FIELDS = tuple(Estimate.__dataclass_fields__)


def run_filter(filt, t, f_ext, measured, start: int = 0) -> dict:
    """Run a filter (ContactEKF or ContactUKF) over a stream; measured (T, 3) columns (delta, v,
    z) are picked by filt.idx. Returns {field of Estimate: (T,) array}, NaN before `start`."""
    T = len(t)
    cols = np.asarray(measured, dtype=np.float64)[:, list(filt.idx)].tolist()
    tl = np.asarray(t, dtype=np.float64).tolist()
    fl = np.asarray(f_ext, dtype=np.float64).tolist()
    filt.reset(cols[start])
    rows = [filt.outputs()]
    for i in range(start + 1, T):
        rows.append(filt.update(tl[i] - tl[i - 1], fl[i - 1], fl[i], cols[i]))
    arr = np.array([[getattr(r, k) for k in ESTIMATE_FIELDS] for r in rows], dtype=np.float64)
    out = {}
    for j, key in enumerate(ESTIMATE_FIELDS):
        col = np.full(T, np.nan)
        col[start:] = arr[:, j]
        out[key] = col
    return out
