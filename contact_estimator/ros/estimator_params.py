"""Parameters of the estimator nodes (`estimator` and `estimator_lifecycle`: the same set).

Besides these, rclpy declares `use_sim_time` (the node clock follows /clock: rates, staleness,
stamp latency and the diagnostics stamp are then in simulated time) and, for each subscription,
read-only `qos_overrides.<topic>.subscription.{history,depth,reliability,durability}`
(rclpy QoSOverridingOptions; set them at start-up with -p or a params file).
"""
import math

from contact_estimator.observer.adaptive_noise import GUESS_WEIGHT
from contact_estimator.observer.prior_check import K_SD
from contact_estimator.physics.materials import DESCRIPTOR_KEYS
from contact_estimator.ros.estimator_core import BACKENDS, DEFAULT_LIMITS, MODES, InputLimits
from contact_estimator.ros.health import HealthRules
from contact_estimator.ros.node_runtime import Param, check_executor, executor_param
from contact_estimator.ros.observer_core import ForceSync, ObserverSettings

__all__ = ['DYNAMIC', 'MATERIAL_PARAMS', 'NODE_NAME', 'PARAMS', 'PARAM_BY_NAME', 'check_params',
           'observer_settings']

NODE_NAME = 'contact_estimator'
MATERIAL_PARAMS = ('material',) + DESCRIPTOR_KEYS
PARAMS = [
    Param('mode', 'observer', 'str',
          "estimation mode: 'observer' (an EKF on the measured state with the applied force as input: the "
          "classical LuGre model, or the learned dynamics of model_path) | 'trajectory' (the paper's "
          'time-indexed models: state at t = stamp - onset; the measured state is only compared with it)'),
    Param('model_path', '', 'str',
          "observer: a dynamics checkpoint (trainer --method dynamics; '' = classical LuGre EKF); "
          'trajectory: a trainer checkpoint (.pt), or an exported .onnx with backend onnx', dynamic=True),
    Param('material', 'material_3', 'str',
          'material name (model table, then config/materials.yaml); labels an explicit descriptor',
          dynamic=True),
    Param('k', 0.0, 'float', 'explicit descriptor: normal stiffness [N/m] (all four > 0: used instead '
          'of the name lookup; may be set one at a time)', dynamic=True),
    Param('sigma0', 0.0, 'float', 'explicit descriptor: bristle stiffness [N/m]', dynamic=True),
    Param('mu', 0.0, 'float', 'explicit descriptor: friction coefficient [-]', dynamic=True),
    Param('v_s', 0.0, 'float', 'explicit descriptor: Stribeck velocity [m/s]', dynamic=True),
    Param('input_topic', '/contact/material_3/measured_state', 'str',
          'measured state (JointState); subscribed best effort, so reliable and best-effort (sensor data) '
          'publishers both match'),
    Param('force_topic', '/contact/material_3/applied_force', 'str',
          'observer: applied force F_ext (WrenchStamped, force.z), matched to each state sample by header '
          'stamp (zero-order hold); subscribed best effort like input_topic'),
    Param('force_max_age', 0.05, 'float',
          'observer: largest age [s] of the held force at a state stamp; older (or none): the sample is '
          'dropped as stale_force and the observer restarts from the next good one'),
    Param('observer_channels', ['delta', 'v'], 'str[]',
          'observer: measured channels used (subset of delta, v, z; a bristle state z is not measurable '
          'on hardware)'),
    Param('noise_delta', 0.0, 'float', 'observer: sensor 1 sigma of delta [m] (0 = estimated from the innovations)'),
    Param('noise_v', 0.0, 'float', 'observer: sensor 1 sigma of v [m/s] (0 = estimated)'),
    Param('noise_z', 0.0, 'float', 'observer: sensor 1 sigma of z [m] (0 = estimated; used if z is a channel)'),
    Param('noise_estimator', 'innovation', 'str',
          'observer: how an estimated noise is learned: innovation (E[nu^2] - predicted variance) or '
          'residual (post-fit residual^2 + posterior variance)'),
    Param('noise_warmup', 30, 'int',
          'observer: with an estimated noise, filter the first this many samples once more with the '
          'noise learned from them (an underestimated noise at the start leaves z off at rest; 0 = off)'),
    Param('noise_guess_weight', GUESS_WEIGHT, 'float',
          'observer: with an estimated noise, how many samples the start guess weighs in its running mean (> 0)'),
    Param('c_prior', 0.0, 'float',
          'observer: prior damping c_n [N s/m] (0 = the material table, or the learned c_hat(e) of model_path)'),
    Param('c_prior_std', 0.3, 'float', 'observer: prior 1 sigma of log(c / c_prior) (online identification)'),
    Param('prior_check_sd', K_SD, 'float',
          'observer: 0.5 s after the damping starts to be learned, a prior more than this many prior sd '
          'from the estimate is re-centred on it once and the contact so far filtered again (a learned '
          'prior far off for a material off the table; 0 = off)'),
    Param('damping_walk', 0.001, 'float',
          'observer: random walk of log(c) [1/sqrt(s)]: how fast the damping may drift (0 = constant)'),
    Param('damping_walk_excitation', 3.0, 'float',
          'observer: the walk and the damping\'s measurement update run at full rate from this many '
          'noise stds of v (the update: of v beyond 3 sd of its estimate), in proportion below (no '
          'drift and no learning where the stream says nothing about the damping; 0 = always full)'),
    Param('nis_window', 1.0, 'float', 'observer: NIS consistency window [s] (model-mismatch WARN)'),
    Param('nis_alpha', 1e-3, 'float', 'observer: two-sided false-alarm probability of the NIS chi-square band'),
    Param('error_periods', 100.0, 'float',
          'observer: ERROR after this many expected periods without measured state or applied force '
          '(0 = off); the observer restarts from the next sample after such a gap'),
    Param('descriptor_topic', '', 'str',
          "optional: follow the material announced on this latched DiagnosticStatus topic ('' = off; "
          'subscribed reliable, transient local)'),
    Param('frame_id', 'contact', 'str', "expected input frame_id ('' = accept any); outputs copy the input's"),
    Param('max_abs_delta', DEFAULT_LIMITS['delta'], 'float',
          'input range: largest accepted |delta| [m] (table max 0.50 m); beyond: dropped as out_of_range'),
    Param('max_abs_v', DEFAULT_LIMITS['v'], 'float', 'input range: largest accepted |v| [m/s] (table max 2.9)'),
    Param('max_abs_z', DEFAULT_LIMITS['z'], 'float',
          'input range: largest accepted |z| [m] (|z| <= v_s <= 0.015 in the table)'),
    Param('qos_depth', 1000, 'int', 'history depth (KEEP_LAST) of the input subscription and the outputs'),
    Param('wrench_topic', '~/wrench', 'str', 'estimate output (WrenchStamped)'),
    Param('admissibility_topic', '~/admissibility', 'str', 'cone flag + margin output (Vector3Stamped)'),
    Param('state_topic', '~/state', 'str', "predicted / estimated state output (JointState; '' = off)"),
    Param('wrench_sigma_topic', '~/wrench_sigma', 'str',
          "observer: 1 sigma of the wrench (WrenchStamped: force.z = sd F_n, force.x = sd F_t; '' = off)"),
    Param('observer_topic', '~/observer', 'str',
          "observer: damping estimate, its 1 sigma, cone probability, NIS (Float64MultiArray; '' = off)"),
    Param('diagnostics_topic', '/diagnostics', 'str', 'DiagnosticArray output'),
    Param('diagnostics_period', 1.0, 'float', 'diagnostics period [s] (steady time, also under use_sim_time)'),
    Param('expected_rate', 100.0, 'float',
          'expected input rate [Hz] (0 = no rate or staleness rules); the replayed streams are 100 Hz'),
    Param('stale_periods', 50.0, 'float', 'STALE after this many expected periods without input'),
    Param('min_rate_ratio', 0.8, 'float', 'WARN when the input rate is below this times expected_rate'),
    Param('mismatch_warn', 0.4, 'float',
          'WARN when the recent normalised RMS state error of a channel exceeds this (0 = off)'),
    Param('latency_window', 10000, 'int', 'samples kept for the latency percentiles'),
    Param('progress_period', 10.0, 'float', 'log a one-line summary every this many s (0 = never)'),
    Param('backend', 'numpy', 'str',
          "inference: 'numpy' | 'torch' (ContactModel.predict) | 'onnx' (onnxruntime, an exported .onnx)"),
    Param('device', 'cpu', 'str',
          "torch device of backend torch: 'cpu' | 'cuda[:N]' (refused at start-up, with the reason, "
          "when this torch has no such device)"),
    executor_param(),
]
DYNAMIC = {p.name for p in PARAMS if p.dynamic}
PARAM_BY_NAME = {p.name: p for p in PARAMS}


