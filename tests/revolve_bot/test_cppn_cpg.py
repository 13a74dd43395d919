"""The cppn-cpg brain: YAML and SDF, the CPPN's weights against hand computation, Revolve's
ODE, determinism, and Revolve's spider9 moving under it."""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import multineat
import numpy as np
import pytest
import yaml
from lxml import etree

from pyrevolve.revolve_bot import RevolveBot, RobotError
from pyrevolve.revolve_bot.brain import BrainCPPNCPG
from pyrevolve.revolve_bot.brain.base import RV_NS, Brain
from pyrevolve.revolve_bot.brain.cppn_cpg import (
    cppn_cpg_samples,
    load_genome,
    revolve_initial_genome,
)
from pyrevolve.revolve_bot.controllers import CPGBrain, RobotController
from pyrevolve.revolve_bot.cpg_topology import coupled_pairs
from pyrevolve.SDF.math import Vector3
from pyrevolve.simulation import World

ROOT = Path(__file__).resolve().parents[2]
SPIDER9 = ROOT / "experiments" / "examples" / "yaml" / "spider9.yaml"  # Revolve's, cppn-cpg
PLANE = ROOT / "worlds" / "plane.world"
MODELS = ROOT / "models"
RV = f"{{{RV_NS}}}"
LINKS = [0.31, -0.23, 0.7, 0.17, -0.53, 0.41, 0.9, 0.07]  # input i -> output


def spider9() -> RevolveBot:
    robot = RevolveBot()
    robot.load_file(SPIDER9)
    return robot


def perceptron(weights: list[float], a: float = 1.0) -> multineat.Genome:
    """Revolve's CPPN shape (8 inputs, the last the bias, one tanh output) with given links."""
    params = multineat.Parameters()
    params.MinActivationA = params.MaxActivationA = a
    genome = multineat.Genome(
        0, 8, 0, 1, False, multineat.ActivationFunction.TANH,
        multineat.ActivationFunction.TANH, 0, params, 0,
    )  # fmt: skip
    for link, weight in zip(genome.LinkGenes, weights, strict=True):
        assert link.ToNeuronID == 9  # inputs 1..8 -> output 9
        link.Weight = weight
    return genome


def with_genome(text: str | None) -> RevolveBot:
    data = yaml.safe_load(SPIDER9.read_text())
    if text is not None:
        data["brain"]["controller"]["cppn"] = text
    robot = RevolveBot()
    robot.load_yaml(yaml.safe_dump(data))
    return robot


# --- description -------------------------------------------------------------------------------
def test_spider9_reads_as_a_cppn_cpg_brain_with_its_parameters() -> None:
    brain = spider9().brain
    assert isinstance(brain, BrainCPPNCPG)
    assert brain.genome is None
    assert brain.parameter("signal_factor_all") == 4.0  # "4.0;" in the file
    assert brain.parameter("reset_neuron_random") is False
    assert brain.learner == {"type": "none"}


@pytest.mark.parametrize("genome", [None, "perceptron"])
def test_yaml_round_trip_keeps_the_brain_and_the_genome_text(genome: str | None) -> None:
    text = perceptron(LINKS).Serialize() if genome else None
    robot = with_genome(text)
    again = RevolveBot()
    again.load_yaml(robot.to_yaml())
    assert again.brain == robot.brain
    assert again.brain.genome == text  # type: ignore[union-attr]
    assert again.brain.to_yaml() == robot.brain.to_yaml()  # type: ignore[union-attr]
    assert ("cppn" in again.brain.to_yaml()["controller"]) is (text is not None)  # type: ignore[union-attr]
    assert again.brain.cpg_weights(again) == robot.brain.cpg_weights(robot)  # type: ignore[union-attr]


def test_a_bad_genome_is_an_error_naming_the_field() -> None:
    with pytest.raises(RobotError, match=r"brain\.controller\.cppn"):
        with_genome("not a genome")
    params = multineat.Parameters()
    three = multineat.Genome(
        0, 3, 0, 1, False, multineat.ActivationFunction.TANH,
        multineat.ActivationFunction.TANH, 0, params, 0,
    )  # fmt: skip
    with pytest.raises(RobotError, match="8 inputs"):
        with_genome(three.Serialize())


def test_sdf_has_revolves_controller_learner_and_genome() -> None:
    robot = with_genome(perceptron(LINKS).Serialize())
    learner = robot.brain.learner_element()  # type: ignore[union-attr]
    controller = robot.brain.controller_element(robot)  # type: ignore[union-attr]
    assert learner.get("type") == "offline"
    assert controller.get("type") == "cppn-cpg"
    assert controller.get("signal_factor_all") == "4.0"
    assert controller.get("weights") is None  # the CPPN gives them
    (genome,) = controller.findall(f"{RV}genome")
    assert genome.get("type") == "CPPN"
    assert genome.text == robot.brain.genome  # type: ignore[union-attr]
    # no genome in the file: the SDF carries the one Revolve would have started it with
    plain = spider9()
    text = plain.brain.controller_element(plain).find(f"{RV}genome").text  # type: ignore[union-attr]
    assert text == revolve_initial_genome(plain.id)
    sdf = etree.tostring(plain.to_sdf_model(Vector3(0, 0, 0)).plugins[0].element)
    assert sdf.count(b"<rv:genome") == 1


