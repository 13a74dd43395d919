"""Pose samples taken by the compiled loop (`World.add_sampler`) are Python's, bit for bit:
the same times, poses and contact counts, handed over in the same order against the other
callbacks, and the physics untouched."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

import pyrevolve.simulation.world as world_module
from pyrevolve.errors import SimulationError
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.SDF.math import Pose, Vector3
from pyrevolve.simulation import World, compiled_ticks

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "experiments" / "examples" / "yaml"
# inserted before the robots, so its geom comes first in the contacts it makes with them
BALL = """<sdf version="1.6"><model name="ball"><pose>0 0 0.4 0 0 0</pose><link name="l">
  <inertial><mass>0.05</mass></inertial>
  <collision name="c"><geometry><sphere><radius>0.06</radius></sphere></geometry></collision>
</link></model></sdf>"""


def robot(name: str) -> RevolveBot:
    bot = RevolveBot()
    bot.load_file(EXAMPLES / name)
    return bot


def flat(pose: Pose) -> tuple[float, ...]:
    return (*pose.position, *pose.rotation)


class KernelCalls:
    """Counts the compiled loop's calls."""

    def __init__(self, monkeypatch: pytest.MonkeyPatch):
        self.calls = 0
        run = compiled_ticks.kernel()
        assert run is not None, "numba is a dependency: the compiled loop must load"

        def counted(*args: object) -> tuple[int, float, int]:
            self.calls += 1
            return run(*args)

        monkeypatch.setattr(compiled_ticks, "kernel", lambda: counted)


def run(
    compiled: bool, monkeypatch: pytest.MonkeyPatch, *, layout: bool = True
) -> tuple[list[tuple[object, ...]], dict[str, np.ndarray], int]:
    """Three robots (two CPG spiders, a brainless gecko), a sampler with contacts at 5 Hz,
    one without at every 0.027 s (more rows than a call keeps), one removed half way, and a
    Python callback that kicks a joint; one shared log of everything handed over."""
    monkeypatch.setattr(world_module, "_COMPILED_TICKS", compiled)
    if not layout:
        monkeypatch.setattr(compiled_ticks, "contact_layout", lambda: None)
    calls = KernelCalls(monkeypatch)
    world = World(ROOT / "worlds" / "plane.world", model_path=[ROOT / "models"], timestep=0.003)
    log: list[tuple[object, ...]] = []

    def kick(w: World) -> None:
        log.append(("kick", w.time, float(w.data.qpos.sum())))
        if len(log) % 7 == 0:
            w.data.qpos[8] += 2.0

    def sampler(tag: str) -> Callable[[float, list[Pose], list[int] | None], None]:
        def record(time: float, poses: list[Pose], contacts: list[int] | None) -> None:
            log.append((tag, time, [flat(p) for p in poses], contacts))

        return record

    world.add_callback(kick, 0.31)
    world.insert_model(BALL)  # it falls on r0 and rolls off
    names = ["ball"]
    for k, name in enumerate(("spider.yaml", "gecko.yaml", "IMCspider.yaml")):
        names.append(f"r{k}")
        world.insert_model(robot(name).to_sdf_model(Vector3(1.5 * k, 0, 0.05)), name=names[-1])
        world.step(11 * k + 3)
    world.add_sampler(names, 0.2, sampler("five hz"), contacts=True)
    world.add_sampler(["r2", "r0"], 0.027, sampler("fast"))
    remove = world.add_sampler(["r1"], 0.1, sampler("removed"), contacts=True)
    for n in (1, 2, 66, 67, 500):
        world.step(n)
    world.run_for(8.0)
    remove()
    world.run_for(12.0)
    state = {"qpos": world.data.qpos.copy(), "qvel": world.data.qvel.copy()}
    return log, state, calls.calls


