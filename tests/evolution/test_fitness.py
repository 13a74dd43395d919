"""Fitness functions on synthetic windows, against hand-computed values."""

from __future__ import annotations

import math

import pytest

from pyrevolve.errors import RevolveError
from pyrevolve.evolution import fitness
from pyrevolve.SDF.math import Pose, Vector3

# -- robustness: polled while the robot walks ------------------------------------------------


@pytest.mark.parametrize("samples", [0, 1])
def test_tutorial_fitnesses_on_tiny_windows(make_rm, robot, samples):
    rm = make_rm(evaluation_time=1.0)  # 0.25·evaluation_time is soon reached
    for k in range(samples):
        rm.update(0.5 * (k + 1), Pose.from_xyz_rpy(0.1, 0.0, 0.0))
    assert fitness.online_old_revolve(rm) == 0.0
    assert fitness.displacement(rm, robot) == 0.0
    assert fitness.displacement_velocity(rm, robot) == 0.0


@pytest.mark.parametrize("name", sorted(fitness.FITNESS_FUNCTIONS))
@pytest.mark.parametrize("samples", [0, 1])
def test_every_fitness_runs_on_tiny_windows(make_rm, robot, name, samples):
    rm = make_rm()
    for k in range(samples):
        rm.update(0.2 * (k + 1), Pose.from_xyz_rpy(0.0, 0.0, 0.0))
    value = fitness.get(name)(rm, robot)
    assert isinstance(value, float)
    assert math.isfinite(value)


# -- simple ones -----------------------------------------------------------------------------


def test_stupid(make_rm, robot):
    assert fitness.stupid(make_rm(), robot) == 1.0


def test_random_is_seedable(make_rm, robot):
    rm = make_rm()
    fitness.seed(7)
    first = [fitness.random(rm, robot) for _ in range(5)]
    fitness.seed(7)
    assert [fitness.random(rm, robot) for _ in range(5)] == first
    assert all(0.0 <= v < 1.0 for v in first)
    assert len(set(first)) == 5


def test_straight_line(paths, robot):
    rm = paths.straight_line()  # 0.1 m/s for 2 s along (0.6, 0.8)
    assert fitness.displacement(rm, robot) == pytest.approx(0.2)
    assert fitness.displacement_velocity(rm, robot) == pytest.approx(0.1)
    assert fitness.displacement_velocity_hill(rm, robot) == pytest.approx(0.08)


def test_hill_going_down_is_scaled_and_standing_is_penalised(paths, robot):
    down = paths.straight_line(direction=(0.0, -1.0))
    assert fitness.displacement_velocity_hill(down, robot) == pytest.approx(-0.01)
    assert fitness.displacement_velocity_hill(paths.standing(), robot) == -0.1


def test_standing_robot_scores_nothing(paths, robot):
    rm = paths.standing()
    assert fitness.displacement(rm, robot) == 0.0
    assert fitness.displacement_velocity(rm, robot) == 0.0
    assert fitness.online_old_revolve(rm) == 0.0
    assert fitness.directed_locomotion(rm, robot) == 0.0
    assert fitness.rotation(rm, robot) == 0.0
    assert fitness.panoramic_rotation(rm, robot) == 0.0


# -- online_old_revolve ------------------------------------------------------------------------


def test_online_old_revolve_waits_for_a_quarter_evaluation(make_rm):
    rm = make_rm(evaluation_time=4.0, pose_update_frequency=4.0)  # data counts from 1 s
    scores = []
    for k in range(1, 25):  # 0.1 m/s along x for 6 s (the 16-sample window slides)
        t = 0.25 * k
        rm.update(t, Pose.from_xyz_rpy(0.1 * t, 0.0, 0.0))
        scores.append((t, fitness.online_old_revolve(rm)))
    for t, score in scores:
        if t < 1.0:
            assert score == 0.0
        else:
            assert score == pytest.approx(5 * 0.1 + 0.1)  # 5·displacement velocity + velocity


def test_online_old_revolve_takes_an_optional_robot(paths, robot):
    rm = paths.straight_line(evaluation_time=4.0)
    assert fitness.online_old_revolve(rm, robot) == fitness.online_old_revolve(rm)


def test_online_old_revolve_rejects_implausible_speed(paths):
    rm = paths.straight_line(speed=0.2, evaluation_time=4.0)  # 5·0.2 + 0.2 = 1.2 > limit 1
    assert fitness.online_old_revolve(rm) == 0.0


