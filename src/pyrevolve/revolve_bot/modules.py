"""Revolve's body modules: the core, bricks, active hinges and sensors, with their exact
geometry, masses and attachment slots (Revolve's pyrevolve/revolve_bot/revolve_module.py and
the Gazebo models in its models/ folder).

A module's frame has its centre at the origin. A *slot* is a point on the module's surface
with an outward normal and a tangent; a child attaches with its back slot on the parent's
slot, normals opposed and tangents aligned after turning the child's tangent by the module's
``orientation`` (degrees) about its back-slot normal. Slot numbers: 0 back, 1 front, 2 left,
3 right (``S``, ``N``, ``E``, ``W`` in link names, as Revolve's older enum spells them).
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import ClassVar

from ..errors import RevolveError
from ..SDF.math import Vector3

__all__ = [
    "MODULE_TYPES",
    "ActiveHingeModule",
    "Box",
    "BrickModule",
    "BrickSensorModule",
    "CoreModule",
    "RevolveModule",
    "RobotError",
    "Slot",
    "TouchSensorModule",
]

SLOT_LETTERS = {0: "S", 1: "N", 2: "E", 3: "W"}  # back, front, left, right
DEFAULT_RGB = (0.5, 0.5, 0.5)
_UP = Vector3(0.0, 0.0, 1.0)
_ZERO = Vector3()


class RobotError(RevolveError, ValueError):
    """A robot description that cannot be built (names the module id and YAML path)."""


@dataclass(frozen=True)
class Slot:
    """An attachment point: position, outward normal and tangent, in the part's frame."""

    position: Vector3
    normal: Vector3
    tangent: Vector3 = _UP


@dataclass(frozen=True)
class Box:
    """A collision box of a module part: full size, mass, centre offset in the part frame."""

    size: Vector3
    mass: float
    offset: Vector3 = _ZERO


def _box_slots(h: float) -> dict[int, Slot]:
    return {
        0: Slot(Vector3(0.0, -h, 0.0), Vector3(0.0, -1.0, 0.0)),
        1: Slot(Vector3(0.0, h, 0.0), Vector3(0.0, 1.0, 0.0)),
        2: Slot(Vector3(h, 0.0, 0.0), Vector3(1.0, 0.0, 0.0)),
        3: Slot(Vector3(-h, 0.0, 0.0), Vector3(-1.0, 0.0, 0.0)),
    }


@dataclass
class RevolveModule:
    """A body part. ``children`` maps a slot number to the module attached there."""

    id: str
    orientation: float = 0.0  # degrees about the back-slot normal
    rgb: tuple[float, float, float] | None = None
    children: dict[int, RevolveModule] = field(default_factory=dict)
    substrate_coordinates: tuple[int, int] | None = field(default=None, compare=False)

    TYPE: ClassVar[str] = ""
    ALIASES: ClassVar[tuple[str, ...]] = ()
    CHILD_SLOTS: ClassVar[tuple[int, ...]] = ()
    BACK: ClassVar[Slot | None] = None  # the slot this module attaches with

    @property
    def color(self) -> tuple[float, float, float]:
        return self.rgb if self.rgb is not None else DEFAULT_RGB

    def iter_children(self) -> Iterator[tuple[int, RevolveModule]]:
        """(slot, child) pairs in slot order."""
        for slot in sorted(self.children):
            yield slot, self.children[slot]

    def walk(self) -> Iterator[RevolveModule]:
        """This module and all its descendants, depth first in slot order."""
        yield self
        for _, child in self.iter_children():
            yield from child.walk()

    def has_children(self) -> bool:
        return bool(self.children)

    def is_sensor(self) -> bool:
        return False


class CoreModule(RevolveModule):
    """The core (``Core``/``CoreComponent``): 0.089 × 0.089 × 0.045 m, 90 g, four slots."""

    TYPE = "CoreComponent"
    ALIASES = ("Core",)
    CHILD_SLOTS = (0, 1, 2, 3)
    BOX = Box(Vector3(0.089, 0.089, 0.045), 0.090)
    SLOTS = _box_slots(0.0445)


class BrickModule(RevolveModule):
    """A passive brick: 0.041 × 0.041 × 0.0355 m, 10.2 g; slot 0 faces the parent."""

    TYPE = "FixedBrick"
    CHILD_SLOTS = (1, 2, 3)
    BOX = Box(Vector3(0.041, 0.041, 0.0355), 0.0102)
    SLOTS = _box_slots(0.019)
    BACK = SLOTS[0]


class BrickSensorModule(BrickModule):
    """A brick-shaped sensor part (Revolve's ``FixedBrickSensor``): brick geometry, no mass,
    and a contact sensor (1 value: touching or not)."""

    TYPE = "FixedBrickSensor"
    BOX = Box(Vector3(0.041, 0.041, 0.0355), 0.0)

    def is_sensor(self) -> bool:
        return True


class TouchSensorModule(RevolveModule):
    """A touch sensor plate: 0.0041 × 0.031 × 0.0155 m, 3 g; a contact sensor (1 value)."""

    TYPE = "TouchSensor"
    BOX = Box(Vector3(0.0041, 0.031, 0.0155), 0.003)
    BACK = Slot(Vector3(-0.005, 0.0, 0.0), Vector3(-1.0, 0.0, 0.0), Vector3(0.0, 1.0, 0.0))

    def is_sensor(self) -> bool:
        return True


class ActiveHingeModule(RevolveModule):
    """A motorised hinge: a frame on the parent side and a servo on the child side.

    The joint sits 8.5 mm behind the servo origin and turns about the servo's local y axis,
    so orientation 0 bends the limb up and down and 90 swings it sideways. Range ±π/4,
    torque limit 0.17658 N·m, velocity limit 5.236 rad/s (the values Revolve's SDF carries).
    """

    TYPE = "ActiveHinge"
    CHILD_SLOTS = (1,)
    FRAME = Box(Vector3(0.022, 0.03575, 0.010), 0.0017)
    FRAME_BACK = Slot(Vector3(-0.011, 0.0, 0.0), Vector3(-1.0, 0.0, 0.0))
    FRAME_FRONT = Slot(Vector3(0.010 - 0.0091, 0.0, 0.0), Vector3(1.0, 0.0, 0.0))
    SERVO = Box(Vector3(0.0245, 0.02575, 0.015), 0.009, Vector3(0.002375, 0.0, 0.0))
    SERVO2 = Box(Vector3(0.001, 0.034, 0.034), 0.0, Vector3(0.01175, 0.001, 0.0))
    SERVO_BACK = Slot(Vector3(-0.01225, 0.0, 0.0), Vector3(-1.0, 0.0, 0.0))
    SERVO_FRONT = Slot(Vector3(0.002375 + 0.01225, 0.0, 0.0), Vector3(1.0, 0.0, 0.0))
    JOINT_OFFSET = Vector3(-0.0085, 0.0, 0.0)
    JOINT_AXIS = Vector3(0.0, 1.0, 0.0)
    LIMIT = 0.7853981633974483  # π/4
    EFFORT = 0.17658
    VELOCITY = 5.235988
    BACK = FRAME_BACK


MODULE_TYPES: dict[str, type[RevolveModule]] = {}
for _cls in (CoreModule, BrickModule, BrickSensorModule, TouchSensorModule, ActiveHingeModule):
    MODULE_TYPES[_cls.TYPE] = _cls
    for _alias in _cls.ALIASES:
        MODULE_TYPES[_alias] = _cls
