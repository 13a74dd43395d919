"""Helpers for the `revolve evolve` reliability tests (Ctrl-C, run lock, full disk, names).

``python evolve_helpers.py SECONDS evolve EXPERIMENT.yaml ...`` runs ``revolve`` with each
evaluation first sleeping SECONDS of wall-clock time (results are those of the plain
evaluation), so that a run can be stopped mid-generation. With ``SLOW_COMMIT=N,MARKER`` in the
environment, the N-th database commit first creates the file MARKER, then takes 60 s: a write in
progress when a signal comes.
"""

from __future__ import annotations

import contextlib
import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent
TRACEBACK = "Traceback (most recent call last)"


def experiment(
    output: Path,
    *,
    evaluator: str = "serial",
    workers: int | None = None,
    generations: int = 3,
    size: int = 4,
    name: str = "small",
) -> dict[str, Any]:
    """A small experiment file's contents (seed 11; ~0.05 s an evaluation)."""
    return {
        "name": name,
        "seed": 11,
        "output": str(output),
        "genotype_config": {
            "min_parts": 4,
            "max_parts": 9,
            "init_n_parts_mu": 6,
            "init_n_parts_sigma": 2,
            "mutation_p_mutate_oscillators": 0.8,
            "mutation_p_duplicate_subtree": 0.2,
        },
        "population": {"size": size, "offspring": size, "generations": generations},
        "simulation": {
            "world": str(ROOT / "worlds" / "plane.world"),
            "model_path": [str(ROOT / "models")],
            "evaluation_time": 1.0,
            "grace_time": 0.5,
        },
        "evaluator": {"type": evaluator, "workers": workers, "timeout": 60},
    }


def write_experiment(path: Path, data: dict[str, Any]) -> Path:
    import yaml

    path.write_text(yaml.safe_dump(data))
    return path


def run_in_process(data: dict[str, Any]) -> None:
    from pyrevolve.experiment.config import parse_experiment
    from pyrevolve.experiment.runner import ExperimentRun

    runner = ExperimentRun(parse_experiment(data), report=lambda line: None, progress=False)
    try:
        runner.run()
    finally:
        runner.store.close()


def contents(output: Path, database: str | None = None) -> list[tuple[Any, ...]]:
    """Everything an experiment decided (not timings)."""
    from pyrevolve.experiment.report import open_store

    store = open_store(output, database)
    try:
        rows = [
            (i.id, i.generation, i.genotype, i.parents, i.fitness, i.status)
            for i in store.individuals()
        ]
        generations = [(g.number, tuple(g.members), g.best) for g in store.generations()]
        return [*rows, *generations]
    finally:
        store.close()


def status(output: Path) -> tuple[str, int]:
    """(the experiment's status, how many individuals are stored)."""
    with sqlite3.connect(output / "experiment.sqlite", timeout=5) as db:
        (state,) = db.execute("select status from experiment").fetchone()
        (count,) = db.execute("select count(*) from individual").fetchone()
    return state, count


def stored(output: Path) -> int:
    try:
        with sqlite3.connect(output / "experiment.sqlite", timeout=0.1) as db:
            return db.execute("select count(*) from individual").fetchone()[0]
    except sqlite3.Error:
        return 0


def evolve_command(experiment_file: Path, slow: float | None = None) -> list[str]:
    """``revolve evolve FILE -q --no-report``, with evaluations ``slow`` seconds longer."""
    head = [sys.executable, "-m", "pyrevolve.cli"]
    if slow is not None:
        head = [sys.executable, str(Path(__file__).resolve()), str(slow)]
    return [*head, "evolve", str(experiment_file), "-q", "--no-report"]


def start(command: list[str], **env: str) -> subprocess.Popen[str]:
    """``command`` in a session of its own (as a terminal's foreground job: its process group
    is its PID), stdout and stderr piped."""
    return subprocess.Popen(
        command,
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
        env={**os.environ, **env},
    )


def wait_until(condition: Any, process: subprocess.Popen[str], timeout: float = 120) -> None:
    deadline = time.monotonic() + timeout
    while not condition():
        if process.poll() is not None:
            raise AssertionError(f"the run ended early: {process.communicate()}")
        if time.monotonic() > deadline:
            kill_session(process)
            raise AssertionError("the run made no progress")
        time.sleep(0.02)


def session_processes(session: int) -> list[int]:
    """The live processes of session ``session`` (a run and the workers it started)."""
    pids = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[3]) == session and fields[0] != "Z":
            pids.append(int(entry.name))
    return pids


def kill_session(process: subprocess.Popen[str]) -> None:
    for pid in session_processes(process.pid):
        with contextlib.suppress(ProcessLookupError):
            os.kill(pid, signal.SIGKILL)
    if process.poll() is None:
        process.kill()
    process.communicate()


def no_process_left(process: subprocess.Popen[str], timeout: float = 10) -> bool:
    """True once no process of ``process``'s session is alive (workers included)."""
    deadline = time.monotonic() + timeout
    while session_processes(process.pid):
        if time.monotonic() > deadline:
            return False
        time.sleep(0.05)
    return True


# --- the slowed-down `revolve` -----------------------------------------------------------------


class Slow:
    """``evaluate`` after ``seconds`` of sleep (picklable: workers import this module); with
    ``SLOW_STARTED`` set, that file is created as the first such sleep begins."""

    def __init__(self, seconds: float):
        self.seconds = seconds

    def __call__(self, job: str, settings: Any) -> Any:
        from pyrevolve.experiment.evaluation import evaluate

        if os.environ.get("SLOW_STARTED"):
            Path(os.environ["SLOW_STARTED"]).touch()
        time.sleep(self.seconds)
        return evaluate(job, settings)


def slow_commit(number: int, marker: str) -> None:
    from sqlalchemy.orm import Session

    original = Session.commit
    calls = []

    def commit(self: Session) -> None:
        calls.append(1)
        if len(calls) == number:
            self.flush()
            Path(marker).touch()
            time.sleep(60)
        original(self)

    Session.commit = commit  # type: ignore[method-assign]


def main(argv: list[str]) -> int:
    sys.path.insert(0, str(HERE))
    from evolve_helpers import Slow  # by its module's name, not __main__'s: workers import it

    from pyrevolve.cli import main as revolve
    from pyrevolve.experiment import runner

    seconds = float(argv[0])
    original = runner.ExperimentRun.__init__

    def init(self: Any, config: Any, **options: Any) -> None:
        options.setdefault("evaluate_function", Slow(seconds))
        original(self, config, **options)

    runner.ExperimentRun.__init__ = init  # type: ignore[method-assign]
    if os.environ.get("SLOW_COMMIT"):
        number, marker = os.environ["SLOW_COMMIT"].split(",", 1)
        slow_commit(int(number), marker)
    return revolve(argv[1:])


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
