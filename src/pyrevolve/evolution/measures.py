"""Behavioural measures of a robot's recent trajectory (Revolve's ``tol.manage.measures``).

Every measure reads a `RobotManager` window. Distances are in the ground plane (x, y) unless
stated otherwise; velocities are metres per simulated second. They never raise on an empty or
one-sample window: they report no motion (0) instead, except `head_balance` (``None``).
"""

from __future__ import annotations

import math
from collections.abc import ItemsView, Mapping
from typing import TYPE_CHECKING, Any

from pyrevolve.SDF.math import Vector3

if TYPE_CHECKING:
    from pyrevolve.evolution.robot_manager import RobotManager

__all__ = [
    "BehaviouralMeasurements",
    "contacts",
    "displacement",
    "displacement_vanilla",
    "displacement_velocity",
    "displacement_velocity_hill",
    "head_balance",
    "path_length",
    "velocity",
]


def velocity(robot_manager: RobotManager) -> float:
    """Mean speed along the path: path length over elapsed time in the window (0 if no time)."""
    return robot_manager._dist / robot_manager._time if robot_manager._time > 0 else 0.0


def displacement(robot_manager: RobotManager) -> tuple[Vector3, float]:
    """(last − first position, last − first time) of the window; (zero, 0.0) when empty."""
    if not robot_manager._positions:
        return Vector3(), 0.0
    return (
        robot_manager._positions[-1] - robot_manager._positions[0],
        robot_manager._times[-1] - robot_manager._times[0],
    )


def displacement_vanilla(robot_manager: RobotManager) -> float:
    """Straight-line ground distance between the window's first and last positions."""
    d, _ = displacement(robot_manager)
    return math.hypot(d.x, d.y)


def path_length(robot_manager: RobotManager) -> float:
    """Ground distance travelled along the path in the window (the sum of the steps)."""
    return robot_manager._dist


def displacement_velocity(robot_manager: RobotManager) -> float:
    """Straight-line ground speed: `displacement_vanilla` over the window's time span."""
    d, dt = displacement(robot_manager)
    return math.hypot(d.x, d.y) / dt if dt > 0 else 0.0


def displacement_velocity_hill(robot_manager: RobotManager) -> float:
    """Progress along +y per second (Revolve's hill-climbing worlds slope up along +y)."""
    d, dt = displacement(robot_manager)
    return d.y / dt if dt > 0 else 0.0


def head_balance(robot_manager: RobotManager) -> float | None:
    """1 − mean(|roll| + |pitch|)/360°: 1.0 for a core that stays level; None if no samples."""
    n = len(robot_manager._orientations)
    if n == 0:
        return None
    tilt = sum(abs(o[0]) + abs(o[1]) for o in robot_manager._orientations)
    return 1.0 - math.degrees(tilt) / (n * 180.0 * 2.0)


def _absolute_size(robot: Any, robot_manager: RobotManager) -> int:
    measurements = getattr(robot, "_morphological_measurements", None)
    size = getattr(measurements, "absolute_size", None)
    if size is None:
        size = robot.size() if hasattr(robot, "size") else robot_manager.size
    return int(size)


def contacts(robot_manager: RobotManager, robot: Any = None) -> float:
    """Ground contacts summed over the window, per module of the body (Revolve's formula).

    The simulations record, with every pose sample, the number of contact points between the
    robot and other models (`RobotManager.update`), so this is the sum of those counts over
    the window's samples divided by the body size: e.g. a robot resting on 4 points over a
    150-sample window with 17 modules gives 4·150/17 ≈ 35. It grows with the window's length
    and the pose update frequency, as Revolve's did with its window. The body size is
    ``robot._morphological_measurements.absolute_size`` (bricks + hinges + core) as in
    Revolve; when those measurements were not computed it falls back to ``robot.size()``.
    ``robot`` defaults to the manager's robot. Revolve warned its counts could be too low
    when the simulation ran fast (Gazebo's contact messages were dropped); here none is lost.
    """
    if robot is None:
        robot = robot_manager.robot
    size = _absolute_size(robot, robot_manager)
    return sum(robot_manager._contacts) / max(size, 1)


def _add(a: Any, b: Any) -> Any:
    return None if a is None or b is None else a + b


