"""`recorder` node (contact_recorder): records live topics to a rosbag2-compatible MCAP bag.

Raw subscriptions (the wire CDR bytes, never decoded): log_time = the message's received_timestamp,
publish_time = its source_timestamp. Topics are `topics` (or every topic when empty), discovered every
`discovery_period` s; each is subscribed once a publisher is seen, with QoS matching what the
publishers offer (reliable unless one offers best effort; transient_local when all offer it, so latched
topics such as the material descriptors are caught even when the recorder joins late). Each channel
carries the publishers' offered QoS profiles and the type hash. Types that are not installed are
skipped with a warning. Chunks are flushed to disk every `flush_period` s, so a killed recorder's bag
is recoverable by BagReader up to the last flushed chunk; on SIGINT/SIGTERM the recorder first
drains everything already received, then finishes the file (summary, index, metadata.yaml).
"""
import sys
import time
from pathlib import Path

from contact_estimator.ros.node_runtime import Param, declare_params, drain, run_node
from contact_estimator.ros.replay_node import topic_selected

NODE_NAME = 'contact_recorder'
PARAMS = [
    Param('output', '', 'str', "bag directory (or .mcap file); '' = ./bags/recording_<UTC time>"),
    Param('topics', [], 'str[]', 'topics to record (exact names or fnmatch patterns; [] = all)'),
    Param('exclude_topics', [], 'str[]', 'topics never recorded (exact names or fnmatch patterns)'),
    Param('discovery_period', 0.5, 'float', 'how often to look for new topics [s]'),
    Param('qos_depth', 1000, 'int', 'subscription history depth (KEEP_LAST)'),
    Param('compression', 'zstd', 'str', "chunk compression: 'zstd' | 'lz4' | 'none'"),
    Param('chunk_size', 262144, 'int', 'MCAP chunk size [bytes] (a chunk is also closed every flush_period)'),
    Param('flush_period', 1.0, 'float', 'close the open chunk and flush it to disk every this many s (0 = off)'),
    Param('split_messages', 0, 'int', 'start a new <name>_N.mcap after this many messages (0 = never)'),
    Param('overwrite', False, 'bool', 'replace an existing bag at output'),
    Param('duration', 0.0, 'float', 'stop after this many s (0 = until SIGINT/SIGTERM)'),
]


def qos_to_record(qos) -> dict:
    """rclpy QoSProfile (as offered by a publisher) -> rosbag2 offered_qos_profiles entry."""
    from contact_estimator.bags.metadata import INFINITE, qos_profile

    def dur(d):
        ns = int(d.nanoseconds)
        if ns >= 2 ** 63 - 1:
            return dict(INFINITE)
        sec, nsec = divmod(ns, 1_000_000_000)
        return {'sec': sec, 'nsec': nsec}

    def name(policy):
        return policy.name.lower()

    return qos_profile(history=name(qos.history), depth=int(qos.depth), reliability=name(qos.reliability),
                       durability=name(qos.durability), deadline=dur(qos.deadline),
                       lifespan=dur(qos.lifespan), liveliness=name(qos.liveliness),
                       liveliness_lease_duration=dur(qos.liveliness_lease_duration),
                       avoid_ros_namespace_conventions=bool(qos.avoid_ros_namespace_conventions))


def flush_bag(writer) -> None:
    """Close the open chunk and push it to the OS, so a killed process leaves it readable."""
    writer.flush()


