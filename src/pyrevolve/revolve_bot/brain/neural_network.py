"""Revolve's ``neural-network`` brain: Input, Simple, Sigmoid and Oscillator neurons."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from lxml import etree

from ..modules import ActiveHingeModule, RobotError
from .base import Brain, clean_value, number, rv

if TYPE_CHECKING:
    from ..revolve_bot import RevolveBot

__all__ = ["NEURON_PARAMETERS", "NEURON_TYPES", "BrainNN"]

NEURON_TYPES = ("Input", "Simple", "Sigmoid", "Oscillator")
LAYERS = ("input", "output", "hidden")
NEURON_PARAMETERS = {"period": 1.0, "phase_offset": 0.0, "amplitude": 1.0, "bias": 0.0, "gain": 1.0}


class BrainNN(Brain):
    """``neurons`` (id → id, layer, part_id, type), ``connections`` (src, dst, weight) and
    per-neuron ``params`` (period, phase_offset, amplitude, bias, gain)."""

    TYPE = "neural-network"
    CONTROLLER_TYPE = "ann"

    def __init__(
        self,
        neurons: dict[str, dict[str, str]] | None = None,
        connections: list[dict[str, Any]] | None = None,
        params: dict[str, dict[str, float]] | None = None,
    ):
        self.neurons = dict(neurons or {})
        self.connections = list(connections or [])
        self.params = dict(params or {})

    @classmethod
    def parse(cls, data: Mapping[str, Any], path: str) -> BrainNN:
        neurons: dict[str, dict[str, str]] = {}
        for key, spec in (data.get("neurons") or {}).items():
            where = f"{path}.neurons.{key}"
            if not isinstance(spec, Mapping):
                raise RobotError(f"{where}: expected a mapping")
            kind = str(spec.get("type", "Simple"))
            if kind.lower() not in (t.lower() for t in NEURON_TYPES):
                raise RobotError(
                    f"{where}.type: unknown neuron type {kind!r} (one of {', '.join(NEURON_TYPES)})"
                )
            layer = str(spec.get("layer", "hidden"))
            if layer not in LAYERS:
                raise RobotError(f"{where}.layer: unknown layer {layer!r} (input, output, hidden)")
            neurons[str(key)] = {
                "id": str(spec.get("id", key)),
                "layer": layer,
                "part_id": str(spec.get("part_id", "")),
                "type": _canonical_type(kind),
            }
        connections = []
        for i, conn in enumerate(data.get("connections") or []):
            where = f"{path}.connections[{i}]"
            if not isinstance(conn, Mapping) or "src" not in conn or "dst" not in conn:
                raise RobotError(f"{where}: expected a mapping with src, dst and weight")
            connections.append(
                {
                    "src": str(conn["src"]),
                    "dst": str(conn["dst"]),
                    "weight": number(conn.get("weight", 0.0), f"{where}.weight"),
                }
            )
        params: dict[str, dict[str, Any]] = {}
        for key, values in (data.get("params") or {}).items():
            where = f"{path}.params.{key}"
            if not isinstance(values, Mapping):
                raise RobotError(f"{where}: expected a mapping")
            entry: dict[str, Any] = {}
            for name, value in values.items():
                if name == "type":
                    entry["type"] = _canonical_type(str(clean_value(value)))
                else:
                    entry[str(name)] = number(value, f"{where}.{name}")
            params[str(key)] = entry
        return cls(neurons, connections, params)

    def to_yaml(self) -> dict[str, Any]:
        return {
            "type": self.TYPE,
            "neurons": {k: dict(v) for k, v in self.neurons.items()},
            "connections": [dict(c) for c in self.connections],
            "params": {k: dict(v) for k, v in self.params.items()},
        }

    def resolved_neurons(self, robot: RevolveBot) -> dict[str, dict[str, Any]]:
        """Every neuron with its parameters. Revolve's oldest format lists no input/output
        neurons and keys ``params`` by ``{part}-out-{k}``/``{part}-in-{k}``: those neurons are
        made for the hinges and sensors they name."""
        neurons = {k: dict(v) for k, v in self.neurons.items()}
        modules = {m.id: m for m in robot.body.walk()}
        for key, values in self.params.items():
            if key in neurons:
                continue
            part, _, rest = key.rpartition("-out-") if "-out-" in key else key.rpartition("-in-")
            if part in modules and rest.isdigit():
                layer = "output" if "-out-" in key else "input"
                neurons[key] = {
                    "id": key,
                    "layer": layer,
                    "part_id": part,
                    "type": values.get("type", "Input" if layer == "input" else "Simple"),
                }
            else:
                raise RobotError(f"brain.params.{key}: no neuron and no body part named by it")
        for neuron in neurons.values():
            merged = dict(NEURON_PARAMETERS)
            merged.update(
                {k: v for k, v in self.params.get(neuron["id"], {}).items() if k != "type"}
            )
            neuron["params"] = merged
        return neurons

    def validate(self, robot: RevolveBot) -> None:
        neurons = self.resolved_neurons(robot)
        parts = {m.id: m for m in robot.body.walk()}
        for key, neuron in neurons.items():
            part = neuron["part_id"]
            if neuron["layer"] == "hidden":
                continue
            if part not in parts:
                raise RobotError(f"brain.neurons.{key}.part_id: no body part {part!r}")
            if neuron["layer"] == "output" and not isinstance(parts[part], ActiveHingeModule):
                raise RobotError(
                    f"brain.neurons.{key}: output neuron on {part!r}, which is not a hinge"
                )
        for i, conn in enumerate(self.connections):
            for end in ("src", "dst"):
                if conn[end] not in neurons:
                    raise RobotError(f"brain.connections[{i}].{end}: unknown neuron {conn[end]!r}")

    def controller_element(self, robot: RevolveBot) -> etree._Element:
        controller = rv("controller", type="ann")
        for key, neuron in self.resolved_neurons(robot).items():
            el = rv(
                "neuron",
                layer=neuron["layer"],
                id=key,
                part_id=neuron["part_id"],
                type=neuron["type"],
            )
            for name, value in neuron["params"].items():
                child = rv(name)
                child.text = repr(float(value))
                el.append(child)
            controller.append(el)
        for conn in self.connections:
            controller.append(
                rv(
                    "neural_connection",
                    src=conn["src"],
                    dst=conn["dst"],
                    weight=float(conn["weight"]),
                )
            )
        return controller


def _canonical_type(kind: str) -> str:
    for name in NEURON_TYPES:
        if name.lower() == kind.lower():
            return name
    raise RobotError(f"unknown neuron type {kind!r} (one of {', '.join(NEURON_TYPES)})")
