"""``revolve replay OUTPUT_DIR ID``: a stored individual simulated again, as it was evaluated."""

from __future__ import annotations

import argparse
import contextlib
import os
import shlex
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ._common import (
    EXIT_ERROR,
    EXIT_OK,
    add_viewer_arguments,
    error,
    open_viewer,
    positive_float,
    sigint_deferred,
    sigint_ignored,
)

if TYPE_CHECKING:
    from ..experiment.replay import Replay
    from ..simulation.viewer import LiveView
    from ..simulation.world import World

__all__ = ["add_parser", "run"]

DESCRIPTION = """\
Simulate individual ID of the experiment stored in OUTPUT_DIR again: the robot as it was
evaluated (its stored phenotype), in the experiment's world, placed as its evaluation placed
it, so after the evaluation window (grace_time + evaluation_time) it is where its evaluation
ended. It plays in real time in a window, or in the browser with --web (the URL is printed as
one line, 'web viewer: URL'), from the start again after each window, until the window is
closed, Ctrl-C or --seconds; or it is filmed to an MP4 with --video, the camera following it;
or its path is written as CSV with --trajectory. The experiment is only read, never written:
a running experiment can be replayed."""

EPILOG = """\
A relative world file in the experiment's configuration is found from the folder the
experiment ran in: replay it from there.

exit status:
  0  the window was closed, Ctrl-C, --seconds simulated, or the video or CSV was written
  2  bad input, no such individual, a rejected individual (never simulated), no display
     for the window, no headless rendering for --video, or the web viewer cannot start"""


def _non_negative_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an individual id: {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"must not be negative, got {text}")
    return value


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    parser = subparsers.add_parser(
        "replay",
        help="replay a stored individual (window, browser or video)",
        description=DESCRIPTION,
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("output", metavar="OUTPUT_DIR")
    parser.add_argument("id", metavar="ID", type=_non_negative_int, help="the individual's id")
    parser.add_argument(
        "--database",
        default=None,
        metavar="URL",
        help="database URL (default: $REVOLVE_DATABASE, else OUTPUT_DIR/experiment.sqlite)",
    )
    parser.add_argument(
        "--name", default=None, help="the experiment's name (default: the first in the database)"
    )
    add_viewer_arguments(parser)
    parser.add_argument(
        "--video",
        type=Path,
        metavar="OUT.mp4",
        default=None,
        help="film it to an MP4 (30 fps) instead of showing it live",
    )
    parser.add_argument(
        "--trajectory",
        type=Path,
        metavar="OUT.csv",
        default=None,
        help="write its core's path as CSV instead of showing it: time,x,y,z (s, m) at the "
        "start, at each of the evaluation's pose samples (pose_update_frequency) and at the end",
    )
    parser.add_argument(
        "--seconds",
        type=positive_float,
        metavar="S",
        default=None,
        help="simulated seconds in all (default: live until closed; a video or trajectory: one "
        "evaluation window); those run on past the window, a live replay starts over after each",
    )
    parser.set_defaults(run=run)
    return parser


def run(args: argparse.Namespace) -> int:
    from ..experiment.reader import ExperimentReader
    from ..experiment.replay import Replay

    outputs = {"--video": args.video, "--web": args.web, "--trajectory": args.trajectory}
    chosen = [option for option, value in outputs.items() if value]
    if len(chosen) > 1:
        error(f"{' and '.join(chosen)}: choose one")
        return EXIT_ERROR
    database = args.database or os.environ.get("REVOLVE_DATABASE") or None
    with ExperimentReader(args.output, database=database, name=args.name) as reader:
        replay = Replay.load(reader, args.id, where=args.output)
    if args.video is not None:
        return _video(replay, args.video, args.seconds)
    if args.trajectory is not None:
        return _trajectory(replay, args.trajectory, args.seconds)
    if not args.web:
        from ..simulation.viewer import display_available

        if not display_available():
            words = shlex.join([args.output, str(args.id)])
            error(
                "no display for the live viewer (DISPLAY and WAYLAND_DISPLAY are not set); use "
                f"'revolve replay {words} --web' to watch it in a browser, or "
                f"'revolve replay {words} --video out.mp4' to record it"
            )
            return EXIT_ERROR
    return _live(replay, args)


def _video(replay: Replay, path: Path, seconds: float | None) -> int:
    from ..experiment.safe_io import atomic_path

    with atomic_path(path) as partial:  # Ctrl-C or a failure leaves no cut-off file
        frames = replay.record(partial, seconds)
    print(f"video: {path} ({frames} frames at 30 fps)", file=sys.stderr)
    return EXIT_OK


def _trajectory(replay: Replay, path: Path, seconds: float | None) -> int:
    import numpy as np

    from ..experiment.safe_io import atomic_path

    rows = replay.trajectory(seconds)
    with atomic_path(path) as partial:
        np.savetxt(partial, rows, fmt="%.17g", delimiter=",", header="time,x,y,z", comments="")
    print(f"trajectory: {path} ({len(rows)} samples)", file=sys.stderr)
    return EXIT_OK


def _live(replay: Replay, args: argparse.Namespace) -> int:
    from ..experiment.replay import play

    out = sys.stdout
    # with --web, stdout holds only the URL line: MuJoCo's web viewer prints a banner and
    # notices there from its own thread, which go to stderr instead
    with contextlib.redirect_stdout(sys.stderr) if args.web else contextlib.nullcontext():
        world = replay.world()
        viewer: LiveView | None = None
        try:
            with sigint_deferred():  # a Ctrl-C while it starts: it is closed below
                viewer = open_viewer(world, args, f"{replay.experiment}: individual {args.id}", out)
            shown = viewer

            def frame(w: World) -> bool:
                shown.sync(w.model, w.data)
                return shown.is_running()

            play(world, replay.window, seconds=args.seconds, realtime=True, frame=frame)
        except KeyboardInterrupt:
            pass  # Ctrl-C is how a live replay ends
        finally:
            with sigint_ignored():  # a second Ctrl-C must not cut the viewer's shutdown short
                if viewer is not None:
                    viewer.close()
                world.close()
    return EXIT_OK
