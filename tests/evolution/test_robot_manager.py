"""RobotManager: the sample window, its running sums, warm-up and the robot's age."""

from __future__ import annotations

import json
import math
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from pyrevolve.evolution import RobotManager, fitness, measures
from pyrevolve.SDF.math import Pose, Quaternion, Vector3


def test_defaults_without_conf(robot):
    rm = RobotManager(None, robot, Vector3(1, 2, 3), 0.5)
    assert (rm.evaluation_time, rm.pose_update_frequency, rm.warmup_time) == (30.0, 5.0, 0.0)
    assert rm.speed_window == 150
    assert all(
        d.maxlen == 150
        for d in (rm._ds, rm._dt, rm._positions, rm._orientations, rm._orientation_vecs,
                  rm._contacts, rm._seconds, rm._times)
    )  # fmt: skip
    assert rm.name == "robot-1"
    assert rm.size == 5
    assert rm.dead is False
    assert rm.starting_position == rm.last_position == Vector3(1, 2, 3)
    assert rm.starting_time == rm.last_update == 0.5
    assert rm.age() == 0.0
    assert (rm._dist, rm._time) == (0.0, 0.0)


def test_partial_conf_uses_defaults_for_missing_fields(robot):
    rm = RobotManager(SimpleNamespace(evaluation_time=2), robot, Vector3(), 0.0)
    assert rm.speed_window == 10  # 2 s × 5 Hz
    assert rm.warmup_time == 0.0


def test_window_size_survives_float_rounding(robot):
    conf = SimpleNamespace(evaluation_time=2.3, pose_update_frequency=10)  # 22.999999999999996
    assert RobotManager(conf, robot, Vector3(), 0.0).speed_window == 23


def test_name_is_str_of_id(fake_robot):
    rm = RobotManager(None, fake_robot(id=42), Vector3(), 0.0)
    assert rm.name == "42"


def test_straight_line_steps(make_rm):
    rm = make_rm(pose_update_frequency=4)
    for k in range(1, 9):  # 0.1 m/s along (0.6, 0.8), sampled every 0.25 s
        t = 0.25 * k
        rm.update(t, Pose.from_xyz_rpy(0.06 * t, 0.08 * t, 0.05))
    assert list(rm._ds) == pytest.approx([0.025] * 8)
    assert list(rm._dt) == pytest.approx([0.25] * 8)
    assert rm._dist == pytest.approx(0.2)
    assert rm._time == pytest.approx(2.0)
    assert rm._times[0] == 0.25 and rm._times[-1] == 2.0
    assert rm._positions[-1] == Vector3(0.12, 0.16, 0.05)
    assert rm.last_position == rm._positions[-1]
    assert rm.age() == 2.0
    assert list(rm._seconds) == [0, 0, 0, 1, 1, 1, 1, 2]


def test_step_distance_ignores_height(make_rm):
    rm = make_rm()
    rm.update(1.0, Pose.from_xyz_rpy(3.0, 4.0, 10.0))
    assert rm._ds[0] == pytest.approx(5.0)


def test_orientations_and_forward_vectors(make_rm):
    rm = make_rm()
    rm.update(0.2, Pose.from_xyz_rpy(yaw=math.pi / 2))
    rm.update(0.4, Pose.from_xyz_rpy(roll=0.1, pitch=0.2, yaw=-0.3))
    assert isinstance(rm._orientations[0], np.ndarray)
    assert rm._orientations[0] == pytest.approx([0.0, 0.0, math.pi / 2])
    assert rm._orientations[1] == pytest.approx([0.1, 0.2, -0.3])
    x_axis = rm._orientation_vecs[0]
    assert tuple(x_axis) == pytest.approx((0.0, 1.0, 0.0), abs=1e-12)
    # pitch 0.2 tips the +x axis down by 0.2 rad, yaw −0.3 turns it clockwise
    c = math.cos(0.2)
    assert tuple(rm._orientation_vecs[1]) == pytest.approx(
        (c * math.cos(-0.3), c * math.sin(-0.3), -math.sin(0.2))
    )


