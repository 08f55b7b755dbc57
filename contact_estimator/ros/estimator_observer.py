"""The estimator's observer mode on ROS: the applied-force input, the zero-order hold of the force at
each state sample (ros/observer_core.py ForceSync), the observer's outputs and its diagnostics values.

`ObserverIO` is a part of EstimatorBehaviour (estimator_base.py), like EstimatorDiagnostics. Outputs
per estimated sample, besides ~/wrench, ~/admissibility and ~/state (the estimated delta, v, z):
  ~/wrench_sigma  geometry_msgs/WrenchStamped  force.z = 1 sigma of F_n, force.x = 1 sigma of F_t [N]
  ~/observer      std_msgs/Float64MultiArray   OBSERVER_FIELDS in that order (layout.dim[0].label
                  names them, comma-separated): the input stamp (sec, nanosec), the damping estimate
                  c_n and its 1 sigma [N s/m], the probability that the sample is inside the
                  friction cone, the cone margin and its 1 sigma [N], the sample's NIS, the NIS sum
                  of the window, its dof, 1.0 when that sum is outside its chi-square band, the
                  learned effect's online scale and its 1 sigma (NaN unless adapted).
"""
import math
import time

from std_msgs.msg import Float64MultiArray, MultiArrayDimension

from contact_estimator.ros.estimator_core import stamp_ns
from contact_estimator.ros.health import InputWatch
from contact_estimator.ros.observer_core import OBSERVER_FIELDS, ForceSync
from contact_estimator.ros.estimator_params import observer_settings
from contact_estimator.ros.stats import Window


