"""Physics of compiled SDF against numbers derived by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pyrevolve.simulation import World

G = 9.8


def sphere_sdf(name: str, z: float, radius: float = 0.1, mu: float = 1.0) -> str:
    return f"""<sdf version="1.6"><model name="{name}"><pose>0 0 {z} 0 0 0</pose>
      <link name="link"><inertial><mass>1</mass><inertia><ixx>0.004</ixx><iyy>0.004</iyy>
      <izz>0.004</izz></inertia></inertial>
      <collision name="c"><geometry><sphere><radius>{radius}</radius></sphere></geometry>
      <surface><friction><ode><mu>{mu}</mu><mu2>{mu}</mu2></ode></friction></surface></collision>
      </link></model></sdf>"""


def test_free_fall_follows_the_parabola_then_rests_at_the_radius() -> None:
    world = World()
    world.insert_model(sphere_sdf("ball", 2.0))
    dt = world.timestep
    for n in (100, 300, 500):
        world.step(n - round(world.time / dt))
        z = world.link_pose("ball", "link").position.z
        t = n * dt
        # MuJoCo integrates semi-implicitly: z_n = z0 − g·dt²·n(n+1)/2 exactly ...
        assert z == pytest.approx(2.0 - G * dt * dt * n * (n + 1) / 2, abs=1e-9)
        # ... which is the continuous parabola to within g·t·dt/2
        assert z == pytest.approx(2.0 - G * t * t / 2, abs=G * t * dt)
    world.run_for(2.0)
    assert world.link_pose("ball", "link").position.z == pytest.approx(0.1, abs=5e-4)
    assert world.model_velocity("ball")[0].norm() < 1e-4


def pendulum_sdf(length: float, mass: float, icm: float, angle: float) -> str:
    """A point-like bob on a massless rod, hinged to the world about y, released at ``angle``."""
    return f"""<sdf version="1.6"><model name="pendulum"><pose>0 0 2 0 0 0</pose>
      <link name="bob"><pose>0 0 {-length} 0 0 0</pose>
        <inertial><mass>{mass}</mass><inertia><ixx>{icm}</ixx><iyy>{icm}</iyy><izz>{icm}</izz>
        </inertia></inertial>
        <visual name="v"><geometry><sphere><radius>0.05</radius></sphere></geometry></visual>
      </link>
      <joint name="hinge" type="revolute"><parent>world</parent><child>bob</child>
        <pose>0 0 {length} 0 0 0</pose>
        <axis><xyz>0 1 0</xyz><limit><lower>-3</lower><upper>3</upper></limit>
        <initial_position>{angle}</initial_position></axis></joint>
    </model></sdf>"""


def test_frictionless_pendulum_has_the_small_angle_period() -> None:
    length, mass, icm = 0.8, 2.0, 1e-3
    world = World()
    world.insert_model(pendulum_sdf(length, mass, icm, 0.05))
    assert world.joint_position("pendulum", "hinge")[0] == 0.05
    expected = 2 * math.pi * math.sqrt((icm + mass * length**2) / (mass * G * length))
    angles, times = [], []
    for _ in range(8000):
        world.step(1)
        angles.append(world.joint_position("pendulum", "hinge")[0])
        times.append(world.time)
    a = np.array(angles)
    downward = np.flatnonzero((a[:-1] > 0) & (a[1:] <= 0))
    # interpolate the zero crossings for sub-step precision
    crossings = [times[i] + (times[i + 1] - times[i]) * a[i] / (a[i] - a[i + 1]) for i in downward]
    period = float(np.mean(np.diff(crossings)))
    assert len(crossings) >= 3
    assert period == pytest.approx(expected, rel=0.01)
    assert np.abs(a).max() == pytest.approx(0.05, rel=0.02)  # no damping: amplitude kept


def ramp_world(angle: float, mu_box: float) -> World:
    world = World()
    world.insert_model(
        f"""<sdf version="1.6"><model name="ramp"><static>true</static>
        <pose>0 0 1 0 {angle} 0</pose><link name="link"><collision name="c">
        <geometry><box><size>8 2 0.2</size></box></geometry>
        <surface><friction><ode><mu>100</mu><mu2>100</mu2></ode></friction></surface>
        </collision></link></model></sdf>"""
    )
    # a 0.5 kg, 0.2 m cube resting on the ramp surface (1 m above the ground), aligned with it
    nx, nz = math.sin(angle), math.cos(angle)
    world.insert_model(
        f"""<sdf version="1.6"><model name="box">
        <pose>{0.2 * nx} 0 {1 + 0.2 * nz} 0 {angle} 0</pose><link name="link">
        <inertial><mass>0.5</mass><inertia><ixx>0.0033</ixx><iyy>0.0033</iyy><izz>0.0033</izz>
        </inertia></inertial><collision name="c"><geometry><box><size>0.2 0.2 0.2</size></box>
        </geometry><surface><friction><ode><mu>{mu_box}</mu><mu2>{mu_box}</mu2></ode></friction>
        </surface></collision></link></model></sdf>"""
    )
    return world


def distance_moved(world: World, seconds: float) -> float:
    world.run_for(0.05)  # settle
    start = world.link_pose("box", "link").position
    world.run_for(seconds)
    return (world.link_pose("box", "link").position - start).norm()


@pytest.mark.parametrize("mu", [0.5, 10.0, 100.0])
def test_box_on_slope_sticks_when_mu_exceeds_tan_angle(mu: float) -> None:
    angle = 0.3  # tan = 0.309
    assert distance_moved(ramp_world(angle, mu), 1.0) < 2e-3


def test_box_on_slope_slides_with_the_coulomb_acceleration() -> None:
    angle, mu = 0.3, 0.2  # the ramp's μ = 100: Gazebo's min rule makes the box's 0.2 count
    world = ramp_world(angle, mu)
    world.run_for(0.05)
    start = world.link_pose("box", "link").position
    v0 = world.model_velocity("box")[0].norm()
    t = 1.0
    world.run_for(t)
    moved = (world.link_pose("box", "link").position - start).norm()
    a = G * (math.sin(angle) - mu * math.cos(angle))
    assert moved == pytest.approx(v0 * t + a * t * t / 2, rel=0.05)


def test_heavy_box_on_a_mu_100_floor_does_not_sink() -> None:
    world = World()  # the default ground has μ = 100 (Gazebo's ground_plane)
    world.insert_model(
        """<sdf version="1.6"><model name="box"><pose>0 0 0.1 0 0 0</pose><link name="link">
        <inertial><mass>0.5</mass><inertia><ixx>0.0033</ixx><iyy>0.0033</iyy><izz>0.0033</izz>
        </inertia></inertial><collision name="c"><geometry><box><size>0.2 0.2 0.2</size></box>
        </geometry><surface><friction><ode><mu>100</mu></ode></friction></surface></collision>
        </link></model></sdf>"""
    )
    world.run_for(2.0)
    assert world.link_pose("box", "link").position.z == pytest.approx(0.1, abs=1e-3)


def test_negative_mu_is_effectively_infinite_friction() -> None:
    world = ramp_world(0.6, -1.0)  # tan(0.6) = 0.68: any finite small μ would slide
    assert distance_moved(world, 1.0) < 2e-3
