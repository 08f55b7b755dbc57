"""Start the project's nodes as subprocesses with a params file, and stop them (bounded waits).

    proc = start_node('recorder_node', 'contact_recorder', {'output': 'bag'}, env, workdir, 'rec')
    ...
    rc = stop_node(proc)          # SIGINT, then the exit code (kill after `timeout` s)

The log (stdout and stderr) goes to `<workdir>/<tag>.log`; `node_output(proc)` reads it.
"""
import signal
import subprocess
import sys
from pathlib import Path
from typing import Dict, Optional, Sequence

import yaml


class NodeTimeout(RuntimeError):
    """A node did not exit in time (it was killed); the message holds the end of its log."""


def start_node(module: str, node: str, params: dict, env: Dict[str, str], workdir: Path, tag: str,
               extra: Sequence[str] = ()) -> subprocess.Popen:
    """`python -m contact_estimator.ros.<module> --ros-args --params-file <workdir>/<tag>.yaml`."""
    workdir = Path(workdir)
    pfile = workdir / f'{tag}.yaml'
    pfile.write_text(yaml.safe_dump({node: {'ros__parameters': params}}))
    log = open(workdir / f'{tag}.log', 'w+')
    proc = subprocess.Popen([sys.executable, '-m', f'contact_estimator.ros.{module}', '--ros-args',
                             '--params-file', str(pfile), *extra], env=env, cwd=workdir, stdout=log,
                            stderr=subprocess.STDOUT)
    proc.log_path, proc.log_file = workdir / f'{tag}.log', log
    return proc


def node_output(proc) -> str:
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
    return wait_node(proc, timeout)
