"""RobotManager's online-evolution side (Revolve's tol robot manager): its charge, age and
evaluation, its distance to a point, and scheme B's mate choice on hand-placed robots."""

from __future__ import annotations

import math
from types import SimpleNamespace
from typing import Any

import pytest

from pyrevolve.evolution import RobotManager, fitness
from pyrevolve.online import rules
from pyrevolve.SDF.math import Pose, Vector3

DT = 0.25  # s between samples: a power of two, so every time below is exact


def walker(
    fake_robot: Any,
    name: str,
    *,
    speed: float,
    y: float = 0.0,
    until: float = 4.0,
    size: int = 5,
    battery: float = 0.0,
    **conf: Any,
) -> RobotManager:
    """A robot dropped at (0, y) at t = 0 that walks along +x at ``speed``, sampled every
    `DT` s until ``until``."""
    settings = SimpleNamespace(evaluation_time=4.0, pose_update_frequency=1 / DT, **conf)
    rm = RobotManager(
        settings, fake_robot(id=name, size=size), Vector3(0, y, 0.05), 0.0, battery_level=battery
    )
    for k in range(1, int(until / DT) + 1):
        t = k * DT
        rm.update(t, Pose.from_xyz_rpy(speed * t, y, 0.05))
    return rm


def test_charge_age_and_evaluation_follow_the_robots_life(fake_robot: Any) -> None:
    # 5 parts, 100 units of charge, 1 s of warm-up + 4 s of evaluation
    rm = walker(fake_robot, "a", speed=0.1, until=3.0, battery=100.0, warmup_time=1.0)
    assert rm.age() == 3.0
    assert rm.charge() == 100.0 - 3.0 * 5  # 85: one unit per part per second
    assert rm.inverse_charge() == pytest.approx(100.0 - 3.0 / 5)  # 99.4
    assert not rm.is_evaluated()  # 3 s < 1 + 4 s
    for k in range(13, 21):  # on to t = 5 s
        rm.update(k * DT, Pose.from_xyz_rpy(0.1 * k * DT, 0.0, 0.05))
    assert rm.age() == 5.0 and rm.is_evaluated()
    assert rm.charge() == 75.0 and rm.inverse_charge() == pytest.approx(99.0)
    # a larger robot drains faster, and the inverse charge the other way round
    big = walker(fake_robot, "b", speed=0.1, until=3.0, size=20, battery=100.0)
    assert big.charge() == 40.0 and big.inverse_charge() == pytest.approx(99.85)


def test_distance_to_is_planar_unless_asked(fake_robot: Any) -> None:
    rm = walker(fake_robot, "a", speed=0.1)  # ends at (0.4, 0, 0.05)
    assert rm.last_position.x == pytest.approx(0.4)
    assert rm.distance_to(Vector3(3.4, 4.0, 12.05)) == pytest.approx(5.0)
    assert rm.distance_to(Vector3(3.4, 4.0, 12.05), planar=False) == pytest.approx(13.0)