# --- the CPPN's weights --------------------------------------------------------------------------
def test_cppn_weights_match_the_perceptron_computed_by_hand() -> None:
    a = 3.025  # Revolve's output slope: (MinActivationA 0.05 + MaxActivationA 6.0) / 2
    genome = perceptron(LINKS, a)
    # motor order (2,0), (0,0), (1,1); grid order (0,0) (1,1) (2,0) = motors 1, 2, 0
    cells = [(2, 0), (0, 0), (1, 1)]

    def out(inputs: tuple[float, ...]) -> float:
        return math.tanh(a * sum(w * v for w, v in zip(LINKS, inputs, strict=True)))

    def hinge(c: tuple[int, int]) -> float:
        return out((c[0], c[1], 0, 1, c[0], c[1], 0, -1))

    def coupling(p: tuple[int, int], q: tuple[int, int]) -> float:  # p first in motor order
        return out((p[0], p[1], 0, 1, q[0], q[1], 0, 1))

    m0, m1, m2 = cells
    expected = [
        hinge(m1),
        hinge(m2),
        hinge(m0),
        coupling(m1, m2),  # grid pair (0, 1) = motors (1, 2): same order
        1 - coupling(m0, m1),  # grid pair (0, 2) = motors (1, 0): Revolve couples 0 -> 1
        1 - coupling(m0, m2),  # grid pair (1, 2) = motors (2, 0)
    ]
    assert cppn_cpg_samples(genome, cells) == pytest.approx(expected, abs=1e-12)
    assert len(set(np.round(expected, 9))) == 6  # the inputs all matter


def test_a_hidden_neuron_answers_with_the_previous_query_as_in_revolve() -> None:
    """Revolve activates the network once per query without flushing it, so the output
    is the hidden neuron's value from the query before (hinges in grid order first)."""
    params = multineat.Parameters()
    genome = multineat.Genome(
        0, 8, 1, 1, False, multineat.ActivationFunction.TANH,
        multineat.ActivationFunction.TANH, 1, params, 1,
    )  # fmt: skip
    to_hidden = [0.5, 0.3, 0.0, 0.2, -0.1, 0.4, 0.0, 0.6]
    for link, weight in zip(genome.LinkGenes, [*to_hidden, 1.5], strict=True):
        link.Weight = weight
    cells = [(1, 1), (0, 0)]  # motor order; grid order (0,0), (1,1); one coupled pair
    queries = [(0, 0, 0, 1, 0, 0, 0, -1), (1, 1, 0, 1, 1, 1, 0, -1), (1, 1, 0, 1, 0, 0, 0, 1)]
    hidden, outputs = 0.0, []
    for q in queries:
        outputs.append(math.tanh(1.5 * hidden))
        hidden = math.tanh(sum(w * v for w, v in zip(to_hidden, q, strict=True)))
    # the pair's first hinge in grid order, (0,0), is second in motor order: 1 − s
    expected = [outputs[0], outputs[1], 1 - outputs[2]]
    assert cppn_cpg_samples(genome, cells) == pytest.approx(expected, abs=1e-12)
    assert outputs[0] == 0.0 and outputs[1] != 0.0


def test_revolves_starting_genome_gives_every_weight_minus_range_ub() -> None:
    robot = spider9()
    genome = load_genome(revolve_initial_genome(robot.id))
    assert all(link.Weight == 0.0 for link in genome.LinkGenes)
    assert len(genome.LinkGenes) == 8
    assert pytest.approx(3.025) == genome.NeuronGenes[8].A
    _world, plugin = robot_world(robot)
    w = plugin.brain.jacobian  # type: ignore[attr-defined]
    # every oscillator's dB/dt = w·A and every coupling has |w| = range_ub = 1
    n = len(plugin.motors)
    assert [w[2 * k, 2 * k + 1] for k in range(n)] == [-1.0] * n
    assert sorted(set(np.abs(w[w != 0]).round(12))) == [1.0]


def revolve_ode(coordinates: list[tuple[int, int]], samples: dict, range_ub: float) -> np.ndarray:
    """dx/dt = Mᵀx of Revolve's DifferentialCPG (brains/controller/DifferentialCPG.cpp):
    neurons A0 B0 A1 B1 … in motor order, M[A][B] = w, M[B][A] = −w for each hinge,
    M[Ap][Aq] = c, M[Aq][Ap] = −c for each coupling, p before q in motor order."""
    n = len(coordinates)
    m = np.zeros((2 * n, 2 * n))
    for k in range(n):
        w = samples[("hinge", k)] * 2 * range_ub - range_ub
        m[2 * k, 2 * k + 1], m[2 * k + 1, 2 * k] = w, -w
    for p in range(n):
        for q in range(p + 1, n):
            (x1, y1), (x2, y2) = coordinates[p], coordinates[q]
            if abs(x1 - x2) + abs(y1 - y2) == 2:
                c = samples[("pair", p, q)] * 2 * range_ub - range_ub
                m[2 * p, 2 * q], m[2 * q, 2 * p] = c, -c
    return m.T


