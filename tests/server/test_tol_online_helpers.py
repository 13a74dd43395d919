"""Revolve's online helpers of ``pyrevolve.tol.manage.World`` against the simulator server:
a manager script's own online experiment (random population, insertion, mating, a child),
arena walls, and world snapshots that the server restores exactly."""

from __future__ import annotations

import asyncio
import itertools
import math
import pickle
import time
import warnings
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import pytest
from simulator_process import start_simulator

from pyrevolve.errors import SimulationError
from pyrevolve.gazebo.manage import WorldManager
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.revolve_bot.analyzer import analyze
from pyrevolve.SDF import parse_string
from pyrevolve.SDF.math import Vector3
from pyrevolve.tol.manage import World
from pyrevolve.tol.manage.world import WALL_HEIGHT, WALL_THICKNESS

ROOT = Path(__file__).resolve().parents[2]


STEP = 0.005  # plane.world's step
BOX = (
    "<sdf version='1.6'><model name='{name}'><pose>{x} {y} {z} 0 0 0</pose><link name='l'>"
    "<inertial><mass>1</mass></inertial><collision name='c'><geometry><box><size>0.1 0.1 0.1"
    "</size></box></geometry></collision></link></model></sdf>"
)


def conf(**values: Any) -> SimpleNamespace:
    base = dict(pose_update_frequency=5, evaluation_time=1.0, warmup_time=0.0, seed=11)
    return SimpleNamespace(**{**base, **values})


def run(coro):  # type: ignore[no-untyped-def]
    return asyncio.run(asyncio.wait_for(coro, 60))


def develop(genotype: Any) -> Any:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return genotype.develop()


def on_the_ground(bboxes: list[Any], y: float = 0.0) -> list[Vector3]:
    """Revolve's drop: 2 m apart, the lowest point 5 cm above the ground."""
    return [Vector3(2.0 * i, y, -bbox.min.z + 0.05) for i, bbox in enumerate(bboxes)]


def window(manager: Any) -> tuple[list[float], list[Any]]:
    return list(manager._times), list(manager._positions)


def test_a_manager_script_runs_its_own_online_experiment(paused_simulator: int) -> None:
    address = ("127.0.0.1", paused_simulator)

    async def scenario() -> None:
        world = await World.create(conf(), world_address=address)
        made = await world.generate_population(3)
        assert made is not None
        trees, bboxes = made
        assert len(trees) == len(bboxes) == 3
        ids = [int(g.id) for g in trees]
        assert ids == sorted(set(ids)) and world.robot_id == ids[-1]  # one id per attempt
        for genotype, bbox in zip(trees, bboxes, strict=True):
            robot = develop(genotype)
            assert robot.hinges()  # a motor, and no intersecting parts
            analysis = analyze(robot)
            assert not analysis.has_intersections and analysis.bounding_box == bbox

        future = await world.insert_population(trees, on_the_ground(bboxes))
        assert future.done()  # Revolve's joint future, already resolved
        managers = await future
        assert [m.name for m in managers] == [f"robot_{i}" for i in ids]
        assert [m.genotype for m in managers] == trees
        models = {m["name"]: m for m in await world.model_list()}
        for i, manager in enumerate(managers):
            assert models[manager.name]["position"][:2] == pytest.approx([2.0 * i, 0.0])

        await world.request("step", data=240)  # 1.2 s: every state has arrived with the reply
        for manager in managers:
            assert manager.age() == pytest.approx(1.2)
            assert manager.is_evaluated()  # 1.2 s ≥ warm-up 0 + evaluation 1 s
            assert len(manager._positions) == 5  # the 1 s window at 5 Hz is full

        a, b = managers[:2]
        parents = [develop(a.genotype).to_yaml(), develop(b.genotype).to_yaml()]
        children = [await world.attempt_mate(a, b) for _ in range(6)]
        born = [c for c in children if c is not False]
        assert born, "no viable child in 6 matings"
        child, bbox = born[0]
        assert world.robot_id == ids[-1] + 6 and world.matings == 6  # an id per mating
        assert [develop(a.genotype).to_yaml(), develop(b.genotype).to_yaml()] == parents
        kid = await world.insert_robot(
            develop(child), Vector3(0, 3, -bbox.min.z + 0.05), genotype=child, initial_battery=50
        )
        # 2 m apart, past the warm-up: only the fitness rule decides (partner fit, and at
        # least half as fit unless a scores 0)
        fa, fb = a.old_revolve_fitness(), b.old_revolve_fitness()
        assert a.will_mate_with(b) is (fb > 0 and (fa == 0 or fb / fa >= 0.5))
        a.did_mate_with(b)
        b.did_mate_with(a)
        assert a.mated_with == {b.name: 1} and a.last_mate == pytest.approx(1.2)
        assert not a.will_mate_with(b) and not b.will_mate_with(a)  # the 360 s gestation
        await world.request("step", data=40)  # 0.2 s
        assert kid.age() == pytest.approx(0.2) and not kid.is_evaluated()
        assert kid.charge() == pytest.approx(50 - 0.2 * kid.size)
        assert kid.inverse_charge() == pytest.approx(50 - 0.2 / kid.size)

        # a robot inserted as a body only has nothing to mate with
        spider = RevolveBot()
        spider.load_file(ROOT / "experiments" / "examples" / "yaml" / "spider.yaml")
        spider._id = "spider"
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            body_only = await world.insert_robot(spider, Vector3(0, -3, 0.05))
        with pytest.raises(ValueError, match="'spider' has no genotype"):
            await world.attempt_mate(body_only, a)
        with pytest.raises(ValueError, match="3 robots but 2 poses"):
            await world.insert_population(trees, on_the_ground(bboxes)[:2])

        # the same seed makes the same robots, on any connection
        other = await World.create(conf(), world_address=address)
        again = await other.generate_population(3)
        assert again is not None
        assert [develop(g).to_yaml() for g in again[0]] == [develop(g).to_yaml() for g in trees]
        await other.disconnect()
        await world.disconnect()

    run(scenario())


