"""Revolve's ``cpg`` brain: a DifferentialCPG with weights given in the YAML."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, ClassVar

from lxml import etree

from ..modules import RobotError
from ..yaml_loader import YamlSet
from .base import Brain, clean_value, number, rv

if TYPE_CHECKING:
    from ..revolve_bot import RevolveBot

__all__ = ["CPG_DEFAULTS", "BrainCPG"]

# Values for parameters a YAML leaves out. Revolve's Gazebo plugin has none (it parses every
# attribute and fails on a missing one); these are the defaults of Revolve's own C++ controller
# for real robots (cpprevolve/revolve/raspberry/RaspController.cpp: signal factors 1.0, 2.5 and
# 2.5, init_neuron_state 0.707, range_ub 1.0, abs_output_bound 1.0).
CPG_DEFAULTS: dict[str, Any] = {
    "reset_neuron_random": False,
    "use_frame_of_reference": False,
    "init_neuron_state": 0.707,
    "range_ub": 1.0,
    "signal_factor_all": 1.0,
    "signal_factor_mid": 2.5,
    "signal_factor_left_right": 2.5,
    "abs_output_bound": 1.0,
}


class BrainCPG(Brain):
    """Controller parameters (``controller:``), weights in [0, 1] and the learner section.

    The weights are one per hinge, then one per coupled hinge pair (`cpg_topology`).
    """

    TYPE = "cpg"
    CONTROLLER_TYPE = "cpg"
    NUMERIC: ClassVar[tuple[str, ...]] = (
        "init_neuron_state",
        "range_ub",
        "signal_factor_all",
        "signal_factor_mid",
        "signal_factor_left_right",
        "abs_output_bound",
    )

    def __init__(
        self,
        controller: dict[str, Any] | None = None,
        weights: list[float] | None = None,
        learner: dict[str, Any] | None = None,
        extra: dict[str, Any] | None = None,
    ):
        self.controller = dict(controller or {})
        self.weights = list(weights or [])
        self.learner = dict(learner or {"type": "none"})
        self.extra = dict(extra or {})  # other sections (e.g. ``meta``), kept for saving

    @classmethod
    def parse(cls, data: Mapping[str, Any], path: str) -> BrainCPG:
        controller_yaml = data.get("controller") or {}
        if not isinstance(controller_yaml, Mapping):
            raise RobotError(f"{path}.controller: expected a mapping")
        controller: dict[str, Any] = {}
        weights: list[float] = []
        for key, value in controller_yaml.items():
            if key == "weights":
                if isinstance(value, YamlSet):  # {w1, w2, ...}: the numbers as written
                    value = value.written
                if not isinstance(value, list):
                    raise RobotError(f"{path}.controller.weights: expected a list, got {value!r}")
                weights = [
                    number(w, f"{path}.controller.weights[{i}]") for i, w in enumerate(value)
                ]
            elif key in cls.NUMERIC:
                controller[key] = number(value, f"{path}.controller.{key}")
            else:
                controller[key] = clean_value(value)
        learner = data.get("learner") or {"type": "none"}
        if not isinstance(learner, Mapping):
            raise RobotError(f"{path}.learner: expected a mapping")
        extra = {k: v for k, v in data.items() if k not in ("type", "controller", "learner")}
        return cls(controller, weights, {k: clean_value(v) for k, v in learner.items()}, extra)

    def parameter(self, name: str) -> Any:
        return self.controller.get(name, CPG_DEFAULTS[name])

    def to_yaml(self) -> dict[str, Any]:
        return {
            "type": self.TYPE,
            "learner": dict(self.learner),
            "controller": {**self.controller, "weights": list(self.weights)},
            **self.extra,
        }

    def validate(self, robot: RevolveBot) -> None:
        from ..cpg_topology import cpg_topology

        if not self.weights and self.learner.get("type") == "bo":
            return  # Revolve's BO learns this CPG's weights (`RobotController._brain`)
        hinges, pairs = cpg_topology(robot)
        expected = len(hinges) + len(pairs)
        if len(self.weights) != expected:
            raise RobotError(
                f"robot '{robot.id}' brain.controller.weights: {len(self.weights)} weights, but "
                f"the body's {len(hinges)} hinges and {len(pairs)} coupled pairs need {expected}"
            )

    def learner_element(self) -> etree._Element:
        kind = str(self.learner.get("type", "none"))
        attrs = {k: v for k, v in self.learner.items() if k != "type"}
        return rv("learner", attrs, type="offline" if kind in ("none", "offline") else kind)

    def controller_element(self, robot: RevolveBot) -> etree._Element:
        values = {name: self.parameter(name) for name in CPG_DEFAULTS}
        extra = {k: v for k, v in self.controller.items() if k not in CPG_DEFAULTS}
        return rv(
            "controller", {**values, **extra}, type="cpg", weights=[float(w) for w in self.weights]
        )
