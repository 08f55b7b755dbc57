"""ROS-free core of the estimator node: model loading, material resolution, input checks, estimation
modes, statistics (the diagnostics rules: ros/health.py).

- `load_model`: a trainer checkpoint (.pt; backends numpy, torch) or an exported .onnx (backend onnx:
  `contact-estimator export`, models/export.py).
- `MODES`: how an estimate is made. `observer` (default, ros/observer_core.py): an EKF on the
  measured state with the applied force as input (classical LuGre, or a learned dynamics checkpoint);
  `trajectory` (the paper's time-indexed models): the model's state at t = stamp - onset; the
  measured state is only compared with it (the mismatch signal). A mode names the input topic
  parameters it subscribes to (`inputs`). `load_model(path, backend, mode)` refuses a checkpoint of
  the other mode, naming why.

- `resolve_material`: an explicit descriptor (k, sigma0, mu, v_s all > 0) or a name looked up in the
  model's table, then config/materials.yaml. A descriptor that is only partly given raises
  `DescriptorPending` (not an error: ordinary SetParameters sets one value at a time).
- `InputLimits`: the physical range of each measured channel. Defaults are wide bounds around the
  material table (config/materials.yaml under config/dataset.yaml's forcing reaches |delta| <= 0.50 m,
  |v| <= 2.9 m/s, |z| <= v_s <= 0.015 m): |delta| <= 10 m, |v| <= 100 m/s, |z| <= 1 m. A value
  outside is dropped as `out_of_range`, so no finite but absurd value (1e30, 1.5e154) reaches the
  model or the statistics.
- `OnsetClock`: t = stamp - first stamp, with duplicate / out-of-order detection.
- `EstimatorStats`: drop counters by reason, latency windows, running state error, and the
  diagnostics key/values with the status level and message.
"""
import math
import time
from dataclasses import dataclass
from typing import Dict, Mapping, Optional, Sequence, Tuple

from contact_estimator.config import file_sha256
from contact_estimator.physics.lugre import STATE_NAMES
from contact_estimator.physics.materials import DESCRIPTOR_KEYS, load_materials, lookup
from contact_estimator.ros.health import MISMATCH_WINDOW
from contact_estimator.ros.observer_core import ObserverMode, ObserverSettings, load_prior
from contact_estimator.ros.stats import RateMeter, RunningError, Window

SAMPLE_DROP_REASONS = ('no_model', 'no_material', 'wrong_frame', 'malformed', 'non_finite',
                       'out_of_range', 'out_of_order', 'duplicate', 'inference_error', 'stale_force')
# applied-force messages refused (observer mode): counted, the held force stays
FORCE_REASONS = ('force_malformed', 'force_non_finite', 'force_wrong_frame', 'force_out_of_order')
REASONS = SAMPLE_DROP_REASONS + ('unknown_material',) + FORCE_REASONS
DEFAULT_LIMITS = {'delta': 10.0, 'v': 100.0, 'z': 1.0}
BACKENDS = ('numpy', 'torch', 'onnx')


class DescriptorPending(Exception):
    """The explicit descriptor is partly given: the missing keys are still 0."""

    def __init__(self, missing: Sequence[str]):
        self.missing = list(missing)
        super().__init__(f'explicit material descriptor incomplete: {", ".join(self.missing)} still 0 '
                         f'(it takes effect once k, sigma0, mu, v_s are all > 0)')


def load_model(path: str, backend: str = 'numpy', mode: str = 'trajectory', device: str = 'cpu'):
    """(model, info dict) or raises ValueError/FileNotFoundError with the reason. Mode observer: no
    path (the classical LuGre EKF) or a dynamics checkpoint. Mode trajectory: backend onnx needs an
    .onnx file written by `contact-estimator export`; numpy and torch a trainer checkpoint."""
    if mode == 'observer':
        prior = load_prior(path)
        info = {'model_path': str(path), 'method': prior.method,
                'checkpoint_sha256': file_sha256(path)[:16] if path else '',
                'config_hash': str(prior.checkpoint_info.get('config_hash', ''))}
        return prior, info
    if not path:
        raise ValueError('no model_path set (mode trajectory needs a trainer checkpoint)')
    onnx_file = str(path).endswith('.onnx')
    if backend == 'onnx':
        from contact_estimator.models.export import OnnxContactModel
        if not onnx_file:
            raise ValueError(f'backend onnx needs an .onnx file (contact-estimator export {path} --onnx '
                             f'OUT.onnx), got {path}')
        model = OnnxContactModel.load(path)
    else:
        from contact_estimator.models.contact_model import ContactModel
        if onnx_file:
            raise ValueError(f'{path} is an exported ONNX model: set backend:=onnx to run it')
        try:
            model = ContactModel.load(path)
            if backend == 'torch':
                model.to(device)          # backend torch on the `device` parameter
        except ValueError as exc:
            if "'contact_estimator.dynamics'" in str(exc):
                raise ValueError(f'{path} is a dynamics checkpoint (trainer --method dynamics): it has no '
                                 f'time-indexed prediction; it runs in mode observer (set mode:=observer)') from None
            raise
    info = {'model_path': str(path), 'method': model.method, 'checkpoint_sha256': file_sha256(path)[:16],
            'config_hash': str(getattr(model, 'checkpoint_info', {}).get('config_hash', ''))}
    return model, info


