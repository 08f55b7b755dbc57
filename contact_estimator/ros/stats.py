"""Small ROS-free statistics the nodes report: windowed percentiles, rates, counters, running error."""
import collections
import math
import time
from typing import Dict, Iterable, Optional

import numpy as np


class Window:
    """The last `size` samples of a quantity; percentiles over them."""

    def __init__(self, size: int = 4096):
        self._values = collections.deque(maxlen=int(size))
        self.total = 0

    def add(self, value: float) -> None:
        self._values.append(float(value))
        self.total += 1

    def __len__(self) -> int:
        return len(self._values)

    def percentile(self, q: float) -> float:
        if not self._values:
            return float('nan')
        return float(np.percentile(np.fromiter(self._values, float), q))

    def percentiles(self, qs: Iterable[float] = (50, 99)) -> Dict[float, float]:
        if not self._values:
            return {q: float('nan') for q in qs}
        arr = np.fromiter(self._values, float)
        return {q: float(v) for q, v in zip(qs, np.percentile(arr, list(qs)))}


class RateMeter:
    """Events per second over a sliding time window (monotonic clock, or times passed in: the
    estimator passes its node clock, so under use_sim_time the rate is in simulated time)."""

    def __init__(self, window_s: float = 2.0, clock=time.monotonic):
        self.window_s = float(window_s)
        self._clock = clock
        self._times = collections.deque()

    def tick(self, now: Optional[float] = None) -> None:
        self._times.append(self._clock() if now is None else now)

    def rate(self, now: Optional[float] = None) -> float:
        now = self._clock() if now is None else now
        while self._times and self._times[0] < now - self.window_s:
            self._times.popleft()
        if len(self._times) < 2:
            return 0.0
        return (len(self._times) - 1) / max(self._times[-1] - self._times[0], 1e-9)

    def span(self, now: Optional[float] = None) -> float:
        """Seconds from the oldest event still in the window to `now` (0 when empty)."""
        now = self._clock() if now is None else now
        self.rate(now)
        return now - self._times[0] if self._times else 0.0

    def reset(self) -> None:
        self._times.clear()


class RunningError:
    """Running RMS of (measured - predicted), per channel: cumulative and over the last `window` samples,
    and the recent RMS normalised by the recent RMS of the measured values (the model-mismatch signal).

    It cannot overflow: squares are products (a float product gives inf, never OverflowError), a
    sample with a non-finite square is counted in `skipped` and left out, and the cumulative value is
    a running mean of squares (bounded by the largest square), not a sum. Pure Python on purpose:
    it runs once per estimated sample (numpy's per-call overhead is larger than the arithmetic for 3
    channels)."""

    def __init__(self, channels: int = 3, window: int = 100):
        self.channels = channels
        self._mean_sq = [0.0] * channels
        self.count = 0
        self.skipped = 0
        self._recent = collections.deque(maxlen=int(window))

    def add(self, measured, predicted) -> None:
        sq, msq = [], []
        for m, p in zip(measured, predicted):
            m = float(m)
            d = m - float(p)
            d2, m2 = d * d, m * m
            if not (math.isfinite(d2) and math.isfinite(m2)):
                self.skipped += 1
                return
            sq.append(d2)
            msq.append(m2)
        self.count += 1
        mean, n = self._mean_sq, self.count
        for i, v in enumerate(sq):
            mean[i] += (v - mean[i]) / n
        self._recent.append((tuple(sq), tuple(msq)))

    def rms(self) -> np.ndarray:
        if not self.count:
            return np.full(self.channels, np.nan)
        return np.sqrt(np.asarray(self._mean_sq))

    @property
    def recent_count(self) -> int:
        return len(self._recent)

    def recent_rms(self) -> np.ndarray:
        if not self._recent:
            return np.full(self.channels, np.nan)
        return np.sqrt(np.mean(np.asarray([sq for sq, _m in self._recent]), axis=0))

    def recent_nrms(self) -> np.ndarray:
        """Recent RMS error / recent RMS of the measured values, per channel (nan: no samples, or
        a channel whose measured values were all 0)."""
        if not self._recent:
            return np.full(self.channels, np.nan)
        arr = np.asarray(self._recent)              # (n, 2, channels)
        err, meas = np.sqrt(arr[:, 0].mean(axis=0)), np.sqrt(arr[:, 1].mean(axis=0))
        with np.errstate(divide='ignore', invalid='ignore'):
            return np.where(meas > 0, err / np.where(meas > 0, meas, 1.0), np.nan)

    def reset(self) -> None:
        self._mean_sq = [0.0] * self.channels
        self.count = 0
        self.skipped = 0
        self._recent.clear()


def summarize(values, qs=(50, 99)) -> Dict[str, float]:
    """count, mean, min, max and the given percentiles of an array (JSON-able floats)."""
    arr = np.asarray(values, dtype=float)
    if arr.size == 0:
        return {'count': 0}
    out = {'count': int(arr.size), 'mean': float(arr.mean()), 'min': float(arr.min()),
           'max': float(arr.max())}
    for q, v in zip(qs, np.percentile(arr, list(qs))):
        out[f'p{q:g}'] = float(v)
    return out
