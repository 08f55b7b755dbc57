"""`estimator` node (contact_estimator): live contact-force estimates from a trained ContactModel.

Subscribes to the measured contact state (sensor_msgs/JointState, name=[delta, v, z]; best effort,
so reliable publishers and best-effort sensor drivers (SensorDataQoS) both match; QoS overridable
with qos_overrides.<topic>.subscription.*); the time since contact onset is t = stamp - first stamp
(reset with the ~/reset std_srvs/Trigger service). For every valid input sample it publishes, with
the input's header stamp and frame:
  ~/wrench         geometry_msgs/WrenchStamped   force.z = F_n, force.x = F_t
  ~/admissibility  geometry_msgs/Vector3Stamped  x = margin mu|F_n| - |F_t| [N], y = 1.0 if
                   |F_t| <= mu|F_n| + 0.01 N (admissible) else 0.0, z = cone bound mu|F_n| [N]
  ~/state          sensor_msgs/JointState        the model's predicted delta, v, z
and every diagnostics_period s (steady time) a diagnostic_msgs/DiagnosticArray on /diagnostics:
level OK / WARN / ERROR / STALE by the rules of ros/health.py (no model or material: ERROR; no
input for stale_periods / expected_rate s: STALE; drops, low rate, model mismatch above
mismatch_warn, incompatible QoS, a pending descriptor: WARN), input rate, received / estimated /
dropped counts by reason, latency p50/p99, share of inadmissible estimates, model method,
checkpoint sha256 and config hash, the running (normalised) RMS error between measured and
predicted state (the live model-mismatch signal).
Bad input is counted and dropped, never fatal: non_finite, out_of_range (|delta|, |v|, |z| beyond
max_abs_*), malformed, wrong_frame, out_of_order, duplicate, inference_error, no_model (no/invalid
checkpoint: the node stays up and reports ERROR until a valid model_path is set), no_material,
unknown_material (descriptor naming an unknown material).
`material`, the explicit descriptor (k, sigma0, mu, v_s) and `model_path` can be changed at run time.
The descriptor values may be set one at a time (ros2 param set): it takes effect once all four are
> 0; until then the previous material stays and diagnostics say what is missing. A change that
cannot be honoured is rejected with its reason and the previous setting stays.
use_sim_time:=true: rates, staleness, stamp latency and the diagnostics stamp follow /clock.
backend:=onnx runs a model exported with `contact-estimator export` (model_path: the .onnx file).
The managed (lifecycle) variant of this node is the executable estimator_lifecycle.
"""
import sys

from rclpy.node import Node

from contact_estimator.ros.estimator_base import EstimatorBehaviour
from contact_estimator.ros.estimator_core import REASONS, SAMPLE_DROP_REASONS
from contact_estimator.ros.estimator_params import NODE_NAME, PARAMS
from contact_estimator.ros.node_runtime import run_node

__all__ = ['NODE_NAME', 'PARAMS', 'REASONS', 'SAMPLE_DROP_REASONS', 'ContactEstimatorNode', 'main']


class ContactEstimatorNode(EstimatorBehaviour, Node):
    """The estimator, active from start-up: a model or material that cannot be loaded keeps the node
    up (ERROR in diagnostics) until a valid one is set at run time."""

    def __init__(self, context=None, **node_options):
        super().__init__(NODE_NAME, context=context, **node_options)
        self._init_behaviour(active=True)
        self._configure()
        self._create_interfaces(lifecycle=False)
        self._log_started('estimating')


def main(argv=None) -> int:
    return run_node(lambda ctx: ContactEstimatorNode(context=ctx), argv,
                    node_name=NODE_NAME, description=__doc__.strip(), params=PARAMS,
                    params_file='config/estimator.yaml')


if __name__ == '__main__':
    sys.exit(main())
