"""Ctrl-C during an experiment: the first SIGINT stops the run at once, a second exits at once.

While `Interrupts` is active (``with Interrupts(...)``, in the main thread), the first SIGINT
raises `RunInterrupted` where the main thread is, unless it is inside a `deferred` block (a
database write), in which case it is raised as the block ends: a write is never cut in two,
and evaluations in flight are dropped (a resumed run makes them again). The caller then stops
its workers, records the experiment as interrupted and says how to resume. A second SIGINT
does not wait for any of that: it kills the worker processes, prints the resume line and
exits with status 130, as if the process had been killed there (what is stored is whole: each
write is one transaction).

Blocking waits (``select``, locks, sleeps) return early when the handler raises, so the first
Ctrl-C takes effect within moments even while every worker is busy for minutes.
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import signal
import sys
import threading
from collections.abc import Callable, Iterator
from types import FrameType
from typing import Any

__all__ = ["EXIT_INTERRUPTED", "Interrupts", "RunInterrupted", "exit_at_once_on_sigint"]

EXIT_INTERRUPTED = 130  # 128 + SIGINT, as a shell reports a process Ctrl-C stopped


class RunInterrupted(KeyboardInterrupt):
    """The run was stopped by Ctrl-C (SIGINT); ``str()`` is one line: where it stopped and how
    to resume. A `KeyboardInterrupt`, so ``except Exception`` (a failed evaluation) never
    swallows it."""


class Interrupts:
    """SIGINT handling for the duration of a ``with`` block (a no-op outside the main thread).

    ``last_words()`` gives the line printed when a second SIGINT ends the process at once.
    """

    def __init__(self, last_words: Callable[[], str] | None = None):
        self.last_words = last_words
        self.count = 0  # SIGINTs received
        self._depth = 0  # nesting of deferred blocks
        self._pending = False
        self._previous: Any = None
        self._installed = False

    def __enter__(self) -> Interrupts:
        if threading.current_thread() is threading.main_thread():
            self._previous = signal.signal(signal.SIGINT, self._handle)
            self._installed = True
        return self

    def __exit__(self, *exc: object) -> None:
        if self._installed:
            signal.signal(signal.SIGINT, self._previous)
            self._installed = False

    @property
    def interrupted(self) -> bool:
        return self.count > 0

    def _handle(self, signum: int, frame: FrameType | None) -> None:
        self.count += 1
        if self.count > 1:
            exit_at_once(self.last_words() if self.last_words is not None else "")
        if self._depth:
            self._pending = True  # raised when the write in progress is complete
            return
        raise RunInterrupted()

    @contextlib.contextmanager
    def deferred(self) -> Iterator[None]:
        """A block the first SIGINT does not cut short: it takes effect as the block ends."""
        self._depth += 1
        try:
            yield
        except BaseException:
            self._depth -= 1
            raise
        self._depth -= 1
        if self._pending and not self._depth:
            self._pending = False
            raise RunInterrupted()


def kill_child_processes() -> None:
    """SIGKILL every live child process this process started with `multiprocessing`."""
    for child in multiprocessing.active_children():
        with contextlib.suppress(Exception):
            child.kill()


def exit_at_once(line: str = "", code: int = EXIT_INTERRUPTED) -> None:
    """Kill the worker processes, write ``line`` to stderr and end the process now (no clean-up:
    what is stored is whole, as after SIGKILL)."""
    kill_child_processes()
    with contextlib.suppress(Exception):
        sys.stdout.flush()
    if line:
        with contextlib.suppress(OSError):
            os.write(2, (line.rstrip("\n") + "\n").encode(errors="replace"))
    os._exit(code)


def exit_at_once_on_sigint() -> None:
    """From now on a SIGINT ends the process silently and at once (after the first was
    handled, while the process is shutting down)."""
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, lambda signum, frame: exit_at_once())
