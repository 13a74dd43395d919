"""Revolve's ``rlpower-splines`` brain: its YAML, the spline controller and the RLPower learner
(cpprevolve/revolve/gazebo/brains/RLPower.cpp), against hand-computed values and on spider."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.revolve_bot.brain import Brain, BrainRLPowerSplines, UnsupportedBrain
from pyrevolve.revolve_bot.brain.base import RV
from pyrevolve.revolve_bot.controllers.rlpower import RLPowerBrain, periodic_spline
from pyrevolve.revolve_bot.controllers.robot_controller import RobotController
from pyrevolve.revolve_bot.modules import RobotError
from pyrevolve.SDF.math import Vector3
from pyrevolve.simulation import World

# Revolve's experiments/examples/yaml/spider.yaml, whose brain is ``type: rlpower-splines``
SPIDER = Path(__file__).resolve().parents[1] / "data" / "revolve_rlpower" / "spider.yaml"


def spider(brain_yaml: str | None = None) -> RevolveBot:
    text = SPIDER.read_text()
    if brain_yaml is not None:
        text = text.replace("brain:\n  type: rlpower-splines", brain_yaml)
    robot = RevolveBot()
    robot.load_yaml(text)
    return robot


def sdf_brain(robot: RevolveBot) -> tuple[dict[str, str], dict[str, str]]:
    """The attributes of the robot's SDF ``rv:learner`` and ``rv:controller``."""
    (plugin,) = robot.to_sdf_model(Vector3(0, 0, 0.05)).plugins
    brain = plugin.element.find(f".//{RV}brain")
    assert brain is not None
    learner, controller = brain.find(f"{RV}learner"), brain.find(f"{RV}controller")
    assert learner is not None and controller is not None
    return dict(learner.attrib), dict(controller.attrib)


# --- the YAML -----------------------------------------------------------------------------------
def test_revolves_spider_gets_revolves_defaults_and_saves_as_it_was() -> None:
    robot = spider()
    brain = robot.brain
    assert isinstance(brain, BrainRLPowerSplines)
    assert not isinstance(brain, UnsupportedBrain)
    assert brain.to_yaml() == {"type": "rlpower-splines"}
    assert brain.evaluation_rate == 30.0
    assert {k: brain.parameter(k) for k in brain.KEYS} == {
        "evaluation_rate": 30.0,
        "max_evaluations": 1000,
        "max_ranked_policies": 10,
        "interpolation_spline_size": 100,
        "init_spline_size": 3,
        "init_sigma": 0.8,
        "sigma_tau_correction": 0.2,
        "algorithm_type": "D",
    }
    # what Revolve's BrainRLPowerSplines writes: learner rlpower with its evaluation rate
    assert sdf_brain(robot) == ({"type": "rlpower", "evaluation_rate": "30.0"}, {"type": "spline"})
    again = RevolveBot()
    again.load_yaml(robot.to_yaml())
    assert again == robot


def test_rlpower_yaml_keys_round_trip_and_reach_the_sdf() -> None:
    yaml = (
        "brain:\n  type: rlpower-splines\n  evaluation_rate: 10.0;\n  max_evaluations: 50\n"
        "  max_ranked_policies: 4\n  algorithm_type: a\n  init_sigma: 0.5\n  meta: {note: x}"
    )
    robot = spider(yaml)
    brain = robot.brain
    assert isinstance(brain, BrainRLPowerSplines)
    assert brain.to_yaml() == {
        "type": "rlpower-splines",
        "evaluation_rate": 10.0,
        "max_evaluations": 50,
        "max_ranked_policies": 4,
        "algorithm_type": "A",
        "init_sigma": 0.5,
        "meta": {"note": "x"},
    }
    assert brain.parameter("init_spline_size") == 3
    learner, _ = sdf_brain(robot)
    assert learner == {
        "type": "rlpower",
        "evaluation_rate": "10.0",
        "max_evaluations": "50",
        "max_ranked_policies": "4",
        "algorithm_type": "A",
        "init_sigma": "0.5",
    }
    again = RevolveBot()
    again.load_yaml(robot.to_yaml())
    assert again.brain == brain
    # Revolve's constructor: BrainRLPowerSplines(evaluation_rate=...)
    assert BrainRLPowerSplines(evaluation_rate=10.0).to_yaml() == {
        "type": "rlpower-splines",
        "evaluation_rate": 10.0,
    }
    assert Brain.from_yaml({"type": "rlpower-splines"}) == BrainRLPowerSplines()


