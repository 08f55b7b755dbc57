"""The TCP/UDP sockets of processes, from /proc (test helper): which address each is bound or
connected to, for the loopback checks of DDS (test_dds_isolation) and Ray (test_study_*)."""
import ipaddress
import os
from pathlib import Path


def hex_address(text: str):
    """(ip_address, port) of a /proc/net/{tcp,udp}[6] address field."""
    host, port = text.split(':')
    raw = bytes.fromhex(host)
    if len(raw) == 4:
        addr = ipaddress.IPv4Address(raw[::-1])
    else:        # four little-endian 32-bit words
        addr = ipaddress.IPv6Address(b''.join(raw[i:i + 4][::-1] for i in range(0, 16, 4)))
    return addr, int(port, 16)


def socket_inodes(pid: int):
    out = set()
    try:
        for fd in os.listdir(f'/proc/{pid}/fd'):
            try:
                target = os.readlink(f'/proc/{pid}/fd/{fd}')
            except OSError:
                continue
            if target.startswith('socket:['):
                out.add(target[8:-1])
    except OSError:
        pass
    return out


def inet_sockets(pids):
    """[(proto, local address, local port, remote address, remote port, state, pid, inode)] of
    every TCP/UDP socket (v4 and v6) the processes `pids` hold."""
    owner = {}
    for pid in pids:
        for inode in socket_inodes(pid):
            owner[inode] = pid
    rows = []
    for proto in ('tcp', 'tcp6', 'udp', 'udp6'):
        try:
            lines = Path(f'/proc/net/{proto}').read_text().splitlines()[1:]
        except OSError:
            continue
        for line in lines:
            f = line.split()
            if f[9] in owner:
                (la, lp), (ra, rp) = hex_address(f[1]), hex_address(f[2])
                rows.append((proto, la, lp, ra, rp, f[3], owner[f[9]], f[9]))
    return rows


def is_loopback(addr) -> bool:
    if isinstance(addr, ipaddress.IPv6Address) and addr.ipv4_mapped is not None:
        addr = addr.ipv4_mapped
    return addr.is_loopback


def off_loopback(rows):
    """The sockets bound to, or connected to, anything but loopback."""
    return [r for r in rows if not is_loopback(r[1]) or not (is_loopback(r[3]) or r[3].is_unspecified)]