def test_full_window_drops_the_oldest_step(make_rm):
    """The running sums must equal the sums over the steps still in the window.

    Revolve subtracts the newest step instead (``_ds[-1]``): on these samples its ``_dist``
    would be 2.8 − (0.4 + 0.5 + 0.6) = 1.3 instead of 2.2, and its ``_time`` 4.0 − 1.75 = 2.25
    instead of 2.5.
    """
    rm = make_rm(evaluation_time=2, pose_update_frequency=2)  # a 4-sample window
    assert rm.speed_window == 4
    times = [0.5, 1.0, 1.5, 2.5, 3.0, 3.25, 4.0]
    xs = [0.1, 0.3, 0.6, 1.0, 1.5, 2.1, 2.8]  # steps 0.1 … 0.7
    revolve_dist = revolve_time = 0.0
    revolve_ds: list[float] = []
    revolve_dt: list[float] = []
    prev_t, prev_x = 0.0, 0.0
    for t, x in zip(times, xs, strict=True):
        rm.update(t, Pose.from_xyz_rpy(x, 0.0, 0.0))
        # Revolve's bookkeeping, for contrast
        ds, dt = x - prev_x, t - prev_t
        revolve_dist += ds
        revolve_time += dt
        if len(revolve_ds) >= 4:
            revolve_dist -= revolve_ds[-1]
            revolve_time -= revolve_dt[-1]
        revolve_ds = [*revolve_ds, ds][-4:]
        revolve_dt = [*revolve_dt, dt][-4:]
        prev_t, prev_x = t, x
        assert rm._dist == pytest.approx(sum(rm._ds))
        assert rm._time == pytest.approx(sum(rm._dt))

    assert list(rm._ds) == pytest.approx([0.4, 0.5, 0.6, 0.7])
    assert list(rm._dt) == pytest.approx([1.0, 0.5, 0.25, 0.75])
    assert list(rm._times) == [2.5, 3.0, 3.25, 4.0]
    assert rm._dist == pytest.approx(2.2)
    assert rm._time == pytest.approx(2.5)
    assert len(rm._positions) == len(rm._orientations) == len(rm._orientation_vecs) == 4
    assert rm._positions[0] == Vector3(1.0, 0.0, 0.0)
    # Revolve's sums do not describe the window
    assert revolve_dist == pytest.approx(1.3)
    assert revolve_time == pytest.approx(2.25)
    assert rm._dist != pytest.approx(revolve_dist)


def test_running_sums_stay_exact_over_a_long_random_walk(make_rm):
    rng = np.random.default_rng(1)
    rm = make_rm(evaluation_time=3, pose_update_frequency=5)
    t, x, y = 0.0, 0.0, 0.0
    for _ in range(2000):
        t += rng.uniform(0.05, 0.4)
        x += rng.normal(0, 0.05)
        y += rng.normal(0, 0.05)
        rm.update(t, Pose.from_xyz_rpy(x, y, 0.0))
    assert len(rm._ds) == 15
    assert rm._dist == pytest.approx(math.fsum(rm._ds), abs=1e-9)
    assert rm._time == pytest.approx(math.fsum(rm._dt), abs=1e-9)


def test_warm_up_samples_are_ignored(make_rm):
    rm = make_rm(evaluation_time=4, pose_update_frequency=4, warmup_time=1.0)
    for k in range(1, 13):  # t = 0.25 … 3.0, moving 0.1 m/s along x
        t = 0.25 * k
        rm.update(t, Pose.from_xyz_rpy(0.1 * t, 0.0, 0.0))
        if t < 1.0:
            assert not rm._positions
            assert rm.last_update == t  # the position is still tracked
            assert rm.age() == t
    assert rm._times[0] == 1.0  # the first sample at the end of the warm-up …
    assert rm._ds[0] == 0.0 and rm._dt[0] == 0.0  # … is the window's anchor, no step
    assert all(t >= 1.0 for t in rm._times)
    assert len(rm._positions) == 9
    assert rm._positions[0] == Vector3(0.1, 0.0, 0.0)
    assert rm._dist == pytest.approx(0.2)  # from t = 1 to t = 3: no warm-up motion
    assert rm._time == pytest.approx(2.0)


