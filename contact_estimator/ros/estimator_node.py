"""`estimator` node (contact_estimator): live contact-force estimates from a trained ContactModel.

Subscribes to the measured contact state (sensor_msgs/JointState, name=[delta, v, z]); the time since
contact onset is t = stamp - first stamp (reset with the ~/reset std_srvs/Trigger service). For every
valid input sample it publishes, with the input's header stamp and frame:
  ~/wrench         geometry_msgs/WrenchStamped   force.z = F_n, force.x = F_t
  ~/admissibility  geometry_msgs/Vector3Stamped  x = margin mu|F_n| - |F_t| [N], y = 1.0 if
                   |F_t| <= mu|F_n| + 0.01 N (admissible) else 0.0, z = cone bound mu|F_n| [N]
  ~/state          sensor_msgs/JointState        the model's predicted delta, v, z
and at 1 Hz a diagnostic_msgs/DiagnosticArray on /diagnostics: input rate, received / estimated /
dropped counts by reason, processing and stamp-to-publish latency p50/p99, share of inadmissible
estimates, model method, checkpoint sha256 and config hash, running RMS error between measured and
predicted state (a live model-mismatch signal).
Bad input is counted and dropped, never fatal: non_finite, out_of_range (|delta|, |v|, |z| beyond
max_abs_*), malformed, wrong_frame, out_of_order, duplicate, inference_error, no_model (no/invalid
checkpoint: the node stays up and reports ERROR until a valid model_path is set), no_material,
unknown_material (descriptor naming an unknown material).
`material`, the explicit descriptor (k, sigma0, mu, v_s) and `model_path` can be changed at run time.
The descriptor values may be set one at a time (ros2 param set): it takes effect once all four are
> 0; until then the previous material stays and diagnostics say what is missing. A change that
cannot be honoured is rejected with its reason and the previous setting stays.
"""
import math
import sys
import time

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import Vector3Stamped, WrenchStamped
from rcl_interfaces.msg import SetParametersResult
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState
from std_srvs.srv import Trigger

from contact_estimator.physics.lugre import STATE_NAMES
from contact_estimator.physics.materials import DESCRIPTOR_KEYS
from contact_estimator.ros.estimator_core import (
    DEFAULT_LIMITS,
    REASONS,
    SAMPLE_DROP_REASONS,
    DescriptorPending,
    EstimatorStats,
    InputLimits,
    OnsetClock,
    describe_material,
    load_model,
    resolve_material,
    stamp_ns,
)
from contact_estimator.ros.messages import parse_descriptor, parse_joint_state
from contact_estimator.ros.node_runtime import (
    Param,
    check_executor,
    declare_params,
    executor_param,
    run_node,
)

__all__ = ['NODE_NAME', 'PARAMS', 'REASONS', 'SAMPLE_DROP_REASONS', 'ContactEstimatorNode', 'main']

