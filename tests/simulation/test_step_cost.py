"""The per-step cost on the CPU (issue 13, item 5): the solver options that lower it, and the
check that they leave gaits as they were.

bench/step_profile.py is the full version (the phase profile, the speed-up, and the gait check
with 20 weight sets per robot over 29 s). The gait check here keeps the 20 weight sets and the
thresholds but evaluates 9 s after the 1 s settle (about 6 s of CPU in all).
"""

from __future__ import annotations

import copy
from pathlib import Path

import mujoco
import numpy as np
import pytest

from pyrevolve.experiment.evaluation import ROBOT_MODEL, SimulationSettings, _body_world
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.revolve_bot.brain import BrainCPG
from pyrevolve.revolve_bot.cpg_topology import cpg_topology
from pyrevolve.revolve_bot.sdf_builder import plugin_with_brain
from pyrevolve.SDF.math import Vector3
from pyrevolve.simulation import World
from pyrevolve.simulation.compiler import COLD_START_TIMESTEP, new_spec

ROOT = Path(__file__).resolve().parents[2]
YAML = ROOT / "experiments" / "examples" / "yaml"
SETTINGS = SimulationSettings(
    world=str(ROOT / "worlds" / "plane.world"), model_path=(str(ROOT / "models"),)
)
WARMSTART = mujoco.mjtDisableBit.mjDSBL_WARMSTART
ISLAND = mujoco.mjtDisableBit.mjDSBL_ISLAND


def before(opt: mujoco.MjOption) -> None:
    """The settings before: warm-started solver, constraint islands on."""
    opt.disableflags &= ~(WARMSTART | ISLAND)


def robot(name: str) -> RevolveBot:
    """A robot of the examples; one without a brain gets a CPG with spider's parameters."""
    bot = RevolveBot()
    bot.load_file(YAML / f"{name}.yaml")
    if not isinstance(bot.brain, BrainCPG):
        spider = RevolveBot()
        spider.load_file(YAML / "spider.yaml")
        assert isinstance(spider.brain, BrainCPG)
        hinges, pairs = cpg_topology(bot)
        bot._brain = BrainCPG(
            controller=dict(spider.brain.controller), weights=[0.5] * (len(hinges) + len(pairs))
        )
    return bot


def evaluation_world(bot: RevolveBot, old: bool = False) -> World:
    """The world `evaluate` steps (a fork of the body's world), with the old settings if asked."""
    body = _body_world(bot, SETTINGS)
    assert body.world is not None and body.plugin is not None
    world = body.world.fork(plugins={ROBOT_MODEL: [plugin_with_brain(body.plugin, bot)]})
    if old:
        before(world.model.opt)
    return world


def walking_spider() -> tuple[World, mujoco.MjData, list[np.ndarray]]:
    """Spider's evaluation world after a 1 s settle, and the controls its CPG sets in 2 s."""
    world = evaluation_world(robot("spider"))
    world.run_for(1.0)
    start = mujoco.MjData(world.model)
    mujoco.mj_copyData(start, world.model, world.data)
    controls: list[np.ndarray] = []
    world.add_callback(lambda w: controls.append(w.data.ctrl.copy()), 0.125)
    world.run_for(2.0)
    return world, start, controls


def replay(
    model: mujoco.MjModel, start: mujoco.MjData, controls: list[np.ndarray]
) -> tuple[mujoco.MjData, int]:
    """Bare mj_step over the recorded controls: the final data and the Newton iterations."""
    data = mujoco.MjData(model)
    mujoco.mj_copyData(data, model, start)
    iterations = 0
    for ctrl in controls:
        for _ in range(25):  # 125 ms ticks of 5 ms steps
            mujoco.mj_step(model, data)
            iterations += int(data.solver_niter[0])
        data.ctrl[:] = ctrl
    return data, iterations


def test_the_solver_starts_cold_at_coarse_steps_only() -> None:
    assert COLD_START_TIMESTEP < 0.005  # plane.world's step
    for timestep, cold in ((0.001, False), (0.004, False), (0.005, True), (0.01, True)):
        flags = new_spec(timestep=timestep).option.disableflags
        assert bool(flags & WARMSTART) == cold, timestep
    world = evaluation_world(robot("spider"))
    assert world.model.opt.disableflags & WARMSTART


def test_island_discovery_is_off_with_one_kinematic_tree_only() -> None:
    world = World(ROOT / "worlds" / "plane.world", model_path=[ROOT / "models"])
    spider = robot("spider")
    world.insert_model(spider.to_sdf_model(Vector3(0, 0, 0.05)), name="one")
    assert world.model.ntree == 1
    assert world.model.opt.disableflags & ISLAND
    assert world.fork().model.opt.disableflags & ISLAND
    world.insert_model(spider.to_sdf_model(Vector3(1, 0, 0.05)), name="two")  # recompiles
    assert world.model.ntree == 2
    assert not world.model.opt.disableflags & ISLAND
    world.delete_model("two")
    assert world.model.opt.disableflags & ISLAND


def test_islands_off_simulates_one_tree_bitwise_the_same() -> None:
    world, start, controls = walking_spider()
    with_islands = copy.copy(world.model)
    with_islands.opt.disableflags &= ~int(ISLAND)
    ours, _ = replay(world.model, start, controls)
    theirs, _ = replay(with_islands, start, controls)
    assert ours.ncon > 0
    assert np.array_equal(ours.qpos, theirs.qpos)
    assert np.array_equal(ours.qvel, theirs.qvel)


def test_the_cold_start_takes_fewer_newton_iterations_in_a_walk() -> None:
    """The solver's work, counted (deterministic), is what the speed-up comes from."""
    world, start, controls = walking_spider()
    old = copy.copy(world.model)
    before(old.opt)
    _, cold = replay(world.model, start, controls)
    _, warm = replay(old, start, controls)
    assert cold < 0.9 * warm, (cold, warm)


def displacement(bot: RevolveBot, weights: list[float], old: bool, seconds: float) -> float:
    assert isinstance(bot.brain, BrainCPG)
    bot.brain.weights = list(weights)
    world = evaluation_world(bot, old)
    world.run_for(1.0)
    start = world.model_pose(ROBOT_MODEL).position
    world.run_for(seconds)
    return (world.model_pose(ROBOT_MODEL).position - start).norm()


@pytest.mark.parametrize("name", ["spider", "gecko", "babyA"])
def test_gaits_are_unchanged(name: str) -> None:
    """Over 20 random CPG weight sets the displacements correlate >= 0.98 with the old
    settings' and their median |relative change| is under 5 % (shortened: see the module).

    Measured (mujoco 4.1.0): r 0.9986 / 0.9991 / 0.9919 and median change 0.85 / 0.00 /
    4.63 % for spider / gecko / babyA. babyA is at the check's noise floor: over 29 s its
    displacements move 5 % (r 0.988) when it merely starts 1 µm higher (bench/RESULTS.md)."""
    bot = robot(name)
    assert isinstance(bot.brain, BrainCPG)
    rng = np.random.default_rng(2026)
    sets = [rng.uniform(0, 1, len(bot.brain.weights)).tolist() for _ in range(20)]
    old = np.array([displacement(bot, w, True, 9.0) for w in sets])
    new = np.array([displacement(bot, w, False, 9.0) for w in sets])
    assert np.median(old) > 0.02  # they walk
    r = np.corrcoef(new, old)[0, 1]
    change = float(np.median(np.abs(new - old) / old))
    assert r >= 0.98, r
    assert change < 0.05, change