def test_walls_close_the_polygon_and_stop_what_falls_on_them(paused_simulator: int) -> None:
    async def scenario() -> None:
        world = await World.create(conf(), world_address=("127.0.0.1", paused_simulator))
        square = [Vector3(-2, -2, 0.5), Vector3(2, -2, 0.5), Vector3(2, 2, 0.5), (-2, 2, 0.5)]
        for bad, why in (
            ([Vector3(0, 0, 0.5)], "at least 2 points"),
            ([Vector3(0, 0, 0.5), Vector3(1, 0, 0.5), Vector3(1, 1, 0.6)], "not level"),
            ([Vector3(0, 0, 0.5), Vector3(0, 0, 0.5)], "the same"),
        ):
            with pytest.raises(ValueError, match=why):
                await world.build_walls(bad)
        assert {m["name"] for m in await world.model_list()} == {"tol_ground"}  # none went in

        replies = await (await world.build_walls(square))
        assert [r["name"] for r in replies] == ["wall_0", "wall_1", "wall_2", "wall_3"]
        models = {m["name"]: m for m in await world.model_list()}
        centres = [(0, -2), (2, 0), (0, 2), (-2, 0)]
        for i, (x, y) in enumerate(centres):
            wall = models[f"wall_{i}"]
            assert wall["static"]
            assert wall["position"] == pytest.approx([x, y, 0.5], abs=1e-12)
            yaw = i * math.pi / 2  # along the segment, counter-clockwise round the square
            expected = [math.cos(yaw / 2), 0, 0, math.sin(yaw / 2)]
            w = wall["orientation"]
            assert w == pytest.approx(expected, abs=1e-12) or w == pytest.approx(
                [-q for q in expected], abs=1e-12
            )
        sdf = parse_string(await world.world_sdf()).worlds[0]
        for model in sdf.models:
            if model.name.startswith("wall_"):
                (link,) = model.links
                (collision,) = link.collisions
                assert collision.geometry.size == Vector3(4.0, WALL_THICKNESS, WALL_HEIGHT)

        # a box dropped onto wall_0 rests on its top (z = 1 m); one inside falls to the ground
        await world.insert_model(BOX.format(name="on_wall", x=0, y=-2, z=1.3))
        await world.insert_model(BOX.format(name="inside", x=0, y=-1, z=1.3))
        await world.request("step", data=300)
        models = {m["name"]: m for m in await world.model_list()}
        assert models["on_wall"]["position"][2] == pytest.approx(1.05, abs=0.01)
        assert models["inside"]["position"][2] == pytest.approx(0.05, abs=0.01)
        await world.disconnect()

    run(scenario())


