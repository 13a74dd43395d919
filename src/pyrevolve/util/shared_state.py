"""Changes to process-wide state that several threads make at once, undone exactly once.

A block that saves a process-wide setting, changes it and puts it back is wrong when two
threads run it at once: with A in, B in, A out, B out, B's saved value (A's change) stays in
force after both. ``warnings.catch_warnings`` is such a block (Python 3.11's warning filters
are global to the process): two overlapping ones leave ``ignore`` behind for good, silencing
every later warning. `SharedChange` counts the threads inside instead: the first to enter
makes the change, the last to leave undoes it, and while any thread is inside the change holds
for the whole process, as one thread's block would make it.
"""

from __future__ import annotations

import contextlib
import threading
import warnings
from collections.abc import Callable, Iterator
from typing import Any

__all__ = ["SharedChange", "warnings_ignored"]


class SharedChange:
    """``make()`` when the first thread enters (it returns what ``undo`` needs), ``undo(it)``
    when the last one leaves; ``with change():`` in any thread, in any order."""

    def __init__(self, make: Callable[[], Any], undo: Callable[[Any], None]):
        self.make, self.undo = make, undo
        self.lock = threading.Lock()
        self.inside = 0
        self.saved: Any = None

    @contextlib.contextmanager
    def __call__(self) -> Iterator[None]:
        with self.lock:
            if self.inside == 0:
                self.saved = self.make()
            self.inside += 1
        try:
            yield
        finally:
            with self.lock:
                self.inside -= 1
                if self.inside == 0:
                    saved, self.saved = self.saved, None
                    self.undo(saved)


def _silence() -> warnings.catch_warnings:
    saved = warnings.catch_warnings()
    saved.__enter__()
    warnings.simplefilter("ignore")
    return saved


#: ``with warnings.catch_warnings(): warnings.simplefilter("ignore")`` that threads can enter
#: and leave in any order: the filters come back as they were when the last one leaves
warnings_ignored = SharedChange(_silence, lambda saved: saved.__exit__(None, None, None))
