"""The simulator server: one embedded `World` behind a TCP socket (what the supervisor starts).

One asyncio loop owns the world. Between chunks of physics steps (each about 5 ms of wall
time, never past a robot's death time) it serves the clients' requests, so a request always
sees a consistent world and is applied whole or not at all. Simulated time runs as fast as
possible unless ``realtime``. Robot states (pose, ground contacts and time of every non-static
model) are pushed to subscribed clients at the state update frequency, in simulated time.
``create_snapshot`` keeps the world as it is, in memory, and ``restore_snapshot`` brings it
back to that moment exactly (`snapshots`).

What a robot does here depends only on the robot, the world and the settings, never on the
wall clock or the other clients: the chunks of steps change nothing (callbacks run at their
simulated times; only the step at which a diverging model is caught, and reset, depends on
them), a client that connects and asks for the frequency already in use leaves the stream's
phase alone, a robot inserted into a world holding no robot starts the stream's periods (its
first state comes one period after its insertion, as an embedded evaluation samples), a
deleted model leaves nothing behind, and ``reset`` with ``rall`` brings back the pristine
world: clock, solver warm start, the stream's phase and the real-time pacing.

Hostile or broken clients cannot stop it: every request field is checked (`fields`), every
malformed frame gets an error reply, a long ``step`` runs in chunks between which the other
clients are served, the number of connections, the bytes buffered for unfinished frames, the
time a frame may take to arrive and the snapshots kept are capped (`Limits`), files named in
requests must lie on the model path, and an unexpected exception in the world loop is logged
and the loop goes on.
"""

from __future__ import annotations

import asyncio
import contextlib
import inspect
import math
import os
import time
import traceback
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from lxml import etree

from ..errors import RevolveError
from ..SDF import elements as E
from ..SDF.math import Pose, Vector3
from ..SDF.writer import write
from ..simulation import compiled_ticks
from ..simulation.world import World, load_entity
from . import fields
from .limits import Limits
from .protocol import HEADER, FrameTooLarge, ProtocolError, decode, encode
from .snapshots import Snapshot, restore_snapshot, take_snapshot

__all__ = ["READY_LINE", "Limits", "SimulatorServer"]

READY_LINE = "World plugin loaded."  # Revolve's supervisor waits for this line
_WRITE_BUFFER_LIMIT = 8 * 1024 * 1024  # bytes queued for a slow client before states are skipped
_CHUNK_WALL = 0.005  # seconds of wall time per chunk of physics steps
_READ_LIMIT = 64 * 1024  # StreamReader buffer before it stops reading a client (x2)
_SMALL_FRAME = 64 * 1024  # frames up to this size are not counted against max_buffered
_MAX_REPLY_WARNINGS = 20  # warnings listed in one reply; the rest are counted
_LOG_WINDOW = 10.0  # seconds; at most _LOG_WARNINGS warning lines per window
_LOG_WARNINGS = 20
_LOOP_FAILURES_FATAL = 100  # consecutive failing world-loop iterations before the server exits
_MAX_STATE = 1e6  # metres: a body or geom beyond this (or not finite) is refused at insertion


class _FrameRefused(ProtocolError):
    """A frame the server will not read (over the buffer budget, or too slow): the connection
    is closed after the error reply."""


@dataclass(eq=False)
class _Client:
    writer: asyncio.StreamWriter
    subscribed: bool = False
    peer: str = ""
    task: asyncio.Task[Any] | None = None

    def send(self, message: dict[str, Any]) -> bool:
        if self.writer.is_closing():
            return False
        transport = self.writer.transport
        if message.get("event") and transport.get_write_buffer_size() > _WRITE_BUFFER_LIMIT:
            return False  # a client that does not read misses states; it does not stall us
        self.writer.write(encode(message))
        return True


@dataclass
class _Stats:
    requests: int = 0
    errors: int = 0
    refused_connections: int = 0
    timed_out_frames: int = 0
    loop_failures: int = 0
    started: float = field(default_factory=time.perf_counter)


