"""Robots in the simulation: stable, on the ground, walking under their brains, reproducible."""

from __future__ import annotations

import warnings
from pathlib import Path

import mujoco
import numpy as np
import pytest
import yaml

from pyrevolve.errors import InstabilityWarning, RobotWarning
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.SDF.math import Vector3
from pyrevolve.simulation import World

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "experiments" / "examples" / "yaml"
PLANE = ROOT / "worlds" / "plane.world"
MODELS = ROOT / "models"


def load(name: str) -> RevolveBot:
    robot = RevolveBot()
    robot.load_file(EXAMPLES / name)
    return robot


def plane_world() -> World:
    return World(PLANE, model_path=[MODELS])


def lowest_point(world: World, model: str) -> float:
    """The lowest z of the model's collision boxes (corners), in the world."""
    m, d = world.model, world.data
    world.forward()
    lowest = np.inf
    for body in world.record(model).bodies.values():
        bid = m.body(body).id
        for g in range(m.body_geomadr[bid], m.body_geomadr[bid] + m.body_geomnum[bid]):
            if m.geom_type[g] != mujoco.mjtGeom.mjGEOM_BOX or m.geom_contype[g] == 0:
                continue
            half = m.geom_size[g]
            corners = (
                np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
                * half
            )
            z = (corners @ d.geom_xmat[g].reshape(3, 3).T + d.geom_xpos[g])[:, 2]
            lowest = min(lowest, z.min())
    return float(lowest)


@pytest.mark.parametrize("name", sorted(p.name for p in EXAMPLES.glob("*.yaml")))
def test_every_example_robot_simulates_ten_seconds_on_the_ground(name: str) -> None:
    robot = load(name)
    world = plane_world()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RobotWarning)
        world.insert_model(robot.to_sdf_model(Vector3(0, 0, 0.0)), name="robot")
        # place it just above the ground
        drop = 0.002 - lowest_point(world, "robot")
        world.delete_model("robot")
        world.insert_model(robot.to_sdf_model(Vector3(0, 0, drop)), name="robot")
    assert lowest_point(world, "robot") == pytest.approx(0.002, abs=1e-9)
    deepest = 0.0
    with warnings.catch_warnings():
        warnings.simplefilter("error", InstabilityWarning)
        warnings.simplefilter("ignore", RobotWarning)
        for _ in range(20):
            world.run_for(0.5)
            deepest = max([deepest] + [c.depth for c in world.contacts("robot")])
    assert world.stable
    assert deepest < 0.005  # parts rest on the ground, they do not sink into it
    assert lowest_point(world, "robot") > -0.005


def walk(robot: RevolveBot, seconds: float, world: World | None = None) -> tuple[World, np.ndarray]:
    world = world or plane_world()
    world.insert_model(robot.to_sdf_model(Vector3(0, 0, 0.05)))
    name = str(robot.id)
    path = []
    for _ in range(round(seconds * 5)):
        world.run_for(0.2)
        path.append(world.model_pose(name).position.to_array())
    return world, np.array(path)


def test_spider_walks_under_its_shipped_cpg() -> None:
    _, path = walk(load("spider.yaml"), 30.0)
    displacement = np.linalg.norm(path[-1, :2] - path[0, :2])
    # measured 0.6140 m (0.2 s to 30 s) on MuJoCo 4.1.0; 4.0.1's gait differs by < 1e-10 m.
    # ±15 % catches a gait that halves or doubles without flaking on rounding.
    assert displacement == pytest.approx(0.6140, rel=0.15)
    assert path[:, 2].max() < 0.2  # it walks; it does not jump


def test_a_robot_holding_fixed_angles_stays_where_it_is(tmp_path: Path) -> None:
    data = yaml.safe_load((EXAMPLES / "spider.yaml").read_text())
    data["brain"] = {"type": "fixed-angle", "angle": 0.2}
    (tmp_path / "fixed.yaml").write_text(yaml.safe_dump(data))
    robot = RevolveBot()
    robot.load_file(tmp_path / "fixed.yaml")
    world, path = walk(robot, 10.0)
    assert np.linalg.norm(path[-1, :2] - path[5, :2]) < 0.01
    plugin = world.plugins(str(robot.id))[0]
    q = [world.data.joint(m.joint).qpos[0] for m in plugin.motors]
    assert np.median(q) == pytest.approx(0.2, abs=0.05)


def test_the_same_robot_gives_bitwise_the_same_trajectory_twice() -> None:
    runs = [walk(load("spider.yaml"), 5.0)[1] for _ in range(2)]
    np.testing.assert_array_equal(runs[0], runs[1])


def test_neural_network_robot_moves_its_joints() -> None:
    world, _ = walk(load("phenotype_robot_61.yaml"), 3.0)
    plugin = world.plugins("robot_61")[0]
    q = np.array([world.data.joint(m.joint).qpos[0] for m in plugin.motors])
    assert np.abs(q).max() > 0.2