@pytest.mark.parametrize(
    ("key", "value"),
    [
        ("evaluation_rate", 0),
        ("evaluation_rate", "fast"),
        ("max_evaluations", 2.5),
        ("max_ranked_policies", 0),
        ("algorithm_type", "E"),
        ("init_sigma", -1.0),
    ],
)
def test_bad_rlpower_values_are_refused(key: str, value: object) -> None:
    with pytest.raises(RobotError, match=f"brain.{key}"):
        Brain.from_yaml({"type": "rlpower-splines", key: value})


def test_tournament_needs_three_ranked_policies() -> None:
    with pytest.raises(RobotError, match="max_ranked_policies"):
        Brain.from_yaml({"type": "rlpower-splines", "max_ranked_policies": 2})
    Brain.from_yaml({"type": "rlpower-splines", "max_ranked_policies": 2, "algorithm_type": "A"})


# --- the spline controller ----------------------------------------------------------------------
def test_periodic_spline_matches_hand_computed_values() -> None:
    # y = 0, 1, 0, −1 at h = 1.25 s: M = (0, −3/h², 0, 3/h²), S(h/2) = −1/16 + 3/4 = 11/16
    values = periodic_spline(np.array([[0.0, 1.0, 0.0, -1.0]]), 8)
    q = 11 / 16
    np.testing.assert_allclose(values, [[0, q, 1, q, 0, -q, -1, -q]], atol=1e-12)
    # y = 1, 0, 0 at h = 5/3 s: M = (−4, 2, 2)/h²; midpoints 5/8 and −1/4; at 3/4 h: 19/64
    np.testing.assert_allclose(
        periodic_spline(np.array([[1.0, 0.0, 0.0]]), 6),
        [[1, 0.625, 0, -0.25, 0, 0.625]],
        atol=1e-12,
    )
    np.testing.assert_allclose(
        periodic_spline(np.array([[1.0, 0.0, 0.0]]), 4), [[1, 19 / 64, -0.25, 19 / 64]], atol=1e-12
    )


def test_periodic_spline_is_the_periodic_cubic_spline() -> None:
    interpolate = pytest.importorskip("scipy.interpolate")
    rng = np.random.default_rng(3)
    y = rng.normal(size=(3, 5))
    x = np.arange(6) * 1.0
    x_new = np.arange(100) * 0.05
    for row, got in zip(y, periodic_spline(y, 100), strict=True):
        spline = interpolate.CubicSpline(x, [*row, row[0]], bc_type="periodic")
        np.testing.assert_allclose(got, spline(x_new), atol=1e-12)


def test_spline_output_reads_the_cache_linearly_over_a_five_second_cycle() -> None:
    brain = RLPowerBrain(1, interpolation_spline_size=8)  # cache at 0.625 s steps
    brain.apply_parameters([0.0, 1.0, 0.0, -1.0])
    out = lambda t: float(brain.control(np.zeros(0), t, 0.125)[0])  # noqa: E731
    q = 11 / 16
    assert out(0.0) == pytest.approx(0.0, abs=1e-12)  # the cycle starts at the first call
    assert out(0.3125) == pytest.approx(q / 2)
    assert out(0.625) == pytest.approx(q)
    assert out(1.09375) == pytest.approx(q + (1 - q) * 0.75)
    assert out(4.6875) == pytest.approx(-q / 2)  # last cache point → first
    assert out(5.3125) == pytest.approx(q / 2)  # next cycle
    assert out(12.8125) == pytest.approx(-q / 2)  # 2.8125 s into the third: cache 4.5
    late = RLPowerBrain(1, interpolation_spline_size=8)
    late.apply_parameters([0.0, 1.0, 0.0, -1.0])
    assert late.control(np.zeros(0), 2.0, 0.125)[0] == pytest.approx(0.0, abs=1e-12)
    assert late.control(np.zeros(0), 2.625, 0.125)[0] == pytest.approx(q)
    default = RLPowerBrain(2, init_spline_size=4)  # 100 cache points: knots read exactly
    default.apply_parameters([0.3, -0.2, 0.9, 0.4, 1.0, 2.0, 3.0, 4.0])
    assert default.control(np.zeros(0), 0.0, 0.125) == pytest.approx([0.3, 1.0])
    assert default.control(np.zeros(0), 1.25, 0.125) == pytest.approx([-0.2, 2.0])
    assert default.control(np.zeros(0), 3.75, 0.125) == pytest.approx([0.4, 4.0])


