"""The dashboard on a PostgreSQL database that holds several experiments: ``--name`` picks one,
the URL comes through ``$REVOLVE_DATABASE`` (no password in argv), what it serves is what that
experiment stored, and its replays read the same experiment.

Needs a server: ``REVOLVE_TEST_POSTGRES`` (``.ci/run`` sets it; see test_postgres.py).
"""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import time
import urllib.request
import uuid
from pathlib import Path
from typing import Any

import pytest

from pyrevolve.experiment.config import parse_experiment
from pyrevolve.experiment.runner import ExperimentRun

ROOT = Path(__file__).resolve().parents[2]
URL = os.environ.get("REVOLVE_TEST_POSTGRES", "")

pytestmark = pytest.mark.skipif(not URL, reason="REVOLVE_TEST_POSTGRES is not set")


def run_tiny(output: Path, name: str, size: int) -> ExperimentRun:
    data = {
        "name": name,
        "seed": 4,
        "output": str(output),
        "database": URL,
        "population": {"size": size, "offspring": size, "generations": 2},
        "simulation": {
            "world": str(ROOT / "worlds" / "plane.world"),
            "model_path": [str(ROOT / "models")],
            "evaluation_time": 1.0,
        },
        "evaluator": {"type": "serial"},
    }
    runner = ExperimentRun(parse_experiment(data), report=lambda _: None, progress=False)
    runner.run()
    return runner


def get(url: str, data: bytes | None = None, headers: dict[str, str] | None = None) -> Any:
    request = urllib.request.Request(url, data=data, headers=headers or {})
    with urllib.request.urlopen(request, timeout=30) as response:
        return json.loads(response.read())


def replay_model(output: Path, name: str, individual: int) -> bytes:
    """The model ``revolve replay --web`` serves for ``individual`` of experiment ``name``."""
    replay = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "pyrevolve.cli",
            "replay",
            str(output),
            str(individual),
            "--name",
            name,
            "--web",
            "--port",
            "0",
        ],
        cwd=ROOT,
        env={**os.environ, "REVOLVE_DATABASE": URL},
        stdout=subprocess.PIPE,
        text=True,
    )
    try:
        assert replay.stdout is not None
        url = replay.stdout.readline().removeprefix("web viewer: ").strip()
        with urllib.request.urlopen(url + "model", timeout=30) as response:
            return response.read()
    finally:
        replay.send_signal(signal.SIGINT)
        replay.wait(timeout=30)


def test_dashboard_serves_the_named_experiment_of_a_shared_server(tmp_path: Path) -> None:
    names = [f"dash-{uuid.uuid4().hex[:10]}" for _ in range(2)]
    # the first experiment is smaller: its ids end before the second's
    runs = [run_tiny(tmp_path / n, n, size) for n, size in zip(names, (2, 4), strict=True)]
    process = None
    try:
        wanted = runs[1].store
        process = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "pyrevolve.cli",
                "dashboard",
                str(tmp_path / names[1]),
                "--name",
                names[1],
                "--port",
                "0",
            ],
            cwd=ROOT,
            env={**os.environ, "REVOLVE_DATABASE": URL},
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        assert process.stdout is not None
        match = re.match(r"dashboard: (http://\S+?)/ ", process.stdout.readline())
        assert match, process.stderr.read() if process.stderr else ""
        base = match.group(1)
        summary = get(base + "/api/summary")
        assert summary["name"] == names[1] and "revolve:***@" in summary["database"]
        rows = get(base + "/api/individuals")
        assert [(r["id"], r["fitness"]) for r in rows] == [
            (i.id, i.fitness) for i in wanted.individuals()
        ]
        last = max(i.id for i in wanted.individuals())  # only in the second experiment
        state = get(base + f"/api/replay/{last}", data=b"", headers={"X-Revolve": "1"})
        assert state["state"] == "starting"
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and state["state"] in ("starting", "rendering"):
            time.sleep(0.3)
            state = get(base + "/api/replay")
        assert state["state"] == "viewer", state["message"]
        # the replay shows that experiment's robot: the model it serves is the one a replay
        # of that experiment's individual serves
        with urllib.request.urlopen(base + "/model", timeout=30) as response:
            served = response.read()
        assert served == replay_model(tmp_path / names[1], names[1], last)
    finally:
        if process is not None:
            process.send_signal(signal.SIGINT)
            process.wait(timeout=30)
        for run in runs:
            run.store.delete()