NODE_NAME = 'contact_estimator'
MATERIAL_PARAMS = ('material',) + DESCRIPTOR_KEYS
PARAMS = [
    Param('model_path', '', 'str', 'checkpoint written by the trainer (ContactModel.save)', dynamic=True),
    Param('material', 'material_3', 'str',
          'material name (model table, then config/materials.yaml); labels an explicit descriptor',
          dynamic=True),
    Param('k', 0.0, 'float', 'explicit descriptor: normal stiffness [N/m] (all four > 0: used instead '
          'of the name lookup; may be set one at a time)', dynamic=True),
    Param('sigma0', 0.0, 'float', 'explicit descriptor: bristle stiffness [N/m]', dynamic=True),
    Param('mu', 0.0, 'float', 'explicit descriptor: friction coefficient [-]', dynamic=True),
    Param('v_s', 0.0, 'float', 'explicit descriptor: Stribeck velocity [m/s]', dynamic=True),
    Param('input_topic', '/contact/material_3/measured_state', 'str', 'measured state (JointState)'),
    Param('descriptor_topic', '', 'str',
          "optional: follow the material announced on this latched DiagnosticStatus topic ('' = off)"),
    Param('frame_id', 'contact', 'str', "expected input frame_id ('' = accept any); outputs copy the input's"),
    Param('max_abs_delta', DEFAULT_LIMITS['delta'], 'float',
          'input range: largest accepted |delta| [m] (table max 0.50 m); beyond: dropped as out_of_range'),
    Param('max_abs_v', DEFAULT_LIMITS['v'], 'float', 'input range: largest accepted |v| [m/s] (table max 2.9)'),
    Param('max_abs_z', DEFAULT_LIMITS['z'], 'float',
          'input range: largest accepted |z| [m] (|z| <= v_s <= 0.015 in the table)'),
    Param('qos_depth', 1000, 'int', 'history depth of subscription and publishers (reliable, KEEP_LAST)'),
    Param('wrench_topic', '~/wrench', 'str', 'estimate output (WrenchStamped)'),
    Param('admissibility_topic', '~/admissibility', 'str', 'cone flag + margin output (Vector3Stamped)'),
    Param('state_topic', '~/state', 'str', "predicted state output (JointState; '' = off)"),
    Param('diagnostics_topic', '/diagnostics', 'str', 'DiagnosticArray output'),
    Param('diagnostics_period', 1.0, 'float', 'diagnostics period [s]'),
    Param('latency_window', 10000, 'int', 'samples kept for the latency percentiles'),
    Param('backend', 'numpy', 'str', "ContactModel.predict backend: 'numpy' | 'torch'"),
    executor_param(),
]
DYNAMIC = {p.name for p in PARAMS if p.dynamic}
PARAM_BY_NAME = {p.name: p for p in PARAMS}


def check_params(p: dict) -> InputLimits:
    """Refuse start-up parameters that cannot work (ValueError naming the parameter)."""
    if p['qos_depth'] < 1:
        raise ValueError(f'parameter qos_depth must be >= 1, got {p["qos_depth"]}')
    if p['backend'] not in ('numpy', 'torch'):
        raise ValueError(f"parameter backend must be 'numpy' or 'torch', got {p['backend']!r}")
    check_executor(p['executor'])
    if p['diagnostics_period'] <= 0:
        raise ValueError('parameter diagnostics_period must be > 0')
    return InputLimits(p['max_abs_delta'], p['max_abs_v'], p['max_abs_z'])


