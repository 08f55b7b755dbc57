"""ROS-free core of the estimator's `observer` mode: the process-model prior, the zero-order hold of
the applied force at the measured state's stamp, and the online observer (observer.ContactEKF with
its NIS consistency monitor) of one stream.

- `load_prior(path)`: no path: the classical LuGre EKF (`ClassicalPrior`: damping prior c_n of the
  material, or the `c_prior` parameter); a dynamics checkpoint (`trainer --method dynamics`,
  models.dynamics): the learned process model (`DynamicsPrior`: c_hat(e), the learned nonlinear
  damping and residual of the descriptor). A time-indexed (trajectory) checkpoint is refused with
  the reason.
- `ForceSync`: F_ext at a state sample's stamp = the newest force sample stamped at or before it
  (zero-order hold). A state sample waits (in order) until a force stamped at or after it has come,
  or until the stream has moved `max_age` past it, or it has waited `max_age` of steady time; it is
  then released with the held force, or as stale when that force is older than `max_age` (or none
  came): the node drops a stale sample (counted `stale_force`), never estimates it with a force it
  does not know.
- `ObserverMode`: one EKF per (prior, material); its update for each released sample; a gap in the
  input longer than `restart_after_s` (or a stale sample) restarts the filter from the next
  measurement, keeping the damping estimate.
"""
import math
from collections import deque
from dataclasses import dataclass, field
from types import SimpleNamespace
from typing import Optional

from contact_estimator.observer.adaptive_noise import ESTIMATORS, GUESS_WEIGHT
from contact_estimator.observer.prior_check import K_SD
from contact_estimator.physics.lugre import CONE_EPSILON
from contact_estimator.physics.materials import DESCRIPTOR_KEYS, Material

# Layout of the ~/observer std_msgs/Float64MultiArray (one message per estimate; README).
OBSERVER_FIELDS = ('stamp_sec', 'stamp_nanosec', 'damping', 'damping_sigma', 'p_admissible', 'margin',
                   'margin_sigma', 'nis', 'nis_window', 'nis_window_dof', 'nis_out_of_band', 'effect',
                   'effect_sigma')
MEASURABLE = ('delta', 'v', 'z')


def _descriptor(material):
    """(k, sigma0, mu, v_s, name, c_n or None) of a Material or an explicit descriptor dict."""
    if isinstance(material, dict):
        return SimpleNamespace(**{k: float(material[k]) for k in DESCRIPTOR_KEYS}, name='custom', c_n=None)
    return material


class ClassicalPrior:
    """No checkpoint: the classical LuGre process model, damping prior c_n (table) or `c_prior`."""
    method = 'lugre_ekf'
    materials = ()
    checkpoint_info: dict = {}

    def process_model(self, material, c_prior: float, c_prior_std: float):
        from contact_estimator.observer import ProcessModel
        m = _descriptor(material)
        c = c_prior if c_prior > 0 else getattr(m, 'c_n', None)
        if not c:
            raise ValueError('the classical observer needs a damping prior: set c_prior (an explicit '
                             'descriptor has no c_n), or give a dynamics checkpoint (model_path)')
        return ProcessModel.lugre(m, float(c), c_prior_std)


class DynamicsPrior:
    """A dynamics checkpoint: the learned process model of a descriptor (prior c_hat(e))."""
    method = 'dynamics'

    def __init__(self, model):
        self.model = model
        ck = getattr(model, 'checkpoint', {}) or {}
        self.materials = [Material.from_dict(d) for d in ck.get('materials') or []]
        self.checkpoint_info = {'config_hash': ck.get('config_hash', '')}

    def process_model(self, material, c_prior: float, c_prior_std: float):
        from contact_estimator.observer import ProcessModel
        import numpy as np
        d = material if isinstance(material, Material) else \
            np.array([float(material[k]) for k in DESCRIPTOR_KEYS])
        co = self.model.process_coefficients(d)
        if c_prior > 0:
            co['c_prior'] = float(c_prior)
        return ProcessModel.learned(co, c_prior_std)


def load_prior(path: str):
    """ClassicalPrior for '' or a DynamicsPrior; ValueError / FileNotFoundError with the reason."""
    if not path:
        return ClassicalPrior()
    if str(path).endswith('.onnx'):
        raise ValueError(f'{path} is an exported ONNX (time-indexed) model: it runs in mode trajectory '
                         f'(mode:=trajectory backend:=onnx); mode observer takes a dynamics checkpoint')
    from contact_estimator.models.dynamics import load_dynamics
    try:
        model = load_dynamics(path)
    except ValueError as exc:
        if "'contact_estimator.model'" in str(exc):
            raise ValueError(f'{path} is a time-indexed ContactModel checkpoint (the paper\'s models): it '
                             f'cannot observe a push it was not trained on; mode observer needs a dynamics '
                             f'checkpoint (contact-estimator trainer --method dynamics) or none (the '
                             f'classical LuGre EKF); to run it, set mode:=trajectory') from None
        raise
    return DynamicsPrior(model)