def _build_node_class():
    from rclpy.node import Node
    from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

    from contact_estimator.bags.writer import BagWriter
    from contact_estimator.ros.messages import message_class

    class ContactRecorder(Node):
        def __init__(self, context=None):
            super().__init__(NODE_NAME, context=context)
            self.p = p = declare_params(self, PARAMS)
            # SingleThreadedExecutor: rclpy's EventsExecutor (Jazzy, experimental) fails on raw
            # subscriptions with message info ("SystemError: null argument to internal routine").
            self.executor_kind = 'single_threaded'
            self.done = False
            self.exit_code = 0
            for key in ('discovery_period',):
                if p[key] <= 0:
                    raise ValueError(f'parameter {key} must be > 0, got {p[key]}')
            if p['qos_depth'] < 1:
                raise ValueError(f'parameter qos_depth must be >= 1, got {p["qos_depth"]}')
            out = p['output'] or str(Path('bags') / time.strftime('recording_%Y%m%d_%H%M%S', time.gmtime()))
            self.writer = BagWriter(out, compression=p['compression'], chunk_size=p['chunk_size'],
                                    split_messages=p['split_messages'] or None, overwrite=p['overwrite'],
                                    custom_data={'recorded_by': NODE_NAME})
            self.output = out
            self.subs = {}
            self.skipped = {}
            self.counts = {}
            self.received = 0
            self.write_errors = 0
            self.started = time.monotonic()
            self.discover()
            self.discovery_timer = self.create_timer(p['discovery_period'], self.discover)
            if p['flush_period'] > 0:
                self.flush_timer = self.create_timer(p['flush_period'], self.flush)
            self.get_logger().info(f'recording {p["topics"] or "all topics"} to {out}')

        def _wanted(self, topic: str) -> bool:
            return topic_selected(topic, self.p['topics'], self.p['exclude_topics'])

        def discover(self):
            """Subscribe to every selected topic that has a publisher and is not recorded yet."""
            if self.p['duration'] > 0 and time.monotonic() - self.started >= self.p['duration']:
                self.done = True
                return
            for topic, types in self.get_topic_names_and_types():
                if topic in self.subs or topic in self.skipped or not self._wanted(topic):
                    continue
                pubs = self.get_publishers_info_by_topic(topic)
                if not pubs:
                    continue   # only subscribers so far: no offered QoS to match yet
                type_name = types[0]
                if len(types) > 1:
                    self.get_logger().warning(f'{topic} has several types {types}; recording {type_name}')
                try:
                    cls = message_class(type_name)
                except (ImportError, ValueError) as exc:
                    self.skipped[topic] = str(exc)
                    self.get_logger().warning(f'not recording {topic}: {exc}')
                    continue
                offered = [pub.qos_profile for pub in pubs if pub.topic_type == type_name] or \
                    [pub.qos_profile for pub in pubs]
                best_effort = any(q.reliability == ReliabilityPolicy.BEST_EFFORT for q in offered)
                latched = all(q.durability == DurabilityPolicy.TRANSIENT_LOCAL for q in offered)
                qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=self.p['qos_depth'],
                                 reliability=(ReliabilityPolicy.BEST_EFFORT if best_effort
                                              else ReliabilityPolicy.RELIABLE),
                                 durability=(DurabilityPolicy.TRANSIENT_LOCAL if latched
                                             else DurabilityPolicy.VOLATILE))
                try:
                    self.writer.add_topic(topic, type_name, [qos_to_record(q) for q in offered])
                except Exception as exc:  # noqa: BLE001 - e.g. no schema for the type
                    self.skipped[topic] = str(exc)
                    self.get_logger().warning(f'not recording {topic}: {exc}')
                    continue
                hashes = {str(pub.topic_type_hash) for pub in pubs}
                self.counts[topic] = 0
                self.subs[topic] = self.create_subscription(cls, topic, self._callback(topic), qos, raw=True)
                self.get_logger().info(f'recording {topic} [{type_name}] '
                                       f'({"best_effort" if best_effort else "reliable"}'
                                       f'{", transient_local" if latched else ""}; type hash {sorted(hashes)})')

        def _callback(self, topic):
            writer, counts = self.writer, self.counts

            def on_message(data, info):
                try:
                    writer.write_raw(topic, data, info['received_timestamp'], info['source_timestamp'])
                except Exception as exc:  # noqa: BLE001 - a bad message must not end the recording
                    self.write_errors += 1
                    self.get_logger().error(f'cannot write {topic}: {exc}', throttle_duration_sec=1.0)
                    return
                counts[topic] += 1
                self.received += 1
            return on_message

        def flush(self):
            try:
                flush_bag(self.writer)
            except Exception as exc:  # noqa: BLE001
                self.get_logger().error(f'flush failed: {exc}', throttle_duration_sec=5.0)

        def finish(self, executor):
            """Drain what is already queued, then finish the bag (index, summary, metadata.yaml)."""
            self.discovery_timer.cancel()
            drain(executor, lambda: self.received)
            for sub in list(self.subs.values()):
                self.destroy_subscription(sub)
            self.writer.close()
            self.get_logger().info(f'bag {self.output} closed: {self.received} messages on '
                                   f'{len(self.subs)} topics; {self.write_errors} write errors')

    return ContactRecorder


def main(argv=None) -> int:
    return run_node(lambda ctx: _build_node_class()(context=ctx), argv, prog='recorder', node_name=NODE_NAME,
                    description=__doc__.strip(), params=PARAMS, params_file='config/recorder.yaml')


if __name__ == '__main__':
    sys.exit(main())
