"""A new body's world, built the fast way (the lean compile path for flat models, the
experiment's world extended by the robot, a template world that forks set up), is the world
the general way builds: the robot's SDF object model added to the SDF world and everything
compiled by the general compiler. Every array of the compiled model is compared bitwise, for
every distinct body in Revolve's robot files (/work/shared/robots/revolve is
experiments/examples/yaml), Revolve's other robot YAMLs and Revolve2's bodies."""

from __future__ import annotations

import json
import warnings
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from pyrevolve.experiment import evaluation
from pyrevolve.experiment.evaluation import ROBOT_MODEL, SimulationSettings, evaluation_world
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.revolve_bot.analyzer import analyze
from pyrevolve.revolve_bot.yaml_format import body_to_yaml
from pyrevolve.SDF import elements as E
from pyrevolve.SDF import parse_string
from pyrevolve.SDF.math import Vector3
from pyrevolve.simulation import compiler
from pyrevolve.simulation import world as world_module
from pyrevolve.simulation.terrains import TerrainSpec, ground_height, with_terrain
from pyrevolve.simulation.world import World

ROOT = Path(__file__).resolve().parents[2]
CORPORA = (
    ROOT / "experiments" / "examples" / "yaml",
    ROOT / "tests" / "data" / "revolve_yamls",
    ROOT / "robots",
)
SETTINGS = SimulationSettings(
    world=str(ROOT / "worlds" / "plane.world"), model_path=(str(ROOT / "models"),)
)


@pytest.fixture(scope="module")
def bodies() -> list[RevolveBot]:
    """One robot of every distinct body in the robot files."""
    found: dict[str, RevolveBot] = {}
    for corpus in CORPORA:
        for path in sorted(corpus.rglob("*.yaml")):
            robot = RevolveBot()
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                robot.load_file(path)
            found.setdefault(json.dumps(body_to_yaml(robot.body), sort_keys=True), robot)
    assert len(found) >= 60
    return list(found.values())


def flattened(value: Any, prefix: str = "", out: dict[str, Any] | None = None) -> dict[str, Any]:
    """Every array (its dtype, shape and bytes) and number of a MuJoCo struct, by name."""
    out = {} if out is None else out
    for name in dir(value):
        if name.startswith("_"):
            continue
        try:
            item = getattr(value, name)
        except Exception:  # a field this MuJoCo does not fill for the model
            continue
        key = f"{prefix}{name}"
        if isinstance(item, np.ndarray):
            out[key] = (item.dtype.str, item.shape, item.tobytes())
        elif isinstance(item, float):
            out[key] = item.hex()
        elif isinstance(item, int | str | bytes):
            out[key] = item
        elif type(item).__module__.startswith("mujoco") and not callable(item):
            flattened(item, f"{key}.", out)
    return out


def assert_same(got: Any, expected: Any, what: str) -> None:
    a, b = flattened(got), flattened(expected)
    assert a.keys() == b.keys(), what
    # (a data's timers are how long its stages took, not state)
    different = sorted(k for k in a if a[k] != b[k] and not k.startswith("timer."))
    assert not different, f"{what}: {different}"


def general_world(robot: RevolveBot, settings: SimulationSettings, visuals: bool) -> World:
    """The body's world as evaluations built it before: the robot's SDF model (visuals taken
    out, unless wanted) in the world file's world, all of it compiled by the general
    compiler."""
    analysis = analyze(robot)
    box = analysis.bounding_box
    z = settings.z_start - float(box.min.z)
    z += ground_height(settings.terrain, box.min.x, box.max.x, box.min.y, box.max.y)
    model = replace(robot.to_sdf_model(Vector3(0.0, 0.0, z)), name=ROBOT_MODEL)
    if not visuals:
        model = replace(model, links=tuple(replace(link, visuals=()) for link in model.links))
    sdf_world = with_terrain(
        evaluation._parsed_world(settings.world, settings.model_path), settings.terrain
    )
    original = world_module.add_model_fast
    world_module.add_model_fast = compiler.add_model  # type: ignore[assignment]
    try:
        return World(
            replace(sdf_world, models=(*sdf_world.models, model)),
            model_path=settings.model_path,
            timestep=settings.timestep,
        )
    finally:
        world_module.add_model_fast = original