def test_the_cpg_runs_revolves_equations_for_the_cppns_weights() -> None:
    genome = perceptron(LINKS, 3.025)
    robot = with_genome(genome.Serialize())
    world, plugin = robot_world(robot)
    brain = plugin.brain
    assert isinstance(brain, CPGBrain)
    config = plugin_config(world, robot)
    cells = [
        tuple(int(v) for v in el.get("coordinates").split(";"))
        for el in config.iter(f"{RV}servomotor")
    ]
    net = multineat.NeuralNetwork()
    genome.BuildPhenotype(net)

    def query(inputs: tuple[int, ...]) -> float:  # the perceptron has no state
        net.Input([float(v) for v in inputs])
        net.Activate()
        return net.Output()[0]

    samples: dict = {}
    for k, (x, y) in enumerate(cells):
        samples[("hinge", k)] = query((x, y, 0, 1, x, y, 0, -1))
        for q in range(k + 1, len(cells)):
            (x2, y2) = cells[q]
            samples[("pair", k, q)] = query((x, y, 0, 1, x2, y2, 0, 1))
    expected = revolve_ode(cells, samples, 1.0)
    # CPGBrain's state: [B, A] per hinge in grid order; motor m sits at grid position k
    n = len(cells)
    index = np.empty(2 * n, dtype=int)
    for m, k in enumerate(brain._motor_to_cpg):
        index[2 * m], index[2 * m + 1] = 2 * k + 1, 2 * k  # A_m, B_m
    ours = brain.jacobian[np.ix_(index, index)]
    np.testing.assert_allclose(ours, expected, atol=1e-12)
    assert np.count_nonzero(expected) == 2 * n + 2 * 10  # spider9: 8 hinges, 10 couplings
    flipped = sum(brain.order[a] > brain.order[b] for a, b in coupled_pairs(cells))
    assert flipped > 0  # the motor-order / grid-order sign matters on this body


def test_the_same_robot_gets_the_same_weights_every_time() -> None:
    first, second = spider9(), spider9()
    assert revolve_initial_genome(first.id) == revolve_initial_genome(second.id)
    assert first.brain.cpg_weights(first) == second.brain.cpg_weights(second)  # type: ignore[union-attr]
    jacobians = [robot_world(r)[1].brain.jacobian for r in (first, second)]  # type: ignore[attr-defined]
    np.testing.assert_array_equal(*jacobians)
    # and the runtime's weights are the description's
    brain = robot_world(first)[1].brain
    rebuilt = CPGBrain(
        [m.substrate_coordinates for m in _hinges(first)],
        first.brain.cpg_weights(first),  # type: ignore[union-attr]
    )
    np.testing.assert_array_equal(brain.jacobian, rebuilt.jacobian)  # type: ignore[attr-defined]
    np.testing.assert_array_equal(brain._motor_to_cpg, rebuilt._motor_to_cpg)  # type: ignore[attr-defined]


def _hinges(robot: RevolveBot) -> list:
    from pyrevolve.revolve_bot import ActiveHingeModule

    robot.update_substrate()
    return [m for m in robot.body.walk() if isinstance(m, ActiveHingeModule)]


# --- in the simulation ---------------------------------------------------------------------------
def robot_world(robot: RevolveBot, world: World | None = None) -> tuple[World, RobotController]:
    world = world or World(PLANE, model_path=[MODELS])
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no "no controller" warning
        world.insert_model(robot.to_sdf_model(Vector3(0, 0, 0.05)))
    (plugin,) = world.plugins(str(robot.id))
    assert isinstance(plugin, RobotController)
    return world, plugin


def plugin_config(world: World, robot: RevolveBot) -> etree._Element:
    plugin = world.record(str(robot.id)).model.plugins[0]
    return plugin.element.find(f"{RV}robot_config")


def test_spider9_moves_under_revolves_starting_cppn() -> None:
    robot = spider9()
    world, plugin = robot_world(robot)
    name = str(robot.id)
    path, angles = [], []
    for _ in range(100):  # 20 s
        world.run_for(0.2)
        path.append(world.model_pose(name).position.to_array())
        angles.append([world.data.joint(m.joint).qpos[0] for m in plugin.motors])
    path, angles = np.array(path), np.array(angles)
    travelled = np.linalg.norm(path[:, :2] - path[0, :2], axis=1)
    # measured on MuJoCo 3.x: 0.031 m after 20 s, 0.040 m at most; held still it is 1e-15
    assert travelled.max() > 0.02
    assert travelled[-1] > 0.01
    swing = angles.max(axis=0) - angles.min(axis=0)
    assert swing.min() > 0.5  # rad: every motor swings (measured 0.86 to 1.40)
    assert path[:, 2].max() < 0.2


def test_brain_registry_knows_cppn_cpg() -> None:
    assert Brain.REGISTRY["cppn-cpg"] is BrainCPPNCPG
