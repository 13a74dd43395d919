"""Helpers shared by the ``revolve`` commands: messages, arguments, building a world."""

from __future__ import annotations

import argparse
import contextlib
import math
import signal
import sys
import threading
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, TextIO

if TYPE_CHECKING:
    import mujoco

    from ..SDF.math import Pose
    from ..simulation.viewer import LiveView
    from ..simulation.world import World

EXIT_OK = 0
EXIT_ERROR = 2
EXIT_UNSTABLE = 3
EXIT_INTERRUPTED = 130

DEFAULT_WORLDS = ("default", "empty")

INSERT_HELP = (
    "insert a model: an SDF file, a model folder, model://NAME or a bare NAME found on the "
    "model path; append @x,y,z or @x,y,z,roll,pitch,yaw (metres, radians) to place it, "
    "e.g. --insert model://wood_cube_10cm@0,0,1 (repeatable; a repeated model gets a _2, _3... "
    "suffix); a file holding only a <light>, like model://sun, adds a world light"
)
MODEL_PATH_HELP = (
    "folder searched for model://NAME before GAZEBO_MODEL_PATH (repeatable); the {what} "
    "folder, a models/ folder in or beside it, and ./models are searched too"
)


def error(message: str) -> None:
    """Print ``error: <message>`` on stderr, one line per line of the message."""
    for line in str(message).splitlines() or [""]:
        print(f"error: {line}", file=sys.stderr)


def warning(message: str) -> None:
    """Print ``warning: <message>`` on stderr as one line."""
    print(f"warning: {' '.join(str(message).split())}", file=sys.stderr)


@contextlib.contextmanager
def mujoco_warnings_as_lines() -> Iterator[None]:
    """Route MuJoCo's C warnings to ``warning: MuJoCo: ...`` lines (no MUJOCO_LOG.TXT).

    Divergence warnings are dropped: `World` reports those itself as InstabilityWarning.
    """
    import mujoco

    def show(text: str) -> None:
        if not text.startswith("Nan, Inf or huge value"):
            warning(f"MuJoCo: {text}")

    previous = mujoco.get_mju_user_warning()
    mujoco.set_mju_user_warning(show)
    try:
        yield
    finally:
        mujoco.set_mju_user_warning(previous)


def positive_float(text: str) -> float:
    """argparse type: a finite number > 0."""
    value = _float(text)
    if not value > 0:
        raise argparse.ArgumentTypeError(f"must be positive, got {text}")
    return value


def non_negative_float(text: str) -> float:
    """argparse type: a finite number ≥ 0."""
    value = _float(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"must not be negative, got {text}")
    return value


def _float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"must be finite, got {text}")
    return value


# --- arguments -----------------------------------------------------------------------------


def add_world_arguments(parser: argparse.ArgumentParser) -> None:
    """WORLD, --insert, --model-path and --timestep, as simulate and view take them."""
    parser.add_argument(
        "world",
        metavar="WORLD",
        help="an SDF world file, or 'default' / 'empty' for a ground plane and a sun",
    )
    parser.add_argument(
        "--insert",
        metavar="MODEL[@POSE]",
        action="append",
        default=[],
        type=parse_insert,
        help=INSERT_HELP,
    )
    add_model_path_argument(parser)
    parser.add_argument(
        "--timestep",
        metavar="S",
        type=positive_float,
        help="physics step in seconds (default: the world's max_step_size)",
    )


def add_model_path_argument(parser: argparse.ArgumentParser, what: str = "WORLD file's") -> None:
    """``--model-path DIR`` (repeatable); ``what`` names the file whose folder is searched."""
    parser.add_argument(
        "--model-path",
        metavar="DIR",
        action="append",
        default=[],
        help=MODEL_PATH_HELP.format(what=what),
    )


@dataclass(frozen=True)
class Insert:
    """One ``--insert`` value: where the model comes from and an optional placement."""

    source: str
    pose: tuple[float, ...] | None = None  # x y z [roll pitch yaw]

    def placement(self) -> Pose | None:
        if self.pose is None:
            return None
        from ..SDF.math import Pose

        return Pose.from_xyz_rpy(*self.pose)


def parse_insert(text: str) -> Insert:
    """argparse type for ``--insert MODEL[@x,y,z[,roll,pitch,yaw]]``.

    The suffix after the last ``@`` is a pose only if it is 3 or 6 comma-separated numbers,
    so paths containing ``@`` still work.
    """
    source, sep, suffix = text.rpartition("@")
    if sep and source:
        try:
            values = tuple(float(v) for v in suffix.split(","))
        except ValueError:
            values = ()
        if len(values) in (3, 6) and all(math.isfinite(v) for v in values):
            return Insert(source, values)
        if "," in suffix:
            raise argparse.ArgumentTypeError(
                f"bad pose {suffix!r} in {text!r}: expected @x,y,z or @x,y,z,roll,pitch,yaw"
            )
    if not text:
        raise argparse.ArgumentTypeError("empty model")
    return Insert(text)


