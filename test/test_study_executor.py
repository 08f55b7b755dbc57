"""The study's Ray instance: embedded on loopback only, quiet, in a temp dir of its own that it
removes; joining a cluster checks the address first."""
import os
from pathlib import Path

import pytest
from proc_sockets import inet_sockets, off_loopback
from study_support import alive, descendants, free_port, wait_for

from contact_estimator.study.ray_session import import_ray, ray_session, resolve_address


def test_embedded_ray_is_quiet_on_loopback_and_leaves_nothing_behind(capfd):
    token_file = Path.home() / '.ray' / 'auth_token'
    token_before = token_file.stat().st_mtime if token_file.exists() else None
    with ray_session(workers=1) as info:
        ray = import_ray(loopback=True)
        assert info.embedded and info.nodes == 1 and info.cpus == 1 and info.gpus == 0
        assert info.address.startswith('127.0.0.1:')
        temp = Path(info.temp_dir)
        assert temp.name.startswith('ce-ray-') and any(temp.glob('session_*'))

        @ray.remote(num_cpus=1)
        def where():
            return ray.util.get_node_ip_address(), os.environ.get('OMP_NUM_THREADS')
        assert ray.get(where.remote(), timeout=120) == ('127.0.0.1', '1')
        procs = descendants(os.getpid())
        rows = inet_sockets([os.getpid()] + procs)
        listening = [r for r in rows if r[5] == '0A' and r[0].startswith('tcp')]
        assert len(listening) >= 3            # GCS, raylet, object manager at least
        assert off_loopback(rows) == []
    assert not temp.exists()
    wait_for(lambda: not alive(procs), timeout=30, what='every Ray process gone')
    err = capfd.readouterr().err
    assert 'WARNING' not in err and 'Token authentication' not in err, err
    token_after = token_file.stat().st_mtime if token_file.exists() else None
    assert token_after == token_before          # nothing written to ~/.ray


def test_joining_checks_the_address_first():
    ray = import_ray(loopback=True)
    port = free_port()
    with pytest.raises(ConnectionError, match=f'no Ray cluster answers at 127.0.0.1:{port}'):
        resolve_address(ray, f'127.0.0.1:{port}')
    with pytest.raises(ValueError, match='auto or HOST:PORT'):
        resolve_address(ray, 'nowhere')
    assert not ray.is_initialized()


def test_the_socket_check_sees_a_socket_off_loopback():
    import socket
    with socket.socket() as s:
        s.bind(('0.0.0.0', 0))
        s.listen()
        port = s.getsockname()[1]
        flagged = [r for r in off_loopback(inet_sockets([os.getpid()])) if r[2] == port]
    assert flagged and str(flagged[0][1]) == '0.0.0.0'