def test_online_old_revolve_waits_for_warm_up(make_rm):
    rm = make_rm(evaluation_time=4.0, pose_update_frequency=4.0, warmup_time=2.0)
    for k in range(1, 13):
        t = 0.25 * k
        rm.update(t, Pose.from_xyz_rpy(0.1 * t, 0.0, 0.0))
        if t < 2.0:
            assert fitness.online_old_revolve(rm) == 0.0  # older than 1 s, still warming up
    assert fitness.online_old_revolve(rm) == pytest.approx(0.6)


# -- directed locomotion -----------------------------------------------------------------------


def heading_line(paths, phi, along, n=10):
    """A robot facing direction ``phi`` (its yaw is phi + 90°) walking 0.1 m/s along ``along``.

    Over n·0.25 s it covers D = 0.025·n m.
    """
    return paths.straight_line(
        direction=(math.cos(along), math.sin(along)), yaw=phi + math.pi / 2, n=n
    )


PHIS = [0.0, 0.3, math.pi / 2, 2.2, math.pi, -math.pi / 2, -2.0]


@pytest.mark.parametrize("phi", PHIS)
def test_directed_locomotion_straight_ahead(paths, robot, phi):
    rm = heading_line(paths, phi, along=phi)
    distance = 0.25  # proj = distance, δ = 0, no penalty, path = displacement
    assert fitness.directed_locomotion(rm, robot) == pytest.approx(distance)


@pytest.mark.parametrize("phi", PHIS)
def test_directed_locomotion_backwards(paths, robot, phi):
    rm = heading_line(paths, phi, along=phi + math.pi)
    assert fitness.directed_locomotion(rm, robot) == pytest.approx(-0.25 / (math.pi + 1))


@pytest.mark.parametrize("phi", [0.0, 0.3, -2.0])
def test_directed_locomotion_off_course(paths, robot, phi):
    off = math.pi / 6
    rm = heading_line(paths, phi, along=phi + off)
    d = 0.25
    proj, away = d * math.cos(off), d * math.sin(off)
    expected = (proj / d) * (proj / (off + 1) - 0.01 * away)
    assert fitness.directed_locomotion(rm, robot) == pytest.approx(expected)


def test_directed_locomotion_uses_the_true_projection(paths, robot):
    """The foot of the perpendicular, (x1 + A·(y1 − B))/(A² + 1), not Revolve's misparenthesised
    A·(y1 − B) + x1/(A² + 1)."""
    phi, off = 0.3, math.pi / 6
    rm = heading_line(paths, phi, along=phi + off)
    x1, y1 = rm._positions[-1].x, rm._positions[-1].y  # starts at the origin: B = 0
    a = math.tan(phi)
    x_p = (x1 + a * y1) / (a * a + 1)
    proj = math.hypot(x_p, a * x_p)
    away = math.hypot(x1 - x_p, y1 - a * x_p)
    delta = off
    path = rm._dist
    expected = (proj / path) * (proj / (delta + 1) - 0.01 * away)
    assert fitness.directed_locomotion(rm, robot) == pytest.approx(expected)
    x_revolve = a * y1 + x1 / (a * a + 1)
    assert x_revolve != pytest.approx(x_p)


def test_directed_locomotion_penalises_a_winding_path(make_rm, robot):
    rm = make_rm(pose_update_frequency=1.0)  # faces +x (yaw 90°); zig-zags to (2, 0)
    for t, (x, y) in enumerate([(0, 0), (0.5, 0.5), (1.0, 0.0), (1.5, 0.5), (2.0, 0.0)]):
        rm.update(float(t), Pose.from_xyz_rpy(x, y, 0.0, yaw=math.pi / 2))
    path = 4 * math.sqrt(0.5)
    assert fitness.directed_locomotion(rm, robot) == pytest.approx((2.0 / path) * 2.0)


# -- floor is lava -----------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("direction", "expected"),
    [((0.0, 1.0), 0.1 / 2.0), ((0.0, -1.0), -0.1 * 2.0)],
)
def test_floor_is_lava(paths, fake_robot, direction, expected):
    bot = fake_robot(absolute_size=8)
    rm = paths.straight_line(direction=direction, bot=bot)
    for _ in range(4):
        rm.update_contacts(None, [object()] * 4)  # 16 contacts over 8 modules: c = 2
    assert fitness.floor_is_lava(rm, bot) == pytest.approx(expected)


def test_floor_is_lava_without_contacts(paths, robot):
    rm = paths.straight_line(direction=(0.0, 1.0))
    assert fitness.floor_is_lava(rm, robot) == pytest.approx(0.1 / 0.0001)


# -- rotation ----------------------------------------------------------------------------------


def test_rotation_full_turn_on_the_spot(paths, robot):
    rm = paths.spin(turns=1.0, n=36)  # the yaw wraps from +π to −π half-way
    assert fitness.rotation(rm, robot) == pytest.approx(2 * math.pi)
    assert fitness.panoramic_rotation(rm, robot) == pytest.approx(2 * math.pi)


