"""World snapshots: a world rebuilt with the same models and given a captured state steps on
bit for bit as the original; a world with other models is refused."""

from __future__ import annotations

import pickle
import warnings
from pathlib import Path

import numpy as np
import pytest

from pyrevolve.errors import SimulationError
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.SDF.math import Vector3
from pyrevolve.simulation import World
from pyrevolve.simulation.snapshot import capture_state, restore_state

ROOT = Path(__file__).resolve().parents[2]
YAML = ROOT / "experiments" / "examples" / "yaml"


def world_with(names: list[str], skip: tuple[int, ...] = ()) -> World:
    """Robot ``i`` (``names[i]``) as model ``r<i>`` at x = 2i m, but for those in ``skip``."""
    world = World(ROOT / "worlds" / "plane.world", model_path=(str(ROOT / "models"),))
    for i, name in enumerate(names):
        if i in skip:
            continue
        robot = RevolveBot()
        robot.load_file(str(YAML / f"{name}.yaml"))
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            world.insert_model(robot.to_sdf_model(Vector3(2.0 * i, 0, 0.2)), name=f"r{i}")
    return world


def test_a_rebuilt_world_goes_on_bit_for_bit() -> None:
    robots = ["spider9", "gecko7", "snake"]
    original = world_with([*robots, "spider9"])
    original.run_for(1.0)
    original.delete_model("r1")  # a death: the world that resumes never had this robot
    original.run_for(1.0)
    state = pickle.loads(pickle.dumps(capture_state(original)))
    rebuilt = world_with([*robots, "spider9"], skip=(1,))
    restore_state(rebuilt, state)
    assert rebuilt.time == original.time
    for _ in range(10):
        original.run_for(0.3)
        rebuilt.run_for(0.3)
        assert np.array_equal(original.data.qpos, rebuilt.data.qpos)
        assert np.array_equal(original.data.qvel, rebuilt.data.qvel)
        assert np.array_equal(original.data.ctrl, rebuilt.data.ctrl)
    moved = original.model_pose("r0").position - Vector3(0, 0, 0.2)
    assert moved.norm() > 0.01  # the CPGs drove the robots: the controllers' states came along


def test_a_world_with_other_models_is_refused() -> None:
    state = capture_state(world_with(["spider9", "gecko7"]))
    with pytest.raises(SimulationError, match="holds other models than the snapshot's"):
        restore_state(world_with(["spider9"]), state)
    with pytest.raises(SimulationError, match="compiled model differs from the snapshot's"):
        restore_state(world_with(["spider9", "snake"]), state)
