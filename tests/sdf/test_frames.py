"""Pose frame semantics, checked against libsdformat's worked examples (sdformat.org, "Pose
frame semantics")."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from pyrevolve.errors import SDFError
from pyrevolve.SDF import elements as E
from pyrevolve.SDF import parse_file, parse_string, write
from pyrevolve.SDF.frames import FrameGraph, resolve_model_frames, resolve_world_frames
from pyrevolve.SDF.math import Pose, Quaternion

HALF_PI = math.pi / 2

# test/sdf/model_joint_relative_to.sdf (SDF 1.7), as libsdformat's own test gives it
MODEL_JOINT_RELATIVE_TO = f"""<?xml version="1.0"?>
<sdf version="1.7">
  <model name="model_joint_relative_to">
    <link name="P1"><pose>1 0 0 0 {HALF_PI!r} 0</pose></link>
    <link name="C1"><pose>2 0 0 0 {-HALF_PI!r} 0</pose></link>
    <joint name="J1" type="revolute">
      <pose relative_to="">0 0 1 0 0 0</pose>
      <parent>P1</parent>
      <child>C1</child>
      <axis><xyz>0 0 1</xyz></axis>
    </joint>
    <link name="P2"><pose>3 0 0 0 {HALF_PI!r} 0</pose></link>
    <joint name="J2" type="revolute">
      <pose relative_to="P2">0 0 2 0 0 0</pose>
      <parent>P2</parent>
      <child>C2</child>
      <axis><xyz>0 0 1</xyz></axis>
    </joint>
    <link name="C2"><pose relative_to="J2">4 0 0 0 0 0</pose></link>
  </model>
</sdf>
"""


def expect(pose: Pose, *xyz_rpy: float) -> None:
    expected = Pose.from_xyz_rpy(*xyz_rpy)
    assert pose.position.to_array() == pytest.approx(expected.position.to_array(), abs=1e-12)
    assert pose.rotation.is_close(expected.rotation, 1e-12), (pose.rpy, xyz_rpy[3:])


@pytest.fixture
def joint_model() -> E.Model:
    return parse_string(MODEL_JOINT_RELATIVE_TO).models[0]


def test_model_joint_relative_to(joint_model: E.Model) -> None:
    frames = resolve_model_frames(joint_model)
    assert set(frames) == {"P1", "C1", "J1", "P2", "J2", "C2"}
    expect(frames["J1"], 1, 0, 0, 0, -HALF_PI, 0)
    expect(frames["J2"], 5, 0, 0, 0, HALF_PI, 0)
    expect(frames["C2"], 5, 0, -4, 0, HALF_PI, 0)
    expect(frames["P1"], 1, 0, 0, 0, HALF_PI, 0)
    expect(frames["C1"], 2, 0, 0, 0, -HALF_PI, 0)


def test_written_model_resolves_the_same(joint_model: E.Model) -> None:
    again = parse_string(write(joint_model)).models[0]
    assert again == joint_model
    for name, pose in resolve_model_frames(again).items():
        assert pose.is_close(resolve_model_frames(joint_model)[name], 1e-12)


def test_axis_expressed_in_example() -> None:
    """model_joint_axis_expressed_in.sdf: J1's own-frame axis (0 0 1) is (-1 0 0) in the model."""
    frames = resolve_model_frames(parse_string(MODEL_JOINT_RELATIVE_TO).models[0])
    axis = frames["J1"].rotation.rotate(E.JointAxis().xyz)
    assert axis.to_array() == pytest.approx([-1, 0, 0], abs=1e-12)


def test_frames_attached_to_and_relative_to() -> None:
    model = parse_string(f"""<sdf version="1.7"><model name="m">
        <link name="base"><pose>0 0 1 0 0 {HALF_PI!r}</pose></link>
        <frame name="F1" attached_to="base"><pose>1 0 0 0 0 0</pose></frame>
        <frame name="F2" attached_to="base"><pose relative_to="__model__">1 0 0 0 0 0</pose></frame>
        <frame name="F3"><pose relative_to="F1">0 0 1 0 0 0</pose></frame>
        <link name="tool"><pose relative_to="F3"/></link>
        </model></sdf>""").models[0]
    frames = resolve_model_frames(model)
    expect(frames["F1"], 0, 1, 1, 0, 0, HALF_PI)  # the base's yaw turns x into y
    expect(frames["F2"], 1, 0, 0, 0, 0, 0)
    expect(frames["F3"], 0, 1, 2, 0, 0, HALF_PI)
    expect(frames["tool"], 0, 1, 2, 0, 0, HALF_PI)