def test_a_snapshot_brings_the_world_and_the_managers_back_bit_for_bit(
    paused_simulator: int, tmp_path: Path
) -> None:
    async def scenario() -> None:
        # a manager's settings may hold what does not pickle: the file leaves them out
        settings = conf(evaluation_time=4.0, on_birth=lambda robot: None)
        world = await World.create(settings, world_address=("127.0.0.1", paused_simulator))
        made = await world.generate_population(2)
        assert made is not None
        managers = await (await world.insert_population(made[0], on_the_ground(made[1])))
        await world.request("step", data=200)

        folder = await world.create_snapshot(tmp_path)
        assert (folder / "snapshot.pickle").exists()
        sdf = parse_string((folder / "snapshot.sdf").read_text()).worlds[0]
        assert {m.name for m in sdf.models} == {"tol_ground", *(m.name for m in managers)}
        at_snapshot = await world.model_list()
        time_at_snapshot = (await world.request("ping"))["time"]
        saved = {name: window(m) for name, m in world.robots.items()}
        counters = (world.robot_id, world.matings)

        await world.request("step", data=300)  # what happens next, the first time
        first = await world.model_list()
        first_windows = {name: window(m) for name, m in world.robots.items()}
        assert first != at_snapshot

        # change the world: a robot goes, a robot and a box come, time runs on
        await world.delete_robot(managers[0])
        newcomer = await world.generate_population(1)
        assert newcomer is not None
        await world.insert_population(newcomer[0], on_the_ground(newcomer[1], y=4.0))
        await world.insert_model(BOX.format(name="box", x=0, y=-3, z=0.5))
        await world.request("step", data=100)
        assert world.robot_id > counters[0]

        for _ in range(2):  # a snapshot stays kept: it can be restored again
            reply = await world.restore_snapshot(folder)  # from its file
            assert reply["time"] == time_at_snapshot
            assert await world.model_list() == at_snapshot  # every float as it was
            assert (await world.request("ping"))["time"] == time_at_snapshot
            assert {name: window(m) for name, m in world.robots.items()} == saved
            assert (world.robot_id, world.matings) == counters
            assert all(m.conf is settings for m in world.robots.values())

            await world.request("step", data=300)  # and the same future, bit for bit
            assert await world.model_list() == first
            assert {name: window(m) for name, m in world.robots.items()} == first_windows

        # the data in memory restores as the file does
        with open(folder / "snapshot.pickle", "rb") as handle:
            assert pickle.load(handle)["snapshot"] == world.last_snapshot["snapshot"]
        await world.restore_snapshot(world.last_snapshot)
        assert await world.model_list() == at_snapshot
        with pytest.raises(ValueError, match=r"not the data of World\.create_snapshot"):
            await world.restore_snapshot({"robots": {}})
        await world.disconnect()

    run(scenario())


