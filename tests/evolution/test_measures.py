"""Behavioural measures on synthetic trajectories with hand-computed values."""

from __future__ import annotations

import math

import pytest

from pyrevolve.evolution import BehaviouralMeasurements, measures
from pyrevolve.SDF.math import Pose, Vector3


def test_straight_line(paths):
    rm = paths.straight_line()  # 0.1 m/s for 2 s along (0.6, 0.8)
    assert measures.velocity(rm) == pytest.approx(0.1)
    vec, dt = measures.displacement(rm)
    assert tuple(vec) == pytest.approx((0.12, 0.16, 0.0))
    assert dt == pytest.approx(2.0)
    assert measures.displacement_vanilla(rm) == pytest.approx(0.2)
    assert measures.path_length(rm) == pytest.approx(0.2)
    assert measures.displacement_velocity(rm) == pytest.approx(0.1)
    assert measures.displacement_velocity_hill(rm) == pytest.approx(0.08)  # dy/dt


def test_displacement_includes_height_but_distances_do_not(make_rm):
    rm = make_rm()
    rm.update(0.0, Pose.from_xyz_rpy(0.0, 0.0, 0.0))
    rm.update(1.0, Pose.from_xyz_rpy(0.0, 0.0, 2.0))  # straight up
    assert measures.displacement(rm)[0] == Vector3(0.0, 0.0, 2.0)
    assert measures.displacement_vanilla(rm) == 0.0
    assert measures.velocity(rm) == 0.0


def test_quarter_circle(paths):
    rm = paths.circle(radius=1.0, fraction=0.25, n=90)
    step = 2 * math.sin(math.radians(1.0) / 2)  # chord of one 1° step
    assert measures.path_length(rm) == pytest.approx(90 * step)
    assert measures.path_length(rm) == pytest.approx(2 * math.pi * 0.25, rel=1e-4)
    vec, dt = measures.displacement(rm)
    assert tuple(vec) == pytest.approx((-1.0, 1.0, 0.0))
    assert dt == 90.0
    assert measures.displacement_vanilla(rm) == pytest.approx(math.sqrt(2))  # the chord
    assert measures.velocity(rm) == pytest.approx(90 * step / 90)
    assert measures.displacement_velocity(rm) == pytest.approx(math.sqrt(2) / 90)
    assert measures.head_balance(rm) == pytest.approx(1.0)


def test_standing_robot(paths):
    rm = paths.standing()
    assert measures.velocity(rm) == 0.0
    assert measures.displacement(rm) == (Vector3(), pytest.approx(4.0))
    assert measures.displacement_vanilla(rm) == 0.0
    assert measures.path_length(rm) == 0.0
    assert measures.displacement_velocity(rm) == 0.0
    assert measures.displacement_velocity_hill(rm) == 0.0
    assert measures.head_balance(rm) == pytest.approx(1.0)


def test_head_balance_of_a_tilted_core(make_rm):
    rm = make_rm()
    rm.update(0.2, Pose.from_xyz_rpy(roll=math.radians(18)))
    rm.update(0.4, Pose.from_xyz_rpy(roll=math.radians(-18), pitch=math.radians(36)))
    # (18 + 18 + 36)° over 2 samples · 360°
    assert measures.head_balance(rm) == pytest.approx(1 - 72 / 720)


def test_empty_and_single_sample_windows(make_rm):
    rm = make_rm()
    assert measures.velocity(rm) == 0.0
    assert measures.displacement(rm) == (Vector3(), 0.0)
    assert measures.displacement_vanilla(rm) == 0.0
    assert measures.path_length(rm) == 0.0
    assert measures.displacement_velocity(rm) == 0.0
    assert measures.displacement_velocity_hill(rm) == 0.0
    assert measures.head_balance(rm) is None
    rm.update(1.0, Pose.from_xyz_rpy(0.5, 0.0, 0.0))  # one sample: one step, no span
    assert measures.velocity(rm) == pytest.approx(0.5)
    assert measures.displacement(rm) == (Vector3(), 0.0)
    assert measures.displacement_velocity(rm) == 0.0
    assert measures.head_balance(rm) == 1.0


