"""Model plugins: Python code that runs with a model, found by its SDF ``<plugin filename>``.

Gazebo loads ``lib*.so`` plugins named in a model's SDF; here a registry maps those file names
to Python classes (imported on first use, so the simulation layer does not depend on the
layers that provide them). Revolve's ``libRobotControlPlugin.so`` is the robot controller.
Plugins without an entry are kept in the SDF and otherwise ignored, as Gazebo does when a
plugin library is missing.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Protocol

import mujoco

if TYPE_CHECKING:
    from ..SDF import elements as E
    from .compiler import CompiledModel
    from .world import World

__all__ = ["ModelPlugin", "plugin_class", "register_plugin"]


class ModelPlugin(Protocol):
    """What a plugin class provides."""

    @classmethod
    def prepare(cls, spec: mujoco.MjSpec, record: CompiledModel, plugin: E.Plugin) -> None:
        """Before compiling: add what the plugin needs (actuators, sites) to the spec, and
        record the names in ``record.actuators`` so they are removed with the model."""

    def __init__(self, world: World, record: CompiledModel, plugin: E.Plugin) -> None:
        """After compiling: bind to the world (e.g. `World.add_callback`)."""

    def reset(self) -> None:
        """The world was reset: start over."""

    def detach(self) -> None:
        """The model is being removed: stop running."""


_REGISTRY: dict[str, str | type[ModelPlugin]] = {
    "libRobotControlPlugin.so": "pyrevolve.revolve_bot.controllers:RobotController",
}


def register_plugin(filename: str, factory: str | type[ModelPlugin]) -> None:
    """Run ``factory`` for models whose SDF names plugin ``filename``
    (a class, or ``"package.module:Class"`` imported when first needed)."""
    _REGISTRY[filename] = factory


def plugin_class(filename: str) -> type[ModelPlugin] | None:
    factory = _REGISTRY.get(filename)
    if isinstance(factory, str):
        module, _, name = factory.partition(":")
        factory = getattr(importlib.import_module(module), name)
        _REGISTRY[filename] = factory
    return factory
