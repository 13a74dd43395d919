"""Revolve's morphological and brain measures, against values worked out by hand."""

from __future__ import annotations

import math
import statistics
from pathlib import Path

import pytest
import yaml

from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.revolve_bot.measure import (
    BrainMeasurements,
    MorphologicalMeasurements,
    measure_body,
    measure_brain,
)

EXAMPLES = Path(__file__).resolve().parents[2] / "experiments" / "examples" / "yaml"

REVOLVE_BODY_KEYS = [
    "branching",
    "branching_modules_count",
    "limbs",
    "extremities",
    "length_of_limbs",
    "extensiveness",
    "coverage",
    "joints",
    "hinge_count",
    "active_hinges_count",
    "brick_count",
    "touch_sensor_count",
    "brick_sensor_count",
    "proportion",
    "width",
    "height",
    "absolute_size",
    "sensors",
    "symmetry",
]
REVOLVE_BRAIN_KEYS = [
    "avg_period",
    "dev_period",
    "avg_phase_offset",
    "dev_phase_offset",
    "avg_amplitude",
    "dev_amplitude",
    "avg_intra_dev_params",
    "avg_inter_dev_params",
    "sensors_reach",
    "recurrence",
    "synaptic_reception",
]


def example(name: str) -> RevolveBot:
    robot = RevolveBot()
    robot.load_file(EXAMPLES / name)
    return robot


def robot_from(body: dict, brain: dict | None = None, name: str = "hand") -> RevolveBot:
    document: dict = {"id": name, "body": body}
    if brain is not None:
        document["brain"] = brain
    robot = RevolveBot()
    robot.load_yaml(yaml.safe_dump(document))
    return robot


def m(module_id: str, kind: str, children: dict | None = None, orientation: float = 0) -> dict:
    out: dict = {"id": module_id, "type": kind, "orientation": orientation}
    if children:
        out["children"] = children
    return out


def check(measured: MorphologicalMeasurements, expected: dict[str, float]) -> None:
    got = measured.to_dict()
    assert list(got) == REVOLVE_BODY_KEYS
    for key, value in expected.items():
        assert got[key] == pytest.approx(value), key


def test_spider() -> None:
    # 4 legs of hinge(90) → brick(-90) → hinge(0) → brick: 8 hinges, 8 bricks, S = 17.
    # Branching: only the core (4 children) → 1 / floor(15/3) = 0.2. Extremities: the 4 end
    # bricks; limb limit 2·floor(11/3) + 11 % 3 + 4 = 12 → 1/3. Extensiveness: 8 hinges + 4
    # inner bricks = 12 → 12/15. All hinges carry something → joints 8/15. The legs are straight
    # lines of 4 cells → 9 × 9 grid, coverage 17/81. Free slots: 4 inner bricks × 2 + 4 end
    # bricks × 3 = 20, no sensors. Every cell has its mirror → symmetry 1.
    check(
        measure_body(example("spider.yaml")),
        {
            "branching": 0.2,
            "branching_modules_count": 1,
            "limbs": 1 / 3,
            "extremities": 4,
            "length_of_limbs": 0.8,
            "extensiveness": 12,
            "coverage": 17 / 81,
            "joints": 8 / 15,
            "hinge_count": 8,
            "active_hinges_count": 8,
            "brick_count": 8,
            "touch_sensor_count": 0,
            "brick_sensor_count": 0,
            "proportion": 1.0,
            "width": 9,
            "height": 9,
            "absolute_size": 17,
            "sensors": 0.0,
            "symmetry": 1.0,
        },
    )


def test_snake() -> None:
    # Two legs (slots 0 and 1) of the spider's kind: S = 9, a 1 × 9 line (front–back).
    # Limb limit 2·floor(3/3) + 0 + 4 = 6 → 2/6; extensiveness 4 + 2 = 6 → 6/7; joints 4/7;
    # free slots: core 2 + inner bricks 2·2 + end bricks 2·3 = 12.
    check(
        measure_body(example("snake.yaml")),
        {
            "branching": 0.0,
            "branching_modules_count": 0,
            "limbs": 1 / 3,
            "extremities": 2,
            "length_of_limbs": 6 / 7,
            "extensiveness": 6,
            "coverage": 1.0,
            "joints": 4 / 7,
            "hinge_count": 4,
            "active_hinges_count": 4,
            "brick_count": 4,
            "proportion": 1 / 9,  # width < height: Revolve's measure_proportion returned None
            "width": 1,
            "height": 9,
            "absolute_size": 9,
            "sensors": 0.0,
            "symmetry": 1.0,
        },
    )


