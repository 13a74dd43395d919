"""The simulator server: one embedded `World` behind a TCP socket (what the supervisor starts).

One asyncio loop owns the world. Between chunks of physics steps (each about 5 ms of wall
time, never past a robot's death time) it serves the clients' requests, so a request always
sees a consistent world and is applied whole or not at all. Simulated time runs as fast as
possible unless ``realtime``. Robot states (pose, ground contacts and time of every non-static
model) are pushed to subscribed clients at the state update frequency, in simulated time.
"""

from __future__ import annotations

import asyncio
import contextlib
import math
import os
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from ..errors import RevolveError
from ..SDF.math import Pose, Vector3
from ..SDF.writer import write
from ..simulation.world import World, load_entity
from .protocol import FrameTooLarge, ProtocolError, encode, read_frame

__all__ = ["READY_LINE", "SimulatorServer"]

READY_LINE = "World plugin loaded."  # Revolve's supervisor waits for this line
_WRITE_BUFFER_LIMIT = 8 * 1024 * 1024  # bytes queued for a slow client before states are skipped
_CHUNK_WALL = 0.005  # seconds of wall time per chunk of physics steps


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
    ):
        self.world = world
        self.host, self.port = host, port
        self.realtime = realtime
        self.verbose = verbose
        self._log_sink = log or (lambda line: print(line, flush=True))
        self.clients: set[_Client] = set()
        self.death_times: dict[str, float] = {}
        self.stats = _Stats()
        self.viewer = viewer
        self._parent = os.getppid() if exit_with_parent else None
        self._stop = asyncio.Event()
        self._server: asyncio.base_events.Server | None = None
        self._remove_states: Callable[[], None] | None = None
        if paused:
            world.pause()
        self.set_state_frequency(state_frequency)
        self._handlers: dict[str, Callable[[_Client, dict[str, Any]], dict[str, Any]]] = {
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
            "ping": lambda c, m: {"time": self.world.time, "paused": self.world.paused},
        }

    # --- lifecycle -----------------------------------------------------------------------------
    async def start(self) -> None:
        self._server = await asyncio.start_server(
            self._serve_client, self.host, self.port, limit=2**20
        )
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

    def stop(self) -> None:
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
        world = self.world
        steps = 1
        anchor: tuple[float, float] | None = None
        last_parent_check = time.monotonic()
        while not self._stop.is_set():
            now = time.monotonic()
            if self._parent is not None and now - last_parent_check > 0.5:
                last_parent_check = now
                if os.getppid() != self._parent:
                    self.stop()
                    self.log("parent process ended; simulator shutting down")
                    break
            if world.paused:
                anchor = None
                self._sync_viewer()
                await asyncio.sleep(0.005)
                continue
            k = steps
            if self.death_times:
                until = min(self.death_times.values()) - world.time
                k = max(1, min(k, math.ceil(until / world.timestep - 1e-9)))
            start = time.perf_counter()
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                world.step(k)
            for warning in caught:
                self.log(f"warning: {warning.message}")
            elapsed = time.perf_counter() - start
            if elapsed > 0:
                steps = max(1, min(100_000, int(k * _CHUNK_WALL / elapsed)))
            self._execute_death_sentences()
            self._sync_viewer()
            if self.realtime:
                factor = world.real_time_factor or 1.0
                wall = time.perf_counter()
                if anchor is None:
                    anchor = (wall, world.time)
                ahead = (world.time - anchor[1]) / factor - (wall - anchor[0])
                await asyncio.sleep(max(0.0, ahead))
            else:
                await asyncio.sleep(0)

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
        if not frequency > 0 or not math.isfinite(frequency):
            raise RevolveError(f"state update frequency must be positive, got {frequency}")
        if self._remove_states is not None:
            self._remove_states()
        self.state_frequency = frequency
        self._remove_states = self.world.add_callback(
            lambda w: self._publish_states(), 1.0 / frequency
        )

    def robot_states(self) -> dict[str, Any]:
        """The ``robot_states`` event: per non-static model its pose and ``contacts``, the
        number of contact points it has with other models at this instant
        (`World.contact_count`, what a `RobotManager` records with each pose)."""
        world = self.world
        robots = []
        for name in world.model_names():
            record = world.record(name)
            if record.model.static or not record.canonical_body:
                continue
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
        self.clients.add(client)
        if self.verbose:
            self.log(f"client {client.peer} connected")
        try:
            while True:
                try:
                    message = await read_frame(reader)
                except FrameTooLarge as exc:
                    self._reply_error(client, None, str(exc))
                    break  # the rest of the stream cannot be framed
                except ProtocolError as exc:
                    self._reply_error(client, None, str(exc))
                    continue
                reply = self.handle(client, message)
                client.send(reply)
                await writer.drain()
        except (asyncio.IncompleteReadError, ConnectionError):
            pass  # the client went away (possibly mid-frame): nothing was applied
        finally:
            self.clients.discard(client)
            writer.close()
            if self.verbose:
                self.log(f"client {client.peer} disconnected")

    def _reply_error(self, client: _Client, request_id: Any, text: str) -> None:
        self.stats.errors += 1
        client.send({"id": request_id, "ok": False, "error": text})

    def handle(self, client: _Client, message: dict[str, Any]) -> dict[str, Any]:
        """Apply one request; every failure becomes an error reply, never an exception."""
        self.stats.requests += 1
        request_id = message.get("id")
        name = message.get("request")
        handler = self._handlers.get(name) if isinstance(name, str) else None
        if handler is None:
            self.stats.errors += 1
            known = ", ".join(sorted(self._handlers))
            return {
                "id": request_id,
                "ok": False,
                "error": f"unknown request {name!r} (known: {known})",
            }
        if self.verbose:
            self.log(f"request {name} from {client.peer}")
        try:
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                result = handler(client, message)
            notes = [str(w.message) for w in caught]
            for note in notes:
                self.log(f"warning: {note}")
            if notes:
                result = {**result, "warnings": notes}
        except RevolveError as exc:
            self.stats.errors += 1
            return {"id": request_id, "ok": False, "error": str(exc)}
        except (ValueError, TypeError, KeyError) as exc:
            self.stats.errors += 1
            return {"id": request_id, "ok": False, "error": f"bad {name} request: {exc}"}
        return {"id": request_id, "ok": True, **result}

    # --- requests ------------------------------------------------------------------------------
    def _insert(self, client: _Client, message: dict[str, Any]) -> dict[str, Any]:
        sdf = message.get("data")
        if not isinstance(sdf, str) or not sdf.strip():
            raise RevolveError("insert_sdf needs the SDF text in 'data'")
        # one <model>, or a light-only file (Gazebo's `sun` model) inserted as a world light
        entity = load_entity(sdf, model_path=self.world.model_path)
        return self._place(entity, message)

    def _insert_robot(self, client: _Client, message: dict[str, Any]) -> dict[str, Any]:
        """A robot sent as its YAML: the server builds the SDF object model itself, which
        saves writing and parsing the robot's SDF (about 30 ms for spider)."""
        from ..revolve_bot import RevolveBot

        text = message.get("data")
        if not isinstance(text, str):
            raise RevolveError("insert_robot needs the robot YAML in 'data'")
        rate = float(message.get("update_rate", 8.0))
        robot = RevolveBot(_id=message.get("name"))
        robot.load_yaml(text)
        return self._place(robot.to_sdf_model(update_rate=rate), message)

    def _place(self, model: Any, message: dict[str, Any]) -> dict[str, Any]:
        lifetime = message.get("dbl_data")
        if lifetime is not None and not isinstance(lifetime, int | float):
            raise RevolveError("'dbl_data' (life timeout) must be a number")
        pose = message.get("pose")
        placement = None
        if pose is not None:
            values = [float(v) for v in pose]
            placement = Pose.from_xyz_rpy(*values) if len(values) == 6 else Pose(Vector3.of(values))
        name = self.world.insert_model(model, placement)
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

    def _delete(self, client: _Client, message: dict[str, Any]) -> dict[str, Any]:
        """Delete a model. For Gazebo's request names (``entity_delete``, ``delete_robot``) a
        model that is not there is answered as Gazebo answers it, "success", with a warning;
        our own ``delete_model`` refuses it."""
        name = message.get("data")
        if not isinstance(name, str):
            raise RevolveError("delete needs the model name in 'data'")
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
        pause = message.get("data", True)
        if not isinstance(pause, bool):
            raise RevolveError("pause needs true or false in 'data'")
        (self.world.pause if pause else self.world.resume)()
        return {"paused": self.world.paused, "time": self.world.time}

    def _reset(self, client: _Client, message: dict[str, Any]) -> dict[str, Any]:
        rall = bool(message.get("rall", False))
        time_only = bool(message.get("time_only", True))
        model_only = bool(message.get("model_only", False))
        self.world.reset(time=rall or time_only, models=rall or model_only)
        # death sentences count from now on a reset clock
        return {"time": self.world.time}

    def _world_sdf(self, client: _Client, message: dict[str, Any]) -> dict[str, Any]:
        return {"data": write(self.world.to_sdf()), "time": self.world.time}

    def _set_frequency(self, client: _Client, message: dict[str, Any]) -> dict[str, Any]:
        self.set_state_frequency(float(message.get("data", 5.0)))
        return {"frequency": self.state_frequency}

    def _subscribe(self, client: _Client, message: dict[str, Any]) -> dict[str, Any]:
        client.subscribed = bool(message.get("data", True))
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

    def _step(self, client: _Client, message: dict[str, Any]) -> dict[str, Any]:
        steps = int(message.get("data", 1))
        if not 0 <= steps <= 10_000_000:
            raise RevolveError(f"step count {steps} out of range")
        self.world.step(steps)
        self._execute_death_sentences()
        return {"time": self.world.time}
