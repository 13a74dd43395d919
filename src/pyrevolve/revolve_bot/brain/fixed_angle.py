"""The ``fixed-angle`` brain: every hinge holds one angle."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from lxml import etree

from .base import Brain, number, rv

if TYPE_CHECKING:
    from ..revolve_bot import RevolveBot

__all__ = ["BrainFixedAngle"]


class BrainFixedAngle(Brain):
    """All motors hold ``angle`` (radians, clamped to the joint range; 0 = straight)."""

    TYPE = "fixed-angle"
    CONTROLLER_TYPE = "fixed-angle"

    def __init__(self, angle: float = 0.0):
        self.angle = float(angle)

    @classmethod
    def parse(cls, data: Mapping[str, Any], path: str) -> BrainFixedAngle:
        return cls(number(data.get("angle", 0.0), f"{path}.angle"))

    def to_yaml(self) -> dict[str, Any]:
        return {"type": self.TYPE, "angle": self.angle}

    def controller_element(self, robot: RevolveBot) -> etree._Element:
        return rv("controller", type="fixed-angle", angle=self.angle)
