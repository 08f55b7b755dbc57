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
Bad input is counted and dropped, never fatal: non_finite, malformed, wrong_frame, out_of_order,
duplicate, no_model (no/invalid checkpoint: the node stays up and reports ERROR until a valid
model_path is set), no_material, unknown_material (descriptor naming an unknown material).
`material`, the explicit descriptor (k, sigma0, mu, v_s) and `model_path` can be changed at run time;
a change that cannot be honoured is rejected with its reason and the previous setting stays.
"""
import hashlib
import math
import sys
import time
from typing import Optional, Tuple

from contact_estimator.ros.node_runtime import (
    Param,
    check_executor,
    declare_params,
    executor_param,
    run_node,
)

NODE_NAME = 'contact_estimator'
SAMPLE_DROP_REASONS = ('no_model', 'no_material', 'wrong_frame', 'malformed', 'non_finite',
                       'out_of_order', 'duplicate', 'inference_error')
REASONS = SAMPLE_DROP_REASONS + ('unknown_material',)
PARAMS = [
    Param('model_path', '', 'str', 'checkpoint written by the trainer (ContactModel.save)', dynamic=True),
    Param('material', 'material_3', 'str',
          'material name (model table, then config/materials.yaml); labels an explicit descriptor',
          dynamic=True),
    Param('k', 0.0, 'float', 'explicit descriptor: normal stiffness [N/m] (all four > 0: used instead '
          'of the name lookup)', dynamic=True),
    Param('sigma0', 0.0, 'float', 'explicit descriptor: bristle stiffness [N/m]', dynamic=True),
    Param('mu', 0.0, 'float', 'explicit descriptor: friction coefficient [-]', dynamic=True),
    Param('v_s', 0.0, 'float', 'explicit descriptor: Stribeck velocity [m/s]', dynamic=True),
    Param('input_topic', '/contact/material_3/measured_state', 'str', 'measured state (JointState)'),
    Param('descriptor_topic', '', 'str',
          "optional: follow the material announced on this latched DiagnosticStatus topic ('' = off)"),
    Param('frame_id', 'contact', 'str', "expected input frame_id ('' = accept any); outputs copy the input's"),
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


def file_sha256(path) -> str:
    h = hashlib.sha256()
    with open(path, 'rb') as f:
        for block in iter(lambda: f.read(1 << 20), b''):
            h.update(block)
    return h.hexdigest()


def load_model(path: str):
    """(model, info dict) or raises ValueError/FileNotFoundError with the reason."""
    from contact_estimator.models.contact_model import ContactModel
    if not path:
        raise ValueError('no model_path set')
    model = ContactModel.load(path)
    info = {'model_path': str(path), 'method': model.method, 'checkpoint_sha256': file_sha256(path)[:16],
            'config_hash': str(getattr(model, 'checkpoint_info', {}).get('config_hash', ''))}
    return model, info


def resolve_material(name: str, k: float, sigma0: float, mu: float, v_s: float, model=None):
    """(label, material) for ContactModel.predict: explicit descriptor, or a name lookup.

    Raises ValueError naming the problem (unknown name, partly given or invalid descriptor).
    """
    explicit = {'k': k, 'sigma0': sigma0, 'mu': mu, 'v_s': v_s}
    given = {key: v for key, v in explicit.items() if v != 0.0}
    if given:
        bad = [key for key, v in explicit.items() if not (math.isfinite(v) and v > 0)]
        if bad:
            raise ValueError(f'explicit material descriptor needs k, sigma0, mu, v_s all finite and > 0; '
                             f'bad or missing: {bad}')
        return (name or 'custom'), dict(explicit)
    if not name:
        raise ValueError('no material: set material (a name) or the explicit descriptor k, sigma0, mu, v_s')
    if model is not None:
        for m in model.materials:
            if m.name == name:
                return name, m
    from contact_estimator.physics.materials import load_materials
    for m in load_materials():
        if m.name == name:
            return name, m
    known = sorted({m.name for m in load_materials()} | {m.name for m in (model.materials if model else [])})
    raise ValueError(f'unknown material {name!r}; known: {known} (or give k, sigma0, mu, v_s)')


def _build_node_class():
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
    from geometry_msgs.msg import Vector3Stamped, WrenchStamped
    from rcl_interfaces.msg import SetParametersResult
    from rclpy.node import Node
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from sensor_msgs.msg import JointState
    from std_srvs.srv import Trigger

    from contact_estimator.ros.messages import (
        STATE_NAMES,
        parse_descriptor,
        parse_joint_state,
        stamp_to_ns,
    )
    from contact_estimator.ros.stats import RateMeter, RunningError, Window

    class ContactEstimatorNode(Node):
        def __init__(self, context=None):
            super().__init__(NODE_NAME, context=context)
            self.p = p = declare_params(self, PARAMS)
            if p['qos_depth'] < 1:
                raise ValueError(f'parameter qos_depth must be >= 1, got {p["qos_depth"]}')
            if p['backend'] not in ('numpy', 'torch'):
                raise ValueError(f"parameter backend must be 'numpy' or 'torch', got {p['backend']!r}")
            self.executor_kind = check_executor(p['executor'])
            if p['diagnostics_period'] <= 0:
                raise ValueError('parameter diagnostics_period must be > 0')
            self.counts = {r: 0 for r in REASONS}
            self._last_log = {}
            self.received = 0
            self.estimated = 0
            self.inadmissible = 0
            self.rejected_parameters = 0
            self.first_stamp: Optional[int] = None
            self.last_stamp: Optional[int] = None
            self.rate = RateMeter(2.0)
            self.proc_latency = Window(p['latency_window'])
            self.stamp_latency = Window(p['latency_window'])
            self.error = RunningError(3, window=200)
            self.model, self.model_info, self.model_error = None, {}, ''
            self.material_label, self.material, self.material_error = '', None, ''
            self._last_status_counts = dict(self.counts)
            self._try_load(p['model_path'], at_start=True)
            self._try_material(p['material'], p['k'], p['sigma0'], p['mu'], p['v_s'], at_start=True)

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
            self._names = list(STATE_NAMES)
            self._out_wrench, self._out_adm = WrenchStamped(), Vector3Stamped()
            self._out_state = JointState(name=list(STATE_NAMES))
            self._diag_cls = (DiagnosticArray, DiagnosticStatus, KeyValue)
            self.get_logger().info(
                f'estimating {p["input_topic"]} -> {self.pub_wrench.topic_name}, '
                f'{self.pub_adm.topic_name}; model={self.model_info.get("method", "NONE")} '
                f'material={self.material_label or "NONE"}')

        # ---------------------------------------------------------------- configuration
        def _try_load(self, path: str, at_start: bool = False) -> Tuple[bool, str]:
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
                self._try_material(self.p['material'], self.p['k'], self.p['sigma0'], self.p['mu'],
                                   self.p['v_s'], at_start=True)
            return True, ''

        def _try_material(self, name, k, sigma0, mu, v_s, at_start=False) -> Tuple[bool, str]:
            try:
                label, material = resolve_material(name, k, sigma0, mu, v_s, self.model)
            except Exception as exc:  # noqa: BLE001
                reason = str(exc)
                if at_start:
                    self.material_label, self.material, self.material_error = name, None, reason
                    self.get_logger().error(f'material: {reason}')
                return False, reason
            self.material_label, self.material, self.material_error = label, material, ''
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
            if changes.keys() & {'material', 'k', 'sigma0', 'mu', 'v_s'} or self.material is None:
                ok, reason = self._try_material(new['material'], new['k'], new['sigma0'], new['mu'],
                                                new['v_s'])
                if not ok:
                    return self._reject(reason)
                self.get_logger().info(f'material now {self.material_label}: {self._material_desc()}')
            self.p = new
            return SetParametersResult(successful=True)

        def _reject(self, reason):
            self.rejected_parameters += 1
            self.get_logger().error(f'parameter change rejected: {reason}')
            return SetParametersResult(successful=False, reason=reason)

        def _material_desc(self) -> str:
            m = self.material
            if m is None:
                return 'none'
            if isinstance(m, dict):
                return ', '.join(f'{k}={v:g}' for k, v in m.items())
            return f'k={m.k:g}, sigma0={m.sigma0:g}, mu={m.mu:g}, v_s={m.v_s:g}'

        # ---------------------------------------------------------------- callbacks
        def _drop(self, reason: str, detail: str = ''):
            """Count a dropped sample; log it (at most once per second and reason)."""
            self.counts[reason] += 1
            now = time.monotonic()
            if now - self._last_log.get(reason, -1e9) >= 1.0:
                self._last_log[reason] = now
                self.get_logger().warning(f'dropped input ({reason}, {self.counts[reason]} so far)'
                                          f'{": " + detail if detail else ""}')

        def on_state(self, msg):
            """One measured sample in, one estimate out (or one counted drop)."""
            t_in = time.perf_counter_ns()
            self.received += 1
            self.rate.tick()
            if self.model is None:
                return self._drop('no_model', self.model_error)
            if self.material is None:
                return self._drop('no_material', self.material_error)
            frame = self.p['frame_id']
            if frame and msg.header.frame_id != frame:
                return self._drop('wrong_frame', f'frame_id {msg.header.frame_id!r} != {frame!r}')
            values, reason = parse_joint_state(msg, self._names)
            if values is None:
                return self._drop(reason, f'position={list(msg.position)} name={list(msg.name)}')
            stamp = stamp_to_ns(msg.header.stamp)
            if self.last_stamp is not None:
                if stamp == self.last_stamp:
                    return self._drop('duplicate', f'stamp {stamp} ns seen already')
                if stamp < self.last_stamp:
                    return self._drop('out_of_order', f'stamp {stamp} ns < last {self.last_stamp} ns')
            if self.first_stamp is None:
                self.first_stamp = stamp
            t = (stamp - self.first_stamp) * 1e-9
            try:
                pred = self.model.predict(self.material, t, backend=self.p['backend'])
            except Exception as exc:  # noqa: BLE001
                return self._drop('inference_error', str(exc))
            self.last_stamp = stamp
            # Output messages are reused (publish serialises them at once): no per-sample allocation.
            stamp_msg, frame_id = msg.header.stamp, msg.header.frame_id
            f_n, f_t, margin = float(pred.f_n), float(pred.f_t), float(pred.margin)
            admissible = bool(pred.admissible)
            out, adm = self._out_wrench, self._out_adm
            out.header.stamp = stamp_msg
            out.header.frame_id = frame_id
            out.wrench.force.z = f_n
            out.wrench.force.x = f_t
            adm.header.stamp = stamp_msg
            adm.header.frame_id = frame_id
            adm.vector.x = margin
            adm.vector.y = 1.0 if admissible else 0.0
            adm.vector.z = margin + abs(f_t)
            self.pub_wrench.publish(out)
            self.pub_adm.publish(adm)
            predicted = (float(pred.delta), float(pred.v), float(pred.z))
            if self.pub_state is not None:
                st = self._out_state
                st.header.stamp = stamp_msg
                st.header.frame_id = frame_id
                st.position = predicted
                self.pub_state.publish(st)
            self.estimated += 1
            if not admissible:
                self.inadmissible += 1
            self.error.add(values, predicted)
            self.proc_latency.add((time.perf_counter_ns() - t_in) * 1e-3)
            self.stamp_latency.add((time.time_ns() - stamp) * 1e-3)

        def on_descriptor(self, msg):
            d = parse_descriptor(msg)
            name = str(d.get('name', ''))
            values = [d.get(key, 0.0) for key in ('k', 'sigma0', 'mu', 'v_s')]
            complete = all(isinstance(v, float) and v > 0 for v in values)
            ok, reason = self._try_material(name, *(values if complete else (0.0,) * 4))
            if not ok:
                self.counts['unknown_material'] += 1
                self.get_logger().warning(f'descriptor on {self.p["descriptor_topic"]} ignored: {reason}',
                                          throttle_duration_sec=1.0)
                return
            self.get_logger().info(f'material from descriptor: {self.material_label} ({self._material_desc()})')

        def on_reset(self, request, response):
            self.first_stamp = None
            self.last_stamp = None
            self.error.reset()
            response.success = True
            response.message = 'contact onset reset: the next sample is t = 0'
            self.get_logger().info(response.message)
            return response

        # ---------------------------------------------------------------- diagnostics
        def diagnostics_values(self) -> dict:
            dropped = sum(self.counts[r] for r in SAMPLE_DROP_REASONS)
            proc = self.proc_latency.percentiles((50, 99))
            stamp = self.stamp_latency.percentiles((50, 99))
            rms = self.error.rms()
            recent = self.error.recent_rms()
            vals = {
                'input_rate_hz': round(self.rate.rate(), 3),
                'received': self.received, 'estimated': self.estimated, 'dropped': dropped,
                **{f'dropped_{r}': self.counts[r] for r in SAMPLE_DROP_REASONS},
                'descriptors_unknown_material': self.counts['unknown_material'],
                'rejected_parameter_changes': self.rejected_parameters,
                'processing_latency_p50_us': round(proc[50], 2), 'processing_latency_p99_us': round(proc[99], 2),
                'stamp_latency_p50_us': round(stamp[50], 2), 'stamp_latency_p99_us': round(stamp[99], 2),
                'inadmissible_share': (round(self.inadmissible / self.estimated, 6)
                                       if self.estimated else 0.0),
                'method': self.model_info.get('method', ''),
                'checkpoint_sha256': self.model_info.get('checkpoint_sha256', ''),
                'config_hash': self.model_info.get('config_hash', ''),
                'model_path': self.model_info.get('model_path', self.p['model_path']),
                'material': self.material_label, 'material_descriptor': self._material_desc(),
                't_since_onset_s': (round((self.last_stamp - self.first_stamp) * 1e-9, 6)
                                    if self.last_stamp is not None else 0.0),
            }
            for i, name in enumerate(STATE_NAMES):
                vals[f'state_rms_error_{name}'] = float(f'{rms[i]:.6g}')
                vals[f'state_rms_error_recent_{name}'] = float(f'{recent[i]:.6g}')
            return vals

        def publish_diagnostics(self):
            DiagnosticArray_, DiagnosticStatus_, KeyValue_ = self._diag_cls
            vals = self.diagnostics_values()
            status = DiagnosticStatus_()
            status.name = f'{self.get_name()}: contact estimation'
            status.hardware_id = self.material_label
            new_drops = {r: self.counts[r] - self._last_status_counts[r] for r in REASONS}
            self._last_status_counts = dict(self.counts)
            if self.model is None or self.material is None:
                status.level = DiagnosticStatus_.ERROR
                status.message = self.model_error or self.material_error
            elif any(new_drops.values()):
                status.level = DiagnosticStatus_.WARN
                status.message = 'dropped input: ' + ', '.join(f'{r}={n}' for r, n in new_drops.items() if n)
            else:
                status.level = DiagnosticStatus_.OK
                status.message = f'estimating ({vals["input_rate_hz"]:.1f} Hz)'
            status.values = [KeyValue_(key=k, value=str(v)) for k, v in vals.items()]
            arr = DiagnosticArray_()
            arr.header.stamp = self.get_clock().now().to_msg()
            arr.status = [status]
            self.pub_diag.publish(arr)

    return ContactEstimatorNode


def main(argv=None) -> int:
    return run_node(lambda ctx: _build_node_class()(context=ctx), argv, prog='estimator',
                    node_name=NODE_NAME, description=__doc__.strip(), params=PARAMS,
                    params_file='config/estimator.yaml')


if __name__ == '__main__':
    sys.exit(main())
