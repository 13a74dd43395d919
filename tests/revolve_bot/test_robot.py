"""RevolveBot: loading every example robot, YAML/SDF round trips, geometry and bad input."""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import mujoco
import numpy as np
import pytest
import yaml

from pyrevolve.errors import RobotWarning
from pyrevolve.revolve_bot import (
    ActiveHingeModule,
    Brain,
    BrainCPG,
    RevolveBot,
    RobotError,
    UnsupportedBrain,
)
from pyrevolve.revolve_bot.cpg_topology import cpg_topology
from pyrevolve.SDF import parse_string
from pyrevolve.SDF.math import Vector3
from pyrevolve.simulation import World

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "experiments" / "examples" / "yaml"
ROBOTS = sorted(p.name for p in EXAMPLES.glob("*.yaml"))

# What each file implies: (modules incl. core, hinges, CPG weights or None)
EXPECTED = {
    "Double_link.yaml": (5, 2, 3),
    "IMCspider.yaml": (17, 8, 18),
    "Single_link.yaml": (3, 1, 1),
    "babyA.yaml": (16, 8, None),
    "babyB.yaml": (21, 10, None),
    "babyC.yaml": (32, 16, None),
    "gecko.yaml": (13, 6, None),
    "gecko12.yaml": (23, 11, None),
    "gecko7.yaml": (13, 6, None),
    "phenotype_robot_61.yaml": (11, 7, None),
    "robot_5.yaml": (7, 2, None),
    "simple_robot.yaml": (9, 4, None),
    "snake.yaml": (9, 4, None),
    "spider.yaml": (17, 8, 18),
    "spider13.yaml": (25, 12, None),
    "spider17.yaml": (33, 16, None),
    "spider9-cpg.yaml": (17, 8, 18),
    "spider9.yaml": (17, 8, None),
    "spider_cpg_bo.yaml": (17, 8, 18),
}


def load(name: str) -> RevolveBot:
    robot = RevolveBot()
    robot.load_file(EXAMPLES / name)
    return robot


def robot_from(text: str) -> RevolveBot:
    robot = RevolveBot(_id="test_robot")
    robot.load_yaml(text)
    return robot


def test_all_nineteen_example_robots_are_shipped() -> None:
    assert set(ROBOTS) == set(EXPECTED)


@pytest.mark.parametrize("name", ROBOTS)
def test_example_robot_loads_with_the_counts_its_file_implies(name: str) -> None:
    robot = load(name)
    modules, hinges, weights = EXPECTED[name]
    assert robot.size() == modules
    assert len(robot.hinges()) == hinges
    if weights is not None:
        assert isinstance(robot.brain, BrainCPG)
        assert len(robot.brain.weights) == weights
        order, pairs = cpg_topology(robot)
        assert len(order) + len(pairs) == weights


@pytest.mark.parametrize("name", ROBOTS)
def test_yaml_round_trip_gives_the_same_robot(name: str, tmp_path: Path) -> None:
    robot = load(name)
    robot.save_file(tmp_path / "again.yaml", conf_type="yaml")
    again = RevolveBot()
    again.load_file(tmp_path / "again.yaml")
    assert again == robot
    assert again.to_yaml() == robot.to_yaml()


@pytest.mark.parametrize("name", ROBOTS)
def test_robot_sdf_reparses_to_the_same_object_model(name: str, tmp_path: Path) -> None:
    robot = load(name)
    robot.save_file(tmp_path / "robot.sdf", conf_type="sdf")
    text = (tmp_path / "robot.sdf").read_text()
    parsed = parse_string(text).models[0]
    assert parsed == robot.to_sdf_model(Vector3(0, 0, 0.25))
    assert parsed.link("Core").sensors[0].name == "core-imu_sensor"
    plugin = parsed.plugins[0]
    assert (plugin.name, plugin.filename) == ("robot_controller", "libRobotControlPlugin.so")


def test_spider_sdf_has_revolves_names_limits_and_plugin() -> None:
    model = load("spider.yaml").to_sdf_model()
    links = [link.name for link in model.links]
    assert links[0] == "Core" and len(links) == 9
    assert "S_Leg" in links and "SNN_Leg" in links
    joint = model.joint("component_SNN_ActiveHinge__joint")
    assert (joint.type, joint.parent, joint.child) == ("revolute", "S_Leg", "SNN_Leg")
    assert joint.axis.lower == pytest.approx(-math.pi / 4) and joint.axis.upper == pytest.approx(
        math.pi / 4
    )
    assert joint.axis.effort == pytest.approx(0.17658) and joint.axis.velocity == pytest.approx(
        5.235988
    )
    config = model.plugins[0].element[0]
    rv = "{https://github.com/ci-group/revolve}"
    assert config.tag == f"{rv}robot_config"
    assert float(config.findtext(f"{rv}update_rate")) == 8.0
    servos = config.findall(f".//{rv}servomotor")
    assert len(servos) == 8
    coordinates = sorted(tuple(int(c) for c in s.get("coordinates").split(";")) for s in servos)
    assert coordinates == sorted(
        [(1, 0), (-1, 0), (3, 0), (-3, 0), (0, 1), (0, -1), (0, 3), (0, -3)]
    )
    assert config.find(f".//{rv}controller").get("type") == "cpg"


