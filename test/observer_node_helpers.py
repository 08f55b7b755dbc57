"""Helpers of the observer-mode node tests: a forcing-shift contact bag (a push no model was trained
on: contact starting mid-stream, other offset, amplitudes and frequencies up to 2.8 Hz), and an
in-process probe that collects every output of the estimator in observer mode."""
from contact_estimator.data.contact_bag import write_contact_bag
from contact_estimator.data.series import ContactData
from contact_estimator.physics.forcing import Forcing
from contact_estimator.physics.pushes import Onset
from node_helpers import Probe, output_qos
from observer_helpers import stream

SHIFT = Onset(Forcing(90.0, ((60.0, 0.45, 0.3), (35.0, 1.9, 1.0), (15.0, 2.8, 2.0))), 0.5)


def shift_bag(tmp_path, name: str, t_end: float, seed: int):
    """(bag dir, MaterialSeries with truth, per-channel noise std) of `name` under SHIFT, sigma 0.01."""
    s, std = stream(name, forcing=SHIFT, t_end=t_end, seed=seed)
    bag = write_contact_bag(tmp_path / f'shift_{name}', ContactData([s], source={'kind': 'test', 'push': 'shift'}))
    return bag, s, std


def replay_params(bag, name: str, rate: float) -> dict:
    topics = [f'/contact/{name}/measured_state', f'/contact/{name}/applied_force']
    return {'source': 'bag', 'bag_path': str(bag), 'rate': rate, 'include_topics': topics,
            'wait_for_subscribers': [f'{t}=1' for t in topics], 'wait_timeout': 30.0, 'linger': 0.5}


class ObserverProbe(Probe):
    """Probe plus the observer's outputs (~/wrench_sigma, ~/observer) and the input stamps' order."""

    def __init__(self, context, outputs=True):
        super().__init__(context, prefix='/observer_probe', outputs=outputs)
        self.sigma, self.observer = [], []
        if not outputs:         # diagnostics and parameters only: another process reads the outputs
            return
        from geometry_msgs.msg import WrenchStamped
        from std_msgs.msg import Float64MultiArray
        qos = output_qos()
        self.node.create_subscription(WrenchStamped, f'{self.target}/wrench_sigma', self.sigma.append, qos)
        self.node.create_subscription(Float64MultiArray, f'{self.target}/observer', self.observer.append, qos)

    def outputs_matched(self) -> bool:
        """Matched on both sides: this probe's readers have each matched a writer, and the
        estimator's diagnostics (the only node that publishes them) say that its writers have
        matched a subscriber. The graph alone shows only the reader's side."""
        if not all(sub.get_publisher_count() for sub in self.node.subscriptions
                   if sub.topic_name.startswith(f'{self.target}/')):
            return False
        values = self.last_diag()[2]
        return all(int(values.get(f'{name}_subscribers', 0)) >= 1 for name in ('wrench', 'wrench_sigma', 'observer'))
