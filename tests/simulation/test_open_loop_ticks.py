"""An open-loop brain worked out ahead (`CPGBrain.look_ahead`, `RobotController`'s plan) gives
the very numbers of updating it tick by tick, and its state is at every tick what its own
update would have made it: snapshots, resets and restored states see no difference. Forks that
share the compiled model and take a finished fork's data step bit for bit as fresh ones."""

from __future__ import annotations

import copy
import pickle
from pathlib import Path

import numpy as np
import pytest

from pyrevolve.errors import SimulationError
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.revolve_bot.controllers import CPGBrain, NeuralNetworkBrain, RobotController
from pyrevolve.SDF.math import Vector3
from pyrevolve.simulation import World, compiled_ticks
from pyrevolve.simulation.snapshot import capture_state, restore_state

SPIDER = Path(__file__).resolve().parents[2] / "experiments" / "examples" / "yaml" / "spider.yaml"


def random_cpg(rng: np.random.Generator, trial: int) -> CPGBrain:
    n = int(rng.integers(1, 12))
    cells: set[tuple[int, int]] = set()
    while len(cells) < n:
        cells.add((int(rng.integers(-3, 4)), int(rng.integers(-3, 4))))
    coordinates = sorted(cells)
    return CPGBrain(
        coordinates,
        rng.uniform(0, 1, CPGBrain.weight_count(coordinates)).tolist(),
        range_ub=float(rng.uniform(0.5, 3.0)),
        use_frame_of_reference=bool(trial % 2),
        reset_neuron_random=trial % 5 == 0,
        abs_output_bound=float(rng.uniform(0.5, 2.0)),
        output_neuron="B" if trial % 3 == 0 else "A",
        seed=trial,
    )


def test_look_ahead_gives_the_updates_bit_for_bit() -> None:
    rng = np.random.default_rng(23)
    for trial in range(60):
        brain = random_cpg(rng, trial)
        step = (0.125, 0.1, 1 / 7)[trial % 3]
        for _ in range(trial % 4):
            brain.update(np.zeros(0), 0.0, step)
        before = brain.state.copy()
        ticks = int(rng.integers(1, 150))  # long enough for fast CPGs to overflow (NaN)
        states, outputs = brain.look_ahead(ticks, step)
        np.testing.assert_array_equal(brain.state, before)  # the brain is left as it was
        assert not states.flags.writeable
        for tick in range(ticks):
            out = brain.update(np.zeros(0), 0.0, step)
            np.testing.assert_array_equal(out, outputs[tick])
            np.testing.assert_array_equal(brain.state, states[tick])


def test_only_open_loop_brains_look_ahead() -> None:
    class Tuned(CPGBrain):  # an update of its own: it must be called tick by tick
        def update(self, inputs: np.ndarray, time: float, step: float) -> np.ndarray:
            return super().update(inputs, time, step) * 0.5

    assert Tuned([(0, 0)], [0.7]).look_ahead(4, 0.125) is None
    assert NeuralNetworkBrain([], [], [], []).look_ahead(4, 0.125) is None


def spider_world(weights_seed: int = 3) -> World:
    robot = RevolveBot()
    robot.load_file(SPIDER)
    rng = np.random.default_rng(weights_seed)
    robot.brain.weights = rng.uniform(0, 1, len(robot.brain.weights)).tolist()
    world = World()
    world.insert_model(robot.to_sdf_model(Vector3(0, 0, 0.05)), name="spider")
    return world


def controller(world: World) -> RobotController:
    plugin = world.plugins("spider")[0]
    assert isinstance(plugin, RobotController)
    return plugin


def trajectory(world: World, seconds: float, events: dict[int, object] | None = None) -> list:
    """At every controller tick: ctrl, qpos, the brain's state and the pickled snapshot state;
    ``events`` maps a tick to a function called on the controller after it."""
    plugin, rows = controller(world), []

    def record(w: World) -> None:  # registered after the controller: runs after its tick
        rows.append(
            (
                w.data.ctrl.copy(),
                w.data.qpos.copy(),
                np.array(plugin.brain.state),
                pickle.dumps(plugin.state()),
            )
        )
        if events and len(rows) in events:
            events[len(rows)](plugin)  # type: ignore[operator]

    world.add_callback(record, plugin.period)
    world.run_for(seconds)
    return rows