def test_spider_total_mass_is_the_sum_of_its_modules() -> None:
    robot = load("spider.yaml")
    world = World()
    world.insert_model(robot.to_sdf_model())
    expected = 0.090 + 8 * (0.0017 + 0.009) + 8 * 0.0102
    assert world.total_mass("example_spider") == pytest.approx(expected, abs=1e-12)


CHAIN = """
id: chain
body:
  id: core
  type: Core
  children:
    1:
      id: hinge
      type: ActiveHinge
      orientation: {orientation}
      children:
        1:
          id: brick1
          type: FixedBrick
          children:
            1: {{id: brick2, type: FixedBrick}}
    0: {{id: direct, type: FixedBrick}}
"""


def compiled_chain(orientation: float) -> World:
    world = World()
    robot = robot_from(CHAIN.format(orientation=orientation))
    world.insert_model(robot.to_sdf_model(Vector3(0, 0, 1)))
    world.forward()
    return world


def test_distances_along_a_straight_chain_hold_in_the_compiled_model() -> None:
    world = compiled_chain(0)
    m, d = world.model, world.data
    core = d.body("chain::Core").xpos
    anchor = d.xanchor[m.joint("chain::component_N_ActiveHinge__joint").id]

    def geom(name: str) -> np.ndarray:
        return d.geom_xpos[m.geom(name).id]

    assert np.linalg.norm(anchor - core) == pytest.approx(0.06015, abs=1e-9)
    brick1 = geom("chain::N_Leg::component_NN_FixedBrick__box_collision")
    brick2 = geom("chain::N_Leg::component_NNN_FixedBrick__box_collision")
    assert np.linalg.norm(brick1 - core) == pytest.approx(0.102275, abs=1e-9)
    assert np.linalg.norm(brick2 - brick1) == pytest.approx(0.038, abs=1e-9)
    direct = geom("chain::Core::component_S_FixedBrick__box_collision")
    assert np.linalg.norm(direct - core) == pytest.approx(0.0635, abs=1e-9)
    frame = geom("chain::Core::component_N_ActiveHinge__frame_collision")
    assert np.linalg.norm(frame - core) == pytest.approx(0.0555, abs=1e-9)


@pytest.mark.parametrize(
    ("orientation", "vertical"), [(0, False), (90, True), (-90, True), (180, False)]
)
def test_joint_axes_follow_the_orientation_rule(orientation: float, vertical: bool) -> None:
    world = compiled_chain(orientation)
    m, d = world.model, world.data
    jid = m.joint("chain::component_N_ActiveHinge__joint").id
    axis = d.xaxis[jid]
    chain_direction = d.xanchor[jid] - d.body("chain::Core").xpos
    chain_direction /= np.linalg.norm(chain_direction)
    assert abs(axis @ chain_direction) < 1e-9  # always across the chain
    if vertical:  # 90: the limb swings sideways
        assert abs(abs(axis[2]) - 1) < 1e-9
    else:  # 0: the limb bends up and down
        assert abs(axis[2]) < 1e-9


def test_link_inertials_are_the_exact_sum_of_their_boxes() -> None:
    model = robot_from(CHAIN.format(orientation=0)).to_sdf_model()
    core = model.link("Core")
    # core box + the direct brick + the hinge frame, all fixed to the core link
    assert core.inertial.mass == pytest.approx(0.090 + 0.0102 + 0.0017)
    com_y = (0.0102 * -0.0635 + 0.0017 * 0.0555) / core.inertial.mass
    assert core.inertial.pose.y == pytest.approx(com_y, abs=1e-12)
    ixx_core = 0.090 / 12 * (0.089**2 + 0.045**2)
    assert core.inertial.inertia.ixx > ixx_core  # the offset parts add to it
    leg = model.link("N_Leg")
    assert leg.inertial.mass == pytest.approx(0.009 + 2 * 0.0102)


def test_substrate_coordinates_follow_the_slot_rule() -> None:
    robot = load("spider.yaml")
    cells = robot.update_substrate()
    assert robot.body.substrate_coordinates == (0, 0)
    hinges = {m.id: m.substrate_coordinates for m in robot.hinges()}
    assert hinges["Leg00Joint"] == (-1, 0)  # slot 0: south
    assert hinges["Leg10Joint"] == (1, 0)  # slot 1: north
    assert len(cells) == 17  # no two modules share a cell


def test_robot_without_id_is_named_after_its_file() -> None:
    assert load("snake.yaml").id == "snake"


