"""World lights inserted like models (Gazebo's insert of the light-only `sun` model):
listed, deleted, forked and written to the world's SDF snapshot."""

from __future__ import annotations

import math
from pathlib import Path

import mujoco
import numpy as np
import pytest

from pyrevolve.errors import RevolveError, SDFError, SimulationError
from pyrevolve.SDF import Light, load_world, parse_string, write
from pyrevolve.SDF.math import Pose, Vector3
from pyrevolve.simulation import World

NO_LIGHTS = """<sdf version="1.6"><world name="dark">
  <model name="ground"><static>true</static><link name="l"><collision name="c">
    <geometry><plane><normal>0 0 1</normal></plane></geometry></collision></link></model>
</world></sdf>"""

BALL = """<sdf version="1.6"><model name="ball"><pose>-3 0 1 0 0 0</pose>
  <link name="link"><inertial><mass>0.5</mass><inertia><ixx>0.002</ixx><iyy>0.002</iyy>
  <izz>0.002</izz></inertia></inertial>
  <collision name="c"><geometry><sphere><radius>0.1</radius></sphere></geometry></collision>
  </link></model></sdf>"""

SUN_DIRECTION = np.array([-0.5, 0.1, -0.9]) / np.linalg.norm([-0.5, 0.1, -0.9])


def dark_world(corpus: Path) -> World:
    return World(parse_string(NO_LIGHTS).worlds[0], model_path=[corpus])


def moving_world(corpus: Path) -> World:
    """The default world (which has its own `sun`) with a ball rolling and falling."""
    world = World(model_path=[corpus])
    world.insert_model(BALL)
    world.data.joint("ball::link::__free__").qvel[:3] = [0.7, 0.2, 0.0]
    world.step(150)
    return world


def light_id(world: World, name: str) -> int:
    return mujoco.mj_name2id(world.model, mujoco.mjtObj.mjOBJ_LIGHT, name)


def snapshot(world: World) -> tuple[bytes, ...]:
    d = world.data
    return (d.qpos.tobytes(), d.qvel.tobytes(), d.qacc_warmstart.tobytes(), d.time.hex())


def test_the_sun_model_inserts_as_a_directional_world_light(corpus: Path) -> None:
    world = dark_world(corpus)
    assert world.model.nlight == 0 and world.light_names() == []
    assert world.insert_model("model://sun") == "sun"
    assert world.light_names() == ["sun"] and world.model_names() == ["ground"]
    assert world.model.nlight == 1
    i = light_id(world, "sun")
    assert i == 0
    assert world.model.light_type[i] == mujoco.mjtLightType.mjLIGHT_DIRECTIONAL
    assert bool(world.model.light_castshadow[i]) is True
    np.testing.assert_allclose(world.model.light_dir[i], SUN_DIRECTION, atol=1e-12)
    np.testing.assert_allclose(world.model.light_pos[i], [0, 0, 10])
    light = world.light("sun")
    assert light.type == "directional" and light.direction == Vector3(-0.5, 0.1, -0.9)


def test_name_and_pose_replace_the_lights_own(corpus: Path) -> None:
    world = World(model_path=[corpus])  # its own light is called `sun` too
    pose = Pose.from_xyz_rpy(1, 2, 3, 0, 0, math.pi / 2)
    assert world.insert_model("model://sun", pose, name="lamp") == "lamp"
    assert world.insert_model(corpus / "sun" / "model.sdf", Vector3(0, 0, 4), name="l2") == "l2"
    assert world.light_names() == ["sun", "lamp", "l2"] and world.model.nlight == 3
    i = light_id(world, "lamp")
    np.testing.assert_allclose(world.model.light_pos[i], [1, 2, 3], atol=1e-12)
    x, y, z = SUN_DIRECTION  # the light's direction turns with it: a yaw of 90° maps x to y
    np.testing.assert_allclose(world.model.light_dir[i], [-y, x, z], atol=1e-12)
    j = light_id(world, "l2")
    np.testing.assert_allclose(world.model.light_pos[j], [0, 0, 4])
    np.testing.assert_allclose(world.model.light_dir[j], SUN_DIRECTION, atol=1e-12)
    assert world.light("lamp").pose.transform.position == Vector3(1, 2, 3)


@pytest.mark.parametrize(
    ("source", "name", "message"),
    [
        ("model://sun", None, "a light named 'sun' is already in the world"),  # the world's
        ("model://sun", "lamp", "a light named 'lamp' is already in the world"),  # inserted
        ("model://sun", "ground_plane", "a model named 'ground_plane' is already in the world"),
        (BALL, "lamp", "a light named 'lamp' is already in the world"),  # one namespace
        ("model://sun", "a::b", "invalid light name 'a::b'"),
    ],
)
def test_a_taken_name_is_refused_and_the_world_is_unchanged(
    corpus: Path, source: str, name: str | None, message: str
) -> None:
    world = moving_world(corpus)
    world.insert_model("model://sun", name="lamp")
    before, model, nlight = snapshot(world), world.model, world.model.nlight
    with pytest.raises(SimulationError, match=f"^{message}$"):
        world.insert_model(source, name=name)
    assert snapshot(world) == before
    assert world.model is model and world.model.nlight == nlight == 2
    assert world.light_names() == ["sun", "lamp"]
    assert world.model_names() == ["ground_plane", "ball"]
    world.step(10)  # and it still runs
    assert world.time > 0