# --- model path and world ---------------------------------------------------------------------


def model_path_for(paths: Iterable[str], near: str | Path | None = None) -> list[Path]:
    """The ``--model-path`` folders; then ``near``'s folder, a ``models/`` folder in it or
    beside it (Revolve's ``worlds/`` + ``models/`` layout), and ``./models``, as Revolve's
    supervisor adds ``models_dir_path``."""
    out = [Path(p) for p in paths]
    for p in out:
        if not p.is_dir():
            warning(f"--model-path {p} is not a folder")
    candidates = []
    if near is not None:
        folder = Path(near).parent
        candidates += [folder, folder / "models", folder.parent / "models"]
    candidates.append(Path.cwd() / "models")
    out += [c for c in candidates if c.is_dir()]
    return out


def is_default_world(world: str) -> bool:
    return world.lower() in DEFAULT_WORLDS and not Path(world).is_file()


TERRAIN_HELP = (
    "a generated ground in place of the world's ground plane: TYPE[,KEY=VALUE...] "
    "(flat, crater, rugged, bowl, steps, tilted; e.g. crater,seed=3,size=10x10,ruggedness=0.2) "
    "or a YAML/JSON mapping ('{type: crater, seed: 3}'); the keys of an experiment's "
    "simulation.terrain"
)


SCENE_HELP = (
    "companions and objects besides the robot: a YAML file or mapping with the keys of an "
    "experiment's simulation.scene, companions from robot files, e.g. '{companions: {from: "
    "[gecko.yaml], placement: random}, objects: [{model: ball, pose: [0.5, 0, 0.1]}]}'"
)


def parse_scene_argument(text: str) -> Any:
    """``--scene``'s value (a YAML file, or a YAML mapping) as a `SceneSpec` whose companions
    come from robot files (argparse reports a bad one)."""
    import yaml

    from ..scenes import SceneError, parse_scene

    try:
        data = yaml.safe_load(Path(text).read_text() if Path(text).is_file() else text)
    except (OSError, yaml.YAMLError) as exc:
        raise argparse.ArgumentTypeError(f"not a readable YAML file or mapping: {exc}") from None
    try:
        scene = parse_scene(data, "--scene")
    except SceneError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None
    if scene is not None and scene.companions is not None and scene.companions.from_population:
        raise argparse.ArgumentTypeError(
            "--scene.companions.from: 'population' needs an experiment; give robot YAML files"
        )
    return scene


