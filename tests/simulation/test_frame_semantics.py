"""SDF 1.7–1.9 frame semantics as the compiled MuJoCo model sees them: world-level
``relative_to``, ``placement_frame``, joints to frames and nested models, bare include URIs,
collisions without geometry and collision poses relative to other frames."""

from __future__ import annotations

import math
from pathlib import Path

import mujoco
import numpy as np
import pytest

from pyrevolve.SDF import parse_string
from pyrevolve.SDF.math import Pose, Vector3
from pyrevolve.simulation.world import World

HALF_PI = math.pi / 2


def body_xpos(world: World, name: str) -> np.ndarray:
    return world.data.xpos[world.model.body(name).id].copy()


def test_world_models_relative_to_models_and_frames() -> None:
    world = World(
        parse_string(f"""<sdf version="1.8"><world name="w">
        <frame name="spot"><pose>10 0 0 0 0 {HALF_PI!r}</pose></frame>
        <model name="a"><static>true</static><pose relative_to="spot">1 0 0 0 0 0</pose>
          <link name="l"/><frame name="top" attached_to="l"><pose>0 0 2 0 0 0</pose></frame>
        </model>
        <model name="b"><static>true</static><pose relative_to="a::top">0 1 0 0 0 0</pose>
          <link name="l"/></model>
        </world></sdf>""").worlds[0]
    )
    # a: 1 along spot's x, which the yaw turns into world y
    np.testing.assert_allclose(body_xpos(world, "a::l"), [10, 1, 0], atol=1e-12)
    # b: 2 above a, then 1 along a's y, which is world -x
    np.testing.assert_allclose(body_xpos(world, "b::l"), [9, 1, 2], atol=1e-12)
    np.testing.assert_allclose(world.model_pose("b").position.to_array(), [9, 1, 2], atol=1e-12)


TABLE = """<sdf version="1.8"><model name="table" placement_frame="foot">
  <link name="top"><pose>0 0 1 0 0 0</pose>
    <collision name="c"><geometry><box><size>1 1 0.1</size></box></geometry></collision>
  </link>
  <frame name="foot" attached_to="top"><pose>0.5 0 -1 0 0 0</pose></frame>
</model></sdf>"""


def test_placement_frame_of_an_include(tmp_path: Path) -> None:
    folder = tmp_path / "table"
    folder.mkdir()
    (folder / "model.sdf").write_text(TABLE)
    sdf = f"""<sdf version="1.8"><world name="w">
      <include><uri>model://table</uri><name>t1</name><pose>2 0 0 0 0 0</pose></include>
      <include><uri>model://table</uri><name>t2</name><pose>0 3 0 0 0 {HALF_PI!r}</pose>
        <placement_frame>top</placement_frame></include>
    </world></sdf>"""
    world = World(parse_string(sdf, model_path=[tmp_path]).worlds[0])
    # t1: its foot (0.5 0 0 from the model frame, after the top's 1 m) lands at (2, 0, 0)
    np.testing.assert_allclose(body_xpos(world, "t1::top"), [1.5, 0, 1], atol=1e-12)
    # t2: the include's placement_frame replaces the model's: the top lands at the pose
    np.testing.assert_allclose(body_xpos(world, "t2::top"), [0, 3, 0], atol=1e-12)


def test_inserting_a_model_with_a_pose_places_its_placement_frame() -> None:
    world = World()
    world.insert_model(TABLE, Pose.from_xyz_rpy(0, 0, 0, 0, 0, HALF_PI))
    # the foot at the origin, turned 90°: the top is 0.5 along -y and 1 up
    np.testing.assert_allclose(body_xpos(world, "table::top"), [0, -0.5, 1], atol=1e-12)
    world.insert_model(TABLE, name="default_pose")  # its own <pose> (zero) places the foot
    np.testing.assert_allclose(body_xpos(world, "default_pose::top"), [-0.5, 0, 1], atol=1e-12)
    snapshot = World(world.to_sdf())  # saved at the model frame, without placement_frame
    np.testing.assert_allclose(body_xpos(snapshot, "table::top"), [0, -0.5, 1], atol=1e-9)


