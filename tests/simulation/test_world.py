"""The embedded World: insertion keeps others' state, bad input leaves the world untouched."""

from __future__ import annotations

import math
import time
import warnings
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from pyrevolve.errors import InstabilityWarning, SDFError, SimulationError
from pyrevolve.SDF import load_model
from pyrevolve.SDF.math import Pose, Quaternion, Vector3
from pyrevolve.simulation import World

# The model of the seed's tutorial 2, verbatim.
TUTORIAL_SPHERE = """
    <sdf version ='1.5'>
        <model name ='sphere'>
            <pose>1 0 0 0 0 0</pose>
            <link name ='link'>
                <pose>0 0 .5 0 0 0</pose>
                <collision name ='collision'>
                    <geometry>
                        <sphere>
                            <radius>0.5</radius>
                        </sphere>
                    </geometry>
                </collision>
                <visual name ='visual'>
                    <geometry>
                        <sphere>
                            <radius>0.5</radius>
                        </sphere>
                    </geometry>
                </visual>
            </link>
        </model>
    </sdf>"""

ROLLING_BALL = """<sdf version="1.6"><model name="ball"><pose>-3 0 1 0 0 0</pose>
  <link name="link"><inertial><mass>0.5</mass><inertia><ixx>0.002</ixx><iyy>0.002</iyy>
  <izz>0.002</izz></inertia></inertial>
  <collision name="c"><geometry><sphere><radius>0.1</radius></sphere></geometry></collision>
  </link></model></sdf>"""


def moving_world() -> World:
    world = World()
    world.insert_model(ROLLING_BALL)
    world.data.joint("ball::link::__free__").qvel[:3] = [0.7, 0.2, 0.0]
    world.run_for(0.3)
    return world


def state(world: World) -> tuple[np.ndarray, np.ndarray, float]:
    return world.data.qpos.copy(), world.data.qvel.copy(), world.time


def test_tutorial_sphere_appears_at_its_pose_and_others_keep_their_state() -> None:
    world = moving_world()
    ball = world.data.joint("ball::link::__free__")
    qpos, qvel, t = ball.qpos.copy(), ball.qvel.copy(), world.time
    assert np.abs(qvel).max() > 0.5  # the other body is moving
    world.insert_model(TUTORIAL_SPHERE)
    assert world.link_pose("sphere", "link").position == Vector3(1.0, 0.0, 0.5)
    assert world.model_pose("sphere").position == Vector3(1.0, 0.0, 0.0)
    np.testing.assert_array_equal(world.data.joint("ball::link::__free__").qpos, qpos)
    np.testing.assert_array_equal(world.data.joint("ball::link::__free__").qvel, qvel)
    assert world.time == t
    world.run_for(1.0)
    assert world.link_pose("sphere", "link").position.z == pytest.approx(0.5, abs=1e-3)


def test_insert_from_file_object_and_model_uri(corpus: Path) -> None:
    world = World(model_path=[corpus])
    world.insert_model(corpus / "cricket_ball" / "model.sdf", Vector3(0, 1, 0), name="from_file")
    world.insert_model(load_model(corpus / "wood_cube_10cm"), name="from_object")
    world.insert_model("model://wood_cube_10cm", Pose(Vector3(2, 0, 0), Quaternion()))
    assert world.model_names() == ["ground_plane", "from_file", "from_object", "wood_cube_10cm"]
    assert world.link_pose("wood_cube_10cm", "link").position.x == pytest.approx(2.0)


