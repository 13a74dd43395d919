"""`WorldManager`: Revolve's asyncio client of a running simulator (insert, delete, pause, reset).

``world = await WorldManager.create(world_address=("127.0.0.1", 11345))`` connects to the
simulator server (`pyrevolve.server`). Every request is answered by the server; a failed
request raises `SimulationError` with the server's message.

Every call of Revolve's API gives a `Reply` (see `futures`): the simulator's answer, which is
also its own completed future, so Revolve's once-awaited form (``reply = await
world.insert_model(sdf)``, release ``71d7dc12``) and its twice-awaited one (``reply = await
(await world.insert_model(sdf))``, the thesis era and master) both give the reply.
"""

from __future__ import annotations

import asyncio
import contextlib
import itertools
import logging
import os
from collections.abc import Callable
from typing import Any

from ...errors import DisconnectError, SimulationError
from ...server.protocol import encode, read_frame
from .futures import Reply

__all__ = ["DEFAULT_ADDRESS", "WorldManager"]

DEFAULT_ADDRESS = ("127.0.0.1", 11345)
ADDRESS_VARIABLE = "REVOLVE_WORLD_ADDRESS"  # host:port; revolve.py sets it from --port-start
logger = logging.getLogger("revolve")


def default_address() -> tuple[str, int]:
    """Where ``create()`` without an address connects: ``$REVOLVE_WORLD_ADDRESS`` (set by the
    launcher to the simulator it manages), else Revolve's 127.0.0.1:11345."""
    text = os.environ.get(ADDRESS_VARIABLE, "")
    host, _, port = text.rpartition(":")
    if host and port.isdigit():
        return host, int(port)
    return DEFAULT_ADDRESS


class WorldManager:
    """A connection to one simulator. Create it with ``await WorldManager.create(...)``."""

    def __init__(self, world_address: tuple[str, int] = DEFAULT_ADDRESS, _private: object = None):
        if _private is not _TOKEN:
            raise RuntimeError("use `await WorldManager.create(...)` to connect")
        self.world_address = (world_address[0], int(world_address[1]))
        self._reader: asyncio.StreamReader | None = None
        self._writer: asyncio.StreamWriter | None = None
        self._pending: dict[int, asyncio.Future[dict[str, Any]]] = {}
        self._ids = itertools.count(1)
        self._event_handlers: dict[str, list[Callable[[dict[str, Any]], None]]] = {}
        self._listener: asyncio.Task[None] | None = None
        self.connected = False

    @classmethod
    async def create(
        cls, world_address: tuple[str, int] | None = None, *, timeout: float = 10.0, **kwargs: Any
    ) -> WorldManager:
        """Connect (retrying until ``timeout`` seconds, as a simulator may still be starting)."""
        self = cls(world_address or default_address(), _TOKEN, **kwargs)
        await self._connect(timeout)
        await self._init()
        return self

    async def _connect(self, timeout: float) -> None:
        host, port = self.world_address
        deadline = asyncio.get_running_loop().time() + timeout
        while True:
            try:
                self._reader, self._writer = await asyncio.open_connection(host, port)
                break
            except OSError as exc:
                if asyncio.get_running_loop().time() > deadline:
                    raise SimulationError(
                        f"cannot connect to the simulator at {host}:{port}: {exc.strerror or exc}"
                    ) from None
                await asyncio.sleep(0.1)
        self.connected = True
        self._listener = asyncio.create_task(self._listen())

    async def _init(self) -> None:
        """Hook for subclasses (subscriptions); the base class needs nothing more."""

    async def _listen(self) -> None:
        assert self._reader is not None
        try:
            while True:
                message = await read_frame(self._reader)
                request_id = message.get("id")
                if request_id is not None and request_id in self._pending:
                    future = self._pending.pop(request_id)
                    if not future.done():
                        future.set_result(message)
                elif "event" in message:
                    for handler in self._event_handlers.get(message["event"], []):
                        handler(message)
                elif message.get("ok") is False:
                    logger.error("simulator: %s", message.get("error"))
        except (asyncio.IncompleteReadError, ConnectionError):
            pass
        finally:
            self.connected = False
            for future in self._pending.values():
                if not future.done():
                    future.set_exception(DisconnectError("the simulator closed the connection"))
            self._pending.clear()

    def on_event(self, event: str, handler: Callable[[dict[str, Any]], None]) -> None:
        self._event_handlers.setdefault(event, []).append(handler)

    async def request(
        self, request: str, data: Any = None, dbl_data: Any = None, **fields: Any
    ) -> Reply:
        """Send one request and wait for its reply (raises SimulationError on failure)."""
        if not self.connected or self._writer is None:
            raise DisconnectError("not connected to the simulator")
        request_id = next(self._ids)
        message: dict[str, Any] = {"id": request_id, "request": request, **fields}
        if data is not None:
            message["data"] = data
        if dbl_data is not None:
            message["dbl_data"] = dbl_data
        future: asyncio.Future[dict[str, Any]] = asyncio.get_running_loop().create_future()
        self._pending[request_id] = future
        self._writer.write(encode(message))
        await self._writer.drain()
        reply = await future
        if not reply.get("ok"):
            raise SimulationError(f"simulator refused {request}: {reply.get('error')}")
        return Reply(reply)

    # --- Revolve's API ---------------------------------------------------------------------------
    async def insert_model(self, sdf: Any, timeout: float | None = None) -> Reply:
        """Insert SDF (text or an object with an SDF ``str()``); ``timeout`` is the life span
        in simulated seconds after which the simulator removes the model.

        The reply (with the model's ``name``) is also its future, so ``response = await
        world.insert_model(sdf)`` and ``response = await (await world.insert_model(sdf))``
        both work. The coroutine returns once the simulator answered, so a refused model
        raises `SimulationError` at the first ``await``.
        """
        return await self.request("insert_sdf", data=str(sdf), dbl_data=timeout)

    async def delete_model(self, name: str, req: str = "entity_delete") -> Reply:
        """Delete model ``name``; the reply, awaited once or twice, as `insert_model`. Like
        Gazebo, the simulator answers "success" for a model that is not there (its
        ``warnings`` say so, and are logged)."""
        reply = await self.request(req, data=name)
        for note in reply.get("warnings", []):
            logger.warning("simulator: %s", note)
        return reply

    async def pause(self, pause: bool = True) -> Reply:
        """Pause (or resume) the world; the reply says ``paused`` and ``time`` (Revolve's
        gave None), and is awaitable as Revolve's docstring promised a future."""
        logger.info("Pausing the world." if pause else "Resuming the world.")
        return await self.request("pause", data=bool(pause))

    async def reset(
        self, rall: bool = False, time_only: bool = True, model_only: bool = False
    ) -> Reply:
        """Gazebo's WorldControl reset: ``rall`` everything, ``time_only`` the clock,
        ``model_only`` the models' poses. The reply (``time``; Revolve's gave None), as
        `pause`."""
        return await self.request("reset", rall=rall, time_only=time_only, model_only=model_only)

    async def world_sdf(self) -> str:
        return (await self.request("world_sdf"))["data"]

    async def model_list(self) -> list[dict[str, Any]]:
        """Every model with its pose and link positions (not in Revolve; handy for checks)."""
        return (await self.request("model_list"))["models"]

    async def disconnect(self) -> None:
        if self._writer is not None:
            self._writer.close()
            with contextlib.suppress(ConnectionError, OSError):
                await self._writer.wait_closed()
        if self._listener is not None:
            self._listener.cancel()
            with contextlib.suppress(asyncio.CancelledError):
                await self._listener
        self.connected = False


_TOKEN = object()
