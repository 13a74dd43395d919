"""An evaluation through the simulator server depends only on the robot and the settings.

Through `SimulatorQueue` the same robot gives the same fitness bit for bit whatever ran (or
was left) in the world before it, and the embedded evaluator's fitness; a client connecting
in the middle of an evaluation (as a viewer does) moves none of its samples. A manager
script that inserts a robot into a world whose clock has run on gets the same motion bit for
bit, its states a period apart from its insertion, and a fitness that differs from the
embedded one only by the rounding of the absolute clock (README, "Differences from
Revolve").
"""

from __future__ import annotations

import asyncio
import math
import warnings
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import pytest
from simulator_process import free_port

from pyrevolve.evolution import fitness
from pyrevolve.experiment.evaluation import SimulationSettings, evaluate
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.revolve_bot.analyzer import analyze
from pyrevolve.SDF.math import Vector3
from pyrevolve.tol.manage import World
from pyrevolve.util.supervisor import SimulatorQueue

ROOT = Path(__file__).resolve().parents[2]
YAML = ROOT / "experiments" / "examples" / "yaml"
EVALUATION_TIME = 3.0  # simulated seconds: 15 states at 5 Hz
STEPS = 600  # of 5 ms in an evaluation
#: Relative difference allowed between the fitness of a robot inserted when the clock stands
#: at T (seconds) and at zero: its motion is the same bit for bit, but its states carry the
#: world's time, T + k·0.2 summed step by step in floats, so the time differences a fitness
#: divides by are off by the rounding of that sum (≈ steps · ulp(T), 1e-13 s here).
CLOCK_ROUNDING = 1e-9

SETTINGS = SimpleNamespace(
    world=str(ROOT / "worlds" / "plane.world"),
    simulator_cmd="mujoco",
    z_start=0.03,
    pose_update_frequency=5,
    controller_update_rate=8,
    evaluation_time=EVALUATION_TIME,
    warmup_time=0.0,
)
CONF = SimpleNamespace(evaluation_time=EVALUATION_TIME, grace_time=0.0)
STRAY_BOX = (
    "<sdf version='1.6'><model name='stray_box'><pose>0.05 0 0.3 0 0 0</pose><link name='l'>"
    "<inertial><mass>0.2</mass></inertial><collision name='c'><geometry><box><size>0.1 0.1 "
    "0.1</size></box></geometry></collision></link></model></sdf>"
)


def robot(file: str, name: str) -> RevolveBot:
    bot = RevolveBot()
    bot.load_file(YAML / file)
    bot._id = name
    return bot


def drop_point(bot: RevolveBot) -> Vector3:
    """Where every evaluation puts a robot: its lowest point ``z_start`` above the origin."""
    return Vector3(0.0, 0.0, SETTINGS.z_start - float(analyze(bot).bounding_box.min.z))


def samples(manager: Any) -> tuple[list[tuple[float, ...]], list[float]]:
    return [tuple(p) for p in manager._positions], list(manager._times)


@pytest.fixture(autouse=True)
def _in_repo(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)  # SimulatorQueue's supervisor uses './models', as Revolve's
    warnings.simplefilter("ignore")  # spider's brain warnings are not ours


@pytest.fixture(scope="module")
def embedded() -> float:
    """Spider's fitness from the embedded evaluator, with the settings used here."""
    settings = SimulationSettings(
        world=SETTINGS.world,
        evaluation_time=EVALUATION_TIME,
        grace_time=0.0,
        controller_update_rate=SETTINGS.controller_update_rate,
        pose_update_frequency=SETTINGS.pose_update_frequency,
        z_start=SETTINGS.z_start,
        fitness="displacement_velocity",
    )
    value = evaluate((YAML / "spider.yaml").read_text(), settings).fitness
    assert value is not None and value > 0
    return value