@pytest.mark.parametrize(
    ("body", "message"),
    [
        (
            "{id: c, type: Core, children: {1: {id: x, type: Wheel}}}",
            r"body\.children\.1 \(module 'x'\): unknown module type 'Wheel'",
        ),
        (
            "{id: c, type: Core, children: {5: {id: b, type: FixedBrick}}}",
            r"module 'c'\): CoreComponent has no slot 5",
        ),
        (
            "{id: c, type: Core, children: {1: {id: h, type: ActiveHinge, children: "
            "{0: {id: a, type: FixedBrick}, 1: {id: b, type: FixedBrick}}}}}",
            r"body\.children\.1 \(module 'h'\): ActiveHinge has no slot 0",
        ),
        (
            "{id: c, type: Core, children: {1: {id: c, type: FixedBrick}}}",
            r"module 'c'\): duplicate module id, also used at body",
        ),
        (
            "{id: c, type: Core, children: {1: {id: b, type: FixedBrick, orientation: abc}}}",
            r"module 'b'\)\.orientation: expected a number, got 'abc'",
        ),
        (
            "{id: c, type: Core, params: {red: x, green: 0, blue: 0}}",
            r"module 'c'\)\.params\.red: expected a number",
        ),
        ("{id: b, type: FixedBrick}", "the root module must be a Core"),
        ("{type: Core}", "module without an id"),
    ],
)
def test_bad_bodies_give_a_clear_error_naming_the_module(body: str, message: str) -> None:
    with pytest.raises(RobotError, match=message):
        robot_from(f"id: r\nbody: {body}\n")


def test_wrong_number_of_cpg_weights_is_an_error(tmp_path: Path) -> None:
    data = yaml.safe_load((EXAMPLES / "spider.yaml").read_text())
    data["brain"]["controller"]["weights"] = data["brain"]["controller"]["weights"][:-1]
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(
        RobotError,
        match=r"bad\.yaml: .*weights: 17 weights, .*8 hinges and 10 coupled pairs need 18",
    ):
        RevolveBot().load_file(path)


def test_malformed_yaml_reports_the_line() -> None:
    with pytest.raises(RobotError, match=r"line \d+, column \d+: malformed YAML"):
        robot_from("id: r\nbody: {id: c, type: Core\n")


def test_unknown_keys_warn() -> None:
    with pytest.warns(RobotWarning, match="unknown key 'colour'"):
        robot_from("id: r\nbody: {id: c, type: Core, colour: red}\n")


def test_unsupported_brain_types_load_and_keep_their_section() -> None:
    robot = load("spider13.yaml")
    robot._brain = Brain.from_yaml({"type": "cpg-target", "controller": {"target": [1, 0]}})
    assert isinstance(robot.brain, UnsupportedBrain) and robot.brain.kind == "cpg-target"
    saved = yaml.safe_load(robot.to_yaml())["brain"]
    assert saved == {"type": "cpg-target", "controller": {"target": [1, 0]}}


def test_semicolon_values_are_read_as_what_they_spell() -> None:
    brain = load("spider.yaml").brain
    assert brain.parameter("reset_neuron_random") is False
    assert brain.parameter("init_neuron_state") == pytest.approx(0.707)


def test_old_neural_network_format_generates_its_neurons() -> None:
    robot = load("simple_robot.yaml")
    neurons = robot.brain.resolved_neurons(robot)
    assert neurons["Hip1-out-0"]["part_id"] == "Hip1"
    assert neurons["Hip1-out-0"]["type"] == "Oscillator"
    assert neurons["Hip1-out-0"]["params"]["period"] == pytest.approx(0.8)


def test_hinge_constants_match_revolve() -> None:
    assert pytest.approx(math.pi / 4) == ActiveHingeModule.LIMIT
    assert ActiveHingeModule.EFFORT == 0.17658


def test_no_warnings_for_a_clean_robot() -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        robot = load("spider.yaml")
        World().insert_model(robot.to_sdf_model())


def test_mujoco_sees_the_velocity_servos() -> None:
    world = World()
    world.insert_model(load("spider.yaml").to_sdf_model())
    m = world.model
    assert m.nu == 8
    for i in range(m.nu):
        assert m.actuator_forcerange[i].tolist() == pytest.approx([-0.17658, 0.17658])
        assert m.actuator_trntype[i] == mujoco.mjtTrn.mjTRN_JOINT


def test_one_body_layout_serves_the_analyzer_and_any_number_of_models() -> None:
    from pyrevolve.revolve_bot.analyzer import analyze
    from pyrevolve.revolve_bot.sdf_builder import BodyLayout

    robot = load("babyC.yaml")
    layout = BodyLayout(robot)
    assert analyze(robot, layout=layout) == analyze(robot)
    fresh = robot.to_sdf_model(Vector3(0, 0, 0.1))
    assert robot.to_sdf_model(Vector3(0, 0, 0.1), layout=layout) == fresh
    assert robot.to_sdf_model(Vector3(0, 0, 0.1), layout=layout) == fresh  # and again
    with pytest.raises(ValueError, match="another robot"):
        load("spider.yaml").to_sdf_model(layout=layout)
