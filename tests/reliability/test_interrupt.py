"""Ctrl-C stops `revolve evolve` within moments: exit status 130, one line saying how to
resume, the experiment recorded as interrupted, no traceback from the runner or its workers, no
process left; the same command then resumes to the uninterrupted result. A second Ctrl-C exits
at once. A manager script run by the launcher is stopped the same way."""

from __future__ import annotations

import os
import re
import shlex
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
from evolve_helpers import (
    ROOT,
    TRACEBACK,
    contents,
    evolve_command,
    experiment,
    kill_session,
    no_process_left,
    run_in_process,
    start,
    status,
    stored,
    wait_until,
    write_experiment,
)

STOP_WITHIN = 5.0  # seconds from SIGINT to the process having exited


@pytest.fixture(scope="module")
def reference(tmp_path_factory: pytest.TempPathFactory) -> list[tuple]:
    """The uninterrupted experiment (serially: every evaluator gives the same one)."""
    output = tmp_path_factory.mktemp("reference")
    run_in_process(experiment(output))
    return contents(output)


def resume(path: Path) -> subprocess.CompletedProcess[str]:
    result = subprocess.run(
        evolve_command(path), cwd=ROOT, capture_output=True, text=True, timeout=300
    )
    assert result.returncode == 0, result.stderr
    assert TRACEBACK not in result.stderr
    return result


@pytest.mark.parametrize("target", ["main process", "process group"])
def test_ctrl_c_stops_the_run_at_once_and_the_same_command_resumes_it(
    tmp_path: Path, reference: list[tuple], target: str
) -> None:
    output = tmp_path / "out"
    path = write_experiment(
        tmp_path / "exp.yaml", experiment(output, evaluator="process", workers=2)
    )
    process = start(evolve_command(path, slow=1.0))  # each evaluation takes a second or more
    try:
        wait_until(lambda: stored(output) >= 5, process)  # generation 1 is being evaluated
        sent = time.monotonic()
        if target == "main process":
            process.send_signal(signal.SIGINT)
        else:  # as a terminal's Ctrl-C: to the foreground process group, workers included
            os.killpg(process.pid, signal.SIGINT)
        _, err = process.communicate(timeout=30)
        took = time.monotonic() - sent
    finally:
        if process.poll() is None:
            kill_session(process)
    assert process.returncode == 130, err
    assert took < STOP_WITHIN, f"stopping took {took:.1f} s"
    lines = err.splitlines()
    assert len(lines) == 1, err  # nothing else: no traceback, no worker's KeyboardInterrupt
    state, count = status(output)
    assert state == "interrupted" and 5 <= count < 12  # of 4 + 2 × 4
    assert lines[0] == (
        f"interrupted: experiment 'small' stopped in generation 1 with {count} individuals "
        f"stored; `revolve evolve {shlex.quote(str(path))}` resumes it"
    )
    assert no_process_left(process), "worker processes outlived the run"
    print(f"{target}: stopped {took:.2f} s after SIGINT")
    resumed = resume(path)
    assert "resuming experiment 'small' after generation 0" in resumed.stdout
    assert contents(output) == reference
    assert status(output)[0] == "finished"


def test_ctrl_c_leaves_a_run_on_evaluation_threads_without_waiting_for_them(
    tmp_path: Path,
) -> None:
    output, busy = tmp_path / "out", tmp_path / "busy"
    path = write_experiment(
        tmp_path / "exp.yaml", experiment(output, evaluator="thread", workers=2)
    )
    # each evaluation sleeps 30 s first: a run that waited for its threads would outlast the
    # 20 s the test gives it (a guard against a hang, not a speed limit)
    process = start(evolve_command(path, slow=30.0), SLOW_STARTED=str(busy))
    try:
        wait_until(busy.exists, process)
        process.send_signal(signal.SIGINT)
        _, err = process.communicate(timeout=20)
    finally:
        if process.poll() is None:
            kill_session(process)
    assert process.returncode == 130, err
    assert err.splitlines() == [
        f"interrupted: experiment 'small' stopped in generation 0 with 0 individuals "
        f"stored; `revolve evolve {shlex.quote(str(path))}` resumes it"
    ]
    assert status(output) == ("interrupted", 0)
    assert no_process_left(process)


