"""Both of Revolve's call shapes against the simulator server: its tutorials await a world
call once and use the value (release 71d7dc12), its master's scripts await the future that
call gives (``robot_manager = await (await world.insert_robot(robot, pose))``). Each call
gives the same value either way. One paused simulator serves the whole module."""

from __future__ import annotations

import asyncio
import itertools
import warnings
from collections.abc import Awaitable, Callable, Iterator
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import pytest
from simulator_process import start_simulator

from pyrevolve.gazebo.manage import WorldManager
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.SDF.math import Vector3
from pyrevolve.tol.manage import World
from pyrevolve.tol.manage.robotmanager import RobotManager

ROOT = Path(__file__).resolve().parents[2]
BOX = (
    "<sdf version='1.6'><model name='{name}'><pose>{x} 5 0.05 0 0 0</pose><link name='l'>"
    "<inertial><mass>1</mass></inertial><collision name='c'><geometry><box><size>0.1 0.1 0.1"
    "</size></box></geometry></collision></link></model></sdf>"
)


def robot(name: str) -> RevolveBot:
    bot = RevolveBot()
    bot.load_file(ROOT / "experiments" / "examples" / "yaml" / "spider.yaml")
    bot._id = name
    return bot


@pytest.fixture(scope="module")
def port() -> Iterator[int]:
    """One paused simulator for the module's tests (each leaves the world as it found it);
    pytest stops it after the last one, passed or failed."""
    process, port = start_simulator("-u")
    yield port
    process.terminate()
    process.wait(timeout=10)


def with_world(port: int, scenario: Callable[[World], Awaitable[None]]) -> None:
    """Run ``scenario`` with a fresh World client (5 Hz states), then leave the world as the
    module found it (paused, 5 Hz, only the ground), also when the scenario failed."""

    async def main() -> None:
        conf = SimpleNamespace(pose_update_frequency=5, evaluation_time=1.0, warmup_time=0.0)
        world = await World.create(conf, world_address=("127.0.0.1", port))
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # spider's brain warnings are not ours
                await scenario(world)
        finally:
            await world.pause(True)
            await world.set_state_update_frequency(5)
            for name in await model_names(world) - {"tol_ground"}:
                await world.delete_model(name)
            await world.disconnect()

    asyncio.run(asyncio.wait_for(main(), 30))


async def model_names(world: WorldManager) -> set[str]:
    return {m["name"] for m in await world.model_list()}


async def twice(call: Awaitable[Any]) -> Any:
    """Revolve master's form: the coroutine gives a future, awaited for the value."""
    future = await call
    assert future.done() and future.result() is future
    return await future


def test_insert_robot_gives_the_robot_manager_awaited_once_or_twice(port: int) -> None:
    async def scenario(world: World) -> None:
        once = await world.insert_robot(robot("once"), Vector3(0, 0, 0.05))  # the tutorials'
        insert_future = await world.insert_robot(robot("twice"), Vector3(2, 0, 0.05))
        robot_manager = await insert_future  # Revolve master's manager.py
        assert robot_manager is insert_future
        for manager, name, x in ((once, "once", 0.0), (robot_manager, "twice", 2.0)):
            assert isinstance(manager, RobotManager) and manager.name == name
            assert world.get_robot_by_name(name) is manager and not manager.dead
            assert manager.starting_position.x == pytest.approx(x, abs=1e-6)
            assert await manager is manager and await (await manager) is manager
        called: list[Any] = []
        once.add_done_callback(called.append)  # as on Revolve's future
        await asyncio.sleep(0)
        assert called == [once]
        await world.request("step", data=200)  # 1 s: the state stream feeds both managers
        for manager in (once, robot_manager):
            assert manager.age() == pytest.approx(1.0) and len(manager._times) == 5

    with_world(port, scenario)


def test_delete_robot_gives_the_reply_awaited_once_or_twice(port: int) -> None:
    async def scenario(world: World) -> None:
        a = await world.insert_robot(robot("a"), Vector3(0, 0, 0.05))
        b = await world.insert_robot(robot("b"), Vector3(2, 0, 0.05))
        c = await world.insert_robot(robot("c"), Vector3(4, 0, 0.05))
        reply = await world.delete_robot(a)
        assert reply["ok"] and reply["name"] == "a" and "response" not in reply
        assert await reply is reply
        reply = await twice(world.delete_robot(b))
        assert reply["ok"] and reply["name"] == "b"
        # Revolve's futures could be gathered; so can the replies
        (reply,) = await asyncio.gather(await world.delete_robot(c))
        assert reply["name"] == "c"
        assert world.robot_list() == [] and await model_names(world) == {"tol_ground"}

    with_world(port, scenario)


def test_insert_model_and_delete_model_give_the_reply_awaited_once_or_twice(port: int) -> None:
    async def scenario(world: World) -> None:
        reply = await world.insert_model(BOX.format(name="box1", x=0))
        assert reply["ok"] and reply["name"] == "box1"
        reply = await twice(world.insert_model(BOX.format(name="box2", x=1)))
        assert reply["ok"] and reply["name"] == "box2"
        assert await model_names(world) == {"tol_ground", "box1", "box2"}
        reply = await world.delete_model("box1")
        assert reply["ok"] and reply["name"] == "box1"
        reply = await twice(world.delete_model("box2"))
        assert reply["ok"] and reply["name"] == "box2"
        # Revolve master's bo_learner: ``await (await world.delete_model(robot.id))`` for a
        # robot that is not there yet gets Gazebo's "success"
        reply = await twice(world.delete_model("example_spider"))
        assert reply["response"] == "success"
        assert await model_names(world) == {"tol_ground"}

    with_world(port, scenario)


