"""Revolve's loggers: `logger` (stdout), `genotype_logger` (./genotype.log), `create_logger`.

Revolve code uses this module two ways, and both work here:
``from pyrevolve.custom_logging.logger import logger`` gives the `logging.Logger`, while the
tutorials' ``from pyrevolve.custom_logging import logger`` gives this *module* and call
``logger.create_logger(...)``. So that ``logger.info(...)`` also works on the module, the
module forwards every other public attribute to the ``revolve`` logger.
"""

from __future__ import annotations

import logging
import os
import sys
from collections.abc import Iterable
from typing import Any, TextIO

__all__ = ["REVOLVE_FORMAT", "create_logger", "genotype_logger", "logger"]

#: the format of loggers made by `create_logger`
REVOLVE_FORMAT = "[%(asctime)s %(name)10s] %(levelname)-8s %(message)s"
_PLAIN_FORMAT = "[%(name)s] %(levelname)s  %(message)s"
_MANAGED = "_pyrevolve_managed"  # marks handlers this module attached, so they can be replaced


class StdoutHandler(logging.StreamHandler):  # type: ignore[type-arg]
    """A handler writing to whatever `sys.stdout` is *now* (redirections and pytest's capture
    included), not to the stream that was current when the handler was made."""

    def __init__(self) -> None:
        super().__init__(sys.stdout)

    @property  # type: ignore[override]
    def stream(self) -> TextIO:
        return sys.stdout

    @stream.setter
    def stream(self, _value: TextIO) -> None:
        pass


class LazyFileHandler(logging.FileHandler):
    """A `logging.FileHandler` that creates its file on the first record, not before.

    A relative path is resolved against the working directory of that moment, so importing
    pyrevolve never leaves a file behind and the log lands where the experiment runs.
    """

    def __init__(self, filename: str, mode: str = "w", encoding: str = "utf-8") -> None:
        self._relative = filename
        super().__init__(filename, mode=mode, encoding=encoding, delay=True)

    def emit(self, record: logging.LogRecord) -> None:
        if self.stream is None:
            self.baseFilename = os.path.abspath(self._relative)
        super().emit(record)


def _attach(target: logging.Logger, handlers: Iterable[logging.Handler], fmt: str) -> None:
    """Give ``target`` exactly ``handlers`` among those this module manages (no duplicates)."""
    wanted = list(handlers)
    for old in [h for h in target.handlers if getattr(h, _MANAGED, False)]:
        if old not in wanted:
            target.removeHandler(old)
            old.close()
    for handler in wanted:
        handler.setLevel(target.level)
        handler.setFormatter(logging.Formatter(fmt))
        setattr(handler, _MANAGED, True)
        if handler not in target.handlers:
            target.addHandler(handler)


def create_logger(
    name: str = "revolve",
    level: int = logging.DEBUG,
    handlers: logging.Handler | Iterable[logging.Handler] | None = None,
) -> logging.Logger:
    """The logger ``name`` at ``level``, writing ``[time name] LEVEL message`` to ``handlers``.

    ``handlers`` is one handler or several; by default a handler writing to stdout. Calling
    this again for the same name replaces the handlers the previous call attached instead of
    adding more, so each record is still written once.
    """
    if handlers is None:
        handlers = [StdoutHandler()]
    elif isinstance(handlers, logging.Handler):
        handlers = [handlers]
    target = logging.getLogger(name)
    target.setLevel(level)
    _attach(target, handlers, REVOLVE_FORMAT)
    return target


#: Revolve's general logger: DEBUG and up, to stdout, as ``[revolve] LEVEL  message``
logger = logging.getLogger("revolve")
logger.setLevel(logging.DEBUG)
_attach(logger, [StdoutHandler()], _PLAIN_FORMAT)

#: mutation and crossover records, INFO and up, to ./genotype.log (created when first used)
genotype_logger = logging.getLogger("genotype")
genotype_logger.setLevel(logging.INFO)
_attach(genotype_logger, [LazyFileHandler("./genotype.log", mode="w")], "%(message)s")


def __getattr__(name: str) -> Any:
    # `from pyrevolve.custom_logging import logger` is this module; let `logger.info(...)` work
    if name.startswith("__"):
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    try:
        return getattr(logger, name)
    except AttributeError:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}") from None