@dataclass
class Held:
    """A released state sample: its item, the held force (None: none at or before its stamp), the
    force's age at the sample's stamp [s], and whether that force is too old to use."""
    item: object
    force: Optional[float]
    age_s: float
    stale: bool


class ForceSync:
    """Zero-order hold of the applied force at each state sample's stamp (see the module docstring)."""

    def __init__(self, max_age_s: float, history: int = 256, max_pending: int = 1000):
        if not (math.isfinite(max_age_s) and max_age_s > 0):
            raise ValueError(f'parameter force_max_age must be finite and > 0, got {max_age_s!r}')
        self.max_age_ns = int(round(max_age_s * 1e9))
        self.forces = deque(maxlen=history)          # (stamp ns, F_ext), stamps increasing
        self.pending = deque()                       # (stamp ns, item, steady s at arrival)
        self.max_pending = max_pending

    def reset(self) -> None:
        self.forces.clear()
        self.pending.clear()

    def add_force(self, stamp: int, value: float):
        """('', released) or (reason, []): out_of_order / duplicate force stamps are refused."""
        if self.forces and stamp <= self.forces[-1][0]:
            return ('duplicate' if stamp == self.forces[-1][0] else 'out_of_order'), []
        self.forces.append((stamp, float(value)))
        out = []
        while self.pending and self.pending[0][0] <= stamp:
            out.append(self._release(self.pending.popleft()))
        return '', out

    def add_state(self, stamp: int, item, steady_s: float):
        """Queue a sample; returns the samples released now (in stamp order)."""
        self.pending.append((stamp, item, steady_s))
        out = []
        newest = self.forces[-1][0] if self.forces else None
        while self.pending:
            s0 = self.pending[0][0]
            if (newest is not None and s0 <= newest) or s0 <= stamp - self.max_age_ns \
                    or len(self.pending) > self.max_pending:
                out.append(self._release(self.pending.popleft()))
            else:
                break
        return out

    def flush(self, steady_s: float, wait_s: Optional[float] = None):
        """Release the samples that waited `wait_s` (default max_age) of steady time or more."""
        wait = self.max_age_ns * 1e-9 if wait_s is None else wait_s
        out = []
        while self.pending and steady_s - self.pending[0][2] >= wait:
            out.append(self._release(self.pending.popleft()))
        return out

    def _release(self, entry) -> Held:
        stamp, item, _ = entry
        for f_stamp, value in reversed(self.forces):
            if f_stamp <= stamp:
                age = stamp - f_stamp
                return Held(item, value, age * 1e-9, age > self.max_age_ns)
        return Held(item, None, math.inf, True)


@dataclass
class ObserverSettings:
    """The observer parameters of the node (README, estimator node)."""
    channels: tuple = ('delta', 'v')
    noise: dict = field(default_factory=lambda: {'delta': 0.0, 'v': 0.0, 'z': 0.0})   # 1 sigma; 0 = adapt
    c_prior: float = 0.0
    c_prior_std: float = 0.3
    nis_window: float = 1.0
    nis_alpha: float = 1e-3
    restart_after_s: float = 1.0
    damping_walk: float = 0.001               # observer.process.ProcessNoise.rw_theta
    damping_walk_excitation: float = 3.0      # ProcessNoise.rw_excitation
    noise_estimator: str = 'innovation'       # observer.adaptive_noise.ESTIMATORS
    noise_warmup: int = 30                    # ContactEKF warmup (adaptive noise only)
    noise_guess_weight: float = GUESS_WEIGHT  # observer.adaptive_noise.NoiseAdapter guess_weight
    prior_check_sd: float = K_SD              # observer.prior_check.PriorCheck k_sd (0 = off)

    def __post_init__(self):
        ch = tuple(self.channels)
        if not ch or len(set(ch)) != len(ch) or any(c not in MEASURABLE for c in ch):
            raise ValueError(f'parameter observer_channels must be distinct names of {MEASURABLE}, got {list(ch)}')
        for c in MEASURABLE:
            v = float(self.noise.get(c, 0.0))
            if not (math.isfinite(v) and v >= 0):
                raise ValueError(f'parameter noise_{c} must be finite and >= 0 (0 = estimated), got {v!r}')
        checks = (('c_prior', self.c_prior >= 0), ('c_prior_std', self.c_prior_std > 0),
                  ('nis_window', self.nis_window > 0), ('nis_alpha', 0 < self.nis_alpha < 1),
                  ('damping_walk', self.damping_walk >= 0),
                  ('damping_walk_excitation', self.damping_walk_excitation >= 0),
                  ('noise_guess_weight', self.noise_guess_weight > 0),
                  ('prior_check_sd', self.prior_check_sd >= 0))
        if self.noise_estimator not in ESTIMATORS:
            raise ValueError(f'parameter noise_estimator must be one of {list(ESTIMATORS)}, '
                             f'got {self.noise_estimator!r}')
        if not (isinstance(self.noise_warmup, int) and self.noise_warmup >= 0):
            raise ValueError(f'parameter noise_warmup out of range: {self.noise_warmup!r} (an int >= 0)')
        for name, ok in checks:
            if not (math.isfinite(getattr(self, name)) and ok):
                raise ValueError(f'parameter {name} out of range: {getattr(self, name)!r}')

    def process_noise(self):
        from contact_estimator.observer import ProcessNoise
        return ProcessNoise(rw_theta=float(self.damping_walk),
                            rw_excitation=float(self.damping_walk_excitation))

    @property
    def adaptive(self) -> bool:
        return any(float(self.noise.get(c, 0.0)) <= 0 for c in self.channels)

    def noise_std(self, pm):
        """1 sigma per measured channel: the parameter, or the start guess that the filter then
        adapts online (observer.process.initial_noise_guess: 3 % of F_REF / k for delta, 0.1 % of
        F_REF / sqrt(k m) for v and of v_s for z)."""
        from contact_estimator.observer.process import initial_noise_guess
        guess = dict(zip(self.channels, initial_noise_guess(pm, self.channels)))
        return [float(self.noise.get(c, 0.0)) or guess[c] for c in self.channels]