# --- the learner --------------------------------------------------------------------------------
class ScriptedNoise:
    """Stands in for the brain's Generator: N(0, σ) draws are σ·z for the given z, the
    N(0, 1) draws and the integers come from their lists."""

    def __init__(self, z: list[float], normals: list[float] = (), integers: list[int] = ()):
        self.z, self.normals, self.integers_ = np.array(z), list(normals), list(integers)
        self.scales: list[float] = []

    def normal(self, loc: float, scale: float, size: tuple[int, int]) -> np.ndarray:
        self.scales.append(scale)
        return loc + scale * self.z.reshape(size)

    def standard_normal(self) -> float:
        return self.normals.pop(0)

    def integers(self, high: int) -> int:
        value = self.integers_.pop(0)
        assert 0 <= value < high
        return value


def test_all_parents_policy_update_is_the_fitness_weighted_average_with_decaying_sigma() -> None:
    brain = RLPowerBrain(1, init_spline_size=2, max_ranked_policies=2, algorithm_type="A")
    brain.rng = noise = ScriptedNoise([0.1, -0.2])  # type: ignore[assignment]
    p1, p2, p3 = np.array([[1.0, 2.0]]), np.array([[3.0, 0.0]]), np.array([[0.0, 0.0]])
    # fewer ranked than max_ranked_policies: a random policy, σ unchanged
    np.testing.assert_allclose(brain.update_policy(p1, 1.0), [[0.08, -0.16]])
    assert brain.sigma == 0.8
    # ranking full: σ·0.98, then p2 + ¾(p2 − p2) + ¼(p1 − p2) + noise = [2.5, 0.5] + σ·z
    new = brain.update_policy(p2, 3.0)
    assert brain.sigma == pytest.approx(0.784)
    np.testing.assert_allclose(new, [[2.5 + 0.0784, 0.5 - 0.1568]])
    # p3 (fitness 2) ranks second and drops p1: weights 3/5 and 2/5 around p3 = 0
    new = brain.update_policy(p3, 2.0)
    assert [f for f, _ in brain.ranked] == [3.0, 2.0]
    assert brain.sigma == pytest.approx(0.784 * 0.98)
    np.testing.assert_allclose(new, [[1.8 + 0.076832, -0.153664]])
    # a fitness already ranked is not ranked again (Revolve's map keyed by fitness)
    brain.update_policy(np.array([[9.0, 9.0]]), 3.0)
    assert [(f, p.tolist()) for f, p in brain.ranked] == [(3.0, p2.tolist()), (2.0, p3.tolist())]
    assert noise.scales == pytest.approx([0.8, 0.784, 0.76832, 0.7529536])
    assert brain.generation == 4


def test_tournament_policy_update_with_self_adaptive_sigma() -> None:
    brain = RLPowerBrain(1, init_spline_size=1, max_ranked_policies=3, algorithm_type="D")
    brain.rng = ScriptedNoise(  # type: ignore[assignment]
        [1.0], normals=[0.5, -1.0, 0.0, 0.25], integers=[2, 2, 0, 1, 2, 2, 1, 0, 1]
    )
    for fitness, value in ((1.0, 10.0), (4.0, 20.0)):
        brain.update_policy(np.array([[value]]), fitness)
    assert brain.sigma == pytest.approx(0.8 * math.exp(0.1) * math.exp(-0.2))
    # ranked 4 (20), 2 (30), 1 (10); draws (2, 0) pick rank 0, then (1, 2) rank 1 ≠ 0
    new = brain.update_policy(np.array([[30.0]]), 2.0)
    sigma = 0.8 * math.exp(0.1) * math.exp(-0.2)
    assert brain.sigma == pytest.approx(sigma)  # exp(0.2·0)
    total = 4.0 + 2.0
    expected = 30.0 + (20.0 - 30.0) * 4.0 / total + (30.0 - 30.0) * 2.0 / total + sigma
    assert new[0, 0] == pytest.approx(expected)
    # next: (2, 1) → rank 1, then (0, 1) → rank 0
    new = brain.update_policy(np.array([[0.0]]), 3.0)  # ranks 4, 3, 2: drops 1
    assert [f for f, _ in brain.ranked] == [4.0, 3.0, 2.0]
    sigma *= math.exp(0.05)
    assert new[0, 0] == pytest.approx(20.0 * 4 / 7 + 0.0 * 3 / 7 + sigma)