class SimulatorServer:
    """Serve ``world`` on ``host:port``; `serve` runs until `stop` (or the parent dies)."""

    def __init__(
        self,
        world: World,
        *,
        host: str = "127.0.0.1",
        port: int = 11345,
        realtime: bool = False,
        paused: bool = False,
        state_frequency: float = 5.0,
        verbose: bool = False,
        log: Callable[[str], None] | None = None,
        exit_with_parent: bool = False,
        viewer: Any = None,
        limits: Limits | None = None,
        allow_any_path: bool = False,
    ):
        self.world = world
        self.host, self.port = host, port
        self.realtime = realtime
        self.verbose = verbose
        self.limits = limits or Limits()
        self.allow_any_path = allow_any_path
        if not allow_any_path:
            # files named in requests (includes, meshes, model://) stay on the model path,
            # which holds the world's folder
            world.model_path = world.model_path.confine()
        self.exit_code = 0
        self._log_sink = log or (lambda line: print(line, flush=True))
        self.clients: set[_Client] = set()
        self.death_times: dict[str, float] = {}
        self.stats = _Stats()
        self.viewer = viewer
        self._parent = os.getppid() if exit_with_parent else None
        self._stop = asyncio.Event()
        self._server: asyncio.base_events.Server | None = None
        self._remove_states: Callable[[], None] | None = None
        self._buffered = 0  # bytes reserved by frames being read (those over _SMALL_FRAME)
        self._stepping = 0  # step requests in progress (the world loop waits for them)
        self._chunk = 1  # physics steps per _CHUNK_WALL, as last measured
        self._log_window = (0.0, 0, 0)  # (start, lines logged, lines suppressed)
        self.snapshots: dict[str, Snapshot] = {}  # kept in memory, by name, oldest first
        self._snapshot_count = 0
        if paused:
            world.pause()
        self.set_state_frequency(state_frequency)
        self._handlers: dict[str, Callable[[_Client, dict[str, Any]], Any]] = {
            "insert_sdf": self._insert,
            "insert_robot": self._insert_robot,
            "delete_model": self._delete,
            "entity_delete": self._delete,
            "delete_robot": self._delete,
            "pause": self._pause,
            "reset": self._reset,
            "world_sdf": self._world_sdf,
            "set_robot_state_update_frequency": self._set_frequency,
            "subscribe_robot_states": self._subscribe,
            "model_list": self._model_list,
            "step": self._step,
            "create_snapshot": self._create_snapshot,
            "restore_snapshot": self._restore_snapshot,
            "delete_snapshot": self._delete_snapshot,
            "ping": lambda c, m: {"time": self.world.time, "paused": self.world.paused},
        }

    # --- lifecycle -----------------------------------------------------------------------------
    async def start(self) -> None:
        compiled_ticks.available()  # loaded now, not while a client waits on a first step
        self._server = await asyncio.start_server(
            self._serve_client, self.host, self.port, limit=_READ_LIMIT
        )
        if self.port == 0:  # an ephemeral port: say which
            self.port = self._server.sockets[0].getsockname()[1]
        self.log(READY_LINE)

    async def serve(self) -> None:
        """Run the world and the server until `stop`."""
        if self._server is None:
            await self.start()
        runner = asyncio.create_task(self._run_world())
        try:
            await self._stop.wait()
        finally:
            runner.cancel()
            await asyncio.gather(runner, return_exceptions=True)
            await self.close()

    def stop(self, exit_code: int | None = None) -> None:
        if exit_code is not None:
            self.exit_code = exit_code
        self._stop.set()

    def log(self, line: str) -> None:
        """One status line. It never raises: once the parent is gone, its end of the output
        pipe is closed, and the simulator must still be able to say so and shut down."""
        with contextlib.suppress(OSError, ValueError):  # EPIPE, or a closed file
            self._log_sink(line)

    async def close(self) -> None:
        if self._server is not None:
            self._server.close()
            await self._server.wait_closed()
            self._server = None
        clients = list(self.clients)
        for client in clients:
            client.writer.close()  # their handlers see the end of the stream and return
        tasks = [c.task for c in clients if c.task is not None and not c.task.done()]
        if tasks:
            await asyncio.wait(tasks, timeout=2.0)
        if self.viewer is not None:
            self.viewer.close()

    # --- the world loop ------------------------------------------------------------------------
    async def _run_world(self) -> None:
        """Step the world between requests. It never dies silently: an exception is logged
        with its traceback and the loop goes on; if every iteration fails for a while, the
        server says why and exits with status 3 (rather than answering with a frozen clock)."""
        self._anchor: tuple[float, float] | None = None
        self._last_parent_check = time.monotonic()
        failures = 0
        while not self._stop.is_set():
            try:
                await self._world_iteration()
                failures = 0
            except asyncio.CancelledError:
                raise
            except Exception as exc:
                failures += 1
                self.stats.loop_failures += 1
                if failures <= 3 or failures % 20 == 0:
                    self.log(
                        f"error: the world loop failed (t={self._safe_time()}, failure "
                        f"{failures} in a row); it goes on:\n{traceback.format_exc().rstrip()}"
                    )
                if failures >= _LOOP_FAILURES_FATAL:
                    self.log(
                        f"error: the world loop failed {failures} times in a row "
                        f"({type(exc).__name__}: {exc}); simulator exiting"
                    )
                    self.stop(exit_code=3)
                    break
                await asyncio.sleep(0.01)

    def _safe_time(self) -> str:
        try:
            return f"{self.world.time:.3f} s"
        except Exception:
            return "?"

    async def _world_iteration(self) -> None:
        world = self.world
        now = time.monotonic()
        if self._parent is not None and now - self._last_parent_check > 0.5:
            self._last_parent_check = now
            if os.getppid() != self._parent:
                self.stop()
                self.log("parent process ended; simulator shutting down")
                return
        if world.paused or self._stepping:
            # paused, or a client's `step` request is advancing the world
            self._anchor = None
            self._sync_viewer()
            await asyncio.sleep(0.005)
            return
        k = self._bounded_by_deaths(self._chunk)
        for note in self._timed_step(k):
            self._log_warning(note)
        self._execute_death_sentences()
        self._sync_viewer()
        if self.realtime:
            factor = world.real_time_factor or 1.0
            wall = time.perf_counter()
            if self._anchor is None:
                self._anchor = (wall, world.time)
            ahead = (world.time - self._anchor[1]) / factor - (wall - self._anchor[0])
            await asyncio.sleep(max(0.0, ahead))
        else:
            await asyncio.sleep(0)

    def _bounded_by_deaths(self, k: int) -> int:
        """``k`` steps, fewer if a model's life ends sooner (at least one)."""
        if self.death_times:
            until = min(self.death_times.values()) - self.world.time
            k = max(1, min(k, math.ceil(until / self.world.timestep - 1e-9)))
        return k

    def _timed_step(self, k: int) -> list[str]:
        """Step ``k`` times; returns the warnings raised, and adapts `_chunk` to the time
        taken so that a chunk lasts about `_CHUNK_WALL`."""
        start = time.perf_counter()
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            self.world.step(k)
        elapsed = time.perf_counter() - start
        if elapsed > 0:
            self._chunk = max(1, min(100_000, int(k * _CHUNK_WALL / elapsed)))
        return [str(w.message) for w in caught]

    def _log_warning(self, note: str) -> None:
        """A warning line; at most `_LOG_WARNINGS` per `_LOG_WINDOW` seconds (a model that
        keeps diverging must not flood the log), the rest counted."""
        now = time.monotonic()
        start, logged, suppressed = self._log_window
        if now - start > _LOG_WINDOW:
            if suppressed:
                self.log(f"warning: {suppressed} more warnings in the last {now - start:.0f} s")
            start, logged, suppressed = now, 0, 0
        if logged < _LOG_WARNINGS:
            self.log(f"warning: {note}")
            logged += 1
        else:
            suppressed += 1
        self._log_window = (start, logged, suppressed)

    def _sync_viewer(self) -> None:
        if self.viewer is not None:
            if not self.viewer.is_running():
                self.log("viewer closed; simulator shutting down")
                self.stop()
                return
            self.viewer.sync(self.world.model, self.world.data)

    def _execute_death_sentences(self) -> None:
        now = self.world.time + 0.5 * self.world.timestep
        for name, due in sorted(self.death_times.items(), key=lambda item: item[1]):
            if due <= now:
                del self.death_times[name]
                if name in self.world.model_names() or name in self.world.light_names():
                    self.world.delete_model(name)
                    self.log(
                        f"Model `{name}` removed at the end of its life (t={self.world.time:.3f} s)"
                    )
                    self._broadcast(
                        {
                            "event": "model_removed",
                            "name": name,
                            "time": self.world.time,
                            "reason": "life_timeout",
                        }
                    )

    # --- robot states --------------------------------------------------------------------------
    def set_state_frequency(self, frequency: float) -> None:
        """States ``frequency`` times per simulated second. The frequency in use changes
        nothing: every World client asks for its frequency when it connects, and a client
        joining (a viewer, a script watching) must not move the samples of a robot being
        evaluated. Another frequency starts its periods now."""
        if not frequency > 0 or not math.isfinite(frequency):
            raise RevolveError(f"state update frequency must be positive, got {frequency}")
        if self._remove_states is not None and frequency == self.state_frequency:
            return
        self.state_frequency = frequency
        self._restart_states()

    def _restart_states(self) -> None:
        """The state stream's periods count from now: the next state one period on."""
        if self._remove_states is not None:
            self._remove_states()
        self._remove_states = self.world.add_callback(self._state_tick, 1.0 / self.state_frequency)

    def _robot_names(self) -> list[str]:
        """The models the state stream reports: non-static ones with a body."""
        world = self.world
        return [
            name
            for name in world.model_names()
            if not world.record(name).model.static and world.record(name).canonical_body
        ]

    def _state_tick(self, world: World) -> None:
        """The world's robot-state callback (a method, so a snapshot can tell it apart)."""
        self._publish_states()

    def robot_states(self) -> dict[str, Any]:
        """The ``robot_states`` event: per non-static model its pose and ``contacts``, the
        number of contact points it has with other models at this instant
        (`World.contact_count`, what a `RobotManager` records with each pose)."""
        world = self.world
        robots = []
        for name in self._robot_names():
            pose = world.model_pose(name)
            robots.append(
                {
                    "name": name,
                    "position": list(pose.position),
                    "orientation": list(pose.rotation),
                    "contacts": world.contact_count(name),
                }
            )
        return {"event": "robot_states", "time": world.time, "robots": robots}

    def _publish_states(self) -> None:
        if any(c.subscribed for c in self.clients):
            message = self.robot_states()
            for client in list(self.clients):
                if client.subscribed:
                    client.send(message)

    def _broadcast(self, message: dict[str, Any]) -> None:
        for client in list(self.clients):
            if client.subscribed:
                client.send(message)

    # --- clients -------------------------------------------------------------------------------
    async def _serve_client(
        self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter
    ) -> None:
        peer = writer.get_extra_info("peername")
        client = _Client(
            writer, peer=f"{peer[0]}:{peer[1]}" if peer else "?", task=asyncio.current_task()
        )
        if len(self.clients) >= self.limits.max_connections:
            self.stats.refused_connections += 1
            self._reply_error(
                client,
                None,
                f"too many connections: this simulator serves at most "
                f"{self.limits.max_connections} clients at once (--max-connections)",
            )
            if self.verbose:
                self.log(f"client {client.peer} refused: too many connections")
            await self._close_after_error(reader, writer)
            return
        self.clients.add(client)
        if self.verbose:
            self.log(f"client {client.peer} connected")
        try:
            while True:
                try:
                    message = await self._read_request(reader)
                except (FrameTooLarge, _FrameRefused) as exc:
                    self._reply_error(client, None, str(exc))
                    await self._close_after_error(reader, writer)
                    break  # the rest of the stream cannot be framed
                except ProtocolError as exc:
                    self._reply_error(client, None, str(exc))
                    continue
                reply = await self.handle(client, message)
                client.send(reply)
                await writer.drain()
        except (asyncio.IncompleteReadError, ConnectionError):
            pass  # the client went away (possibly mid-frame): nothing was applied
        except Exception:
            self.log(
                f"error: the connection of {client.peer} failed; it is closed:\n"
                f"{traceback.format_exc().rstrip()}"
            )
        finally:
            self.clients.discard(client)
            writer.close()
            if self.verbose:
                self.log(f"client {client.peer} disconnected")

    async def _read_request(self, reader: asyncio.StreamReader) -> dict[str, Any]:
        """The next request. Waiting for a frame to begin has no time limit; once its first
        byte is here the whole frame must follow within ``frame_timeout``. A frame over
        `_SMALL_FRAME` bytes reserves its length against ``max_buffered`` while it arrives."""
        limits = self.limits
        first = await reader.readexactly(1)
        try:
            async with asyncio.timeout(limits.frame_timeout):
                (length,) = HEADER.unpack(first + await reader.readexactly(HEADER.size - 1))
                if length > limits.max_frame:
                    raise FrameTooLarge(
                        f"frame of {length} bytes is larger than the limit of {limits.max_frame}"
                    )
                reserved = length if length > _SMALL_FRAME else 0
                if reserved and self._buffered + reserved > limits.max_buffered:
                    raise _FrameRefused(
                        f"server busy: a frame of {length} bytes would take the bytes buffered "
                        f"for unfinished frames over the limit of {limits.max_buffered} "
                        f"(--max-buffered); connection closed, send it again later"
                    )
                if not reserved:
                    payload: bytes | bytearray = await reader.readexactly(length)
                else:
                    self._buffered += reserved
                    try:
                        payload = await _read_into(reader, length)
                    finally:
                        self._buffered -= reserved
        except TimeoutError:
            self.stats.timed_out_frames += 1
            raise _FrameRefused(
                f"frame not complete after {limits.frame_timeout:g} s (--frame-timeout); "
                f"connection closed"
            ) from None
        return decode(payload)

    async def _close_after_error(
        self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter
    ) -> None:
        """Close a connection whose last reply is an error, so that the client reads that
        reply: send it and our end of the stream, then discard what the client still sends
        (for at most a second and 1 MiB) rather than reset the connection under it."""
        with contextlib.suppress(Exception):
            await asyncio.wait_for(writer.drain(), 1.0)
            if writer.can_write_eof():
                writer.write_eof()
            discarded = 0
            async with asyncio.timeout(1.0):
                while discarded < 2**20:
                    chunk = await reader.read(_READ_LIMIT)
                    if not chunk:
                        break
                    discarded += len(chunk)
        writer.close()

    def _reply_error(self, client: _Client, request_id: Any, text: str) -> None:
        self.stats.errors += 1
        client.send({"id": request_id, "ok": False, "error": text})

    async def handle(self, client: _Client, message: dict[str, Any]) -> dict[str, Any]:
        """Apply one request; every failure becomes an error reply, never an exception."""
        self.stats.requests += 1
        request_id = message.get("id")
        try:
            fields.check_id(request_id)
        except fields.FieldError as exc:
            self.stats.errors += 1
            return {"id": None, "ok": False, "error": str(exc)}
        name = message.get("request")
        handler = self._handlers.get(name) if isinstance(name, str) else None
        if handler is None:
            self.stats.errors += 1
            known = ", ".join(sorted(self._handlers))
            shown = name if isinstance(name, str | None) else f"a JSON {type(name).__name__}"
            return {
                "id": request_id,
                "ok": False,
                "error": f"unknown request {str(shown)[:60]!r} (known: {known})",
            }
        if self.verbose:
            self.log(f"request {name} from {client.peer}")
        try:
            if inspect.iscoroutinefunction(handler):
                # it collects its warnings itself: a warnings context must not span an await
                result = await handler(client, message)
            else:
                with warnings.catch_warnings(record=True) as caught:
                    warnings.simplefilter("always")
                    result = handler(client, message)
                notes = [str(w.message) for w in caught]
                for note in notes:
                    self._log_warning(note)
                if notes:
                    result = {**result, "warnings": notes}
            if len(result.get("warnings", ())) > _MAX_REPLY_WARNINGS:
                notes = result["warnings"]
                more = len(notes) - _MAX_REPLY_WARNINGS
                result["warnings"] = [*notes[:_MAX_REPLY_WARNINGS], f"... and {more} more"]
        except RevolveError as exc:
            self.stats.errors += 1
            return {"id": request_id, "ok": False, "error": str(exc)}
        except (ValueError, TypeError, KeyError, ArithmeticError, RecursionError) as exc:
            self.stats.errors += 1
            return {"id": request_id, "ok": False, "error": f"bad {name} request: {exc}"}
        except Exception as exc:
            self.stats.errors += 1
            self.log(
                f"error: request {name} from {client.peer} failed:\n"
                f"{traceback.format_exc().rstrip()}"
            )
            return {
                "id": request_id,
                "ok": False,
                "error": f"internal error in {name}: {type(exc).__name__}: {exc}",
            }
        return {"id": request_id, "ok": True, **result}

    # --- requests ------------------------------------------------------------------------------
    def _insert(self, client: _Client, message: dict[str, Any]) -> dict[str, Any]:
        sdf = fields.text(message, "data", "the SDF text of one model")
        source: str | Path = sdf
        if not sdf.lstrip().startswith("<"):
            # a file or model:// URI: on the model path only (unless --allow-any-path)
            source = self.world.model_path.resolve(sdf.strip())
        # one <model>, or a light-only file (Gazebo's `sun` model) inserted as a world light
        entity = load_entity(source, model_path=self.world.model_path)
        return self._place(entity, message)

    def _insert_robot(self, client: _Client, message: dict[str, Any]) -> dict[str, Any]:
        """A robot sent as its YAML: the server builds the SDF object model itself, which
        saves writing and parsing the robot's SDF (about 30 ms for spider). The request's
        ``name`` names the model (over the YAML's ``id``)."""
        from ..revolve_bot import RevolveBot

        text = fields.text(message, "data", "the robot YAML")
        name = fields.name(message, "name")
        rate = fields.number(
            message, "update_rate", 8.0, low=0, low_open=True, high=10_000, what="controller Hz"
        )
        robot = RevolveBot(_id=name)
        robot.load_yaml(text)
        if name is not None:
            robot._id = name  # the YAML's id would win otherwise
        return self._place(robot.to_sdf_model(update_rate=rate), message)

    def _place(self, model: Any, message: dict[str, Any]) -> dict[str, Any]:
        lifetime = fields.number(
            message, "dbl_data", None, low=0, high=fields.MAX_LIFETIME, what="life timeout (s)"
        )
        values = fields.pose(message)
        placement = None
        if values is not None:
            placement = Pose.from_xyz_rpy(*values) if len(values) == 6 else Pose(Vector3.of(values))
        alone = not self._robot_names()
        name = self.world.insert_model(model, placement)
        try:
            self._check_inserted(name)
        except Exception:
            self.world.delete_model(name)
            raise
        if alone and name in self._robot_names():
            # the first robot in the world: its states come at its own age's periods, wherever
            # the clock stood (Revolve's stream, idle without robots, also began at insertion)
            self._restart_states()
        if lifetime is not None and lifetime > 0:
            self.death_times[name] = self.world.time + float(lifetime)
        is_light = name in self.world.light_names()
        self.log(
            f"{'Light' if is_light else 'Model'} `{name}` inserted, world now contains "
            f"{len(self.world.model_names())} models."
        )
        pose_now = (
            self.world.light(name).pose.transform if is_light else self.world.model_pose(name)
        )
        return {
            "name": name,
            "time": self.world.time,
            "position": list(pose_now.position),
            "orientation": list(pose_now.rotation),
        }

    def _check_inserted(self, name: str) -> None:
        """Refuse a model whose numbers would stop the world: bodies or geoms that are not
        finite or lie beyond ±`_MAX_STATE` m (from the SDF text, which the parser reads as
        it is), and, unless any path is allowed, a learner that would write files."""
        import mujoco

        world = self.world
        if name in world.light_names():
            transform = world.light(name).pose.transform
            arrays = {"pose": np.array([*transform.position, *transform.rotation])}
            plugins: list[E.Plugin] = []
        else:
            record = world.record(name)
            m, d = world.model, world.data
            bodies = [*record.bodies.values(), *record.auxiliary_bodies]
            ids = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, b) for b in bodies]
            geoms = np.flatnonzero(np.isin(m.geom_bodyid, ids))
            arrays = {
                "body position": d.xpos[ids],
                "body orientation": d.xquat[ids],
                "mass": m.body_mass[ids],
                "inertia": m.body_inertia[ids],
                "geometry size": m.geom_size[geoms],
                "geometry position": d.geom_xpos[geoms],
            }
            plugins = [plugin for _scope, plugin in record.plugins]
        for what, values in arrays.items():
            if not np.isfinite(values).all():
                raise RevolveError(
                    f"model '{name}': its {what} is not finite (NaN or infinity in its "
                    f"SDF); not inserted"
                )
            bounded = what in ("pose", "body position", "geometry size", "geometry position")
            if bounded and values.size and np.abs(values).max() > _MAX_STATE:
                raise RevolveError(
                    f"model '{name}': its {what} is beyond ±{_MAX_STATE:g} m; not inserted"
                )
        if not self.allow_any_path:
            for plugin in plugins:
                folder = _output_directory(plugin)
                if folder:
                    raise RevolveError(
                        f"model '{name}': plugin '{plugin.name}' would write files to "
                        f"output_directory {folder!r}; this simulator writes no files for "
                        f"its clients (start it with --allow-any-path to allow it)"
                    )

    def _delete(self, client: _Client, message: dict[str, Any]) -> dict[str, Any]:
        """Delete a model. For Gazebo's request names (``entity_delete``, ``delete_robot``) a
        model that is not there is answered as Gazebo answers it, "success", with a warning;
        our own ``delete_model`` refuses it."""
        name = fields.text(message, "data", "the name of the model to delete")
        present = name in self.world.model_names() or name in self.world.light_names()
        if message.get("request") != "delete_model" and not present:
            warnings.warn(f"no model named '{name}' to delete; nothing deleted", stacklevel=1)
            return {"name": name, "time": self.world.time, "response": "success"}
        self.world.delete_model(name)
        self.death_times.pop(name, None)
        self.log(
            f"Model `{name}` deleted, world now contains {len(self.world.model_names())} models."
        )
        return {"name": name, "time": self.world.time}

    def _pause(self, client: _Client, message: dict[str, Any]) -> dict[str, Any]:
        pause = fields.flag(message, "data", True)
        (self.world.pause if pause else self.world.resume)()
        return {"paused": self.world.paused, "time": self.world.time}

    def _reset(self, client: _Client, message: dict[str, Any]) -> dict[str, Any]:
        rall = fields.flag(message, "rall", False)
        time_only = fields.flag(message, "time_only", True)
        model_only = fields.flag(message, "model_only", False)
        self.world.reset(time=rall or time_only, models=rall or model_only)
        # death sentences count from now on a reset clock
        self._anchor = None  # the real-time pacing starts over from the reset clock
        return {"time": self.world.time}

    def _world_sdf(self, client: _Client, message: dict[str, Any]) -> dict[str, Any]:
        return {"data": write(self.world.to_sdf()), "time": self.world.time}

    def _set_frequency(self, client: _Client, message: dict[str, Any]) -> dict[str, Any]:
        frequency = fields.number(
            message, "data", 5.0, low=1e-3, high=1000.0, what="updates per simulated second"
        )
        self.set_state_frequency(float(frequency))  # type: ignore[arg-type]
        return {"frequency": self.state_frequency}

    def _subscribe(self, client: _Client, message: dict[str, Any]) -> dict[str, Any]:
        client.subscribed = fields.flag(message, "data", True)
        return {"subscribed": client.subscribed, "frequency": self.state_frequency}

    def _model_list(self, client: _Client, message: dict[str, Any]) -> dict[str, Any]:
        models = []
        for name in self.world.model_names():
            pose = self.world.model_pose(name)
            record = self.world.record(name)
            links = {
                link: list(self.world.link_pose(name, link).position) for link in record.bodies
            }
            models.append(
                {
                    "name": name,
                    "static": record.model.static,
                    "position": list(pose.position),
                    "orientation": list(pose.rotation),
                    "links": links,
                }
            )
        return {"models": models, "time": self.world.time, "paused": self.world.paused}

    async def _step(self, client: _Client, message: dict[str, Any]) -> dict[str, Any]:
        """``data`` physics steps, in chunks of about `_CHUNK_WALL` of wall time with the
        other clients served between them (the world loop waits meanwhile). The steps are
        the same as one ``World.step(n)``: the state after them is bitwise the same."""
        steps = fields.number(
            message,
            "data",
            1,
            low=0,
            high=fields.MAX_STEPS,
            integer=True,
            what="number of physics steps",
        )
        remaining = int(steps)  # type: ignore[arg-type]
        notes: list[str] = []
        self._stepping += 1
        try:
            while remaining > 0 and not self._stop.is_set():
                k = self._bounded_by_deaths(min(remaining, self._chunk))
                for note in self._timed_step(k):
                    self._log_warning(note)
                    notes.append(note)
                remaining -= k
                self._execute_death_sentences()
                if remaining > 0:
                    await asyncio.sleep(0)
        finally:
            self._stepping -= 1
        result: dict[str, Any] = {"time": self.world.time}
        if notes:
            result["warnings"] = notes
        return result

    # --- snapshots -----------------------------------------------------------------------------
    def _create_snapshot(self, client: _Client, message: dict[str, Any]) -> dict[str, Any]:
        """Keep the world as it is now (`take_snapshot`) under ``name`` (default
        ``snapshot_<n>``); with ``sdf``, the reply's ``data`` is the world's SDF at this
        moment. Once ``max_snapshots`` are kept the oldest is dropped (``dropped``).
        Subscribed clients get a ``snapshot_created`` event first, in the stream of states:
        the states before it are those of the snapshot's past."""
        name = fields.name(message, "name")
        with_sdf = fields.flag(message, "sdf", False)
        if name is None:
            name = self._new_snapshot_name()
        elif name in self.snapshots:
            raise RevolveError(
                f"a snapshot named '{name}' is already kept; give another name, or delete "
                "it first (delete_snapshot)"
            )
        snapshot = take_snapshot(
            self.world,
            name,
            states=self._state_tick,
            state_frequency=self.state_frequency,
            death_times=self.death_times,
        )
        dropped = []
        while len(self.snapshots) >= self.limits.max_snapshots:
            oldest = next(iter(self.snapshots))
            del self.snapshots[oldest]
            dropped.append(oldest)
        self.snapshots[name] = snapshot
        self.log(
            f"Snapshot `{name}` taken at t={snapshot.time:.3f} s "
            f"({len(snapshot.models)} models, {len(self.snapshots)} kept)."
        )
        self._broadcast({"event": "snapshot_created", "snapshot": name, "time": snapshot.time})
        result: dict[str, Any] = {
            "snapshot": name,
            "time": snapshot.time,
            "models": list(snapshot.models),
            "dropped": dropped,
        }
        if with_sdf:
            result["data"] = write(self.world.to_sdf())
        return result

    def _new_snapshot_name(self) -> str:
        while True:
            self._snapshot_count += 1
            name = f"snapshot_{self._snapshot_count}"
            if name not in self.snapshots:
                return name

    def _kept_snapshot(self, message: dict[str, Any]) -> Snapshot:
        """The snapshot that ``data`` names, or a one-line refusal naming those kept."""
        name = fields.text(message, "data", "the name of a snapshot")
        snapshot = self.snapshots.get(name)
        if snapshot is None:
            kept = list(self.snapshots)
            shown = ", ".join(kept[-10:]) if kept else "none"
            if len(kept) > 10:
                shown = f"{len(kept) - 10} older ones and {shown}"
            raise RevolveError(
                f"no snapshot named {name[:60]!r} (kept: {shown}; this simulator keeps the "
                f"last {self.limits.max_snapshots}, in memory, until it stops)"
            )
        return snapshot

    def _restore_snapshot(self, client: _Client, message: dict[str, Any]) -> dict[str, Any]:
        """Bring the world back to snapshot ``data``: its models (those deleted since come
        back, those inserted since are gone), their state, the controllers' brains, the
        life timeouts and the state stream's frequency and phase; whether the world is paused
        stays as it is. The snapshot stays kept (it can be restored again). Subscribed
        clients get a ``snapshot_restored`` event first, in the stream of states: the states
        after it are those of the restored world."""
        snapshot = self._kept_snapshot(message)
        world, remove_states = restore_snapshot(snapshot, states=self._state_tick)
        old = self.world
        world.paused = old.paused
        if self._remove_states is not None:
            self._remove_states()
        self.world, self._remove_states = world, remove_states
        self.state_frequency = snapshot.state_frequency
        self.death_times = dict(snapshot.death_times)
        self._anchor = None  # the real-time pacing starts over from the restored clock
        old.close()
        self.log(
            f"Snapshot `{snapshot.name}` restored, world back at t={world.time:.3f} s with "
            f"{len(world.model_names())} models."
        )
        self._broadcast(
            {
                "event": "snapshot_restored",
                "snapshot": snapshot.name,
                "time": world.time,
                "models": world.model_names(),
            }
        )
        return {
            "snapshot": snapshot.name,
            "time": world.time,
            "models": world.model_names(),
            "frequency": self.state_frequency,
        }

    def _delete_snapshot(self, client: _Client, message: dict[str, Any]) -> dict[str, Any]:
        """Forget snapshot ``data`` (its memory is freed)."""
        snapshot = self._kept_snapshot(message)
        del self.snapshots[snapshot.name]
        return {"snapshot": snapshot.name, "time": self.world.time, "kept": list(self.snapshots)}


async def _read_into(reader: asyncio.StreamReader, length: int) -> bytearray:
    """``length`` bytes, read into one buffer of exactly that size (``readexactly`` grows its
    buffer by steps and holds up to an eighth more, then copies it)."""
    buffer = bytearray(length)  # zero pages: memory is used only as the bytes arrive
    view = memoryview(buffer)
    got = 0
    try:
        while got < length:
            chunk = await reader.read(min(length - got, 1 << 20))
            if not chunk:
                raise asyncio.IncompleteReadError(bytes(view[:got]), length)
            view[got : got + len(chunk)] = chunk
            got += len(chunk)
    finally:
        view.release()
    return buffer


def _output_directory(plugin: E.Plugin) -> str:
    """The ``output_directory`` a plugin (a learner) would write to, or ""."""
    try:
        root = plugin.element
    except etree.XMLSyntaxError:
        return ""
    for el in root.iter():
        if not isinstance(el.tag, str):
            continue
        for key, value in el.attrib.items():
            if etree.QName(key).localname == "output_directory" and value.strip():
                return value.strip()
        if etree.QName(el).localname == "output_directory" and (el.text or "").strip():
            return (el.text or "").strip()
    return ""
