"""The ``revolve`` command line: ``revolve simulate``, ``revolve check``, ``revolve view``.

Each command lives in its own module exposing ``add_parser(subparsers)`` and ``run(args)``;
to add one, write the module and list it in `_COMMANDS`. Heavy imports (MuJoCo, the world)
happen inside ``run`` so ``revolve --help`` stays fast.
"""

from __future__ import annotations

import argparse
import io
import os
import sys
import warnings
from collections.abc import Sequence
from types import ModuleType
from typing import TextIO

from .. import __version__
from ..errors import (
    InstabilityWarning,
    ReproducibilityWarning,
    RevolveError,
    RobotWarning,
    SDFWarning,
)
from . import (
    check,
    dashboard,
    evolve,
    export,
    replay,
    robot,
    run,
    simulate,
    simulator,
    terrain,
    view,
)
from ._common import EXIT_ERROR, EXIT_INTERRUPTED, error, mujoco_warnings_as_lines, warning

__all__ = ["build_parser", "main"]

_COMMANDS: tuple[ModuleType, ...] = (
    simulate,
    check,
    view,
    robot,
    terrain,
    simulator,
    run,
    evolve,
    export,
    replay,
    dashboard,
)
_SHORT_WARNINGS = (SDFWarning, RobotWarning, InstabilityWarning, ReproducibilityWarning)


def build_parser() -> argparse.ArgumentParser:
    """The top-level parser with one subparser per command."""
    parser = argparse.ArgumentParser(
        prog="revolve",
        description="Revolve on MuJoCo: simulate, check and view SDF worlds and robots.",
        epilog="Exit status: 0 success, 2 usage or input error, 3 the simulation went unstable.",
    )
    parser.add_argument("--version", action="version", version=f"revolve {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for command in _COMMANDS:
        command.add_parser(subparsers)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run ``revolve`` with ``argv`` (default: ``sys.argv[1:]``); returns the exit status."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # --help, --version, usage errors
        return exc.code if isinstance(exc.code, int) else (0 if exc.code is None else EXIT_ERROR)
    with warnings.catch_warnings(), mujoco_warnings_as_lines():
        previous = warnings.showwarning

        def show(
            message: Warning | str,
            category: type[Warning],
            filename: str,
            lineno: int,
            file: TextIO | None = None,
            line: str | None = None,
        ) -> None:
            if issubclass(category, _SHORT_WARNINGS):
                warning(str(message))
            else:
                previous(message, category, filename, lineno, file, line)

        warnings.showwarning = show
        for category in _SHORT_WARNINGS:
            warnings.simplefilter("default", category)
        try:
            return int(args.run(args))
        except RevolveError as exc:
            error(str(exc))
        except BrokenPipeError:  # e.g. `revolve check big.world | head`
            _silence_stdout()
            return 141
        except OSError as exc:
            error(_os_error_text(exc))
        except KeyboardInterrupt:
            print("interrupted", file=sys.stderr)
            return EXIT_INTERRUPTED
    return EXIT_ERROR


def _silence_stdout() -> None:
    """Point stdout at /dev/null so flushing it at exit does not raise again."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError, io.UnsupportedOperation):
        pass


def _os_error_text(exc: OSError) -> str:
    if exc.filename is not None and exc.strerror:
        return f"{exc.filename}: {exc.strerror}"
    return str(exc)