def test_delete_all_robots_gives_the_replies_awaited_once_or_twice(port: int) -> None:
    async def scenario(world: World) -> None:
        for i, name in enumerate(("r1", "r2")):
            await world.insert_robot(robot(name), Vector3(2 * i, 0, 0.05))
        replies = await world.delete_all_robots()
        assert [r["name"] for r in replies] == ["r1", "r2"] and all(r["ok"] for r in replies)
        assert await replies is replies
        await world.insert_robot(robot("r3"), Vector3(0, 0, 0.05))
        replies = await twice(world.delete_all_robots())
        assert [r["name"] for r in replies] == ["r3"]
        assert await world.delete_all_robots() == [] == await twice(world.delete_all_robots())
        assert world.robot_list() == [] and await model_names(world) == {"tol_ground"}

    with_world(port, scenario)


def test_insert_population_and_build_walls_give_their_lists_awaited_once_or_twice(
    port: int,
) -> None:
    async def scenario(world: World) -> None:
        managers = await world.insert_population([robot("p1")], [Vector3(0, 0, 0.05)])
        assert [m.name for m in managers] == ["p1"] and managers[0] is world.robots["p1"]
        managers = await twice(world.insert_population([robot("p2")], [Vector3(2, 0, 0.05)]))
        assert [m.name for m in managers] == ["p2"] and await managers[0] is managers[0]
        await world.delete_all_robots()
        square = [Vector3(x, y, 0.5) for x, y in ((-3, -3), (3, -3), (3, 3), (-3, 3))]
        for build in (world.build_walls, lambda points: twice(world.build_walls(points))):
            replies = await build(square)
            assert [r["name"] for r in replies] == [f"wall_{i}" for i in range(4)]
            assert await model_names(world) == {"tol_ground", *(r["name"] for r in replies)}
            for reply in replies:
                await world.delete_model(reply["name"])

    with_world(port, scenario)


def test_pause_and_reset_give_the_reply_awaited_once_or_twice(port: int) -> None:
    async def scenario(world: World) -> None:
        reply = await world.pause(False)
        assert reply["ok"] and reply["paused"] is False
        reply = await twice(world.pause(True))
        assert reply["paused"] is True and (await world.request("ping"))["paused"]
        await world.insert_robot(robot("z"), Vector3(0, 0, 0.05))  # for states: a clock
        for reset in (lambda: world.reset(rall=True), lambda: twice(world.reset())):
            await world.request("step", data=40)
            assert world.last_time is not None and world.last_time > 0
            reply = await reset()  # everything, then Revolve's default: the clock only
            assert reply["ok"] and reply["time"] == 0.0
            assert world.start_time is None and world.last_time is None
            assert (await world.request("ping"))["time"] == 0.0

    with_world(port, scenario)


def test_set_state_update_frequency_gives_the_reply_awaited_once_or_twice(port: int) -> None:
    async def scenario(world: World) -> None:
        assert world.state_update_frequency == 5.0  # conf.pose_update_frequency, set at create
        manager = await world.insert_robot(robot("f"), Vector3(0, 0, 0.05))
        for frequency, form in ((10.0, None), (4.0, twice)):
            call = world.set_state_update_frequency(frequency)
            reply = await (call if form is None else form(call))
            assert reply["ok"] and reply["frequency"] == frequency
            assert world.state_update_frequency == frequency
            manager._times.clear()
            await world.request("step", data=200)  # 1 s of states at that frequency
            gaps = [b - a for a, b in itertools.pairwise(manager._times)]
            assert gaps and all(g == pytest.approx(1 / frequency) for g in gaps)

    with_world(port, scenario)


def test_states_read_with_the_insert_reply_reach_the_new_robot_manager(port: int) -> None:
    """The listener may dispatch states that came in the same read as the insert reply before
    `insert_robot` resumes; they go to the robot's manager, not nowhere."""

    async def scenario(world: World) -> None:
        request = world.request

        async def request_then_a_state(kind: str, *args: Any, **fields: Any) -> Any:
            reply = await request(kind, *args, **fields)
            if kind == "insert_robot":  # a state for the robot, dispatched before we resume
                world._update_states(
                    {
                        "time": reply["time"] + 0.2,
                        "robots": [
                            {"name": "early", "position": [1.0, 2.0, 0.1],
                             "orientation": [1.0, 0.0, 0.0, 0.0]},
                        ],
                    }
                )  # fmt: skip
            return reply

        world.request = request_then_a_state  # type: ignore[method-assign]
        manager = await world.insert_robot(robot("early"), Vector3(0, 0, 0.05))
        world.request = request  # type: ignore[method-assign]
        assert manager.last_update == pytest.approx(manager.starting_time + 0.2)
        assert (manager.last_position.x, manager.last_position.y) == (1.0, 2.0)
        await world.delete_robot(manager)

    with_world(port, scenario)
