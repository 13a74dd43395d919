"""Revolve's inclined worlds (tilted5/10/15, from the plasticoding paper's tag) against the
mechanics of a ball rolling down a slope."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from pyrevolve.simulation import World

ROOT = Path(__file__).resolve().parents[2]
G = 9.8  # SDF's default gravity: these worlds set none


def ball(name: str, at: np.ndarray, radius: float = 0.1) -> str:
    """A solid ball (I = 2/5·m·r²) of 1 kg resting at ``at``."""
    x, y, z = at.tolist()
    return f"""<sdf version="1.6"><model name="{name}"><pose>{x} {y} {z} 0 0 0</pose>
      <link name="link"><inertial><mass>1</mass><inertia><ixx>{0.4 * radius**2}</ixx>
      <iyy>{0.4 * radius**2}</iyy><izz>{0.4 * radius**2}</izz></inertia></inertial>
      <collision name="c"><geometry><sphere><radius>{radius}</radius></sphere></geometry>
      <surface><friction><ode><mu>1</mu><mu2>1</mu2></ode></friction></surface></collision>
      </link></model></sdf>"""


@pytest.mark.parametrize("degrees", [5, 10, 15])
def test_a_ball_rolls_down_the_incline_at_five_sevenths_of_g_sin_theta(degrees: int) -> None:
    world = World(ROOT / "worlds" / f"tilted{degrees}.world", model_path=[str(ROOT / "models")])
    m, d = world.model, world.data
    slope = m.geom(f"tilted{degrees}::link::collision").id
    normal = d.geom_xmat[slope].reshape(3, 3)[:, 2]
    theta = math.radians(degrees)
    # the surface is tilted about x by the angle its name says, rising towards +y
    assert normal == pytest.approx([0.0, -math.sin(theta), math.cos(theta)], abs=1e-6)
    top = d.geom_xpos[slope] + m.geom_size[slope][2] * normal  # the surface's centre
    world.insert_model(ball("ball", top + 0.1 * normal))
    world.step(1)
    start = world.link_pose("ball", "link").position
    seconds = 1.0
    world.run_for(seconds)
    end = world.link_pose("ball", "link").position
    moved = np.array([end.x - start.x, end.y - start.y, end.z - start.z])
    downhill = np.array([0.0, -math.cos(theta), -math.sin(theta)])
    # rolling without slipping: s = ½·(5/7)·g·sin θ·t², straight down the slope
    expected = 0.5 * (5 / 7) * G * math.sin(theta) * seconds**2
    assert float(moved @ downhill) == pytest.approx(expected, rel=0.03)
    assert abs(moved[0]) < 1e-6
    assert abs(float(moved @ normal)) < 1e-3  # it stays on the surface


def test_lava_world_is_the_plane_the_lava_is_in_the_fitness() -> None:
    """Revolve's lava.world is plane.world (floor_is_lava scores the ground contacts)."""
    lava = World(ROOT / "worlds" / "lava.world", model_path=[str(ROOT / "models")])
    plane = World(ROOT / "worlds" / "plane.world", model_path=[str(ROOT / "models")])
    assert lava.model_names() == plane.model_names()
    assert lava.timestep == plane.timestep == 0.005
