"""The estimator's /diagnostics: what it observed (ros/health.py judges it) and the status message.

`EstimatorDiagnostics` is a part of EstimatorBehaviour (estimator_base.py): it reads the node's
statistics, input watch, subscriptions and the ROS graph (publishers on the input topics and
whether their QoS is compatible with the subscriptions), and publishes one DiagnosticStatus every
diagnostics_period s; it logs a one-line summary every progress_period s.
"""
import time

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.qos import QoSCompatibility, qos_check_compatible

from contact_estimator.ros.estimator_core import SAMPLE_DROP_REASONS
from contact_estimator.ros.health import LEVEL_NAMES, OK, Observation, assess


class EstimatorDiagnostics:
    """Mixed into EstimatorBehaviour (which holds stats, watch, subs, rules, diag_pub)."""

    def diagnostics_values(self) -> dict:
        return self.stats.values(self.model_info, self.p['model_path'], self.material_label, self.material,
                                 self.pending, self.onset.since_onset(), self._now()[0])

    def _incompatible_publishers(self):
        """({topic: policy reason} of publishers whose QoS this node's subscriptions cannot match,
        publishers on the input topic)."""
        found, count = {}, -1
        for param, sub in self.subs.items():
            infos = self.get_publishers_info_by_topic(sub.topic_name)
            if param == 'input_topic':
                count = len(infos)
            for info in infos:
                compat, reason = qos_check_compatible(info.qos_profile, sub.qos_profile)
                if compat == QoSCompatibility.ERROR:
                    found[sub.topic_name] = reason.replace('ERROR: ', '').rstrip(';')
        return found, count

    def observe(self) -> Observation:
        clock_s, steady_s = self._now()
        incompatible, publishers = self._incompatible_publishers()
        error = '' if self.model is not None and self.material is not None else \
            (self.model_error or self.material_error)
        fields = dict(
            error=error, pending=self.pending, new_drops=self.stats.new_drops(),
            rate_hz=self.stats.rate.rate(clock_s), input_span_s=self.stats.rate.span(clock_s),
            silence_s=self.watch.silence(clock_s, steady_s), input_topic=self.subs['input_topic'].topic_name,
            publishers=publishers,
            clock_stopped_s=self.watch.clock_stopped_s(steady_s) if self._sim_time() else 0.0,
            nrms=tuple(self.stats.error.recent_nrms()), nrms_samples=self.stats.error.recent_count,
            incompatible=incompatible)
        # observer mode: the NIS rule instead of the state-error rule (the estimate follows the
        # measurement, and z is not measured), and the applied force's silence
        fields.update(self.observer_observation())
        return Observation(**fields)

    def _sim_time(self) -> bool:
        return bool(self.get_clock().ros_time_is_active)

    def publish_diagnostics(self):
        self.flush_pending()
        vals = self.diagnostics_values()
        vals.update(self.observer_values())
        if self.active:
            obs = self.observe()
            level, message = assess(self.rules, obs)
            vals.update({'input_silence_s': round(obs.silence_s, 3), 'input_publishers': obs.publishers})
            # the writers' own matches (not the graph): a subscriber counted here receives what follows
            vals.update({f'{name}_subscribers': pub.get_subscription_count() for name, pub in self.pubs.items()})
        else:
            level, message = OK, (f'inactive (lifecycle): input ignored ({self.stats.ignored_inactive} so far), '
                                  f'nothing published; activate to estimate')
        vals.update({'level': LEVEL_NAMES[level], 'active': self.active, 'mode': self.p['mode'],
                     'backend': self.p['backend'], 'expected_rate_hz': self.rules.expected_rate,
                     'sim_time': self._sim_time(), 'ignored_while_inactive': self.stats.ignored_inactive})
        status = DiagnosticStatus(level=bytes([level]), name=f'{self.get_name()}: contact estimation',
                                  message=message, hardware_id=self.material_label)
        status.values = [KeyValue(key=k, value=str(v)) for k, v in vals.items()]
        arr = DiagnosticArray(status=[status])
        arr.header.stamp = self.get_clock().now().to_msg()
        self.diag_pub.publish(arr)
        self._log_progress(level, message)

    def _log_progress(self, level: int, message: str) -> None:
        period, now = self.p['progress_period'], time.monotonic()
        if period > 0 and now - self.last_progress >= period:
            self.last_progress = now
            s = self.stats
            self.get_logger().info(f'{LEVEL_NAMES[level]}: received {s.received}, estimated {s.estimated}, '
                                   f'dropped {sum(s.counts[r] for r in SAMPLE_DROP_REASONS)}; {message}')
