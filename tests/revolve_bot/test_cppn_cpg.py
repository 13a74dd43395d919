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
from pyrevolve.revolve_bot.controllers.cppn_cpg import cppn_cpg_brain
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
    assert plugin.brain.output_neuron == "B"  # type: ignore[attr-defined]
    w = plugin.brain.jacobian  # type: ignore[attr-defined]
    # every oscillator's dB/dt = w·A and every coupling has |w| = range_ub = 1
    n = len(plugin.motors)
    assert [w[2 * k, 2 * k + 1] for k in range(n)] == [-1.0] * n
    assert sorted(set(np.abs(w[w != 0]).round(12))) == [1.0]


def revolve_samples(genome: multineat.Genome, cells: list[tuple[int, ...]]) -> dict:
    """The samples of the CPPN constructor of Revolve's refactored DifferentialCPG
    (brains/controller/DifferentialCPG.cpp on development), as {("hinge", k): s,
    ("pair", p, q): s} in motor indices: ``motor_coordinates`` (x, y, z) -> motor and
    ``connections`` (8-tuple) -> pair are std::maps, so the hinges are queried in (x, y, z)
    order, then the connections in 8-tuple order, one Input + Activate each on one network;
    a connection is keyed by the hinge that comes first in motor order (z = 0: our SDF)."""
    xyz = [(*c, 0)[:3] for c in cells]
    motor_coordinates = {c: k for k, c in enumerate(xyz)}
    connections: dict[tuple[int, ...], tuple[int, int]] = {}
    for p, (x, y, z) in enumerate(xyz):
        for q, (nx, ny, nz) in enumerate(xyz):
            if abs(x - nx) + abs(y - ny) == 2 and not (
                {(x, y, z, 1, nx, ny, nz, 1), (nx, ny, nz, 1, x, y, z, 1)} & connections.keys()
            ):
                connections[(x, y, z, 1, nx, ny, nz, 1)] = (p, q)
    net = multineat.NeuralNetwork()
    genome.BuildPhenotype(net)

    def query(inputs: tuple[int, ...]) -> float:
        net.Input([float(v) for v in inputs])
        net.Activate()
        return net.Output()[0]

    samples = {("hinge", motor_coordinates[c]): query((*c, 1, *c, -1)) for c in sorted(xyz)}
    samples.update({("pair", *connections[key]): query(key) for key in sorted(connections)})
    return samples


def revolve_ode(coordinates: list[tuple[int, ...]], samples: dict, range_ub: float) -> np.ndarray:
    """The ``ode_matrix`` M of Revolve's refactored DifferentialCPG (``set_ode_matrix``):
    neurons A0 B0 A1 B1 … (its std::vector, in motor order), M[A][B] = w, M[B][A] = −w for
    each hinge, M[Ap][Aq] = c, M[Aq][Ap] = −c for each coupling, p before q in motor order.
    Its ODE is dxdt[i] = Σⱼ x[j]·M[j][i]: dx/dt = Mᵀx."""
    n = len(coordinates)
    m = np.zeros((2 * n, 2 * n))
    for k in range(n):
        w = samples[("hinge", k)] * 2 * range_ub - range_ub
        m[2 * k, 2 * k + 1], m[2 * k + 1, 2 * k] = w, -w
    for p in range(n):
        for q in range(p + 1, n):
            (x1, y1), (x2, y2) = coordinates[p][:2], coordinates[q][:2]
            if abs(x1 - x2) + abs(y1 - y2) == 2:
                c = samples[("pair", p, q)] * 2 * range_ub - range_ub
                m[2 * p, 2 * q], m[2 * q, 2 * p] = c, -c
    return m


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
    expected = revolve_ode(cells, revolve_samples(genome, cells), 1.0).T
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


