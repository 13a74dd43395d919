"""Results that are their own futures, so that both of Revolve's call shapes work.

Revolve's request coroutines gave a future of the simulator's response in the thesis era and
on master (``pyrevolve/gazebo/connect.py``: ``do_request`` returns the future), so scripts
wrote ``robot_manager = await (await world.insert_robot(robot, pose))``; from release
``71d7dc12`` on, ``do_request`` awaits that future itself and one ``await`` gives the value,
as the tutorials use it. Our coroutines return the value as a `Ready` object: it *is* the
value (the reply dict, the list, the robot manager), and, being its own completed future,
``await``-ing it or calling ``result()`` gives it back.
"""

from __future__ import annotations

import asyncio
import contextvars
from collections.abc import Callable, Generator
from typing import Any, Self, TypeVar

__all__ = ["Ready", "ReadyList", "Reply"]

T = TypeVar("T")


class Ready:
    """A value that is also its own completed future: ``await value`` and ``value.result()``
    give the value itself, and done callbacks run soon with it, as on a done
    `asyncio.Future` (not an instance of one: `asyncio.gather` and `asyncio.wait_for` take it
    as an awaitable). It hashes by identity, as a future does, so that a reply or a list can
    be gathered; it still compares equal to a plain dict or list of the same items."""

    __slots__ = ()
    __hash__ = object.__hash__

    def __await__(self) -> Generator[Any, None, Self]:
        yield from ()  # never suspends: the value is already there
        return self

    def done(self) -> bool:
        return True

    def result(self) -> Self:
        return self

    def add_done_callback(
        self, fn: Callable[[Self], object], *, context: contextvars.Context | None = None
    ) -> None:
        """Call ``fn(self)`` soon on the running loop, as a done `asyncio.Future` does."""
        asyncio.get_running_loop().call_soon(fn, self, context=context)


class Reply(Ready, dict[str, Any]):
    """The simulator's reply to one request (``ok`` and the request's fields, as in
    ``docs/protocol.md``): Revolve's response message, and the future that delivered it."""

    __slots__ = ()


class ReadyList(Ready, list[T]):
    """A list of results (robot managers, replies) that is its own future, as Revolve's
    ``multi_future`` of the separate futures."""

    __slots__ = ()
