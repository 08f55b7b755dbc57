"""`estimator_lifecycle` node (contact_estimator): the estimator as a managed (lifecycle) node.

The same parameters, topics, services and diagnostics as the `estimator` executable (config/
estimator.yaml fits both), driven through the standard lifecycle services ~/change_state,
~/get_state, ~/get_available_transitions (lifecycle_msgs), e.g. `ros2 lifecycle set
/contact_estimator configure`:
  unconfigured  parameters only; nothing subscribed or published. Every parameter but executor may
                be set now (they apply at configure); once configured only the [dynamic] ones
  configure     loads the model (model_path) and the material; creates publishers, subscriptions,
                ~/reset and the diagnostics timer. A model or material that cannot be loaded makes
                the transition fail (back to unconfigured, the reason in the log); set model_path
                and configure again
  inactive      subscribed, but input is ignored (counted: ignored_while_inactive) and no estimate
                is published; /diagnostics says OK 'inactive (lifecycle) ...'
  activate      estimates are published, diagnostics by the rules; staleness counts from here
  deactivate    back to inactive
  cleanup       releases model, material, publishers and subscriptions (back to unconfigured)
  shutdown      finalized: the process exits with rc 0
"""
import sys

from rclpy.lifecycle import LifecycleNode, TransitionCallbackReturn

from contact_estimator.ros.estimator_base import EstimatorBehaviour
from contact_estimator.ros.estimator_params import NODE_NAME, PARAMS
from contact_estimator.ros.node_runtime import run_node

__all__ = ['NODE_NAME', 'PARAMS', 'ContactEstimatorLifecycleNode', 'main']


class ContactEstimatorLifecycleNode(EstimatorBehaviour, LifecycleNode):
    """The estimator behind the lifecycle state machine (rclpy.lifecycle)."""

    def __init__(self, context=None, **node_options):
        super().__init__(NODE_NAME, context=context, **node_options)
        self._init_behaviour(active=False)
        self.get_logger().info('unconfigured: waiting for the configure transition (~/change_state)')

    def on_configure(self, state) -> TransitionCallbackReturn:
        reason = self._configure()
        if reason:
            self._unconfigure()
            self.get_logger().error(f'configure failed: {reason}')
            return TransitionCallbackReturn.FAILURE
        self._create_interfaces(lifecycle=True)
        self._log_started('configured:')
        return super().on_configure(state)

    def on_activate(self, state) -> TransitionCallbackReturn:
        result = super().on_activate(state)      # enables the lifecycle publishers
        self.active = True
        self.watch.restart(*self._now())
        self.force_watch.restart(*self._now())
        self.stats.rate.reset()
        self.get_logger().info('active: estimating')
        return result

    def on_deactivate(self, state) -> TransitionCallbackReturn:
        self.active = False
        self.get_logger().info('inactive: input ignored, nothing published')
        return super().on_deactivate(state)

    def on_cleanup(self, state) -> TransitionCallbackReturn:
        self._destroy_interfaces(lifecycle=True)
        self._unconfigure()
        self.get_logger().info('unconfigured: model and material released')
        return super().on_cleanup(state)

    def on_shutdown(self, state) -> TransitionCallbackReturn:
        self.active = False
        if self.configured:
            self._destroy_interfaces(lifecycle=True)
            self._unconfigure()
        self.done = True                          # run_node stops spinning: rc 0
        self.get_logger().info('finalized')
        return TransitionCallbackReturn.SUCCESS

    def on_error(self, state) -> TransitionCallbackReturn:
        self.active = False
        self.get_logger().error(f'error in state {state.label}: back to unconfigured')
        if self.configured:
            self._destroy_interfaces(lifecycle=True)
            self._unconfigure()
        return TransitionCallbackReturn.SUCCESS


def main(argv=None) -> int:
    return run_node(lambda ctx: ContactEstimatorLifecycleNode(context=ctx), argv,
                    node_name=NODE_NAME, description=__doc__.strip(), params=PARAMS,
                    params_file='config/estimator.yaml')


if __name__ == '__main__':
    sys.exit(main())
