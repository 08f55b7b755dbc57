"""Recorder node over real DDS: SIGTERM / SIGKILL mid-stream, the replaying node's own events left
out, service events recorded and replayed with rosbag2's schema.

Recorded bags are read back with independent readers (rosbags, the mcap library). Every wait is bounded.
"""
import signal
import subprocess
import time

import numpy as np
import yaml
from node_helpers import (
    PY,
    Probe,
    output_of,
    read_mcap_independent,
    read_rosbags,
    start,
    stop,
    wait_exit,
    wait_for_text,
    wait_until,
)


def test_recorder_sigterm_and_sigkill_mid_stream(ros_env, tmp_path):
    """SIGTERM mid-stream: a complete bag with every message received, none lost in between.
    SIGKILL mid-stream: BagReader recovers the file up to the last flushed chunk."""
    from rclpy.serialization import deserialize_message
    from sensor_msgs.msg import JointState

    from contact_estimator.bags.reader import BagReader
    topic = '/contact/material_3/measured_state'
    term_out, kill_out = tmp_path / 'term_bag', tmp_path / 'kill_bag'
    rec_term = start('recorder_node', 'contact_recorder',
                     {'output': str(term_out), 'topics': ['/contact/*'], 'discovery_period': 0.2,
                      'flush_period': 0.3}, ros_env, tmp_path, 'rec_term')
    rec_kill = start('recorder_node', 'contact_recorder',
                     {'output': str(kill_out), 'topics': [topic], 'discovery_period': 0.2,
                      'flush_period': 0.3, 'compression': 'none'}, ros_env, tmp_path, 'rec_kill')
    rep = start('replay_node', 'contact_replay',
                {'source': 'synthetic', 'rate': 5.0, 'loop': True, 'stamp_mode': 'shift',
                 'wait_for_subscribers': ['*=1', f'{topic}=2'], 'wait_timeout': 30.0},
                ros_env, tmp_path, 'rep_loop')
    try:
        wait_for_text(rec_term, f'recording {topic}', 30)
        wait_for_text(rec_kill, f'recording {topic}', 30)
        # Mid-stream, once the recorder to be killed has flushed chunks (~150 messages) to disk.
        wait_until(lambda: sum(f.stat().st_size for f in kill_out.glob('*.mcap')) > 20_000, 30,
                   'flushed chunks of the recorder to be killed')
        rec_kill.kill()
        rec_kill.wait(timeout=10)
        rc = stop(rec_term, signal.SIGTERM)
        assert rc == 0, output_of(rec_term)
    finally:
        stop(rep, signal.SIGTERM)
        for p in (rec_term, rec_kill):
            if p.poll() is None:
                p.kill()
                p.wait(timeout=10)
    log = output_of(rec_term)
    assert 'closed' in log and 'Traceback' not in log, log
    # Complete bag: metadata.yaml + summary; rosbags reads it; counts agree with the recorder's log.
    assert (term_out / 'metadata.yaml').is_file()
    recorded = read_rosbags(term_out)
    n_total = sum(len(v[1]) for v in recorded.values())
    assert f'closed: {n_total} messages' in log, (n_total, log[-500:])
    meta = yaml.safe_load((term_out / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    assert meta['message_count'] == n_total
    msgs = [deserialize_message(b, JointState) for b in recorded[topic][1]]
    assert len(msgs) > 100
    stamps = np.array([m.header.stamp.sec * 10**9 + m.header.stamp.nanosec for m in msgs])
    steps = np.diff(stamps)
    # shift + loop keeps a 10 ms sample spacing across passes: any lost message shows as a gap.
    assert np.all(np.abs(steps - 10_000_000) <= 1), f'gaps/duplicates in the recorded stream: {set(steps.tolist())}'
    assert len(recorded['/contact/material_3/descriptor'][1]) == 1
    # Killed recorder: no summary; metadata.yaml from its last flush; the project's reader recovers
    # the flushed chunks (test_bag_reindex: `bag reindex` then makes the bag complete).
    assert (kill_out / 'metadata.yaml').is_file()
    reader = BagReader(kill_out)
    assert reader.recovered
    raws = list(reader.messages())
    assert len(raws) > 50, len(raws)
    kstamps = [deserialize_message(r.data, JointState).header.stamp for r in raws]
    kns = np.array([s.sec * 10**9 + s.nanosec for s in kstamps])
    assert np.all(np.diff(kns) == 10_000_000)


def _events_of(recorded, topic, type_name, field):
    from rclpy.serialization import deserialize_message

    from contact_estimator.ros.messages import message_class
    if topic not in recorded:
        return []
    return [getattr(deserialize_message(b, message_class(type_name)), field) for b in recorded[topic][1]]


def test_recorder_leaves_out_the_replaying_nodes_own_events(ros_env, tmp_path, rclpy_context):
    """Recording everything while a bag is replayed: the replay node's (and the recorder's) own
    parameter events and log lines are not recorded; with record_node_events:=true they are.
    (Was: test_round_trip_real_talker_bag failed 5 of 17 runs, '/parameter_events: 24 recorded != 0'.)"""
    from rcl_interfaces.srv import SetParameters
    from rclpy.parameter import Parameter
    from rclpy.serialization import serialize_message
    from std_msgs.msg import String

    from contact_estimator.bags.writer import BagWriter
    source = tmp_path / 'chatter_bag'
    with BagWriter(source) as bag:
        bag.add_topic('/chatter', 'std_msgs/msg/String')
        for i in range(5):
            bag.write_raw('/chatter', serialize_message(String(data=f'hello {i}')), 1000 + i * 1_000_000)
    probe = Probe(rclpy_context, prefix='/events_probe')
    found = {}
    try:
        for tag, params in (('default', {}), ('all', {'record_node_events': True})):
            out = tmp_path / f'{tag}_rec'
            # rosout logs on (no --disable-rosout-logs): both nodes publish their log lines on /rosout.
            rec = start('recorder_node', 'contact_recorder',
                        dict({'output': str(out), 'discovery_period': 0.2}, **params), ros_env, tmp_path,
                        f'{tag}_recorder')
            try:
                wait_for_text(rec, 'recording /parameter_events', 30)
                wait_for_text(rec, 'recording /rosout', 30)
                rep = start('replay_node', 'contact_replay',
                            {'source': 'bag', 'bag_path': str(source), 'wait_for_subscribers': ['/chatter=2'],
                             'wait_timeout': 30.0, 'linger': 0.2}, ros_env, tmp_path, f'{tag}_replay')
                wait_for_text(rec, 'recording /chatter', 30)     # recorder and replay have matched
                # ... on /chatter; the replay's /rosout and /parameter_events writers come in the same
                # discovery round, which can lag on a loaded machine: wait until the graph has them.
                probe.spin_until(lambda: all(
                    'contact_replay' in [i.node_name for i in probe.node.get_publishers_info_by_topic(t)]
                    for t in ('/rosout', '/parameter_events')), 20, "the replay's own event publishers")
                # Parameter events of the replay node while it runs (it accepts any set). The graph
                # the probe sees is not the recorder's match, which can lag behind it: five events,
                # 0.4 s apart, so that the recorder has matched the replay's writer for some of them.
                for i in range(5):
                    req = SetParameters.Request(parameters=[Parameter('progress_period', value=3.0 + i).to_parameter_msg()])
                    assert probe.call(SetParameters, '/contact_replay/set_parameters', req).results[0].successful
                    time.sleep(0.4)
                chatter = probe.node.create_subscription(String, '/chatter', lambda _m: None, 10)
                assert wait_exit(rep, 60) == 0, output_of(rep)
                probe.node.destroy_subscription(chatter)
            finally:
                assert stop(rec) == 0, output_of(rec)
            recorded = read_rosbags(out)
            assert len(recorded['/chatter'][1]) == 5
            found[tag] = (_events_of(recorded, '/parameter_events', 'rcl_interfaces/msg/ParameterEvent', 'node'),
                          _events_of(recorded, '/rosout', 'rcl_interfaces/msg/Log', 'name'), output_of(rec))
    finally:
        probe.close()
    params_default, logs_default, log = found['default']
    assert not [n for n in params_default if n in ('/contact_replay', '/contact_recorder')], params_default
    assert not [n for n in logs_default if n.startswith(('contact_replay', 'contact_recorder'))], logs_default
    assert ' 0 own node events left out' not in log, log
    params_all, logs_all, log = found['all']
    assert '/contact_replay' in params_all and 'contact_replay' in logs_all, found['all']
    assert ' 0 own node events left out' in log, log


def test_service_events_recorded_and_replayed(ros_env, tmp_path, rclpy_context):
    """A service and a client with introspection on publish 4 events per call on
    <service>/_service_event (pkg/srv/Name_Event): all 8 of 2 calls are recorded, with the schema
    rosbag2 Jazzy writes for them, and a replay of that bag records the same bytes again."""
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from rclpy.service_introspection import ServiceIntrospectionState
    from std_srvs.srv import SetBool

    from contact_estimator.bags.schemas import package_share
    service, events_topic = '/probe/set_bool', '/probe/set_bool/_service_event'
    node = rclpy.create_node('service_probe', context=rclpy_context)
    executor = SingleThreadedExecutor(context=rclpy_context)
    executor.add_node(node)

    def on_request(request, response):
        response.success, response.message = request.data, f'set to {request.data}'
        return response

    srv = node.create_service(SetBool, service, on_request)
    client = node.create_client(SetBool, service)
    for endpoint in (srv, client):
        # Transient local (the recorder then subscribes latched): with the default volatile events,
        # a call made before the recorder's reader had matched both event writers lost the first
        # event under load (7 of 8 recorded).
        endpoint.configure_introspection(
            node.get_clock(), QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE,
                                         durability=DurabilityPolicy.TRANSIENT_LOCAL),
            ServiceIntrospectionState.CONTENTS)
    out = tmp_path / 'srv_rec'
    rec = start('recorder_node', 'contact_recorder',
                {'output': str(out), 'topics': ['/probe/*'], 'discovery_period': 0.2, 'progress_period': 0.2},
                ros_env, tmp_path, 'srv_recorder')
    try:
        wait_for_text(rec, f'recording {events_topic} [std_srvs/srv/SetBool_Event]', 30)
        for value in (True, False):
            future = client.call_async(SetBool.Request(data=value))
            executor.spin_until_future_complete(future, timeout_sec=20)
            assert future.done() and future.result().message == f'set to {value}'
        wait_for_text(rec, 'recorded 8 messages', 30)
    finally:
        assert stop(rec) == 0, output_of(rec)
        executor.shutdown()
        node.destroy_node()
    recorded = read_mcap_independent(out)
    assert recorded[events_topic][0] == 'std_srvs/srv/SetBool_Event'
    assert len(recorded[events_topic][1]) == 8, output_of(rec)
    from mcap.reader import make_reader
    with open(next(out.glob('*.mcap')), 'rb') as f:
        schema = next(s for s in make_reader(f).get_summary().schemas.values() if s.name.endswith('_Event'))
    # rosbag2_cpp (Jazzy) LocalMessageDefinitionSource for a '/srv/' type: delimiter, 'SRV: <service>',
    # the .srv verbatim; no message dependency appended, so the encoding stays 'unknown'.
    srv_text = (package_share('std_srvs') / 'srv' / 'SetBool.srv').read_text()
    assert schema.data.decode() == '=' * 80 + '\nSRV: std_srvs/srv/SetBool\n' + srv_text
    assert schema.encoding == 'unknown'
    meta = yaml.safe_load((out / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    entry = next(t['topic_metadata'] for t in meta['topics_with_message_count']
                 if t['topic_metadata']['name'] == events_topic)
    import json
    hashes = json.loads((package_share('std_srvs') / 'srv' / 'SetBool.json').read_text())['type_hashes']
    assert entry['type_description_hash'] == next(h['hash_string'] for h in hashes
                                                  if h['type_name'] == 'std_srvs/srv/SetBool_Event')
    # Replayed: the same 8 events again, byte for byte.
    again = tmp_path / 'srv_again'
    rec2 = start('recorder_node', 'contact_recorder',
                 {'output': str(again), 'topics': [events_topic], 'discovery_period': 0.2},
                 ros_env, tmp_path, 'srv_recorder2', ('--disable-rosout-logs',))
    try:
        rep = start('replay_node', 'contact_replay',
                    {'source': 'bag', 'bag_path': str(out), 'wait_for_subscribers': [f'{events_topic}=1'],
                     'wait_timeout': 30.0, 'linger': 0.2}, ros_env, tmp_path, 'srv_replay')
        assert wait_exit(rep, 60) == 0, output_of(rep)
        assert '0 past ack_timeout' in output_of(rep), output_of(rep)
    finally:
        assert stop(rec2) == 0, output_of(rec2)
    assert read_mcap_independent(again)[events_topic][1] == recorded[events_topic][1]


def test_recorder_help_and_bad_parameters(ros_env):
    proc = subprocess.run([PY, '-m', 'contact_estimator.ros.recorder_node', '--help'], env=ros_env,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert 'ROS node "contact_recorder"' in proc.stdout and 'ignore_events_from' in proc.stdout
    proc = subprocess.run([PY, '-m', 'contact_estimator.ros.recorder_node', '--ros-args', '-p',
                           'qos_depth:=0'], env=ros_env, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 1 and 'qos_depth must be >= 1' in proc.stderr, proc.stderr


def _drain_rig(ctx, tmp_path, tag, drain_timeout, n):
    """An in-process recorder that has matched a reliable publisher, and `n` messages published and
    acknowledged (in the recorder's DDS reader, none taken yet): (recorder, executor, talker node,
    topic)."""
    from rclpy.duration import Duration
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node
    from rclpy.parameter import Parameter
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from std_msgs.msg import String

    from contact_estimator.ros.recorder_node import ContactRecorder
    topic = f'/drain_{tag}/strings'
    talker = Node(f'drain_talker_{tag}', context=ctx)
    pub = talker.create_publisher(String, topic, QoSProfile(depth=n, reliability=ReliabilityPolicy.RELIABLE))
    rec = ContactRecorder(context=ctx, parameter_overrides=[
        Parameter('output', value=str(tmp_path / f'{tag}_bag')), Parameter('topics', value=[topic]),
        Parameter('discovery_period', value=0.1), Parameter('drain_timeout', value=drain_timeout)])
    executor = SingleThreadedExecutor(context=ctx)
    executor.add_node(rec)
    deadline = time.monotonic() + 30
    while (topic not in rec.subs or pub.get_subscription_count() < 1) and time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.05)
    assert topic in rec.subs and pub.get_subscription_count() == 1, 'recorder and talker did not match'
    for i in range(n):
        pub.publish(String(data=f'drain message {i}'))
    assert pub.wait_for_all_acked(Duration(seconds=30)), 'the recorder did not acknowledge the burst'
    return rec, executor, talker, topic


def test_recorder_stop_writes_the_backlog_up_to_drain_timeout(tmp_path, rclpy_context):
    """A stop that comes while the recorder is behind on a burst (every message already in its DDS
    reader, none written yet): drain_timeout 10 writes all of them before the bag is closed; 1 ms
    stops with most of them left; 0 closes at once and the backlog is not in the bag. (Was: under full-suite load
    the replay round trip lost the last 58 of 2000 messages of its busiest topic: the stop's drain
    ended after a fixed 3 s.)"""
    n = 3000
    got = {}
    for tag, limit in (('full', 10.0), ('cut', 0.001), ('none', 0.0)):
        rec, executor, talker, topic = _drain_rig(rclpy_context, tmp_path, tag, limit, n)
        try:
            taken_before = rec.received
            rec.finish(executor)
        finally:
            executor.shutdown(timeout_sec=5)
            rec.destroy_node()
            talker.destroy_node()
        recorded = read_rosbags(tmp_path / f'{tag}_bag')
        got[tag] = (taken_before, len(recorded.get(topic, (None, []))[1]))
    assert got['full'] == (0, n), got
    assert got['cut'][0] == 0 and got['cut'][1] < n // 2, got
    assert got['none'][0] == 0 and got['none'][1] == 0, got


def test_drain_says_whether_its_limit_left_messages_waiting(tmp_path, rclpy_context):
    """node_runtime.drain on the recorder's backlog: at 1 ms it stops with messages still waiting
    (cut), then with 10 s it writes the rest and reports no cut; the two together are the burst."""
    from contact_estimator.ros.node_runtime import drain
    n = 3000
    rec, executor, talker, topic = _drain_rig(rclpy_context, tmp_path, 'flag', 10.0, n)
    try:
        first, _s, cut = drain(executor, lambda: rec.received, 0.001)
        rest, _s, cut_rest = drain(executor, lambda: rec.received, 10.0)
    finally:
        rec.writer.close()
        executor.shutdown(timeout_sec=5)
        rec.destroy_node()
        talker.destroy_node()
    assert cut and not cut_rest and first < n // 2 and first + rest == n == rec.received
