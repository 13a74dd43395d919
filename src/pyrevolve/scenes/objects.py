"""A scene's objects as SDF models: Revolve2's ball, or any SDF model, at their poses.

Revolve2's ``standards.interactive_objects.Ball(radius, mass, pose, is_static)`` is one rigid
body with one sphere geometry of that mass, static and dynamic friction 1.0 and a white
texture; `ball_model` is that body as SDF (a solid sphere's inertia, 2/5·m·r², friction 1.0,
a white visual). Other objects are loaded as `World.insert_model` loads them: ``model://NAME``
on the model path, an SDF file or a model folder.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import replace

from ..errors import RevolveError
from ..SDF import elements as E
from ..SDF.resolver import ModelPath
from .placement import Footprint
from .spec import SceneError, SceneObject, SceneSpec

__all__ = ["ball_model", "check_objects", "object_footprints", "object_model"]

WHITE = (1.0, 1.0, 1.0, 1.0)  # Revolve2's Ball texture: Color(255, 255, 255, 255)


def ball_model(name: str, radius: float, mass: float, *, static: bool = False) -> E.Model:
    """Revolve2's ball: one link, a sphere of ``radius`` and ``mass`` (solid: 2/5·m·r²),
    friction 1.0 (Revolve2's static and dynamic friction), white."""
    inertia = 0.4 * mass * radius * radius
    sphere = E.Sphere(radius)
    link = E.Link(
        name="ball",
        inertial=E.Inertial(mass=mass, inertia=E.Inertia(inertia, inertia, inertia)),
        collisions=(E.Collision("collision", sphere, surface=E.Surface(mu=1.0, mu2=1.0)),),
        visuals=(E.Visual("visual", sphere, material=E.Material(ambient=WHITE, diffuse=WHITE)),),
    )
    return E.Model(name=name, static=static, links=(link,))


@functools.lru_cache(maxsize=32)
def _sdf_model(source: str, paths: tuple[str, ...]) -> E.Model:
    from ..SDF.parser import load_model

    return load_model(source, model_path=ModelPath(paths))


def object_model(obj: SceneObject, model_path: Sequence[str] = ()) -> E.Model:
    """``obj`` as a model named ``obj.name`` at ``obj.pose`` (an SDF model's ``static`` as
    ``obj.static`` says, or its own); `SDFError` when its source cannot be loaded."""
    pose = E.FramedPose(*obj.pose)
    if obj.is_ball:
        assert obj.radius is not None and obj.mass is not None
        model = ball_model(obj.name, obj.radius, obj.mass, static=bool(obj.static))
        return replace(model, pose=pose)
    model = _sdf_model(obj.model, tuple(str(p) for p in model_path))
    static = model.static if obj.static is None else obj.static
    return replace(model, name=obj.name, pose=pose, static=static)


def check_objects(scene: SceneSpec, model_path: Sequence[str], where: str = "scene") -> None:
    """Every object's model loads (one `SceneError` line naming the object otherwise)."""
    for i, obj in enumerate(scene.objects):
        try:
            object_model(obj, model_path)
        except RevolveError as exc:
            raise SceneError(f"{where}.objects[{i}].model: {exc}") from None


@functools.lru_cache(maxsize=32)
def object_footprints(
    objects: tuple[SceneObject, ...], model_path: tuple[str, ...]
) -> tuple[Footprint, ...]:
    """The planar boxes of the objects' collision geoms where they are placed (planes left
    out), from the objects compiled alone: what random placement keeps companions clear of."""
    import numpy as np

    from ..simulation.world import World
    from ..util.shared_state import warnings_ignored

    models = tuple(object_model(o, model_path) for o in objects)
    with warnings_ignored():  # shared by the threads of a thread evaluator
        world = World(E.World(name="objects", models=models), model_path=model_path)
    try:
        m, d = world.model, world.data
        out = []
        for g in range(m.ngeom):
            collides = m.geom_contype[g] or m.geom_conaffinity[g]
            if not collides or m.geom_type[g] in (0, 1):  # mjGEOM_PLANE, mjGEOM_HFIELD
                continue
            centre, half = m.geom_aabb[g, :3], m.geom_aabb[g, 3:]
            rotation = d.geom_xmat[g].reshape(3, 3)
            middle = d.geom_xpos[g] + rotation @ centre
            extent = np.abs(rotation) @ half
            out.append(
                Footprint(
                    float(middle[0] - extent[0]),
                    float(middle[0] + extent[0]),
                    float(middle[1] - extent[1]),
                    float(middle[1] + extent[1]),
                )
            )
        return tuple(out)
    finally:
        world.close()
