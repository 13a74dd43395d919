"""Fixtures for the evaluation tests: a stand-in robot and a RobotManager factory."""

from __future__ import annotations

import math
from collections.abc import Callable
from types import SimpleNamespace
from typing import Any

import pytest

from pyrevolve.evolution import RobotManager
from pyrevolve.SDF.math import Pose, Vector3


class FakeRobot:
    """The parts of a RevolveBot the managers and measures use."""

    def __init__(self, id: Any = "robot-1", size: int = 5, absolute_size: int | None = 5):
        self.id = id
        self._size = size
        self._morphological_measurements = (
            None if absolute_size is None else SimpleNamespace(absolute_size=absolute_size)
        )

    def size(self) -> int:
        return self._size


@pytest.fixture
def fake_robot() -> type[FakeRobot]:
    """The stand-in robot class, to build robots with other ids or sizes."""
    return FakeRobot


@pytest.fixture
def robot() -> FakeRobot:
    return FakeRobot()


@pytest.fixture
def make_rm(robot: FakeRobot) -> Callable[..., RobotManager]:
    """``make_rm(evaluation_time=30, pose_update_frequency=5, warmup_time=0, ...)``."""

    def make(
        evaluation_time: float = 30.0,
        pose_update_frequency: float = 5.0,
        warmup_time: float = 0.0,
        bot: Any = None,
        start: Vector3 | None = None,
        t0: float = 0.0,
        battery_level: float = 0.0,
    ) -> RobotManager:
        conf = SimpleNamespace(
            evaluation_time=evaluation_time,
            pose_update_frequency=pose_update_frequency,
            warmup_time=warmup_time,
        )
        position = Vector3() if start is None else start
        return RobotManager(conf, bot or robot, position, t0, battery_level=battery_level)

    return make


class Paths:
    """Synthetic trajectories fed through ``RobotManager.update``, with known answers."""

    def __init__(self, make_rm: Callable[..., RobotManager]):
        self.make_rm = make_rm

    def straight_line(
        self,
        speed: float = 0.1,
        direction: tuple[float, float] = (0.6, 0.8),
        n: int = 8,
        dt: float = 0.25,
        yaw: float = 0.0,
        **conf: Any,
    ) -> RobotManager:
        """Samples from t = 0 (at the start) to n·dt, at constant speed along ``direction``."""
        rm = self.make_rm(pose_update_frequency=1 / dt, **conf)
        ux, uy = direction
        for k in range(n + 1):
            t = k * dt
            rm.update(t, Pose.from_xyz_rpy(speed * t * ux, speed * t * uy, 0.05, yaw=yaw))
        return rm

    def circle(
        self, radius: float = 1.0, fraction: float = 0.25, n: int = 90, **conf: Any
    ) -> RobotManager:
        """Walking counter-clockwise around the origin, facing along the path, 1 sample/s."""
        conf.setdefault("evaluation_time", float(n + 1))  # the window holds every sample
        rm = self.make_rm(start=Vector3(radius, 0.0, 0.0), pose_update_frequency=1.0, **conf)
        for k in range(n + 1):
            theta = 2 * math.pi * fraction * k / n
            x, y = radius * math.cos(theta), radius * math.sin(theta)
            rm.update(float(k), Pose.from_xyz_rpy(x, y, 0.05, yaw=theta + math.pi / 2))
        return rm

    def standing(self, n: int = 20) -> RobotManager:
        rm = self.make_rm(start=Vector3(0.3, -0.2, 0.05))
        for k in range(n + 1):
            rm.update(0.2 * k, Pose.from_xyz_rpy(0.3, -0.2, 0.05, yaw=1.0))
        return rm

    def spin(
        self, turns: float = 1.0, n: int = 36, pitch: float = 0.0, clockwise: bool = False
    ) -> RobotManager:
        """Turning on the spot by ``turns`` full turns in n equal steps, 1 sample/s."""
        rm = self.make_rm(evaluation_time=float(n + 1), pose_update_frequency=1.0)
        sign = -1.0 if clockwise else 1.0
        for k in range(n + 1):
            yaw = sign * 2 * math.pi * turns * k / n
            rm.update(float(k), Pose.from_xyz_rpy(0.0, 0.0, 0.05, pitch=pitch, yaw=yaw))
        return rm


@pytest.fixture
def paths(make_rm: Callable[..., RobotManager]) -> Paths:
    return Paths(make_rm)
