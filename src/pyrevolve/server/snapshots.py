"""The simulator server's world snapshots: a running world kept whole, to go back to later.

A snapshot holds the world as it was at one moment: a copy of it (`World.fork`: its models'
SDF objects, compiled model and spec, never stepped), its state
(`pyrevolve.simulation.snapshot.capture_state`: MuJoCo's integration state, every
controller's brain) and its schedule: when each controller and the robot-state stream next
run, and when each model's life ends. Restoring one builds a new world from that copy and
puts the state back, so the world goes on from that moment bit for bit as it went on then:
the models deleted since come back, the ones inserted since are gone.

Snapshots live in the server's memory, at most ``Limits.max_snapshots`` of them (the oldest
is dropped for a new one); they do not outlive the server process. Brains are Python objects,
so a snapshot cannot travel to a client and back without trusting what comes back.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from ..errors import SimulationError
from ..simulation.snapshot import WorldState, capture_state, restore_state

if TYPE_CHECKING:
    from ..simulation.world import World

__all__ = ["Snapshot", "restore_snapshot", "take_snapshot"]

#: Who owns a callback of the world: ``("states",)`` for the server's state stream,
#: ``("plugin", model, plugin index, n)`` for the n-th callback of a model's plugin.
Owner = tuple[Any, ...]


@dataclass(frozen=True)
class Snapshot:
    """One moment of a server's world (see the module docstring)."""

    name: str
    time: float
    world: World  # a fork of the world at that moment; only ever forked again
    state: WorldState
    schedule: tuple[Owner, ...]  # the owner of each callback, in the world's order
    state_frequency: float  # robot-state messages per simulated second
    death_times: dict[str, float] = field(default_factory=dict)

    @property
    def models(self) -> tuple[str, ...]:
        return self.state.models


def _owners(world: World, states: Callable[..., Any]) -> list[Owner]:
    """The owner of each of ``world``'s callbacks, in order (``states``: the server's
    robot-state callback). A callback nobody here owns cannot be brought back: refused."""
    plugins: dict[int, tuple[str, int]] = {}
    for name in world.model_names():
        for index, plugin in enumerate(world.plugins(name)):
            plugins[id(plugin)] = (name, index)
    owners: list[Owner] = []
    seen: dict[tuple[str, int], int] = {}
    for callback in world._callbacks:  # the schedule `capture_state` keeps, in its order
        if callback.fn == states:
            owners.append(("states",))
            continue
        owner = plugins.get(id(getattr(callback.fn, "__self__", None)))
        if owner is None:
            raise SimulationError(
                "snapshot: the world runs a callback that belongs to no model plugin "
                f"({callback.fn!r}); it cannot be brought back"
            )
        n = seen[owner] = seen.get(owner, -1) + 1
        owners.append(("plugin", *owner, n))
    return owners


def take_snapshot(
    world: World,
    name: str,
    *,
    states: Callable[..., Any],
    state_frequency: float,
    death_times: dict[str, float],
) -> Snapshot:
    """A snapshot of ``world`` now; ``states`` is the server's robot-state callback."""
    schedule = tuple(_owners(world, states))
    state = capture_state(world)  # first: a plugin without a snapshot state is refused here
    copy = world.fork()
    return Snapshot(
        name=name,
        time=world.time,
        world=copy,
        state=state,
        schedule=schedule,
        state_frequency=state_frequency,
        death_times=dict(death_times),
    )


def restore_snapshot(
    snapshot: Snapshot, *, states: Callable[..., Any]
) -> tuple[World, Callable[[], None]]:
    """A new world at the snapshot's moment, with the server's robot-state callback
    ``states`` scheduled as it was; returns it and the function that removes that callback.
    Raises `SimulationError` (and builds nothing the caller must undo) when it cannot."""
    world = snapshot.world.fork()  # its plugins start afresh; their state is put back below
    remove = world.add_callback(states, 1.0 / snapshot.state_frequency)  # as the server does
    owners = _owners(world, states)
    if sorted(owners) != sorted(snapshot.schedule):
        raise SimulationError("snapshot: the restored world runs other callbacks")
    position = {owner: i for i, owner in enumerate(snapshot.schedule)}
    order = sorted(range(len(owners)), key=lambda i: position[owners[i]])
    world._callbacks[:] = [world._callbacks[i] for i in order]  # the snapshot's order
    restore_state(world, snapshot.state)  # times of the callbacks, brains, physics
    return world, remove
