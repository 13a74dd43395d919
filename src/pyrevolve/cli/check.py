"""``revolve check``: parse and compile an SDF file, print what it contains."""

from __future__ import annotations

import argparse
import warnings
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ._common import EXIT_ERROR, EXIT_OK, add_model_path_argument, error, fmt, model_path_for

if TYPE_CHECKING:
    from ..SDF import elements as E
    from ..simulation.world import World

DESCRIPTION = """\
Parse an SDF file (a world, a model file, a model folder or model://NAME), validate it as
libsdformat does (every name, relative_to, attached_to, canonical_link, placement_frame and
joint end of every model and world; the whole frame graph resolved), compile it for MuJoCo (a
model is inserted into the default world) and print its worlds, lights, models, links, joints
and masses. SDF warnings are listed on stdout after the summary."""

EPILOG = """\
exit status:
  0  the file parsed, validated and compiled (warnings do not change this)
  2  it did not: one error line per problem, naming the file, line and element"""

INDENT = "  "


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    parser = subparsers.add_parser(
        "check",
        help="validate an SDF file and summarise its contents",
        description=DESCRIPTION,
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument(
        "file", metavar="FILE", help="SDF world or model file, model folder or model://NAME"
    )
    add_model_path_argument(parser, "FILE's")
    parser.add_argument(
        "--poses",
        action="store_true",
        help="also print the resolved pose of every model, link, joint and frame (x y z in "
        "m, roll pitch yaw in rad) in the world frame, or the model frame of a model file",
    )
    parser.set_defaults(run=run)
    return parser


def run(args: argparse.Namespace) -> int:
    from ..errors import SDFWarning
    from ..SDF.frames import resolved_poses, validate
    from ..SDF.parser import parse

    source: str = args.file
    near = None if source.startswith("model://") else Path(source)
    model_path = model_path_for(args.model_path, near)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        root = parse(source, model_path=model_path, validate=False)
        problems = validate(root)
        if problems:
            for problem in problems:
                error(problem)
            return EXIT_ERROR
        worlds = [_compile_world(w, model_path) for w in root.worlds]
        models = _compile_models(root.models, model_path) if root.models else None

    print(f"{source}: SDF {root.version}")
    for sdf_world, world in zip(root.worlds, worlds, strict=True):
        _print_world(sdf_world)
        _print_compiled(world, INDENT)
    for light in root.lights:
        _print_light(light, "")
    for model in root.models:
        _print_model(model, "")
    if models is not None:
        _print_compiled(models, "", " into the default world")
    if not (root.worlds or root.models or root.lights):
        print("(no world, model or light)")
    if args.poses:
        for kind, scope, pose in resolved_poses(root):
            values = " ".join(fmt(v) for v in (*pose.position, *pose.rpy))
            print(f"pose {kind} {scope}: {values}")

    messages: list[str] = []
    for w in caught:
        if issubclass(w.category, SDFWarning):
            text = " ".join(str(w.message).split())
            if text not in messages:
                messages.append(text)
        else:
            warnings.showwarning(w.message, w.category, w.filename, w.lineno, w.file, w.line)
    for text in messages:
        print(f"warning: {text}")
    print(f"ok ({len(messages)} warning{'' if len(messages) == 1 else 's'})")
    return EXIT_OK


# --- compiling ---------------------------------------------------------------------------------


def _compile_world(sdf_world: E.World, model_path: list[Path]) -> World:
    from ..simulation.world import World

    world = World(sdf_world, model_path=model_path)
    world.close()
    return world


def _compile_models(models: tuple[E.Model, ...], model_path: list[Path]) -> World:
    """The models inserted into the default world (renamed if a name is taken)."""
    from ..simulation.world import World

    world = World(model_path=model_path)
    for model in models:
        name, n = model.name, 1
        while name in world.model_names():
            n += 1
            name = f"{model.name}_{n}"
        world.insert_model(model, name=name)
    world.close()
    return world


# --- printing ----------------------------------------------------------------------------------


def _pose(pose: E.FramedPose) -> str:
    text = " ".join(fmt(v) for v in pose.values)
    return f"{text} (relative to {pose.relative_to})" if pose.relative_to else text


def _plural(n: int, word: str, plural: str = "") -> str:
    return f"{n} {word if n == 1 else plural or word + 's'}"


def _print_world(world: E.World) -> None:
    g = world.gravity
    physics = world.physics
    print(
        f"world '{world.name}': timestep {fmt(physics.max_step_size)} s, real-time factor "
        f"{fmt(physics.real_time_factor)}, gravity {fmt(g.x)} {fmt(g.y)} {fmt(g.z)} m/s²"
    )
    for light in world.lights:
        _print_light(light, INDENT)
    for model in world.models:
        _print_model(model, INDENT)


def _print_light(light: E.Light, indent: str) -> None:
    print(f"{indent}light '{light.name}': {light.type}, pose {_pose(light.pose)}")


def _print_model(model: E.Model, indent: str) -> None:
    flags = " (static)" if model.static else ""
    origin = f", from {model.source_uri}" if model.source_uri else ""
    print(f"{indent}model '{model.name}'{flags}: pose {_pose(model.pose)}{origin}")
    inner = indent + INDENT
    for link in model.links:
        print(
            f"{inner}link '{link.name}': mass {fmt(link.inertial.mass)} kg, "
            f"{_plural(len(link.collisions), 'collision')}, "
            f"{_plural(len(link.visuals), 'visual')}"
        )
    for joint in model.joints:
        print(f"{inner}joint '{joint.name}': {joint.type}, {joint.parent} -> {joint.child}")
    for nested in model.models:
        _print_model(nested, inner)
    print(f"{inner}total mass {fmt(model.total_mass())} kg")


def _print_compiled(world: World, indent: str, where: str = "") -> None:
    m = world.model
    print(
        f"{indent}compiled{where}: {_plural(len(world.model_names()), 'model')}, "
        f"{_plural(m.nbody - 1, 'body', 'bodies')}, {_plural(m.njnt, 'joint')}, "
        f"{_plural(m.ngeom, 'geom')}, timestep {fmt(m.opt.timestep)} s"
    )
