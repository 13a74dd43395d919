"""The simulator server through its clients: insertions, life timeouts, states, robustness."""

from __future__ import annotations

import asyncio
import itertools
import struct
import warnings
from pathlib import Path

import pytest

from pyrevolve.errors import SimulationError
from pyrevolve.evolution import measures
from pyrevolve.gazebo.manage import WorldManager
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.SDF import parse_string
from pyrevolve.SDF.math import Vector3
from pyrevolve.server.protocol import MAX_FRAME, encode, read_frame
from pyrevolve.tol.manage import World

ROOT = Path(__file__).resolve().parents[2]
SPHERE = (
    (ROOT / "tests" / "simulation" / "test_world.py")
    .read_text()
    .split('TUTORIAL_SPHERE = """')[1]
    .split('"""')[0]
)


class Conf:
    pose_update_frequency = 10
    evaluation_time = 30
    warmup_time = 0
    controller_update_rate = 8


def robot(name: str, yaml: str = "spider.yaml") -> RevolveBot:
    bot = RevolveBot()
    bot.load_file(ROOT / "experiments" / "examples" / "yaml" / yaml)
    bot._id = name
    return bot


def run(coro):
    return asyncio.run(asyncio.wait_for(coro, 60))


def test_tutorial_sphere_appears_at_its_pose(simulator: int) -> None:
    async def scenario() -> None:
        world = await WorldManager.create(world_address=("127.0.0.1", simulator))
        reply = await (await world.insert_model(SPHERE))  # Revolve's two futures
        assert reply["name"] == "sphere"
        await world.pause(True)
        models = {m["name"]: m for m in await world.model_list()}
        assert models["sphere"]["links"]["link"] == pytest.approx([1.0, 0.0, 0.5], abs=2e-3)
        assert set(models) == {"tol_ground", "sphere"}
        with pytest.raises(SimulationError, match="already in the world"):
            await world.insert_model(SPHERE)
        await world.disconnect()

    run(scenario())


def test_deleting_a_model_that_is_not_there_gets_gazebos_answer(
    simulator: int, caplog: pytest.LogCaptureFixture
) -> None:
    """Revolve's ``await (await world.delete_model(name))``: Gazebo answers "success" for a
    model it does not have (and deletes nothing); the warning reaches the client's log."""

    async def scenario() -> None:
        world = await WorldManager.create(world_address=("127.0.0.1", simulator))
        before = {m["name"] for m in await world.model_list()}
        with caplog.at_level("WARNING", logger="revolve"):
            reply = await (await world.delete_model("ghost"))
        assert reply["ok"] and reply["response"] == "success"
        assert "no model named 'ghost'" in caplog.text
        assert {m["name"] for m in await world.model_list()} == before
        await world.disconnect()

    run(scenario())


def test_robots_die_at_their_life_timeouts_and_the_others_go_on(paused_simulator: int) -> None:
    async def scenario() -> None:
        world = await World.create(Conf(), world_address=("127.0.0.1", paused_simulator))
        removed: list[tuple[str, float]] = []
        world.on_event("model_removed", lambda m: removed.append((m["name"], m["time"])))
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            managers = {
                name: await world.insert_robot(robot(name), Vector3(3 * i, 0, 0.05), timeout)
                for i, (name, timeout) in enumerate(
                    (("short", 1.0), ("medium", 2.5), ("forever", None))
                )
            }
        start = managers["short"].starting_time
        await world.pause(False)
        while len(removed) < 2:
            await asyncio.sleep(0.01)
        await world.pause(True)
        times = dict(removed)
        dt = 0.005  # plane.world's step
        assert times["short"] == pytest.approx(start + 1.0, abs=dt + 1e-9)
        assert times["medium"] == pytest.approx(start + 2.5, abs=dt + 1e-9)
        await asyncio.sleep(0.2)  # let the last state messages arrive
        assert managers["short"].dead and managers["medium"].dead
        assert not managers["forever"].dead
        names = {m["name"] for m in await world.model_list()}
        assert names == {"tol_ground", "forever"}
        # the survivor's window kept filling after the others died, at 10 Hz of simulated time
        times_seen = list(managers["forever"]._times)
        assert times_seen[-1] >= start + 2.5
        assert all(abs(b - a - 0.1) < 1e-6 for a, b in itertools.pairwise(times_seen))
        await world.disconnect()

    run(scenario())


def test_robot_ids_of_only_digits_are_refused(simulator: int) -> None:
    async def scenario() -> None:
        world = await World.create(Conf(), world_address=("127.0.0.1", simulator))
        with pytest.raises(ValueError, match="only digits"):
            await world.insert_robot(robot("123"))
        await world.disconnect()

    run(scenario())


def test_snapshot_reset_and_frequency(paused_simulator: int, tmp_path: Path) -> None:
    async def scenario() -> None:
        world = await World.create(Conf(), world_address=("127.0.0.1", paused_simulator))
        await world.insert_model(SPHERE)
        await world.request("step", data=100)
        folder = await world.create_snapshot(tmp_path)
        snapshot = parse_string((folder / "snapshot.sdf").read_text()).worlds[0]
        assert {m.name for m in snapshot.models} == {"tol_ground", "sphere"}
        before = (await world.request("ping"))["time"]
        assert before > 0
        await world.reset(rall=True)
        assert (await world.request("ping"))["time"] == 0.0
        reply = await world.request("set_robot_state_update_frequency", data=20.0)
        assert reply["frequency"] == 20.0
        await world.disconnect()

    run(scenario())