def test_queue_gives_one_fitness_whatever_ran_before_and_the_embedded_one(embedded: float) -> None:
    runs: dict[str, tuple[list[tuple[float, ...]], list[float]]] = {}

    def recorded(manager: Any, bot: Any) -> float | None:
        runs[str(bot.id)] = samples(manager)
        return fitness.displacement_velocity(manager, bot)

    async def scenario() -> list[tuple[Any, Any]]:
        port = free_port()
        queue = SimulatorQueue(1, SETTINGS, port_start=port)
        await queue.start()
        try:
            # spider, without simulation_boundaries: the queue measures its bounding box
            results = [await queue.test_robot(None, robot("spider.yaml", "first"), CONF, recorded)]
            results.append(
                await queue.test_robot(None, robot("spider13.yaml", "other"), CONF, recorded)
            )
            # what a failed evaluation or another client could leave behind: a robot and a
            # box, a world that runs on with its clock far from zero
            stranger = await World.create(SETTINGS, world_address=("127.0.0.1", port))
            other = robot("spider9.yaml", "left_over")
            await stranger.insert_robot(other, drop_point(other))
            await stranger.insert_model(STRAY_BOX)
            await stranger.pause(False)
            await asyncio.sleep(0.05)
            results.append(
                await queue.test_robot(None, robot("spider.yaml", "again"), CONF, recorded)
            )
            await stranger.disconnect()
            return results
        finally:
            await queue.stop()

    (first, first_measures), (other, _), (again, again_measures) = asyncio.run(
        asyncio.wait_for(scenario(), 60)
    )
    assert other is not None and other != first
    assert len(runs["first"][0]) == 15
    assert runs["again"] == runs["first"]  # every sample, bit for bit
    assert again == first
    assert vars(again_measures) == vars(first_measures)
    assert first == embedded


def test_a_client_joining_mid_evaluation_moves_no_sample(
    paused_simulator: int, embedded: float
) -> None:
    """A watcher connects (asking for the same state frequency, as every World client does)
    in the middle of an evaluation that `step` drives: the fitness is the embedded one."""

    async def scenario() -> float | None:
        world = await World.create(SETTINGS, world_address=("127.0.0.1", paused_simulator))
        await world.reset(rall=True)
        bot = robot("spider.yaml", "watched")
        manager = await world.insert_robot(bot, drop_point(bot), EVALUATION_TIME)
        await world.request("step", data=111)
        watcher = await World.create(SETTINGS, world_address=("127.0.0.1", paused_simulator))
        await watcher.model_list()
        await watcher.world_sdf()
        await world.request("step", data=STEPS - 111)
        await watcher.disconnect()
        while not manager.dead:
            await asyncio.sleep(0.001)
        value = fitness.displacement_velocity(manager, bot)
        world.unregister_robot(manager)
        await world.disconnect()
        return value

    assert asyncio.run(asyncio.wait_for(scenario(), 30)) == embedded


def test_a_robot_inserted_when_the_clock_has_run_on_moves_the_same(
    paused_simulator: int, embedded: float
) -> None:
    """A manager script's evaluation: insert_robot into a world that ran another robot (then
    deleted it) and whose clock stands anywhere, resume, wait until the robot's life ends."""

    async def evaluate_here(world: World, name: str) -> tuple[float | None, Any, float]:
        bot = robot("spider.yaml", name)
        manager = await world.insert_robot(bot, drop_point(bot), EVALUATION_TIME)
        inserted = manager.starting_time
        await world.pause(False)
        while not manager.dead:
            await asyncio.sleep(0.002)
        await world.pause(True)
        world.unregister_robot(manager)
        return fitness.displacement_velocity(manager, bot), samples(manager), inserted

    async def scenario() -> tuple[Any, ...]:
        world = await World.create(SETTINGS, world_address=("127.0.0.1", paused_simulator))
        await world.pause(True)
        await world.reset(rall=True)
        pristine = await world.world_sdf()
        reference = await evaluate_here(world, "at_zero")
        # another robot runs for a while (wall-clock long: the clock stops anywhere), then goes
        other = robot("spider13.yaml", "before")
        manager = await world.insert_robot(other, drop_point(other))
        await world.pause(False)
        await asyncio.sleep(0.03)
        await world.pause(True)
        await world.delete_robot(manager)
        left = await world.world_sdf()
        late = await evaluate_here(world, "later")
        await world.disconnect()
        return pristine, left, reference, late

    pristine, left, reference, late = asyncio.run(asyncio.wait_for(scenario(), 30))
    assert left == pristine  # the deleted robot left nothing behind
    (value, (positions, times), inserted), (late_value, (late_positions, late_times), late_at) = (
        reference,
        late,
    )
    assert inserted == 0.0 and value == embedded
    assert late_at > 0.0
    assert late_positions == positions  # the same motion, bit for bit
    assert len(times) == len(late_times) == 15
    for t, late_t in zip(times, late_times, strict=True):  # states at the robot's own periods
        assert late_t - late_at == pytest.approx(t, abs=1e-9)
    assert late_value is not None and math.isclose(late_value, embedded, rel_tol=CLOCK_ROUNDING)
