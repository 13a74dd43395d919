"""Zero-range two-axis joints, and prismatic/screw/universal joints that close a loop (issue 11).

The physics is checked against numbers derived by hand: a pendulum's small-angle period, a
slider's acceleration down an incline, a screw's x = −θ / thread_pitch.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from pyrevolve.errors import InstabilityWarning
from pyrevolve.simulation import World

G = 9.8


def inertial(mass: float, i: float = 0.01, izz: float | None = None) -> str:
    izz = i if izz is None else izz
    return (
        f"<inertial><mass>{mass}</mass><inertia><ixx>{i}</ixx><iyy>{i}</iyy><izz>{izz}</izz>"
        f"</inertia></inertial>"
    )


def model_of(body: str, z: float = 2.0) -> str:
    return f'<sdf version="1.7"><model name="m"><pose>0 0 {z} 0 0 0</pose>{body}</model></sdf>'


def axis(xyz: str, lower: float | None = None, upper: float | None = None, extra: str = "") -> str:
    limit = "" if lower is None else f"<limit><lower>{lower}</lower><upper>{upper}</upper></limit>"
    return f"<xyz>{xyz}</xyz>{limit}{extra}"


def two_axis_joint(name: str, kind: str, parent: str, child: str, a1: str, a2: str) -> str:
    return (
        f'<joint name="{name}" type="{kind}"><parent>{parent}</parent><child>{child}</child>'
        f"<pose>0 0 {LENGTH} 0 0 0</pose><axis>{a1}</axis><axis2>{a2}</axis2></joint>"
    )


def world_of(sdf: str) -> World:
    world = World()
    world.insert_model(sdf)
    return world


def body_pos(world: World, name: str) -> np.ndarray:
    world.forward()
    return world.data.body(name).xpos.copy()


# --- a pendulum: a 2 kg bob 0.8 m below its pivot, swinging about y -----------------------------
LENGTH, MASS, ICM = 0.8, 2.0, 1e-3
PERIOD = 2 * math.pi * math.sqrt((ICM + MASS * LENGTH**2) / (MASS * G * LENGTH))


def period_of(samples: list[float], dt: float) -> float:
    a = np.array(samples)
    down = np.flatnonzero((a[:-1] > 0) & (a[1:] <= 0))
    crossings = [(i + a[i] / (a[i] - a[i + 1])) * dt for i in down]  # interpolated
    assert len(crossings) >= 3
    return float(np.mean(np.diff(crossings)))


def pendulum(joints: str) -> str:
    bob = f'<link name="bob"><pose>0 0 {-LENGTH} 0 0 0</pose>{inertial(MASS, ICM)}</link>'
    return model_of(bob + joints)


@pytest.mark.parametrize("kind", ["universal", "revolute2"])
def test_a_zero_range_axis_is_welded_and_the_other_swings(kind: str) -> None:
    # axis 1 (x) cannot move (lower == upper, MuJoCo would reject the range); axis 2 (y) swings
    world = world_of(
        pendulum(two_axis_joint("u", kind, "world", "bob", axis("1 0 0", 0, 0), axis("0 1 0")))
    )
    assert world.record("m").joints["u"] == ["m::u::axis2"]
    assert world.model.njnt == 1
    world.data.joint("m::u::axis2").qpos[0] = 0.05
    world.data.body("m::bob").xfrc_applied[:3] = [0.0, 5.0, 0.0]  # would swing it about x
    angles, ys = [], []
    for _ in range(6000):
        world.step(1)
        angles.append(world.joint_position("m", "u")[0])
        ys.append(body_pos(world, "m::bob")[1])
    assert max(abs(y) for y in ys) < 1e-9  # about x it does not move at all
    assert period_of(angles, world.timestep) == pytest.approx(PERIOD, rel=0.01)


@pytest.mark.parametrize("kind", ["universal", "revolute2"])
def test_a_zero_range_second_axis_keeps_the_first(kind: str) -> None:
    world = world_of(
        pendulum(two_axis_joint("u", kind, "world", "bob", axis("0 1 0"), axis("1 0 0", 0.2, 0.2)))
    )
    assert world.record("m").joints["u"] == ["m::u"]
    world.data.joint("m::u").qpos[0] = 0.05
    angles = []
    for _ in range(6000):
        world.step(1)
        angles.append(world.joint_position("m", "u")[0])
    assert period_of(angles, world.timestep) == pytest.approx(PERIOD, rel=0.01)


@pytest.mark.parametrize("kind", ["universal", "revolute2"])
def test_two_zero_range_axes_weld_the_child(kind: str) -> None:
    body = (
        f'<link name="base">{inertial(1.0)}</link>'
        f'<link name="tip"><pose>0.3 0.1 {-LENGTH} 0 0 0</pose>{inertial(0.5)}</link>'
        + two_axis_joint("u", kind, "base", "tip", axis("1 0 0", 0.1, 0.1), axis("0 1 0", 0, 0))
    )
    world = world_of(model_of(body, z=5.0))
    assert world.record("m").joints["u"] == []
    assert world.model.njnt == 1  # the base's free joint only: the tip nests without a joint
    world.data.joint("m::base::__free__").qvel[3:] = [1.0, -2.0, 3.0]  # tumbling while falling
    start = world.link_pose("m", "base").inverse() * world.link_pose("m", "tip")
    world.run_for(0.5)
    assert world.link_pose("m", "base").position.z < 4.0
    relative = world.link_pose("m", "base").inverse() * world.link_pose("m", "tip")
    assert (relative.position - start.position).norm() < 1e-9
    assert abs(abs(np.dot(list(relative.rotation), list(start.rotation))) - 1) < 1e-9


def test_a_zero_range_screw_is_fixed() -> None:
    body = (
        f'<link name="base">{inertial(1.0)}</link><link name="tip">{inertial(0.5)}</link>'
        '<joint name="s" type="screw"><parent>base</parent><child>tip</child>'
        f"<axis>{axis('0 0 1', 0.3, 0.3)}</axis></joint>"
    )
    world = world_of(model_of(body))
    assert world.record("m").joints["s"] == []
    assert world.model.njnt == 1 and world.model.neq == 0


# --- a universal joint closing a loop ------------------------------------------------------------
def universal_loop(a1: str = axis("1 0 0"), a2: str = axis("0 1 0")) -> World:
    """The bob hangs from a ball joint; a universal joint at the same pivot closes a loop."""
    ball = (
        '<joint name="ball" type="ball"><parent>world</parent><child>bob</child>'
        f"<pose>0 0 {LENGTH} 0 0 0</pose></joint>"
    )
    pose = f"<pose>0 0 {-LENGTH} 0 0 0</pose>"
    bob = f'<link name="bob">{pose}{inertial(MASS, ICM, izz=0.002)}</link>'
    return world_of(model_of(bob + ball + two_axis_joint("u", "universal", "world", "bob", a1, a2)))


def yaw(world: World) -> float:
    world.forward()
    xmat = world.data.body("m::bob").xmat.reshape(3, 3)
    return math.atan2(xmat[1, 0], xmat[0, 0])


def test_a_universal_loop_closure_swings_but_does_not_twist() -> None:
    world = universal_loop()
    record = world.record("m")
    assert record.joints["u"] == ["m::u", "m::u::axis2"]
    assert "m::u::__loop__" in record.root_bodies and "m::u::loop" in record.equalities
    w0 = 0.05 * 2 * math.pi / PERIOD  # an amplitude of 0.05 rad about y
    world.data.joint("m::ball").qvel[:] = [0.0, w0, 0.0]
    world.data.joint("m::u::axis2").qvel[0] = w0
    world.data.body("m::bob").xfrc_applied[3:] = [0.0, 0.0, 0.05]  # twists it about z
    angles, twist = [], 0.0
    for _ in range(6000):
        world.step(1)
        angles.append(world.joint_position("m", "u")[1])
        twist = max(twist, abs(yaw(world)))
    # free to twist it would turn 0.05/0.002·t²/2 = 450 rad in 6 s; a universal joint holds it
    assert twist < 1e-3
    assert max(angles) == pytest.approx(0.05, rel=0.03)
    assert period_of(angles, world.timestep) == pytest.approx(PERIOD, rel=0.01)
    world.delete_model("m")  # the auxiliary body goes with the model
    assert world.model.neq == 0
    assert mujoco.mj_name2id(world.model, mujoco.mjtObj.mjOBJ_BODY, "m::u::__loop__") == -1


def test_a_universal_loop_closure_with_a_zero_range_axis() -> None:
    world = universal_loop(a1=axis("1 0 0", 0, 0))
    assert world.record("m").joints["u"] == ["m::u::axis2"]
    world.data.body("m::bob").xfrc_applied[:3] = [2.0, 2.0, 0.0]  # about y and about x
    world.run_for(0.3)
    p = body_pos(world, "m::bob")
    assert abs(p[1]) < 1e-4  # x-axis welded
    assert p[0] > 0.01  # y-axis free


def test_a_universal_loop_closure_with_two_zero_range_axes_is_a_weld() -> None:
    world = universal_loop(a1=axis("1 0 0", 0, 0), a2=axis("0 1 0", 0, 0))
    record = world.record("m")
    assert record.joints["u"] == [] and "m::u" in record.equalities
    assert record.root_bodies == ["m::bob"]  # no auxiliary body
    world.data.body("m::bob").xfrc_applied[:] = [2.0, 2.0, 0.0, 0.0, 0.0, 0.05]
    world.run_for(0.3)
    p = body_pos(world, "m::bob")
    assert np.abs(p - [0.0, 0.0, 2.0 - LENGTH]).max() < 1e-4 and abs(yaw(world)) < 1e-3


# --- a prismatic joint closing a loop ------------------------------------------------------------
ALPHA = math.radians(40)  # the closing slide's axis, from the horizontal
RAIL = np.array([math.cos(ALPHA), 0.0, math.sin(ALPHA)])
M_CARRIAGE, M_SLIDER = 0.5, 2.0


def slider_world(dynamics: str = "") -> World:
    """The slider s hangs from a carriage a (world→a along x, a→s along z, so s can move in
    the x-z plane); a prismatic joint from a rail fixed to the world along ``RAIL`` closes the
    loop (the tree places s under a before it reaches the rail's joints)."""
    body = (
        f'<link name="a">{inertial(M_CARRIAGE)}</link><link name="rail">{inertial(1.0)}</link>'
        f'<link name="s">{inertial(M_SLIDER)}</link>'
        '<joint name="ax" type="prismatic"><parent>world</parent><child>a</child>'
        "<axis><xyz>1 0 0</xyz></axis></joint>"
        '<joint name="fix" type="fixed"><parent>world</parent><child>rail</child></joint>'
        '<joint name="az" type="prismatic"><parent>a</parent><child>s</child>'
        "<axis><xyz>0 0 1</xyz></axis></joint>"
        '<joint name="slide" type="prismatic"><parent>rail</parent><child>s</child>'
        f"<axis>{axis(' '.join(map(str, RAIL)), extra=dynamics)}</axis></joint>"
    )
    return world_of(model_of(body))


def off_rail(world: World, start: np.ndarray) -> float:
    d = body_pos(world, "m::s") - start
    return float(np.linalg.norm(d - d.dot(RAIL) * RAIL))


def test_a_prismatic_loop_closure_slides_freely_and_holds() -> None:
    world = slider_world()
    record = world.record("m")
    assert record.joints["slide"] == ["m::slide"]
    assert record.equalities == ["m::slide::loop"]
    assert world.model.body("m::slide::__loop__").parentid[0] == world.model.body("m::rail").id
    start = body_pos(world, "m::s")
    worst = 0.0
    for _ in range(10):
        world.run_for(0.1)
        worst = max(worst, off_rail(world, start))
    assert worst < 1e-3
    # down the rail, gravity moves s and drags a along x: ẍ = −m_s·g·sin α / (m_s + m_a·cos² α)
    t = world.time
    acc = -M_SLIDER * G * math.sin(ALPHA) / (M_SLIDER + M_CARRIAGE * math.cos(ALPHA) ** 2)
    along = float((body_pos(world, "m::s") - start).dot(RAIL))
    assert along == pytest.approx(acc * t * t / 2, rel=2e-3)  # Euler's 1/n = 1e-3
    assert world.joint_position("m", "slide")[0] == pytest.approx(along, abs=1e-4)


def test_a_diverged_model_is_reset_with_its_auxiliary_body() -> None:
    world = slider_world()
    record = world.record("m")
    assert record.auxiliary_bodies == ["m::slide::__loop__"]
    assert "slide::__loop__" not in record.bodies  # not a link: link queries do not list it
    # it takes its mass from the child: the model weighs what its SDF says
    assert world.total_mass("m") == pytest.approx(record.model.total_mass(), rel=1e-12)
    start = body_pos(world, "m::s")
    world.run_for(0.5)
    assert world.joint_position("m", "slide")[0] < -0.5
    world.data.joint("m::ax").qvel[0] = np.nan
    with pytest.warns(InstabilityWarning, match="diverged"):
        world.step(1)
    # the auxiliary body's slide was reset with the model's joints: the weld gives no kick
    assert world.joint_position("m", "slide")[0] == 0.0
    world.step(1)
    assert np.abs(world.data.qvel).max() < 0.1
    assert np.linalg.norm(body_pos(world, "m::s") - start) < 1e-4


def test_a_prismatic_loop_closure_keeps_its_spring_and_damping() -> None:
    k = 200.0
    world = slider_world(
        f"<dynamics><damping>20</damping><spring_stiffness>{k}</spring_stiffness></dynamics>"
    )
    start = body_pos(world, "m::s")
    worst = 0.0
    for _ in range(30):
        world.run_for(0.1)
        worst = max(worst, off_rail(world, start))
    assert worst < 1e-3
    rest = -M_SLIDER * G * math.sin(ALPHA) / k  # the spring holds gravity along the rail
    along = float((body_pos(world, "m::s") - start).dot(RAIL))
    assert along == pytest.approx(rest, rel=5e-4)  # the auxiliary body adds no mass


def test_a_prismatic_loop_closure_stops_at_its_limit() -> None:
    world = slider_world("<limit><lower>-0.2</lower><upper>0.2</upper></limit>")
    start = body_pos(world, "m::s")
    world.run_for(1.0)
    along = float((body_pos(world, "m::s") - start).dot(RAIL))
    assert along == pytest.approx(-0.2, abs=2e-3)
    assert off_rail(world, start) < 1e-3


# --- a screw joint closing a loop ----------------------------------------------------------------
PITCH, I_SCREW = 10.0, 0.01  # rad/m; the nut's inertia about the screw axis


def screw_world() -> World:
    """A nut s on a carriage a (world→a along z, a→s about z); a screw from a rail fixed to the
    world closes the loop, so falling turns the nut."""
    body = (
        f'<link name="a">{inertial(M_CARRIAGE)}</link><link name="rail">{inertial(1.0)}</link>'
        f'<link name="s">{inertial(1.0, izz=I_SCREW)}</link>'
        '<joint name="az" type="prismatic"><parent>world</parent><child>a</child>'
        "<axis><xyz>0 0 1</xyz></axis></joint>"
        '<joint name="fix" type="fixed"><parent>world</parent><child>rail</child></joint>'
        '<joint name="turn" type="continuous"><parent>a</parent><child>s</child>'
        "<axis><xyz>0 0 1</xyz></axis></joint>"
        '<joint name="screw" type="screw"><parent>rail</parent><child>s</child>'
        f"<thread_pitch>{PITCH}</thread_pitch><axis><xyz>0 0 1</xyz></axis></joint>"
    )
    return world_of(model_of(body))


def test_a_screw_loop_closure_turns_as_it_falls() -> None:
    world = screw_world()
    record = world.record("m")
    assert record.joints["screw"] == ["m::screw", "m::screw::slide"]
    assert set(record.equalities) == {"m::screw::screw", "m::screw::loop"}
    worst = 0.0
    for _ in range(100):
        world.run_for(0.01)
        x = world.joint_position("m", "az")[0]
        theta = world.joint_position("m", "turn")[0]
        worst = max(worst, abs(x + theta / PITCH))  # x = −θ / thread_pitch
    assert worst < 1e-3  # 3e-4 at 5.9 m/s, as the same screw in the tree
    # energy: (m_a + m_s)·g·x = ½·(m_a + m_s + I·pitch²)·ẋ²
    mass = M_CARRIAGE + 1.0
    acc = -mass * G / (mass + I_SCREW * PITCH**2)
    t = world.time
    assert x == pytest.approx(acc * t * t / 2, rel=0.01)
    assert abs(theta) > 1.0  # it moved
    np.testing.assert_allclose(world.joint_position("m", "screw"), [theta, x], atol=1e-4)


def test_a_limited_revolute_loop_closure_keeps_its_limit() -> None:
    """A second hinge on the pendulum's axis closes a loop; its ±0.2 rad limit stops a swing
    that would reach 0.5 rad (connect equalities alone would leave the hinge free)."""

    def hinge(name: str, xyz_limit: str) -> str:
        return (
            f'<joint name="{name}" type="revolute"><parent>world</parent><child>bob</child>'
            f"<pose>0 0 {LENGTH} 0 0 0</pose><axis>{xyz_limit}</axis></joint>"
        )

    body = (
        f'<link name="bob">{inertial(MASS, ICM)}</link>'
        + hinge("a", axis("0 1 0"))
        + hinge("b", axis("0 1 0", -0.2, 0.2))
    )
    world = world_of(model_of(body, z=2.0 - LENGTH))
    assert world.record("m").auxiliary_bodies == ["m::b::__loop__"]
    # the speed at the bottom that swings a free pendulum up to 0.5 rad
    omega = math.sqrt(2 * MASS * G * LENGTH * (1 - math.cos(0.5)) / (ICM + MASS * LENGTH**2))
    world.data.joint("m::a").qvel[0] = omega
    world.data.joint("m::b").qvel[0] = omega
    peak = lag = 0.0
    for _ in range(200):
        world.step(10)
        a, b = world.joint_position("m", "a")[0], world.joint_position("m", "b")[0]
        peak, lag = max(peak, abs(a)), max(lag, abs(a - b))
    # MuJoCo's soft limit lets the same hinge in the tree (no loop) reach 0.2107 rad
    assert 0.2 < peak < 0.215
    assert lag < 1e-3
