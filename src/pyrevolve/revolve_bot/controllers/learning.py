"""Brains that learn while the robot lives in the world, as Revolve's C++ plugin ran them.

Revolve's learning controllers (``bo-cpg``'s DifferentialCPG with its Bayesian optimiser,
``rlpower-splines``' RLPower) try one set of parameters for an *evaluation period*, score the
robot's movement with Revolve's ``Evaluator`` (cpprevolve/revolve/gazebo/brains/Evaluator.cpp),
then move on to the next set. `LearningBrain` is that loop's shared part: it sees the robot
through `RobotBody` (its pose, and a reset to its start pose), keeps a `history` of
`Evaluation`\\ s, logs each one, and knows the best parameters so far.
"""

from __future__ import annotations

import abc
import itertools
import logging
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from ...SDF.math import Pose
from .brains import RuntimeBrain

__all__ = ["Evaluation", "Evaluator", "LearningBrain", "RobotBody"]

log = logging.getLogger("pyrevolve.learning")


class RobotBody(Protocol):
    """What a learning brain sees of its robot (the robot controller provides it)."""

    name: str

    def pose(self) -> Pose:
        """The world pose of the robot's model frame."""

    def reset_pose(self) -> None:
        """Put the robot back where it was inserted, at rest (Revolve's reset_robot_position)."""


@dataclass(frozen=True)
class Evaluation:
    """One evaluation period: which, when it ended, its fitness, and the parameters tried."""

    index: int
    time: float
    fitness: float
    best_fitness: float
    parameters: tuple[float, ...]


class Evaluator:
    """Revolve's fitness of one evaluation period, from the robot's poses.

    ``gait``: the planar distance between the last two poses seen, over the evaluation rate
    (Revolve's formula, kept as is). ``directed`` (Revolve's default): the progress along the
    heading the robot started with (its yaw − π/2), divided by 1 + the angle between that
    heading and the direction it went, minus 0.01 × its distance from the heading line, the
    whole scaled by |progress| / path length; the path is sampled every ``evaluation_rate ·
    step_saving_rate`` seconds.
    """

    def __init__(
        self, evaluation_rate: float, step_saving_rate: float = 0.1, kind: str = "directed"
    ):
        if not evaluation_rate > 0:
            raise ValueError(f"evaluation_rate must be positive, got {evaluation_rate}")
        if kind not in ("directed", "gait"):
            raise ValueError(f"unknown locomotion type {kind!r} (directed, gait)")
        self.rate = evaluation_rate
        self.saving_rate = step_saving_rate
        self.kind = kind
        self.start: Pose | None = None
        self.previous: Pose | None = None
        self.current: Pose | None = None
        self.path: list[Pose] = []
        self._last_sample = -1.0

    def update(self, pose: Pose, time: float) -> None:
        """Called every controller tick with the robot's pose."""
        self.previous, self.current = self.current, pose
        if self.start is None:
            self.start = pose
        if self._last_sample < 0 or time - self._last_sample > self.rate * self.saving_rate:
            self.path.append(pose)
            self._last_sample = time

    def reset(self) -> None:
        """A new evaluation period starts where the robot is now."""
        self.path = [self.current] if self.current is not None else []
        self.start = self.current
        self._last_sample = -1.0 if self.current is None else self._last_sample

    def fitness(self) -> float:
        if self.current is None or self.start is None:
            return 0.0
        if self.kind == "gait":
            previous = self.previous or self.current
            return _planar(previous, self.current) / self.rate
        return self._directed()

    def _directed(self) -> float:
        start, now = self.start, self.current
        assert start is not None and now is not None
        points = [*self.path, now]
        path_length = sum(_planar(a, b) for a, b in itertools.pairwise(points))
        if path_length == 0:
            return 0.0
        beta0 = start.rotation.get_rpy()[2] - math.pi / 2
        if beta0 < -math.pi:
            beta0 = 2 * math.pi - abs(beta0)
        x0, y0 = start.position.x, start.position.y
        x1, y1 = now.position.x, now.position.y
        beta1 = math.atan2(y1 - y0, x1 - x0)
        if abs(beta1 - beta0) > math.pi:
            alpha = 2 * math.pi - abs(beta1) - abs(beta0)
        else:
            alpha = abs(beta1 - beta0)
        a = math.tan(beta0)
        b = y0 - a * x0
        xp = (a * (y1 - b) + x1) / (a * a + 1)  # the projection onto the heading line
        yp = a * xp + b
        projection = math.hypot(x0 - xp, y0 - yp)
        if alpha > math.pi / 2:
            projection = -projection
        penalty = 0.01 * math.hypot(x1 - xp, y1 - yp)
        return abs(projection) / path_length * (projection / (alpha + 1.0) - penalty)