def tick_by_tick(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(CPGBrain, "look_ahead", lambda self, ticks, step: None)


def assert_same(a: list, b: list) -> None:
    assert len(a) == len(b)
    for x, y in zip(a, b, strict=True):
        for u, v in zip(x[:3], y[:3], strict=True):
            np.testing.assert_array_equal(u, v)
        assert x[3] == y[3]  # the snapshot's bytes


def test_planned_ticks_are_the_ticks_one_by_one(monkeypatch: pytest.MonkeyPatch) -> None:
    world = spider_world()
    planned = trajectory(world, 20.0)  # 160 ticks: plans of 8, 16, 32, 64, 64
    assert controller(world)._plan.size == 64  # type: ignore[union-attr]
    with monkeypatch.context() as patch:
        tick_by_tick(patch)
        one_by_one = trajectory(spider_world(), 20.0)
    assert_same(planned, one_by_one)


def test_a_state_set_between_ticks_drops_the_plan(monkeypatch: pytest.MonkeyPatch) -> None:
    def kick(plugin: RobotController) -> None:
        plugin.brain.state = plugin.brain.state * 0.5

    def reset(plugin: RobotController) -> None:
        plugin.reset()

    events = {5: kick, 30: reset, 31: kick}
    planned = trajectory(spider_world(), 6.0, events)
    with monkeypatch.context() as patch:
        tick_by_tick(patch)
        one_by_one = trajectory(spider_world(), 6.0, events)
    assert_same(planned, one_by_one)
    with pytest.raises(ValueError, match="read-only"):  # a planned state is never changed
        controller(spider_world()).brain.look_ahead(2, 0.125)[0][0][0] = 1.0


def test_a_snapshot_taken_mid_plan_goes_on_bit_for_bit() -> None:
    original = spider_world()
    original.run_for(2.3)  # tick 18: in the middle of the plan of 16 that began at tick 9
    state = pickle.loads(pickle.dumps(capture_state(original)))
    rebuilt = spider_world()
    restore_state(rebuilt, state)
    for world in (original, rebuilt):
        world.run_for(3.0)
    np.testing.assert_array_equal(original.data.qpos, rebuilt.data.qpos)
    np.testing.assert_array_equal(original.data.ctrl, rebuilt.data.ctrl)
    np.testing.assert_array_equal(controller(original).brain.state, controller(rebuilt).brain.state)


def test_a_fork_on_the_shared_model_and_spare_data_steps_as_a_fresh_fork() -> None:
    template = spider_world()
    fresh = template.fork()
    used = template.fork(share_model=True)
    assert used.model is template.model and fresh.model is not template.model
    used.run_for(2.0)  # its data: a finished run's, to be overwritten
    again = template.fork(share_model=True, data=used.data)
    assert again.data is used.data
    for world in (fresh, again):
        world.run_for(3.0)
    for field in ("qpos", "qvel", "ctrl", "qacc_warmstart"):
        np.testing.assert_array_equal(getattr(fresh.data, field), getattr(again.data, field))
    assert fresh.time == again.time
    with pytest.raises(SimulationError, match="spare data"):
        template.fork(data=copy.copy(used.data))  # of the shared model, not of a copy
    with pytest.raises(SimulationError, match="spare data"):
        template.fork(share_model=True, data=template.data)


def test_compiled_cpg_states_are_numpys_to_the_bit(monkeypatch: pytest.MonkeyPatch) -> None:
    """`compiled_ticks.cpg_states` against the numpy loop it replaces, for CPGs of 1 to 64
    hinges (numpy's pairwise sum: under 8 terms and up to 128), with values of every scale,
    infinities and NaN; larger CPGs stay in numpy."""
    compiled = compiled_ticks.cpg_states()
    assert compiled is not None
    rng = np.random.default_rng(5)
    for n in [*range(2, 40), 64, 126, 127, 128]:
        matrix = rng.normal(size=(n, n)) * rng.choice([1e-8, 1.0, 1e8], size=(n, n))
        state = rng.normal(size=n)
        if n % 7 == 0:
            state[n // 2] = (np.inf, np.nan)[n % 2]
        ticks = 5
        expected = np.empty((ticks, n))
        current = state
        for tick in range(ticks):
            current = np.add.reduce(np.multiply(matrix, current), -1, None, expected[tick])
        got = np.empty((ticks, n))
        compiled(matrix, state.copy(), got)
        np.testing.assert_array_equal(got, expected)
    assert compiled_ticks.CPG_STATES == 128
    brain = random_cpg(rng, 3)  # and a brain's look-ahead without it: the numpy loop's
    with_compiled = brain.look_ahead(40, 0.125)
    monkeypatch.setattr(compiled_ticks, "cpg_states", lambda: None)
    without = brain.look_ahead(40, 0.125)
    for a, b in zip(with_compiled, without, strict=True):  # type: ignore[arg-type]
        np.testing.assert_array_equal(a, b)
