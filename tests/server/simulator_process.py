"""Starting the simulator server in a process of its own, on a free loopback port (the tests
of this folder import it by this name: ``conftest`` may be another folder's)."""

from __future__ import annotations

import socket
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_simulator(
    *args: str, world: str = "worlds/plane.world"
) -> tuple[subprocess.Popen[str], int]:
    port = free_port()
    process = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "pyrevolve.server",
            world,
            "--port",
            str(port),
            "--exit-with-parent",
            *args,
        ],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    deadline = time.monotonic() + 30
    assert process.stdout is not None
    for line in process.stdout:
        if "World plugin loaded." in line:
            return process, port
        if time.monotonic() > deadline:
            break
    process.kill()
    raise RuntimeError("the simulator did not become ready")
