"""`recorder` node (contact_recorder): records live topics to a rosbag2-compatible MCAP bag.

Raw subscriptions (the wire CDR bytes, never decoded): log_time = the message's received_timestamp
(with use_sim_time:=true: the node clock, i.e. /clock time, when the message is taken, as ros2 bag
record --use-sim-time), publish_time = its source_timestamp. Topics are `topics` (or every topic when empty), discovered every
`discovery_period` s; each is subscribed once a publisher is seen, with QoS matching what the
publishers offer (reliable unless one offers best effort; transient_local when all offer it, so latched
topics such as the material descriptors are caught even when the recorder joins late). Each channel
carries the publishers' offered QoS profiles and the type hash. Types that are not installed are
skipped with a warning. Chunks are flushed to disk every `flush_period` s, so a killed recorder's bag
is recoverable by BagReader up to the last flushed chunk; on SIGINT/SIGTERM the recorder first
writes what has already arrived (for up to `drain_timeout` s: a burst it is still behind on), then
finishes the file (summary, index, metadata.yaml).
Service events (`<service>/_service_event`, type `pkg/srv/Name_Event`, published by services and
clients with introspection enabled) are recorded like any topic, with rosbag2's schema of the service.
What a replaying node says about itself is not data: messages on /parameter_events and /rosout whose
origin (ParameterEvent.node, Log.name) is one of `ignore_events_from` or this recorder are left out
(their parameter declarations and log lines; record_node_events:=true keeps them); replayed ones from
other nodes are kept.
"""
import sys
import time
from pathlib import Path

from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.serialization import deserialize_message

from contact_estimator.bags.metadata import INFINITE, qos_profile
from contact_estimator.bags.writer import BagWriter
from contact_estimator.ros.messages import message_class
from contact_estimator.ros.node_runtime import Param, declare_params, drain, run_node
from contact_estimator.ros.topic_filter import topic_selected

__all__ = ['NODE_NAME', 'PARAMS', 'ContactRecorder', 'main', 'qos_to_record']

NODE_NAME = 'contact_recorder'
PARAMS = [
    Param('output', '', 'str', "bag directory (or .mcap file); '' = ./bags/recording_<UTC time>"),
    Param('topics', [], 'str[]', 'topics to record (exact names or fnmatch patterns; [] = all)'),
    Param('exclude_topics', [], 'str[]', 'topics never recorded (exact names or fnmatch patterns)'),
    Param('ignore_events_from', ['/contact_replay'], 'str[]',
          "nodes whose own /parameter_events and /rosout messages are left out, with this recorder's own"),
    Param('record_node_events', False, 'bool',
          'also record what the nodes of ignore_events_from and this recorder say about themselves on '
          '/parameter_events and /rosout'),
    Param('discovery_period', 0.5, 'float', 'how often to look for new topics [s]'),
    Param('qos_depth', 10000, 'int',
          'subscription history depth (KEEP_LAST): messages held for the recorder between two takes, so '
          'a burst (a replayed bag stamped all at once) is not overwritten before it is written'),
    Param('compression', 'zstd', 'str', "chunk compression: 'zstd' | 'lz4' | 'none'"),
    Param('chunk_size', 262144, 'int', 'MCAP chunk size [bytes] (a chunk is also closed every flush_period)'),
    Param('flush_period', 1.0, 'float', 'close the open chunk and flush it to disk every this many s (0 = off)'),
    Param('split_messages', 0, 'int', 'start a new <name>_N.mcap after this many messages (0 = never)'),
    Param('overwrite', False, 'bool', 'replace an existing bag at output'),
    Param('duration', 0.0, 'float', 'stop after this many s of wall time (0 = until SIGINT/SIGTERM)'),
    Param('progress_period', 5.0, 'float', "log 'recorded N messages' every this many s (0 = never)"),
    Param('drain_timeout', 10.0, 'float',
          'on SIGINT/SIGTERM or at the end of duration: write what has already arrived (until nothing '
          'comes for 0.1 s) for up to this many s before the bag is closed (0 = close at once)'),
]
# topic -> (type, field naming the node a message is about)
NODE_EVENT_TOPICS = {'/parameter_events': ('rcl_interfaces/msg/ParameterEvent', 'node'),
                     '/rosout': ('rcl_interfaces/msg/Log', 'name')}