def test_contacts_per_module(make_rm, fake_robot):
    bot = fake_robot(size=3, absolute_size=8)
    rm = make_rm(bot=bot)
    for n in (4, 4, 2, 6):
        rm.update_contacts(None, n)
    assert measures.contacts(rm, bot) == pytest.approx(16 / 8)
    assert measures.contacts(rm) == pytest.approx(16 / 8)  # the manager's robot


def test_contacts_fall_back_to_size_without_measurements(make_rm, fake_robot):
    bot = fake_robot(size=4, absolute_size=None)
    rm = make_rm(bot=bot)
    rm.update_contacts(None, 6)
    assert measures.contacts(rm, bot) == pytest.approx(6 / 4)


def test_behavioural_measurements_record(make_rm, robot, paths):
    rm = paths.straight_line()
    rm.update_contacts(None, 10)
    b = BehaviouralMeasurements(rm, robot)
    assert b.velocity == pytest.approx(0.1)
    assert tuple(b.displacement[0]) == pytest.approx((0.12, 0.16, 0.0))
    assert b.displacement[1] == pytest.approx(2.0)
    assert b.displacement_velocity == pytest.approx(0.1)
    assert b.displacement_velocity_hill == pytest.approx(0.08)
    assert b.head_balance == pytest.approx(1.0)
    assert b.contacts == pytest.approx(10 / 5)
    assert [k for k, _ in b.items()] == [
        "velocity",
        "displacement_velocity",
        "displacement_velocity_hill",
        "head_balance",
        "contacts",
    ]


def test_behavioural_measurements_average(make_rm, robot, paths):
    fast = BehaviouralMeasurements(paths.straight_line(speed=0.3), robot)
    slow = BehaviouralMeasurements(paths.straight_line(speed=0.1), robot)
    mean = (BehaviouralMeasurements.zero() + fast + slow) / 2
    assert mean.velocity == pytest.approx(0.2)
    assert mean.displacement_velocity == pytest.approx(0.2)
    assert mean.displacement_velocity_hill == pytest.approx(0.16)
    assert mean.head_balance == pytest.approx(1.0)
    assert mean.contacts == 0.0
    assert tuple(mean.displacement[0]) == pytest.approx((0.24, 0.32, 0.0))
    assert mean.displacement[1] == pytest.approx(2.0)


def test_behavioural_measurements_missing_values_stay_missing(make_rm, robot, paths):
    empty = BehaviouralMeasurements(make_rm(), robot)
    assert empty.head_balance is None
    walked = BehaviouralMeasurements(paths.straight_line(), robot)
    total = empty + walked
    assert total.head_balance is None
    assert total.velocity == pytest.approx(0.1)
    assert (total / 2).head_balance is None
    blank = BehaviouralMeasurements()
    assert all(v is None for _, v in blank.items()) and blank.displacement is None


def test_behavioural_measurements_dict_round_trip(make_rm, robot, paths):
    b = BehaviouralMeasurements(paths.circle(), robot)
    d = b.to_dict()
    assert set(d) == {
        "velocity",
        "displacement",
        "displacement_velocity",
        "displacement_velocity_hill",
        "head_balance",
        "contacts",
    }
    assert set(d["displacement"]) == {"x", "y", "z", "t"}
    again = BehaviouralMeasurements.from_dict(d)
    assert again == b
    assert again.displacement == b.displacement
    assert BehaviouralMeasurements.from_dict(BehaviouralMeasurements().to_dict()) == (
        BehaviouralMeasurements()
    )


def test_behavioural_measurements_reject_other_operands(make_rm, robot):
    b = BehaviouralMeasurements(make_rm(), robot)
    with pytest.raises(TypeError):
        b + 1
    with pytest.raises(TypeError):
        b / "2"