class ObserverIO:
    """Mixed into EstimatorBehaviour (which holds p, stats, mode_impl, material, pubs, onset)."""

    def _init_observer(self) -> None:
        self._configure_observer()
        self.force_watch = InputWatch(*self._now())
        self.forces_received = 0
        self.update_us = Window(self.p['latency_window'])
        self.nis_flagged_periods, self.last_obs = 0, None
        self._out_sigma = self._out_sigma_ref = None
        arr = Float64MultiArray()
        arr.layout.dim = [MultiArrayDimension(label=','.join(OBSERVER_FIELDS), size=len(OBSERVER_FIELDS),
                                              stride=len(OBSERVER_FIELDS))]
        self._out_obs = arr

    def _configure_observer(self) -> None:
        """Mode and force matching from the (checked) parameters: at start-up and at configure."""
        self.observing = self.p['mode'] == 'observer'
        self.sync = ForceSync(self.p['force_max_age']) if self.observing else None

    def _create_observer_outputs(self, make_pub, qos) -> None:
        if not self.observing:
            return
        from geometry_msgs.msg import WrenchStamped
        self._out_sigma = WrenchStamped()
        if self.p['wrench_sigma_topic']:
            self.pubs['wrench_sigma'] = make_pub(WrenchStamped, self.p['wrench_sigma_topic'], qos)
        if self.p['observer_topic']:
            self.pubs['observer'] = make_pub(Float64MultiArray, self.p['observer_topic'], qos)

    def _material_refusal(self, material, model=None) -> str:
        """'' if the observer can run this material with `model` (default: the one in use), else
        why not (no damping prior...)."""
        model = self.model if model is None else model
        if not self.observing or model is None:
            return ''
        try:
            s = observer_settings(self.p)
            model.process_model(material, s.c_prior, s.c_prior_std)
        except ValueError as exc:
            return str(exc)
        return ''

    # ---------------------------------------------------------------- inputs
    def on_force(self, msg):
        if not self.active:
            return
        self.forces_received += 1
        self.force_watch.tick(*self._now())
        frame = self.p['frame_id']
        if frame and msg.header.frame_id != frame:
            return self._drop('force_wrong_frame', f'applied force frame_id {msg.header.frame_id!r} != {frame!r}')
        stamp, detail = stamp_ns(msg.header.stamp)
        if stamp is None:
            return self._drop('force_malformed', detail)
        value = float(msg.wrench.force.z)
        if not math.isfinite(value):
            return self._drop('force_non_finite', f'applied force.z = {value}')
        reason, released = self.sync.add_force(stamp, value)
        if reason:
            return self._drop('force_out_of_order', f'applied force stamp {stamp} ns {reason}')
        self._estimate_held(released)

    def _observe(self, header, values, stamp: int, t_in: int) -> None:
        """A checked state sample: wait for its force (ForceSync), estimate what is released."""
        self.onset.accept(stamp)
        self._estimate_held(self.sync.add_state(stamp, (header, values, stamp, t_in), time.monotonic()))

    def flush_pending(self) -> None:
        """Samples whose force did not come within force_max_age of steady time (diagnostics timer)."""
        if self.sync is not None and self.active:
            self._estimate_held(self.sync.flush(time.monotonic()))

    def _estimate_held(self, released) -> None:
        for held in released:
            header, values, stamp, t_in = held.item
            if held.stale:
                self.mode_impl.restart()
                age = 'no applied force at or before it' if held.force is None else \
                    f'the newest applied force is {held.age_s:.3f} s older'
                self._drop('stale_force', f'sample at {stamp} ns: {age} (force_max_age '
                                          f'{self.p["force_max_age"]:g} s)')
                continue
            t0 = time.perf_counter_ns()
            try:
                est = self.mode_impl.estimate(self.material, self.onset.t(stamp), values, held.force)
            except Exception as exc:  # noqa: BLE001 - counted, never fatal
                self._drop('inference_error', str(exc))
                continue
            self.update_us.add((time.perf_counter_ns() - t0) * 1e-3)
            self.last_obs = est
            self._publish(header, est)
            self._publish_observer(header, est)
            self.stats.estimate(values, est.state, est.admissible, t_in, stamp, self.get_clock().now().nanoseconds)

    def _publish_observer(self, header, est) -> None:
        o = est.obs
        if 'wrench_sigma' in self.pubs:
            out = self._out_sigma
            out.header = header
            out.wrench.force.z, out.wrench.force.x = o.sigma_fn, o.sigma_ft
            self.pubs['wrench_sigma'].publish(out)
        if 'observer' in self.pubs:
            arr = self._out_obs
            arr.data = [float(header.stamp.sec), float(header.stamp.nanosec), o.c, o.sigma_c, o.p_admissible,
                        o.margin, o.sigma_margin, o.nis, est.nis_window, float(est.nis_dof),
                        1.0 if est.out_of_band else 0.0, o.effect, o.sigma_effect]
            self.pubs['observer'].publish(arr)

    # ---------------------------------------------------------------- diagnostics
    def observer_observation(self) -> dict:
        """Observation fields of observer mode (ros/health.py rules)."""
        if not self.observing:
            return {}
        clock_s, steady_s = self._now()
        nis = None
        est = self.last_obs
        if est is not None and est.out_of_band and self.mode_impl is not None:
            lo, hi = self.mode_impl.monitor.band(est.nis_dof)
            nis = (est.nis_window, est.nis_dof, lo, hi, self.mode_impl.settings.nis_window)
            self.nis_flagged_periods += 1
        topic = self.subs['force_topic'].topic_name if 'force_topic' in self.subs else ''
        return {'force_topic': topic, 'force_silence_s': self.force_watch.silence(clock_s, steady_s),
                'nis': nis, 'nrms_samples': 0}

    def observer_values(self) -> dict:
        if not self.observing:
            return {}
        est, mode = self.last_obs, self.mode_impl
        upd = self.update_us.percentiles((50, 99))
        vals = {'force_received': self.forces_received, 'force_topic': self.p['force_topic'],
                'pending_samples': len(self.sync.pending), 'observer_restarts': getattr(mode, 'restarts', 0),
                'observer_update_p50_us': round(upd[50], 2), 'observer_update_p99_us': round(upd[99], 2),
                'nis_out_of_band_periods': self.nis_flagged_periods,
                'observer_channels': ','.join(self.p['observer_channels'])}
        filt = getattr(mode, 'filter', None)
        if filt is not None:
            vals['damping_prior'] = float(f'{filt.model.c_prior:.6g}')
            # the prior check (observer.prior_check): re-centrings, and theta's distance from the
            # prior in prior sd when it was checked (a material off the learned trend)
            vals['damping_prior_recentred'] = filt.check.recentred
            if math.isfinite(filt.check.last_distance):
                vals['damping_prior_conflict_sd'] = round(filt.check.last_distance, 3)
            vals['noise_std'] = ','.join(f'{c}={math.sqrt(r):.4g}' for c, r in zip(filt.channels, filt.R))
        if est is not None:
            o = est.obs
            vals.update({'damping': float(f'{o.c:.6g}'), 'damping_sigma': float(f'{o.sigma_c:.4g}'),
                         'p_admissible': round(o.p_admissible, 6), 'nis_window': round(est.nis_window, 3),
                         'nis_window_dof': est.nis_dof, 'nis_out_of_band': est.out_of_band})
        return vals