def test_a_light_that_fails_to_build_leaves_nothing_behind(corpus: Path) -> None:
    world = moving_world(corpus)
    before, model = snapshot(world), world.model
    with pytest.raises(KeyError):
        world.insert_model(Light(name="odd", type="laser"))
    assert snapshot(world) == before and world.model is model
    assert world.light_names() == ["sun"] and world.spec.light("odd") is None
    assert world.insert_model(Light(name="odd", type="point")) == "odd"  # the name is free
    assert world.model.nlight == 2


def test_other_models_keep_their_state_bitwise(corpus: Path) -> None:
    world = moving_world(corpus)
    assert np.abs(world.data.qvel).max() > 0.5  # the ball is moving
    twin = world.fork()
    before = snapshot(world)
    world.insert_model("model://sun", name="lamp")
    assert snapshot(world) == before
    world.step(200)
    twin.step(200)  # a light changes no physics
    assert snapshot(world) == snapshot(twin)


def test_delete_removes_an_inserted_light_and_a_world_files_light(corpus: Path) -> None:
    world = moving_world(corpus)
    world.insert_model("model://sun", name="lamp")
    assert world.model.nlight == 2
    before = snapshot(world)
    world.delete_model("lamp")  # Gazebo's entity delete
    assert world.model.nlight == 1 and world.light_names() == ["sun"]
    assert light_id(world, "lamp") == -1 and snapshot(world) == before
    world.delete_light("sun")
    assert world.model.nlight == 0 and world.light_names() == []
    assert snapshot(world) == before and world.model_names() == ["ground_plane", "ball"]
    with pytest.raises(SimulationError, match="no model named 'lamp'"):
        world.delete_model("lamp")
    with pytest.raises(SimulationError, match="no light named 'sun'"):
        world.delete_light("sun")
    assert world.insert_model("model://sun") == "sun"  # the name can be used again
    assert world.model.nlight == 1


def test_a_fork_keeps_inserted_lights_and_they_are_its_own(corpus: Path) -> None:
    world = moving_world(corpus)
    world.insert_model("model://sun", Vector3(1, 1, 5), name="lamp")
    fork = world.fork()
    assert fork.light_names() == ["sun", "lamp"] and fork.model.nlight == 2
    np.testing.assert_array_equal(fork.model.light_pos[light_id(fork, "lamp")], [1, 1, 5])
    assert [li.name for li in fork.to_sdf().lights] == ["sun", "lamp"]
    fork.delete_model("lamp")
    assert fork.model.nlight == 1
    assert world.light_names() == ["sun", "lamp"] and world.model.nlight == 2


def test_the_snapshot_holds_the_lights_and_reloads(corpus: Path, tmp_path: Path) -> None:
    world = moving_world(corpus)
    world.insert_model("model://sun", Pose.from_xyz_rpy(1, 2, 3, 0, 0, 1), name="lamp")
    world.delete_light("sun")
    sdf = world.to_sdf()
    assert [li.name for li in sdf.lights] == ["lamp"]
    path = tmp_path / "saved.world"
    path.write_text(write(sdf))
    assert '<light name="lamp" type="directional">' in path.read_text()
    reloaded = World(load_world(path))
    assert reloaded.light_names() == ["lamp"] and reloaded.model.nlight == 1
    assert reloaded.model_names() == ["ground_plane", "ball"]
    i, j = light_id(world, "lamp"), light_id(reloaded, "lamp")
    np.testing.assert_allclose(reloaded.model.light_pos[j], world.model.light_pos[i], atol=1e-9)
    np.testing.assert_allclose(reloaded.model.light_dir[j], world.model.light_dir[i], atol=1e-9)
    assert bool(reloaded.model.light_castshadow[j])


@pytest.mark.parametrize(
    ("text", "found"),
    [
        ('<sdf version="1.6"></sdf>', "found 0 <model> and 0 <light> elements"),
        (
            '<sdf version="1.6"><light name="a" type="point"/><light name="b" type="point"/></sdf>',
            "found 0 <model> and 2 <light> elements",
        ),
    ],
)
def test_a_file_with_neither_one_model_nor_one_light_is_an_error(
    tmp_path: Path, text: str, found: str
) -> None:
    world = World()
    path = tmp_path / "nothing.sdf"
    path.write_text(text)
    with pytest.raises(SDFError) as caught:
        world.insert_model(path)
    message = str(caught.value)
    assert message == f"{path}: expected one <model> or one <light>, {found}"
    assert "\n" not in message and isinstance(caught.value, RevolveError)
    assert world.light_names() == ["sun"] and world.model.nlight == 1
