"""Revolve's `World` client: robots in a running simulator, each with a `RobotManager` fed by
the simulator's robot-state stream (pose and simulated time at the pose update frequency),
and the helpers of Revolve's online experiments (``tol/manage/world.py``): random
populations, mating, arena walls and world snapshots.

Genotype operators. ``generate_population`` and ``attempt_mate`` use the World's
``operators`` (`pyrevolve.experiment.genotypes.GenotypeOperators`): ``World.create(conf,
operators=...)``, else ``conf.genotype_operators``, else those `reproduction.default_operators`
builds from ``conf.genotype`` (default ``direct_tree``), ``conf.genotype_config``,
``conf.crossover_probability`` and ``conf.mutation_probability`` (0.8 each). Random draws
come from streams named by ``conf.seed`` (default 0), the robot id and the mating's number,
so a script run twice against the same world makes the same robots and children.

Call shapes follow Revolve: every helper is a coroutine, and what Revolve gave as a future
comes as a value that is its own completed future (`pyrevolve.gazebo.manage.futures`), so
both of Revolve's forms give the same: ``robot_manager = await world.insert_robot(robot,
pose)`` (its tutorials) and ``robot_manager = await (await world.insert_robot(robot,
pose))`` (its master's scripts); ``delete_robot`` gives the reply, ``delete_all_robots`` the
list of replies, ``insert_population`` the list of robot managers and ``build_walls`` that
of the insertions' replies.
"""

from __future__ import annotations

import asyncio
import copy
import logging
import math
import os
import pickle
import uuid
import warnings
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

from ...evolution.robot_manager import RobotManager
from ...gazebo.manage.futures import Ready, ReadyList, Reply
from ...gazebo.manage.world import WorldManager
from ...genotype.random_streams import rng_for
from ...online import reproduction
from ...SDF.math import Pose, Quaternion, Vector3

__all__ = [
    "DEFAULT_INSERT_POSE",
    "WALL_HEIGHT",
    "WALL_THICKNESS",
    "InsertedRobotManager",
    "RobotState",
    "World",
    "wall_sdf",
]

logger = logging.getLogger("revolve")
DEFAULT_INSERT_POSE = Vector3(0.0, 0.0, 0.05)  # Revolve's default
WALL_THICKNESS = 0.05  # m, Revolve's tol constants
WALL_HEIGHT = 1.0  # m
GENERATION_ATTEMPTS = 100  # Revolve's generate_valid_robot(max_attempts=100)
SNAPSHOT_FORMAT = 1  # of the data in snapshot.pickle


class RobotState:
    """One robot's entry in a state message: ``name``, ``pose`` (a `Pose`) and ``contacts``
    (its contact points with other models, None from a server that does not send them)."""

    __slots__ = ("contacts", "name", "pose")

    def __init__(self, name: str, pose: Pose, contacts: int | None = None):
        self.name, self.pose, self.contacts = name, pose, contacts


class InsertedRobotManager(Ready, RobotManager):
    """The `RobotManager` that `World.insert_robot` gives: also its own completed future,
    as Revolve's master gave a future of it (``await`` gives the manager itself)."""


