"""`replay` node (contact_replay): publishes a contact stream, synthetic or from any rosbag2 MCAP bag.

source:=synthetic  the physics (config/dataset.yaml: forcing, time grid, solver) for `materials`, with
                   measurement noise `noise_sigma` (seed `seed`); per material and sample it publishes
                   measured_state, true_state, applied_force, true_wrench, plus one latched descriptor,
                   every Δt/rate seconds.
source:=bag        every topic of `bag_path` (bag directory, split bags, or a bare .mcap) with its
                   recorded type and QoS, in log-time order, recorded timing scaled by `rate`; the stored
                   CDR bytes are published as they are. Topics whose type is not installed, or not CDR,
                   are skipped with a warning.
stamp_mode         keep:  header stamps as recorded (synthetic: onset + t with the fixed onset epoch
                          of generated bags, 1.7e9 s, so a synthetic stream equals the generated bag);
                   shift: every stamp moved by one constant so the stream starts now (intervals kept,
                          so `t = stamp - first stamp` stays the sample time at any rate);
                   now:   each message stamped with its publish time.
                   For raw bag data only messages whose first field is std_msgs/Header are re-stamped
                   (the 8 stamp bytes right after the CDR encapsulation header are patched).
clock:=true        also publishes rosgraph_msgs/Clock on /clock (best effort, depth 1, as ros2 bag play
                   --clock) at clock_frequency Hz of wall time: the stream's recorded time (synthetic: the
                   stamps; bag: the log times) scaled by `rate`, from the stream start on (also while
                   waiting for subscribers); with stamp_mode shift, shifted like the stamps; with loop it
                   keeps increasing. Nodes with use_sim_time:=true then run on the stream's time.
QoS of each publisher: the source's (synthetic: reliable; bag: as recorded), overridable with the
standard qos_overrides.<topic>.publisher.{history,depth,reliability,durability} parameters.
Nothing published is dropped by the publisher: each topic's history holds all its messages of a pass
(up to max_qos_depth), a reliable publisher never overwrites a message of its history that a
subscriber has not acknowledged yet (it waits up to ack_timeout for the acknowledgements), and the
node waits for them again before it exits. A subscriber that must not lose a burst needs a history
that deep as well (the recorder's default qos_depth is 10000).
"""
import sys
import time

from rclpy.clock import Clock as RclpyClock, ClockType
from rclpy.duration import Duration
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSPolicyKind, QoSProfile, ReliabilityPolicy
from rclpy.qos_overriding_options import QoSOverridingOptions
from rosgraph_msgs.msg import Clock

from contact_estimator.bags.cdr import read_cdr_stamp, restamp_cdr
from contact_estimator.ros.messages import message_class, ns_to_stamp
from contact_estimator.ros.node_runtime import (
    Param,
    check_executor,
    declare_params,
    executor_param,
    run_node,
)
from contact_estimator.ros.replay_sources import BagSource, Event, SyntheticSource
from contact_estimator.ros.topic_filter import parse_remap, parse_wait_rules

__all__ = ['NODE_NAME', 'PARAMS', 'STAMP_MODES', 'ContactReplay', 'main', 'make_qos']