def parse_terrain_argument(text: str) -> Any:
    """``--terrain``'s value as a `TerrainSpec` (argparse reports a bad one)."""
    from ..simulation.terrains import TerrainError, parse_terrain

    try:
        return parse_terrain(text, "--terrain")
    except TerrainError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def add_terrain_argument(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--terrain", metavar="SPEC", type=parse_terrain_argument, help=TERRAIN_HELP)


def build_world(
    world: str,
    inserts: Sequence[Insert],
    model_path: Sequence[str],
    timestep: float | None = None,
    terrain: Any = None,
) -> World:
    """The `World` named by a WORLD argument with the ``--insert`` models added, on
    ``terrain`` (a `TerrainSpec`) when given."""
    from ..simulation.world import World

    if terrain is not None and terrain.type != "flat":
        from ..SDF.parser import load_world, parse_string
        from ..SDF.resolver import ModelPath
        from ..simulation.terrains import with_terrain
        from ..simulation.world import DEFAULT_WORLD_SDF

        if is_default_world(world):
            paths = model_path_for(model_path)
            sdf = parse_string(DEFAULT_WORLD_SDF).worlds[0]
        else:
            path = Path(world)
            if not path.exists():
                raise FileNotFoundError(2, "no such world file", str(path))
            paths = [path.parent, *model_path_for(model_path, path)]
            sdf = load_world(path, model_path=ModelPath(paths))
        sim = World(with_terrain(sdf, terrain), model_path=paths, timestep=timestep)
    elif is_default_world(world):
        sim = World(model_path=model_path_for(model_path), timestep=timestep)
    else:
        path = Path(world)
        if not path.exists():
            raise FileNotFoundError(2, "no such world file", str(path))
        sim = World(path, model_path=model_path_for(model_path, path), timestep=timestep)
    for item in inserts:
        insert(sim, item)
    return sim


def insert(world: World, item: Insert) -> str:
    """Insert one ``--insert`` model (or a light-only file such as ``model://sun``, as a
    world light), renaming it ``NAME_2``... if the name is taken by a model or light."""
    from ..simulation.world import load_entity

    source = item.source
    if not Path(source).exists() and not source.startswith("model://") and _bare_name(source):
        source = f"model://{source}"
    entity = load_entity(source, model_path=world.model_path)
    taken = set(world.model_names()) | set(world.light_names())
    name, n = entity.name, 1
    while name in taken:
        n += 1
        name = f"{entity.name}_{n}"
    return world.insert_model(entity, item.placement(), name=name)


def _bare_name(text: str) -> bool:
    return "/" not in text and "\\" not in text and not text.endswith((".sdf", ".world", ".urdf"))


# --- formatting -------------------------------------------------------------------------------


def fmt(value: float) -> str:
    """A number in its shortest readable form (no ``-0``)."""
    text = f"{value:.6g}"
    return "0" if text in ("-0", "0") else text


# --- live viewers --------------------------------------------------------------------------

WEB_HELP = (
    "serve MuJoCo's web viewer instead of opening a window, and print its URL: for headless "
    "machines (it binds 127.0.0.1; see --host)"
)


def port_number(text: str) -> int:
    """argparse type: a TCP port, 0..65535 (0: the first free one)."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a port number: {text!r}") from None
    if not 0 <= value <= 65535:
        raise argparse.ArgumentTypeError(f"must be in 0..65535, got {text}")
    return value


def add_viewer_arguments(parser: argparse.ArgumentParser) -> None:
    """``--web``, ``--host`` and ``--port`` for the commands that show a live simulation."""
    parser.add_argument("--web", action="store_true", help=WEB_HELP)
    parser.add_argument(
        "--host",
        default="127.0.0.1",
        help="address the web viewer listens on (default 127.0.0.1: this machine only; "
        "0.0.0.0 or :: for every interface; it has no authentication)",
    )
    parser.add_argument(
        "--port",
        type=port_number,
        default=0,
        help="web viewer port (default 0: the first free port from 8080)",
    )


def open_web_viewer(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    host: str,
    port: int,
    title: str,
    out: TextIO | None = None,
) -> LiveView:
    """Start the web viewer on ``model``/``data`` and print ``web viewer: URL`` on ``out``
    (stdout; the dashboard reads that line), how to reach it on stderr."""
    from ..simulation.web_viewer import WebLiveViewer, is_loopback, tunnel_hint

    viewer = WebLiveViewer(model, data, host=host, port=port, title=title)
    try:
        print(f"web viewer: {viewer.url}", file=out or sys.stdout, flush=True)
        if is_loopback(viewer.host):
            print(f"  {tunnel_hint(viewer.port)}", file=sys.stderr, flush=True)
        else:
            warning(
                f"the web viewer listens on {viewer.host} without authentication: anyone who "
                "can reach that address can watch"
            )
    except BaseException:  # a viewer left serving at exit crashes the interpreter's teardown
        viewer.close()
        raise
    return viewer


@contextlib.contextmanager
def sigint_deferred() -> Iterator[None]:
    """A Ctrl-C during the block is delivered when the block ends (in the main thread;
    elsewhere a no-op). Start a viewer in it, assigned to a name that the caller's
    ``finally`` closes: a Ctrl-C while the viewer's threads start then still closes it (a
    viewer left serving at the interpreter's exit crashes its teardown, SIGSEGV)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    caught: list[int] = []
    previous = signal.signal(signal.SIGINT, lambda signum, frame: caught.append(signum))
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
        if caught:
            signal.raise_signal(signal.SIGINT)  # to the handler the block found


@contextlib.contextmanager
def sigint_ignored() -> Iterator[None]:
    """SIGINT ignored for the block (in the main thread; elsewhere a no-op): a second Ctrl-C
    must not cut a viewer's shutdown short."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


def open_viewer(
    world: World, args: argparse.Namespace, title: str, out: TextIO | None = None
) -> LiveView:
    """The live viewer ``args`` ask for: the web viewer (``--web``) or a window."""
    world.prepare_compiled_steps()  # before the viewer runs: a Ctrl-C then ends a plain loop
    if args.web:
        return open_web_viewer(world.model, world.data, args.host, args.port, title, out)
    from ..simulation.viewer import LiveViewer

    return LiveViewer(world.model, world.data)


def show_live(
    world: World, args: argparse.Namespace, title: str, frame: float = 1.0 / 60.0
) -> None:
    """Open the live viewer ``args`` ask for (`open_viewer`) and simulate ``world`` in real
    time, showing each frame, until the viewer closes or Ctrl-C, at any moment, its start
    included; closes both."""
    viewer: LiveView | None = None
    try:
        with sigint_deferred():
            viewer = open_viewer(world, args, title)
        while viewer.is_running():
            world.run_for(frame, realtime=True)
            viewer.sync(world.model, world.data)
    except KeyboardInterrupt:
        pass
    finally:
        with sigint_ignored():
            if viewer is not None:
                viewer.close()
            world.close()
