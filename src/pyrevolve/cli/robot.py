"""``revolve robot``: check, simulate and export a Revolve robot YAML file."""

from __future__ import annotations

import argparse
import itertools
import math
import sys
from collections import Counter
from pathlib import Path
from types import SimpleNamespace
from typing import TYPE_CHECKING, Any

from ._common import (
    EXIT_ERROR,
    EXIT_INTERRUPTED,
    EXIT_OK,
    EXIT_UNSTABLE,
    SCENE_HELP,
    add_model_path_argument,
    add_terrain_argument,
    add_viewer_arguments,
    build_world,
    error,
    fmt,
    non_negative_float,
    parse_scene_argument,
    positive_float,
    show_live,
)

if TYPE_CHECKING:
    from ..revolve_bot import RevolveBot
    from ..SDF.math import Vector3

DEFAULT_WORLD = Path("worlds/plane.world")
DEFAULT_FITNESS = ("displacement", "displacement_velocity")
POSE_SAMPLE_RATE = 5.0  # Hz of simulated time, Revolve's pose_update_frequency
FORMATS = ("sdf", "urdf", "mjcf", "png", "yaml")
HOLD = "no controller here: motors hold position"

DESCRIPTION = """\
Work with one robot file (Revolve's YAML: id, body, brain).

  check     load the robot, compile it and print what it is made of
  simulate  let it walk in a world and print its fitness and trajectory
  view      watch it walk live, in a window or (--web) in the browser
  export    write it as SDF, URDF, MJCF, a PNG of its body (or brain), or normalised YAML"""

CHECK_DESCRIPTION = """\
Load ROBOT.yaml, compile it for MuJoCo and print its id, modules per type, hinges, sensors,
total mass (as simulated), brain, morphological measures and the analyzer's bounding box and
self-intersections (when those modules are installed)."""

SIMULATE_DESCRIPTION = """\
Put the robot --z metres above the ground of a world (default: worlds/plane.world when it
exists, otherwise a ground plane), let its brain run for --duration simulated seconds, sample
its core pose and ground contacts at 5 Hz into Revolve's RobotManager (evaluation_time =
--duration, no warm-up) and print the requested fitness values, the contacts measure and a
trajectory summary. With --scene, companion robots (each sampled and scored the same way, a
fitness line each) and objects (where each ended) share the world, placed as an experiment's
simulation.scene places them: a companion's lowest point 0.03 m above the ground. Progress
goes to stderr."""

VIEW_DESCRIPTION = """\
Put the robot --z metres above the ground of a world, as simulate does, and show it walking in
real time until the window is closed or Ctrl-C. With --web (for headless machines) MuJoCo's
web viewer serves the simulation to a browser instead and its URL is printed."""

VIEW_EPILOG = """\
examples:
  revolve robot view spider.yaml
  revolve robot view spider.yaml --web --port 8080

exit status:
  0  the window was closed, or Ctrl-C
  2  bad input (robot file, world), no display for a window, or the web viewer cannot start"""

EXPORT_DESCRIPTION = """\
Write ROBOT.yaml in another format: sdf (Revolve's robot SDF with the controller plugin),
urdf (links, boxes and revolute joints; MuJoCo loads it), mjcf (a standalone MuJoCo model on
a ground plane, with one velocity servo per hinge, no brain), png (the body seen from above)
or yaml (the file as this implementation reads it). The default output is ROBOT.yaml.FORMAT."""

CHECK_EPILOG = """\
exit status:
  0  the robot loaded and compiled
  2  it did not (unreadable or malformed YAML, unknown module type...); the error names where"""

