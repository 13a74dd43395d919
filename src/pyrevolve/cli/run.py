"""``revolve run``: Revolve's ``revolve.py`` launcher as a command (`pyrevolve.launcher`)."""

from __future__ import annotations

import argparse
from typing import Any

DESCRIPTION = """\
Run an experiment manager the way Revolve's ./revolve.py does: every option after `run` is a
revolve.py option (pyrevolve.parser; `revolve run --help` lists them all), e.g.
  revolve run --manager experiments/examples/tutorial3.py --simulator-cmd mujoco
Without --manager it starts the simulator on --world and keeps it running until Ctrl-C."""


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    # '+' as the only prefix character makes argparse treat every --option as a plain word,
    # so all of them reach the launcher's own parser untouched (the top-level `revolve`
    # parser would reject options it does not know); --help goes through as well.
    parser = subparsers.add_parser(
        "run",
        help="run a Revolve experiment manager (./revolve.py --manager FILE.py ...)",
        description=DESCRIPTION,
        formatter_class=argparse.RawDescriptionHelpFormatter,
        prefix_chars="+",
        add_help=False,
    )
    parser.add_argument(
        "options", nargs=argparse.REMAINDER, metavar="OPTION", help="revolve.py options"
    )
    parser.set_defaults(run=run)
    return parser


def run(args: argparse.Namespace) -> int:
    from ..launcher import main

    return main(args.options, prog="revolve run")