async def raw(port: int) -> tuple[asyncio.StreamReader, asyncio.StreamWriter]:
    return await asyncio.open_connection("127.0.0.1", port)


def test_bad_clients_never_disturb_the_server_or_others(simulator: int) -> None:
    async def scenario() -> None:
        good = await WorldManager.create(world_address=("127.0.0.1", simulator))
        await good.insert_model(SPHERE)
        before = {m["name"] for m in await good.model_list()}

        reader, writer = await raw(simulator)
        # not JSON, not an object, an unknown request, a request for an unknown model, bad SDF
        for payload in (b"{nope", b"[1, 2]"):
            writer.write(struct.pack(">I", len(payload)) + payload)
        writer.write(encode({"id": 1, "request": "fly"}))
        writer.write(encode({"id": 2, "request": "delete_model", "data": "ghost"}))
        writer.write(
            encode({"id": 3, "request": "insert_sdf", "data": "<sdf version='1.6'><model"})
        )
        writer.write(encode({"id": 4, "request": "pause", "data": "maybe"}))
        await writer.drain()
        replies = [await read_frame(reader) for _ in range(6)]
        assert [r["ok"] for r in replies] == [False] * 6
        assert "not valid JSON" in replies[0]["error"] and "JSON object" in replies[1]["error"]
        assert "unknown request 'fly'" in replies[2]["error"]
        assert "no model named 'ghost'" in replies[3]["error"]
        assert "malformed XML" in replies[4]["error"]
        assert replies[4]["id"] == 3
        # an oversized frame: an error, then that connection is closed
        writer.write(struct.pack(">I", MAX_FRAME + 1))
        await writer.drain()
        reply = await read_frame(reader)
        assert not reply["ok"] and "larger than the limit" in reply["error"]
        assert await reader.read() == b""
        writer.close()

        # a client that disconnects in the middle of a frame
        _, writer2 = await raw(simulator)
        frame = encode(
            {"id": 9, "request": "insert_sdf", "data": SPHERE.replace("'sphere'", "'half'")}
        )
        writer2.write(frame[: len(frame) // 2])
        await writer2.drain()
        writer2.close()
        await asyncio.sleep(0.2)

        # the good client was served throughout and the world is as it was
        assert (await good.request("ping"))["ok"]
        assert {m["name"] for m in await good.model_list()} == before
        await good.disconnect()

    run(scenario())


def test_robot_state_stream_feeds_the_robot_manager(simulator: int) -> None:
    """Poses and ground contacts reach the client's RobotManager."""

    async def scenario() -> None:
        world = await World.create(Conf(), world_address=("127.0.0.1", simulator))
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            manager = await world.insert_robot(robot("walker"), Vector3(0, 0, 0.05))
        while len(manager._positions) < 20:
            await asyncio.sleep(0.01)
        assert manager.age() > 1.0
        assert manager._positions[-1] != manager._positions[0]  # it walks
        # every state carries the robot's ground contacts, recorded with its pose
        assert len(manager._contacts) == len(manager._positions)
        assert all(isinstance(n, int) and n >= 0 for n in manager._contacts)
        assert sum(manager._contacts) > 0 and measures.contacts(manager) > 0
        await world.delete_robot(manager)
        assert world.robot_list() == []
        await world.disconnect()

    run(scenario())


def test_a_simulator_whose_parent_is_killed_exits_though_its_output_pipe_is_gone(
    tmp_path: Path,
) -> None:
    import os
    import signal
    import subprocess
    import sys
    import time

    from simulator_process import free_port

    root = Path(__file__).resolve().parents[2]
    pid_file = tmp_path / "simulator.pid"
    # the parent starts the simulator in a process group of its own (as the supervisor does),
    # with its output on a pipe only the parent reads, then is killed: the simulator's next
    # status line hits a closed pipe (EPIPE)
    parent = f"""
import subprocess, sys, time
child = subprocess.Popen([sys.executable, "-m", "pyrevolve.server", "worlds/plane.world",
    "--port", "{free_port()}", "--exit-with-parent", "--model-path", "models"],
    stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, start_new_session=True)
child.stdout.readline(); child.stdout.readline()
open({str(pid_file)!r}, "w").write(str(child.pid))
time.sleep(60)
"""
    process = subprocess.Popen([sys.executable, "-c", parent], cwd=root, start_new_session=True)
    deadline = time.monotonic() + 30
    while not pid_file.exists() or not pid_file.read_text():
        assert time.monotonic() < deadline and process.poll() is None
        time.sleep(0.05)
    simulator = int(pid_file.read_text())
    os.killpg(process.pid, signal.SIGKILL)
    process.wait()
    deadline = time.monotonic() + 5
    while time.monotonic() < deadline:
        try:
            os.kill(simulator, 0)
        except ProcessLookupError:
            return
        time.sleep(0.1)
    os.kill(simulator, signal.SIGKILL)
    pytest.fail("the simulator outlived its parent by more than 5 s")
