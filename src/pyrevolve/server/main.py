"""``revolve simulator WORLD --port P`` (also ``python -m pyrevolve.server``): the simulator
process that `DynamicSimSupervisor` starts. Accepts gzserver's common flags (``--verbose``,
``-u`` to start paused)."""

from __future__ import annotations

import argparse
import asyncio
import logging
import math
import signal
import sys
import warnings
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from .. import __version__
from ..errors import RevolveError
from .limits import Limits

if TYPE_CHECKING:
    from ..simulation.viewer import LiveView
    from ..simulation.world import World

__all__ = ["add_arguments", "main", "run"]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("world", help="SDF world file, or 'default' for a ground plane and a sun")
    parser.add_argument("--port", type=int, default=11345, help="TCP port (default 11345)")
    parser.add_argument(
        "--host",
        default=None,
        help="address to listen on (default 127.0.0.1; give another one explicitly "
        "to accept remote clients)",
    )
    parser.add_argument("-u", "--paused", action="store_true", help="start paused")
    parser.add_argument("--verbose", action="store_true", help="log every request")
    parser.add_argument("--realtime", action="store_true", help="run at real time (default: fast)")
    parser.add_argument(
        "--gui",
        action="store_true",
        help="show the simulation live: in a window where there is a display, else in MuJoCo's "
        "web viewer (its URL is printed; it listens on --host, on --viewer-port)",
    )
    parser.add_argument(
        "--viewer-port",
        type=int,
        default=0,
        help="port of the web viewer --gui starts without a display (default 0: the first "
        "free port from 8080)",
    )
    parser.add_argument(
        "--model-path",
        action="append",
        default=[],
        metavar="DIR",
        help="folder searched for model://NAME (repeatable)",
    )
    parser.add_argument("--timestep", type=float, default=None, help="physics step override (s)")
    parser.add_argument(
        "--state-frequency",
        type=float,
        default=5.0,
        help="robot state updates per simulated second (default 5)",
    )
    parser.add_argument(
        "--exit-with-parent",
        action="store_true",
        help="exit when the process that started this one ends",
    )
    defaults = Limits()
    parser.add_argument(
        "--max-connections",
        type=int,
        default=defaults.max_connections,
        metavar="N",
        help=f"clients connected at once; more are refused (default {defaults.max_connections})",
    )
    parser.add_argument(
        "--max-buffered",
        type=_mebibytes,
        default=defaults.max_buffered,
        metavar="MIB",
        help="MiB buffered for frames still arriving, all clients together; a frame that "
        f"would pass it is refused (default {defaults.max_buffered // 2**20})",
    )
    parser.add_argument(
        "--frame-timeout",
        type=float,
        default=defaults.frame_timeout,
        metavar="S",
        help="seconds a frame may take to arrive once it has begun; a slower one closes the "
        f"connection (default {defaults.frame_timeout:g})",
    )
    parser.add_argument(
        "--max-snapshots",
        type=int,
        default=defaults.max_snapshots,
        metavar="N",
        help="world snapshots (create_snapshot) kept in memory; a new one past N drops the "
        f"oldest (default {defaults.max_snapshots})",
    )
    parser.add_argument(
        "--allow-any-path",
        action="store_true",
        help="let requests name files anywhere (default: only on the model path and in the "
        "world's folder) and let learners write their output_directory",
    )


def _mebibytes(text: str) -> int:
    value = float(text)
    if not (value >= 0 and math.isfinite(value)):
        raise argparse.ArgumentTypeError(f"not a size in MiB: {text}")
    return int(value * 2**20)


def _print(line: str) -> None:
    print(line, flush=True)


