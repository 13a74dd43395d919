"""A scene laid out: the models it adds to an evaluation world, each where it goes."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

from ..SDF import elements as E
from ..SDF.math import Vector3
from .objects import object_footprints, object_model
from .placement import Footprint, place_companions
from .robots import robot_file_yaml, robot_from_yaml
from .spec import COMPANION_PREFIX, SceneError, SceneSpec

if TYPE_CHECKING:
    from ..revolve_bot.analyzer import BoundingBox
    from ..simulation.terrains import TerrainSpec

__all__ = ["Companion", "SceneMember", "companions_of", "footprint", "scene_members"]


@dataclass(frozen=True)
class Companion:
    """A companion robot before it is placed: where it comes from (a robot file, or
    ``individual N`` of the population) and its YAML."""

    source: str
    yaml: str
    individual: int | None = None


@dataclass(frozen=True)
class SceneMember:
    """A model a scene adds: a companion robot (``robot_yaml`` set: its brain drives it and
    it gets a fitness of its own) or an object, named ``name`` in the world."""

    name: str
    kind: str  # "robot" | "object"
    source: str
    model: E.Model
    robot_yaml: str = ""
    individual: int | None = None


def companions_of(scene: SceneSpec, drawn: Sequence[tuple[int, str]] = ()) -> list[Companion]:
    """The scene's companion robots: its files', or ``drawn`` ((individual id, YAML) pairs
    drawn from the population for this evaluation)."""
    if scene.companions is None:
        return []
    if scene.companions.from_population:
        return [Companion(f"individual {i}", text, i) for i, text in drawn]
    return [Companion(path, robot_file_yaml(path)) for path in scene.companions.files]


def footprint(box: BoundingBox) -> Footprint:
    """The planar footprint of a robot's bounding box about its model origin."""
    return Footprint(float(box.min.x), float(box.max.x), float(box.min.y), float(box.max.y))


def scene_members(
    scene: SceneSpec,
    companions: Sequence[Companion],
    focal: BoundingBox,
    *,
    seed: int,
    z_start: float,
    terrain: TerrainSpec | None = None,
    update_rate: float = 8.0,
    model_path: Sequence[str] = (),
) -> list[SceneMember]:
    """The companions, placed (the evaluated robot, box ``focal``, at the origin), then the
    objects. A companion's lowest point is ``z_start`` (or its set z) above the ground under
    it, as the evaluated robot's is; random spots come from the stream ``(seed, "scene")``,
    so the same seed and footprints give the same scene. `SceneError` when a companion's
    parts intersect or no clear spot is found."""
    from ..genotype.random_streams import rng_for
    from ..revolve_bot.analyzer import analyze
    from ..revolve_bot.sdf_builder import BodyLayout
    from ..simulation.terrains import ground_height

    paths = tuple(str(p) for p in model_path)
    objects = [
        SceneMember(o.name, "object", o.model, object_model(o, paths)) for o in scene.objects
    ]
    if not companions:
        return objects
    assert scene.companions is not None
    robots, layouts, boxes = [], [], []
    for companion in companions:
        robot = robot_from_yaml(companion.yaml)
        layout = BodyLayout(robot)
        analysis = analyze(robot, layout=layout)
        if analysis.has_intersections:
            raise SceneError(
                f"scene: companion {companion.source} has {analysis.intersections} "
                f"intersecting parts"
            )
        robots.append(robot)
        layouts.append(layout)
        boxes.append(analysis.bounding_box)
    taken = [footprint(focal)]
    if scene.objects and scene.companions.placement == "random":
        taken += object_footprints(scene.objects, paths)
    spots = place_companions(
        scene.companions, [footprint(b) for b in boxes], taken, rng_for(seed, "scene")
    )
    placement = scene.companions.placement
    members = []
    for n, (companion, robot, layout, box, (x, y)) in enumerate(
        zip(companions, robots, layouts, boxes, spots, strict=True), start=1
    ):
        given = placement[n - 1] if not isinstance(placement, str) else ()
        lift = given[2] if len(given) == 3 else z_start
        z = lift - float(box.min.z)
        z += ground_height(terrain, x + box.min.x, x + box.max.x, y + box.min.y, y + box.max.y)
        model = robot.to_sdf_model(Vector3(x, y, z), update_rate=update_rate, layout=layout)
        members.append(
            SceneMember(
                f"{COMPANION_PREFIX}{n}",
                "robot",
                companion.source,
                replace(model, name=f"{COMPANION_PREFIX}{n}"),
                companion.yaml,
                companion.individual,
            )
        )
    return members + objects
