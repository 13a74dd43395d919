"""``revolve simulate``: run a world headless, print where every model ended up."""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ._common import (
    EXIT_INTERRUPTED,
    EXIT_OK,
    EXIT_UNSTABLE,
    add_terrain_argument,
    add_world_arguments,
    build_world,
    fmt,
    insert,
    non_negative_float,
    positive_float,
)

if TYPE_CHECKING:
    from ..simulation.world import World

PROGRESS_STEPS = 10  # one status line per 10% of the duration

DESCRIPTION = """\
Simulate WORLD for --duration seconds of simulated time, as fast as possible (or in real time
with --realtime), printing progress on stderr, then a table of every model's final pose
(the model frame: x y z in metres, roll pitch yaw in radians), its mass and whether it stayed
stable, and the real-time factor achieved."""

EPILOG = """\
examples:
  revolve simulate default --insert model://wood_cube_10cm@0,0,0.5 --duration 2
  revolve simulate worlds/simple_arm.world --model-path models --video arm.mp4

exit status:
  0  the simulation ran and stayed stable
  2  bad input (unreadable or malformed SDF, unknown model, no headless rendering for --video)
  3  the simulation ran but went unstable (the physics diverged and models were reset)
  130  interrupted with Ctrl-C (the summary so far is still printed)"""


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    parser = subparsers.add_parser(
        "simulate",
        help="run a world headless and report final poses",
        description=DESCRIPTION,
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    add_world_arguments(parser)
    add_terrain_argument(parser)
    parser.add_argument(
        "--duration",
        metavar="S",
        type=non_negative_float,
        default=10.0,
        help="simulated seconds to run (default: 10)",
    )
    parser.add_argument(
        "--realtime",
        action="store_true",
        help="pace the simulation to wall-clock time times the world's "
        "real_time_factor (default: as fast as possible)",
    )
    parser.add_argument(
        "--video",
        metavar="OUT.mp4",
        type=Path,
        help="record a 640x480 H.264 MP4 of the run (needs headless OpenGL: EGL or OSMesa)",
    )
    parser.add_argument(
        "--fps",
        type=positive_float,
        default=30.0,
        help="video frames per simulated second (default: 30)",
    )
    parser.add_argument("-q", "--quiet", action="store_true", help="no progress lines on stderr")
    parser.set_defaults(run=run)
    return parser


def run(args: argparse.Namespace) -> int:
    if args.video is not None:
        from ..simulation.render import require_rendering

        require_rendering()  # fail before spending time on the simulation
        folder = args.video.parent
        if not folder.is_dir():
            raise FileNotFoundError(2, "no such folder for the video", str(folder))
    world = build_world(args.world, [], args.model_path, args.timestep, args.terrain)
    try:
        for item in args.insert:
            name = insert(world, item)
            if name in world.light_names():  # models show in the summary table; lights here
                print(light_line(world, name))
        stop_video = None
        if args.video is not None:
            stop_video = world.record_video(args.video, fps=args.fps, width=640, height=480)
        start_sim = world.time
        try:
            wall, interrupted = run_with_progress(
                world, args.duration, realtime=args.realtime, quiet=args.quiet
            )
        finally:
            if stop_video is not None:
                frames = stop_video()
                print(f"video: {args.video} ({frames} frames at {args.fps:g} fps)", file=sys.stderr)
        print_summary(world, world.time - start_sim, wall)
        if interrupted:
            print("interrupted", file=sys.stderr)
            return EXIT_INTERRUPTED
        return EXIT_OK if world.stable else EXIT_UNSTABLE
    finally:
        world.close()


def light_line(world: World, name: str) -> str:
    """``light sun_2: directional at 0 0 10, direction -0.5 0.1 -0.9, shadows`` (the
    direction as the SDF gives it, in the light's frame)."""
    light = world.light(name)
    pose = light.pose.transform
    where = " ".join(fmt(v) for v in pose.position)
    direction = " ".join(fmt(v) for v in light.direction)
    shadows = ", shadows" if light.cast_shadows else ""
    return f"light {name}: {light.type} at {where}, direction {direction}{shadows}"


def run_with_progress(
    world: World, duration: float, *, realtime: bool, quiet: bool
) -> tuple[float, bool]:
    """Run ``duration`` simulated seconds in 10 chunks, a status line after each.

    Returns the wall time taken and whether Ctrl-C stopped the run early.
    """
    dt = float(world.model.opt.timestep)
    total = round(duration / dt)
    start_sim, start_wall = world.time, time.perf_counter()
    done = 0
    for i in range(1, PROGRESS_STEPS + 1):
        target = round(total * i / PROGRESS_STEPS)
        if target > done:
            try:
                world.run_for((target - done) * dt, realtime=realtime)
            except KeyboardInterrupt:
                return time.perf_counter() - start_wall, True
            done = target
            if not quiet:
                wall = time.perf_counter() - start_wall
                sim = world.time - start_sim
                print(
                    f"[{100 * i // PROGRESS_STEPS:3d}%] t={world.time:.3f} s  "
                    f"wall {wall:.2f} s  real-time factor {real_time_factor_text(sim, wall)}",
                    file=sys.stderr,
                )
    return time.perf_counter() - start_wall, False


def real_time_factor_text(sim: float, wall: float) -> str:
    if wall <= 0:
        return "inf" if sim > 0 else "-"
    factor = sim / wall
    return f"{factor:.3g}x" if factor < 1000 else f"{factor:.0f}x"


def print_summary(world: World, simulated: float, wall: float) -> None:
    """The per-model table and the timing line, on stdout."""
    rows = world.summary()
    header = ("model", "x", "y", "z", "roll", "pitch", "yaw", "mass", "status")
    table: list[tuple[str, ...]] = [header]
    for row in rows:
        n = len(row.events)
        status = "stable" if row.stable else f"UNSTABLE ({n} event{'' if n == 1 else 's'})"
        numbers = [_num(v) for v in (*row.position, *row.rpy)]
        table.append((row.name, *numbers, f"{row.mass:.3f}", status))
    widths = [max(len(r[i]) for r in table) for i in range(len(header))]
    for r in table:
        cells = [r[0].ljust(widths[0])]
        cells += [c.rjust(w) for c, w in zip(r[1:-1], widths[1:-1], strict=True)]
        cells.append(r[-1])
        print("  ".join(cells).rstrip())
    print(
        f"simulated {simulated:.3f} s in {wall:.3f} s wall time "
        f"(real-time factor {real_time_factor_text(simulated, wall)})"
    )


def _num(value: float) -> str:
    text = f"{value:.3f}"
    if not math.isfinite(value):
        return text
    return "0.000" if text == "-0.000" else text
