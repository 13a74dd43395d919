"""CMA-ES and BO learning of CPG weights: the batched evaluation equals the one-at-a-time one;
both learners make a still spider walk, reproducibly."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from pyrevolve.experiment.evaluation import SimulationSettings, evaluate
from pyrevolve.experiment.learning import (
    LearningSettings,
    evaluate_weights_batch,
    learn_and_evaluate,
    learn_cpg_weights,
    learn_cpg_weights_bo,
)
from pyrevolve.revolve_bot.modules import RobotError

REPO = Path(__file__).resolve().parents[2]
SPIDER = (REPO / "experiments/examples/yaml/spider.yaml").read_text()
SETTINGS = SimulationSettings(
    world=str(REPO / "worlds/plane.world"), model_path=(str(REPO / "models"),), evaluation_time=5
)


def _spider_weights() -> list[float]:
    return [float(w) for w in yaml.safe_load(SPIDER)["brain"]["controller"]["weights"]]


def _still_spider() -> str:
    """Spider with every CPG weight 0.5, which maps to a connection weight of 0: its
    oscillators stay at rest and it stands still, so learning has a gait to find (the
    shipped weights are a local optimum that 40 evaluations of CMA do not beat)."""
    data = yaml.safe_load(SPIDER)
    data["brain"]["controller"]["weights"] = [0.5] * len(_spider_weights())
    return yaml.safe_dump(data)


STILL = _still_spider()


def test_batch_equals_one_at_a_time_and_evaluate() -> None:
    n = len(_spider_weights())
    weight_sets = np.random.default_rng(7).uniform(0.0, 1.0, (4, n)).tolist()
    batched = evaluate_weights_batch(SPIDER, SETTINGS, weight_sets, nthread=2)
    single = evaluate_weights_batch(SPIDER, SETTINGS, weight_sets, batch=False)
    assert all(v is not None for v in batched)
    assert batched == single  # bitwise
    assert len(set(batched)) == 4  # the weights matter
    # and both are what `evaluate` gives for the robot file's own weights
    (own,) = evaluate_weights_batch(SPIDER, SETTINGS, [_spider_weights()])
    assert own == evaluate(SPIDER, SETTINGS).fitness


def test_learning_makes_a_still_spider_walk_and_is_deterministic() -> None:
    first = learn_cpg_weights(STILL, SETTINGS, budget=40, popsize=8, seed=3, nthread=2)
    assert first.initial_fitness == evaluate(STILL, SETTINGS).fitness
    assert first.evaluations == 41  # 5 generations of 8, plus the initial weights
    assert len(first.history) == 5
    assert first.best_fitness is not None and first.initial_fitness is not None
    # measured: it starts still (2.8e-18), the first generation's best is 0.0197 and the
    # last 0.0215 (≈ 0.10 m in the 4.8 s window) on MuJoCo 4.1; 0.0145 on 4.0.1, the lowest
    # version pyproject allows. A learner that does not apply, rank or follow its candidates
    # stays near 0 or at the first generation's best.
    assert first.initial_fitness < 1e-9
    assert first.best_fitness > 0.01
    assert first.history[-1] > 1.05 * first.history[0]  # later generations do better
    assert first.history == sorted(first.history)  # best so far never drops
    assert all(0.0 <= w <= 1.0 for w in first.best_weights)
    (check,) = evaluate_weights_batch(STILL, SETTINGS, [first.best_weights])
    assert check == first.best_fitness
    again = learn_cpg_weights(STILL, SETTINGS, budget=40, popsize=8, seed=3, nthread=1)
    assert again.best_weights == first.best_weights
    assert again.history == first.history


def test_bo_learning_makes_a_still_spider_walk_and_is_deterministic() -> None:
    first = learn_cpg_weights_bo(STILL, SETTINGS, budget=12, init_samples=6, seed=4, nthread=2)
    assert first.evaluations == 12  # the own weights, 6 LHS samples (one batch), 5 UCB steps
    assert len(first.history) == 6  # after the batch, then after each step
    assert first.initial_fitness == evaluate(STILL, SETTINGS).fitness < 1e-9
    assert first.best_fitness is not None and first.best_fitness > 0.01
    assert first.history == sorted(first.history)  # best so far never drops
    # The UCB steps' proposals come from the GP, whose numerics (LAPACK) depend on the BLAS
    # kernel: whether 5 of them beat the hypercube's best depends on the machine (measured
    # 0.0124 -> 0.0158 with OpenBLAS's SkylakeX kernel, no gain with Haswell's), so that BO
    # beats its hypercube is shown on a smooth objective in tests/revolve_bot/test_bo_cpg.py.
    # Here: the batch (own weights and hypercube) already walks, and the run is reproducible.
    assert first.history[0] >= first.initial_fitness
    (check,) = evaluate_weights_batch(STILL, SETTINGS, [first.best_weights])
    assert check == first.best_fitness
    again = learn_cpg_weights_bo(STILL, SETTINGS, budget=12, init_samples=6, seed=4, nthread=1)
    assert again.best_weights == first.best_weights and again.history == first.history


def test_learn_and_evaluate_scores_the_learned_weights() -> None:
    learning = LearningSettings(type="cmaes", budget=40, popsize=8, nthread=2)
    result = learn_and_evaluate(STILL, SETTINGS, learning)
    initial = float(result.message.split("fitness ")[1].split(" ->")[0])
    assert initial == evaluate(STILL, SETTINGS).fitness < 1e-9
    assert result.fitness is not None and result.fitness > 0.015  # measured 0.0241
    assert result.phenotype is not None
    assert evaluate(result.phenotype, SETTINGS).fitness == result.fitness
    learned = yaml.safe_load(result.phenotype)["brain"]["controller"]["weights"]
    assert learned != yaml.safe_load(STILL)["brain"]["controller"]["weights"]


def test_robot_without_cpg_brain_is_an_error() -> None:
    data = yaml.safe_load(SPIDER)
    del data["brain"]
    with pytest.raises(RobotError, match="needs a 'cpg' brain"):
        learn_cpg_weights(yaml.safe_dump(data), SETTINGS, budget=8)
    with pytest.raises(RobotError, match="needs a 'cpg' brain"):
        evaluate_weights_batch(yaml.safe_dump(data), SETTINGS, [[0.5] * 18])