NODE_NAME = 'contact_replay'
STAMP_MODES = ('keep', 'shift', 'now')
PARAMS = [
    Param('source', 'synthetic', 'str', "'synthetic' (physics) or 'bag' (rosbag2 MCAP at bag_path)"),
    Param('rate', 1.0, 'float', 'playback speed factor (> 0): period = Δt/rate, bag timing / rate'),
    Param('loop', False, 'bool', 'start over at the end (with stamp_mode shift the stamps keep increasing)'),
    Param('stamp_mode', 'keep', 'str', 'header stamps: keep | shift (start now, intervals kept) | now'),
    Param('materials', ['material_3'], 'str[]', 'synthetic: material names from config/materials.yaml'),
    Param('noise_sigma', 0.01, 'float', 'synthetic: measurement noise level (dataset.yaml noise.mode)'),
    Param('noise_mode', '', 'str', "synthetic: 'relative' | 'absolute' ('' = dataset.yaml)"),
    Param('seed', 0, 'int', 'synthetic: noise seed'),
    Param('dataset_config', 'dataset', 'str', 'synthetic: dataset config (name under config/ or path)'),
    Param('t_end', 0.0, 'float', 'synthetic: end time [s] (0 = dataset config time.t_end)'),
    Param('frame_id', 'contact', 'str', 'synthetic: header frame_id'),
    Param('topic_prefix', '/contact', 'str', 'synthetic: topics are <prefix>/<material>/<kind>'),
    Param('bag_path', '', 'str', 'bag: bag directory or .mcap file'),
    Param('include_topics', [], 'str[]', 'only these topics (exact names or fnmatch patterns; [] = all)'),
    Param('exclude_topics', [], 'str[]', 'skip these topics (exact names or fnmatch patterns)'),
    Param('remap', [], 'str[]', "publish topic FROM as TO: entries 'FROM:=TO'"),
    Param('qos_depth', 1000, 'int',
          'publisher history depth (KEEP_LAST); a topic with more messages per pass gets that many, up to '
          'max_qos_depth, so a burst (a bag stamped all at once) never overruns the history'),
    Param('max_qos_depth', 100000, 'int', 'largest publisher history depth'),
    Param('ack_timeout', 5.0, 'float',
          'before a reliable publisher overruns its history (qos_depth messages not yet acknowledged) '
          'and at the end, wait up to this many s for every subscriber to acknowledge (0 = never wait)'),
    Param('wait_for_subscribers', [], 'str[]',
          "before starting, wait until topics have subscribers: 'TOPIC=N' or '*=N' (every replayed topic; "
          "/clock only by name)"),
    Param('wait_timeout', 10.0, 'float', 'give up waiting for subscribers after this many s (then start)'),
    Param('settle_time', 0.5, 'float',
          's to wait after wait_for_subscribers is met: a writer can see a reader matched before the '
          'reader has matched the writer, and reliable samples sent in that gap are lost'),
    Param('exit_when_done', True, 'bool', 'exit (rc 0) when the stream ends (not with loop)'),
    Param('linger', 1.0, 'float', 's to keep publishers alive after the last message before exiting'),
    Param('progress_period', 2.0, 'float', 'log progress every this many s (0 = never)'),
    Param('clock', False, 'bool', "publish /clock (rosgraph_msgs/Clock) from the stream's recorded time"),
    Param('clock_frequency', 100.0, 'float', '/clock messages per second of wall time'),
    executor_param(),
]
OVERRIDABLE = (QoSPolicyKind.HISTORY, QoSPolicyKind.DEPTH, QoSPolicyKind.RELIABILITY, QoSPolicyKind.DURABILITY)


def make_qos(depth: int, reliability: str, durability: str) -> QoSProfile:
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=depth,
                      reliability=(ReliabilityPolicy.BEST_EFFORT if reliability == 'best_effort'
                                   else ReliabilityPolicy.RELIABLE),
                      durability=(DurabilityPolicy.TRANSIENT_LOCAL if durability == 'transient_local'
                                  else DurabilityPolicy.VOLATILE))


def check_params(p: dict) -> None:
    if p['rate'] <= 0:
        raise ValueError(f'parameter rate must be > 0, got {p["rate"]}')
    if p['stamp_mode'] not in STAMP_MODES:
        raise ValueError(f'parameter stamp_mode must be one of {STAMP_MODES}, got {p["stamp_mode"]!r}')
    if p['qos_depth'] < 1:
        raise ValueError(f'parameter qos_depth must be >= 1, got {p["qos_depth"]}')
    if p['max_qos_depth'] < p['qos_depth']:
        raise ValueError(f'parameter max_qos_depth must be >= qos_depth, got {p["max_qos_depth"]}')
    if p['ack_timeout'] < 0:
        raise ValueError(f'parameter ack_timeout must be >= 0, got {p["ack_timeout"]}')
    if p['clock'] and p['stamp_mode'] == 'now':
        raise ValueError('parameter clock needs stamp_mode keep or shift (with now, stamps are wall time)')
    if not p['clock_frequency'] > 0:
        raise ValueError(f'parameter clock_frequency must be > 0, got {p["clock_frequency"]}')
    check_executor(p['executor'])


def make_source(p: dict):
    """(source, timer period [s]) for the parameters `p`."""
    if p['source'] == 'synthetic':
        source = SyntheticSource(p['materials'], p['noise_sigma'], p['noise_mode'], p['seed'],
                                 p['dataset_config'], p['t_end'], p['frame_id'], p['topic_prefix'])
        source.select(p['include_topics'], p['exclude_topics'])
        return source, min(source.dt / p['rate'], 0.01)
    if p['source'] == 'bag':
        return BagSource(p['bag_path'], p['include_topics'], p['exclude_topics']), 0.002
    raise ValueError(f"parameter source must be 'synthetic' or 'bag', got {p['source']!r}")


