"""Watching an online run again in 3D: its arena replayed from a kept snapshot, births and
deaths included, in MuJoCo's web viewer or filmed to an MP4.

``python -m pyrevolve.online.viewer OUTPUT RUN [--time T] (--web | --video OUT.mp4)`` is the
process the dashboard starts for an arena replay (`pyrevolve.dashboard.replay`), one at a
time, as ``revolve replay --web`` is for one robot. It restores run ``RUN`` as it was at
simulated time ``T`` (`replay_from`: the kept snapshot before ``T``, run on to ``T`` with
every rule; without ``T``, the latest snapshot: the arena "live", as last saved) and goes on
from there, writing nothing. It prints two lines on stdout: ``arena: {JSON}`` (the restored
state: the time, births, deaths and every living robot's id and position), then
``web viewer: URL``; with ``--video`` it films ``--seconds`` of the arena from above
instead. After the run's own end the robots move on without rules.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
import time as wallclock
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, TextIO

from ..errors import RevolveError

if TYPE_CHECKING:
    from ..simulation.viewer import LiveView
    from ..simulation.world import World
    from .arena import Arena

__all__ = ["arena_state", "film_arena", "main", "open_arena", "show_arena"]

FRAME = 1.0 / 30.0  # simulated seconds between the states sent to the browsers
_STATE_LINE = "arena: "


def open_arena(
    output: str | Path, run: int, config: dict[str, Any], time: float | None = None
) -> Arena:
    """Run ``run`` of the online experiment in ``output`` (``config``: its stored
    configuration) as it was at simulated ``time`` after that moment's rules (births,
    culls), or at its latest snapshot (``time`` None); RevolveError if it has no snapshot
    then. Close it when done."""
    from .replay import replay_from
    from .snapshots import history

    folder = Path(output) / f"run_{run}"
    kept = history(folder)
    if not kept:
        raise RevolveError(f"{folder}: run {run} has no kept snapshot yet to replay from")
    if time is None:
        time = kept[-1][0]
    elif time < kept[0][0] - 1e-9:
        raise RevolveError(
            f"{folder}: t = {time:g} s is before run {run}'s first snapshot "
            f"(t = {kept[0][0]:g} s); a replay starts from one"
        )
    try:
        return replay_from(folder, time, config)
    except ValueError as exc:
        raise RevolveError(str(exc)) from None


def arena_state(arena: Arena, run: int) -> dict[str, Any]:
    """What the arena holds now: its time, births and deaths, and every living robot (its
    database id as `pyrevolve.online.store` numbers it, its robot id and planar position)."""
    from .store import database_id

    robots = []
    for resident in sorted(arena.residents.values(), key=lambda r: r.id):
        position = resident.manager.last_position
        robots.append(
            {
                "id": database_id(run, resident.id),
                "robot": resident.id,
                "x": float(position.x),
                "y": float(position.y),
            }
        )
    return {
        "run": run,
        "time": arena.world.time,
        "births": arena.births,
        "deaths": arena.deaths,
        "ended": arena.result.reason if arena.result is not None else None,
        "robots": robots,
    }


def _advance(arena: Arena) -> None:
    """One pose sample on: the arena's loop while its run goes on, plain physics after its
    end (the robots move on, no rule fires)."""
    if arena.result is None:
        arena.step()
    else:
        arena.world.run_for(1.0 / arena.settings.pose_update_frequency)


def show_arena(
    arena: Arena,
    *,
    host: str = "127.0.0.1",
    port: int = 0,
    title: str = "Revolve arena",
    out: TextIO | None = None,
    seconds: float | None = None,
) -> float:
    """Show ``arena`` in MuJoCo's web viewer in real time, going on with its rules, until the
    viewer stops, Ctrl-C, or ``seconds`` simulated seconds; prints ``web viewer: URL`` on
    ``out``. Returns the simulated seconds shown. RenderingUnavailable if the viewer cannot
    start."""
    from ..cli._common import open_web_viewer, sigint_deferred

    world = arena.world
    start = world.time
    viewer: LiveView | None = None
    remove: Callable[[], None] | None = None
    try:
        with sigint_deferred():  # a Ctrl-C while it starts comes here, and it is closed
            viewer = open_web_viewer(world.model, world.data, host, port, title, out)
        shown = viewer
        anchor = [wallclock.perf_counter(), world.time]

        def frame(w: World) -> None:
            shown.sync(w.model, w.data)  # a birth or a death is a new model: the page reloads
            ahead = (w.time - anchor[1]) - (wallclock.perf_counter() - anchor[0])
            if ahead > 0:
                wallclock.sleep(ahead)
            elif ahead < -0.25:  # far behind (a birth's compile): keep pace from here
                anchor[:] = [wallclock.perf_counter(), w.time]

        remove = world.add_callback(frame, FRAME)
        while viewer.is_running() and (seconds is None or world.time < start + seconds - 1e-9):
            _advance(arena)
    except KeyboardInterrupt:
        pass  # Ctrl-C (or the dashboard's SIGTERM, see `main`) is how a live replay ends
    finally:
        if remove is not None:
            remove()
        if viewer is not None:
            viewer.close()
    return world.time - start


def film_arena(
    arena: Arena,
    path: str | Path,
    seconds: float,
    *,
    fps: float = 30.0,
    width: int = 800,
    height: int = 600,
) -> int:
    """Film ``seconds`` of ``arena`` going on (births and deaths included) to the MP4
    ``path``, looking down on the robots from above their centre; the frame count."""
    import mujoco
    import numpy as np

    from ..simulation.render import require_rendering

    require_rendering()
    world = arena.world
    points = np.array(
        [[r.manager.last_position.x, r.manager.last_position.y] for r in arena.residents.values()]
        or [[0.0, 0.0]]
    )
    centre = points.mean(axis=0)
    spread = float(np.max(np.linalg.norm(points - centre, axis=1), initial=0.0))
    camera = mujoco.MjvCamera()
    camera.lookat[:] = [centre[0], centre[1], 0.0]
    camera.distance, camera.elevation, camera.azimuth = 1.8 * spread + 2.0, -60.0, 90.0
    stop = world.record_video(path, fps=fps, width=width, height=height, camera=camera)
    end = world.time + seconds
    try:
        while world.time < end - 1e-9:
            _advance(arena)
    finally:
        frames = stop()
    return frames


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m pyrevolve.online.viewer",
        description="Replay run RUN of the online experiment in OUTPUT_DIR from a moment of "
        "it, in MuJoCo's web viewer (--web) or to an MP4 (--video).",
    )
    parser.add_argument("output", metavar="OUTPUT_DIR")
    parser.add_argument("run", metavar="RUN", type=int)
    parser.add_argument(
        "--time", type=float, default=None, help="simulated seconds (default: the last snapshot)"
    )
    parser.add_argument("--database", default=None, metavar="URL")
    parser.add_argument("--name", default=None)
    how = parser.add_mutually_exclusive_group(required=True)
    how.add_argument("--web", action="store_true")
    how.add_argument("--video", type=Path, metavar="OUT.mp4")
    parser.add_argument("--host", default="127.0.0.1")
    parser.add_argument("--port", type=int, default=0)
    parser.add_argument("--seconds", type=float, default=None, help="simulated seconds shown")
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """The replay process: 0 when it ended (Ctrl-C, SIGTERM, --seconds, the video written),
    2 with one ``error:`` line (no such run, no snapshot, no web viewer, no rendering)."""
    import os
    import signal

    from ..experiment.reader import ExperimentReader
    from ..experiment.safe_io import atomic_path

    args = _parser().parse_args(argv)
    out = sys.stdout
    # SIGTERM (the dashboard replacing this replay) ends it as Ctrl-C does
    signal.signal(signal.SIGTERM, signal.default_int_handler)
    try:
        database = args.database or os.environ.get("REVOLVE_DATABASE") or None
        with ExperimentReader(args.output, database=database, name=args.name) as reader:
            config, name = reader.config, reader.name
        if not config.get("online"):
            raise RevolveError(f"{args.output}: experiment '{name}' is not an online run")
        # stdout carries only this module's lines: MuJoCo's viewer prints there from its thread
        with contextlib.redirect_stdout(sys.stderr):
            arena = open_arena(args.output, args.run, config, args.time)
            try:
                print(_STATE_LINE + json.dumps(arena_state(arena, args.run)), file=out, flush=True)
                if args.video is not None:
                    with atomic_path(args.video) as partial:
                        frames = film_arena(arena, partial, args.seconds or 30.0)
                    print(f"video: {args.video} ({frames} frames)", file=sys.stderr)
                else:
                    show_arena(
                        arena,
                        host=args.host,
                        port=args.port,
                        title=f"{name}: run {args.run}",
                        out=out,
                        seconds=args.seconds,
                    )
            finally:
                arena.close()
    except KeyboardInterrupt:
        return 0
    except (RevolveError, OSError) as exc:
        print(f"error: {' '.join(str(exc).split())}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