# --- which neuron drives a motor: B for cppn-cpg (development), A for cpg (master) ----------
# Both C++ CPGs write output[j] for the neurons at odd positions (`i % 2 == 1`) of their
# neuron list; the lists differ. The goldens below build each list and matrix as its C++ does,
# step them as boost::odeint's runge_kutta4 does (stage by stage, element-wise products) and
# compare the motor outputs with a tolerance: CPGBrain takes the same RK4 step as one matrix
# P = Σ (hJ)ᵏ/k! (and a flipped coupling as 1 − s), so its sums run in another order.
CELLS = [(1, 1), (0, 0), (2, 0)]  # motor order; grid order: motors 1, 0, 2; all three coupled
CPG_PARAMETERS = {
    "range_ub": 1.5,
    "init_neuron_state": 0.5,
    "signal_factor_all": 1.2,
    "signal_factor_mid": 2.0,
    "signal_factor_left_right": 0.7,
    "abs_output_bound": 0.8,
}
PERIOD = 0.125  # s: the brain's 8 Hz


def odeint_rk4(m: np.ndarray, x: np.ndarray, dt: float) -> np.ndarray:
    """One ``runge_kutta4::do_step`` on Revolve's system dxdt[i] = Σⱼ x[j]·ode_matrix[j][i]."""

    def f(v: np.ndarray) -> np.ndarray:
        return (v[:, None] * m).sum(axis=0)

    k1 = f(x)
    k2 = f(x + dt / 2 * k1)
    k3 = f(x + dt / 2 * k2)
    k4 = f(x + dt * k3)
    return x + dt / 6 * k1 + dt / 3 * k2 + dt / 3 * k3 + dt / 6 * k4


def revolve_outputs(
    m: np.ndarray, neurons: list[tuple[int, int, int]], frame: bool, ticks: int, odd: bool = True
) -> np.ndarray:
    """Revolve's outputs over ``ticks`` updates: ``neurons`` are (x, y, w) in the C++ list's
    order, w = +1 for A (starts at +init) and −1 for B (−init); each update is one RK4 step of
    ``PERIOD``, then output[j] = sf·b·(2/(1 + 2.718^(−2x/b)) − 1) for the neurons at odd
    positions (the other ones with ``odd=False``), j the motor at the neuron's (x, y), sf by
    the frame of reference (x = 0: mid, else left_right) when ``frame``."""
    p = CPG_PARAMETERS
    init, b = p["init_neuron_state"], p["abs_output_bound"]
    motor_of = {c: j for j, c in enumerate(CELLS)}
    state = np.array([init if w == 1 else -init for _, _, w in neurons])
    rows = []
    for _ in range(ticks):
        state = odeint_rk4(m, state, PERIOD)
        out = np.zeros(len(CELLS))
        for i, (x, y, _w) in enumerate(neurons):
            if i % 2 == int(odd):
                sf = p["signal_factor_all"]
                if frame:
                    sf = p["signal_factor_mid"] if x == 0 else p["signal_factor_left_right"]
                out[motor_of[(x, y)]] = sf * b * (2 / (1 + 2.718 ** (-2 * state[i] / b)) - 1)
        rows.append(out)
    return np.array(rows)


def controller_element(kind: str, frame: bool, **attributes: str) -> etree._Element:
    values = {k: str(v) for k, v in CPG_PARAMETERS.items()}
    flags = {"use_frame_of_reference": str(frame).lower(), "reset_neuron_random": "false"}
    return etree.Element(f"{RV}controller", type=kind, **values, **flags, **attributes)


def brain_outputs(brain: CPGBrain, ticks: int) -> np.ndarray:
    return np.array([brain.update(np.zeros(0), k * PERIOD, PERIOD) for k in range(1, ticks + 1)])


