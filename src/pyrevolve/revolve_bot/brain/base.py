"""Brain descriptions as a robot's YAML holds them, and the SDF elements they become.

A brain here is data: what kind of controller a robot carries and its parameters. The
simulation runs it through `pyrevolve.revolve_bot.controllers`, which reads the SDF that
`controller_element` writes, as Revolve's C++ plugin did.
"""

from __future__ import annotations

import abc
from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any, ClassVar

from lxml import etree

from ..modules import RobotError

if TYPE_CHECKING:
    from ..revolve_bot import RevolveBot

__all__ = ["RV", "RV_NS", "Brain", "UnsupportedBrain", "clean_value", "rv"]

RV_NS = "https://github.com/ci-group/revolve"
RV = f"{{{RV_NS}}}"


def rv(tag: str, attrib: Mapping[str, object] | None = None, **extra: object) -> etree._Element:
    """An ``rv:`` element with string attributes."""
    el = etree.Element(RV + tag, nsmap={"rv": RV_NS})
    for key, value in {**(attrib or {}), **extra}.items():
        el.set(key, format_value(value))
    return el


def format_value(value: object) -> str:
    """Attribute text: booleans as Revolve's ``true``/``false``, floats exactly (repr)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, list | tuple):
        return ";".join(format_value(v) for v in value)
    return str(value)


def clean_value(value: Any) -> Any:
    """Revolve's example files write ``false;`` and ``0.707;``: YAML reads those as strings,
    and the C++ side compared them with ``== "true"`` (so ``true;`` meant false). Here the
    trailing semicolon is dropped and the text read as the bool or number it spells."""
    if not isinstance(value, str):
        return value
    text = value.strip().rstrip(";").strip()
    low = text.lower()
    if low in ("true", "false"):
        return low == "true"
    try:
        number = float(text)
    except ValueError:
        return text
    return int(number) if number.is_integer() and "." not in text and "e" not in low else number


def brain_type(data: Mapping[str, Any]) -> str:
    """The YAML ``brain.type``; Revolve's default is a neural network."""
    return str(data.get("type", "neural-network"))


class Brain(abc.ABC):
    """Base class; ``TYPE`` is the YAML ``brain.type`` a subclass reads."""

    TYPE: ClassVar[str] = ""
    REGISTRY: ClassVar[dict[str, type[Brain]]] = {}
    LEARNER_TYPE: ClassVar[str] = "offline"
    CONTROLLER_TYPE: ClassVar[str] = ""

    def __init_subclass__(cls, **kwargs: object) -> None:
        super().__init_subclass__(**kwargs)
        if cls.TYPE:
            Brain.REGISTRY[cls.TYPE] = cls

    @staticmethod
    def from_yaml(data: Mapping[str, Any] | None, path: str = "brain") -> Brain | None:
        """The brain of a robot YAML (``None`` when the robot has none)."""
        if data is None:
            return None
        if not isinstance(data, Mapping):
            raise RobotError(f"{path}: expected a mapping, got {type(data).__name__}")
        kind = brain_type(data)
        return Brain.REGISTRY.get(kind, UnsupportedBrain).parse(data, path)

    @classmethod
    @abc.abstractmethod
    def parse(cls, data: Mapping[str, Any], path: str) -> Brain:
        """The brain a YAML mapping describes (``path`` names it in errors)."""

    @abc.abstractmethod
    def to_yaml(self) -> dict[str, Any]:
        """The brain as a YAML mapping, as ``parse`` reads it."""

    def validate(self, robot: RevolveBot) -> None:  # noqa: B027 (most brains fit any body)
        """Check the brain against the body (e.g. the CPG weight count); raises RobotError."""

    def learner_element(self) -> etree._Element:
        return rv("learner", type=self.LEARNER_TYPE)

    def controller_element(self, robot: RevolveBot) -> etree._Element:
        return rv("controller", type=self.CONTROLLER_TYPE)

    def __eq__(self, other: object) -> bool:
        return type(self) is type(other) and self.to_yaml() == other.to_yaml()  # type: ignore[attr-defined]

    def __hash__(self) -> int:
        return hash(self.TYPE)


class UnsupportedBrain(Brain):
    """A brain type this implementation has no controller for (e.g. ``cpg-target``). It is
    kept verbatim for saving; in the simulation the robot's motors hold their position and a
    warning says so."""

    LEARNERS: ClassVar[dict[str, tuple[str, str]]] = {
        "cpg-target": ("offline", "cpg-target"),
    }

    def __init__(self, kind: str, data: dict[str, Any]):
        self.kind = kind
        self.data = data

    @classmethod
    def parse(cls, data: Mapping[str, Any], path: str) -> UnsupportedBrain:
        return cls(brain_type(data), dict(data))

    def to_yaml(self) -> dict[str, Any]:
        return dict(self.data)

    def learner_element(self) -> etree._Element:
        learner = self.LEARNERS.get(self.kind, ("offline", self.kind))[0]
        return rv("learner", type=learner)

    def controller_element(self, robot: RevolveBot) -> etree._Element:
        controller = self.LEARNERS.get(self.kind, ("offline", self.kind))[1]
        return rv("controller", type=controller, unsupported="true", brain=self.kind)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, UnsupportedBrain) and (self.kind, self.data) == (
            other.kind,
            other.data,
        )

    def __hash__(self) -> int:
        return hash(self.kind)


def number(value: Any, path: str, cast: Callable[[Any], float] = float) -> float:
    """A numeric YAML value (``0.707;`` accepted) or a RobotError naming ``path``."""
    cleaned = clean_value(value)
    if isinstance(cleaned, bool) or not isinstance(cleaned, int | float):
        raise RobotError(f"{path}: expected a number, got {value!r}")
    return cast(cleaned)