SIMULATE_EPILOG = """\
examples:
  revolve robot simulate experiments/examples/yaml/spider.yaml --duration 30
  revolve robot simulate spider.yaml --fitness displacement_velocity_hill --video spider.mp4
  revolve robot simulate spider.yaml --scene '{objects: [{model: ball, pose: [0.5, 0, 0.1]}]}'

exit status:
  0  the simulation ran and stayed stable
  2  bad input (robot file, world, unknown fitness function, no rendering for --video)
  3  the simulation ran but went unstable
  130  interrupted with Ctrl-C (the summary so far is still printed)"""

EXPORT_EPILOG = """\
examples:
  revolve robot export spider.yaml --to urdf -o spider.urdf
  revolve robot export spider.yaml --to png --brain-png spider_brain.png

exit status:
  0  the file was written
  2  it was not (bad robot file, unwritable output, pictures unavailable)"""


# --- parsers ----------------------------------------------------------------------------------


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    parser = subparsers.add_parser(
        "robot",
        help="check, simulate or export a robot YAML file",
        description=DESCRIPTION,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    commands = parser.add_subparsers(dest="robot_command", metavar="SUBCOMMAND", required=True)

    check = commands.add_parser(
        "check",
        help="load and compile a robot, summarise it",
        description=CHECK_DESCRIPTION,
        epilog=CHECK_EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    _robot_argument(check)
    check.set_defaults(run=run_check)

    simulate = commands.add_parser(
        "simulate",
        help="simulate a robot, print its fitness and trajectory",
        description=SIMULATE_DESCRIPTION,
        epilog=SIMULATE_EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    _robot_argument(simulate)
    simulate.add_argument(
        "--duration",
        metavar="S",
        type=non_negative_float,
        default=30.0,
        help="simulated seconds to run, also the evaluation time (default: 30)",
    )
    _placement_arguments(simulate)
    add_terrain_argument(simulate)
    simulate.add_argument("--scene", metavar="SCENE", type=parse_scene_argument, help=SCENE_HELP)
    simulate.add_argument(
        "--seed",
        type=int,
        default=0,
        help="seed of the scene's random placement (default: 0)",
    )
    simulate.add_argument(
        "--fitness",
        metavar="NAME",
        nargs="+",
        action="extend",
        help="fitness functions to report (default: displacement displacement_velocity)",
    )
    simulate.add_argument(
        "--realtime",
        action="store_true",
        help="pace the simulation to wall-clock time (default: as fast as possible)",
    )
    simulate.add_argument(
        "--video",
        metavar="OUT.mp4",
        type=Path,
        help="record a 640x480 H.264 MP4 of the run (needs headless OpenGL: EGL or OSMesa)",
    )
    simulate.add_argument(
        "--fps",
        type=positive_float,
        default=30.0,
        help="video frames per simulated second (default: 30)",
    )
    simulate.add_argument("-q", "--quiet", action="store_true", help="no progress lines")
    simulate.set_defaults(run=run_simulate)

    view = commands.add_parser(
        "view",
        help="watch a robot walk live, in a window or (--web) the browser",
        description=VIEW_DESCRIPTION,
        epilog=VIEW_EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    _robot_argument(view)
    _placement_arguments(view)
    add_viewer_arguments(view)
    view.set_defaults(run=run_view)

    export = commands.add_parser(
        "export",
        help="write a robot as SDF, URDF, MJCF, PNG or YAML",
        description=EXPORT_DESCRIPTION,
        epilog=EXPORT_EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    _robot_argument(export)
    export.add_argument("--to", required=True, choices=FORMATS, help="the output format")
    export.add_argument(
        "-o", "--output", metavar="OUT", type=Path, help="output file (default: ROBOT.yaml.FORMAT)"
    )
    export.add_argument(
        "--brain-png",
        metavar="OUT",
        nargs="?",
        const="",
        help="also draw the brain graph as a PNG (default name: ROBOT.yaml.brain.png)",
    )
    export.set_defaults(run=run_export)
    return parser


def _robot_argument(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("robot", metavar="ROBOT.yaml", help="a Revolve robot YAML file")


def _placement_arguments(parser: argparse.ArgumentParser) -> None:
    """Where the robot goes and how it is simulated: --world, --model-path, --z, --timestep,
    --update-rate (shared by simulate and view)."""
    parser.add_argument(
        "--world",
        metavar="WORLD",
        help=f"an SDF world file or 'default' (default: {DEFAULT_WORLD} if it exists, "
        "else 'default': a ground plane and a sun)",
    )
    add_model_path_argument(parser)
    parser.add_argument(
        "--z",
        metavar="M",
        type=non_negative_float,
        default=0.25,
        help="start height of the robot's core in metres (default: 0.25)",
    )
    parser.add_argument(
        "--timestep",
        metavar="S",
        type=positive_float,
        help="physics step in seconds (default: the world's max_step_size)",
    )
    parser.add_argument(
        "--update-rate",
        metavar="HZ",
        type=positive_float,
        default=8.0,
        help="brain updates per simulated second (default: 8, Revolve's)",
    )


# --- shared -----------------------------------------------------------------------------------


def load_robot(path: str) -> RevolveBot:
    """The robot in a YAML file; raises RevolveError (one line) for anything wrong with it."""
    from ..revolve_bot import RevolveBot

    robot = RevolveBot()
    robot.load_file(path)
    return robot


def _plural(n: int, word: str, plural: str = "") -> str:
    return f"{n} {word if n == 1 else plural or word + 's'}"


def _counts(counter: Counter[str]) -> str:
    return ", ".join(f"{n} {kind}" for kind, n in counter.most_common())


# --- check ------------------------------------------------------------------------------------


def run_check(args: argparse.Namespace) -> int:
    from ..revolve_bot import ActiveHingeModule
    from ..SDF.math import Vector3
    from ..simulation.world import World

    robot = load_robot(args.robot)
    model = robot.to_sdf_model(Vector3(0.0, 0.0, 0.25))
    world = World()
    try:
        name = world.insert_model(model)
        mass = world.total_mass(name)
        m = world.model
        compiled = (
            f"{_plural(len(world.record(name).bodies), 'body', 'bodies')}, "
            f"{_plural(m.njnt - 1, 'hinge joint')}, {_plural(m.nu, 'actuator')}"
        )
    finally:
        world.close()

    modules = list(robot.body.walk())
    print(f"robot '{robot.id}' ({args.robot})")
    print(f"modules: {len(modules)} ({_counts(Counter(module.TYPE for module in modules))})")
    print(f"hinges: {sum(isinstance(module, ActiveHingeModule) for module in modules)}")
    sensors = Counter(s.type for link in model.links for s in link.sensors)
    print(f"sensors: {sum(sensors.values())}" + (f" ({_counts(sensors)})" if sensors else ""))
    print(f"total mass: {fmt(mass)} kg (compiled: {compiled})")
    print(f"brain: {_brain_summary(robot)}")
    _print_measures(robot)
    _print_analysis(robot)
    print("ok")
    return EXIT_OK


def _brain_summary(robot: RevolveBot) -> str:
    from ..revolve_bot import BrainCPG, BrainFixedAngle, BrainNN, UnsupportedBrain
    from ..revolve_bot.brain import BrainCPGBO, BrainCPPNCPG, BrainRLPowerSplines

    brain = robot.brain
    if brain is None:
        return f"none ({HOLD})"
    if isinstance(brain, BrainCPGBO):
        from ..revolve_bot.cpg_topology import cpg_topology

        hinges, pairs = cpg_topology(robot)
        n = len(hinges) + len(pairs)
        return (
            f"bo-cpg, learns {_plural(n, 'CPG weight')} online: "
            f"{brain.parameter('n_init_samples')} {brain.parameter('init_method')} samples + "
            f"{brain.parameter('n_learning_iterations')} UCB steps of "
            f"{fmt(brain.parameter('evaluation_rate'))} s"
        )
    if isinstance(brain, BrainRLPowerSplines):
        return (
            f"rlpower-splines, learns spline policies online: "
            f"{brain.parameter('max_evaluations')} evaluations of "
            f"{fmt(brain.parameter('evaluation_rate'))} s"
        )
    if isinstance(brain, BrainCPPNCPG):
        origin = "its CPPN" if brain.genome else "Revolve's initial CPPN genome"
        return f"cppn-cpg, CPG weights from {origin}"
    if isinstance(brain, BrainCPG):
        from ..revolve_bot.cpg_topology import cpg_topology

        hinges, pairs = cpg_topology(robot)
        return (
            f"cpg, {_plural(len(brain.weights), 'weight')} "
            f"({_plural(len(hinges), 'hinge')} + {_plural(len(pairs), 'coupled pair')}), "
            f"learner {brain.learner.get('type', 'none')}"
        )
    if isinstance(brain, BrainNN):
        layers = Counter(n["layer"] for n in brain.neurons.values())
        detail = f" ({_counts(layers)})" if layers else ""
        return (
            f"neural-network, {_plural(len(brain.neurons), 'neuron')}{detail}, "
            f"{_plural(len(brain.connections), 'connection')}"
        )
    if isinstance(brain, BrainFixedAngle):
        return f"fixed-angle, {fmt(brain.angle)} rad"
    if isinstance(brain, UnsupportedBrain):
        return f"{brain.kind} ({HOLD})"
    return f"{brain.TYPE or type(brain).__name__} ({HOLD})"


def _value(value: Any) -> str:
    if isinstance(value, bool) or not isinstance(value, int | float):
        return str(value)
    return fmt(value)


def _print_measures(robot: RevolveBot) -> None:
    try:
        measures = robot.measure_body()
    except ImportError:
        print("measures: unavailable")
        return
    values = measures.to_dict() if hasattr(measures, "to_dict") else dict(measures)
    print("measures:")
    for key, value in values.items():
        print(f"  {key}: {_value(value)}")


def _print_analysis(robot: RevolveBot) -> None:
    try:
        from ..revolve_bot.analyzer import analyze
    except ImportError:
        print("bounding box: unavailable")
        print("intersections: unavailable")
        return
    analysis = analyze(robot)
    box = analysis.bounding_box
    low, high, size = box.min, box.max, box.max - box.min
    print(
        f"bounding box: min ({fmt(low.x)}, {fmt(low.y)}, {fmt(low.z)}) "
        f"max ({fmt(high.x)}, {fmt(high.y)}, {fmt(high.z)}), "
        f"size {fmt(size.x)} x {fmt(size.y)} x {fmt(size.z)} m"
    )
    pairs = list(analysis.pairs)
    listed = "; ".join(f"{a} / {b}" for a, b in pairs[:10])
    if len(pairs) > 10:
        listed += f"; ... ({len(pairs) - 10} more)"
    print(f"intersections: {analysis.intersections}" + (f" ({listed})" if listed else ""))


# --- simulate ---------------------------------------------------------------------------------


def run_simulate(args: argparse.Namespace) -> int:
    from ..evolution import measures
    from ..evolution.fitness import get as get_fitness
    from ..evolution.robot_manager import RobotManager
    from ..SDF.math import Vector3
    from .simulate import real_time_factor_text, run_with_progress

    fitness_names = list(args.fitness or DEFAULT_FITNESS)
    functions = [(name, get_fitness(name)) for name in fitness_names]  # fail fast on a typo
    if args.video is not None:
        from ..simulation.render import require_rendering

        require_rendering()
        if not args.video.parent.is_dir():
            raise FileNotFoundError(2, "no such folder for the video", str(args.video.parent))
    world_name = _world_name(args)

    robot = load_robot(args.robot)
    z = args.z
    if args.terrain is not None:  # --z above the terrain's top within 0.25 m of the origin
        from ..simulation.terrains import ground_height

        z += ground_height(args.terrain, -0.25, 0.25, -0.25, 0.25)
    model = robot.to_sdf_model(Vector3(0.0, 0.0, z), update_rate=args.update_rate)
    world = build_world(world_name, [], args.model_path, args.timestep, args.terrain)
    try:
        name = world.insert_model(model)
        members = _add_scene(world, robot, args)
        conf = SimpleNamespace(
            evaluation_time=args.duration,
            pose_update_frequency=POSE_SAMPLE_RATE,
            warmup_time=0.0,
        )
        start = world.link_pose(name, "Core")
        manager = RobotManager(conf, robot, start.position, world.time)
        samples = [start.position]
        companions = [
            (m, bot, RobotManager(conf, bot, world.link_pose(m.name, "Core").position, world.time))
            for m, bot in members
            if bot is not None
        ]
        objects = {m.name: world.model_pose(m.name).position for m, bot in members if bot is None}

        def sample(w: Any) -> None:
            pose = w.link_pose(name, "Core")
            manager.update(w.time, pose, contacts=w.contact_count(name))
            samples.append(pose.position)
            for member, _bot, other in companions:
                there = w.link_pose(member.name, "Core")
                other.update(w.time, there, contacts=w.contact_count(member.name))

        manager.update(world.time, start, contacts=world.contact_count(name))
        for member, _bot, other in companions:
            there = world.link_pose(member.name, "Core")
            other.update(world.time, there, contacts=world.contact_count(member.name))
        world.add_callback(sample, 1.0 / POSE_SAMPLE_RATE)
        stop_video = None
        if args.video is not None:
            stop_video = world.record_video(args.video, fps=args.fps, width=640, height=480)
        start_time = world.time
        try:
            wall, interrupted = run_with_progress(
                world, args.duration, realtime=args.realtime, quiet=args.quiet
            )
        finally:
            if stop_video is not None:
                frames = stop_video()
                print(
                    f"video: {args.video} ({frames} frames at {args.fps:g} fps)",
                    file=sys.stderr,
                )
        simulated = world.time - start_time
        end = world.link_pose(name, "Core")
        ends = {n: world.model_pose(n).position for n in objects}
        stable = world.stable
        events = len(world.instabilities)
    finally:
        world.close()

    print(
        f"robot '{robot.id}' in {world_name}: simulated {simulated:.3f} s in {wall:.3f} s "
        f"wall time (real-time factor {real_time_factor_text(simulated, wall)})"
    )
    for fitness_name, function in functions:
        print(f"fitness {fitness_name}: {_value(function(manager, robot))}")
    points, reports = sum(manager._contacts), len(manager._contacts)
    print(
        f"contacts: {measures.contacts(manager, robot):.4f} per module "
        f"({points} ground contact points in {reports} samples)"
    )
    for member, bot, other in companions:
        values = ", ".join(f"{f} {_value(function(other, bot))}" for f, function in functions)
        print(f"{member.name} ({member.source}, robot '{bot.id}'): fitness {values}")
    for object_name, first in objects.items():
        last = ends[object_name]
        print(
            f"{object_name}: start {first.x:.4f} {first.y:.4f} {first.z:.4f} m, "
            f"end {last.x:.4f} {last.y:.4f} {last.z:.4f} m"
        )
    _print_trajectory(samples, end.position, stable, events)
    if interrupted:
        print("interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    return EXIT_OK if stable else EXIT_UNSTABLE


def _add_scene(world: Any, robot: RevolveBot, args: argparse.Namespace) -> list[tuple[Any, Any]]:
    """``--scene``'s companions and objects, inserted into ``world`` around ``robot`` (at the
    origin): each member with its robot (None for an object)."""
    if args.scene is None:
        return []
    from ..experiment.evaluation import SimulationSettings
    from ..revolve_bot.analyzer import analyze
    from ..scenes import check_objects, companions_of, scene_members
    from ..scenes.robots import robot_from_yaml

    paths = [str(p) for p in world.model_path.paths]
    check_objects(args.scene, paths, "--scene")  # names the object whose model is missing
    members = scene_members(
        args.scene,
        companions_of(args.scene),
        analyze(robot).bounding_box,
        seed=args.seed,
        z_start=SimulationSettings.z_start,
        terrain=args.terrain,
        update_rate=args.update_rate,
        model_path=paths,
    )
    out = []
    for member in members:
        world.insert_model(member.model)
        bot = robot_from_yaml(member.robot_yaml) if member.kind == "robot" else None
        out.append((member, bot))
    return out


def _print_trajectory(samples: list[Vector3], end: Vector3, stable: bool, events: int) -> None:
    first = samples[0]
    path = sum(math.hypot(b.x - a.x, b.y - a.y) for a, b in itertools.pairwise(samples))
    path += math.hypot(end.x - samples[-1].x, end.y - samples[-1].y)
    print(f"start xy: {first.x:.4f} {first.y:.4f} m")
    print(f"end xy: {end.x:.4f} {end.y:.4f} m")
    print(f"displacement: {math.hypot(end.x - first.x, end.y - first.y):.4f} m")
    print(f"path length: {path:.4f} m ({len(samples)} samples at {POSE_SAMPLE_RATE:g} Hz)")
    print(f"final height: {end.z:.4f} m")
    status = "stable" if stable else f"UNSTABLE ({_plural(events, 'event')})"
    print(f"status: {status}")


# --- export -----------------------------------------------------------------------------------


def run_view(args: argparse.Namespace) -> int:
    from ..SDF.math import Vector3
    from ..simulation.viewer import display_available

    if not args.web and not display_available():
        error(
            "no display for the live viewer (DISPLAY and WAYLAND_DISPLAY are not set); add "
            "--web to watch it in a browser, or use 'revolve robot simulate ... --video out.mp4'"
        )
        return EXIT_ERROR
    robot = load_robot(args.robot)
    model = robot.to_sdf_model(Vector3(0.0, 0.0, args.z), update_rate=args.update_rate)
    world = build_world(_world_name(args), [], args.model_path, args.timestep)
    try:
        world.insert_model(model)
    except BaseException:
        world.close()
        raise
    show_live(world, args, title=f"revolve robot view {args.robot}")
    return EXIT_OK


def _world_name(args: argparse.Namespace) -> str:
    """--world, else worlds/plane.world where it exists, else the default ground plane."""
    return args.world or (str(DEFAULT_WORLD) if DEFAULT_WORLD.is_file() else "default")


def run_export(args: argparse.Namespace) -> int:
    source = Path(args.robot)
    out: Path = args.output or Path(f"{source}.{args.to}")
    brain_out = None
    if args.brain_png is not None:
        brain_out = Path(args.brain_png) if args.brain_png else Path(f"{source}.brain.png")
    for target in (out, brain_out):
        if target is not None and target.resolve() == source.resolve():
            error(f"{target}: refusing to overwrite the robot file itself")
            return EXIT_ERROR
        if target is not None and not target.parent.is_dir():
            raise FileNotFoundError(2, "no such folder for the output", str(target.parent))

    robot = load_robot(args.robot)
    if args.to == "png":
        if not _render(robot.render2d, out, "body"):
            return EXIT_ERROR
    else:
        robot.save_file(out, args.to)
    print(f"wrote {out} ({args.to})")
    if brain_out is not None:
        if not _render(robot.render_brain, brain_out, "brain"):
            return EXIT_ERROR
        print(f"wrote {brain_out} (brain png)")
    return EXIT_OK


def _render(draw: Any, path: Path, what: str) -> bool:
    try:
        draw(path)
    except ImportError as exc:
        error(f"cannot draw the {what} picture: rendering is not available ({exc})")
        return False
    return True