def _div(a: Any, n: float) -> Any:
    return None if a is None else a / n


class BehaviouralMeasurements:
    """All behavioural measures of one evaluation, as one record.

    ``displacement`` is the ``(Vector3, dt)`` pair of `displacement`; the other fields are
    floats. ``a + b`` and ``a / n`` work field by field so evaluations can be averaged; a field
    that is ``None`` in either operand (e.g. ``head_balance`` of an empty window) stays ``None``.
    Built with no manager, every field is ``None``.
    """

    SCALAR_FIELDS = (
        "velocity",
        "displacement_velocity",
        "displacement_velocity_hill",
        "head_balance",
        "contacts",
    )

    def __init__(self, robot_manager: RobotManager | None = None, robot: Any = None) -> None:
        self.velocity: float | None = None
        self.displacement: tuple[Vector3, float] | None = None
        self.displacement_velocity: float | None = None
        self.displacement_velocity_hill: float | None = None
        self.head_balance: float | None = None
        self.contacts: float | None = None
        if robot_manager is not None:
            self.velocity = velocity(robot_manager)
            self.displacement = displacement(robot_manager)
            self.displacement_velocity = displacement_velocity(robot_manager)
            self.displacement_velocity_hill = displacement_velocity_hill(robot_manager)
            self.head_balance = head_balance(robot_manager)
            self.contacts = contacts(robot_manager, robot)

    @classmethod
    def zero(cls) -> BehaviouralMeasurements:
        """All zeros: the starting value for summing evaluations."""
        b = cls()
        for name in cls.SCALAR_FIELDS:
            setattr(b, name, 0.0)
        b.displacement = (Vector3(), 0.0)
        return b

    def __add__(self, other: BehaviouralMeasurements) -> BehaviouralMeasurements:
        if not isinstance(other, BehaviouralMeasurements):
            return NotImplemented
        b = BehaviouralMeasurements()
        for name in self.SCALAR_FIELDS:
            setattr(b, name, _add(getattr(self, name), getattr(other, name)))
        if self.displacement is not None and other.displacement is not None:
            b.displacement = (
                self.displacement[0] + other.displacement[0],
                self.displacement[1] + other.displacement[1],
            )
        return b

    def __truediv__(self, n: float) -> BehaviouralMeasurements:
        if not isinstance(n, int | float):
            return NotImplemented
        b = BehaviouralMeasurements()
        for name in self.SCALAR_FIELDS:
            setattr(b, name, _div(getattr(self, name), n))
        if self.displacement is not None:
            b.displacement = (self.displacement[0] / n, self.displacement[1] / n)
        return b

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, BehaviouralMeasurements):
            return NotImplemented
        return self.to_dict() == other.to_dict()

    __hash__ = None  # type: ignore[assignment]  (mutable)

    def __repr__(self) -> str:
        fields = ", ".join(f"{k}={v!r}" for k, v in self.to_dict().items())
        return f"BehaviouralMeasurements({fields})"

    def items(self) -> ItemsView[str, float | None]:
        """The scalar measures by name, as Revolve writes them to ``behavior_desc_*.txt``.

        Like Revolve's, this leaves out ``displacement`` (a vector and a time, not a number).
        """
        return {name: getattr(self, name) for name in self.SCALAR_FIELDS}.items()

    def to_dict(self) -> dict[str, Any]:
        """A JSON-ready dict; ``displacement`` becomes ``{"x", "y", "z", "t"}`` (or None)."""
        out: dict[str, Any] = {"velocity": self.velocity}
        if self.displacement is None:
            out["displacement"] = None
        else:
            vec, dt = self.displacement
            out["displacement"] = {"x": vec.x, "y": vec.y, "z": vec.z, "t": dt}
        for name in self.SCALAR_FIELDS[1:]:
            out[name] = getattr(self, name)
        return out

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> BehaviouralMeasurements:
        """Inverse of `to_dict`; missing keys become None."""
        b = cls()
        for name in cls.SCALAR_FIELDS:
            setattr(b, name, data.get(name))
        d = data.get("displacement")
        if d is not None:
            b.displacement = (Vector3(d["x"], d["y"], d["z"]), d["t"])
        return b
