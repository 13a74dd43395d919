"""``revolve view``: a live window (or, with ``--web``, the browser) on a world simulated in
real time."""

from __future__ import annotations

import argparse
import shlex
from typing import Any

from ._common import (
    EXIT_ERROR,
    EXIT_OK,
    add_viewer_arguments,
    add_world_arguments,
    build_world,
    error,
    show_live,
)

DESCRIPTION = """\
Open MuJoCo's viewer on WORLD and simulate it in real time (times the world's
real_time_factor) until the window is closed or Ctrl-C. A window needs a display (DISPLAY or
WAYLAND_DISPLAY); on a headless machine, --web serves MuJoCo's web viewer instead and prints
its URL (on 127.0.0.1: tunnel it with ssh -L to watch from another machine), or record a video
with 'revolve simulate WORLD --video out.mp4'."""

EPILOG = """\
exit status:
  0  the window was closed, or Ctrl-C
  2  bad input, no display for the window, or the web viewer cannot start"""


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    parser = subparsers.add_parser(
        "view",
        help="watch a world live in a window",
        description=DESCRIPTION,
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    add_world_arguments(parser)
    add_viewer_arguments(parser)
    parser.set_defaults(run=run)
    return parser


def run(args: argparse.Namespace) -> int:
    from ..simulation.viewer import display_available

    if not args.web and not display_available():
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
            f"use 'revolve view {shlex.join(words)} --web' to watch it in a browser, or "
            f"'revolve simulate {shlex.join(words)} --video out.mp4' to record a video"
        )
        return EXIT_ERROR
    world = build_world(args.world, args.insert, args.model_path, args.timestep)
    show_live(world, args, title=f"revolve view {args.world}")
    return EXIT_OK
