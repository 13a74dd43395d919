"""The brains against their equations, the servos against Revolve's motor rule, the sensors."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from lxml import etree

from pyrevolve.errors import RobotWarning
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.revolve_bot.brain.base import RV_NS, Brain
from pyrevolve.revolve_bot.controllers import (
    CPGBrain,
    NeuralNetworkBrain,
    RobotController,
    oscillator,
)
from pyrevolve.revolve_bot.controllers.bo_cpg import BayesianCPGBrain
from pyrevolve.revolve_bot.cpg_topology import coupled_pairs, cpg_topology
from pyrevolve.SDF import elements as E
from pyrevolve.SDF.math import Vector3
from pyrevolve.simulation import World

EXAMPLES = Path(__file__).resolve().parents[2] / "experiments" / "examples" / "yaml"


def load(name: str) -> RevolveBot:
    robot = RevolveBot()
    robot.load_file(EXAMPLES / name)
    return robot


@pytest.mark.parametrize("sample", [0.9, 0.2, 0.5001])
def test_uncoupled_cpg_is_the_harmonic_oscillator(sample: float) -> None:
    init = 0.707
    brain = CPGBrain([(0, 0)], [sample], range_ub=1.0, init_neuron_state=init)
    w = 2 * sample - 1  # [0, 1] → [−1, 1]
    h = 0.125
    a0, b0 = init, -init
    for k in range(1, 81):
        brain.update(np.zeros(0), k * h, h)
        t = k * h
        # dA/dt = −w·B, dB/dt = w·A  ⇒  (A, B) rotates by w·t
        a = a0 * math.cos(w * t) - b0 * math.sin(w * t)
        b = a0 * math.sin(w * t) + b0 * math.cos(w * t)
        assert brain.state[1] == pytest.approx(a, abs=2e-5)
        assert brain.state[0] == pytest.approx(b, abs=2e-5)


def test_cpg_frequency_is_the_weight() -> None:
    brain = CPGBrain([(0, 0)], [1.0], range_ub=2.0)  # w = 2 rad/s
    a = []
    for k in range(1, 400):
        brain.update(np.zeros(0), k * 0.01, 0.01)
        a.append(brain.state[1])
    crossings = np.flatnonzero(np.diff(np.sign(a)) != 0)
    period = 2 * np.diff(crossings).mean() * 0.01
    assert period == pytest.approx(2 * math.pi / 2.0, rel=0.01)


def test_cpg_output_is_revolves_squashed_signal() -> None:
    brain = CPGBrain([(0, 0)], [0.75], signal_factor_all=2.0, abs_output_bound=1.0)
    out = brain.update(np.zeros(0), 0.125, 0.125)[0]
    x = brain.state[1]
    assert out == pytest.approx(2.0 * (2 / (1 + 2.718 ** (-2 * x)) - 1))


def test_spider_has_the_ten_coupled_pairs_of_the_grid_rule() -> None:
    robot = load("spider.yaml")
    hinges, pairs = cpg_topology(robot)
    coordinates = [h.substrate_coordinates for h in hinges]
    assert coordinates == sorted(coordinates)
    assert len(pairs) == 10
    expected = [
        (i, j)
        for i in range(8)
        for j in range(i + 1, 8)
        if abs(coordinates[i][0] - coordinates[j][0]) + abs(coordinates[i][1] - coordinates[j][1])
        == 2
    ]
    assert pairs == expected
    # the inner diagonal neighbours and the hinge-brick-hinge lines are coupled, adjacent ones not
    assert coupled_pairs([(0, 0), (1, 0)]) == []
    assert coupled_pairs([(1, 0), (0, 1)]) == [(0, 1)]
    assert coupled_pairs([(0, 1), (0, 3)]) == [(0, 1)]


def test_coupling_weights_enter_the_ode_as_revolve_assigns_them() -> None:
    brain = CPGBrain([(0, 1), (1, 0)], [0.5, 0.5, 1.0], range_ub=1.0)  # self w = 0, pair w = 1
    j = brain.jacobian
    # order: (0,1) then (1,0); state [B0, A0, B1, A1]; pair (l1=0, l2=1)
    assert j[3, 1] == 1.0  # dA_l2/dt += w·A_l1
    assert j[1, 3] == -1.0  # dA_l1/dt −= w·A_l2
    assert j[1, 0] == 0.0 and j[0, 1] == 0.0


def test_oscillator_neuron_matches_its_formula() -> None:
    brain = NeuralNetworkBrain.from_element(
        controller(
            '<rv:neuron layer="output" id="o" part_id="h" type="Oscillator">'
            "<rv:period>2.0</rv:period><rv:phase_offset>0.25</rv:phase_offset><rv:amplitude>0.6</rv:amplitude></rv:neuron>"
        ),
        [],
        ["h"],
    )
    for t in (0.0, 0.3, 1.1, 2.7):
        expected = 0.5 - 0.3 + 0.6 * (math.sin(math.pi * (t - 0.5)) + 1) / 2
        assert brain.update(np.zeros(0), t, 0.125)[0] == pytest.approx(expected)
        assert oscillator(t, 2.0, 0.25, 0.6) == pytest.approx(expected)


def controller(body: str) -> etree._Element:
    return etree.fromstring(f'<rv:controller xmlns:rv="{RV_NS}" type="ann">{body}</rv:controller>')


def test_simple_and_sigmoid_network_computes_its_formula() -> None:
    brain = NeuralNetworkBrain.from_element(
        controller(
            '<rv:neuron layer="input" id="i1" part_id="s" type="Input"/>'
            '<rv:neuron layer="input" id="i2" part_id="s" type="Input"/>'
            '<rv:neuron layer="output" id="simple" part_id="h1" type="Simple">'
            "<rv:bias>0.1</rv:bias><rv:gain>2.0</rv:gain></rv:neuron>"
            '<rv:neuron layer="output" id="sig" part_id="h2" type="Sigmoid"><rv:bias>-0.2</rv:bias>'
            "<rv:gain>3.0</rv:gain></rv:neuron>"
            '<rv:neural_connection src="i1" dst="simple" weight="0.5"/>'
            '<rv:neural_connection src="i2" dst="simple" weight="-1.5"/>'
            '<rv:neural_connection src="i1" dst="sig" weight="0.8"/>'
        ),
        ["s", "s"],
        ["h1", "h2"],
    )
    x1, x2 = 0.4, 0.3
    out = brain.update(np.array([x1, x2]), 0.0, 0.125)
    assert out[0] == pytest.approx(2.0 * (0.5 * x1 - 1.5 * x2 - 0.1))
    assert out[1] == pytest.approx(1 / (1 + math.exp(-3.0 * (0.8 * x1 + 0.2))))


def robot_world(
    name: str, z: float = 0.1, world: World | None = None
) -> tuple[World, RobotController]:
    robot = load(name)
    world = world or World()
    world.insert_model(robot.to_sdf_model(Vector3(0, 0, z)))
    (plugin,) = world.plugins(str(robot.id))
    assert isinstance(plugin, RobotController)
    return world, plugin


def test_brain_updates_at_eight_hertz_of_simulated_time() -> None:
    world, plugin = robot_world("spider.yaml")
    calls = []
    original = plugin.update
    plugin.update = lambda w: (calls.append(w.time), original(w))  # type: ignore[method-assign]
    world._callbacks[-1].fn = plugin.update  # the registered callback is the bound method
    world.run_for(1.0)
    assert len(calls) == 8
    assert np.diff(calls) == pytest.approx([0.125] * 7)


def test_position_motor_maps_outputs_onto_the_joint_range() -> None:
    world, plugin = robot_world("Single_link.yaml")
    data = world.data
    joint = plugin.motors[0].joint
    data.joint(joint).qpos[0] = 0.0
    for output, target in (
        (0.0, -math.pi / 4),
        (-3.0, -math.pi / 4),
        (0.5, 0.0),
        (1.0, math.pi / 4),
    ):
        plugin.apply(np.array([output]))
        expected = np.clip(0.9 * (target - 0.0), -1, 1)
        assert data.ctrl[0] == pytest.approx(expected, abs=1e-4)


def test_servo_reaches_its_target_at_the_commanded_speed() -> None:
    weightless = World(E.World(name="space", gravity=Vector3(0, 0, 0)))
    world, plugin = robot_world("Single_link.yaml", z=1.0, world=weightless)
    plugin.brain.update = lambda *_: np.array([0.99999])  # type: ignore[method-assign]
    joint = world.data.joint(plugin.motors[0].joint)
    samples = []
    for _ in range(32):
        world.run_for(0.125)
        samples.append(joint.qpos[0])
        assert abs(world.data.actuator_force[0]) <= 0.17658 + 1e-9
    # between ticks the velocity target is held: clamp(0.9·(π/4 − q), ±1) rad/s
    assert samples[1] - samples[0] == pytest.approx(0.9 * (math.pi / 4) * 0.125, rel=0.03)
    assert np.abs(np.diff(samples)).max() <= 0.125 * 1.0 + 1e-3  # never faster than 1 rad/s
    # each tick removes 0.9·0.125 of the remaining error
    assert samples[-1] == pytest.approx(math.pi / 4 * (1 - 0.8875**31), abs=0.01)


def test_imu_reads_gravity_at_rest_and_no_rotation() -> None:
    world, plugin = robot_world("snake.yaml", z=0.05)  # no brain: it lies still
    world.run_for(2.0)
    values = plugin.read_sensors()
    imu = values[:6]
    assert np.linalg.norm(imu[:3]) == pytest.approx(9.8, rel=0.02)
    assert np.abs(imu[3:]).max() < 0.05


def test_touch_sensors_report_contact() -> None:
    world, plugin = robot_world("robot_5.yaml", z=0.05)
    world.run_for(2.0)
    kinds = [s.kind for s in plugin.sensors]
    assert kinds == ["imu", "contact", "contact"]
    touch = plugin.read_sensors()[6:]
    assert set(touch.tolist()) <= {0.0, 1.0}
    assert touch.max() == 1.0  # the brick sensors lie on the ground


def test_unsupported_brain_warns_once_and_holds_position() -> None:
    robot = load("spider13.yaml")
    robot._brain = Brain.from_yaml({"type": "cpg-target"})  # Revolve's, with no controller here
    world = World()
    with pytest.warns(RobotWarning, match="brain type 'cpg-target' has no controller"):
        world.insert_model(robot.to_sdf_model(Vector3(0, 0, 0.05)))
    (plugin,) = world.plugins(str(robot.id))
    world.run_for(2.0)
    assert (plugin.last_outputs == 0.5).all()  # every target is the straight position
    q = np.array([world.data.joint(m.joint).qpos[0] for m in plugin.motors])
    # the servos push back towards 0 (the legs sag a little: the torque is limited)
    assert np.abs(q).max() < 0.3
    assert (np.sign(world.data.ctrl[np.abs(q) > 0.01]) == -np.sign(q[np.abs(q) > 0.01])).all()


def test_a_cpg_with_a_bo_learner_learns_its_weights() -> None:
    # Revolve's BrainFactory makes learner "bo" + controller "cpg" the bo-cpg brain
    with pytest.warns(RobotWarning, match="weights in the robot file are not used"):
        _world, plugin = robot_world("spider_cpg_bo.yaml")
    assert isinstance(plugin.brain, BayesianCPGBrain)


def test_a_fork_with_another_brain_runs_as_a_world_built_for_that_brain() -> None:
    from pyrevolve.revolve_bot.sdf_builder import plugin_with_brain

    first, second = load("spider.yaml"), load("spider.yaml")
    rng = np.random.default_rng(5)
    second.brain.weights = rng.uniform(0, 1, len(second.brain.weights)).tolist()
    template = World()
    template.insert_model(first.to_sdf_model(Vector3(0, 0, 0.05)), name="spider")
    own = second.to_sdf_model(Vector3(0, 0, 0.05))
    assert plugin_with_brain(template.record("spider").model.plugins[0], second) == own.plugins[0]
    built = World()
    built.insert_model(own, name="spider")
    fork = template.fork(plugins={"spider": [own.plugins[0]]})
    assert fork.plugins("spider")[0].brain.jacobian.tolist() != (
        template.plugins("spider")[0].brain.jacobian.tolist()
    )
    for world in (fork, built, template):
        world.run_for(3.0)
    np.testing.assert_array_equal(fork.data.qpos, built.data.qpos)
    assert not np.array_equal(fork.data.qpos, template.data.qpos)


def test_a_cpg_yaml_without_parameters_gets_revolves_controller_defaults() -> None:
    """Revolve's Gazebo plugin fails on a missing attribute; its own robot controller
    (cpprevolve/revolve/raspberry/RaspController.cpp) uses these values, and so do we."""
    from pyrevolve.revolve_bot.brain.cpg import BrainCPG

    brain = BrainCPG.parse({"type": "cpg", "controller": {"weights": [0.5]}}, "brain")
    assert {
        name: brain.parameter(name)
        for name in ("signal_factor_all", "signal_factor_mid", "signal_factor_left_right")
    } == {"signal_factor_all": 1.0, "signal_factor_mid": 2.5, "signal_factor_left_right": 2.5}
    assert (brain.parameter("init_neuron_state"), brain.parameter("range_ub")) == (0.707, 1.0)
    assert brain.parameter("abs_output_bound") == 1.0
