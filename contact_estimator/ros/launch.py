"""Start the project's nodes as subprocesses with a params file, and stop them (bounded waits).

    proc = start_node('recorder_node', 'contact_recorder', {'output': 'bag'}, env, workdir, 'rec')
    ...
    rc = stop_node(proc)          # SIGINT, then the exit code (kill after `timeout` s)

The log (stdout and stderr) goes to `<workdir>/<tag>.log`; `node_output(proc)` reads it.
"""
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Dict, Optional, Sequence

import yaml


class NodeTimeout(RuntimeError):
    """A node did not exit in time (it was killed); the message holds the end of its log."""


def start_process(cmd: Sequence[str], env: Dict[str, str], log_path: Path,
                  cwd: Optional[Path] = None) -> subprocess.Popen:
    """Any command with stdout and stderr to `log_path` (`node_output` reads it back)."""
    log = open(log_path, 'w+')
    proc = subprocess.Popen(list(cmd), env=env, cwd=cwd, stdout=log, stderr=subprocess.STDOUT)
    proc.log_path, proc.log_file = Path(log_path), log
    return proc


def start_node(module: str, node: str, params: dict, env: Dict[str, str], workdir: Path, tag: str,
               extra: Sequence[str] = ()) -> subprocess.Popen:
    """`python -m contact_estimator.ros.<module> --ros-args --params-file <workdir>/<tag>.yaml`."""
    workdir = Path(workdir)
    pfile = workdir / f'{tag}.yaml'
    pfile.write_text(yaml.safe_dump({node: {'ros__parameters': params}}))
    return start_process([sys.executable, '-m', f'contact_estimator.ros.{module}', '--ros-args',
                          '--params-file', str(pfile), *extra], env, workdir / f'{tag}.log', workdir)


def wait_for_output(proc, text: str, timeout: float) -> bool:
    """True once `text` is in the process's log; False when it exits first or `timeout` s pass."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if text in node_output(proc):
            return True
        if proc.poll() is not None:
            return text in node_output(proc)
        time.sleep(0.1)
    return False


def node_output(proc) -> str:
    if not proc.log_file.closed:
        proc.log_file.flush()
    return proc.log_path.read_text(errors='replace')


def wait_node(proc, timeout: float) -> int:
    """Exit code within `timeout` s; else kill it and raise NodeTimeout with its log's end."""
    try:
        return proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait(timeout=10)
        raise NodeTimeout(f'{proc.args[2]} did not exit within {timeout} s:\n{node_output(proc)[-3000:]}') \
            from None


def stop_node(proc, sig: int = signal.SIGINT, timeout: float = 20.0) -> Optional[int]:
    """Send `sig` (if it still runs) and return its exit code (NodeTimeout after `timeout` s)."""
    if proc.poll() is None:
        proc.send_signal(sig)
    try:
        return wait_node(proc, timeout)
    finally:
        proc.log_file.close()
