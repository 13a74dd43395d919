"""Revolve2's 22 standard bodies (``modular_robots_v1``) as Revolve YAMLs, robots/revolve2/.

Checked against what Revolve2 1.2.4 itself computes for them (robots/revolve2/bodies.json,
written by the generator that read the package; SOURCES.md): the module and hinge counts,
every module's grid position and every hinge's joint axis. Then each body compiles in a
`World` as evaluations place robots and walks with its CPG.
"""

from __future__ import annotations

import json
from functools import cache
from pathlib import Path

import mujoco
import numpy as np
import pytest

from pyrevolve.experiment.evaluation import ROBOT_MODEL, SimulationSettings, evaluation_world
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.revolve_bot.cpg_topology import cpg_topology
from pyrevolve.revolve_bot.modules import (
    SLOT_LETTERS,
    ActiveHingeModule,
    BrickModule,
    RevolveModule,
)
from pyrevolve.SDF.math import Vector3

ROOT = Path(__file__).resolve().parents[2]
BODIES = ROOT / "robots" / "revolve2"
INDEX = json.loads((BODIES / "bodies.json").read_text())["bodies"]
NAMES = sorted(INDEX)
SETTINGS = SimulationSettings(
    world=str(ROOT / "worlds" / "plane.world"), model_path=(str(ROOT / "models"),)
)
WALK_SECONDS = 10.0  # 0.1 s of wall time each at plane.world's 5 ms step
MIN_DISPLACEMENT = 0.03  # m; the slowest body (blokky) made 0.074 m when its weights were picked


@cache
def robot(name: str) -> RevolveBot:
    bot = RevolveBot()
    bot.load_file(BODIES / f"{name}.yaml")
    return bot


def hinge_chains(bot: RevolveBot) -> dict[str, str]:
    """Hinge id -> the slot chain Revolve names the hinge's joint by."""
    out = {}

    def visit(module: RevolveModule, chain: str) -> None:
        if isinstance(module, ActiveHingeModule):
            out[module.id] = chain
        for slot, child in module.iter_children():
            visit(child, chain + SLOT_LETTERS[slot])

    visit(bot.body, "")
    return out


def to_revolve_frame(v: list[int]) -> np.ndarray:
    """Revolve2's robot frame (x front, y left) turned onto Revolve's (y front, -x left)."""
    x, y, z = v
    return np.array([-y, x, z], dtype=float)


def test_the_22_bodies_are_there() -> None:
    assert len(NAMES) == 22
    assert sorted(p.stem for p in BODIES.glob("*.yaml")) == NAMES
    for name in NAMES:
        assert robot(name).id == f"{name}_v1"


@pytest.mark.parametrize("name", NAMES)
def test_counts_are_revolve2s(name: str) -> None:
    bot, record = robot(name), INDEX[name]
    modules = list(bot.body.walk())
    assert bot.size() == record["modules"]
    assert len(bot.hinges()) == record["active_hinges"]
    assert sum(isinstance(m, BrickModule) for m in modules) == record["bricks"]
    hinges, pairs = cpg_topology(bot)
    assert bot.brain is not None
    assert len(bot.brain.weights) == len(hinges) + len(pairs) == record["cpg_weights"]


@pytest.mark.parametrize("name", NAMES)
def test_grid_positions_are_revolve2s(name: str) -> None:
    """RevolveBot's substrate cell (x front, y towards slot 2) of every module is Revolve2's
    ``Body.grid_position`` (x front, y left; every body is flat, z = 0) with y negated."""
    bot = robot(name)
    cells = bot.update_substrate(raise_for_intersections=True)
    grid = INDEX[name]["revolve2_grid"]
    assert len(cells) == len(grid)
    for module in bot.body.walk():
        x, y, z = grid[module.id]
        assert z == 0
        assert module.substrate_coordinates == (x, -y), module.id


@pytest.mark.parametrize("name", NAMES)
def test_each_compiles_and_walks_with_its_cpg(name: str) -> None:
    """Compiled as evaluations build robots (no intersecting parts), then driven by its CPG:
    the hinges turn about Revolve2's axes, the core travels and stays upright and stable."""
    bot = robot(name)
    analysis, world, _ = evaluation_world(bot, SETTINGS)
    assert world is not None, f"{analysis.intersections} intersecting parts"
    with world:
        world.forward()
        record = world.record(ROBOT_MODEL)
        axes = INDEX[name]["revolve2_hinge_axes"]
        chains = hinge_chains(bot)
        assert sorted(chains) == sorted(axes)
        for hinge_id, chain in chains.items():
            (joint,) = record.joints[f"component_{chain}_ActiveHinge__joint"]
            jid = mujoco.mj_name2id(world.model, mujoco.mjtObj.mjOBJ_JOINT, joint)
            assert world.data.xaxis[jid] == pytest.approx(
                to_revolve_frame(axes[hinge_id]), abs=1e-9
            )
        start = world.model_pose(ROBOT_MODEL).position
        world.run_for(WALK_SECONDS)
        pose = world.model_pose(ROBOT_MODEL)
        assert world.stable, world.instabilities
    moved = float(np.hypot(pose.position.x - start.x, pose.position.y - start.y))
    assert moved > MIN_DISPLACEMENT
    assert pose.rotation.rotate(Vector3(0, 0, 1)).z > 0.5  # not flipped over
    assert pose.position.z < 0.2  # on the ground
