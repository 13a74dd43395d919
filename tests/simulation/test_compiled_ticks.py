"""Planned controller ticks stepped compiled (`compiled_ticks`) give what Python's loop gives,
bit for bit: the physics, the brains' states, the callbacks' times and order."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import pyrevolve.simulation.world as world_module
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.revolve_bot.controllers.robot_controller import MAX_SERVO_SPEED
from pyrevolve.SDF.math import Vector3
from pyrevolve.simulation import World, compiled_ticks

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "experiments" / "examples" / "yaml"


def robot(name: str) -> RevolveBot:
    bot = RevolveBot()
    bot.load_file(EXAMPLES / name)
    return bot


# CPG brains (planned ticks) and a brainless gecko (a controller that Python ticks)
ROBOTS = (
    ("spider.yaml", 0.0),
    ("IMCspider.yaml", 1.0),
    ("gecko.yaml", 2.0),
    ("spider9-cpg.yaml", 3.0),
)


def run(compiled: bool, monkeypatch: pytest.MonkeyPatch) -> dict[str, object]:
    """Four robots inserted at different moments (their ticks at different steps), a Python
    callback that reads the joints, stretches of every length, a removal, a recompile."""
    monkeypatch.setattr(world_module, "_COMPILED_TICKS", compiled)
    world = World(ROOT / "worlds" / "plane.world", model_path=[ROOT / "models"], timestep=0.003)
    readings: list[tuple[float, float, float, float]] = []

    def read_and_kick(w: World) -> None:
        """Reads the joints; every 10th call bends one of spider's, either way (the next
        commands then hit the servos' speed limits, and their order against it matters)."""
        ctrl = w.data.ctrl
        readings.append((w.time, float(w.data.qpos.sum()), float(ctrl.min()), float(ctrl.max())))
        if len(readings) % 10 == 0:
            w.data.qpos[8] += 3.0 if len(readings) % 20 else -3.0

    world.add_callback(read_and_kick, 0.07)
    for k, (name, x) in enumerate(ROBOTS):
        world.insert_model(robot(name).to_sdf_model(Vector3(x, 0, 0.05)), name=f"r{k}")
        world.step(7 * k + 5)
    for n in (1, 2, 41, 42, 43, 100, 333, 1000):
        world.step(n)
    world.delete_model("r1")  # a recompile: the others' ticks go on from their plans
    world.run_for(30.0)  # past several plans (up to 64 ticks each)
    brains = {
        name: brain.state.copy()
        for name in world.model_names()
        for brain in [plugin.brain for plugin in world.plugins(name)]
        if hasattr(brain, "state")
    }
    return {
        "qpos": world.data.qpos.copy(),
        "qvel": world.data.qvel.copy(),
        "ctrl": world.data.ctrl.copy(),
        "time": world.time,
        "readings": readings,
        "brains": brains,
        "ticks": world._ticks is not None,
    }


def test_compiled_ticks_step_as_python_does_to_the_bit(monkeypatch: pytest.MonkeyPatch) -> None:
    assert compiled_ticks.available(), "numba is a dependency: the compiled loop must load"
    python = run(False, monkeypatch)
    compiled = run(True, monkeypatch)
    assert compiled["ticks"] and not python["ticks"]  # each went its own way
    for key in ("qpos", "qvel", "ctrl"):
        assert np.array_equal(compiled[key], python[key]), key  # type: ignore[arg-type]
    assert compiled["time"] == python["time"]
    assert compiled["readings"] == python["readings"]  # the Python callback: same times, values
    assert compiled["brains"].keys() == python["brains"].keys()  # type: ignore[attr-defined]
    for name, state in python["brains"].items():  # type: ignore[attr-defined]
        assert np.array_equal(compiled["brains"][name], state), name  # type: ignore[index]
    assert len(python["readings"]) > 400  # type: ignore[arg-type]
    assert set(python["brains"]) == {"r0", "r3"}  # type: ignore[arg-type]
    lowest = min(reading[2] for reading in python["readings"])  # type: ignore[attr-defined]
    highest = max(reading[3] for reading in python["readings"])  # type: ignore[attr-defined]
    assert -lowest == highest == MAX_SERVO_SPEED  # commands were clipped at both limits