class World(WorldManager):
    """``connection = await World.create(settings, world_address=("127.0.0.1", port))``;
    ``operators=`` gives the genotype operators (see the module docstring)."""

    def __init__(
        self,
        world_address: tuple[str, int],
        _private: object = None,
        conf: Any = None,
        operators: Any = None,
    ):
        super().__init__(world_address, _private)
        self.conf = conf
        self.robots: dict[str, RobotManager] = {}
        self.start_time: float | None = None
        self.last_time: float | None = None
        self.robot_id = 0  # Revolve's robot id sequencer (`get_robot_id`)
        self.state_update_frequency = float(getattr(conf, "pose_update_frequency", 5))
        #: robots being inserted: the states that came before their manager exists
        self._pending_states: dict[str, list[tuple[float, RobotState]]] = {}
        self.matings = 0  # mating attempts so far: names each one's random streams
        self.seed = int(getattr(conf, "seed", 0) or 0)
        #: the data of the latest `create_snapshot` (what it pickled), for `restore_snapshot`
        self.last_snapshot: dict[str, Any] | None = None
        self._operators = operators
        self._update_triggers: list[Callable[[World], None]] = []
        self._pending_snapshots: set[str] = set()  # created by us, event not seen yet
        self._captured: dict[str, dict[str, Any]] = {}  # our state at those events
        self._restoring: dict[str, dict[str, Any]] = {}  # restores of ours not applied yet

    @classmethod
    async def create(
        cls, conf: Any = None, world_address: tuple[str, int] | None = None, **kwargs: Any
    ) -> World:  # type: ignore[override]
        address = world_address or (
            ("127.0.0.1", conf.port_start)
            if conf is not None and hasattr(conf, "port_start")
            else None
        )
        return await super().create(address, conf=conf, **kwargs)  # type: ignore[return-value]

    async def _init(self) -> None:
        self.on_event("robot_states", self._update_states)
        self.on_event("model_removed", self._model_removed)
        self.on_event("snapshot_created", self._snapshot_created)
        self.on_event("snapshot_restored", self._snapshot_restored)
        await self.set_state_update_frequency(self.state_update_frequency)
        await self.request("subscribe_robot_states", data=True)

    async def set_state_update_frequency(self, freq: float) -> Reply:
        """Have the simulator send robot states ``freq`` times per simulated second (to every
        client; Revolve's default 10, ours ``conf.pose_update_frequency`` or 5); the reply
        (its ``frequency``), awaited once or twice, as Revolve's."""
        reply = await self.request("set_robot_state_update_frequency", data=float(freq))
        self.state_update_frequency = float(reply["frequency"])
        return reply

    @property
    def operators(self) -> Any:
        """The genotype operators of `generate_population` and `attempt_mate` (built from
        ``conf`` on first use when none were given)."""
        if self._operators is None:
            self._operators = reproduction.default_operators(self.conf)
        return self._operators

    @operators.setter
    def operators(self, operators: Any) -> None:
        self._operators = operators

    def get_robot_id(self) -> int:
        """The next robot id (Revolve's sequencer: every generated or mated genotype takes one)."""
        self.robot_id += 1
        return self.robot_id

    # --- robots ---------------------------------------------------------------------------------
    async def insert_robot(
        self,
        revolve_bot: Any,
        pose: Vector3 | Pose = DEFAULT_INSERT_POSE,
        life_timeout: float | None = None,
        *,
        genotype: Any = None,
        initial_battery: float = 0.0,
    ) -> InsertedRobotManager:
        """Insert a RevolveBot at ``pose``; returns its RobotManager, awaited once or twice
        (see the module docstring). Robot ids made only of digits are refused, as in Revolve
        (deleting such a robot would remove other models).
        ``genotype`` (what the robot developed from) lets `attempt_mate` mate it;
        ``initial_battery`` is its manager's initial charge (`RobotManager.charge`)."""
        name = str(revolve_bot.id)
        if name.isdigit():
            raise ValueError(
                f"robot id {name!r} is only digits; give the robot a name with a letter"
            )
        if name in self.robots:
            raise ValueError(f"a robot named {name!r} is already in the world")
        rate = float(getattr(self.conf, "controller_update_rate", 8.0))
        placement = pose if isinstance(pose, Pose) else Pose(pose)
        r, p, y = placement.rotation.get_rpy()
        # states that arrive between the reply and this coroutine's resumption (read in the
        # same batch as the reply) are kept for the manager instead of being dropped
        self._pending_states[name] = []
        try:
            # the robot travels as YAML and the simulator builds it: no SDF text on the way
            reply = await self.request(
                "insert_robot",
                data=revolve_bot.to_yaml(),
                dbl_data=life_timeout,
                name=name,
                pose=[*placement.position, r, p, y],
                update_rate=rate,
            )
        finally:
            early = self._pending_states.pop(name)
        position = Vector3.of(reply["position"])
        manager = InsertedRobotManager(
            self.conf,
            revolve_bot,
            position,
            reply["time"],
            battery_level=float(initial_battery),
            genotype=genotype,
        )
        self.robots[manager.name] = manager
        for time, state in early:
            manager.update_state(self, time, state)
        return manager

    def _update_states(self, message: dict[str, Any]) -> None:
        time = float(message["time"])
        if self.start_time is None or (self.last_time is not None and time < self.last_time):
            self.start_time = time  # the first message, or the clock went back (a reset)
        self.last_time = time
        present = set()
        for entry in message["robots"]:
            name = entry["name"]
            present.add(name)
            manager = self.robots.get(name)
            pending = self._pending_states.get(name)
            if (manager is not None and not manager.dead) or pending is not None:
                pose = Pose(Vector3.of(entry["position"]), Quaternion.of(entry["orientation"]))
                state = RobotState(name, pose, entry.get("contacts"))
                if manager is not None:
                    manager.update_state(self, time, state)
                else:
                    pending.append((time, state))  # type: ignore[union-attr]
        for name, manager in self.robots.items():
            if name not in present:
                manager.dead = True  # removed by the simulator (its life timeout ran out)
        for trigger in list(self._update_triggers):
            trigger(self)

    def _model_removed(self, message: dict[str, Any]) -> None:
        manager = self.robots.get(message.get("name", ""))
        if manager is not None:
            manager.dead = True

    def add_update_trigger(self, callback: Callable[[World], None]) -> None:
        self._update_triggers.append(callback)

    def remove_update_trigger(self, callback: Callable[[World], None]) -> None:
        self._update_triggers.remove(callback)

    async def delete_robot(self, robot: RobotManager) -> Reply:
        """Stop following ``robot`` and delete it; the reply, awaited once or twice
        (`delete_model`)."""
        self.unregister_robot(robot)
        return await self.delete_model(robot.name, req="delete_robot")

    async def delete_all_robots(self) -> ReadyList[Reply]:
        """Delete every robot still alive (and forget the dead ones); the list of replies,
        awaited once or twice (Revolve's future of all the responses)."""
        replies: ReadyList[Reply] = ReadyList()
        for manager in list(self.robots.values()):
            if not manager.dead:
                replies.append(await self.delete_robot(manager))
            else:
                self.unregister_robot(manager)
        return replies

    def unregister_robot(self, robot: RobotManager) -> None:
        self.robots.pop(robot.name, None)

    def robot_list(self) -> list[RobotManager]:
        return list(self.robots.values())

    def get_robot_by_name(self, name: str) -> RobotManager | None:
        return self.robots.get(name)

    async def reset(self, **kwargs: Any) -> Reply:  # type: ignore[override]
        reply = await super().reset(**kwargs)
        self.start_time = self.last_time = None
        return reply

    def age(self) -> float:
        if self.start_time is None or self.last_time is None:
            return 0.0
        return self.last_time - self.start_time

    # --- populations and mating (Revolve's tol World) -------------------------------------------
    async def generate_valid_robot(
        self, max_attempts: int = GENERATION_ATTEMPTS
    ) -> tuple[Any, Any, Any] | None:
        """A random genotype whose robot has a motor and no intersecting parts, tried up to
        ``max_attempts`` times (each try takes a robot id): ``(genotype, robot, bbox)``, or
        None after logging the failure, as Revolve's ``generate_valid_robot``."""
        for _ in range(max_attempts):
            robot_id = self.get_robot_id()
            rng = rng_for(self.seed, "genotype", robot_id)
            genotype = reproduction.random_genotype(self.operators, robot_id, rng)
            development = reproduction.viable(genotype)
            if development is not None:
                return genotype, development.robot, development.analysis.bounding_box
            await asyncio.sleep(0)  # a long search lets the state stream be read meanwhile
        logger.error("Failed to produce a valid robot in %d attempts.", max_attempts)
        return None

    async def generate_population(self, n: int) -> tuple[list[Any], list[Any]] | None:
        """``n`` valid random genotypes and their bounding boxes (``bbox.min.z`` below the
        robot's origin: insert it at ``z = −bbox.min.z`` to rest it on the ground), up to 100
        attempts each; None when one of them could not be made (Revolve's result)."""
        logger.info("Generating population of size %d...", n)
        trees: list[Any] = []
        bboxes: list[Any] = []
        for _ in range(int(n)):
            made = await self.generate_valid_robot()
            if made is None:
                return None
            genotype, _robot, bbox = made
            trees.append(genotype)
            bboxes.append(bbox)
        return trees, bboxes

    async def insert_population(
        self, trees: Iterable[Any], poses: Iterable[Vector3 | Pose | Sequence[float]]
    ) -> ReadyList[InsertedRobotManager]:
        """Insert each genotype (developed; a RevolveBot goes in as it is) at its pose, one
        after the other; their RobotManagers, in order, awaited once or twice (Revolve's
        joint future: ``managers = await (await world.insert_population(trees, poses))``)."""
        robots, places = list(trees), list(poses)
        if len(robots) != len(places):
            raise ValueError(f"insert_population: {len(robots)} robots but {len(places)} poses")
        managers: ReadyList[InsertedRobotManager] = ReadyList()
        for tree, pose in zip(robots, places, strict=True):
            placement = pose if isinstance(pose, Pose | Vector3) else Vector3.of(pose)
            if hasattr(tree, "develop"):
                manager = await self.insert_robot(_develop(tree), placement, genotype=tree)
            else:
                manager = await self.insert_robot(tree, placement)
            managers.append(manager)
        logger.info("Done inserting population.")
        return managers

    async def attempt_mate(self, ra: RobotManager, rb: RobotManager) -> tuple[Any, Any] | bool:
        """One mating of ``ra`` and ``rb`` (Revolve's ``attempt_mate``): crossover of their
        genotypes, then mutation, under a new robot id; ``(child genotype, bbox)`` when the
        child has a motor and no intersecting parts, else False ("Miscarriage"). The parents
        are not changed, and their mating is not recorded (Revolve's scripts call
        ``did_mate_with`` once the child is born)."""
        logger.info("Attempting mating between `%s` and `%s`...", ra.name, rb.name)
        for manager in (ra, rb):
            if manager.genotype is None:
                raise ValueError(
                    f"robot {manager.name!r} has no genotype to mate with; insert it from "
                    "one (insert_population, or insert_robot(..., genotype=...))"
                )
        self.matings += 1
        child_id = self.get_robot_id()
        child = reproduction.child_genotype(
            self.operators,
            ra.genotype,
            rb.genotype,
            child_id,
            crossover_rng=rng_for(self.seed, "crossover", self.matings),
            mutation_rng=rng_for(self.seed, "mutation", self.matings),
        )
        development = reproduction.viable(child)
        if development is None:
            logger.info("Child without motors or with intersecting body parts: Miscarriage.")
            return False
        logger.info("Viable child created.")
        return child, development.analysis.bounding_box

    # --- scenery --------------------------------------------------------------------------------
    async def build_walls(self, points: Sequence[Vector3 | Sequence[float]]) -> ReadyList[Reply]:
        """Close the polygon through ``points`` with walls: between each point and the next
        (the last back to the first) a static box ``wall_<i>`` as long as the segment,
        `WALL_THICKNESS` thick and `WALL_HEIGHT` high, centred on the segment, as Revolve's
        ``Wall`` (so points at z = 0 sink half the wall into the ground; give z = 0.5 for a
        wall standing on it). The insertions' replies, awaited once or twice (Revolve's
        future of them)."""
        corners = [Vector3.of(point) for point in points]
        if len(corners) < 2:
            raise ValueError(f"build_walls: needs at least 2 points, got {len(corners)}")
        walls = [  # every wall checked before the first goes in
            wall_sdf(f"wall_{i}", start, corners[(i + 1) % len(corners)])
            for i, start in enumerate(corners)
        ]
        return ReadyList([await self.insert_model(wall) for wall in walls])

    # --- snapshots ------------------------------------------------------------------------------
    def get_snapshot_data(self) -> dict[str, Any]:
        """This client's part of a snapshot (Revolve's): copies of the robot managers, the
        robot id and mating counters, and the first and last state times."""
        return {
            "robots": copy.deepcopy(self.robots, {id(self.conf): self.conf}),
            "robot_id": self.robot_id,
            "matings": self.matings,
            "start_time": self.start_time,
            "last_time": self.last_time,
        }

    async def create_snapshot(
        self, directory: str | os.PathLike[str] | None = None, pause_when_saving: bool = True
    ) -> Path:
        """Snapshot the world and this client: the simulator keeps its world as it is now
        (every model and its exact state, in its memory), and ``directory`` (default: the
        output directory) gets ``snapshot.sdf`` (the world at that moment) and
        ``snapshot.pickle`` (the snapshot's name and `get_snapshot_data`, taken at that very
        state message). Returns the folder; the data is also `last_snapshot`. With
        ``pause_when_saving`` (Revolve's default) a running world is paused meanwhile."""
        folder = Path(directory or getattr(self.conf, "output_directory", None) or "output")
        resume = pause_when_saving and not (await self.request("ping"))["paused"]
        if resume:
            await self.pause(True)
        try:
            name = f"snapshot_{uuid.uuid4().hex[:12]}"
            self._pending_snapshots.add(name)
            try:
                reply = await self.request("create_snapshot", name=name, sdf=True)
            finally:
                self._pending_snapshots.discard(name)
                captured = self._captured.pop(name, None)
            if captured is None:  # not subscribed: nothing arrived since the reply was sent
                captured = self.get_snapshot_data()
            for dropped in reply.get("dropped", []):
                logger.info("simulator: snapshot %s dropped to keep its limit", dropped)
            data = {"format": SNAPSHOT_FORMAT, "snapshot": name, "time": reply["time"]}
            data.update(captured)
            folder.mkdir(parents=True, exist_ok=True)
            (folder / "snapshot.sdf").write_text(reply["data"])
            with open(folder / "snapshot.pickle", "wb") as handle:
                _Pickler(handle, self.conf).dump(data)
        finally:
            if resume:
                await self.pause(False)
        self.last_snapshot = data
        logger.info("snapshot %s written to %s", name, folder)
        return folder

    async def restore_snapshot(self, data: Mapping[str, Any] | str | os.PathLike[str]) -> Reply:
        """Bring the simulator and this client back to a snapshot: ``data`` is what
        `create_snapshot` pickled (`last_snapshot`, the loaded ``snapshot.pickle``, or the
        folder or file holding it). The world's models and their state are those of that
        moment (robots deleted since come back, robots inserted since are gone), and so are
        the robot managers, the id and mating counters and the state times. The simulator
        must be the one that took the snapshot (it keeps snapshots in memory); whether it is
        paused stays as it is; the simulator's other clients see the robots it removed as
        dead. Returns the simulator's reply."""
        snapshot = self._snapshot_data(data)
        name = snapshot["snapshot"]
        self._restoring[name] = snapshot
        try:
            reply = await self.request("restore_snapshot", data=name)
        except BaseException:
            self._restoring.pop(name, None)
            raise
        leftover = self._restoring.pop(name, None)
        if leftover is not None:  # not subscribed: no state arrived since the reply was sent
            self._apply_snapshot(leftover)
        return reply

    def _snapshot_data(self, data: Mapping[str, Any] | str | os.PathLike[str]) -> Mapping[str, Any]:
        """A snapshot's data, given itself or the folder or file of its ``snapshot.pickle``."""
        if isinstance(data, str | os.PathLike):
            path = Path(data)
            if path.is_dir():
                path = path / "snapshot.pickle"
            with open(path, "rb") as handle:
                data = pickle.load(handle)
        if (
            not isinstance(data, Mapping)
            or data.get("format") != SNAPSHOT_FORMAT
            or not isinstance(data.get("snapshot"), str)
        ):
            raise ValueError(
                "restore_snapshot: not the data of World.create_snapshot (its snapshot.pickle)"
            )
        return data

    def _apply_snapshot(self, data: Mapping[str, Any]) -> None:
        self.robots = copy.deepcopy(dict(data["robots"]), {id(self.conf): self.conf})
        for manager in self.robots.values():
            if manager.conf is None:  # left out of the file
                manager.conf = self.conf
        self.robot_id = int(data["robot_id"])
        self.matings = int(data.get("matings", 0))
        self.start_time = data["start_time"]
        self.last_time = data["last_time"]

    def _snapshot_created(self, message: dict[str, Any]) -> None:
        # in the stream's order: every state before this event is the snapshot's past
        name = message.get("snapshot")
        if name in self._pending_snapshots:
            self._captured[name] = self.get_snapshot_data()

    def _snapshot_restored(self, message: dict[str, Any]) -> None:
        # in the stream's order: every state after this event is of the restored world
        data = self._restoring.pop(message.get("snapshot", ""), None)
        if data is not None:
            self._apply_snapshot(data)
            return
        present = set(message.get("models", ()))  # another client's restore
        for name, manager in self.robots.items():
            if name not in present:
                manager.dead = True