def _planar(a: Pose, b: Pose) -> float:
    return math.hypot(a.position.x - b.position.x, a.position.y - b.position.y)


class LearningBrain(RuntimeBrain):
    """A brain that tries parameters for ``evaluation_rate`` seconds each and learns.

    Subclasses implement `next_parameters` (what to try next, given the history) and
    `apply_parameters` (make the controller use them). This class runs the periods: the first
    update applies the first parameters; each later period's end scores it, logs it, and asks
    for the next. When `budget` evaluations are done the best parameters stay in use.
    """

    def __init__(self, *, evaluation_rate: float, budget: int, evaluator: Evaluator):
        self.evaluation_rate = float(evaluation_rate)
        self.budget = int(budget)
        self.evaluator = evaluator
        self.robot: RobotBody | None = None
        self.history: list[Evaluation] = []
        self.best_parameters: tuple[float, ...] | None = None
        self.best_fitness = -math.inf
        self.current: tuple[float, ...] | None = None
        self.reset_robot = False
        self._period_start: float | None = None

    def attach(self, robot: RobotBody) -> None:
        self.robot = robot

    def __getstate__(self) -> dict[str, object]:
        """Copies and pickles hold the learning state, not the robot it is attached to."""
        state = self.__dict__.copy()
        state.pop("robot", None)
        return state

    @property
    def finished(self) -> bool:
        return len(self.history) >= self.budget

    @abc.abstractmethod
    def next_parameters(self) -> Sequence[float]:
        """The parameters to try in the next evaluation period."""

    @abc.abstractmethod
    def apply_parameters(self, parameters: Sequence[float]) -> None:
        """Make the controller use ``parameters`` from now on."""

    @abc.abstractmethod
    def control(self, inputs: np.ndarray, time: float, step: float) -> np.ndarray:
        """The motor outputs in [0, 1] of the parameters in use."""

    def update(self, inputs: np.ndarray, time: float, step: float) -> np.ndarray:
        if self.robot is not None:
            self.evaluator.update(self.robot.pose(), time)
        if self._period_start is None:
            self._start_period(time, fresh=self.current is None)
        elif time - self._period_start > self.evaluation_rate and not self.finished:
            self._record(time)
            if self.reset_robot and self.robot is not None:
                self.robot.reset_pose()
            self._start_period(time)
        return self.control(inputs, time, step)

    def _start_period(self, time: float, fresh: bool = True) -> None:
        if not fresh:  # after a world reset: the same parameters again, from the start
            assert self.current is not None
            parameters = self.current
        elif self.finished:
            assert self.best_parameters is not None
            parameters = self.best_parameters
        else:
            parameters = tuple(float(v) for v in self.next_parameters())
        self.current = parameters
        self.apply_parameters(parameters)
        self.evaluator.reset()
        self._period_start = time

    def _record(self, time: float) -> None:
        assert self.current is not None
        fitness = float(self.evaluator.fitness())
        if fitness > self.best_fitness:
            self.best_fitness, self.best_parameters = fitness, self.current
        evaluation = Evaluation(len(self.history), time, fitness, self.best_fitness, self.current)
        self.history.append(evaluation)
        name = self.robot.name if self.robot is not None else "robot"
        log.info(
            "%s evaluation %d/%d at t=%.1f s: fitness %.6g, best %.6g",
            name,
            evaluation.index + 1,
            self.budget,
            time,
            fitness,
            self.best_fitness,
        )

    def reset(self) -> None:
        """The world was reset: the current period starts again (the history is kept)."""
        self._period_start = None
        self.evaluator = type(self.evaluator)(
            self.evaluator.rate, self.evaluator.saving_rate, self.evaluator.kind
        )
