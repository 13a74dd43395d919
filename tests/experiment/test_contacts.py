"""Ground contacts reach the RobotManager of every evaluation, as Revolve's managers got them.

What counts (`World.contact_count`): the contact points between the robot and other models,
one count per pose sample. The fitness `floor_is_lava` and the `contacts` measure read them.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from pyrevolve.errors import SimulationError
from pyrevolve.evolution.robot_manager import RobotManager
from pyrevolve.experiment import evaluation
from pyrevolve.experiment.evaluation import ROBOT_MODEL, SimulationSettings, evaluate
from pyrevolve.experiment.learning import evaluate_weights_batch
from pyrevolve.revolve_bot import RevolveBot

ROOT = Path(__file__).resolve().parents[2]
SPIDER = (ROOT / "experiments" / "examples" / "yaml" / "spider.yaml").read_text()
SPIDER_MODULES = 17  # core, 8 bricks, 8 hinges: Revolve's absolute_size
SETTINGS = SimulationSettings(
    world=str(ROOT / "worlds" / "plane.world"),
    model_path=(str(ROOT / "models"),),
    evaluation_time=3.0,
    fitness="floor_is_lava",
)


@pytest.fixture
def managers(monkeypatch: pytest.MonkeyPatch) -> list[RobotManager]:
    """Every RobotManager the evaluations make, to read what they recorded."""
    made: list[RobotManager] = []

    class Recording(RobotManager):
        def __init__(self, *args: Any, **kwargs: Any) -> None:
            super().__init__(*args, **kwargs)
            made.append(self)

    monkeypatch.setattr(evaluation, "RobotManager", Recording)
    return made


def with_brain(brain: dict[str, Any]) -> str:
    data = yaml.safe_load(SPIDER)
    data["brain"] = brain
    return yaml.safe_dump(data)


def test_a_walking_spider_records_its_ground_contacts(managers: list[RobotManager]) -> None:
    result = evaluate(SPIDER, SETTINGS)
    (manager,) = managers
    assert result.status == "ok"
    counts = list(manager._contacts)
    # one report per pose sample: 3 s at 5 Hz
    assert len(counts) == len(manager._positions) == manager.speed_window == 15
    # it always has a foot (or more) on the ground, and never more than a few points:
    # measured 2–7 per sample, 52 in all
    assert min(counts) >= 1 and max(counts) <= 8
    assert result.behaviour["contacts"] == sum(counts) / SPIDER_MODULES > 1.0


def test_floor_is_lava_is_revolves_formula_on_the_recorded_contacts(
    managers: list[RobotManager],
) -> None:
    result = evaluate(SPIDER, SETTINGS)
    (manager,) = managers
    # Revolve: h = displacement_velocity_hill (y progress per second over the window),
    # c = max(sum(_contacts) / absolute_size, 0.0001), fitness = h / c if h >= 0 else h * c
    first, last = manager._positions[0], manager._positions[-1]
    h = (last.y - first.y) / (manager._times[-1] - manager._times[0])
    c = max(sum(manager._contacts) / SPIDER_MODULES, 0.0001)
    expected = h / c if h >= 0 else h * c
    assert c > 1.0  # the contacts matter: not the 0.0001 of a robot that never touched
    assert result.fitness == pytest.approx(expected, rel=1e-12)
    assert result.fitness == pytest.approx(-0.0336, abs=1e-4)  # spider walks towards −y


def test_a_robot_resting_on_its_core_touches_at_the_core_boxs_four_corners(
    managers: list[RobotManager],
) -> None:
    # fixed at 0 rad the spider is flat: it rests on its core, the tallest box
    result = evaluate(with_brain({"type": "fixed-angle", "angle": 0.0}), SETTINGS)
    (manager,) = managers
    assert list(manager._contacts) == [4] * 15
    assert result.behaviour["contacts"] == pytest.approx(4 * 15 / SPIDER_MODULES)


def test_learning_batches_record_the_same_contacts_as_evaluate() -> None:
    n = len(yaml.safe_load(SPIDER)["brain"]["controller"]["weights"])
    weight_sets = np.random.default_rng(7).uniform(0.0, 1.0, (3, n)).tolist()
    batched = evaluate_weights_batch(SPIDER, SETTINGS, weight_sets, nthread=2)
    single = evaluate_weights_batch(SPIDER, SETTINGS, weight_sets, batch=False)
    assert batched == single  # bitwise: floor_is_lava reads the contacts
    assert all(v is not None and abs(v) > 1e-4 for v in batched)


def test_contact_count_is_the_robots_contacts_with_other_models() -> None:
    robot = RevolveBot()
    robot.load_yaml(SPIDER)
    body = evaluation._body_world(robot, SETTINGS)  # the world evaluations fork
    assert body.world is not None
    world = body.world.fork()
    seen = 0
    for _ in range(10):
        world.run_for(0.3)
        count = world.contact_count(ROBOT_MODEL)  # collision detection only, after a step
        expected = [c for c in world.contacts(ROBOT_MODEL) if c.model1 != c.model2]  # forward
        assert count == len(expected)
        # the ground sees the same contacts from its side
        assert world.contact_count("tol_ground") == len(expected)
        seen += len(expected)
    assert seen > 0
    with pytest.raises(SimulationError, match="no model named 'nobody'"):
        world.contact_count("nobody")


def test_counting_contacts_leaves_the_simulation_bitwise_the_same() -> None:
    robot = RevolveBot()
    robot.load_yaml(SPIDER)
    body = evaluation._body_world(robot, SETTINGS)
    assert body.world is not None
    plain, counted = body.world.fork(), body.world.fork()
    counts: list[int] = []
    counted.add_callback(lambda w: counts.append(w.contact_count(ROBOT_MODEL)), 0.2)
    plain.run_for(3.0)
    counted.run_for(3.0)
    assert len(counts) == 15 and sum(counts) > 0
    np.testing.assert_array_equal(plain.data.qpos, counted.data.qpos)
    np.testing.assert_array_equal(plain.data.qvel, counted.data.qvel)