def qos_to_record(qos) -> dict:
    """rclpy QoSProfile (as offered by a publisher) -> rosbag2 offered_qos_profiles entry."""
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


def logger_name(node_name: str) -> str:
    """'/ns/node' (a node's fully qualified name) or 'ns.node' (its logger name) -> 'ns.node'."""
    return node_name.strip('/').replace('/', '.')


def matching_qos(offered, depth: int) -> QoSProfile:
    """Subscription QoS for the offered profiles: reliable unless one offers best effort,
    transient_local when all offer it."""
    best_effort = any(q.reliability == ReliabilityPolicy.BEST_EFFORT for q in offered)
    latched = all(q.durability == DurabilityPolicy.TRANSIENT_LOCAL for q in offered)
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=depth,
                      reliability=ReliabilityPolicy.BEST_EFFORT if best_effort else ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE)


class ContactRecorder(Node):
    def __init__(self, context=None, **node_options):
        super().__init__(NODE_NAME, context=context, **node_options)
        self.p = p = declare_params(self, PARAMS)
        # SingleThreadedExecutor: rclpy's EventsExecutor (Jazzy, experimental) fails on raw
        # subscriptions with message info ("SystemError: null argument to internal routine").
        self.executor_kind = 'single_threaded'
        self.done = False
        self.exit_code = 0
        if p['discovery_period'] <= 0:
            raise ValueError(f'parameter discovery_period must be > 0, got {p["discovery_period"]}')
        if p['qos_depth'] < 1:
            raise ValueError(f'parameter qos_depth must be >= 1, got {p["qos_depth"]}')
        if p['drain_timeout'] < 0:
            raise ValueError(f'parameter drain_timeout must be >= 0, got {p["drain_timeout"]}')
        out = p['output'] or str(Path('bags') / time.strftime('recording_%Y%m%d_%H%M%S', time.gmtime()))
        self.writer = BagWriter(out, compression=p['compression'], chunk_size=p['chunk_size'],
                                split_messages=p['split_messages'] or None, overwrite=p['overwrite'],
                                custom_data={'recorded_by': NODE_NAME})
        self.output = out
        ignored = [logger_name(n) for n in p['ignore_events_from'] if n.strip('/')]
        self.ignored_nodes = () if p['record_node_events'] else \
            tuple(ignored + [logger_name(self.get_fully_qualified_name())])
        self.subs, self.skipped, self.counts = {}, {}, {}
        self.received = self.write_errors = self.ignored_events = self.lost = 0
        self.started = time.monotonic()
        self.discover()
        # Steady time: under use_sim_time the node clock stands still until /clock comes.
        steady = Clock(clock_type=ClockType.STEADY_TIME)
        self.discovery_timer = self.create_timer(p['discovery_period'], self.discover, clock=steady)
        if p['flush_period'] > 0:
            self.flush_timer = self.create_timer(p['flush_period'], self.flush, clock=steady)
        if p['progress_period'] > 0:
            self.progress_timer = self.create_timer(p['progress_period'], self.log_progress, clock=steady)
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
            if pubs:    # only subscribers so far: no offered QoS to match yet
                self._subscribe(topic, types, pubs)

    def _skip(self, topic: str, reason) -> None:
        self.skipped[topic] = str(reason)
        self.get_logger().warning(f'not recording {topic}: {reason}')

    def _subscribe(self, topic, types, pubs):
        type_name = types[0]
        if len(types) > 1:
            self.get_logger().warning(f'{topic} has several types {types}; recording {type_name}')
        try:
            cls = message_class(type_name)
        except (ImportError, ValueError) as exc:
            return self._skip(topic, exc)
        offered = [pub.qos_profile for pub in pubs if pub.topic_type == type_name] or \
            [pub.qos_profile for pub in pubs]
        depth = self.p['qos_depth']
        qos = matching_qos(offered, depth)
        try:
            self.writer.add_topic(topic, type_name, [qos_to_record(q) for q in offered])
        except Exception as exc:  # noqa: BLE001 - e.g. no schema for the type
            return self._skip(topic, exc)
        self.counts[topic] = 0
        events = SubscriptionEventCallbacks(message_lost=self._on_lost(topic))
        self.subs[topic] = self.create_subscription(cls, topic, self._callback(topic, type_name), qos,
                                                    raw=True, event_callbacks=events)
        hashes = sorted({str(pub.topic_type_hash) for pub in pubs})
        self.get_logger().info(f'recording {topic} [{type_name}] ({qos.reliability.name.lower()}, '
                               f'{qos.durability.name.lower()}, depth {depth}; type hash {hashes})')

    def _about_ignored_node(self, topic: str, type_name: str, data: bytes) -> bool:
        """True for a /parameter_events or /rosout message about a node of `ignored_nodes`."""
        expected, field = NODE_EVENT_TOPICS[topic]
        if type_name != expected:
            return False
        try:
            origin = logger_name(getattr(deserialize_message(data, message_class(expected)), field))
        except Exception:  # noqa: BLE001 - not decodable: record it as it is
            return False
        return any(origin == n or origin.startswith(n + '.') for n in self.ignored_nodes)

    def _callback(self, topic, type_name):
        writer, counts = self.writer, self.counts
        filtered = bool(self.ignored_nodes) and topic in NODE_EVENT_TOPICS

        clock = self.get_clock()

        def on_message(data, info):
            if filtered and self._about_ignored_node(topic, type_name, data):
                self.ignored_events += 1
                return
            log_time = clock.now().nanoseconds if clock.ros_time_is_active else info['received_timestamp']
            try:
                writer.write_raw(topic, data, log_time, info['source_timestamp'])
            except Exception as exc:  # noqa: BLE001 - a bad message must not end the recording
                self.write_errors += 1
                self.get_logger().error(f'cannot write {topic}: {exc}', throttle_duration_sec=1.0)
                return
            counts[topic] += 1
            self.received += 1
        return on_message

    def _on_lost(self, topic):
        def on_lost(status):
            self.lost += status.total_count_change
            self.get_logger().error(f'{topic}: {status.total_count_change} messages lost before they '
                                    f'reached the recorder ({status.total_count} so far)',
                                    throttle_duration_sec=1.0)
        return on_lost

    def log_progress(self):
        self.get_logger().info(f'recorded {self.received} messages on {len(self.subs)} topics')

    def flush(self):
        try:
            self.writer.flush()
        except Exception as exc:  # noqa: BLE001
            self.get_logger().error(f'flush failed: {exc}', throttle_duration_sec=5.0)

    def finish(self, executor):
        """Drain what is already queued (up to drain_timeout), then finish the bag (index,
        summary, metadata.yaml)."""
        self.discovery_timer.cancel()
        limit = self.p['drain_timeout']
        if limit > 0:
            n, secs, cut = drain(executor, lambda: self.received + self.ignored_events, limit)
            log = self.get_logger()
            (log.warning if cut else log.info)(
                f'drained {n} messages in {secs:.2f} s after the stop'
                + (f'; stopped at drain_timeout ({limit:g} s) with messages still waiting: '
                   'those are not in the bag' if cut else ''))
        for sub in list(self.subs.values()):
            self.destroy_subscription(sub)
        self.writer.close()
        self.get_logger().info(f'bag {self.output} closed: {self.received} messages on '
                               f'{len(self.subs)} topics; {self.write_errors} write errors; '
                               f'{self.lost} lost; {self.ignored_events} own node events left out')


def main(argv=None) -> int:
    return run_node(lambda ctx: ContactRecorder(context=ctx), argv, node_name=NODE_NAME,
                    description=__doc__.strip(), params=PARAMS, params_file='config/recorder.yaml')


if __name__ == '__main__':
    sys.exit(main())
