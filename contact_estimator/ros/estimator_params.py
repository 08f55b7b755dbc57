"""Parameters of the estimator nodes (`estimator` and `estimator_lifecycle`: the same set).

Besides these, rclpy declares `use_sim_time` (the node clock follows /clock: rates, staleness,
stamp latency and the diagnostics stamp are then in simulated time) and, for each subscription,
read-only `qos_overrides.<topic>.subscription.{history,depth,reliability,durability}`
(rclpy QoSOverridingOptions; set them at start-up with -p or a params file).
"""
from contact_estimator.physics.materials import DESCRIPTOR_KEYS
from contact_estimator.ros.estimator_core import BACKENDS, DEFAULT_LIMITS, MODES, InputLimits
from contact_estimator.ros.health import HealthRules
from contact_estimator.ros.node_runtime import Param, check_executor, executor_param

__all__ = ['DYNAMIC', 'MATERIAL_PARAMS', 'NODE_NAME', 'PARAMS', 'PARAM_BY_NAME', 'check_params']

NODE_NAME = 'contact_estimator'
MATERIAL_PARAMS = ('material',) + DESCRIPTOR_KEYS
PARAMS = [
    Param('mode', 'trajectory', 'str',
          "estimation mode: 'trajectory' (state at t = stamp - onset from the model; the measured state "
          'is compared with it)'),
    Param('model_path', '', 'str',
          'trainer checkpoint (.pt), or an exported .onnx with backend onnx', dynamic=True),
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
    Param('state_topic', '~/state', 'str', "predicted state output (JointState; '' = off)"),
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
    if p['diagnostics_period'] <= 0:
        raise ValueError('parameter diagnostics_period must be > 0')
    rules = HealthRules(p['expected_rate'], p['stale_periods'], p['min_rate_ratio'], p['mismatch_warn'])
    return InputLimits(p['max_abs_delta'], p['max_abs_v'], p['max_abs_z']), rules