def test_single_link() -> None:
    # Core → hinge → brick: S = 3 (< 5: branching 0; < 6: limb limit S − 1 = 2).
    # Extremities: the brick → 1/2; extensiveness: the hinge → 1/(3 − 2); joints 1/1.
    # Grid 1 × 3; free slots core 3 + brick 3; the line lies on the mirror axis → symmetry 0.
    check(
        measure_body(example("Single_link.yaml")),
        {
            "branching": 0.0,
            "limbs": 0.5,
            "extremities": 1,
            "length_of_limbs": 1.0,
            "extensiveness": 1,
            "coverage": 1.0,
            "joints": 1.0,
            "active_hinges_count": 1,
            "proportion": 1 / 3,
            "width": 1,
            "height": 3,
            "absolute_size": 3,
            "sensors": 0.0,
            "symmetry": 0.0,
        },
    )


def cross_body() -> dict:
    """Four bricks on the core: the front one branches three ways, the right one carries a
    touch sensor, the left one a brick sensor, the back one a hinge and a brick."""
    return m(
        "C",
        "Core",
        {
            1: m(
                "bN",
                "FixedBrick",
                {1: m("bN1", "FixedBrick"), 2: m("bN2", "FixedBrick"), 3: m("bN3", "FixedBrick")},
            ),
            2: m("bE", "FixedBrick", {1: m("tE", "TouchSensor")}),
            3: m("bW", "FixedBrick", {1: m("sW", "FixedBrickSensor")}),
            0: m("bS", "FixedBrick", {1: m("hS", "ActiveHinge", {1: m("bS2", "FixedBrick")})}),
        },
    )


def test_hand_written_cross() -> None:
    robot = robot_from(cross_body())
    # bricks: bN bN1 bN2 bN3 bE bW bS bS2 = 8, one hinge → S = 10 (sensors left out).
    # Branching: the core (4) and bN (3) → 2 / floor(8/3) = 1.
    # Extremities (touch-sensor children ignored): bN1 bN2 bN3, bE, the brick sensor sW, bS2
    # = 6; limb limit 2·floor(4/3) + 4 % 3 + 4 = 7 → 6/7.
    # Extensiveness: bW (its brick sensor counts as a child), bS, hS = 3 → 3/8; joints 1/8.
    # Cells (no core, no touch sensor): bN (1,0) bN1 (2,0) bN2 (1,1) bN3 (1,-1) bE (0,1)
    # bW (0,-1) sW (0,-2) bS (-1,0) hS (-2,0) bS2 (-3,0): x -3..2 → height 6, y -2..1 → width 4.
    # Free slots: core 0, bN 0, bN1-3 9, bE 3, bW 2, bS 2, bS2 3 = 19 → sensors 1/19.
    # Symmetry: x-mirror 4 of the 7 cells off x=0; y-mirror 4 of 5 → 0.8.
    check(
        measure_body(robot),
        {
            "branching": 1.0,
            "branching_modules_count": 2,
            "limbs": 6 / 7,
            "extremities": 6,
            "length_of_limbs": 3 / 8,
            "extensiveness": 3,
            "coverage": 10 / 24,
            "joints": 1 / 8,
            "hinge_count": 1,
            "active_hinges_count": 1,
            "brick_count": 8,
            "touch_sensor_count": 1,
            "brick_sensor_count": 1,
            "proportion": 4 / 6,
            "width": 4,
            "height": 6,
            "absolute_size": 10,
            "sensors": 1 / 19,
            "symmetry": 0.8,
        },
    )