def test_joint_to_a_frame_moves_the_link_the_frame_is_attached_to() -> None:
    """SDF 1.8: a joint's child may be a frame; the joint moves the frame's link and sits at
    the frame (its pose defaults to the child frame)."""
    world = World()
    world.insert_model(
        """<sdf version="1.8"><model name="m"><pose>0 0 2 0 0 0</pose>
        <link name="base"><inertial><mass>1000</mass></inertial></link>
        <link name="bob"><pose>0 0 -1 0 0 0</pose><inertial><mass>1</mass>
          <inertia><ixx>1e-6</ixx><iyy>1e-6</iyy><izz>1e-6</izz></inertia></inertial></link>
        <frame name="pivot" attached_to="bob"><pose>0 0 1 0 0 0</pose></frame>
        <joint name="fix" type="fixed"><parent>world</parent><child>base</child></joint>
        <joint name="swing" type="revolute"><parent>base</parent><child>pivot</child>
          <axis><xyz>0 1 0</xyz></axis></joint>
        </model></sdf>"""
    )
    joint = world.model.joint("m::swing")
    assert world.model.jnt_bodyid[joint.id] == world.model.body("m::bob").id
    np.testing.assert_allclose(world.model.jnt_pos[joint.id], [0, 0, 1], atol=1e-12)
    # a point mass on a 1 m rod: small-angle period 2π√(l/g)
    world.data.joint("m::swing").qpos[0] = 0.05
    mujoco.mj_forward(world.model, world.data)
    crossings, last, t0 = [], world.joint_position("m", "swing")[0], world.time
    while world.time - t0 < 5.0:
        world.step()
        angle = world.joint_position("m", "swing")[0]
        if last > 0 >= angle:
            crossings.append(world.time)
        last = angle
    period = float(np.mean(np.diff(crossings)))
    assert period == pytest.approx(2 * math.pi * math.sqrt(1 / 9.8), rel=0.01)


def test_joint_to_a_nested_model_moves_its_canonical_link() -> None:
    world = World()
    world.insert_model(
        """<sdf version="1.8"><model name="m">
        <link name="base"/>
        <model name="arm" canonical_link="lower"><pose>1 0 0 0 0 0</pose>
          <link name="upper"/><link name="lower"><pose>0 0 1 0 0 0</pose></link>
        </model>
        <joint name="j" type="fixed"><parent>base</parent><child>arm</child></joint>
        </model></sdf>""",
        Vector3(0, 0, 3),
    )
    base, lower = world.model.body("m::base"), world.model.body("m::arm::lower")
    assert world.model.body_parentid[lower.id] == base.id  # welded into the base's body
    assert world.model.body_parentid[world.model.body("m::arm::upper").id] == 0  # free


def test_bare_include_uri_is_found_on_the_model_path(corpus: Path, tmp_path: Path) -> None:
    world_file = tmp_path / "w.sdf"
    world_file.write_text(
        """<sdf version="1.7"><world name="w">
        <include><uri>wood_cube_10cm</uri><pose>0 0 1 0 0 0</pose></include>
        </world></sdf>"""
    )
    world = World(world_file, model_path=[corpus])
    assert world.model_names() == ["wood_cube_10cm"]
    with pytest.raises(Exception, match="wood_cube_10cm"):
        World(world_file, model_path=[tmp_path])  # not next to the file, not on the path


def test_collision_without_geometry_is_empty(recwarn: pytest.WarningsRecorder) -> None:
    model = parse_string(
        """<sdf version="1.7"><model name="m"><link name="l"><collision name="c"/>
        <visual name="v"/></link></model></sdf>"""
    ).models[0]
    world = World()
    world.insert_model(model)
    assert world.model.body("m::l").geomnum[0] == 0  # nothing to collide with or draw


def test_collision_pose_relative_to_another_frame() -> None:
    world = World()
    world.insert_model(
        """<sdf version="1.8"><model name="m"><static>true</static>
        <link name="l"><pose>1 0 0 0 0 0</pose>
          <collision name="c"><pose relative_to="marker">0 0 0 0 0 0</pose>
            <geometry><sphere><radius>0.1</radius></sphere></geometry></collision></link>
        <frame name="marker"><pose>0 2 3 0 0 0</pose></frame>
        </model></sdf>"""
    )
    geom = world.model.geom("m::l::c")
    np.testing.assert_allclose(world.data.geom_xpos[geom.id], [0, 2, 3], atol=1e-12)
