"""DDS stays on loopback: the sockets a running node reads from are bound to 127.0.0.1.

The node's sockets are listed from /proc/<pid>/fd (socket inodes) and /proc/<pid>/net/{udp,tcp}[6].
To tell the sockets Fast DDS reads from apart from send-only ones, a datagram is sent to each: a
socket whose receive queue drains is read by the node. Every such socket must be bound to 127.0.0.1
(without config/fastdds_loopback.xml they are bound to 0.0.0.0); the send-only sockets that
rmw_fastrtps's own LOCALHOST transport keeps (0.0.0.0 and the external address) must never be read.
Shared memory stays the intra-host data path (the node maps Fast DDS's /dev/shm segments).
"""
import signal
import socket
import time

from node_helpers import output_of, start, stop, wait_for_text
from proc_sockets import inet_sockets

from contact_estimator.ros.ros_env import PROFILES_ENV, isolated_env, loopback_profile


def node_sockets(pid: int):
    """[(proto, address, port, inode)] of the sockets process `pid` holds."""
    return [(proto, str(addr), port, inode) for proto, addr, port, *_rest, inode in inet_sockets([pid])]


def rx_queue(pid: int, inode: str) -> int:
    for line in open(f'/proc/{pid}/net/udp').read().splitlines()[1:]:
        fields = line.split()
        if fields[9] == inode:
            return int(fields[4].split(':')[1], 16)
    return -1


def is_read(pid: int, address: str, port: int, inode: str, wait_s: float = 0.5) -> bool:
    """Send one datagram to the socket; True if the node reads it (its receive queue drains)."""
    target = '127.0.0.1' if address == '0.0.0.0' else address
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.sendto(b'not an RTPS message', (target, port))
    deadline = time.monotonic() + wait_s
    while time.monotonic() < deadline:
        if rx_queue(pid, inode) == 0:
            return True
        time.sleep(0.02)
    return False


def test_isolated_env_loads_the_loopback_profile():
    env = isolated_env(7, base={})
    assert env[PROFILES_ENV] == str(loopback_profile()) and loopback_profile().is_file()
    assert env['ROS_AUTOMATIC_DISCOVERY_RANGE'] == 'LOCALHOST' and env['ROS_DOMAIN_ID'] == '7'
    text = loopback_profile().read_text()
    assert '<address>127.0.0.1</address>' in text and '<useBuiltinTransports>false' in text


def test_node_reads_dds_only_on_loopback(ros_env, tmp_path):
    assert ros_env[PROFILES_ENV] == str(loopback_profile())
    est = start('estimator_node', 'contact_estimator', {'input_topic': '/isolation/in'}, ros_env, tmp_path, 'est')
    try:
        wait_for_text(est, 'estimating /isolation/in', 45)
        socks = node_sockets(est.pid)
        udp = [s for s in socks if s[0] == 'udp']
        assert udp, socks
        assert not [s for s in socks if s[0] != 'udp' and s[1] not in ('127.0.0.1', '::1')], socks
        read = {s: is_read(est.pid, s[1], s[2], s[3]) for s in udp}
        readers = [s for s, r in read.items() if r]
        assert len(readers) >= 2, read          # discovery and user-data unicast ports at least
        assert all(s[1] == '127.0.0.1' for s in readers), f'sockets read off loopback: {read}'
        others = [s for s in udp if s[1] != '127.0.0.1']
        assert all(not read[s] for s in others), read
        maps = open(f'/proc/{est.pid}/maps').read()
        assert '/dev/shm/fastrtps_' in maps, 'no Fast DDS shared-memory segment mapped'
        assert est.poll() is None, output_of(est)
    finally:
        rc = stop(est, signal.SIGINT)
    assert rc == 0, output_of(est)