def test_degenerate_bodies_give_finite_values() -> None:
    core_only = measure_body(robot_from(m("C", "Core")))
    assert core_only.to_dict() == {
        **dict.fromkeys(REVOLVE_BODY_KEYS, 0),
        "coverage": 1.0,
        "proportion": 1.0,
        "width": 1,
        "height": 1,
        "absolute_size": 1,
        "sensors": 0.0,
    }
    # Revolve divided by zero here (a brick sensor is an extremity, S − 1 = 0)
    sensor_core = measure_body(robot_from(m("C", "Core", {1: m("s", "FixedBrickSensor")})))
    assert sensor_core.limbs == 0.0
    assert sensor_core.extremities == 1
    # a touch sensor on a hinge with every core slot full: Revolve divided by 0.0001
    hinge = m("h{}", "ActiveHinge")
    full = {i: {**hinge, "id": f"h{i}"} for i in range(4)}
    full[0]["children"] = {1: m("t", "TouchSensor")}
    measured = measure_body(robot_from(m("C", "Core", full)))
    assert measured.touch_sensor_count == 1
    assert measured.sensors == 0.0
    assert all(math.isfinite(v) for v in measured.to_dict().values())


def test_robot_methods_store_the_measurements() -> None:
    robot = example("spider.yaml")
    body = robot.measure_body()
    assert robot._morphological_measurements is body
    assert body.measurements_to_dict() == body.to_dict()
    body2, brain = robot.measure_phenotype()
    assert body2 == body
    assert isinstance(brain, BrainMeasurements)


def test_cpg_brain_is_not_measured() -> None:
    measured = measure_brain(example("spider.yaml"))
    assert not measured.supported
    assert list(measured.to_dict()) == REVOLVE_BRAIN_KEYS
    assert set(measured.to_dict().values()) == {None}
    hinge = m("h", "ActiveHinge", {1: m("b", "FixedBrick")})
    assert not measure_brain(robot_from(m("C", "Core", {1: hinge}))).supported  # no brain


def test_brain_of_a_body_without_active_hinges_measures_zero() -> None:
    # Revolve's RevolveBot.measure_brain: no hinge that carries something -> all 0, whatever
    # the brain (the spider's CPG brain, or none)
    spider = example("spider.yaml")
    for module in spider.body.walk():
        if module.TYPE == "ActiveHinge":
            module.children.clear()
    for robot in (spider, robot_from(m("C", "Core"))):
        measured = measure_brain(robot)
        assert measured.supported and set(measured.to_dict().values()) == {0.0}


def test_brain_without_params_has_revolves_inter_deviation() -> None:
    body = m("C", "Core", {1: m("h", "ActiveHinge", {1: m("b", "FixedBrick")})})
    brain = {
        "type": "neural-network",
        "neurons": {"o": {"id": "o", "layer": "output", "part_id": "h", "type": "Oscillator"}},
        "connections": [{"src": "o", "dst": "o", "weight": 0.5}],
        "params": {},
    }
    measured = measure_brain(robot_from(body, brain))
    # Revolve: no parameter lists -> 0, but the three standard deviations of nothing are 0
    # and sigmoid(0) = 0.5
    assert measured.avg_period == measured.dev_period == measured.avg_intra_dev_params == 0.0
    assert measured.avg_inter_dev_params == 0.5
    assert measured.recurrence == 1.0


def sigmoid(x: float) -> float:
    return 1 / (1 + math.exp(-x))


