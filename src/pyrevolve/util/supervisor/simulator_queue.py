"""`SimulatorQueue`: Revolve's pool of simulator processes evaluating robots one by one.

One simulator per worker (ports ``port_start + i``). An evaluation inserts the robot with a
life timeout of ``evaluation_time + grace_time``, runs until the simulator removes it, and
scores it with the fitness function.

An evaluation depends only on the robot and the settings, as an embedded one does (and gives
its fitness bit for bit): before each one the world is paused, whatever an earlier robot
left there is deleted and the world is reset to its pristine state (clock at zero, models at
their start, solver warm start cleared); the robot goes in while the world is paused, its
lowest point ``z_start`` above the ground (its bounding box is measured when the caller did
not give ``simulation_boundaries``), so its states come at its own age's periods from the
first. Revolve reset the world after each robot instead and inserted it into the running
world, at whatever time the request arrived. An evaluation that fails or takes longer than
``EVALUATION_TIMEOUT`` seconds of wall-clock time is put back on the queue and that worker's
simulator is relaunched; after 3 failed attempts a robot gets ``(None, None)``. This is the
compatibility path for Revolve's manager scripts; `pyrevolve.experiment` has the fast
batch evaluators.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
from collections.abc import Callable
from typing import Any

from ...errors import DisconnectError
from ...evolution.measures import BehaviouralMeasurements
from ...SDF.math import Vector3
from .supervisor_multi import DynamicSimSupervisor

__all__ = ["EVALUATION_TIMEOUT", "MAX_ATTEMPTS", "SimulatorQueue"]

EVALUATION_TIMEOUT = 120.0  # wall-clock seconds, as in Revolve
MAX_ATTEMPTS = 3
logger = logging.getLogger("revolve")

FitnessFunction = Callable[[Any, Any], float | None]


class SimulatorQueue:
    """``queue = SimulatorQueue(n_cores, settings, port_start); await queue.start()``, then
    ``fitness, measures = await queue.test_robot(individual, robot, conf, fitness_fun)``."""

    EVALUATION_TIMEOUT = EVALUATION_TIMEOUT

    def __init__(
        self, n_cores: int, settings: Any, port_start: int = 11345, simulator_cmd: str | None = None
    ):
        if n_cores < 1:
            raise ValueError(f"n_cores must be at least 1, got {n_cores}")
        self.n_cores = n_cores
        self.settings = settings
        self.port_start = port_start
        self.simulator_cmd = simulator_cmd or getattr(settings, "simulator_cmd", "mujoco")
        self._supervisors: list[DynamicSimSupervisor | None] = []
        self._connections: list[Any] = []
        self._workers: list[asyncio.Task[None]] = []
        self._queue: asyncio.Queue[tuple[Any, Any, Any, FitnessFunction, asyncio.Future[Any]]] = (
            asyncio.Queue()
        )
        self._scenery: dict[int, set[str]] = {}  # per simulator, the models its world starts with
        self.restarts = 0

    async def start(self) -> None:
        from ...tol.manage import World

        debug = self.simulator_cmd == "debug"
        count = 1 if debug else self.n_cores
        for i in range(count):
            port = self.port_start + i
            supervisor = None
            if not debug:
                supervisor = DynamicSimSupervisor(
                    world_file=self.settings.world,
                    simulator_cmd=self.simulator_cmd,
                    simulator_args=["-u"],
                    plugins_dir_path="./build/lib",
                    models_dir_path="./models",
                    simulator_name=f"simulator_{i}",
                )
                await supervisor.launch_simulator(port=port)
            self._supervisors.append(supervisor)
            self._connections.append(
                await World.create(self.settings, world_address=("127.0.0.1", port))
            )
        for i in range(count):
            self._workers.append(asyncio.create_task(self._worker(i)))

    def test_robot(
        self, individual: Any, robot: Any, conf: Any, fitness_fun: FitnessFunction
    ) -> asyncio.Future[Any]:
        """Queue an evaluation; the future gives ``(fitness, BehaviouralMeasurements)``."""
        future: asyncio.Future[Any] = asyncio.get_running_loop().create_future()
        self._queue.put_nowait((individual, robot, conf, fitness_fun, future))
        return future

    async def _worker(self, i: int) -> None:
        await self._prepare(i)
        while True:
            job = await self._queue.get()
            _individual, robot, conf, fitness_fun, future = job
            try:
                result = await asyncio.wait_for(
                    self._evaluate_robot(i, robot, conf, fitness_fun), self.EVALUATION_TIMEOUT
                )
            except Exception as exc:
                robot.failed_eval_attempt_count = getattr(robot, "failed_eval_attempt_count", 0) + 1
                logger.warning(
                    "evaluation of robot %s failed on simulator %d (%s: %s); attempt %d of %d",
                    getattr(robot, "id", "?"),
                    i,
                    type(exc).__name__,
                    exc,
                    robot.failed_eval_attempt_count,
                    MAX_ATTEMPTS,
                )
                self._queue.put_nowait(job)
                await self._restart_simulator(i)
                continue
            if not future.done():
                future.set_result(result)

    async def _prepare(self, i: int) -> None:
        """Pause simulator ``i`` and note the models its world starts with (its scenery; the
        first time only: a debug simulator that is not relaunched keeps what a failed
        evaluation left)."""
        world = self._connections[i]
        await world.pause(True)
        if i not in self._scenery:
            self._scenery[i] = {model["name"] for model in await world.model_list()}

    async def _pristine_world(self, i: int) -> None:
        """Simulator ``i`` as it started, paused: the models an earlier evaluation left are
        deleted, then everything is reset (clock, poses, velocities, solver warm start, the
        state stream's phase, the brains)."""
        world = self._connections[i]
        await world.pause(True)
        for model in await world.model_list():
            if model["name"] not in self._scenery[i]:
                await world.delete_model(model["name"])
        await world.reset(rall=True, time_only=True, model_only=False)

    async def _evaluate_robot(
        self, i: int, robot: Any, conf: Any, fitness_fun: FitnessFunction
    ) -> tuple[Any, Any]:
        if getattr(robot, "failed_eval_attempt_count", 0) >= MAX_ATTEMPTS:
            logger.info("robot %s failed %d times: no fitness", robot.id, MAX_ATTEMPTS)
            return None, None
        world = self._connections[i]
        max_age = float(conf.evaluation_time) + float(getattr(conf, "grace_time", 0.0))
        z = float(getattr(self.settings, "z_start", 0.03)) - _lowest_point(robot)
        await self._pristine_world(i)
        # inserted while paused: the manager is registered before the first state is sent
        manager = await world.insert_robot(robot, Vector3(0.0, 0.0, z), max_age)
        await world.pause(False)
        while not manager.dead:
            if not world.connected:
                raise DisconnectError("the simulator closed the connection")
            await asyncio.sleep(0.01)
        await world.pause(True)
        fitness = fitness_fun(manager, robot)
        measures = BehaviouralMeasurements(manager, robot)
        world.unregister_robot(manager)
        return fitness, measures

    async def _restart_simulator(self, i: int) -> None:
        from ...tol.manage import World

        self.restarts += 1
        port = self.port_start + i
        with contextlib.suppress(Exception):
            await asyncio.wait_for(self._connections[i].disconnect(), 10)
        supervisor = self._supervisors[i]
        if supervisor is not None:
            await supervisor.relaunch(1, address="127.0.0.1", port=port)
        self._connections[i] = await World.create(self.settings, world_address=("127.0.0.1", port))
        await self._prepare(i)

    async def stop(self) -> None:
        for task in self._workers:
            task.cancel()
        await asyncio.gather(*self._workers, return_exceptions=True)
        for world in self._connections:
            with contextlib.suppress(Exception):
                await world.disconnect()
        for supervisor in self._supervisors:
            if supervisor is not None:
                await supervisor.stop()


def _lowest_point(robot: Any) -> float:
    """How far below its origin the robot's lowest point lies (its bounding box's ``min.z``):
    from ``simulation_boundaries`` when the caller measured it (`Population` does), else
    measured here, so that it stands where an embedded evaluation puts it."""
    bounds = getattr(robot, "simulation_boundaries", None)
    if bounds is None:
        from ...revolve_bot import RevolveBot
        from ...revolve_bot.analyzer import analyze

        if not isinstance(robot, RevolveBot):
            return 0.0
        bounds = analyze(robot).bounding_box
    return float(bounds.min.z)