def check(robot: RevolveBot, settings: SimulationSettings, *, visuals: bool) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        analysis, fast, plugin = evaluation_world(robot, settings, visuals=visuals, template=True)
        assert fast is not None and plugin is not None, analysis
        expected = general_world(robot, settings, visuals)
        assert_same(fast.model, expected.model, f"{robot.id}: model")
        assert fast.record(ROBOT_MODEL) == expected.record(ROBOT_MODEL)
        fork = fast.fork(share_model=True)  # a template's fork sets up its own state
        assert_same(fork.data, expected.data, f"{robot.id}: initial state")


def test_every_body_gets_the_general_ways_world_array_for_array(bodies: list[RevolveBot]) -> None:
    for k, robot in enumerate(bodies):
        robot.self_collide = k % 4 != 1  # a quarter without self-collision (excludes)
        check(robot, SETTINGS, visuals=k % 3 == 2)  # a third with visuals (replays)


def test_a_terrain_and_another_step_build_the_same_world_the_fast_way(
    bodies: list[RevolveBot],
) -> None:
    terrain = TerrainSpec(type="tilted", size=(2.0, 2.0))
    settings = replace(SETTINGS, timestep=0.001, terrain=terrain)
    for robot in bodies[:3]:
        check(robot, settings, visuals=False)


def test_a_template_world_steps_as_the_world_it_stands_for() -> None:
    robot = RevolveBot()
    robot.load_file(CORPORA[0] / "spider.yaml")
    _, template, _ = evaluation_world(robot, SETTINGS, template=True)
    _, built, _ = evaluation_world(robot, SETTINGS)
    assert template is not None and built is not None
    fork = template.fork()
    spare = template.fork(share_model=True)
    spare.run_for(0.5)
    again = template.fork(share_model=True, data=spare.data)  # a used data, set up again
    for world in (template, fork, again, built):
        world.run_for(1.0)  # the template starts its controller at its first step
    for world in (fork, again, template):
        np.testing.assert_array_equal(world.data.qpos, built.data.qpos)
        np.testing.assert_array_equal(world.data.ctrl, built.data.ctrl)
    assert len(template.plugins(ROBOT_MODEL)) == 1  # its controller, started at its first step


BALL = """<sdf version="1.7"><model name="ball"><pose>-0.5 0 1 0 0 0</pose>
  <link name="link"><inertial><mass>0.5</mass><inertia><ixx>0.002</ixx><iyy>0.002</iyy>
  <izz>0.002</izz></inertia></inertial>
  <collision name="c"><geometry><sphere><radius>0.1</radius></sphere></geometry></collision>
  </link></model></sdf>"""


def test_an_extended_world_is_the_world_file_with_the_model_in_it() -> None:
    ball = parse_string(BALL).models[0]  # not flat, and placed relative to another model:
    ball = replace(ball, pose=E.FramedPose(-0.5, 0.0, 1.0, yaw=0.3, relative_to="tol_ground"))
    sdf_world = evaluation._parsed_world(SETTINGS.world, SETTINGS.model_path)
    base = World(sdf_world, model_path=SETTINGS.model_path)
    extended = base.extended(ball)
    whole = World(
        replace(sdf_world, models=(*sdf_world.models, ball)), model_path=SETTINGS.model_path
    )
    assert_same(extended.model, whole.model, "model")
    assert_same(extended.data, whole.data, "state")
    assert extended.model_names() == whole.model_names() == ["tol_ground", "ball"]
    assert base.model_names() == ["tol_ground"]  # the world extended is left as it was
    with pytest.raises(world_module.SimulationError, match="'ball' is already in the world"):
        extended.extended(ball)


def test_forks_share_the_spec_until_one_of_them_changes_it() -> None:
    world = World()
    fork = world.fork()
    assert fork._spec is world._spec  # nothing copied for a fork that only runs
    fork.insert_model(parse_string(BALL).models[0])
    assert fork._spec is not world._spec and world.model_names() == ["ground_plane"]
    other = world.fork()
    world.delete_model("ground_plane")  # the original copies before it changes
    assert other.model_names() == ["ground_plane"] and other.spec.body("ground_plane::link")