def test_brain_phenotype_robot_61() -> None:
    robot = example("phenotype_robot_61.yaml")
    params = robot.brain.params
    periods = [p["period"] for p in params.values()]
    phases = [p["phase_offset"] for p in params.values()]
    amplitudes = [p["amplitude"] for p in params.values()]
    measured = measure_brain(robot)
    assert measured.supported
    assert list(measured.measurements_to_dict()) == REVOLVE_BRAIN_KEYS
    # 7 oscillators; medians of the sorted values are the 4th: node7's period, node3's
    # phase offset and node3/node4's amplitude; max_param = 10
    assert measured.avg_period == pytest.approx(0.7231470014934919)
    assert measured.avg_phase_offset == pytest.approx(0.7844526165783151)
    assert measured.avg_amplitude == pytest.approx(0.4539111526875182)
    assert measured.dev_period == pytest.approx(sigmoid(statistics.pstdev(periods)))
    assert measured.dev_phase_offset == pytest.approx(sigmoid(statistics.pstdev(phases)))
    assert measured.dev_amplitude == pytest.approx(sigmoid(statistics.pstdev(amplitudes)))
    intra = [statistics.pstdev(t) for t in zip(periods, phases, amplitudes, strict=True)]
    assert measured.avg_intra_dev_params == pytest.approx(sigmoid(statistics.median(intra)))
    inter = (
        statistics.pstdev(periods) + statistics.pstdev(phases) + statistics.pstdev(amplitudes)
    ) / 3
    assert measured.avg_inter_dev_params == pytest.approx(sigmoid(inter))
    # no connections, and its only inputs are the core's node-core* (skipped, as in Revolve)
    assert (measured.sensors_reach, measured.recurrence, measured.synaptic_reception) == (0, 0, 0)


def test_brain_robot_5() -> None:
    measured = measure_brain(example("robot_5.yaml"))
    # params: node1 (7.95243, 2.75448, 9.7974), node2 (1, 7.39968, 8.01294)
    assert measured.avg_period == pytest.approx((7.95243 + 1) / 2 / 10)
    assert measured.avg_phase_offset == pytest.approx((2.75448 + 7.39968) / 2 / 10)
    assert measured.avg_amplitude == pytest.approx((9.7974 + 8.01294) / 2 / 10)
    assert measured.dev_period == pytest.approx(sigmoid((7.95243 - 1) / 2))
    # inputs node3 and node4 each feed both oscillators (node3-2, node4-2 and node-core*
    # are skipped): reach 2/2 each; all weights positive → no balance
    assert measured.sensors_reach == 1.0
    assert measured.recurrence == 0.0
    assert measured.synaptic_reception == 0.0


def test_brain_hand_written() -> None:
    body = m(
        "C",
        "Core",
        {
            1: m("h1", "ActiveHinge", {1: m("t1", "TouchSensor")}),
            2: m("h2", "ActiveHinge"),
            3: m("t2", "TouchSensor"),
        },
    )
    brain = {
        "type": "neural-network",
        "neurons": {
            "in1": {"id": "in1", "layer": "input", "part_id": "t1", "type": "Input"},
            "in2": {"id": "in2", "layer": "input", "part_id": "t2", "type": "Input"},
            "o1": {"id": "o1", "layer": "output", "part_id": "h1", "type": "Oscillator"},
            "o2": {"id": "o2", "layer": "output", "part_id": "h2", "type": "Oscillator"},
        },
        "connections": [
            {"src": "in1", "dst": "o1", "weight": 0.8},
            {"src": "in1", "dst": "o2", "weight": -0.5},
            {"src": "in2", "dst": "o2", "weight": 2.0},
            {"src": "o1", "dst": "o1", "weight": 0.3},  # recurrent: not part of the balance
            {"src": "o2", "dst": "o1", "weight": -0.4},
        ],
        "params": {
            "o1": {"period": 2.0, "phase_offset": 0.5, "amplitude": 1.0},
            "o2": {"period": 4.0, "phase_offset": 1.5},  # amplitude: the default 1.0
        },
    }
    measured = measure_brain(robot_from(body, brain))
    assert measured.avg_period == pytest.approx(0.3)  # median(2, 4) / 10
    assert measured.avg_phase_offset == pytest.approx(0.1)
    assert measured.avg_amplitude == pytest.approx(0.1)
    assert measured.dev_period == pytest.approx(sigmoid(1.0))
    assert measured.dev_amplitude == pytest.approx(0.5)  # sigmoid(0)
    # in1 reaches 2 of 2 oscillators, in2 1 of 2 → median 0.75
    assert measured.sensors_reach == pytest.approx(0.75)
    assert measured.recurrence == pytest.approx(0.5)  # 1 self-connection / 2 oscillators
    # o1: excitatory 0.8, inhibitory 0.4 → 0.5; o2: 2.0 vs 0.5 → 0.25; median 0.375
    assert measured.synaptic_reception == pytest.approx(0.375)