class ContactEstimatorNode(Node):
    """One measured sample in, one estimate out (or one counted drop)."""

    def __init__(self, context=None, **node_options):
        super().__init__(NODE_NAME, context=context, **node_options)
        self.p = p = declare_params(self, PARAMS)
        self.limits = check_params(p)
        self.executor_kind = p['executor']
        self.stats = EstimatorStats(p['latency_window'])
        self.clock = OnsetClock()
        self.model, self.model_info, self.model_error = None, {}, ''
        self.material_label, self.material, self.material_error, self.pending = '', None, '', ''
        self._try_load(p['model_path'], at_start=True)
        self._try_material(p, at_start=True)

        qos = QoSProfile(depth=p['qos_depth'], reliability=ReliabilityPolicy.RELIABLE)
        self.pub_wrench = self.create_publisher(WrenchStamped, p['wrench_topic'], qos)
        self.pub_adm = self.create_publisher(Vector3Stamped, p['admissibility_topic'], qos)
        self.pub_state = (self.create_publisher(JointState, p['state_topic'], qos)
                          if p['state_topic'] else None)
        self.pub_diag = self.create_publisher(DiagnosticArray, p['diagnostics_topic'], 10)
        self.sub = self.create_subscription(JointState, p['input_topic'], self.on_state, qos)
        if p['descriptor_topic']:
            latched = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE,
                                 durability=DurabilityPolicy.TRANSIENT_LOCAL)
            self.sub_desc = self.create_subscription(DiagnosticStatus, p['descriptor_topic'],
                                                     self.on_descriptor, latched)
        self.srv_reset = self.create_service(Trigger, '~/reset', self.on_reset)
        self.add_on_set_parameters_callback(self.on_set_parameters)
        self.timer = self.create_timer(p['diagnostics_period'], self.publish_diagnostics)
        # Output messages are reused (publish serialises them at once): no per-sample allocation.
        self._out_wrench, self._out_adm = WrenchStamped(), Vector3Stamped()
        self._out_state = JointState(name=list(STATE_NAMES))
        self.get_logger().info(
            f'estimating {p["input_topic"]} -> {self.pub_wrench.topic_name}, '
            f'{self.pub_adm.topic_name}; model={self.model_info.get("method", "NONE")} '
            f'material={self.material_label or "NONE"}')

    # ---------------------------------------------------------------- configuration
    def _try_load(self, path: str, at_start: bool = False):
        try:
            model, info = load_model(path)
        except Exception as exc:  # noqa: BLE001 - any failure is a reason, not a crash
            reason = f'model not loaded: {exc}'
            if at_start or self.model is None:
                self.model, self.model_info, self.model_error = None, {}, reason
            self.get_logger().error(reason)
            return False, reason
        self.model, self.model_info, self.model_error = model, info, ''
        self.get_logger().info(f'model loaded: {info}')
        if self.material is None and hasattr(self, 'p'):
            # A name that only the model's table knows becomes valid now.
            self._try_material(self.p, at_start=True)
        return True, ''

    def _try_material(self, p: dict, at_start: bool = False):
        """Resolve the material of parameters `p`: (True, '') when accepted (applied, or pending
        while the explicit descriptor is incomplete), else (False, reason)."""
        try:
            label, material = resolve_material(p['material'], p, self.model)
        except DescriptorPending as pending:
            self.pending = str(pending)
            if at_start and self.material is None:
                self.material_label, self.material_error = p['material'], str(pending)
            self.get_logger().warning(f'{pending}; material in use: {self.material_label or "none"}')
            return True, ''
        except ValueError as exc:
            reason = str(exc)
            if at_start:
                self.material_label, self.material, self.material_error = p['material'], None, reason
                self.get_logger().error(f'material: {reason}')
            return False, reason
        self.material_label, self.material, self.material_error, self.pending = label, material, '', ''
        return True, ''

    def on_set_parameters(self, params):
        changes = {}
        for param in params:
            if param.name not in PARAM_BY_NAME:
                continue
            if param.name not in DYNAMIC:
                if param.value != self.p.get(param.name):
                    return SetParametersResult(successful=False,
                                               reason=f'{param.name} is fixed at start-up; restart the node')
                continue
            try:
                changes[param.name] = PARAM_BY_NAME[param.name].coerce(param.value)
            except ValueError as exc:
                return self._reject(str(exc))
        if not changes:
            return SetParametersResult(successful=True)
        new = dict(self.p, **changes)
        if 'model_path' in changes:
            ok, reason = self._try_load(new['model_path'])
            if not ok:
                return self._reject(reason)
        if changes.keys() & set(MATERIAL_PARAMS) or self.material is None:
            before = self.material
            ok, reason = self._try_material(new)
            if not ok:
                return self._reject(reason)
            if self.material is not before:
                self.get_logger().info(f'material now {self.material_label}: {describe_material(self.material)}')
        self.p = new
        return SetParametersResult(successful=True)

    def _reject(self, reason):
        self.stats.rejected_parameters += 1
        self.get_logger().error(f'parameter change rejected: {reason}')
        return SetParametersResult(successful=False, reason=reason)

    # ---------------------------------------------------------------- callbacks
    def _drop(self, reason: str, detail: str = ''):
        """Count a dropped sample; log it (at most once per second and reason)."""
        if self.stats.drop(reason):
            self.get_logger().warning(f'dropped input ({reason}, {self.stats.counts[reason]} so far)'
                                      f'{": " + detail if detail else ""}')

    def _check(self, msg):
        """(values, stamp ns) of a valid sample, or None after counting its drop."""
        if self.model is None:
            return self._drop('no_model', self.model_error)
        if self.material is None:
            return self._drop('no_material', self.material_error)
        frame = self.p['frame_id']
        if frame and msg.header.frame_id != frame:
            return self._drop('wrong_frame', f'frame_id {msg.header.frame_id!r} != {frame!r}')
        values, reason = parse_joint_state(msg, STATE_NAMES)
        if values is None:
            return self._drop(reason, f'position={list(msg.position)[:8]} name={list(msg.name)[:8]}')
        outside = self.limits.violation(values)
        if outside:
            return self._drop('out_of_range', outside)
        stamp, detail = stamp_ns(msg.header.stamp)
        if stamp is None:
            return self._drop('malformed', detail)
        reason, detail = self.clock.refusal(stamp)
        if reason:
            return self._drop(reason, detail)
        return values, stamp

    def on_state(self, msg):
        t_in = time.perf_counter_ns()
        self.stats.received += 1
        self.stats.rate.tick()
        checked = self._check(msg)
        if checked is None:
            return
        values, stamp = checked
        try:
            pred = self.model.predict(self.material, self.clock.t(stamp), backend=self.p['backend'])
            f_n, f_t, margin = float(pred.f_n), float(pred.f_t), float(pred.margin)
            predicted = (float(pred.delta), float(pred.v), float(pred.z))
        except Exception as exc:  # noqa: BLE001
            return self._drop('inference_error', str(exc))
        if not all(map(math.isfinite, (f_n, f_t, margin) + predicted)):
            return self._drop('inference_error', f'non-finite estimate F_n={f_n} F_t={f_t} state={predicted}')
        self.clock.accept(stamp)
        admissible = bool(pred.admissible)
        self._publish(msg.header, f_n, f_t, margin, admissible, predicted)
        self.stats.estimate(values, predicted, admissible, t_in, stamp)

    def _publish(self, header, f_n, f_t, margin, admissible, predicted):
        out, adm = self._out_wrench, self._out_adm
        out.header = header
        out.wrench.force.z = f_n
        out.wrench.force.x = f_t
        adm.header = header
        adm.vector.x = margin
        adm.vector.y = 1.0 if admissible else 0.0
        adm.vector.z = margin + abs(f_t)
        self.pub_wrench.publish(out)
        self.pub_adm.publish(adm)
        if self.pub_state is not None:
            st = self._out_state
            st.header = header
            st.position = predicted
            self.pub_state.publish(st)

    def on_descriptor(self, msg):
        d = parse_descriptor(msg)
        values = {key: d.get(key, 0.0) for key in DESCRIPTOR_KEYS}
        complete = all(isinstance(v, float) and v > 0 for v in values.values())
        request = dict(values if complete else dict.fromkeys(DESCRIPTOR_KEYS, 0.0),
                       material=str(d.get('name', '')))
        try:
            label, material = resolve_material(request['material'], request, self.model)
        except (ValueError, DescriptorPending) as exc:
            self.stats.counts['unknown_material'] += 1
            self.get_logger().warning(f'descriptor on {self.p["descriptor_topic"]} ignored: {exc}',
                                      throttle_duration_sec=1.0)
            return
        self.material_label, self.material, self.material_error, self.pending = label, material, '', ''
        self.get_logger().info(f'material from descriptor: {label} ({describe_material(material)})')

    def on_reset(self, request, response):
        self.clock.reset()
        self.stats.error.reset()
        response.success = True
        response.message = 'contact onset reset: the next sample is t = 0'
        self.get_logger().info(response.message)
        return response

    # ---------------------------------------------------------------- diagnostics
    def diagnostics_values(self) -> dict:
        return self.stats.values(self.model_info, self.p['model_path'], self.material_label, self.material,
                                 self.pending, self.clock.since_onset())

    def publish_diagnostics(self):
        vals = self.diagnostics_values()
        error = '' if self.model is not None and self.material is not None else \
            (self.model_error or self.material_error)
        level, message = self.stats.status(error, self.pending, vals['input_rate_hz'])
        status = DiagnosticStatus(level=bytes([level]), name=f'{self.get_name()}: contact estimation',
                                  message=message, hardware_id=self.material_label)
        status.values = [KeyValue(key=k, value=str(v)) for k, v in vals.items()]
        arr = DiagnosticArray(status=[status])
        arr.header.stamp = self.get_clock().now().to_msg()
        self.pub_diag.publish(arr)


def main(argv=None) -> int:
    return run_node(lambda ctx: ContactEstimatorNode(context=ctx), argv,
                    node_name=NODE_NAME, description=__doc__.strip(), params=PARAMS,
                    params_file='config/estimator.yaml')


if __name__ == '__main__':
    sys.exit(main())