def test_snapshots_of_a_running_world_split_the_state_stream_exactly(
    paused_simulator: int, tmp_path: Path
) -> None:
    """Without pausing, the managers are copied at the snapshot's state message and put back
    at the restore's: every robot's samples go on 0.2 s apart, none lost, none doubled, and
    after the restore the robot lives the same samples again. The client stalls for 30 ms
    as each request goes out, so the reply and the states after it are read in one go
    before the request's coroutine runs again. (The world starts paused, so the run is over
    within a few simulated seconds: later on, the world's callbacks may fire a step apart
    under other chunks of steps, and two runs need not agree bit for bit.)"""

    async def scenario() -> None:
        world = await World.create(
            conf(evaluation_time=60.0), world_address=("127.0.0.1", paused_simulator)
        )
        made = await world.generate_population(1)
        assert made is not None
        (manager,) = await (await world.insert_population(made[0], on_the_ground(made[1])))
        name = manager.name
        stalls: list[float] = []

        def stall(_: World) -> None:  # a slow client: the next state takes it a while
            if stalls:
                time.sleep(stalls.pop())

        world.add_update_trigger(stall)
        await world.pause(False)
        while len(world.robots[name]._times) < 5:
            await asyncio.sleep(0.005)
        stalls.append(0.03)
        await world.create_snapshot(tmp_path, pause_when_saving=False)
        data = world.last_snapshot
        assert data is not None
        kept = list(data["robots"][name]._times)
        assert kept[-1] <= data["time"] < kept[-1] + 0.2  # the last state before the snapshot
        assert len(kept) >= 5 and data["time"] < 10.0

        later = window(world.robots[name])
        while len(later[0]) < len(kept) + 10:
            await asyncio.sleep(0.005)
            later = window(world.robots[name])
        assert later[0][: len(kept)] == kept  # the live manager went on from there
        stalls.append(0.03)
        await world.restore_snapshot(data)
        # restored from the snapshot's state message on (what came since is of the new past)
        assert list(world.robots[name]._times)[: len(kept)] == kept
        resumed = window(world.robots[name])
        while len(resumed[0]) < len(later[0]):
            await asyncio.sleep(0.005)
            resumed = window(world.robots[name])
        # after the restore the robot lives the same 10 samples again, bit for bit
        n = len(later[0])
        assert resumed[0][:n] == later[0] and resumed[1][:n] == later[1]
        steps = [b - a for a, b in itertools.pairwise(resumed[0])]
        assert steps == pytest.approx([0.2] * len(steps), abs=0.006)  # none lost or doubled
        await world.disconnect()

    run(scenario())


def test_snapshot_requests_are_checked_and_at_most_max_snapshots_are_kept() -> None:
    process, port = start_simulator("-u", "--max-snapshots", "2")

    async def scenario() -> None:
        client = await WorldManager.create(world_address=("127.0.0.1", port))
        time0 = (await client.request("ping"))["time"]
        for request, fields, expected in (
            ("create_snapshot", {"name": 42}, "create_snapshot: 'name' must be a model name"),
            ("create_snapshot", {"name": "a::b"}, "'name' must be a model name"),
            ("create_snapshot", {"name": "x" * 300}, "'name' must be a model name"),
            ("create_snapshot", {"sdf": "yes"}, "create_snapshot: 'sdf' must be true or false"),
            ("restore_snapshot", {}, "restore_snapshot: 'data' must hold the name of a snap"),
            ("restore_snapshot", {"data": 5}, "'data' must hold the name of a snapshot"),
            ("restore_snapshot", {"data": "ghost"}, "no snapshot named 'ghost' (kept: none;"),
            ("delete_snapshot", {"data": "ghost"}, "no snapshot named 'ghost'"),
        ):
            with pytest.raises(SimulationError) as refused:
                await client.request(request, **fields)
            assert expected in str(refused.value) and "\n" not in str(refused.value)
        assert (await client.request("ping"))["time"] == time0  # nothing happened

        first = await client.request("create_snapshot", name="first")
        assert first["dropped"] == [] and "data" not in first
        await client.request("step", data=10)
        second = await client.request("create_snapshot", sdf=True)
        assert second["snapshot"] == "snapshot_1" and second["time"] == pytest.approx(0.05)
        assert {m.name for m in parse_string(second["data"]).worlds[0].models} == {"tol_ground"}
        with pytest.raises(SimulationError, match="'first' is already kept"):
            await client.request("create_snapshot", name="first")
        third = await client.request("create_snapshot", name="third")
        assert third["dropped"] == ["first"]  # two are kept: the oldest went
        with pytest.raises(SimulationError, match=r"kept: snapshot_1, third; .* keeps the last 2"):
            await client.request("restore_snapshot", data="first")
        assert (await client.request("delete_snapshot", data="snapshot_1"))["kept"] == ["third"]
        await client.request("step", data=10)
        restored = await client.request("restore_snapshot", data="third")
        assert restored["time"] == third["time"] == (await client.request("ping"))["time"]
        await client.disconnect()

    try:
        run(scenario())
    finally:
        process.terminate()
        process.wait(timeout=10)
