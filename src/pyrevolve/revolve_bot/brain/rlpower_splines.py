"""Revolve's ``rlpower-splines`` brain: a periodic spline per motor, learnt online by RLPower.

Revolve's own description (pyrevolve/revolve_bot/brain/rlpower_splines.py) reads nothing but
``type`` from the YAML and writes ``<rv:learner type="rlpower" evaluation_rate="30.0"/>`` and
``<rv:controller type="spline"/>``; its C++ brain (cpprevolve/revolve/gazebo/brains/RLPower.cpp)
reads ``evaluation_rate`` and fixes everything else. Here the YAML may also set the values the
C++ fixes, under the attribute names Revolve's older RLPower read from the SDF
(``max_evaluations``, ``max_ranked_policies``, ``interpolation_spline_size``,
``init_spline_size``, ``init_sigma``, ``sigma_tau_correction``, ``algorithm_type``); a YAML
without them runs as Revolve's C++ does. Only the keys a YAML gives are written back.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, ClassVar

from lxml import etree

from ..modules import RobotError
from .base import Brain, clean_value, number, rv

if TYPE_CHECKING:
    from ..revolve_bot import RevolveBot

__all__ = ["RLPOWER_DEFAULTS", "BrainRLPowerSplines"]

# Revolve's values: evaluation_rate from BrainRLPowerSplines' constructor (and RLPower.cpp's
# fallback), the rest as RLPower.cpp's constructor hard-codes them.
RLPOWER_DEFAULTS: dict[str, Any] = {
    "evaluation_rate": 30.0,  # seconds per evaluation
    "max_evaluations": 1000,
    "max_ranked_policies": 10,
    "interpolation_spline_size": 100,  # points of the interpolation cache
    "init_spline_size": 3,  # control points per spline at the start
    "init_sigma": 0.8,
    "sigma_tau_correction": 0.2,
    "algorithm_type": "D",  # A/B: decaying sigma; C/D: self-adaptive; B/D: two parents
}
_INTEGER = (
    "max_evaluations",
    "max_ranked_policies",
    "interpolation_spline_size",
    "init_spline_size",
)
_ALGORITHMS = ("A", "B", "C", "D")


class BrainRLPowerSplines(Brain):
    """``evaluation_rate`` (and the other `RLPOWER_DEFAULTS` keys) as the YAML gives them."""

    TYPE = "rlpower-splines"
    LEARNER_TYPE = "rlpower"
    CONTROLLER_TYPE = "spline"
    KEYS: ClassVar[tuple[str, ...]] = tuple(RLPOWER_DEFAULTS)

    def __init__(
        self,
        evaluation_rate: float | None = None,
        extra: Mapping[str, Any] | None = None,
        **parameters: Any,
    ):
        unknown = set(parameters) - set(self.KEYS)
        if unknown:
            raise TypeError(f"unknown rlpower-splines parameters: {', '.join(sorted(unknown))}")
        if evaluation_rate is not None:
            parameters["evaluation_rate"] = evaluation_rate
        self.parameters: dict[str, Any] = {}
        for key, value in parameters.items():
            if value is not None:
                self.parameters[key] = _checked(key, value, f"brain.{key}")
        self.extra = dict(extra or {})  # other keys of the YAML, kept for saving
        algorithm = self.parameter("algorithm_type")
        if algorithm in ("B", "D") and self.parameter("max_ranked_policies") < 3:
            # RLPower's binary tournament never finds two different parents among fewer
            raise RobotError(
                f"brain.max_ranked_policies: algorithm {algorithm} needs at least 3, "
                f"got {self.parameter('max_ranked_policies')}"
            )

    @classmethod
    def parse(cls, data: Mapping[str, Any], path: str) -> BrainRLPowerSplines:
        parameters = {k: _checked(k, v, f"{path}.{k}") for k, v in data.items() if k in cls.KEYS}
        extra = {k: v for k, v in data.items() if k != "type" and k not in cls.KEYS}
        try:
            return cls(extra=extra, **parameters)
        except RobotError as error:
            raise RobotError(str(error).replace("brain.", f"{path}.", 1)) from None

    def parameter(self, name: str) -> Any:
        return self.parameters.get(name, RLPOWER_DEFAULTS[name])

    @property
    def evaluation_rate(self) -> float:
        return float(self.parameter("evaluation_rate"))

    def to_yaml(self) -> dict[str, Any]:
        return {"type": self.TYPE, **self.parameters, **self.extra}

    def learner_element(self) -> etree._Element:
        others = {k: v for k, v in self.parameters.items() if k != "evaluation_rate"}
        return rv("learner", others, type="rlpower", evaluation_rate=self.evaluation_rate)

    def controller_element(self, robot: RevolveBot) -> etree._Element:
        return rv("controller", type="spline")


def _checked(key: str, value: Any, path: str) -> Any:
    """A parameter's value, of its type and range, or a RobotError naming ``path``."""
    if key == "algorithm_type":
        text = str(clean_value(value)).upper()
        if text not in _ALGORITHMS:
            raise RobotError(f"{path}: expected one of {', '.join(_ALGORITHMS)}, got {value!r}")
        return text
    if key in _INTEGER:
        result = number(value, path)
        if not result.is_integer() or result < 1:
            raise RobotError(f"{path}: expected a positive integer, got {value!r}")
        return int(result)
    result = number(value, path)
    if key == "sigma_tau_correction" and result == 0:
        return result  # no self-adaptation
    if not result > 0:
        raise RobotError(f"{path}: expected a positive number, got {value!r}")
    return result


def rlpower_settings(learner: etree._Element) -> dict[str, Any]:
    """The learner's settings from an ``rv:learner`` element, Revolve's defaults filling in."""
    settings = dict(RLPOWER_DEFAULTS)
    for key in RLPOWER_DEFAULTS:
        text = learner.get(key)
        if text is not None:
            settings[key] = _checked(key, text, f"rv:learner {key}")
    return settings