def check_params(p: dict):
    """(InputLimits, HealthRules) of start-up parameters; ValueError naming a parameter that cannot work."""
    if p['mode'] not in MODES:
        raise ValueError(f'parameter mode must be one of {tuple(MODES)}, got {p["mode"]!r}')
    if p['qos_depth'] < 1:
        raise ValueError(f'parameter qos_depth must be >= 1, got {p["qos_depth"]}')
    if p['backend'] not in BACKENDS:
        raise ValueError(f'parameter backend must be one of {BACKENDS}, got {p["backend"]!r}')
    check_executor(p['executor'])
    if p['device'] != 'cpu' and p['backend'] != 'torch':
        raise ValueError(f'parameter device {p["device"]!r} applies to backend torch, got backend '
                         f'{p["backend"]!r}')
    if p['backend'] == 'torch':
        from contact_estimator.models.device import resolve_device
        resolve_device(p['device'])
    if p['diagnostics_period'] <= 0:
        raise ValueError('parameter diagnostics_period must be > 0')
    if p['mode'] == 'observer':
        if p['backend'] != 'numpy':
            raise ValueError(f'parameter backend {p["backend"]!r} applies to mode trajectory; the observer '
                             f'runs in numpy (backend numpy)')
        observer_settings(p)
        ForceSync(p['force_max_age'])
    rules = HealthRules(p['expected_rate'], p['stale_periods'], p['min_rate_ratio'], p['mismatch_warn'],
                        p['error_periods'] if p['mode'] == 'observer' else 0.0)
    return InputLimits(p['max_abs_delta'], p['max_abs_v'], p['max_abs_z']), rules


def observer_settings(p: dict) -> ObserverSettings:
    """The observer's settings from the parameters (ValueError naming a bad one)."""
    restart = p['error_periods'] / p['expected_rate'] if p['expected_rate'] > 0 and p['error_periods'] > 0 \
        else math.inf
    return ObserverSettings(tuple(p['observer_channels']), {c: p[f'noise_{c}'] for c in ('delta', 'v', 'z')},
                            p['c_prior'], p['c_prior_std'], p['nis_window'], p['nis_alpha'], restart,
                            p['damping_walk'], p['damping_walk_excitation'], p['noise_estimator'],
                            p['noise_warmup'], p['noise_guess_weight'], p['prior_check_sd'])
