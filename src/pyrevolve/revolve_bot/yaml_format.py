"""Revolve's robot YAML: ``id``, ``body`` (a tree of modules) and ``brain``.

Errors name the module id and its YAML path (``body.children.0.children.1``) so a user can
find the line; unknown keys give a warning rather than being silently dropped.
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping
from typing import Any

from ..errors import RobotWarning
from .brain.base import clean_value, number
from .modules import MODULE_TYPES, CoreModule, RevolveModule, RobotError

__all__ = ["body_from_yaml", "body_key", "body_to_yaml"]

_MODULE_KEYS = {"id", "type", "orientation", "params", "children", "slot"}  # `slot` is ignored


def body_from_yaml(data: Any, path: str = "body") -> CoreModule:
    """The module tree of a robot's ``body`` section; the root must be a core."""
    seen: dict[str, str] = {}
    root = _module(data, path, seen)
    if not isinstance(root, CoreModule):
        raise RobotError(
            f"{path} (module '{root.id}'): the root module must be a Core, not {root.TYPE}"
        )
    return root


def _module(data: Any, path: str, seen: dict[str, str]) -> RevolveModule:
    if not isinstance(data, Mapping):
        raise RobotError(f"{path}: expected a module (a mapping with id and type), got {data!r}")
    module_id = data.get("id")
    if module_id is None or str(module_id).strip() == "":
        raise RobotError(f"{path}: module without an id")
    module_id = str(module_id)
    where = f"{path} (module '{module_id}')"
    if module_id in seen:
        raise RobotError(f"{where}: duplicate module id, also used at {seen[module_id]}")
    seen[module_id] = path
    kind = data.get("type")
    cls = MODULE_TYPES.get(str(kind))
    if cls is None:
        known = ", ".join(sorted(MODULE_TYPES))
        raise RobotError(f"{where}: unknown module type {kind!r} (one of {known})")
    for key in data:
        if key not in _MODULE_KEYS:
            warnings.warn(f"{where}: unknown key {key!r} ignored", RobotWarning, stacklevel=4)
    orientation = number(data.get("orientation", 0), f"{where}.orientation")
    rgb = None
    params = data.get("params") or {}
    if not isinstance(params, Mapping):
        raise RobotError(f"{where}.params: expected a mapping, got {params!r}")
    if all(c in params for c in ("red", "green", "blue")):
        rgb = tuple(number(params[c], f"{where}.params.{c}") for c in ("red", "green", "blue"))
    module = cls(id=module_id, orientation=orientation, rgb=rgb)  # type: ignore[arg-type]
    children = data.get("children") or {}
    if not isinstance(children, Mapping):
        raise RobotError(f"{where}.children: expected a mapping of slot numbers to modules")
    for key, child in children.items():
        slot = clean_value(key)
        if not isinstance(slot, int) or isinstance(slot, bool):
            raise RobotError(f"{where}.children: slot {key!r} is not a slot number")
        if slot not in cls.CHILD_SLOTS:
            slots = ", ".join(map(str, cls.CHILD_SLOTS)) or "none"
            raise RobotError(
                f"{where}: {cls.TYPE} has no slot {slot} for a child (its slots: {slots})"
            )
        module.children[slot] = _module(child, f"{path}.children.{slot}", seen)
    return module


def body_to_yaml(module: RevolveModule) -> dict[str, Any]:
    """The YAML mapping of a module tree (type names as Revolve writes them)."""
    out: dict[str, Any] = {"id": module.id, "type": module.TYPE, "orientation": module.orientation}
    if module.rgb is not None:
        out["params"] = dict(zip(("red", "green", "blue"), module.rgb, strict=True))
    if module.children:
        out["children"] = {slot: body_to_yaml(child) for slot, child in module.iter_children()}
    return out


def body_key(module: RevolveModule) -> str:
    """A text naming the module tree exactly (ids, types, orientations and colours as the
    values they are, so 90 and 90.0, or 0.0 and -0.0, differ): the same for two trees exactly
    when `body_to_yaml` gives them the same document, at a third of the cost (a cache key)."""
    return repr(_key(module))


def _key(module: RevolveModule) -> tuple[object, ...]:
    children = tuple((slot, _key(child)) for slot, child in module.iter_children())
    return (module.id, module.TYPE, module.orientation, module.rgb, children)
