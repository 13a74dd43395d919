"""World snapshots: everything a running world needs to go on exactly as it would have.

A `WorldState` holds MuJoCo's integration state (``mjSTATE_INTEGRATION``: time, positions,
velocities, controls, the solver's warm start, ...), the schedule of the world's callbacks
and each plugin's own state (a robot controller's brain). It does not hold the models: the
world it is restored into must hold the same models, built the same way and in the same order
(a world rebuilt from the same SDF by the same inserts). `restore_state` checks that with a
fingerprint of the compiled model and refuses another world.

Restoring into such a world and stepping gives the same numbers, bit for bit, as stepping
the original: this is what lets a long online-evolution run resume after a kill.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import mujoco
import numpy as np

from ..errors import SimulationError

if TYPE_CHECKING:
    from .world import World

__all__ = ["WorldState", "capture_state", "model_fingerprint", "restore_state"]

_STATE = mujoco.mjtState.mjSTATE_INTEGRATION


@dataclass(frozen=True)
class WorldState:
    """A running world's state, without its models (see the module docstring)."""

    models: tuple[str, ...]  # the world's model names, in order
    fingerprint: str  # `model_fingerprint` of the compiled model
    physics: np.ndarray  # mj_getState(mjSTATE_INTEGRATION)
    callbacks: tuple[float, ...]  # each callback's next time, in the world's order
    plugins: dict[str, tuple[Any, ...]]  # each model's plugins' states, in order


def model_fingerprint(model: mujoco.MjModel) -> str:
    """A digest of the compiled model (MuJoCo's binary model file): equal for equal models."""
    buffer = np.empty(mujoco.mj_sizeModel(model), dtype=np.uint8)
    mujoco.mj_saveModel(model, None, buffer)
    return hashlib.sha256(buffer.tobytes()).hexdigest()


def capture_state(world: World) -> WorldState:
    """The state of ``world`` now; every plugin must provide ``state()``."""
    model, data = world.model, world.data
    physics = np.empty(mujoco.mj_stateSize(model, _STATE))
    mujoco.mj_getState(model, data, physics, _STATE)
    plugins: dict[str, tuple[Any, ...]] = {}
    for name in world.model_names():
        states = []
        for plugin in world.plugins(name):
            state = getattr(plugin, "state", None)
            if state is None:
                raise SimulationError(
                    f"model '{name}': plugin {type(plugin).__name__} keeps no snapshot state"
                )
            states.append(state())
        plugins[name] = tuple(states)
    return WorldState(
        models=tuple(world.model_names()),
        fingerprint=model_fingerprint(model),
        physics=physics,
        callbacks=tuple(c.next_time for c in world._callbacks),
        plugins=plugins,
    )


def restore_state(world: World, state: WorldState) -> None:
    """Put ``world`` (holding the same models as the captured world) into ``state``."""
    if tuple(world.model_names()) != state.models:
        raise SimulationError("snapshot: the world holds other models than the snapshot's")
    if model_fingerprint(world.model) != state.fingerprint:
        raise SimulationError("snapshot: the world's compiled model differs from the snapshot's")
    if len(world._callbacks) != len(state.callbacks):
        raise SimulationError("snapshot: the world runs other callbacks than the snapshot's")
    model, data = world.model, world.data
    mujoco.mj_resetData(model, data)
    mujoco.mj_setState(model, data, np.asarray(state.physics, dtype=float), _STATE)
    for callback, next_time in zip(world._callbacks, state.callbacks, strict=True):
        callback.next_time = next_time
    world._schedule_changed()
    for name, states in state.plugins.items():
        plugins = world.plugins(name)
        if len(plugins) != len(states):
            raise SimulationError(f"snapshot: model '{name}' runs other plugins")
        for plugin, plugin_state in zip(plugins, states, strict=True):
            plugin.set_state(plugin_state)  # type: ignore[attr-defined]
    world._realtime_anchor = None
    world.instabilities = []
    mujoco.mj_forward(model, data)
    world._stale = world._kinematics_stale = world._contacts_stale = False
    world._warning_counts = world._read_warnings()