def _develop(genotype: Any) -> Any:
    """The RevolveBot of ``genotype`` (its warnings, e.g. a brain without a controller, are
    the robot's, not the caller's)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return genotype.develop()


def wall_sdf(name: str, start: Vector3, end: Vector3) -> str:
    """SDF of Revolve's arena wall from ``start`` to ``end`` (equal z): a static box."""
    if start.z != end.z:
        raise ValueError(f"build_walls: a wall from {start} to {end} is not level (Revolve's rule)")
    dx, dy = end.x - start.x, end.y - start.y
    length = math.hypot(dx, dy)
    if not length > 0:
        raise ValueError(f"build_walls: two consecutive points are the same ({start})")
    cx, cy = 0.5 * (start.x + end.x), 0.5 * (start.y + end.y)
    yaw = math.atan2(dy, dx)
    size = f"{length!r} {WALL_THICKNESS!r} {WALL_HEIGHT!r}"
    box = f"<geometry><box><size>{size}</size></box></geometry>"
    return (
        f"<sdf version='1.6'><model name='{name}'><static>true</static>"
        f"<pose>{cx!r} {cy!r} {start.z!r} 0 0 {yaw!r}</pose><link name='wall_link'>"
        f"<collision name='wall_link_collision'>{box}</collision>"
        f"<visual name='wall_link_visual'>{box}</visual></link></model></sdf>"
    )


class _Pickler(pickle.Pickler):
    """Pickles a snapshot with the World's ``conf`` left out, as None (the managers'
    settings may hold what does not pickle): the World that restores it gives its own."""

    def __init__(self, file: Any, conf: Any):
        super().__init__(file, protocol=pickle.HIGHEST_PROTOCOL)
        self._conf = conf

    def reducer_override(self, obj: Any) -> Any:
        if obj is self._conf and obj is not None:
            return type(None), ()
        return NotImplemented