def run(args: argparse.Namespace) -> int:
    from ..cli._common import sigint_deferred
    from ..simulation.world import World

    _print(f"MuJoCo multi-robot simulator (Revolve on MuJoCo {__version__})")
    host = args.host or "127.0.0.1"
    model_path = [Path(p) for p in args.model_path] + [Path.cwd() / "models"]
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            if args.world.lower() in ("default", "empty"):
                world = World(model_path=model_path, timestep=args.timestep)
            else:
                world = World(args.world, model_path=model_path, timestep=args.timestep)
        for warning in caught:
            _print(f"warning: {warning.message}")
    except (RevolveError, OSError) as exc:
        print(f"error: {exc}", file=sys.stderr, flush=True)
        return 2
    viewer: LiveView | None = None
    try:
        with sigint_deferred():  # a Ctrl-C while it starts: it is closed below
            viewer = _open_gui(world, host, args.viewer_port) if args.gui else None
        return _serve(args, world, host, viewer)
    finally:  # a viewer left serving at exit crashes the interpreter's teardown
        if viewer is not None:
            viewer.close()


def _serve(args: argparse.Namespace, world: World, host: str, viewer: LiveView | None) -> int:
    """The simulator server on ``world`` until it stops; its exit status."""
    from .simulator import SimulatorServer

    _show_learning(_print)
    try:
        limits = Limits(
            max_connections=args.max_connections,
            max_buffered=args.max_buffered,
            frame_timeout=args.frame_timeout,
            max_snapshots=args.max_snapshots,
        )
    except RevolveError as exc:
        print(f"error: {exc}", file=sys.stderr, flush=True)
        return 2
    server = SimulatorServer(
        world,
        host=host,
        port=args.port,
        realtime=args.realtime,
        paused=args.paused,
        state_frequency=args.state_frequency,
        verbose=args.verbose,
        log=_print,
        exit_with_parent=args.exit_with_parent,
        viewer=viewer,
        limits=limits,
        allow_any_path=args.allow_any_path,
    )

    async def serve() -> None:
        loop = asyncio.get_running_loop()
        for sig in (signal.SIGTERM, signal.SIGINT):
            loop.add_signal_handler(sig, server.stop)
        try:
            await server.start()
        except OSError as exc:
            print(
                f"error: cannot listen on {host}:{args.port}: {exc.strerror}",
                file=sys.stderr,
                flush=True,
            )
            raise SystemExit(2) from None
        _print(
            f"listening on {host}:{args.port} ({'paused' if world.paused else 'running'}, "
            f"{'real time' if args.realtime else 'as fast as possible'}, "
            f"timestep {world.timestep} s)"
        )
        await server.serve()

    try:
        asyncio.run(serve())
    except SystemExit as exc:
        return int(exc.code or 0)
    if server.exit_code:
        print(
            f"error: simulator stopped after a failure (exit status {server.exit_code})",
            file=sys.stderr,
            flush=True,
        )
        return server.exit_code
    _print("simulator stopped")
    return 0


def _open_gui(world: World, host: str, port: int) -> LiveView | None:
    """``--gui``: a window where there is a display, else the web viewer; None (and a notice)
    when neither starts, so the simulator runs headless rather than not at all."""
    from ..cli._common import open_web_viewer
    from ..simulation.viewer import LiveViewer, display_available

    if display_available():
        try:
            return LiveViewer(world.model, world.data)
        except RevolveError as exc:
            _print(f"notice: {exc}; trying the web viewer")
    try:
        return open_web_viewer(world.model, world.data, host, port, title="simulator")
    except RevolveError as exc:
        _print(f"notice: {exc}; running headless")
        return None


def _show_learning(sink: Callable[[str], None]) -> None:
    """Learning brains' evaluations (``pyrevolve.learning``) become status lines, as Revolve's
    C++ learners printed theirs to Gazebo's output."""

    class _Lines(logging.Handler):
        def emit(self, record: logging.LogRecord) -> None:
            sink(self.format(record))

    learning = logging.getLogger("pyrevolve.learning")
    if not any(isinstance(h, _Lines) for h in learning.handlers):
        learning.addHandler(_Lines())
    learning.setLevel(logging.INFO)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="revolve simulator", description=__doc__)
    add_arguments(parser)
    return run(parser.parse_args(argv))