@dataclass(frozen=True)
class Estimate:
    f_n: float
    f_t: float
    margin: float
    admissible: bool
    state: Tuple[float, float, float]      # predicted delta, v, z


class TrajectoryMode:
    """mode trajectory: the model's state at t = stamp - onset (the measured state is not fed back)."""
    name = 'trajectory'
    inputs = ('input_topic',)               # parameters naming the topics this mode subscribes to

    def __init__(self, model, backend: str):
        self.model, self.backend = model, backend

    def reset(self) -> None:
        """Contact onset reset (~/reset): nothing to forget in this mode."""

    def estimate(self, material, t: float, measured: Sequence[float]) -> Estimate:
        """The estimate at `t`; ValueError when the model gives a non-finite one."""
        pred = self.model.predict(material, t, backend=self.backend)
        est = Estimate(float(pred.f_n), float(pred.f_t), float(pred.margin), bool(pred.admissible),
                       (float(pred.delta), float(pred.v), float(pred.z)))
        if not all(map(math.isfinite, (est.f_n, est.f_t, est.margin) + est.state)):
            raise ValueError(f'non-finite estimate F_n={est.f_n} F_t={est.f_t} state={est.state}')
        return est


MODES = {'observer': ObserverMode, 'trajectory': TrajectoryMode}


def make_mode(mode: str, model, backend: str, settings: ObserverSettings):
    """The estimation mode object of a loaded model (see MODES)."""
    if mode == 'observer':
        return ObserverMode(model, settings)
    return TrajectoryMode(model, backend)


def check_descriptor_value(key: str, value: float) -> None:
    """A descriptor value is 0 (not given) or finite and > 0; ValueError naming it otherwise."""
    if not (math.isfinite(value) and value >= 0.0):
        raise ValueError(f'explicit material descriptor: {key} must be finite and > 0 (0 = not given), '
                         f'got {value!r}')


def resolve_material(name: str, descriptor: Mapping[str, float], model=None):
    """(label, material) for ContactModel.predict: the explicit descriptor, or a name lookup.

    Raises ValueError naming the problem (unknown name, invalid value) and DescriptorPending when
    some but not all of k, sigma0, mu, v_s are given.
    """
    explicit = {key: float(descriptor.get(key, 0.0)) for key in DESCRIPTOR_KEYS}
    for key, value in explicit.items():
        check_descriptor_value(key, value)
    given = [key for key, value in explicit.items() if value > 0.0]
    if given:
        if len(given) < len(explicit):
            raise DescriptorPending([key for key in explicit if key not in given])
        return (name or 'custom'), explicit
    if not name:
        raise ValueError('no material: set material (a name) or the explicit descriptor k, sigma0, mu, v_s')
    tables = ([model.materials] if model is not None else []) + [load_materials()]
    for table in tables:
        try:
            return name, lookup(table, name)
        except KeyError:
            continue
    known = sorted({m.name for table in tables for m in table})
    raise ValueError(f'unknown material {name!r}; known: {known} (or give k, sigma0, mu, v_s)')


def describe_material(material) -> str:
    if material is None:
        return 'none'
    if isinstance(material, dict):
        return ', '.join(f'{k}={v:g}' for k, v in material.items())
    return ', '.join(f'{key}={getattr(material, key):g}' for key in DESCRIPTOR_KEYS)


@dataclass(frozen=True)
class InputLimits:
    """Largest accepted |value| per measured channel (delta [m], v [m/s], z [m])."""
    delta: float = DEFAULT_LIMITS['delta']
    v: float = DEFAULT_LIMITS['v']
    z: float = DEFAULT_LIMITS['z']

    def __post_init__(self):
        for name in STATE_NAMES:
            bound = getattr(self, name)
            if not (math.isfinite(bound) and bound > 0):
                raise ValueError(f'parameter max_abs_{name} must be finite and > 0, got {bound!r}')

    def violation(self, values: Sequence[float]) -> str:
        """'' if every value is within its bound, else a text naming the channels outside."""
        bad = [f'|{name}|={abs(v):.3g} > {getattr(self, name):g}'
               for name, v in zip(STATE_NAMES, values) if not abs(v) <= getattr(self, name)]
        return '; '.join(bad)


def stamp_ns(stamp) -> Tuple[Optional[int], str]:
    """(ns, '') of a builtin_interfaces/Time, or (None, reason) when nanosec is not in [0, 1e9)."""
    sec, nanosec = int(stamp.sec), int(stamp.nanosec)
    if not 0 <= nanosec < 1_000_000_000:
        return None, f'header.stamp.nanosec {nanosec} not in [0, 1e9)'
    return sec * 1_000_000_000 + nanosec, ''


