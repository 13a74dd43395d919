"""Warnings silenced by several threads at once, without losing the filters.

``warnings.catch_warnings`` saves the process's filter list when entered and puts it back
when left. Two threads whose blocks overlap (A enters, B enters, A leaves, B leaves) leave
B's saved list, A's ``ignore`` included, in force after both: every later warning of the
process is silenced. `warnings_ignored` counts the threads inside instead: the first to enter
silences warnings, the last to leave restores the filters as they were before it. While any
thread is inside, warnings are silenced in every thread (Python 3.11's filters are global to
the process), which is what one thread's ``catch_warnings`` does too.
"""

from __future__ import annotations

import contextlib
import threading
import warnings
from collections.abc import Iterator

__all__ = ["warnings_ignored"]


class _Silence:
    """The filters saved by the first thread in, and how many threads are inside."""

    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.inside = 0
        self.saved: warnings.catch_warnings | None = None

    def enter(self) -> None:
        with self.lock:
            if self.inside == 0:
                saved = warnings.catch_warnings()
                saved.__enter__()
                warnings.simplefilter("ignore")
                self.saved = saved
            self.inside += 1

    def leave(self) -> None:
        with self.lock:
            self.inside -= 1
            if self.inside == 0 and self.saved is not None:
                saved, self.saved = self.saved, None
                saved.__exit__(None, None, None)


_silence = _Silence()


@contextlib.contextmanager
def warnings_ignored() -> Iterator[None]:
    """``with warnings.catch_warnings(): warnings.simplefilter("ignore")`` that threads can
    enter and leave in any order (see the module text)."""
    _silence.enter()
    try:
        yield
    finally:
        _silence.leave()