def test_warm_up_tolerates_float_time(make_rm):
    rm = make_rm(warmup_time=1.0)
    t = 0.0
    for _ in range(500):  # 500 MuJoCo steps of 2 ms: t ends at 0.9999999999999...
        t += 0.002
    assert t != 1.0
    rm.update(t, Pose())
    assert len(rm._positions) == 1


def test_update_state_uses_state_pose_and_logs_poses(make_rm):
    rm = make_rm(battery_level=3.5)
    rows: list[list] = []
    writer = SimpleNamespace(writerow=rows.append)
    state = SimpleNamespace(pose=Pose.from_xyz_rpy(1.0, 2.0, 0.5))
    rm.update_state(object(), 1.25, state, writer)
    rm.update_state(None, 2.0, SimpleNamespace(pose=Pose.from_xyz_rpy(1.0, 3.0, 0.5)))
    assert rows == [["robot-1", 1, 250_000_000, 1.0, 2.0, 0.5, 3.5]]
    assert list(rm._positions) == [Vector3(1.0, 2.0, 0.5), Vector3(1.0, 3.0, 0.5)]


def test_poses_are_logged_during_warm_up(make_rm):
    rm = make_rm(warmup_time=5.0)
    rows: list[list] = []
    rm.update(0.5, Pose(), SimpleNamespace(writerow=rows.append))
    assert len(rows) == 1 and not rm._positions


def test_manager_without_start_time_starts_at_first_sample(robot):
    rm = RobotManager(None, robot, Vector3(), None)
    assert rm.age() == 0.0
    rm.update(3.0, Pose.from_xyz_rpy(1.0, 0.0, 0.0))
    rm.update(4.0, Pose.from_xyz_rpy(2.0, 0.0, 0.0))
    assert rm.starting_time == 3.0
    assert rm.age() == 1.0
    assert list(rm._ds) == [0.0, 1.0]


@pytest.mark.parametrize(
    ("report", "count"),
    [(3, 3), (np.int64(2), 2), ([(0, 0, 0)] * 4, 4), ((), 0),
     (SimpleNamespace(position=[1, 2]), 2)],
)  # fmt: skip
def test_update_contacts_counts(make_rm, report, count):
    rm = make_rm()
    rm.update_contacts(None, report)
    assert list(rm._contacts) == [count]


def test_update_contacts_rejects_unknown_report(make_rm):
    with pytest.raises(TypeError, match="cannot count contacts"):
        make_rm().update_contacts(None, 2.5)


def test_age_evaluated_and_charge(make_rm):
    rm = make_rm(evaluation_time=4, pose_update_frequency=4, warmup_time=1.0, t0=10.0,
                 battery_level=100.0)  # fmt: skip
    rm.update(12.0, Pose())
    assert rm.age() == 2.0
    assert not rm.is_evaluated()
    assert rm.charge() == pytest.approx(100.0 - 2.0 * 5)
    assert rm.inverse_charge() == pytest.approx(100.0 - 2.0 / 5)
    rm.update(15.0, Pose())
    assert rm.is_evaluated()  # age 5 = warm-up 1 + evaluation 4


def test_old_revolve_fitness_is_online_old_revolve(make_rm):
    rm = make_rm(evaluation_time=4, pose_update_frequency=4)
    for k in range(1, 9):
        rm.update(0.25 * k, Pose.from_xyz_rpy(0.025 * k, 0.0, 0.0))
    assert rm.old_revolve_fitness() == fitness.online_old_revolve(rm) == pytest.approx(0.6)


def test_repr(make_rm):
    assert "robot-1" in repr(make_rm())


def test_contacts_are_recorded_with_the_pose_samples(make_rm):
    rm = make_rm(evaluation_time=1.0, warmup_time=0.4)  # a window of 5 samples
    for k in range(1, 11):
        rm.update(0.2 * k, Pose(), contacts=k)
    # the warm-up's samples (0.2 s) are dropped with their contacts; the window keeps the last 5
    assert list(rm._contacts) == [6, 7, 8, 9, 10]
    assert len(rm._contacts) == len(rm._positions)
    rm.update(2.2, Pose())  # a sample without a report records no contacts
    assert list(rm._contacts)[-1] == 10 and len(rm._positions) == 5


