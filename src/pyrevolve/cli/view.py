"""``revolve view``: a live window on a world simulated in real time."""

from __future__ import annotations

import argparse
import shlex
from typing import Any

from ._common import EXIT_ERROR, EXIT_OK, add_world_arguments, build_world, error

FRAME = 1.0 / 60.0  # simulated seconds between window updates

DESCRIPTION = """\
Open MuJoCo's viewer on WORLD and simulate it in real time (times the world's
real_time_factor) until the window is closed or Ctrl-C. Needs a display (DISPLAY or
WAYLAND_DISPLAY); without one, record a video with 'revolve simulate WORLD --video out.mp4'."""

EPILOG = """\
exit status:
  0  the window was closed
  2  bad input, or no display for the viewer"""


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    parser = subparsers.add_parser(
        "view",
        help="watch a world live in a window",
        description=DESCRIPTION,
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    add_world_arguments(parser)
    parser.set_defaults(run=run)
    return parser


def run(args: argparse.Namespace) -> int:
    from ..simulation.viewer import LiveViewer, display_available

    if not display_available():
        words = [args.world]
        for item in args.insert:
            words += [
                "--insert",
                item.source
                if item.pose is None
                else f"{item.source}@{','.join(f'{v:g}' for v in item.pose)}",
            ]
        for folder in args.model_path:
            words += ["--model-path", folder]
        error(
            "no display for the live viewer (DISPLAY and WAYLAND_DISPLAY are not set); "
            f"use 'revolve simulate {shlex.join(words)} --video out.mp4' to record a video"
        )
        return EXIT_ERROR
    world = build_world(args.world, args.insert, args.model_path, args.timestep)
    viewer = LiveViewer(world.model, world.data)
    try:
        while viewer.is_running():
            world.run_for(FRAME, realtime=True)
            viewer.sync(world.model, world.data)
    except KeyboardInterrupt:
        pass
    finally:
        viewer.close()
        world.close()
    return EXIT_OK