class ContactReplay(Node):
    """Publishes the events of a source on time (a timer publishes everything that is due)."""

    def __init__(self, context=None, **node_options):
        super().__init__(NODE_NAME, context=context, **node_options)
        self.p = p = declare_params(self, PARAMS)
        check_params(p)
        self.executor_kind = p['executor']
        self.done = False
        self.exit_code = 0
        self.remap = parse_remap(p['remap'])
        self.source, tick = make_source(p)
        for topic, reason in getattr(self.source, 'skipped', {}).items():
            self.get_logger().warning(f'skipping topic {topic}: {reason}')
        if not self.source.topics:
            raise ValueError('nothing to publish: no topic left after include/exclude/type checks')
        self._create_publishers(p)
        for topic, msg in self.source.latched_messages():
            if topic in self.pubs:
                self.pubs[topic].publish(msg)
        self.wait_rules = parse_wait_rules(p['wait_for_subscribers'])
        self.pub_clock = self.create_publisher(Clock, '/clock', QoSProfile(
            depth=1, reliability=ReliabilityPolicy.BEST_EFFORT)) if p['clock'] else None
        self._check_wait_topics()
        self.wait_deadline = time.monotonic() + p['wait_timeout']
        self.ready_at = self.started = self.events = self.pending = self.finished_at = None
        self.published = self.loops = self.ack_waits = self.ack_timeouts = 0
        self.stamp_offset = self.last_offset_ns = 0
        self._shift = None
        self.last_progress = time.monotonic()
        self.next_clock, self._clock_msg = 0.0, Clock()
        self.timer = self.create_timer(tick, self.on_tick, clock=RclpyClock(clock_type=ClockType.STEADY_TIME))
        self.get_logger().info(
            f'replay source={p["source"]} topics={len(self.pubs)} messages={self.source.count} '
            f'rate={p["rate"]} stamp_mode={p["stamp_mode"]} loop={p["loop"]} clock={p["clock"]}')

    def _create_publishers(self, p: dict) -> None:
        """One publisher per topic: the source's QoS (or the qos_overrides parameters), a history as
        deep as the topic's messages per pass (qos_depth..max_qos_depth)."""
        self.pubs, self.unacked, self.depth = {}, {}, {}
        for topic, type_name in sorted(self.source.topics.items()):
            q = self.source.qos(topic)
            latched_synthetic = q['durability'] == 'transient_local' and p['source'] == 'synthetic'
            depth = 1 if latched_synthetic else \
                min(max(p['qos_depth'], self.source.topic_count(topic)), p['max_qos_depth'])
            pub = self.create_publisher(message_class(type_name), self.remap.get(topic, topic),
                                        make_qos(depth, q['reliability'], q['durability']),
                                        qos_overriding_options=QoSOverridingOptions(OVERRIDABLE))
            self.pubs[topic] = pub
            self.depth[topic] = pub.qos_profile.depth
            # Only reliable publishers get acknowledgements to wait for.
            if pub.qos_profile.reliability == ReliabilityPolicy.RELIABLE and p['ack_timeout'] > 0:
                self.unacked[topic] = 0

    def _publish_clock(self, now: float, offset_ns: int) -> None:
        """/clock = the stream's recorded time at `offset_ns` after its start (at most clock_frequency Hz)."""
        if self.pub_clock is None or now < self.next_clock:
            return
        period = 1.0 / self.p['clock_frequency']
        self.next_clock = max(self.next_clock + period, now) if self.next_clock else now + period
        shift = self._shift if (self.p['stamp_mode'] == 'shift' and self._shift is not None) else 0
        ns_to_stamp(self.source.start_ns + offset_ns + self.stamp_offset + shift, self._clock_msg.clock)
        self.pub_clock.publish(self._clock_msg)

    def _check_wait_topics(self):
        published = set(self.pubs) | {self.remap.get(t, t) for t in self.pubs} | \
            ({'/clock'} if self.pub_clock else set())
        for topic, _n in self.wait_rules:
            if topic != '*' and topic not in published:
                raise ValueError(f'wait_for_subscribers names {topic!r}, which is not published')

    def _subscribers_ready(self) -> bool:
        for topic, n in self.wait_rules:
            pubs = self.pubs.values() if topic == '*' else [
                pub for t, pub in self.pubs.items() if t == topic or self.remap.get(t) == topic]
            if topic == '/clock' and self.pub_clock is not None:
                pubs = [self.pub_clock]
            if any(pub.get_subscription_count() < n for pub in pubs):
                return False
        return True

    def _ready_to_start(self, now: float) -> bool:
        if not self._subscribers_ready():
            if now < self.wait_deadline:
                return False
            self.get_logger().warning('wait_for_subscribers timed out; starting anyway')
        elif self.wait_rules:
            self.ready_at = now if self.ready_at is None else self.ready_at
            if now - self.ready_at < self.p['settle_time']:
                return False
        return True

    def on_tick(self):
        """Publish everything that is due; start, loop and finish the stream."""
        now = time.monotonic()
        if self.started is None:
            if not self._ready_to_start(now):
                self._publish_clock(now, 0)
                return
            self._start_pass(now)
        if self.finished_at is not None:
            if now - self.finished_at >= self.p['linger'] and self.p['exit_when_done']:
                self.done = True
            return
        due_ns = int((now - self.started) * self.p['rate'] * 1e9)
        self._publish_clock(now, due_ns)
        while True:
            if self.pending is None:
                self.pending = next(self.events, None)
                if self.pending is None:
                    self._end_of_pass(now)
                    return
            if self.pending.offset_ns > due_ns:
                break
            self._publish(self.pending)
            self.pending = None
        if self.p['progress_period'] > 0 and now - self.last_progress >= self.p['progress_period']:
            self.last_progress = now
            self.get_logger().info(f'published {self.published}/{self.source.count * (self.loops + 1)}')

    def _start_pass(self, now):
        self.started = now
        self.events = iter(self.source.events())
        if self._shift is None and self.p['stamp_mode'] == 'shift':
            # One constant for stamps and /clock: the stream starts now.
            self._shift = self.get_clock().now().nanoseconds - self.source.start_ns

    def _end_of_pass(self, now):
        self.loops += 1
        if self.p['loop']:
            # Next pass starts one sample period (or 1 ms) after this one's last message.
            gap = int(getattr(self.source, 'dt', 0.001) * 1e9)
            self.stamp_offset += self.last_offset_ns + gap
            self._start_pass(now + gap * 1e-9 / self.p['rate'])
            return
        for topic in self.unacked:
            self._wait_acked(topic)
        self.finished_at = time.monotonic()
        self.get_logger().info(f'replay finished: {self.published} messages published; '
                               f'waited {self.ack_waits} times for acknowledgements ({self.ack_timeouts} past ack_timeout)')

    def _wait_acked(self, topic: str) -> None:
        """Block (up to ack_timeout) until every subscriber acknowledged all of `topic` so far."""
        self.ack_waits += 1
        if not self.pubs[topic].wait_for_all_acked(Duration(seconds=self.p['ack_timeout'])):
            self.ack_timeouts += 1
            self.get_logger().warning(f'{topic}: subscribers did not acknowledge within '
                                      f'{self.p["ack_timeout"]} s; publishing on', throttle_duration_sec=1.0)
        self.unacked[topic] = 0

    def _publish(self, ev: Event):
        self.last_offset_ns = ev.offset_ns
        payload = ev.payload
        mode = self.p['stamp_mode']
        if isinstance(payload, bytes):
            if mode != 'keep' and self.source.header_first.get(ev.topic):
                payload = self._restamped(payload, mode)
        else:
            payload = payload()
            if mode == 'now':
                ns_to_stamp(self.get_clock().now().nanoseconds, payload.header.stamp)
            elif mode == 'shift':
                ns_to_stamp(self._shifted(ev.stamp_ns), payload.header.stamp)
        if ev.topic in self.unacked:
            if self.unacked[ev.topic] >= self.depth[ev.topic]:
                self._wait_acked(ev.topic)      # the next message would overwrite an unacknowledged one
            self.unacked[ev.topic] += 1
        self.pubs[ev.topic].publish(payload)
        self.published += 1

    def _restamped(self, payload: bytes, mode: str) -> bytes:
        if mode == 'now':
            new_stamp = self.get_clock().now().nanoseconds
        else:
            orig = read_cdr_stamp(payload)
            new_stamp = None if orig is None else self._shifted(orig)
        patched = None if new_stamp is None else restamp_cdr(payload, new_stamp)
        return payload if patched is None else patched

    def _shifted(self, stamp_ns: int) -> int:
        """stamp + (now - stream start, fixed at the first pass) + loop offset."""
        return stamp_ns + self._shift + self.stamp_offset


def main(argv=None) -> int:
    return run_node(lambda ctx: ContactReplay(context=ctx), argv, node_name=NODE_NAME,
                    description=__doc__.strip(), params=PARAMS, params_file='config/replay.yaml')


if __name__ == '__main__':
    sys.exit(main())
