"""Revolve's `World` client: robots in a running simulator, each with a `RobotManager` fed by
the simulator's robot-state stream (pose and simulated time at the pose update frequency)."""

from __future__ import annotations

import asyncio
import json
import logging
from collections.abc import Callable
from pathlib import Path
from typing import Any

from ...evolution.robot_manager import RobotManager
from ...gazebo.manage.world import WorldManager, completed
from ...SDF.math import Pose, Quaternion, Vector3

__all__ = ["RobotState", "World"]

logger = logging.getLogger("revolve")
DEFAULT_INSERT_POSE = Vector3(0.0, 0.0, 0.05)  # Revolve's default


class RobotState:
    """One robot's entry in a state message: ``name``, ``pose`` (a `Pose`) and ``contacts``
    (its contact points with other models, None from a server that does not send them)."""

    __slots__ = ("contacts", "name", "pose")

    def __init__(self, name: str, pose: Pose, contacts: int | None = None):
        self.name, self.pose, self.contacts = name, pose, contacts


class World(WorldManager):
    """``connection = await World.create(settings, world_address=("127.0.0.1", port))``."""

    def __init__(self, world_address: tuple[str, int], _private: object = None, conf: Any = None):
        super().__init__(world_address, _private)
        self.conf = conf
        self.robots: dict[str, RobotManager] = {}
        self.start_time: float | None = None
        self.last_time: float | None = None
        self._update_triggers: list[Callable[[World], None]] = []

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
        frequency = getattr(self.conf, "pose_update_frequency", 5)
        await self.request("set_robot_state_update_frequency", data=float(frequency))
        await self.request("subscribe_robot_states", data=True)

    # --- robots ---------------------------------------------------------------------------------
    async def insert_robot(
        self,
        revolve_bot: Any,
        pose: Vector3 | Pose = DEFAULT_INSERT_POSE,
        life_timeout: float | None = None,
    ) -> RobotManager:
        """Insert a RevolveBot at ``pose``; returns its RobotManager. Robot ids made only of
        digits are refused, as in Revolve (deleting such a robot would remove other models)."""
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
        # the robot travels as YAML and the simulator builds it: no SDF text on the way
        reply = await self.request(
            "insert_robot",
            data=revolve_bot.to_yaml(),
            dbl_data=life_timeout,
            name=name,
            pose=[*placement.position, r, p, y],
            update_rate=rate,
        )
        position = Vector3.of(reply["position"])
        manager = RobotManager(self.conf, revolve_bot, position, reply["time"])
        self.robots[manager.name] = manager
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
            if manager is not None and not manager.dead:
                pose = Pose(Vector3.of(entry["position"]), Quaternion.of(entry["orientation"]))
                state = RobotState(name, pose, entry.get("contacts"))
                manager.update_state(self, time, state)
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

    async def delete_robot(self, robot: RobotManager) -> asyncio.Future[dict[str, Any]]:
        """Stop following ``robot`` and delete it; a future of the response (`delete_model`)."""
        self.unregister_robot(robot)
        return await self.delete_model(robot.name, req="delete_robot")

    async def delete_all_robots(self) -> asyncio.Future[list[dict[str, Any]]]:
        """Delete every robot still alive (and forget the dead ones); as in Revolve, a future
        of all the responses (``await (await world.delete_all_robots())``)."""
        replies = []
        for manager in list(self.robots.values()):
            if not manager.dead:
                replies.append((await self.delete_robot(manager)).result())
            else:
                self.unregister_robot(manager)
        return completed(replies)

    def unregister_robot(self, robot: RobotManager) -> None:
        self.robots.pop(robot.name, None)

    def robot_list(self) -> list[RobotManager]:
        return list(self.robots.values())

    def get_robot_by_name(self, name: str) -> RobotManager | None:
        return self.robots.get(name)

    async def reset(self, **kwargs: Any) -> dict[str, Any]:  # type: ignore[override]
        reply = await super().reset(**kwargs)
        self.start_time = self.last_time = None
        return reply

    def age(self) -> float:
        if self.start_time is None or self.last_time is None:
            return 0.0
        return self.last_time - self.start_time

    async def create_snapshot(self, directory: str | Path | None = None) -> Path:
        """Write the world as ``snapshot.sdf`` (and the robots' names and ages in
        ``snapshot.json``) into ``directory`` (default: the output directory); returns it."""
        folder = Path(directory or getattr(self.conf, "output_directory", "output") or "output")
        folder.mkdir(parents=True, exist_ok=True)
        (folder / "snapshot.sdf").write_text(await self.world_sdf())
        state = {
            "robots": {
                name: {"age": rm.age(), "dead": rm.dead} for name, rm in self.robots.items()
            },
            "start_time": self.start_time,
            "last_time": self.last_time,
        }
        (folder / "snapshot.json").write_text(json.dumps(state, indent=2))
        logger.info("snapshot written to %s", folder)
        return folder
