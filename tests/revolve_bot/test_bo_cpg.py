"""Revolve's bo-cpg brain: the YAML, Revolve's evaluator and LHS, the GP against its formula,
and learning on spider13 in the world."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.revolve_bot.brain import Brain, BrainCPG, BrainCPGBO
from pyrevolve.revolve_bot.controllers.bayes_opt import BayesianOptimizer, latin_hypercube
from pyrevolve.revolve_bot.controllers.bo_cpg import BayesianCPGBrain
from pyrevolve.revolve_bot.controllers.learning import Evaluator
from pyrevolve.revolve_bot.modules import RobotError
from pyrevolve.SDF.math import Pose, Quaternion, Vector3
from pyrevolve.simulation import World

SPIDER13 = (
    Path(__file__).resolve().parents[2] / "experiments" / "examples" / "yaml" / "spider13.yaml"
)


def test_bare_bo_cpg_gets_revolves_bo_experiment_parameters() -> None:
    brain = Brain.from_yaml({"type": "bo-cpg"})
    assert isinstance(brain, BrainCPGBO)
    assert brain.parameter("n_init_samples") == 50
    assert brain.parameter("n_learning_iterations") == 1450
    assert brain.parameter("evaluation_rate") == 60.0
    assert brain.parameter("kernel_l") == 0.55 and brain.parameter("signal_factor_all") == 4.0
    assert brain.budget == 1500
    assert brain.to_yaml() == {"type": "bo-cpg"}  # nothing invented when saved


def test_sections_round_trip_and_are_read_alike() -> None:
    data = {
        "type": "bo-cpg",
        "controller": {"range_ub": "1.5;", "reset_neuron_random": "false"},
        "learner": {"n_init_samples": 7, "init_method": "RS"},
        "meta": {"evaluation_rate": 12, "n_learning_iterations": 3},
        "seed": 11,
    }
    brain = Brain.from_yaml(data)
    assert brain.parameter("range_ub") == 1.5 and brain.parameter("evaluation_rate") == 12
    assert brain.budget == 10
    again = Brain.from_yaml(brain.to_yaml())
    assert again == brain and again.seed == 11


@pytest.mark.parametrize(
    ("learner", "message"),
    [
        ({"n_init_samples": 0}, "n_init_samples must be at least 1"),
        ({"evaluation_rate": 0}, "evaluation_rate must be positive"),
        ({"init_method": "sobol"}, "init_method must be LHS or RS"),
        ({"kernel_l": "wide"}, r"brain.learner.kernel_l: expected a number"),
    ],
)
def test_impossible_values_are_named(learner: dict, message: str) -> None:
    with pytest.raises(RobotError, match=message):
        Brain.from_yaml({"type": "bo-cpg", "learner": learner})


def test_latin_hypercube_puts_one_sample_in_every_stratum() -> None:
    samples = latin_hypercube(np.random.default_rng(3), 20, 6)
    assert samples.shape == (20, 6)
    for column in samples.T:
        assert sorted(np.floor(column * 20).astype(int)) == list(range(20))


def pose(x: float, y: float, yaw: float = math.pi / 2) -> Pose:
    return Pose(Vector3(x, y, 0.0), Quaternion.from_rpy(0.0, 0.0, yaw))


def test_directed_fitness_rewards_progress_along_the_start_heading() -> None:
    # facing yaw π/2, Revolve's heading is yaw − π/2 = 0: along +x
    evaluator = Evaluator(10.0)
    for i in range(11):
        evaluator.update(pose(0.1 * i, 0.0), float(i))
    assert evaluator.fitness() == pytest.approx(1.0)  # |1|/1 · (1/(0 + 1) − 0)
    sideways = Evaluator(10.0)
    for i in range(11):
        sideways.update(pose(0.0, 0.1 * i), float(i))
    # 90° off: no progress along the heading, 0.01 · 1 m off the line
    assert sideways.fitness() == pytest.approx(0.0, abs=1e-12)
    back = Evaluator(10.0)
    for i in range(11):
        back.update(pose(-0.1 * i, 0.0), float(i))
    # backwards: progress −1, angle π: −1 / (π + 1)
    assert back.fitness() == pytest.approx(-1.0 / (math.pi + 1.0))


def test_gait_fitness_is_revolves_last_step_speed() -> None:
    evaluator = Evaluator(4.0, kind="gait")
    evaluator.update(pose(0.0, 0.0), 0.0)
    evaluator.update(pose(0.3, 0.4), 1.0)
    assert evaluator.fitness() == pytest.approx(0.5 / 4.0)


def test_gaussian_process_is_the_matern_posterior_around_the_data_mean() -> None:
    optimizer = BayesianOptimizer(3, n_init_samples=2, sigma_sq=0.3, length=0.7, seed=1)
    xs = [(0.2,) * 3, (0.7,) * 3]
    ys = [1.0, 3.0]
    for x, y in zip(xs, ys, strict=True):
        optimizer.tell(x, y)
    gp, mean = optimizer.gaussian_process()
    assert mean == 2.0

    def k(a: np.ndarray, b: np.ndarray) -> float:
        r = float(np.linalg.norm(a - b)) * math.sqrt(5) / 0.7
        return 0.3 * (1 + r + r * r / 3) * math.exp(-r)

    x = np.array(xs)
    gram = np.array([[k(a, b) for b in x] for a in x]) + 1e-8 * np.eye(2)
    query = np.full(3, 0.4)
    kq = np.array([k(query, a) for a in x])
    mu = mean + kq @ np.linalg.solve(gram, np.array(ys) - mean)
    var = k(query, query) - kq @ np.linalg.solve(gram, kq)
    predicted, std = gp.predict(query[None], return_std=True)
    assert predicted[0] + mean == pytest.approx(mu, rel=1e-9)
    assert std[0] == pytest.approx(math.sqrt(var), rel=1e-6)


def spider13_world(n_init: int, n_learning: int, rate: float, seed: int = 5) -> tuple:
    data = yaml.safe_load(SPIDER13.read_text())
    data["id"] = "spider13"
    data["brain"] = {
        "type": "bo-cpg",
        "learner": {"n_init_samples": n_init, "evaluation_rate": rate},
        "meta": {"n_learning_iterations": n_learning},
        "seed": seed,
    }
    robot = RevolveBot()
    robot.load_yaml(yaml.safe_dump(data))
    world = World()
    world.insert_model(robot.to_sdf_model(Vector3(0, 0, 0.05)))
    (plugin,) = world.plugins("spider13")
    assert isinstance(plugin.brain, BayesianCPGBrain)
    return robot, world, plugin.brain


def test_bo_beats_its_latin_hypercube_on_a_smooth_objective() -> None:
    """The optimiser alone, on 1 − 4·|x − c|²/n over 10 dimensions (values in Revolve's
    kernel's range): 15 UCB steps after 10 LHS samples get within a few % of the optimum."""
    for seed in range(2):
        optimizer = BayesianOptimizer(10, n_init_samples=10, seed=seed)
        target = np.random.default_rng(100 + seed).random(10)
        for _ in range(25):
            x = optimizer.ask()
            optimizer.tell(x, float(1.0 - 4.0 * np.sum((x - target) ** 2) / 10))
        initial = max(optimizer.y[:10])
        best = optimizer.best
        assert best is not None
        assert initial < 0.85 < 0.95 < best[1]


def test_the_initial_samples_can_be_asked_at_once() -> None:
    one, other = BayesianOptimizer(4, n_init_samples=6, seed=3), BayesianOptimizer(4, seed=3)
    batch = one.ask_initial()
    assert batch.shape == (6, 4)
    one_by_one = BayesianOptimizer(4, n_init_samples=6, seed=3)
    np.testing.assert_array_equal(batch, [one_by_one.ask() for _ in range(6)])
    assert other.initial.shape == (50, 4)
    for x in batch:
        one.tell(x, float(x.sum()))
    after = one.ask()  # no initial sample left: a UCB step inside the box
    assert after.shape == (4,) and (after >= 0).all() and (after <= 1).all()


def test_bo_learns_spider13_beyond_its_initial_samples(tmp_path: Path) -> None:
    # Revolve's BO parameters, shorter periods
    n_init, n_learning, rate = 5, 4, 4.0
    robot, world, brain = spider13_world(n_init, n_learning, rate, seed=2)
    world.run_for((n_init + n_learning + 1) * rate)
    history = brain.history
    assert len(history) == n_init + n_learning
    assert [e.parameters for e in history[:n_init]] == [tuple(s) for s in brain.optimizer.initial]
    initial_best = max(e.fitness for e in history[:n_init])
    # the UCB steps are the GP's proposals: new points in the box (whether 4 of them beat the
    # hypercube depends on the BLAS kernel, see test_learning.py; on a smooth objective BO does,
    # test_bo_beats_its_latin_hypercube_on_a_smooth_objective)
    initial_points = {e.parameters for e in history[:n_init]}
    for step in history[n_init:]:
        assert step.parameters not in initial_points
        assert all(0.0 <= w <= 1.0 for w in step.parameters)
    assert brain.best_fitness >= initial_best
    assert brain.best_fitness == max(e.fitness for e in history)
    assert all(e.best_fitness == max(h.fitness for h in history[: e.index + 1]) for e in history)
    assert brain.current == brain.best_parameters  # the budget is spent: the best stays
    # the best weights saved as a cpg robot file, and read back
    robot._brain = brain.best_brain()
    path = tmp_path / "best.yaml"
    robot.save_file(path)
    again = RevolveBot()
    again.load_file(path)
    assert isinstance(again.brain, BrainCPG)
    assert again.brain.weights == list(brain.best_parameters)


def test_bo_is_reproducible_on_a_seed() -> None:
    runs = []
    for _ in range(2):
        _robot, world, brain = spider13_world(2, 2, 1.0, seed=9)
        world.run_for(4.5)
        runs.append([(e.fitness, e.parameters) for e in brain.history])
    assert len(runs[0]) == 4 and runs[0] == runs[1]
    _robot, world, brain = spider13_world(2, 2, 1.0, seed=10)
    world.run_for(4.5)
    assert [(e.fitness, e.parameters) for e in brain.history] != runs[0]


def test_reset_robot_position_puts_the_robot_back_between_evaluations() -> None:
    data = yaml.safe_load(SPIDER13.read_text())
    data["id"] = "spider13"
    data["brain"] = {
        "type": "bo-cpg",
        "learner": {"n_init_samples": 3, "evaluation_rate": 2.0},
        "meta": {"reset_robot_position": True},
    }
    robot = RevolveBot()
    robot.load_yaml(yaml.safe_dump(data))
    world = World()
    world.insert_model(robot.to_sdf_model(Vector3(0, 0, 0.05)))
    start = world.model_pose("spider13").position
    world.run_for(2.0)  # ticks at 8 Hz from t = 0.125: the first period ends at t = 2.25
    moved = world.model_pose("spider13").position
    assert math.dist(tuple(moved), tuple(start)) > 1e-3
    world.run_for(0.27)  # the period ended: scored, and the robot is back (0.02 s ago)
    (plugin,) = world.plugins("spider13")
    assert len(plugin.brain.history) == 1
    back = world.model_pose("spider13").position
    assert math.dist(tuple(back), tuple(start)) < 0.2 * math.dist(tuple(moved), tuple(start))