def test_gazebo_model_path_environment_variable(
    corpus: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("GAZEBO_MODEL_PATH", str(corpus))
    world = World()
    assert world.insert_model("model://cricket_ball") == "cricket_ball"


def test_delete_keeps_the_others_bitwise() -> None:
    world = moving_world()
    world.insert_model(TUTORIAL_SPHERE)
    world.run_for(0.1)
    before = world.data.joint("ball::link::__free__").qpos.copy()
    velocity = world.data.joint("ball::link::__free__").qvel.copy()
    world.delete_model("sphere")
    assert "sphere" not in world.model_names()
    np.testing.assert_array_equal(world.data.joint("ball::link::__free__").qpos, before)
    np.testing.assert_array_equal(world.data.joint("ball::link::__free__").qvel, velocity)
    world.insert_model(TUTORIAL_SPHERE)  # the name is free again
    assert "sphere" in world.model_names()


@pytest.mark.parametrize(
    ("source", "error", "message"),
    [
        ("<sdf version='1.6'><model name='x'><link name='l'>", SDFError, "malformed XML"),
        (
            "<sdf version='1.6'><model name='x'><link name='l'><collision name='c'><geometry>"
            "<sphere><radius>abc</radius></sphere></geometry></collision></link></model></sdf>",
            SDFError,
            "invalid value 'abc'",
        ),
        (
            "<sdf version='1.6'><model name='x'><link name='l'><collision name='c'><geometry>"
            "<mesh><uri>missing.stl</uri></mesh></geometry></collision></link></model></sdf>",
            SDFError,
            "missing.stl",
        ),
        (
            "<sdf version='1.6'><model name='x'><link name='a'/><joint name='j' type='revolute'>"
            "<parent>a</parent><child>nope</child></joint></model></sdf>",
            SDFError,
            "child 'nope' names no link, frame or model",
        ),
        ("model://no_such_model", SDFError, "not found on the model path"),
        (TUTORIAL_SPHERE.replace("'sphere'", "'ball'"), SimulationError, "already in the world"),
    ],
)
def test_bad_insert_leaves_the_world_unchanged(source: str, error: type, message: str) -> None:
    world = moving_world()
    qpos, qvel, t = state(world)
    names, nbody = world.model_names(), world.model.nbody
    with pytest.raises(error, match=message):
        world.insert_model(source)
    assert world.model_names() == names and world.model.nbody == nbody
    np.testing.assert_array_equal(world.data.qpos, qpos)
    np.testing.assert_array_equal(world.data.qvel, qvel)
    assert world.time == t
    world.insert_model(TUTORIAL_SPHERE)  # the world still works
    world.run_for(0.1)


def test_a_model_that_fails_to_compile_is_rolled_back() -> None:
    world = moving_world()
    nbody = world.model.nbody
    massless = """<sdf version="1.6"><model name="m"><link name="a"><inertial><mass>1e-12</mass>
      <inertia><ixx>1e-12</ixx><iyy>1e-12</iyy><izz>1e-12</izz></inertia></inertial></link>
      <link name="b"><inertial><mass>0</mass></inertial></link></model></sdf>"""
    with pytest.raises(SDFError, match="mass must be positive"):
        world.insert_model(massless)
    assert world.model.nbody == nbody and len(world.spec.bodies) == nbody


def test_unknown_names_give_clear_errors() -> None:
    world = World()
    with pytest.raises(SimulationError, match=r"no model named 'x'.*ground_plane"):
        world.delete_model("x")
    with pytest.raises(SimulationError, match="has no link 'nope'"):
        world.link_pose("ground_plane", "nope")
    with pytest.raises(SimulationError, match="timestep must be positive"):
        World(timestep=-1)


def test_pause_stops_run_for_but_not_step() -> None:
    world = moving_world()
    t = world.time
    world.pause()
    assert world.run_for(1.0) == 0 and world.time == t
    world.step(10)
    assert world.time == pytest.approx(t + 10 * world.timestep)
    world.resume()
    assert world.run_for(0.1) == 100


def test_reset_variants() -> None:
    world = moving_world()
    start = world.model.qpos0.copy()
    world.reset(time=True, models=False)
    assert world.time == 0.0 and not np.array_equal(world.data.qpos, start)
    world.run_for(0.2)
    world.reset(time=False, models=True)
    assert world.time == pytest.approx(0.2)
    np.testing.assert_array_equal(world.data.qpos, start)
    assert not world.data.qvel.any()
    world.run_for(0.2)
    world.reset()
    assert world.time == 0.0
    np.testing.assert_array_equal(world.data.qpos, start)


def test_callbacks_run_on_simulated_time() -> None:
    world = World()
    times: list[float] = []
    remove = world.add_callback(lambda w: times.append(w.time), period=0.125)
    world.run_for(1.0)
    assert times == pytest.approx([0.125 * k for k in range(1, 9)], abs=1e-9)
    remove()
    world.run_for(1.0)
    assert len(times) == 8


def test_realtime_follows_the_wall_clock() -> None:
    world = World()
    start = time.perf_counter()
    world.run_for(0.3, realtime=True)
    assert time.perf_counter() - start == pytest.approx(0.3, abs=0.1)


def test_queries_do_not_change_the_trajectory() -> None:
    quiet, busy = moving_world(), moving_world()
    for _ in range(200):
        quiet.step(1)
        busy.step(1)
        busy.link_pose("ball", "link")
        busy.contacts()
    np.testing.assert_array_equal(quiet.data.qpos, busy.data.qpos)
    np.testing.assert_array_equal(quiet.data.qvel, busy.data.qvel)


def test_same_world_twice_gives_bitwise_identical_trajectories(corpus: Path) -> None:
    runs = []
    for _ in range(2):
        world = World(corpus / "worlds" / "mud.world", model_path=[corpus])
        world.run_for(1.0)
        runs.append(world.data.qpos.copy())
    np.testing.assert_array_equal(runs[0], runs[1])


def test_contacts_report_models_links_and_forces() -> None:
    world = World()
    world.insert_model(TUTORIAL_SPHERE)
    world.run_for(0.5)
    contacts = world.contacts("sphere")
    assert contacts
    total = sum(c.normal_force for c in contacts)
    assert total == pytest.approx(9.8 * 1.0, rel=0.01)  # the 1 kg default mass rests on the ground
    assert {(c.model1, c.model2) for c in contacts} == {("ground_plane", "sphere")}
    assert contacts[0].collision2 == "collision"


def test_divergence_is_detected_reported_and_only_the_culprit_reset() -> None:
    world = moving_world()
    world.insert_model(TUTORIAL_SPHERE)
    world.data.joint("sphere::link::__free__").qvel[:] = np.nan
    ball_before = world.data.joint("ball::link::__free__").qpos.copy()
    with pytest.warns(InstabilityWarning, match="diverged.*sphere"):
        world.step(1)
    assert not world.stable and world.instabilities[0].models == ("sphere",)
    assert np.isfinite(world.data.qpos).all()
    np.testing.assert_allclose(world.link_pose("sphere", "link").position, [1, 0, 0.5], atol=1e-6)
    assert not np.array_equal(world.data.joint("ball::link::__free__").qpos, ball_before)
    summary = {row.name: row.stable for row in world.summary()}
    assert summary == {"ground_plane": True, "ball": True, "sphere": False}


def test_world_snapshot_is_sdf_with_current_poses() -> None:
    world = moving_world()
    snapshot = world.to_sdf()
    ball = snapshot.model("ball")
    assert ball.pose.x == pytest.approx(world.model_pose("ball").position.x)
    rebuilt = World(snapshot)
    assert rebuilt.model_names() == world.model_names()


def test_initial_position_sets_the_joint_state() -> None:
    world = World()
    world.insert_model(
        """<sdf version="1.6"><model name="p"><link name="a"><pose>0 0 1 0 0 0</pose></link>
        <joint name="j" type="revolute"><parent>world</parent><child>a</child>
        <axis><xyz>1 0 0</xyz><initial_position>0.3</initial_position></axis></joint>
        </model></sdf>"""
    )
    assert world.joint_position("p", "j")[0] == pytest.approx(0.3)
    world.run_for(0.1)
    world.reset()
    assert world.joint_position("p", "j")[0] == pytest.approx(0.3)


def test_no_warnings_for_a_clean_model() -> None:
    world = World()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        world.insert_model(TUTORIAL_SPHERE)
        world.run_for(0.5)


def test_pose_queries_match_a_full_forward() -> None:
    world = moving_world()
    world.step(7)
    pose = world.model_pose("ball")  # body poses only (mj_kinematics)
    world.forward()
    np.testing.assert_array_equal(list(pose.position), world.data.xpos[-1])


def test_a_fork_runs_the_same_trajectory_and_leaves_the_original_alone() -> None:
    world = moving_world()
    before = state(world)
    fork = world.fork()
    times: list[float] = []
    world.add_callback(lambda w: times.append(w.time), period=0.1)
    fork.run_for(0.5)
    assert state(world)[0].tolist() == before[0].tolist() and world.time == before[2]
    assert fork.time == pytest.approx(before[2] + 0.5)
    world.run_for(0.5)
    np.testing.assert_array_equal(fork.data.qpos, world.data.qpos)
    np.testing.assert_array_equal(fork.data.qvel, world.data.qvel)
    assert len(times) == 5  # the original's callback did not run in the fork
    fork.model.opt.gravity[:] = 0.0  # the compiled model is the fork's own
    assert world.model.opt.gravity[2] == pytest.approx(-9.8)


def test_models_inserted_into_a_fork_are_not_in_the_original() -> None:
    world = moving_world()
    fork = world.fork()
    fork.insert_model(TUTORIAL_SPHERE)
    assert fork.model_names() == ["ground_plane", "ball", "sphere"]
    assert world.model_names() == ["ground_plane", "ball"]
    world.insert_model(TUTORIAL_SPHERE, Vector3(0, 3, 0))  # the original's spec lacks it too
    assert world.model_pose("sphere").position.y == pytest.approx(3.0)


def test_fork_of_an_unknown_model_plugin_is_an_error() -> None:
    with pytest.raises(SimulationError, match="fork: no model named 'nobody'"):
        World().fork(plugins={"nobody": []})


def test_callbacks_run_on_their_step_however_the_steps_are_chunked() -> None:
    """The clock's rounding drifts over a long run; a callback must still run at the step it
    is due (not one late), and another callback (another chunking) must not move it."""
    dt = 0.005

    def ticks(*, extra: bool) -> list[int]:
        world = World(timestep=dt)
        steps: list[int] = []
        world.add_callback(lambda w: steps.append(round(w.time / dt)), 0.125)
        if extra:
            world.add_callback(lambda w: None, 0.07)
        for _ in range(600):  # 120 s: the drift passes 1e-9 of a step after about 85 s
            world.run_for(0.2)
        return steps

    alone = ticks(extra=False)
    assert alone == [25 * (k + 1) for k in range(960)]
    assert ticks(extra=True) == alone


def test_many_callbacks_run_at_their_steps_in_their_order_as_one_pass_over_all_would() -> None:
    """The step loop keeps its callbacks in a heap; what runs, at which step and in which
    order, must be what a pass over all of them in registration order at every step gives
    (the schedule before the heap), also when a callback removes or adds another."""
    dt, steps = 0.003, 1500
    periods = [0.125, 0.125, 0.2, 0.05, 0.125, 0.07, 0.125, 0.33, 0.125, 0.011]

    def scheduled(world: World) -> list[tuple[int, str]]:
        log: list[tuple[int, str]] = []
        removers: dict[str, Callable[[], None]] = {}

        def callback(name: str) -> Callable[[World], None]:
            def run(w: World) -> None:
                log.append((round(w.time / dt), name))
                if name == "c3" and "c8" in removers and len(log) > 200:
                    removers.pop("c8")()  # c3 removes c8 once
                if name == "c5" and "late" not in removers and len(log) > 300:
                    removers["late"] = w.add_callback(callback("late"), 0.125)

            return run

        for i, period in enumerate(periods):
            removers[f"c{i}"] = world.add_callback(callback(f"c{i}"), period)
            world.step(7 * i + 1)  # every callback its own phase
        world.run_for(steps * dt)
        return log

    def reference() -> list[tuple[int, str]]:
        """The same schedule on a bare clock: at every step, every callback, in order."""
        time, log, k = 0.0, [], 0
        entries: list[list] = []  # [name, period, next_time]
        added = 0

        def due_pass(now: float) -> None:
            for entry in list(entries):
                name, period, next_time = entry
                if next_time <= now:
                    entry[2] = next_time + period * max(
                        1, math.floor((now - next_time) / period) + 1
                    )
                    log.append((k, name))
                    if name == "c3" and any(e[0] == "c8" for e in entries) and len(log) > 200:
                        entries.remove(next(e for e in entries if e[0] == "c8"))
                    if name == "c5" and not late_added and len(log) > 300:
                        late_added.append(True)
                        entries.append(["late", 0.125, time + 0.125])

        late_added: list[bool] = []
        total = sum(7 * i + 1 for i in range(len(periods))) + steps
        for k in range(1, total + 1):
            if added < len(periods) and k - 1 == sum(7 * i + 1 for i in range(added)):
                entries.append([f"c{added}", periods[added], time + periods[added]])
                added += 1
            time += dt
            due_pass(time + 0.5 * dt)
        return log

    expected = reference()
    assert len(expected) > 800 and {name for _, name in expected} >= {"c8", "late"}
    assert scheduled(World(timestep=dt)) == expected
