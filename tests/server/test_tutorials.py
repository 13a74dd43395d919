"""The seed tutorials, exactly as shipped, through ./revolve.py: launch, connect, insert, check
the world with a second client, stop."""

from __future__ import annotations

import asyncio
import filecmp
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from simulator_process import free_port

from pyrevolve.gazebo.manage import WorldManager

ROOT = Path(__file__).resolve().parents[2]
SEEDS = ROOT.parent / "shared" / "seeds"


def test_the_shipped_tutorials_are_the_seeds_unchanged() -> None:
    for name in ("tutorial2.py", "tutorial3.py"):
        if (SEEDS / name).exists():
            assert filecmp.cmp(ROOT / name, SEEDS / name, shallow=False), name


class Tutorial:
    """``./revolve.py --simulator-cmd=mujoco --manager ./TUTORIAL`` on a free port."""

    def __init__(self, script: str | None, *extra: str, port: int | None = None):
        """``script`` None: the simulator alone (no manager), as Revolve's users started it."""
        self.port = port or free_port()
        manager = ["--manager", f"./{script}"] if script else []
        env = {**os.environ, "PYTHONUNBUFFERED": "1"}
        self.process = subprocess.Popen(
            [
                sys.executable,
                "revolve.py",
                "--simulator-cmd=mujoco",
                *manager,
                "--port-start",
                str(self.port),
                *extra,
            ],
            cwd=ROOT,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
            env=env,
            start_new_session=True,
        )
        self.lines: list[str] = []

    def wait_for(self, pattern: str, timeout: float = 60.0) -> str:
        deadline = time.monotonic() + timeout
        assert self.process.stdout is not None
        while time.monotonic() < deadline:
            line = self.process.stdout.readline()
            if not line:
                break
            self.lines.append(line.rstrip("\n"))
            if re.search(pattern, line):
                return line
        raise AssertionError(f"no line matching {pattern!r}; output:\n" + "\n".join(self.lines))

    def stop(self) -> None:
        if self.process.poll() is None:
            os.killpg(self.process.pid, signal.SIGINT)
            try:
                self.process.wait(timeout=15)
            except subprocess.TimeoutExpired:
                os.killpg(self.process.pid, signal.SIGKILL)
                self.process.wait()


def models(port: int) -> dict[str, dict]:
    async def query() -> dict[str, dict]:
        client = await WorldManager.create(world_address=("127.0.0.1", port))
        try:
            return {m["name"]: m for m in await client.model_list()}
        finally:
            await client.disconnect()

    return asyncio.run(query())


def test_tutorial2_inserts_the_sphere() -> None:
    run = Tutorial("tutorial2.py")
    try:
        run.wait_for(r"World plugin loaded")
        run.wait_for(r"^Connected to the simulator world\.$")
        time.sleep(1.0)
        world = models(run.port)
        assert world["sphere"]["links"]["link"] == pytest.approx([1.0, 0.0, 0.5], abs=2e-3)
        assert "tol_ground" in world
        text = "\n".join(run.lines)
        assert "Created Supervisor with" in text or "Launching" in text
    finally:
        run.stop()


def test_tutorial3_inserts_spider_and_prints_its_fitness_as_it_walks() -> None:
    sdf = ROOT / "experiments" / "examples" / "yaml" / "spider.yaml.sdf"
    sdf.unlink(missing_ok=True)
    run = Tutorial("tutorial3.py")
    try:
        run.wait_for(r"World plugin loaded")
        values = []
        for _ in range(3):
            run.wait_for(r"^Robot fitness \(alive\) is $")
            old = float(run.wait_for(r"^ OLD: ").split(":")[1])
            displacement = float(run.wait_for(r"^ DISPLAC: ").split(":")[1])
            velocity = float(run.wait_for(r"^ DIS_VEL: ").split(":")[1])
            values.append((old, displacement, velocity))
        assert len(set(values)) == 3  # the numbers change every second as it walks
        assert values[-1][1] > 0
        assert sdf.exists()
        world = models(run.port)
        assert "example_spider" in world
        first = world["example_spider"]["position"]
        time.sleep(1.0)
        assert models(run.port)["example_spider"]["position"] != first  # still moving
    finally:
        run.stop()
        sdf.unlink(missing_ok=True)


def test_revolves_bo_learner_manager_learns(tmp_path: Path) -> None:
    """Revolve's experiments/bo_learner/manager.py, unchanged, against a simulator started on
    its own (as Revolve's users ran Gazebo), on one of its robot files with 10 s evaluations:
    the simulator reports each BO evaluation and the best so far."""
    folder = ROOT / "tests" / "data" / "revolve_bo_learner"
    robot = tmp_path / "spider9.yaml"
    text = (folder / "yaml" / "spider9.yaml").read_text()
    robot.write_text(text.replace("evaluation_rate: 60", "evaluation_rate: 10"))
    simulator = Tutorial(None)
    manager = None
    try:
        simulator.wait_for(r"listening on 127\.0\.0\.1")
        script = (folder / "manager.py").relative_to(ROOT)
        manager = Tutorial(str(script), "--robot-yaml", str(robot), port=simulator.port)
        first = simulator.wait_for(r"evaluation 1/1500 at t=10\.\d s: fitness", timeout=120)
        second = simulator.wait_for(r"evaluation 2/1500 at t=20\.\d s: fitness", timeout=120)
        best = [float(line.rpartition("best ")[2]) for line in (first, second)]
        assert best[1] >= best[0]
        assert set(models(simulator.port)) == {"tol_ground", "example_spider"}  # the file's id
    finally:
        if manager is not None:
            manager.stop()
        simulator.stop()
