"""`revolve view --web`, `revolve robot view --web` and the simulator's `--gui` without a display:
each prints the web viewer's URL, serves it on 127.0.0.1 while the simulation runs, and stops
cleanly on Ctrl-C; without --web and without a display the error says what to do instead."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SPIDER = ROOT / "experiments" / "examples" / "yaml" / "spider.yaml"

pytest.importorskip("mujoco.studio", reason="the web viewer needs mujoco >= 4.1")


def headless() -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    return env


def launch(*args: str) -> subprocess.Popen[str]:
    """``revolve ARGS`` without a display, its output piped."""
    return subprocess.Popen(
        [sys.executable, "-m", "pyrevolve.cli", *args],
        cwd=ROOT,
        env=headless(),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def start(*args: str, ready: str = "") -> tuple[subprocess.Popen[str], str, list[str]]:
    """Start ``revolve ARGS`` and wait for its ``web viewer: URL`` line (and then for a line
    starting with ``ready``, if given)."""
    process = launch(*args)
    assert process.stdout is not None
    lines: list[str] = []
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        line = process.stdout.readline()
        if not line:
            break
        lines.append(line.rstrip("\n"))
        if line.startswith("web viewer: "):
            url = line.removeprefix("web viewer: ").strip()
            while ready and not line.startswith(ready):
                line = process.stdout.readline()
                lines.append(line.rstrip("\n"))
            return process, url, lines
    process.kill()
    raise AssertionError(f"no URL line: {lines} {process.stderr.read() if process.stderr else ''}")


def interrupt(process: subprocess.Popen[str]) -> tuple[int, str]:
    process.send_signal(signal.SIGINT)
    _, err = process.communicate(timeout=20)
    return process.returncode, err


@pytest.mark.parametrize("delay", [0.0, 0.02, 0.1])
def test_a_ctrl_c_while_the_web_viewer_starts_ends_the_view_cleanly(delay: float) -> None:
    """Ctrl-C as soon as MuJoCo's viewer prints its banner (its threads starting): the viewer
    is closed and the view ends with status 0. Left serving, the viewer crashed the
    interpreter's teardown (SIGSEGV) in most such runs."""
    process = launch("robot", "view", str(SPIDER), "--web")
    assert process.stdout is not None
    first = process.stdout.readline()  # the banner (or the URL line), from the viewer's start
    time.sleep(delay)
    code, err = interrupt(process)
    assert first and code == 0, err


@pytest.mark.parametrize(
    "args",
    [
        ("view", "worlds/plane.world", "--web", "--port", "0"),
        ("robot", "view", str(SPIDER), "--web", "--port", "0"),
    ],
    ids=["view", "robot-view"],
)
def test_web_viewer_serves_the_running_simulation_until_ctrl_c(args: tuple[str, ...]) -> None:
    process, url, _ = start(*args)
    try:
        assert url.startswith("http://127.0.0.1:")
        port = url.rstrip("/").rsplit(":", 1)[1]
        with urllib.request.urlopen(url, timeout=10) as response:
            assert response.status == 200 and b"web_client.js" in response.read()
        model = urllib.request.urlopen(url + "model", timeout=10).read()
        assert len(model) > 10_000  # the compiled world (and the robot) as the browser gets it
    finally:
        code, err = interrupt(process)
    assert code == 0, err
    assert "Traceback" not in err
    assert f"ssh -N -L {port}:127.0.0.1:{port}" in err  # how to reach it from elsewhere


def test_robot_view_without_a_display_or_web_says_what_to_do() -> None:
    result = subprocess.run(
        [sys.executable, "-m", "pyrevolve.cli", "robot", "view", str(SPIDER)],
        cwd=ROOT,
        env=headless(),
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1 and "--web" in result.stderr


def test_view_without_a_display_suggests_web() -> None:
    result = subprocess.run(
        [sys.executable, "-m", "pyrevolve.cli", "view", "worlds/plane.world"],
        cwd=ROOT,
        env=headless(),
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert result.returncode == 2
    assert "revolve view worlds/plane.world --web" in result.stderr


def test_a_bad_port_is_a_usage_error() -> None:
    result = subprocess.run(
        [sys.executable, "-m", "pyrevolve.cli", "view", "default", "--web", "--port", "70000"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert result.returncode == 2 and "must be in 0..65535" in result.stderr


def test_simulator_gui_without_a_display_serves_the_web_viewer() -> None:
    process, url, _ = start(
        "simulator",
        "worlds/plane.world",
        "--gui",
        "--port",
        "0",
        "--viewer-port",
        "0",
        ready="listening on",  # its Ctrl-C handler is set from then on
    )
    try:
        assert url.startswith("http://127.0.0.1:")
        with urllib.request.urlopen(url, timeout=10) as response:
            assert response.status == 200
    finally:
        code, err = interrupt(process)
    assert code == 0, err
