"""SimulatorQueue: evaluations on a pool of simulators survive a killed simulator; a robot
that always fails gets no fitness after 3 attempts."""

from __future__ import annotations

import asyncio
import os
import signal
import socket
import warnings
from pathlib import Path
from types import SimpleNamespace

import pytest

from pyrevolve.evolution import fitness
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.util.supervisor import SimulatorQueue

ROOT = Path(__file__).resolve().parents[2]


def free_ports(n: int) -> int:
    """A first port with ``n`` free consecutive ports."""
    for _ in range(50):
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            base = s.getsockname()[1]
        if base + n >= 65535:
            continue
        try:
            sockets = [socket.socket() for _ in range(n)]
            for i, sock in enumerate(sockets):
                sock.bind(("127.0.0.1", base + i))
            return base
        except OSError:
            continue
        finally:
            for sock in sockets:
                sock.close()
    raise RuntimeError("no free ports")


def settings() -> SimpleNamespace:
    return SimpleNamespace(
        world=str(ROOT / "worlds" / "plane.world"),
        simulator_cmd="mujoco",
        z_start=0.03,
        pose_update_frequency=5,
        controller_update_rate=8,
        evaluation_time=2.0,
        warmup_time=0.0,
    )


def spider(name: str) -> RevolveBot:
    robot = RevolveBot()
    robot.load_file(ROOT / "experiments" / "examples" / "yaml" / "spider.yaml")
    robot._id = name
    return robot


@pytest.fixture(autouse=True)
def _in_repo(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)  # models_dir_path './models', as Revolve's queue uses
    warnings.simplefilter("ignore")


def test_every_evaluation_finishes_after_a_simulator_is_killed() -> None:
    async def scenario() -> None:
        conf = SimpleNamespace(evaluation_time=20.0, grace_time=0.5)
        queue = SimulatorQueue(2, settings(), port_start=free_ports(2))
        await queue.start()
        try:
            futures = [
                queue.test_robot(None, spider(f"spider{i}"), conf, fitness.displacement)
                for i in range(5)
            ]
            while not queue._connections[0].robot_list():  # simulator 0 is evaluating
                await asyncio.sleep(0.005)
            victim = queue._supervisors[0]
            os.kill(victim.process.pid, signal.SIGKILL)
            results = await asyncio.wait_for(asyncio.gather(*futures), 120)
            assert all(f is not None and f > 0 for f, _ in results)
            assert all(m is not None for _, m in results)
            assert queue.restarts >= 1
        finally:
            await queue.stop()

    asyncio.run(scenario())


def test_a_robot_that_always_fails_gets_no_fitness_after_three_attempts() -> None:
    async def scenario() -> None:
        conf = SimpleNamespace(evaluation_time=1.0, grace_time=0.0)
        queue = SimulatorQueue(1, settings(), port_start=free_ports(1))
        await queue.start()
        try:
            bad = spider("1234")  # an all-digit id: the World client refuses to insert it
            good = spider("fine")
            results = await asyncio.wait_for(
                asyncio.gather(
                    queue.test_robot(None, bad, conf, fitness.displacement),
                    queue.test_robot(None, good, conf, fitness.displacement),
                ),
                120,
            )
            assert results[0] == (None, None)
            assert bad.failed_eval_attempt_count == 3
            assert results[1][0] is not None
        finally:
            await queue.stop()

    asyncio.run(scenario())
