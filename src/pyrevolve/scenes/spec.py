"""What a scene holds: the ``simulation: {scene: ...}`` section of an experiment, checked.

A scene adds to every evaluation world, besides the evaluated robot at the origin:

* ``companions``: other robots, drawn from the population (``from: population``, ``count``
  of them per evaluation) or read from robot YAML files (``from: [a.yaml, b.yaml]``, one
  companion per file), placed at set positions (``placement: [[x, y], [x, y, z], ...]``, z:
  the height of the robot's lowest point above the ground, default ``simulation.z_start``)
  or at random without overlap (``placement: random``, within ``area`` metres across,
  ``clearance`` metres between footprints);
* ``objects``: Revolve2's ball (``{model: ball, radius, mass, pose}``) or any SDF model
  (``model://NAME``, a file or a model folder), each at its ``pose`` (x y z [roll pitch
  yaw]), optionally ``static``, under a ``name`` of its own.

Errors are one line naming the key (``scene.companions.count: ...``).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..errors import RevolveError

__all__ = [
    "BALL",
    "COMPANION_PREFIX",
    "POPULATION",
    "Companions",
    "SceneError",
    "SceneObject",
    "SceneSpec",
    "parse_scene",
]

POPULATION = "population"  # companions drawn from the population being evaluated
BALL = "ball"  # Revolve2's interactive ball (`pyrevolve.scenes.objects.ball_model`)
BALL_RADIUS = 0.1  # m, the ball of Revolve2's example 1a (its Ball has no defaults)
BALL_MASS = 0.1  # kg
COMPANION_PREFIX = "companion_"  # companion N is model companion_N in the world
RESERVED = ("robot",)  # the evaluated robot's model name
PLACEMENT_AREA = 4.0  # m across: the online arena's birth clinic (`online.rules`)
CLEARANCE = 0.05  # m between two footprints placed at random


class SceneError(RevolveError, ValueError):
    """A scene specification with a problem (names the key), or a scene that cannot be laid
    out (no spot clear of the others for a companion)."""


@dataclass(frozen=True)
class Companions:
    """The robots an evaluation holds besides the evaluated one. ``source``: `POPULATION`
    or robot YAML files; ``placement``: ``"random"`` or one position per companion."""

    source: str | tuple[str, ...]
    count: int
    placement: str | tuple[tuple[float, ...], ...] = "random"
    area: float = PLACEMENT_AREA
    clearance: float = CLEARANCE

    @property
    def from_population(self) -> bool:
        return self.source == POPULATION

    @property
    def files(self) -> tuple[str, ...]:
        return () if isinstance(self.source, str) else self.source

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "from": self.source if isinstance(self.source, str) else list(self.source)
        }
        if self.from_population:
            out["count"] = self.count
        out["placement"] = (
            self.placement if isinstance(self.placement, str) else [list(p) for p in self.placement]
        )
        out["area"], out["clearance"] = self.area, self.clearance
        return out


@dataclass(frozen=True)
class SceneObject:
    """One object: `BALL` (with ``radius`` and ``mass``) or an SDF model source, its pose
    (x, y, z, roll, pitch, yaw) and model name; ``static`` None keeps the model's own."""

    model: str
    pose: tuple[float, float, float, float, float, float]
    name: str
    radius: float | None = None
    mass: float | None = None
    static: bool | None = None

    @property
    def is_ball(self) -> bool:
        return self.model == BALL

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"model": self.model, "pose": list(self.pose), "name": self.name}
        if self.is_ball:
            out["radius"], out["mass"] = self.radius, self.mass
        if self.static is not None:
            out["static"] = self.static
        return out


@dataclass(frozen=True)
class SceneSpec:
    """A scene: companions (None: the evaluated robot is the only one) and objects."""

    companions: Companions | None = None
    objects: tuple[SceneObject, ...] = ()

    def to_dict(self) -> dict[str, Any]:
        """The mapping `parse_scene` reads back (how the experiment's database stores it)."""
        out: dict[str, Any] = {}
        if self.companions is not None:
            out["companions"] = self.companions.to_dict()
        if self.objects:
            out["objects"] = [o.to_dict() for o in self.objects]
        return out


def parse_scene(value: Any, where: str = "scene") -> SceneSpec | None:
    """A `SceneSpec` from its mapping (None: no scene); `SceneError` names ``where.key``.
    Robot files must load as robots; object models are checked where the world is known
    (`pyrevolve.scenes.objects.check_objects`)."""
    if value is None or isinstance(value, SceneSpec):
        return value
    data = _mapping(value, where, ("companions", "objects"))
    companions = None
    if data.get("companions") is not None:
        companions = _companions(data["companions"], f"{where}.companions")
    objects = _objects(data.get("objects"), f"{where}.objects")
    if companions is None and not objects:
        raise SceneError(f"{where}: holds neither companions nor objects")
    return SceneSpec(companions, objects)


def _mapping(value: Any, where: str, known: Iterable[str]) -> Mapping[str, Any]:
    if not isinstance(value, Mapping):
        raise SceneError(f"{where}: expected a mapping, got {_shown(value)}")
    known = tuple(known)
    for key in value:
        if key not in known:
            raise SceneError(f"{where}.{key}: unknown key (known: {', '.join(sorted(known))})")
    return value


def _shown(value: Any) -> str:
    return type(value).__name__ if isinstance(value, Mapping | list | tuple) else repr(value)


