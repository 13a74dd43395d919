"""Scenes simulated: a dropped ball falls as the integrator says and lands at its radius, a
robot's leg pushes a ball it hits, and every robot of a scene is scored on its own motion."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import pytest

from pyrevolve.experiment import evaluation
from pyrevolve.experiment.evaluation import SimulationSettings, evaluate, evaluation_world
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.scenes import parse_scene

ROOT = Path(__file__).resolve().parents[2]
WORLD = str(ROOT / "worlds" / "plane.world")
YAML = ROOT / "experiments" / "examples" / "yaml"
SPIDER, GECKO = str(YAML / "spider.yaml"), str(YAML / "gecko.yaml")


def settings(scene: dict, **values: object) -> SimulationSettings:
    return SimulationSettings(world=WORLD, scene=parse_scene(scene), **values)


def test_a_dropped_ball_falls_by_the_step_rule_and_lands_at_its_radius() -> None:
    robot = RevolveBot()
    robot.load_file(SPIDER)
    ball = {"model": "ball", "pose": [2.0, 0.0, 1.0], "radius": 0.08, "mass": 0.2}
    _, world, _ = evaluation_world(robot, settings({"objects": [ball]}))
    dt, g = world.model.opt.timestep, -world.model.opt.gravity[2]
    for n in (10, 20, 30):  # free fall: v += g·dt, then z += v·dt, each step
        world.step(10)
        z = world.model_pose("ball").position.z
        assert z == pytest.approx(1.0 - g * dt * dt * n * (n + 1) / 2, abs=1e-12)
    world.run_for(1.5)
    rest = world.model_pose("ball").position
    assert (rest.x, rest.y) == (2.0, 0.0)  # straight down, then still
    assert rest.z == pytest.approx(0.08, abs=1e-3)  # on the plane, sunk < 1 mm (soft contact)
    assert world.total_mass("ball") == pytest.approx(0.2)
    world.close()


def test_a_ball_the_robot_hits_moves_and_one_out_of_reach_does_not() -> None:
    text = Path(SPIDER).read_text()
    moved = {}
    for x in (0.25, 0.3):  # the spider's legs reach x = 0.2; the ball's radius is 0.05
        ball = {"model": "ball", "pose": [x, 0.0, 0.05], "radius": 0.05, "mass": 0.05}
        result = evaluate(text, settings({"objects": [ball]}, evaluation_time=2.0))
        assert result.status == "ok"
        (row,) = [r for r in result.scene if r.kind == "object"]
        assert row.start == (x, 0.0, 0.05)
        moved[x] = math.hypot(row.end[0] - x, row.end[1])
    assert moved[0.25] > 0.02  # pushed by a leg
    assert moved[0.3] == 0.0  # at rest where it landed


def test_each_robot_of_a_scene_is_scored_on_its_own_motion() -> None:
    scene = {
        "companions": {"from": [SPIDER, GECKO], "placement": [[2.0, 0.0], [0.0, -2.0]]},
        "objects": [{"model": "ball", "pose": [-1.0, 0.0, 0.1]}],
    }
    spec = settings(scene, evaluation_time=1.0, fitness="displacement")
    text = Path(SPIDER).read_text()
    result = evaluate(text, spec)
    assert result.status == "ok"
    assert [(r.slot, r.name, r.kind, r.source) for r in result.scene] == [
        (0, "robot", "robot", "evaluated"),
        (1, "companion_1", "robot", SPIDER),
        (2, "companion_2", "robot", GECKO),
        (3, "ball", "object", "ball"),
    ]
    for row in result.scene[:3]:  # displacement: from the window's first sample to its last
        shift = row.behaviour["displacement"]
        assert row.fitness == math.hypot(shift["x"], shift["y"])
        assert row.behaviour["contacts"] > 0
    me, twin, gecko = result.scene[:3]
    assert me.fitness == result.fitness and me.end == result.final_position
    assert twin.start[:2] == (2.0, 0.0) and gecko.start[:2] == (0.0, -2.0)
    assert twin.fitness == pytest.approx(me.fitness, abs=1e-9)  # the same robot, far apart
    assert gecko.fitness < me.fitness / 100  # a gecko without a brain stays put
    again = evaluate(text, spec)  # forked from the cached scene world
    evaluation._body_worlds.clear()
    fresh = evaluate(text, spec)  # built afresh
    assert again.scene == result.scene == fresh.scene  # bit for bit
    alone = evaluate(text, replace(spec, scene=None))
    assert alone.scene == [] and alone.fitness == pytest.approx(me.fitness, rel=1e-6)