def test_rotation_clockwise_is_negative(paths, robot):
    rm = paths.spin(turns=1.5, n=54, clockwise=True)
    assert fitness.rotation(rm, robot) == pytest.approx(-3 * math.pi)
    assert fitness.panoramic_rotation(rm, robot) == pytest.approx(-3 * math.pi)


def test_rotation_with_large_steps_takes_the_short_way(paths, robot):
    rm = paths.spin(turns=1.0, n=3)  # 120° per sample
    assert fitness.rotation(rm, robot) == pytest.approx(2 * math.pi)


def test_rotation_along_a_circle(paths, robot):
    rm = paths.circle(fraction=0.25)
    assert fitness.rotation(rm, robot) == pytest.approx(math.pi / 2)
    assert fitness.panoramic_rotation(rm, robot) == pytest.approx(math.pi / 2)
    # turning by walking is discouraged by the distance factor
    assert fitness.rotation(rm, robot, factor_orien_ds=0.5) == pytest.approx(
        math.pi / 2 - 0.5 * rm._dist
    )


def test_full_circle(paths, robot):
    rm = paths.circle(radius=0.5, fraction=1.0, n=360)
    assert fitness.displacement(rm, robot) == pytest.approx(0.0, abs=1e-12)
    assert rm._dist == pytest.approx(2 * math.pi * 0.5, rel=1e-4)
    assert fitness.rotation(rm, robot) == pytest.approx(2 * math.pi)
    assert fitness.panoramic_rotation(rm, robot) == pytest.approx(2 * math.pi)


def test_panoramic_rotation_stops_when_the_axis_tips_up(make_rm, robot):
    rm = make_rm(pose_update_frequency=1.0)
    for t, deg in enumerate([0, 10, 20, 30]):
        rm.update(float(t), Pose.from_xyz_rpy(yaw=math.radians(deg)))
    rm.update(4.0, Pose.from_xyz_rpy(pitch=1.2, yaw=math.radians(40)))  # +x tips 69° down
    for t, deg in enumerate([50, 60, 70], start=5):
        rm.update(float(t), Pose.from_xyz_rpy(yaw=math.radians(deg)))
    # the step into the tipped sample counts, nothing after it
    assert fitness.panoramic_rotation(rm, robot) == pytest.approx(math.radians(40))
    assert fitness.panoramic_rotation(rm, robot, vertical_angle_limit=1.3) == pytest.approx(
        math.radians(70)
    )


def test_panoramic_rotation_tracks_the_most_horizontal_axis(paths, robot):
    rm = paths.spin(turns=1.0, n=36, pitch=1.2)  # +x points steeply down; +y stays level
    assert abs(rm._orientation_vecs[0].z) > math.sin(math.pi / 4)
    assert fitness.panoramic_rotation(rm, robot) == pytest.approx(2 * math.pi)


def test_panoramic_rotation_accepts_revolves_named_vectors(make_rm, robot):
    rm = make_rm()
    for k in range(5):
        a = math.radians(20 * k)
        up = Vector3(0.0, 0.0, 1.0)
        rm._orientation_vecs.append({"up": up, "forward": Vector3(math.cos(a), math.sin(a), 0)})
    assert fitness.panoramic_rotation(rm, robot) == pytest.approx(math.radians(80))


# -- combinations ------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("name", "w_disp", "w_rot"),
    [("gait_with_rotation", 0.75, 0.25), ("gait_and_rotation", 0.5, 0.5),
     ("rotation_with_gait", 0.25, 0.75)],
)  # fmt: skip
def test_gait_and_rotation_mixes(paths, robot, name, w_disp, w_rot):
    rm = paths.circle(fraction=0.25)
    disp, rot = math.sqrt(2), math.pi / 2
    assert fitness.get(name)(rm, robot) == pytest.approx(w_disp * disp + w_rot * rot)


# -- registry ----------------------------------------------------------------------------------


def test_registry_has_every_function():
    assert set(fitness.FITNESS_FUNCTIONS) == {
        "stupid", "random", "displacement", "displacement_velocity", "online_old_revolve",
        "displacement_velocity_hill", "floor_is_lava", "directed_locomotion", "rotation",
        "panoramic_rotation", "gait_with_rotation", "gait_and_rotation", "rotation_with_gait",
    }  # fmt: skip
    assert fitness.get("displacement") is fitness.displacement
    assert fitness.get("floor-is-lava") is fitness.floor_is_lava


def test_get_unknown_name():
    with pytest.raises(RevolveError) as err:
        fitness.get("nope")
    message = str(err.value)
    assert "'nope'" in message
    assert "displacement_velocity" in message and "rotation_with_gait" in message