def _number(value: Any, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise SceneError(f"{where}: expected a number, got {value!r}")
    return float(value)


def _positive(value: Any, where: str) -> float:
    number = _number(value, where)
    if not number > 0:
        raise SceneError(f"{where}: must be positive, got {value!r}")
    return number


def _numbers(value: Any, sizes: Sequence[int], where: str, what: str) -> tuple[float, ...]:
    if not isinstance(value, list | tuple) or len(value) not in sizes:
        raise SceneError(f"{where}: expected {what}, got {value!r}")
    return tuple(_number(v, f"{where}[{i}]") for i, v in enumerate(value))


def _companions(value: Any, where: str) -> Companions:
    data = _mapping(value, where, ("from", "count", "placement", "area", "clearance"))
    if "from" not in data:
        raise SceneError(f"{where}.from: required: '{POPULATION}' or a list of robot YAML files")
    source = data["from"]
    if source == POPULATION:
        count = data.get("count", 1)
        if isinstance(count, bool) or not isinstance(count, int) or count < 1:
            raise SceneError(f"{where}.count: expected a whole number of at least 1, got {count!r}")
    else:
        if isinstance(source, str):
            source = [source]
        if not isinstance(source, list | tuple) or not source:
            raise SceneError(
                f"{where}.from: expected '{POPULATION}' or a list of robot YAML files, "
                f"got {source!r}"
            )
        if "count" in data:
            raise SceneError(
                f"{where}.count: only with from: {POPULATION} (a list of files gives one "
                f"companion per file; name a file twice for two)"
            )
        source = tuple(_robot_file(path, f"{where}.from[{i}]") for i, path in enumerate(source))
        count = len(source)
    placement = data.get("placement", "random")
    if placement != "random":
        if not isinstance(placement, list | tuple) or len(placement) != count:
            raise SceneError(
                f"{where}.placement: expected 'random' or one [x, y] or [x, y, z] per "
                f"companion ({count}), got {placement!r}"
            )
        placement = tuple(
            _numbers(p, (2, 3), f"{where}.placement[{i}]", "[x, y] or [x, y, z] in metres")
            for i, p in enumerate(placement)
        )
    area = _positive(data.get("area", PLACEMENT_AREA), f"{where}.area")
    clearance = _number(data.get("clearance", CLEARANCE), f"{where}.clearance")
    if clearance < 0:
        raise SceneError(f"{where}.clearance: must not be negative, got {clearance!r}")
    return Companions(
        source if isinstance(source, str) else tuple(source), count, placement, area, clearance
    )


def _robot_file(path: Any, where: str) -> str:
    """``path`` checked: a robot YAML file that loads, with no intersecting parts."""
    from ..revolve_bot.analyzer import analyze
    from .robots import robot_from_file

    if not isinstance(path, str) or not path:
        raise SceneError(f"{where}: expected a robot YAML file, got {path!r}")
    if not Path(path).is_file():
        raise SceneError(f"{where}: no such robot file {path!r}")
    try:
        robot = robot_from_file(path)
    except RevolveError as exc:
        raise SceneError(f"{where}: {exc}") from None
    analysis = analyze(robot)
    if analysis.has_intersections:
        raise SceneError(
            f"{where}: {path}: {analysis.intersections} intersecting parts; such a robot "
            f"cannot be simulated"
        )
    return path


_OBJECT_KEYS = ("model", "pose", "name", "radius", "mass", "static")


def _objects(value: Any, where: str) -> tuple[SceneObject, ...]:
    if value is None:
        return ()
    if not isinstance(value, list | tuple):
        raise SceneError(f"{where}: expected a list of objects, got {_shown(value)}")
    objects: list[SceneObject] = []
    names: set[str] = set()
    for i, item in enumerate(value):
        obj = _object(item, f"{where}[{i}]", names)
        names.add(obj.name)
        objects.append(obj)
    return tuple(objects)


def _object(value: Any, where: str, taken: set[str]) -> SceneObject:
    data = _mapping(value, where, _OBJECT_KEYS)
    model = data.get("model")
    if not isinstance(model, str) or not model:
        raise SceneError(
            f"{where}.model: expected '{BALL}', model://NAME, an SDF file or a model folder, "
            f"got {model!r}"
        )
    if "pose" not in data:
        raise SceneError(f"{where}.pose: required: [x, y, z] or [x, y, z, roll, pitch, yaw]")
    pose = _numbers(
        data["pose"], (3, 6), f"{where}.pose", "[x, y, z] or [x, y, z, roll, pitch, yaw]"
    )
    pose6 = (*pose, 0.0, 0.0, 0.0)[:6]
    radius = mass = None
    if model == BALL:
        radius = _positive(data.get("radius", BALL_RADIUS), f"{where}.radius")
        mass = _positive(data.get("mass", BALL_MASS), f"{where}.mass")
    else:
        for key in ("radius", "mass"):
            if key in data:
                raise SceneError(f"{where}.{key}: only for model: {BALL}")
    static = data.get("static")
    if static is not None and not isinstance(static, bool):
        raise SceneError(f"{where}.static: expected true or false, got {static!r}")
    name = data.get("name", _default_name(model, taken))
    if not isinstance(name, str) or not name or "::" in name or "/" in name:
        raise SceneError(f"{where}.name: expected a model name (no '::' or '/'), got {name!r}")
    if name in taken or name in RESERVED or name.startswith(COMPANION_PREFIX):
        raise SceneError(
            f"{where}.name: {name!r} is taken (by another object, the evaluated robot "
            f"'robot' or the companions '{COMPANION_PREFIX}N')"
        )
    return SceneObject(model, pose6, name, radius, mass, static)  # type: ignore[arg-type]


def _default_name(model: str, taken: set[str]) -> str:
    """``ball``, or the last part of the model's source (``model://box`` → ``box``), with
    ``_2``, ``_3``... when taken."""
    base = model.rstrip("/").rsplit("/", 1)[-1].removesuffix(".sdf") or "object"
    name, n = base, 1
    while name in taken or name in RESERVED or name.startswith(COMPANION_PREFIX):
        n += 1
        name = f"{base}_{n}"
    return name
