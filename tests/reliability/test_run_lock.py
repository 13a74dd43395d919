"""One run per experiment: a second `revolve evolve` on an experiment a live run holds exits at
once with one line naming the holder's host and PID; a lock a dead run left is taken over.
SQLite: a flock on ``experiment.sqlite.lock``; PostgreSQL (with ``REVOLVE_TEST_POSTGRES``): an
advisory lock."""

from __future__ import annotations

import json
import os
import re
import signal
import socket
import subprocess
import sys
import time
import uuid
from pathlib import Path

import pytest
from evolve_helpers import (
    ROOT,
    TRACEBACK,
    contents,
    evolve_command,
    experiment,
    kill_session,
    run_in_process,
    start,
    status,
    stored,
    wait_until,
    write_experiment,
)

from pyrevolve.experiment.config import parse_experiment
from pyrevolve.experiment.run_lock import ExperimentLocked, RunLock
from pyrevolve.experiment.runner import ExperimentRun

HOST = socket.gethostname()


def _holder(lock_file: Path) -> dict | None:
    try:
        return json.loads(lock_file.read_text())
    except (OSError, ValueError):
        return None


def test_a_second_run_on_a_live_runs_experiment_is_refused_naming_host_and_pid(
    tmp_path: Path,
) -> None:
    output = tmp_path / "out"
    path = write_experiment(tmp_path / "exp.yaml", experiment(output, evaluator="serial"))
    lock_file = output / "experiment.sqlite.lock"
    first = start(evolve_command(path, slow=2.0))  # 12 evaluations: 24 s or more
    try:
        wait_until(lambda: stored(output) >= 1, first)
        holder = _holder(lock_file)
        assert holder is not None and holder["pid"] == first.pid and holder["host"] == HOST
        began = time.monotonic()
        second = subprocess.run(
            evolve_command(path), cwd=ROOT, capture_output=True, text=True, timeout=120
        )
        took = time.monotonic() - began
        assert first.poll() is None  # the first run goes on
        stored_meanwhile = stored(output)
    finally:
        if first.poll() is None:
            first.send_signal(signal.SIGINT)
            first.communicate(timeout=30)
    assert second.returncode == 2
    assert second.stdout == ""  # refused before anything else is said
    assert second.stderr.splitlines() == [
        f"error: experiment 'small' is already being run by PID {first.pid} on host {HOST} "
        f"since {time.strftime('%Y-%m-%d %H:%M:%S', time.localtime(holder['started']))} "
        f"(lock {lock_file}); wait for that run to end or stop it first"
    ]
    assert took < 30, took  # at once: Python's start-up and imports, no waiting
    assert first.returncode == 130 and stored_meanwhile >= 1
    assert _holder(lock_file) is None  # released: emptied, not deleted


def test_a_lock_left_by_a_killed_run_is_taken_over_and_the_run_resumes(tmp_path: Path) -> None:
    reference_dir, output = tmp_path / "reference", tmp_path / "out"
    run_in_process(experiment(reference_dir))
    path = write_experiment(tmp_path / "exp.yaml", experiment(output, evaluator="serial"))
    process = start(evolve_command(path, slow=0.3))
    try:
        wait_until(lambda: stored(output) >= 3, process)
    finally:
        kill_session(process)  # SIGKILL: nothing is released by the run itself
    holder = _holder(output / "experiment.sqlite.lock")
    assert holder is not None and holder["pid"] == process.pid  # the dead run is still named
    result = subprocess.run(
        evolve_command(path), cwd=ROOT, capture_output=True, text=True, timeout=300
    )
    assert result.returncode == 0, result.stderr
    assert TRACEBACK not in result.stderr
    assert contents(output) == contents(reference_dir)
    assert status(output)[0] == "finished"


def _dead_pid() -> int:
    process = subprocess.Popen([sys.executable, "-c", "pass"])
    process.wait()
    return process.pid


def test_a_stale_lock_file_naming_a_dead_pid_is_taken_over(tmp_path: Path) -> None:
    data = experiment(tmp_path, generations=1, size=3)
    lock_file = tmp_path / "experiment.sqlite.lock"
    stale = {"host": HOST, "pid": _dead_pid(), "started": time.time() - 3600, "command": "x"}
    lock_file.write_text(json.dumps(stale))
    run_in_process(data)
    assert status(tmp_path) == ("finished", 3)
    assert _holder(lock_file) is None


def test_in_one_process_a_second_run_is_refused_until_the_first_ends(tmp_path: Path) -> None:
    data = experiment(tmp_path, generations=1, size=3)
    first = ExperimentRun(parse_experiment(data), report=lambda line: None, progress=False)
    with pytest.raises(ExperimentLocked, match=rf"by PID {os.getpid()} on host {re.escape(HOST)}"):
        ExperimentRun(parse_experiment(data), report=lambda line: None, progress=False)
    assert first.run() is True
    again = ExperimentRun(parse_experiment(data), report=lambda line: None, progress=False)
    assert again.run() is False  # already finished; the lock was free
    first.store.close()
    again.store.close()


# --- PostgreSQL ---------------------------------------------------------------------------------

URL = os.environ.get("REVOLVE_TEST_POSTGRES", "")
postgres = pytest.mark.skipif(
    not URL,
    reason="REVOLVE_TEST_POSTGRES is not set (a PostgreSQL URL, e.g. "
    "postgresql+psycopg://revolve:revolve@127.0.0.1:5432/revolve_test; .ci/run sets it)",
)

HOLD = """
import sys, time
from pathlib import Path
from pyrevolve.experiment.run_lock import RunLock
lock = RunLock(sys.argv[1], sys.argv[2], Path("."))
lock.acquire()
print("held", flush=True)
time.sleep(120)
"""


@postgres
def test_postgres_runs_are_locked_by_an_advisory_lock_that_dies_with_its_holder(
    tmp_path: Path,
) -> None:
    name = f"lock-{uuid.uuid4().hex[:12]}"
    holder = subprocess.Popen(
        [sys.executable, "-c", HOLD, URL, name], stdout=subprocess.PIPE, text=True
    )
    try:
        assert holder.stdout is not None and holder.stdout.readline().strip() == "held"
        with pytest.raises(ExperimentLocked) as refused:
            RunLock(URL, name, tmp_path).acquire()
        assert str(refused.value).startswith(
            f"experiment '{name}' is already being run by PID {holder.pid} on host {HOST} since "
        )
        assert "(advisory lock in the database)" in str(refused.value)
        other = RunLock(URL, f"{name}-other", tmp_path)  # another experiment: not held
        other.acquire()
        other.release()
        # an experiment run on the server is refused the same way, before it writes anything
        data = experiment(tmp_path / "out", name=name, generations=1, size=3)
        data["database"] = URL
        with pytest.raises(ExperimentLocked, match=f"by PID {holder.pid} on host"):
            ExperimentRun(parse_experiment(data), report=lambda line: None, progress=False)
    finally:
        holder.send_signal(signal.SIGKILL)  # dies holding it: the server ends its session
        holder.wait()
    deadline = time.monotonic() + 10
    while True:
        lock = RunLock(URL, name, tmp_path)
        try:
            lock.acquire()
            break
        except ExperimentLocked:
            assert time.monotonic() < deadline, "the dead holder's lock was never released"
            time.sleep(0.1)
    assert lock.held
    lock.release()