@pytest.mark.parametrize("layout", [True, False], ids=["contacts compiled", "contacts in python"])
def test_compiled_samples_are_pythons_to_the_bit(
    monkeypatch: pytest.MonkeyPatch, layout: bool
) -> None:
    python, python_state, python_calls = run(False, monkeypatch)
    compiled, compiled_state, compiled_calls = run(True, monkeypatch, layout=layout)
    assert python_calls == 0 and compiled_calls > 0
    for key, value in python_state.items():
        assert np.array_equal(compiled_state[key], value), key
    assert len(compiled) == len(python)
    for mine, theirs in zip(compiled, python, strict=True):
        assert mine == theirs  # the same entry at the same place, every float the same bits
    tags = [entry[0] for entry in python]
    assert tags.count("fast") > 256  # more than one call's rows: the loop stopped to hand over
    # added at 0.126 s, removed at 10.034 s, the end at 22.034 s
    assert tags.count("removed") == 99 and tags.count("five hz") == 109
    counts = [entry[3] for entry in python if entry[0] == "five hz"]
    assert sum(min(c[1:]) > 0 for c in counts) > 90  # the robots stand on the floor
    assert len({tuple(c) for c in counts}) > 3  # and the counts change as they walk


def test_the_samples_do_not_stop_the_compiled_loop(monkeypatch: pytest.MonkeyPatch) -> None:
    """20 s with 5 Hz samples and a robot whose ticks are planned: a handful of calls (one
    per plan, one per buffer), not one per sample."""
    calls = KernelCalls(monkeypatch)
    world = World(ROOT / "worlds" / "plane.world", model_path=[ROOT / "models"])
    world.insert_model(robot("spider.yaml").to_sdf_model(Vector3(0, 0, 0.05)), name="spider")
    taken: list[float] = []
    world.add_sampler(["spider"], 0.2, lambda t, poses, contacts: taken.append(t), contacts=True)
    world.run_for(20.0)
    assert len(taken) == 100
    assert calls.calls < 10


def test_a_sampler_alone_steps_compiled_as_python(monkeypatch: pytest.MonkeyPatch) -> None:
    """No planned ticks at all (a brainless robot): the loop runs for the sampler alone."""
    results = []
    for compiled in (False, True):
        monkeypatch.setattr(world_module, "_COMPILED_TICKS", compiled)
        calls = KernelCalls(monkeypatch)
        world = World(timestep=0.002)
        world.insert_model(robot("gecko.yaml").to_sdf_model(Vector3(0, 0, 0.3)), name="gecko")
        taken: list[tuple[object, ...]] = []
        world.add_sampler(
            ["gecko"], 0.05, lambda t, p, c, taken=taken: taken.append((t, flat(p[0]), c)),
            contacts=True,
        )  # fmt: skip
        world.run_for(3.0)
        results.append((taken, world.data.qpos.copy(), calls.calls))
    (python, python_qpos, none), (compiled, compiled_qpos, some) = results
    assert none == 0 and some > 0
    assert compiled == python and np.array_equal(compiled_qpos, python_qpos)
    assert python[0][2] == [0] and python[-1][2][0] > 0  # it falls, then lands


def test_a_sampler_of_a_deleted_model_fails_as_in_python(monkeypatch: pytest.MonkeyPatch) -> None:
    world = World()
    world.insert_model(robot("spider.yaml").to_sdf_model(Vector3(0, 0, 0.05)), name="spider")
    with pytest.raises(SimulationError, match="ghost"):
        world.add_sampler(["ghost"], 0.2, lambda t, p, c: None)
    world.add_sampler(["spider"], 0.2, lambda t, p, c: None)
    world.delete_model("spider")
    with pytest.raises(SimulationError, match="spider"):
        world.run_for(1.0)


def test_a_world_without_ticks_or_samplers_never_loads_numba() -> None:
    """`revolve view` of a plain world steps in Python: numba (and its LLVM) stay out of the
    process, as at its exit (a fresh interpreter: this one may have loaded it already)."""
    import subprocess
    import sys

    world, models = str(ROOT / "worlds" / "plane.world"), str(ROOT / "models")
    code = (
        "import sys\n"
        "from pyrevolve.simulation import World\n"
        f"w = World({world!r}, model_path=[{models!r}])\n"
        "w.add_callback(lambda world: None, 0.01)\n"
        "w.step(100)\n"
        "w.run_for(0.5)\n"
        "print('numba' in sys.modules, 'llvmlite' in sys.modules)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False"]