def test_update_state_records_the_states_contacts(make_rm):
    rm = make_rm()
    rm.update_state(None, 0.2, SimpleNamespace(pose=Pose(), contacts=3))
    rm.update_state(None, 0.4, SimpleNamespace(pose=Pose(), contacts=None))
    rm.update_state(None, 0.6, SimpleNamespace(pose=Pose()))  # a state without the field
    assert list(rm._contacts) == [3]
    assert len(rm._positions) == 3


# --- the 2016 online window, against Revolve's own class ----------------------------------

GOLDEN_WINDOW = json.loads(
    (Path(__file__).resolve().parents[1] / "data/revolve_online/speed_window.json").read_text()
)


@pytest.mark.parametrize("case", GOLDEN_WINDOW["cases"], ids=lambda c: c["name"])
def test_the_revolve_2016_window_is_revolves_sample_by_sample(robot, case) -> None:
    """Generated by tools/revolve_golden/generate_speed_window.py from ElteHupkes/revolve's
    robot.py: velocity (its running sums that subtract the newest step), the straight-line
    speed (measured from the drop point until the window is full) and the age."""
    conf = SimpleNamespace(
        evaluation_time=case["speed_window"] / 5.0,
        pose_update_frequency=5.0,
        warmup_time=case["warmup_time"],
    )
    x, y, z, t0 = case["insertion"]
    manager = RobotManager(conf, robot, Vector3(x, y, z), t0, window="revolve_2016")
    assert manager.speed_window == case["speed_window"]
    for time, px, py, speed, straight, age in case["samples"]:
        manager.update(time, Pose(Vector3(px, py, 0.05)))
        assert measures.velocity(manager) == pytest.approx(speed, rel=1e-12, abs=1e-15)
        assert measures.displacement_velocity(manager) == pytest.approx(
            straight, rel=1e-12, abs=1e-15
        )
        assert manager.age() == pytest.approx(age, rel=1e-12)


def test_the_exact_window_differs_from_revolves_once_full(robot) -> None:
    (case,) = [c for c in GOLDEN_WINDOW["cases"] if c["name"] == "thesis"]
    conf = SimpleNamespace(evaluation_time=12.0, pose_update_frequency=5.0, warmup_time=3.0)
    x, y, z, t0 = case["insertion"]
    manager = RobotManager(conf, robot, Vector3(x, y, z), t0)
    for time, px, py, *_ in case["samples"]:
        manager.update(time, Pose(Vector3(px, py, 0.05)))
    *_, speed, _straight, _age = case["samples"][-1]
    assert manager._dist == pytest.approx(sum(manager._ds))  # the window's own steps
    assert abs(measures.velocity(manager) - speed) > 1e-4  # Revolve's sums drifted away
    with pytest.raises(ValueError, match="window must be one of exact, revolve_2016"):
        RobotManager(conf, robot, Vector3(), 0.0, window="revolve")


def test_a_manager_pickled_with_its_orientations_worked_out_loads_and_goes_on(make_rm):
    """Snapshots written before orientations were worked out on demand still load."""
    from collections import deque

    rm = make_rm()
    rm.update(0.0, Pose(Vector3(0, 0, 0), Quaternion.from_rpy(0.1, 0.2, 0.3)))
    rm.update(0.2, Pose(Vector3(0.1, 0, 0), Quaternion.from_rpy(0.1, 0.2, 0.4)))
    expected = [list(o) for o in rm._orientations] + [[0.0, 0.0, 0.5]]
    state = dict(rm.__dict__)
    state["_orientations"] = deque(rm._orientations, maxlen=rm.speed_window)
    state["_orientation_vecs"] = deque(rm._orientation_vecs, maxlen=rm.speed_window)
    for key in ("_rotations", "_rpy", "_vecs", "_unread_rpy", "_unread_vecs"):
        del state[key]
    loaded = type(rm).__new__(type(rm))
    loaded.__setstate__(state)  # what unpickling such a manager does
    loaded.update(0.4, Pose(Vector3(0.2, 0, 0), Quaternion.from_rpy(0.0, 0.0, 0.5)))
    np.testing.assert_allclose(np.array(list(loaded._orientations)), np.array(expected))
    assert len(loaded._orientation_vecs) == len(expected)
