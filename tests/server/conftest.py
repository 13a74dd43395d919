"""A simulator server process per test module, on a free loopback port."""

from __future__ import annotations

import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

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


@pytest.fixture
def simulator() -> Iterator[int]:
    """A running (not paused) simulator on plane.world; yields its port."""
    process, port = start_simulator()
    try:
        yield port
    finally:
        process.terminate()
        process.wait(timeout=10)


@pytest.fixture
def paused_simulator() -> Iterator[int]:
    process, port = start_simulator("-u")
    try:
        yield port
    finally:
        process.terminate()
        process.wait(timeout=10)
