"""A simulator server process per test module, on a free loopback port."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest
from simulator_process import start_simulator

ROOT = Path(__file__).resolve().parents[2]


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