def test_will_mate_with_applies_revolves_rules(fake_robot: Any) -> None:
    conf = dict(
        max_pair_children=1,
        gestation_period=10.0,
        mating_distance_threshold=2.0,
        mating_fitness_threshold=0.5,
    )
    # fitness = 5·displacement speed + path speed: 0.6 for 0.1 m/s, 0.24 for 0.04 m/s
    fast = walker(fake_robot, "fast", speed=0.1, **conf)
    slow = walker(fake_robot, "slow", speed=0.04, y=1.5, **conf)
    far = walker(fake_robot, "far", speed=0.1, y=3.0, **conf)
    assert fast.old_revolve_fitness() == pytest.approx(0.6)
    assert slow.old_revolve_fitness() == pytest.approx(0.24)
    # the fitness ratio: slow/fast = 0.4 < 0.5, fast/slow = 2.5
    assert not fast.will_mate_with(slow)
    assert slow.will_mate_with(fast)
    # distance: 1.5 m is within 2 m, 3 m is not (1.5 m from slow is, again)
    assert not fast.will_mate_with(far) and not far.will_mate_with(fast)
    assert slow.will_mate_with(far)
    # the same answers as the rule itself, given what the managers hold
    for a, b in ((fast, slow), (slow, fast), (fast, far), (slow, far)):
        expected = rules.will_mate_with(a.mate_view(), b.mate_view(), warmup_time=0.0, **conf)
        assert a.will_mate_with(b) is expected

    # gestation: after a mating at t = 4 s none for 10 s of the robot's own updates
    slow.did_mate_with(fast)
    assert (slow.last_mate, slow.mated_with) == (4.0, {"fast": 1})
    assert not slow.will_mate_with(far)
    for k in range(17, 56):  # on to t = 13.75 s: 9.75 s after the mating
        t = k * DT
        slow.update(t, Pose.from_xyz_rpy(0.04 * t, 1.5, 0.05))
        assert not slow.will_mate_with(far), t
    slow.update(14.0, Pose.from_xyz_rpy(0.04 * 14.0, 1.5, 0.05))
    assert slow.will_mate_with(far)  # 14 − 4 = 10 s

    # pair limit: Revolve's test is ">", so one child more than max_pair_children is allowed
    slow.last_mate = None
    assert slow.will_mate_with(fast)  # 1 child with fast, limit 1: one more
    slow.did_mate_with(fast)
    slow.last_mate = None  # (no gestation in the way)
    assert slow.mated_with == {"fast": 2} and not slow.will_mate_with(fast)
    strict = walker(fake_robot, "strict", speed=0.04, y=1.5, strict_pair_limit=True, **conf)
    strict.mated_with["fast"] = 1
    assert not strict.will_mate_with(fast)


def test_will_mate_with_waits_for_the_warmup_and_a_fit_partner(fake_robot: Any) -> None:
    young = walker(fake_robot, "young", speed=0.1, until=1.0, warmup_time=1.5)
    older = walker(fake_robot, "older", speed=0.1, until=2.0, warmup_time=1.5)
    assert young.age() == 1.0 and not young.will_mate_with(older)  # in its warm-up
    # older is past the warm-up; young's fitness is still 0 (age < warm-up): not a mate
    assert fitness.online_old_revolve(young) == 0.0
    assert not older.will_mate_with(young)
    standing = walker(fake_robot, "standing", speed=0.0)
    assert standing.old_revolve_fitness() == 0.0
    # a robot of fitness 0 takes any fit partner (no ratio to compare), not an unfit one
    assert standing.will_mate_with(walker(fake_robot, "w", speed=0.1))
    assert not walker(fake_robot, "w2", speed=0.1).will_mate_with(standing)


def test_without_conf_the_rules_defaults_are_revolves(fake_robot: Any) -> None:
    a = RobotManager(None, fake_robot(id="a"), Vector3(0, 0, 0), 0.0)
    b = RobotManager(None, fake_robot(id="b"), Vector3(30, 39.9, 0), 0.0)
    for k in range(1, 61):  # 12 s at 5 Hz; the fitness needs 0.25·30 = 7.5 s of life
        t = 0.2 * k
        a.update(t, Pose.from_xyz_rpy(0.05 * t, 0.0, 0.0))
        b.update(t, Pose.from_xyz_rpy(30 + 0.05 * t, 39.9, 0.0))
    assert a.old_revolve_fitness() == pytest.approx(0.3)
    assert b.old_revolve_fitness() == pytest.approx(0.3)
    assert a.distance_to(b.last_position) == pytest.approx(math.hypot(30, 39.9))  # < 50 m
    assert a.will_mate_with(b) and b.will_mate_with(a)
    b.update(12.2, Pose.from_xyz_rpy(30 + 0.05 * 12.2, 40.1, 0.0))  # now 50.08 m away
    assert not a.will_mate_with(b)
    a.did_mate_with(b)
    assert a.mated_with == {"b": 1} and a.last_mate == pytest.approx(12.0)
