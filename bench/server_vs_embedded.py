"""Evaluating spider for 30 s through the simulator server (insert with a 30 s life timeout,
run, receive the 5 Hz state stream, removal) versus the same evaluation in the embedded World
(target: the server path within 20 % of embedded). Both in this run, wall-clock time; the server
is a separate process on loopback, started once.

    python bench/server_vs_embedded.py
"""

from __future__ import annotations

import asyncio
import statistics
import subprocess
import sys
import time
import warnings
from pathlib import Path

from _common import machine_note
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.SDF.math import Vector3
from pyrevolve.simulation.world import World
from pyrevolve.tol.manage import World as WorldClient

ROOT = Path(__file__).resolve().parents[1]
SECONDS = 30.0
ROUNDS = 5
PORT = 11999
PROFILE: list[str] = []  # e.g. ["-m", "cProfile", "-o", "server.prof"] to profile the server


class Conf:
    pose_update_frequency = 5
    evaluation_time = SECONDS
    warmup_time = 0
    controller_update_rate = 8


def spider(name: str) -> RevolveBot:
    robot = RevolveBot()
    robot.load_file(ROOT / "experiments" / "examples" / "yaml" / "spider.yaml")
    robot._id = name
    return robot


def embedded() -> float:
    start = time.perf_counter()
    world = World(ROOT / "worlds" / "plane.world", model_path=[ROOT / "models"])
    robot = spider("bench")
    world.insert_model(robot.to_sdf_model(Vector3(0, 0, 0.05)))
    samples = []
    for _ in range(round(SECONDS * 5)):
        world.run_for(0.2)
        samples.append(world.model_pose("bench").position)
    world.delete_model("bench")
    return time.perf_counter() - start


async def through_server(client: WorldClient, k: int) -> float:
    start = time.perf_counter()
    manager = await client.insert_robot(spider(f"bench{k}"), Vector3(0, 0, 0.05), SECONDS)
    await client.pause(False)
    while not manager.dead:
        await asyncio.sleep(0.001)
    await client.pause(True)
    client.unregister_robot(manager)
    await client.reset(rall=True)
    return time.perf_counter() - start


async def server_rounds() -> list[float]:
    client = await WorldClient.create(Conf(), world_address=("127.0.0.1", PORT))
    await client.pause(True)
    times = [await through_server(client, k) for k in range(ROUNDS)]
    await client.disconnect()
    return times


def main() -> None:
    warnings.simplefilter("ignore")
    print(f"machine: {machine_note()}")
    process = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "pyrevolve.server",
            "worlds/plane.world",
            "--port",
            str(PORT),
            "-u",
            "--exit-with-parent",
        ],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        text=True,
    )
    assert process.stdout is not None
    for line in process.stdout:
        if "World plugin loaded" in line:
            break
    try:
        served = asyncio.run(server_rounds())
    finally:
        process.terminate()
        process.wait()
    local = [embedded() for _ in range(ROUNDS)]
    s, e = statistics.median(served), statistics.median(local)
    print(f"30 s spider evaluation, median of {ROUNDS}:")
    print(f"  embedded World (build, insert, 30 s, 150 pose samples, delete): {e:.3f} s")
    print(f"  through the server (insert, run, 150 streamed states, removal):  {s:.3f} s")
    print(f"  server / embedded: {s / e:.2f} (target <= 1.20)")


if __name__ == "__main__":
    main()