@dataclass
class ObserverEstimate:
    """One sample's outputs (observer.Estimate plus the state, the cone flag and the NIS window)."""
    f_n: float
    f_t: float
    margin: float
    admissible: bool
    state: tuple
    obs: object                 # observer.Estimate
    nis_window: float
    nis_dof: int
    out_of_band: bool


class ObserverMode:
    """mode observer: the EKF on (delta, v, z, damping) fed by the measured state and F_ext."""
    name = 'observer'
    inputs = ('input_topic', 'force_topic')     # parameters naming the topics this mode subscribes to

    def __init__(self, prior, settings: ObserverSettings):
        self.prior, self.settings = prior, settings
        self.filter = None
        self._material = None
        self.restarts = 0
        self.reset()

    def reset(self) -> None:
        """Forget the stream (~/reset, material change): the next sample starts the filter."""
        from contact_estimator.observer import NISMonitor
        self.monitor = NISMonitor(self.settings.nis_window, self.settings.nis_alpha)
        self.t_prev = self.f_prev = None
        self.theta = None
        self.last_out_of_band = False

    def _build(self, material) -> None:
        from contact_estimator.observer import ContactEKF
        s = self.settings
        pm = self.prior.process_model(material, s.c_prior, s.c_prior_std)
        self.filter = ContactEKF(pm, s.channels, noise_std=s.noise_std(pm), adaptive_R=s.adaptive,
                                 noise=s.process_noise(), noise_estimator=s.noise_estimator,
                                 warmup=s.noise_warmup, noise_guess_weight=s.noise_guess_weight,
                                 prior_check_sd=s.prior_check_sd)
        self._material = material
        self.reset()

    def restart(self) -> None:
        """The next sample restarts the filter from its measurement; the damping estimate is kept."""
        if self.t_prev is None:
            return
        if self.filter is not None and self.filter.x is not None:
            self.theta = list(self.filter.x[3:])
        self.t_prev = None
        self.restarts += 1

    def estimate(self, material, t: float, measured, force: float) -> ObserverEstimate:
        """The estimate of one sample at stamp time t [s] with F_ext(t) = force; ValueError when the
        material has no usable process model or the filter gives a non-finite estimate."""
        if material is not self._material or self.filter is None:
            self._build(material)
        f = self.filter
        y = [measured[MEASURABLE.index(c)] for c in self.settings.channels]
        if self.t_prev is not None and t - self.t_prev > self.settings.restart_after_s:
            self.restart()
        if self.t_prev is None:
            f.reset(y)
            if self.theta is not None:
                f.x[3:] = self.theta
            est = f.outputs()
        else:
            est = f.update(t - self.t_prev, self.f_prev, force, y)
        self.t_prev, self.f_prev = t, force
        if not math.isfinite(est.nis):         # the EKF's divergence guard restarted it
            oob, nis_sum, dof = True, math.inf, est.n_meas
        elif est.n_meas:
            oob, nis_sum, dof = self.monitor.update(t, est.nis, est.n_meas)
        else:
            oob, nis_sum, dof = False, self.monitor.sum, self.monitor.dof
        self.last_out_of_band = oob
        state = (float(f.x[0]), float(f.x[1]), float(f.x[2]))
        vals = (est.f_n, est.f_t, est.sigma_fn, est.sigma_ft, est.c) + state
        if not all(map(math.isfinite, vals)):
            self.restart()
            raise ValueError(f'non-finite observer estimate F_n={est.f_n} F_t={est.f_t} state={state} '
                             f'(filter restarts from the next sample)')
        return ObserverEstimate(est.f_n, est.f_t, est.margin, est.margin >= -CONE_EPSILON, state, est,
                                nis_sum, dof, oob)
