"""``revolve simulator WORLD --port P``: run the simulator server (what the supervisor starts)."""

from __future__ import annotations

import argparse
from typing import Any

from ..server.main import add_arguments
from ..server.main import run as run_server

__all__ = ["add_parser", "run"]


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    parser = subparsers.add_parser(
        "simulator",
        help="run the simulator server for manager scripts",
        description="Serve a world on 127.0.0.1:PORT for WorldManager/World clients "
        "(the protocol is in docs/protocol.md). Prints 'World plugin loaded.' when ready.",
    )
    add_arguments(parser)
    parser.set_defaults(run=run)
    return parser


def run(args: argparse.Namespace) -> int:
    return run_server(args)