class OnsetClock:
    """Time since contact onset: t = stamp - first accepted stamp; stamps must increase."""

    def __init__(self):
        self.first: Optional[int] = None
        self.last: Optional[int] = None

    def refusal(self, stamp: int) -> Tuple[str, str]:
        """('', '') if `stamp` may follow the last accepted one, else (reason, detail)."""
        if self.last is not None:
            if stamp == self.last:
                return 'duplicate', f'stamp {stamp} ns seen already'
            if stamp < self.last:
                return 'out_of_order', f'stamp {stamp} ns < last {self.last} ns'
        return '', ''

    def t(self, stamp: int) -> float:
        return (stamp - (stamp if self.first is None else self.first)) * 1e-9

    def accept(self, stamp: int) -> None:
        if self.first is None:
            self.first = stamp
        self.last = stamp

    def since_onset(self) -> float:
        return (self.last - self.first) * 1e-9 if self.last is not None else 0.0

    def reset(self) -> None:
        self.first = self.last = None


class EstimatorStats:
    """Counters, latencies and the running state error of one estimator; diagnostics values."""

    def __init__(self, latency_window: int):
        self.counts: Dict[str, int] = {r: 0 for r in REASONS}
        self.received = 0
        self.estimated = 0
        self.inadmissible = 0
        self.rejected_parameters = 0
        self.ignored_inactive = 0            # managed node: samples that came while not active
        self.rate = RateMeter(2.0)           # ticked with the node clock (sim time under use_sim_time)
        self.proc_latency = Window(latency_window)
        self.stamp_latency = Window(latency_window)
        self.error = RunningError(len(STATE_NAMES), window=MISMATCH_WINDOW)
        self._last_status_counts = dict(self.counts)
        self._last_log: Dict[str, float] = {}

    def drop(self, reason: str) -> bool:
        """Count a drop; True when it should be logged (at most once per second and reason)."""
        self.counts[reason] += 1
        now = time.monotonic()
        if now - self._last_log.get(reason, -1e9) >= 1.0:
            self._last_log[reason] = now
            return True
        return False

    def estimate(self, measured, predicted, admissible: bool, t_in_ns: int, stamp: int, now_ns: int) -> None:
        """Count an estimate; `now_ns` (the node clock) - `stamp` is the stamp-to-publish latency."""
        self.estimated += 1
        if not admissible:
            self.inadmissible += 1
        self.error.add(measured, predicted)
        self.proc_latency.add((time.perf_counter_ns() - t_in_ns) * 1e-3)
        self.stamp_latency.add((now_ns - stamp) * 1e-3)

    def new_drops(self) -> Dict[str, int]:
        """Drops by reason since the last call (one diagnostics status to the next)."""
        new = {r: self.counts[r] - self._last_status_counts[r] for r in REASONS}
        self._last_status_counts = dict(self.counts)
        return new

    def values(self, model_info: dict, model_path: str, material_label: str, material,
               pending: str, since_onset: float, now_s: float) -> dict:
        dropped = sum(self.counts[r] for r in SAMPLE_DROP_REASONS)
        proc = self.proc_latency.percentiles((50, 99))
        lat = self.stamp_latency.percentiles((50, 99))
        vals = {
            'input_rate_hz': round(self.rate.rate(now_s), 3),
            'received': self.received, 'estimated': self.estimated, 'dropped': dropped,
            **{f'dropped_{r}': self.counts[r] for r in SAMPLE_DROP_REASONS},
            'descriptors_unknown_material': self.counts['unknown_material'],
            **{f'{r}_messages': self.counts[r] for r in FORCE_REASONS},
            'rejected_parameter_changes': self.rejected_parameters,
            'processing_latency_p50_us': round(proc[50], 2), 'processing_latency_p99_us': round(proc[99], 2),
            'stamp_latency_p50_us': round(lat[50], 2), 'stamp_latency_p99_us': round(lat[99], 2),
            'inadmissible_share': round(self.inadmissible / self.estimated, 6) if self.estimated else 0.0,
            'method': model_info.get('method', ''),
            'checkpoint_sha256': model_info.get('checkpoint_sha256', ''),
            'config_hash': model_info.get('config_hash', ''),
            'model_path': model_info.get('model_path', model_path),
            'material': material_label, 'material_descriptor': describe_material(material),
            'material_pending': pending,
            't_since_onset_s': round(since_onset, 6),
            'state_error_skipped': self.error.skipped,
        }
        rms, recent, nrms = self.error.rms(), self.error.recent_rms(), self.error.recent_nrms()
        for i, name in enumerate(STATE_NAMES):
            vals[f'state_rms_error_{name}'] = float(f'{rms[i]:.6g}')
            vals[f'state_rms_error_recent_{name}'] = float(f'{recent[i]:.6g}')
            vals[f'state_nrms_error_recent_{name}'] = float(f'{nrms[i]:.6g}')
        return vals