def test_splines_grow_a_point_at_revolves_step_rate_resampling_the_ranked_ones() -> None:
    brain = RLPowerBrain(1, interpolation_spline_size=8, max_ranked_policies=3)
    assert brain.step_rate == 8 // 3
    brain.update_policy(np.array([[1.0, 0.0, 0.0]]), 1.0)
    assert brain.spline_size == 3
    new = brain.update_policy(np.array([[0.0, 1.0, 0.0]]), 0.5)  # generation 2: grows
    assert brain.spline_size == 4 and new.shape == (1, 4)
    np.testing.assert_allclose(brain.ranked[0][1], [[1, 19 / 64, -0.25, 19 / 64]])
    assert brain.step_rate == 2
    sizes = [brain.update_policy(np.zeros((1, brain.spline_size)), -k).shape[1] for k in range(6)]
    assert sizes == [4, 5, 6, 6, 6, 6]  # step rate 8 // 5 = 1, growth stops above 5 points


# --- on a robot ---------------------------------------------------------------------------------
def run_spider(seed_name: str = "spider") -> RLPowerBrain:
    robot = spider("brain:\n  type: rlpower-splines\n  evaluation_rate: 3.0\n  max_evaluations: 30")
    world = World()
    world.insert_model(robot.to_sdf_model(Vector3(0, 0, 0.05)), name=seed_name)
    (plugin,) = world.plugins(seed_name)
    assert isinstance(plugin, RobotController)
    brain = plugin.brain
    assert isinstance(brain, RLPowerBrain)
    assert (brain.evaluation_rate, brain.budget, brain.max_ranked) == (3.0, 30, 10)
    world.run_for(3.125 * 30 + 1.0)  # a period ends at the first tick past 3 s
    return brain


def test_rlpower_learns_to_move_spider_reproducibly() -> None:
    brain = run_spider()
    history = brain.history
    assert len(history) == 30 and brain.finished
    first = max(e.fitness for e in history[:3])
    assert brain.best_fitness == max(e.fitness for e in history)
    # measured 0.0415 (evaluation 18) against 0.0033; with the first policy kept for the whole
    # budget the best is 0.0008 (the same gait from where the last period left the robot)
    assert brain.best_fitness > first + 0.02
    assert brain.current == brain.best_parameters  # the budget spent, the best one runs
    again = run_spider()
    assert [e.fitness for e in again.history] == [e.fitness for e in history]
    other = run_spider("spider-2")  # another robot name, another seed
    assert [e.fitness for e in other.history] != [e.fitness for e in history]


def test_rlpower_runtime_reads_the_learner_element() -> None:
    from lxml import etree

    learner = etree.fromstring(
        f'<rv:learner xmlns:rv="{RV[1:-1]}" type="rlpower" evaluation_rate="2.5" '
        'max_evaluations="7" init_spline_size="5" algorithm_type="B" init_sigma="0.3"/>'
    )
    brain = RLPowerBrain.from_element(learner, 3, seed=11)
    assert (brain.evaluation_rate, brain.budget, brain.algorithm) == (2.5, 7, "B")
    assert brain.policy.shape == (3, 5) and brain.sigma == 0.3
    assert brain.evaluator.rate == 2.5
    same = RLPowerBrain.from_element(learner, 3, seed=11)
    np.testing.assert_array_equal(same.policy, brain.policy)