def test_nested_model_frames() -> None:
    model = parse_string("""<sdf version="1.7"><model name="outer">
        <link name="base"/>
        <model name="nested">
          <pose>1 0 0 0 0 1.5707963267948966</pose>
          <link name="link"><pose>1 0 0 0 0 0</pose></link>
          <model name="deeper"><pose>0 1 0 0 0 0</pose><link name="tip"/></model>
        </model>
        <joint name="j" type="fixed"><parent>base</parent><child>nested::link</child></joint>
        <frame name="F"><pose relative_to="nested::link">0 0 1 0 0 0</pose></frame>
        </model></sdf>""").models[0]
    assert [n for n, _ in model.all_links()] == ["base", "nested::link", "nested::deeper::tip"]
    frames = resolve_model_frames(model)
    expect(frames["nested"], 1, 0, 0, 0, 0, HALF_PI)
    expect(frames["nested::link"], 1, 1, 0, 0, 0, HALF_PI)
    expect(frames["nested::deeper"], 0, 0, 0, 0, 0, HALF_PI)
    expect(frames["nested::deeper::tip"], 0, 0, 0, 0, 0, HALF_PI)
    expect(frames["j"], 1, 1, 0, 0, 0, HALF_PI)  # a joint sits at its child link by default
    expect(frames["F"], 1, 1, 1, 0, 0, HALF_PI)


def test_included_models_resolve(corpus: Path) -> None:
    model = parse_file(corpus / "simple_arm_gripper", model_path=[corpus]).models[0]
    frames = resolve_model_frames(model)
    assert "simple_arm::arm_wrist_roll" in frames and "simple_gripper::palm" in frames
    joint = frames["arm_gripper_joint"]
    assert joint.is_close(frames["simple_gripper::riser"])


def test_world_frames(corpus: Path) -> None:
    world = parse_string(f"""<sdf version="1.7"><world name="w">
        <frame name="spot"><pose>10 0 0 0 0 {HALF_PI!r}</pose></frame>
        <frame name="above" attached_to="spot"><pose>0 0 1 0 0 0</pose></frame>
        <model name="a"><pose relative_to="spot">1 0 0 0 0 0</pose><link name="l"/></model>
        <model name="b"><pose relative_to="a">0 0 2 0 0 0</pose><link name="l"/></model>
        <model name="c"><pose>0 0 3 0 0 0</pose><link name="l"/></model>
        </world></sdf>""").worlds[0]
    frames = resolve_world_frames(world)
    expect(frames["spot"], 10, 0, 0, 0, 0, HALF_PI)
    expect(frames["above"], 10, 0, 1, 0, 0, HALF_PI)
    expect(frames["a"], 10, 1, 0, 0, 0, HALF_PI)
    expect(frames["b"], 10, 1, 2, 0, 0, HALF_PI)
    expect(frames["c"], 0, 0, 3, 0, 0, 0)
    mud = parse_file(corpus / "worlds" / "mud.world", model_path=[corpus]).worlds[0]
    mud_frames = resolve_world_frames(mud)
    assert mud_frames["pendulum_thick_mud"].position.x == -2.0
    assert mud_frames["mud_pit_thick"].position.z == 1.0


def test_world_frame_errors() -> None:
    world = E.World(
        models=(
            E.Model("a", E.FramedPose(relative_to="b"), links=(E.Link("l"),)),
            E.Model("b", E.FramedPose(relative_to="a"), links=(E.Link("l"),)),
        )
    )
    with pytest.raises(SDFError, match="world 'default': pose frames form a cycle"):
        resolve_world_frames(world)
    lost = E.World(frames=(E.Frame("f", attached_to="ghost"),))
    with pytest.raises(SDFError, match="frame 'f' is relative to unknown frame 'ghost'"):
        resolve_world_frames(lost)


def test_frame_name_clashes() -> None:
    # as libsdformat does for files before 1.7, a frame or joint that reuses a link's name is
    # renamed (name_frame / name_joint); two links, or a link and a nested model, are an error
    renamed = E.Model(
        "m",
        links=(E.Link("x", E.FramedPose(1, 0, 0)),),
        frames=(E.Frame("x", pose=E.FramedPose(0, 2, 0)),),
    )
    frames = resolve_model_frames(renamed)
    assert frames["x"].position.x == 1.0 and frames["x_frame"].position.y == 2.0
    clash = E.Model("m", links=(E.Link("x"),), models=(E.Model("x", links=(E.Link("l"),)),))
    with pytest.raises(SDFError, match=r"frame name 'x' .* is used twice"):
        resolve_model_frames(clash)
    twice = E.Model("m", links=(E.Link("l"),), frames=(E.Frame("f"), E.Frame("f")))
    with pytest.raises(SDFError, match="frame name 'f' is used twice"):
        resolve_model_frames(twice)


def test_longer_cycle_through_a_joint() -> None:
    model = E.Model(
        "m",
        links=(
            E.Link("a", E.FramedPose(relative_to="j")),
            E.Link("b", E.FramedPose(relative_to="a")),
        ),
        joints=(E.Joint("j", "fixed", "a", "b"),),  # j is at its child b, b relative to a
    )
    with pytest.raises(SDFError, match="cycle"):
        resolve_model_frames(model)


def test_frame_graph_direct() -> None:
    graph = FrameGraph("test", "root")
    graph.add("a", Pose.from_xyz_rpy(1, 0, 0, 0, 0, HALF_PI), "root", "frame")
    graph.add("b", E.FramedPose(1, 0, 0), "a", "frame")
    assert "a" in graph and "root" in graph and "c" not in graph
    assert graph.resolve("b").position.to_array() == pytest.approx([1, 1, 0])
    assert graph.resolve("b").rotation.is_close(Quaternion.from_rpy(0, 0, HALF_PI))
    with pytest.raises(SDFError, match="unknown frame 'c'"):
        graph.resolve("c")
