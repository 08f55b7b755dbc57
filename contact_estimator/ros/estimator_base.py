"""The estimator's ROS behaviour, shared by the plain node (`estimator`, ContactEstimatorNode) and the
managed one (`estimator_lifecycle`, ContactEstimatorLifecycleNode): configuration (model, material),
interfaces (outputs, inputs, ~/reset, diagnostics timer), the input callback and the diagnostics.

`EstimatorBehaviour` is mixed into rclpy's Node or LifecycleNode, which provide create_publisher and
the rest. The subscriptions a mode needs are `MODES[mode].inputs` (parameter names) looked up in
`INPUTS` (message type, callback name): a second input of a future mode is one entry there.
"""
import time

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import Vector3Stamped, WrenchStamped
from rcl_interfaces.msg import SetParametersResult
from rclpy.clock import Clock, ClockType
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSPolicyKind, QoSProfile, ReliabilityPolicy
from rclpy.qos_overriding_options import QoSOverridingOptions
from sensor_msgs.msg import JointState
from std_srvs.srv import Trigger

from contact_estimator.physics.lugre import STATE_NAMES
from contact_estimator.physics.materials import DESCRIPTOR_KEYS
from contact_estimator.ros.estimator_core import (
    MODES,
    DescriptorPending,
    EstimatorStats,
    OnsetClock,
    check_descriptor_value,
    describe_material,
    load_model,
    make_mode,
    resolve_material,
    stamp_ns,
)
from contact_estimator.ros.estimator_params import (
    DYNAMIC,
    MATERIAL_PARAMS,
    PARAM_BY_NAME,
    PARAMS,
    check_params,
    observer_settings,
)
from contact_estimator.ros.estimator_diagnostics import EstimatorDiagnostics
from contact_estimator.ros.estimator_observer import ObserverIO
from contact_estimator.ros.health import InputWatch
from contact_estimator.ros.messages import parse_descriptor, parse_joint_state
from contact_estimator.ros.node_runtime import declare_params

# input parameter -> (message type, callback method)
INPUTS = {'input_topic': (JointState, 'on_state'), 'force_topic': (WrenchStamped, 'on_force')}
OVERRIDABLE = (QoSPolicyKind.HISTORY, QoSPolicyKind.DEPTH, QoSPolicyKind.RELIABILITY, QoSPolicyKind.DURABILITY)


def input_qos(depth: int) -> QoSProfile:
    """Best effort, volatile, keep last: matches best-effort (SensorDataQoS) and reliable publishers."""
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=depth, reliability=ReliabilityPolicy.BEST_EFFORT,
                      durability=DurabilityPolicy.VOLATILE)


def latched_qos() -> QoSProfile:
    return QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)