@pytest.mark.parametrize("frame", [False, True])
def test_cppn_cpg_motors_follow_the_b_neurons_of_revolves_refactored_cpg(frame: bool) -> None:
    """Golden: DifferentialCPPNCPG on development (brains/controller/DifferentialCPG.cpp):
    neurons a std::vector, per motor A (w = +1) then B (w = −1), so `i % 2 == 1` is B."""
    genome = perceptron(LINKS, 3.025)
    controller = controller_element("cppn-cpg", frame)
    etree.SubElement(controller, f"{RV}genome", type="CPPN").text = genome.Serialize()
    config = etree.Element(f"{RV}robot_config")
    for x, y in CELLS:
        etree.SubElement(config, f"{RV}servomotor", coordinates=f"{x};{y}")
    brain = cppn_cpg_brain(controller, config)
    assert brain.output_neuron == "B"
    m = revolve_ode(CELLS, revolve_samples(genome, CELLS), CPG_PARAMETERS["range_ub"])
    neurons = [(x, y, w) for x, y in CELLS for w in (1, -1)]
    expected = revolve_outputs(m, neurons, frame, 24)
    np.testing.assert_allclose(brain_outputs(brain, 24), expected, rtol=0, atol=1e-12)
    # the case tells the neurons apart, and a flipped coupling (motors 0, 1) is in it
    assert np.abs(revolve_outputs(m, neurons, frame, 24, odd=False) - expected).max() > 0.5
    assert brain.order[0] > brain.order[1]


@pytest.mark.parametrize("frame", [False, True])
def test_cpg_motors_follow_the_a_neurons_of_masters_cpg(frame: bool) -> None:
    """Golden: master's gazebo/brains/DifferentialCPG.cpp (71d7dc12): neurons a std::map keyed
    (x, y, z = ±1), B before A of each hinge, so `i % 2 == 1` is A; the weights are one per
    neuron pair in that order, then one per connection in the order of its std::map of
    (x, y, 1, x', y', 1) keys (both directions, the first of each pair counted)."""
    weights = [0.9, 0.15, 0.7, 0.3, 0.85, 0.05]
    controller = controller_element("cpg", frame, weights=";".join(map(str, weights)))
    brain = CPGBrain.from_element(controller, CELLS)
    assert brain.output_neuron == "A"
    ub = CPG_PARAMETERS["range_ub"]
    neurons = sorted((x, y, w) for x, y in CELLS for w in (1, -1))
    n = len(neurons)
    m = np.zeros((n, n))
    for i in range(n):  # every neuron, A and B: the pass over A overwrites B's
        c = i + 1 if i % 2 == 0 else i - 1
        w = weights[i // 2] * 2 * ub - ub
        m[i][c], m[c][i] = w, -w
    connections = sorted(
        (x, y, 1, nx, ny, 1) for x, y in CELLS for nx, ny in CELLS if abs(x - nx) + abs(y - ny) == 2
    )
    seen: list[tuple[int, int]] = []
    for x1, y1, z1, x2, y2, z2 in connections:
        l1, l2 = sorted((neurons.index((x1, y1, z1)), neurons.index((x2, y2, z2))))
        if (l1, l2) in seen:
            continue
        w = weights[len(CELLS) + len(seen)] * 2 * ub - ub
        seen.append((l1, l2))
        m[l1][l2], m[l2][l1] = w, -w
    expected = revolve_outputs(m, neurons, frame, 24)
    np.testing.assert_allclose(brain_outputs(brain, 24), expected, rtol=0, atol=1e-12)
    assert np.abs(revolve_outputs(m, neurons, frame, 24, odd=False) - expected).max() > 0.5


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
    # measured on MuJoCo 3.x (motors on the B neurons): 0.030 m after 20 s, 0.060 m at most;
    # held still it is 1e-15
    assert travelled.max() > 0.02
    assert travelled[-1] > 0.01
    swing = angles.max(axis=0) - angles.min(axis=0)
    assert swing.min() > 0.5  # rad: every motor swings (measured 1.36 to 1.57)
    assert path[:, 2].max() < 0.2


def test_brain_registry_knows_cppn_cpg() -> None:
    assert Brain.REGISTRY["cppn-cpg"] is BrainCPPNCPG
