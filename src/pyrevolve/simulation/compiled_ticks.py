"""Planned controller ticks stepped in compiled code, between `mj_step` calls, without Python.

A CPG brain is open loop: its ticks are worked out ahead (`RobotController`'s plan), and what a
tick still has to do at its step is the motor rule, a velocity command from the joint angles of
that instant. `World.step` hands a stretch of steps whose callbacks are such ticks to `run`, a
loop compiled by numba that calls MuJoCo's own ``mj_step`` (through ctypes, on the same
``MjModel``/``MjData``) and applies each due tick's motor rule in place, so the Python per
chunk and per tick (about a tenth of an arena's time, a twentieth of an evaluation's) is gone.

The loop is `World.step`'s, step for step: the same chunks (a chunk ends where the nearest
callback is due, or after ``check_every`` steps), MuJoCo's warning counts read after every chunk,
the same due test and the same arithmetic in the same order (IEEE, no fused or reordered
operations), so the physics is the same to the bit. It stops, before anything of that chunk's
end is done, where Python has work: another callback due, a controller due whose plan is used
up, or a warning count that rose; `World.step` then goes on as it always has.

numba is imported on first use. Where it cannot be, or ``PYREVOLVE_COMPILED_TICKS=0`` is set,
`available` is False and the World steps in Python, with the same results.
"""

from __future__ import annotations

import functools
import os
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

__all__ = [
    "CPG_STATES",
    "PYTHON_DUE",
    "PlannedTicks",
    "available",
    "contact_layout",
    "cpg_states",
    "kernel",
]


@dataclass(slots=True, eq=False)
class PlannedTicks:
    """A controller's planned ticks as the compiled loop runs them: at each, every motor ``j``
    gets ``ctrl[ctrl_address[j]] = clip(gain[j]·(targets[row, j] − qpos[qpos_address[j]]),
    ±limit)``, row after row from ``first``; `advance` then tells the controller which row is
    next (its state is that of the last one's tick). One per plan, kept with it: the World
    keeps its arrays while the same plans are due."""

    targets: np.ndarray  # rows × motors
    qpos_address: np.ndarray
    ctrl_address: np.ndarray
    gain: np.ndarray
    limit: float
    advance: Callable[[int], None]
    first: int = 0  # the next row, set by the controller each time it hands the ticks over


CPG_STATES = 128  # the largest CPG state `cpg_states` takes (numpy's pairwise block)
PYTHON_DUE = 1  # `run` stopped at a chunk's end that Python must finish (callbacks, warnings)


@functools.cache
def kernel() -> Callable[..., tuple[int, float, int]] | None:
    """The compiled loop (`_tick_loop.run`, compiled once per machine and cached on disk by
    numba), or None where numba or MuJoCo's library cannot be loaded."""
    if os.environ.get("PYREVOLVE_COMPILED_TICKS", "1") == "0":
        return None
    try:
        from . import _tick_loop
    except (ImportError, OSError, RuntimeError):
        return None
    return _tick_loop.run


def contact_layout() -> tuple[int, int, int, int, int] | None:
    """Where the compiled loop reads ``mjData``'s contacts (`_tick_loop.CONTACT_LAYOUT`), or
    None where it cannot (then samples that count contacts run in Python)."""
    if kernel() is None:
        return None
    from . import _tick_loop

    return _tick_loop.CONTACT_LAYOUT


def cpg_states() -> Callable[[np.ndarray, np.ndarray, np.ndarray], None] | None:
    """`_tick_loop.cpg_states` (a CPG's next states, compiled, numpy's to the bit, for at
    most `CPG_STATES` states), or None where the compiled loop does not load (then the brain
    works them out in numpy)."""
    if kernel() is None:
        return None
    from . import _tick_loop

    return _tick_loop.cpg_states


@functools.cache
def available() -> bool:
    """Whether `World.step` can run planned ticks compiled in this process. The first call
    also makes the compiled code ready, by stepping a probe world with a sampler and
    working out a CPG's states: numba loads it from its cache (or compiles it, once per
    machine) now, not in an evaluation that a timeout watches or a step a client waits on."""
    if kernel() is None:
        return False
    from . import _tick_loop
    from .world import World

    world = World(timestep=0.002)
    try:
        world.insert_model(_PROBE_MODEL)
        world.add_sampler(["probe"], 0.004, lambda time, poses, contacts: None, contacts=True)
        world.step(5)
    finally:
        world.close()
    _tick_loop.cpg_states(np.eye(2), np.zeros(2), np.empty((1, 2)))
    return True


_PROBE_MODEL = """<sdf version="1.6"><model name="probe"><pose>0 0 0.1 0 0 0</pose>
  <link name="box"><inertial><mass>1</mass></inertial><collision name="box">
    <geometry><box><size>0.1 0.1 0.1</size></box></geometry></collision></link>
</model></sdf>"""