class EstimatorBehaviour(EstimatorDiagnostics, ObserverIO):
    """One measured sample in, one estimate out (or one counted drop); diagnostics that tell the truth."""

    def _init_behaviour(self, active: bool):
        self.p = p = declare_params(self, PARAMS)
        self.limits, self.rules = check_params(p)
        self.executor_kind = p['executor']
        self.stats = EstimatorStats(p['latency_window'])
        self.onset = OnsetClock()
        self.model, self.model_info, self.model_error, self.mode_impl = None, {}, '', None
        self.material_label, self.material, self.material_error, self.pending = '', None, '', ''
        self.configured, self.active, self.done, self.managed = False, active, False, not active
        self.subs, self.pubs, self.timer, self.srv_reset, self.diag_pub = {}, {}, None, None, None
        self.watch = InputWatch(*self._now())
        self.last_progress = time.monotonic()
        self._init_observer()
        self.add_on_set_parameters_callback(self.on_set_parameters)
        # Output messages are reused (publish serialises them at once): no per-sample allocation.
        self._out_wrench, self._out_adm = WrenchStamped(), Vector3Stamped()
        self._out_state = JointState(name=list(STATE_NAMES))

    def _now(self):
        """(node clock [s]: sim time under use_sim_time, steady time [s])."""
        return self.get_clock().now().nanoseconds * 1e-9, time.monotonic()

    # ---------------------------------------------------------------- configuration
    def _configure(self) -> str:
        """Check the parameters, load model and material: '' or the reason one is missing."""
        try:
            self.limits, self.rules = check_params(self.p)
        except ValueError as exc:
            return str(exc)
        self.configured = True
        self._configure_observer()
        self._try_load(self.p['model_path'], at_start=True)
        self._try_material(self.p, at_start=True)
        return self.model_error or self.material_error

    def _unconfigure(self) -> None:
        self.configured = False
        self.model, self.model_info, self.mode_impl = None, {}, None
        self.material, self.pending = None, ''
        self.onset.reset()
        if self.sync is not None:
            self.sync.reset()

    def _try_load(self, path: str, at_start: bool = False):
        try:
            model, info = load_model(path, self.p['backend'], self.p['mode'], self.p['device'])
        except Exception as exc:  # noqa: BLE001 - any failure is a reason, not a crash
            reason = f'model not loaded: {exc}'
            if at_start or self.model is None:
                self.model, self.model_info, self.model_error, self.mode_impl = None, {}, reason, None
            self.get_logger().error(reason)
            return False, reason
        refusal = '' if at_start or self.material is None else self._material_refusal(self.material, model)
        if refusal:
            # the material in use would not run with this model (e.g. classical without a damping
            # prior for an explicit descriptor): refused, the model in use stays
            reason = f'model not loaded: {refusal} (material in use: {self.material_label})'
            self.get_logger().error(reason)
            return False, reason
        self.model, self.model_info, self.model_error = model, info, ''
        self.mode_impl = make_mode(self.p['mode'], model, self.p['backend'], observer_settings(self.p))
        self.get_logger().info(f'model loaded: {info}')
        if self.material is None and not at_start:
            # A name that only the model's table knows becomes valid now.
            self._try_material(self.p, at_start=True)
        return True, ''

    def _try_material(self, p: dict, at_start: bool = False):
        """Resolve the material of parameters `p`: (True, '') when accepted (applied, or pending
        while the explicit descriptor is incomplete), else (False, reason)."""
        try:
            label, material = resolve_material(p['material'], p, self.model)
            refusal = self._material_refusal(material)
            if refusal:
                raise ValueError(refusal)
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

    def _changes(self, params):
        """({name: coerced value} of the dynamic parameters in `params`, None) or ({}, rejection)."""
        changes = {}
        for param in params:
            if param.name not in PARAM_BY_NAME:
                continue
            # Unconfigured (lifecycle): any parameter but the executor may change; it applies at configure.
            fixed = param.name not in DYNAMIC and (self.configured or param.name == 'executor')
            if fixed:
                if param.value != self.p.get(param.name):
                    when = 'once configured (cleanup, set it, configure)' if self.managed else \
                        'at start-up; restart the node'
                    return {}, SetParametersResult(successful=False, reason=f'{param.name} is fixed {when}')
                continue
            try:
                changes[param.name] = PARAM_BY_NAME[param.name].coerce(param.value)
            except ValueError as exc:
                return {}, self._reject(str(exc))
        return changes, None

    def on_set_parameters(self, params):
        changes, rejection = self._changes(params)
        if rejection is not None or not changes:
            return rejection or SetParametersResult(successful=True)
        new = dict(self.p, **changes)
        if not self.configured:
            # Unconfigured (lifecycle): values are checked now, model and material load at configure.
            try:
                for key in DESCRIPTOR_KEYS:
                    check_descriptor_value(key, float(new[key]))
            except ValueError as exc:
                return self._reject(str(exc))
            self.p = new
            return SetParametersResult(successful=True)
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

    # ---------------------------------------------------------------- interfaces
    def _create_interfaces(self, lifecycle: bool) -> None:
        p = self.p
        make_pub = self.create_lifecycle_publisher if lifecycle else self.create_publisher
        qos = QoSProfile(depth=p['qos_depth'], reliability=ReliabilityPolicy.RELIABLE)
        self.pubs = {'wrench': make_pub(WrenchStamped, p['wrench_topic'], qos),
                     'admissibility': make_pub(Vector3Stamped, p['admissibility_topic'], qos)}
        # Diagnostics are not a lifecycle publisher: an inactive node says that it is inactive.
        self.diag_pub = self.create_publisher(DiagnosticArray, p['diagnostics_topic'], 10)
        if p['state_topic']:
            self.pubs['state'] = make_pub(JointState, p['state_topic'], qos)
        self._create_observer_outputs(make_pub, qos)
        for param in MODES[p['mode']].inputs:
            msg_type, callback = INPUTS[param]
            self.subs[param] = self._subscribe(msg_type, p[param], getattr(self, callback), input_qos(p['qos_depth']))
        if p['descriptor_topic']:
            self.subs['descriptor_topic'] = self._subscribe(DiagnosticStatus, p['descriptor_topic'],
                                                            self.on_descriptor, latched_qos())
        self.srv_reset = self.create_service(Trigger, '~/reset', self.on_reset)
        # Steady time: diagnostics keep coming when a simulated clock stops (and then say so).
        self.timer = self.create_timer(p['diagnostics_period'], self.publish_diagnostics,
                                       clock=Clock(clock_type=ClockType.STEADY_TIME))

    def _subscribe(self, msg_type, topic, callback, qos):
        events = SubscriptionEventCallbacks(incompatible_qos=lambda status: self._on_incompatible(topic, status))
        return self.create_subscription(msg_type, topic, callback, qos, event_callbacks=events,
                                        qos_overriding_options=QoSOverridingOptions(OVERRIDABLE))

    def _on_incompatible(self, topic, status):
        policy = str(getattr(status.last_policy_kind, 'name', status.last_policy_kind)).replace('RMW_QOS_POLICY_', '')
        self.get_logger().warning(f'a publisher of {topic} offers QoS incompatible with this subscription '
                                  f'({policy}): its messages cannot arrive; set qos_overrides.{topic}.'
                                  f'subscription.{policy.lower()} to match it', throttle_duration_sec=5.0)

    def _destroy_interfaces(self, lifecycle: bool) -> None:
        for sub in self.subs.values():
            self.destroy_subscription(sub)
        for pub in self.pubs.values():
            (self.destroy_lifecycle_publisher if lifecycle else self.destroy_publisher)(pub)
        if self.diag_pub is not None:
            self.destroy_publisher(self.diag_pub)
        if self.srv_reset is not None:
            self.destroy_service(self.srv_reset)
        if self.timer is not None:
            self.destroy_timer(self.timer)
        self.subs, self.pubs, self.timer, self.srv_reset, self.diag_pub = {}, {}, None, None, None

    def _log_started(self, what: str) -> None:
        self.get_logger().info(
            f'{what} {self.p["input_topic"]}{" + " + self.p["force_topic"] if self.observing else ""} -> '
            f'{self.resolve_topic_name(self.p["wrench_topic"])}, '
            f'{self.resolve_topic_name(self.p["admissibility_topic"])}; mode={self.p["mode"]} '
            f'backend={self.p["backend"]} model={self.model_info.get("method", "NONE")} '
            f'material={self.material_label or "NONE"}')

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
        reason, detail = self.onset.refusal(stamp)
        if reason:
            return self._drop(reason, detail)
        return values, stamp

    def on_state(self, msg):
        t_in = time.perf_counter_ns()
        if not self.active:
            self.stats.ignored_inactive += 1
            return
        now = self.get_clock().now().nanoseconds * 1e-9
        self.stats.received += 1
        self.stats.rate.tick(now)
        self.watch.tick(now, time.monotonic())
        checked = self._check(msg)
        if checked is None:
            return
        values, stamp = checked
        if self.observing:
            return self._observe(msg.header, values, stamp, t_in)
        try:
            est = self.mode_impl.estimate(self.material, self.onset.t(stamp), values)
        except Exception as exc:  # noqa: BLE001 - counted, never fatal
            return self._drop('inference_error', str(exc))
        self.onset.accept(stamp)
        self._publish(msg.header, est)
        self.stats.estimate(values, est.state, est.admissible, t_in, stamp, self.get_clock().now().nanoseconds)

    def _publish(self, header, est):
        out, adm = self._out_wrench, self._out_adm
        out.header = header
        out.wrench.force.z = est.f_n
        out.wrench.force.x = est.f_t
        adm.header = header
        adm.vector.x = est.margin
        adm.vector.y = 1.0 if est.admissible else 0.0
        adm.vector.z = est.margin + abs(est.f_t)
        self.pubs['wrench'].publish(out)
        self.pubs['admissibility'].publish(adm)
        if 'state' in self.pubs:
            st = self._out_state
            st.header = header
            st.position = est.state
            self.pubs['state'].publish(st)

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
        self.onset.reset()
        self.stats.error.reset()
        if self.sync is not None:
            self.sync.reset()
        if self.mode_impl is not None:
            self.mode_impl.reset()
        response.success = True
        response.message = 'contact onset reset: the next sample is t = 0'
        self.get_logger().info(response.message)
        return response
