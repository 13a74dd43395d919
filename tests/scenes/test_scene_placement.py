"""Companions placed at random without overlap, by the online arena's birth-clinic rule: clear
of the evaluated robot, the objects and each other; the same seed the same scene."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from pyrevolve.experiment import evaluation
from pyrevolve.experiment.evaluation import SimulationSettings, evaluate, evaluation_world
from pyrevolve.genotype.random_streams import rng_for
from pyrevolve.online.rules import clinic_spot
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.revolve_bot.analyzer import analyze
from pyrevolve.scenes import Footprint, companions_of, parse_scene, scene_members
from pyrevolve.scenes.objects import object_footprints
from pyrevolve.scenes.placement import place_companions

ROOT = Path(__file__).resolve().parents[2]
WORLD = str(ROOT / "worlds" / "plane.world")
YAML = ROOT / "experiments" / "examples" / "yaml"
SPIDER, GECKO = str(YAML / "spider.yaml"), str(YAML / "gecko.yaml")
CROWD = {
    "companions": {"from": [SPIDER, GECKO, SPIDER, GECKO, SPIDER], "area": 2.0, "clearance": 0.1},
    "objects": [
        {"model": "ball", "pose": [0.5, 0.0, 0.1], "radius": 0.1},
        {"model": "model://wood_cube_10cm", "pose": [-0.4, 0.3, 0.0, 0, 0, 0.7]},
    ],
}


def _robot(path: str) -> RevolveBot:
    robot = RevolveBot()
    robot.load_file(path)
    return robot


def layout(scene: dict, seed: int) -> list[tuple[str, float, float]]:
    spec = parse_scene(scene)
    members = scene_members(
        spec,
        companions_of(spec),
        analyze(_robot(SPIDER)).bounding_box,
        seed=seed,
        z_start=0.03,
        model_path=[str(ROOT / "models")],
    )
    return [(m.name, m.model.pose.x, m.model.pose.y) for m in members if m.kind == "robot"]


def test_random_companions_keep_clear_of_everything_and_the_seed_fixes_them() -> None:
    spec = parse_scene(CROWD)
    placed = layout(CROWD, seed=4)
    assert [name for name, *_ in placed] == [f"companion_{n}" for n in range(1, 6)]
    boxes = [analyze(_robot(p)).bounding_box for p in (SPIDER, *spec.companions.files)]
    prints = [Footprint(b.min.x, b.max.x, b.min.y, b.max.y) for b in boxes]
    here = [prints[0]] + [f.shifted(x, y) for f, (_, x, y) in zip(prints[1:], placed, strict=True)]
    objects = list(object_footprints(spec.objects, (str(ROOT / "models"),)))
    assert len(objects) == 2  # the ball's and the (rotated) cube's
    ball = objects[0]
    assert (ball.x0, ball.x1, ball.y0, ball.y1) == pytest.approx((0.4, 0.6, -0.1, 0.1))
    cube = objects[1]  # 0.1 m turned 0.7 rad: sin + cos of it, times 0.1, across
    assert cube.x1 - cube.x0 == pytest.approx(0.1 * (0.6442 + 0.7648), abs=1e-3)
    everything = here + objects
    for i, a in enumerate(everything):
        for b in everything[i + 1 :]:
            assert a.apart(b, 0.1)  # the clearance, along x or y
    for _, x, y in placed:
        assert x * x + y * y <= 1.0  # within the 2 m disc
    assert layout(CROWD, seed=4) == placed  # the same seed, the same scene
    assert layout(CROWD, seed=5) != placed


def test_random_placement_is_the_birth_clinic_rule_on_footprints() -> None:
    spec = parse_scene({"companions": {"from": [SPIDER, SPIDER], "area": 3.0}})
    box = Footprint(-0.2, 0.2, -0.2, 0.2)
    spots = place_companions(spec.companions, [box, box], [box], rng_for(7, "scene"))
    rng = rng_for(7, "scene")  # the same draws, as the area-uniform birth clinic makes them

    def clear_of(*others: Footprint):
        return lambda x, y: all(box.shifted(x, y).apart(o, 0.05) for o in others)

    first = clinic_spot(rng, clear_of(box), clinic_diameter=3.0, tries=100, area_uniform=True)
    then = box.shifted(first.x, first.y)
    second = clinic_spot(
        rng, clear_of(box, then), clinic_diameter=3.0, tries=100, area_uniform=True
    )
    assert spots == [(first.x, first.y), (second.x, second.y)]
    assert first.clear and second.clear


def test_a_crowded_area_fails_the_evaluation_with_one_line() -> None:
    crowded = parse_scene({"companions": {"from": [SPIDER] * 6, "area": 0.8}})
    settings = SimulationSettings(world=WORLD, evaluation_time=0.2, scene=crowded)
    result = evaluate(Path(SPIDER).read_text(), settings)
    assert result.status == "failed" and result.fitness is None
    assert result.message.startswith("scene: companion ")
    assert "no spot clear of the other robots and objects in 100 draws within 0.8 m across" in (
        result.message
    )


def test_companions_stand_on_the_ground_as_the_evaluated_robot_does() -> None:
    scene = parse_scene(
        {"companions": {"from": [GECKO, SPIDER], "placement": [[1, 0], [0, 1, 0.2]]}}
    )
    settings = SimulationSettings(world=WORLD, scene=scene)
    _, world, _ = evaluation_world(_robot(SPIDER), settings)
    expected = (("companion_1", GECKO, 0.03, 1, 0), ("companion_2", SPIDER, 0.2, 0, 1))
    for name, path, lift, x, y in expected:
        box = analyze(_robot(path)).bounding_box
        pose = world.model_pose(name).position
        assert (pose.x, pose.y, pose.z + box.min.z) == pytest.approx((x, y, lift), abs=1e-9)
    evaluation._body_worlds.clear()
    again = replace(settings, seed=1)  # set positions: the seed plays no part
    _, other, _ = evaluation_world(_robot(SPIDER), again)
    assert other.model_pose("companion_2").position == world.model_pose("companion_2").position
    other.close()
    world.close()