def test_a_second_ctrl_c_exits_at_once_even_during_a_database_write(
    tmp_path: Path, reference: list[tuple]
) -> None:
    output = tmp_path / "out"
    path = write_experiment(
        tmp_path / "exp.yaml", experiment(output, evaluator="process", workers=2)
    )
    marker = tmp_path / "in_commit"
    # commits: the experiment row, the software row, individuals 1-4, generation 0, and no. 8,
    # individual 5, which takes 60 s
    process = start(evolve_command(path, slow=0.2), SLOW_COMMIT=f"8,{marker}")
    try:
        wait_until(marker.exists, process)
        os.killpg(process.pid, signal.SIGINT)
        with pytest.raises(subprocess.TimeoutExpired):  # the first waits for the write
            process.wait(timeout=1.5)
        sent = time.monotonic()
        os.killpg(process.pid, signal.SIGINT)
        _, err = process.communicate(timeout=10)
        took = time.monotonic() - sent
    finally:
        if process.poll() is None:
            kill_session(process)
    assert process.returncode == 130, err
    assert took < 1.5, f"the second Ctrl-C took {took:.1f} s"
    assert err.splitlines() == [
        f"interrupted: experiment 'small' stopped at once in generation 1; "
        f"`revolve evolve {shlex.quote(str(path))}` resumes it"
    ]
    assert no_process_left(process)
    state, count = status(output)
    assert count == 4  # the write cut short left nothing; the status was not updated
    assert state == "running"
    resume(path)
    assert contents(output) == reference


# --- manager scripts through the launcher -------------------------------------------------------

MANAGER = f"""
import sys
sys.path.insert(0, {str(ROOT / "experiments" / "examples")!r})
import manager_pop

async def run():
    await manager_pop.run(num_generations=3, population_size=4, offspring_size=2)
"""


def _free_port_pair() -> int:
    for _ in range(50):
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            port = s.getsockname()[1]
        try:
            with socket.socket() as s:
                s.bind(("127.0.0.1", port + 1))
            return port
        except OSError:
            continue
    raise RuntimeError("no two consecutive free ports")


def _launch(manager: Path, name: str) -> list[str]:
    return [
        sys.executable,
        "revolve.py",
        "--simulator-cmd=mujoco",
        "--manager",
        str(manager),
        "--experiment-name",
        name,
        "--n-cores",
        "2",
        "--evaluation-time",
        "2",
        "--port-start",
        str(_free_port_pair()),
    ]


def test_ctrl_c_stops_a_manager_script_and_marks_its_experiment_interrupted(
    tmp_path: Path,
) -> None:
    from pyrevolve.experiment.revolve_layout import RevolveLayout

    manager = tmp_path / "tiny_manager.py"
    manager.write_text(MANAGER)
    layout = RevolveLayout(tmp_path / "data" / "stopped" / "1")
    command = _launch(manager, "stopped")
    process = start(command, PYTHONUNBUFFERED="1")
    try:
        wait_until(lambda: len(layout.read_fitness()) >= 5, process, timeout=180)
        sent = time.monotonic()
        os.killpg(process.pid, signal.SIGINT)  # a terminal's Ctrl-C: simulators included
        out, err = process.communicate(timeout=30)
        took = time.monotonic() - sent
    finally:
        if process.poll() is None:
            kill_session(process)
    assert process.returncode == 130, out[-2000:] + err
    assert took < STOP_WITHIN, f"stopping took {took:.1f} s"
    assert TRACEBACK not in out and TRACEBACK not in err
    assert "Got CtrlC, shutting down." in out  # Revolve's line, as before
    resume_line = [line for line in err.splitlines() if line.startswith("interrupted:")]
    assert len(resume_line) == 1, err
    assert re.fullmatch(
        re.escape(f"interrupted: experiment {layout.root} stopped after generation ")
        + "[01]"
        + re.escape(f"; `{shlex.join(['revolve.py', *command[2:]])}` resumes it"),
        resume_line[0],
    ), resume_line
    assert layout.read_status() == "interrupted"
    assert no_process_left(process)
    again = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=240)
    assert again.returncode == 0, again.stdout[-2000:] + again.stderr
    assert layout.read_status() == "finished"  # the manager's run() returned
    assert sorted(layout.read_fitness()) == list(range(1, 4 + 2 * 2 + 1))
    assert len(layout.snapshot_ids(2)) == 4
