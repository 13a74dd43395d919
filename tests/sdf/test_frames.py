"""Pose frame semantics, checked against libsdformat's worked examples (sdformat.org, "Pose
frame semantics")."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from pyrevolve.errors import SDFError, SDFWarning
from pyrevolve.SDF import elements as E
from pyrevolve.SDF import parse_file, parse_string, validate, write
from pyrevolve.SDF.frames import (
    model_frame_graph,
    model_placement,
    resolve_model_frames,
    resolve_world_frames,
    world_frame_graph,
)
from pyrevolve.SDF.math import Pose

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
    with pytest.raises(SDFError, match=r"world 'default': relative_to cycle: a -> b -> a"):
        resolve_world_frames(world)
    lost = E.World(frames=(E.Frame("f", attached_to="ghost"),))
    with pytest.raises(SDFError, match="frame 'f' is relative to unknown frame 'ghost'"):
        resolve_world_frames(lost)
    # validation reports the cycle once, and the unknown attached_to once
    problems = validate(E.SDFRoot(worlds=(world,)))
    assert problems == [
        "/sdf/world[default]/model[a]: relative_to cycle: a -> b -> a",
    ], problems
    assert validate(E.SDFRoot(worlds=(lost,))) == [
        "/sdf/world[default]/frame[f]: frame 'f' is attached to unknown frame 'ghost'"
    ]


def test_frame_name_clashes() -> None:
    # from SDF 1.7 links, joints, frames and nested models share one namespace
    twice = E.Model("m", links=(E.Link("x"),), frames=(E.Frame("x"),))
    assert validate(E.SDFRoot(models=(twice,))) == [
        "/sdf/model[m]/frame[x]: frame name 'x' is not unique"
    ]
    clash = E.Model("m", links=(E.Link("x"),), models=(E.Model("x", links=(E.Link("l"),)),))
    assert validate(E.SDFRoot(models=(clash,))) == [
        "/sdf/model[m]/link[x]: link name 'x' is not unique"
    ]


def test_older_files_rename_clashing_joints() -> None:
    # as libsdformat does for files before 1.7: a joint reusing a link's name is renamed
    with pytest.warns(SDFWarning, match="renamed 'x_joint'"):
        model = parse_string("""<sdf version="1.6"><model name="m">
            <link name="x"><pose>1 0 0 0 0 0</pose></link><link name="y"/>
            <joint name="x" type="fixed"><parent>x</parent><child>y</child></joint>
            </model></sdf>""").models[0]
    assert [j.name for j in model.joints] == ["x_joint"]
    frames = resolve_model_frames(model)
    assert frames["x"].position.x == 1.0 and frames["x_joint"].position.x == 0.0
    with pytest.raises(SDFError, match="joint name 'x' is not unique"):
        parse_string("""<sdf version="1.7"><model name="m">
            <link name="x"/><link name="y"/>
            <joint name="x" type="fixed"><parent>x</parent><child>y</child></joint>
            </model></sdf>""")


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


def test_joint_ends_name_frames_and_nested_models() -> None:
    """SDF 1.8: a joint's parent and child may be frames or nested models; the joint moves the
    link each is attached to, and its pose defaults to the child frame."""
    model = parse_string(f"""<sdf version="1.8"><model name="m">
        <link name="base"/>
        <model name="arm"><pose>0 0 1 0 0 0</pose><link name="upper"/><link name="lower">
          <pose>0 0 0.5 0 0 0</pose></link></model>
        <frame name="tip" attached_to="arm::lower"><pose>0 0 0.2 0 0 {HALF_PI!r}</pose></frame>
        <joint name="j1" type="fixed"><parent>base</parent><child>arm</child></joint>
        <joint name="j2" type="revolute"><parent>base</parent><child>tip</child></joint>
        </model></sdf>""").models[0]
    graph = model_frame_graph(model)
    assert graph.link_of(graph.end_key("", "arm")) == "arm::upper"  # canonical: first link
    assert graph.link_of(graph.end_key("", "tip")) == "arm::lower"
    expect(graph.resolve("j1"), 0, 0, 1, 0, 0, 0)  # at the nested model's frame
    expect(graph.resolve("j2"), 0, 0, 1.7, 0, 0, HALF_PI)  # at the frame, not at its link


def test_placement_frame() -> None:
    """The pose of a model with placement_frame is the pose of that frame."""
    world = parse_string(f"""<sdf version="1.8"><world name="w">
        <model name="table" placement_frame="leg"><pose>1 2 0 0 0 {HALF_PI!r}</pose>
          <link name="top"/><frame name="leg" attached_to="top"><pose>0.5 0 -1 0 0 0</pose>
          </frame></model>
        </world></sdf>""").worlds[0]
    frames = resolve_world_frames(world)
    # the leg lands at (1, 2, 0) turned by 90°; the model frame is 0.5 back along the
    # turned x (world y) and 1 up
    expect(frames["table::leg"], 1, 2, 0, 0, 0, HALF_PI)
    expect(frames["table"], 1, 1.5, 1, 0, 0, HALF_PI)
    model = world.models[0]
    assert model_placement(model).is_close(frames["table"], 1e-12)


def test_validate_reports_every_problem_once() -> None:
    text = """<sdf version="1.8"><model name="m" canonical_link="ghost" placement_frame="nope">
        <link name="a"><collision name="c"/><collision name="c"/><visual name="v"/>
          <visual name="v"/></link>
        <link name="__model__"/>
        <frame name="f" attached_to="nothing"/>
        <frame name="g" attached_to="h"/><frame name="h" attached_to="g"/>
        <joint name="j" type="fixed"><parent>a</parent><child>a</child></joint>
        </model></sdf>"""
    problems = validate(parse_string(text, validate=False))
    expected = [
        "collision name 'c' is not unique in the link",
        "visual name 'v' is not unique in the link",
        "link name '__model__' is reserved",
        "canonical_link 'ghost' names no link",
        "frame 'f' is attached to unknown frame 'nothing'",
        "attached_to cycle",
        "parent and child are both 'a'",
        "placement_frame 'nope' names no frame",
    ]
    for part in expected:
        assert sum(part in p for p in problems) == 1, (part, problems)
    assert all(p.startswith("<string>:") for p in problems), problems
    with pytest.raises(SDFError, match=r"collision name 'c' .* more problems: revolve check"):
        parse_string(text)


# --- `M::__model__` names, and placement frames reached through relative_to -------------------

NESTED_MODEL_FRAME_JOINTS = f"""<sdf version="1.8"><model name="m">
  <link name="base"/>
  <model name="M1"><pose>1 0 0 0 0 {HALF_PI!r}</pose>
    <link name="l1"><pose>0 1 0 0 0 0</pose></link>
    <model name="M2"><pose>0 0 1 0 0 0</pose><link name="l2"/></model>
    <joint name="inner" type="fixed"><parent>l1</parent><child>M2::__model__</child></joint>
  </model>
  <link name="arm"><pose>0 0 2 0 0 0</pose></link>
  <joint name="j_parent" type="revolute"><parent>M1::__model__</parent><child>arm</child>
    <pose>0 0 0.5 0 0 0</pose><axis><xyz expressed_in="M1::__model__">1 0 0</xyz></axis></joint>
  <joint name="j_child" type="fixed"><parent>base</parent><child>M1::__model__</child>
    <pose>0 0 1 0 0 0</pose></joint>
</model></sdf>"""


def test_joint_ends_name_a_nested_model_frame() -> None:
    """SDF 1.8: `M1::__model__` is the frame of nested model M1, the same as `M1`: a joint to
    it moves M1's canonical link, and a joint whose child it is sits at M1's frame."""
    graph = model_frame_graph(parse_string(NESTED_MODEL_FRAME_JOINTS).models[0])
    assert graph.end_key("", "M1::__model__") == "M1"
    assert graph.link_of(graph.end_key("", "M1::__model__")) == "M1::l1"
    assert graph.end_key("M1::", "M2::__model__") == "M1::M2"  # from inside M1
    assert graph.link_of(graph.end_key("M1::", "M2::__model__")) == "M1::M2::l2"
    assert "M1::__model__" in graph and "M1::M2::__model__" in graph
    assert graph.resolve("M1::__model__") == graph.resolve("M1")
    expect(graph.resolve("M1::l1"), 0, 0, 0, 0, 0, HALF_PI)  # 1 along M1's y, world -x
    expect(graph.resolve("j_parent"), 0, 0, 2.5, 0, 0, 0)  # at its child, arm
    expect(graph.resolve("j_child"), 1, 0, 1, 0, 0, HALF_PI)  # 1 above M1's frame
    expect(graph.resolve("M1::inner"), 1, 0, 1, 0, 0, HALF_PI)  # at M2's frame


MODEL_FRAME_NAMES = f"""<sdf version="1.8"><world name="w">
  <model name="m" placement_frame="M1::__model__"><pose>0 0 1 0 0 0</pose>
    <link name="base"><pose relative_to="M1::__model__">0 0 -1 0 0 0</pose></link>
    <model name="M1"><pose>1 0 0 0 0 {HALF_PI!r}</pose>
      <link name="l1"><pose>0 1 0 0 0 0</pose></link></model>
    <frame name="f" attached_to="M1::__model__"><pose relative_to="M1::__model__">0 0 3 0 0 0</pose>
    </frame>
  </model>
  <model name="other"><pose relative_to="m::M1::__model__">2 0 0 0 0 0</pose><link name="l"/>
  </model>
  <frame name="wf" attached_to="m::__model__"><pose>0 0 0.5 0 0 0</pose></frame>
</world></sdf>"""


def test_attached_to_relative_to_and_placement_frame_name_model_frames() -> None:
    """`M1::__model__` and `m::__model__` in attached_to, relative_to and placement_frame (the
    poses libsdformat 12 resolves for tests/data/sdf_semantics/accept_model_frame_nested_name)."""
    world = parse_string(MODEL_FRAME_NAMES).worlds[0]
    frames = resolve_world_frames(world)
    # M1's frame is placed at (0, 0, 1); M1 sits at (1, 0, 0) turned 90° in m, so m's frame is
    # 1 back along M1's turned x (world +y) and turned -90°
    expect(frames["m::M1"], 0, 0, 1, 0, 0, 0)
    expect(frames["m"], 0, 1, 1, 0, 0, -HALF_PI)
    expect(frames["m::base"], 0, 0, 0, 0, 0, 0)
    expect(frames["m::M1::l1"], 0, 1, 1, 0, 0, 0)
    expect(frames["m::f"], 0, 0, 4, 0, 0, 0)
    expect(frames["other"], 2, 0, 1, 0, 0, 0)
    expect(frames["wf"], 0, 1, 1.5, 0, 0, -HALF_PI)
    graph = world_frame_graph(world)
    assert graph.link_of("m::f") == "m::M1::l1"  # M1's canonical link
    assert graph.link_of("wf") == "m::base"  # m's: its first link
    assert model_placement(world.models[0]).is_close(frames["m"], 1e-12)


PLATE = f"""<sdf version="1.9"><model name="plate">
  <link name="base"><pose>0 0 0.5 0 0 0</pose></link>
  <frame name="top" attached_to="base"><pose>0 0 0.5 0 0 0</pose></frame>
  <frame name="corner"><pose relative_to="top">0.5 0.5 0 0 0 {HALF_PI!r}</pose></frame>
</model></sdf>"""


@pytest.fixture
def plate_path(tmp_path: Path) -> list[Path]:
    (tmp_path / "plate").mkdir()
    (tmp_path / "plate" / "model.sdf").write_text(PLATE)
    return [tmp_path]


def test_include_placement_frame_through_a_relative_to_chain(plate_path: list[Path]) -> None:
    """The placement frame `corner` is relative_to `top`, attached_to `base`; a model before
    the include is relative_to `corner`. X_MP comes from the included model alone, so that
    chain is no cycle (as libsdformat resolves accept_include_placement_frame_chain.sdf)."""
    world = parse_string(
        """<sdf version="1.9"><world name="w">
        <model name="before"><pose relative_to="p::corner">0 0 1 0 0 0</pose><link name="l"/>
        </model>
        <include><uri>model://plate</uri><name>p</name><placement_frame>corner</placement_frame>
          <pose>1 2 0 0 0 0</pose></include>
        <frame name="at_top" attached_to="p::top"/>
        <model name="rack"><link name="base"/>
          <model name="holder"><pose relative_to="q::corner">0 0 0.1 0 0 0</pose>
            <link name="h"/></model>
          <include><uri>model://plate</uri><name>q</name>
            <placement_frame>corner</placement_frame><pose relative_to="base">0 0 1 0 0 0</pose>
          </include>
        </model>
        </world></sdf>""",
        model_path=plate_path,
    ).worlds[0]
    assert [m.name for m in world.models] == ["before", "rack", "p"]  # includes come last
    frames = resolve_world_frames(world)
    # in the plate: corner at (0.5, 0.5, 1) turned 90°; placed at (1, 2, 0) unturned, the
    # model frame is turned -90° and (0.5, 0.5, 1) back: 0.5 along -x, 0.5 along +y, 1 down
    expect(frames["p::corner"], 1, 2, 0, 0, 0, 0)
    expect(frames["p"], 0.5, 2.5, -1, 0, 0, -HALF_PI)
    expect(frames["p::base"], 0.5, 2.5, -0.5, 0, 0, -HALF_PI)
    expect(frames["p::top"], 0.5, 2.5, 0, 0, 0, -HALF_PI)
    expect(frames["at_top"], 0.5, 2.5, 0, 0, 0, -HALF_PI)
    expect(frames["before"], 1, 2, 1, 0, 0, 0)
    expect(frames["rack::q::corner"], 0, 0, 1, 0, 0, 0)
    expect(frames["rack::holder"], 0, 0, 1.1, 0, 0, 0)
    expect(frames["rack::q"], -0.5, 0.5, 0, 0, 0, -HALF_PI)


def test_a_real_cycle_through_a_placement_frame_is_still_a_cycle(plate_path: list[Path]) -> None:
    # the included model is placed relative to a model relative to its placement frame
    outer = """<sdf version="1.9"><world name="w">
        <model name="a"><pose relative_to="p::corner">0 0 1 0 0 0</pose><link name="l"/></model>
        <include><uri>model://plate</uri><name>p</name><placement_frame>corner</placement_frame>
          <pose relative_to="a">1 2 0 0 0 0</pose></include>
        </world></sdf>"""
    problems = validate(parse_string(outer, model_path=plate_path, validate=False))
    assert problems == [
        "<string>:2: /sdf/world[w]/model[a]: "
        "relative_to cycle: a -> p::corner -> p::top -> p::base -> p -> a"
    ], problems
    with pytest.raises(SDFError, match=r"model\[a\]: relative_to cycle: a -> p::corner"):
        parse_string(outer, model_path=plate_path)
    # the placement frame is in a cycle inside the model
    inner = """<sdf version="1.9"><world name="w"><model name="m" placement_frame="f">
        <link name="l"/>
        <frame name="f"><pose relative_to="g">1 0 0 0 0 0</pose></frame>
        <frame name="g"><pose relative_to="f">0 1 0 0 0 0</pose></frame>
        </model></world></sdf>"""
    problems = validate(parse_string(inner, validate=False))
    assert problems == [
        "<string>:1: /sdf/world[w]/model[m]: relative_to cycle: m::f -> m::g -> m::f"
    ], problems
    with pytest.raises(SDFError, match="relative_to cycle: f -> g -> f"):
        model_placement(parse_string(inner, validate=False).worlds[0].models[0])


def test_placement_frames_that_lead_into_each_other_are_a_cycle() -> None:
    """X's placement frame j2 is a joint at W's link (a joint may name a link fully scoped, as
    files before 1.8 do), W is relative to Y's link and Y's placement frame jy is a joint at
    X's link: placing X needs Y placed, which needs X placed: a cycle, not endless recursion."""
    model = E.Model(
        "m",
        models=(
            E.Model("W", E.FramedPose(relative_to="Y::q"), links=(E.Link("w"),)),
            E.Model("X", placement_frame="j2", links=(E.Link("xl"),),
                    joints=(E.Joint("j2", "fixed", "xl", "W::w"),)),
            E.Model("Y", placement_frame="jy", links=(E.Link("q"),),
                    joints=(E.Joint("jy", "fixed", "q", "X::xl"),)),
        ),
    )  # fmt: skip
    with pytest.raises(SDFError, match="relative_to cycle through placement_frame of model"):
        resolve_model_frames(model)
    problems = validate(E.SDFRoot(models=(model,)))
    assert any("relative_to cycle through placement_frame" in p for p in problems), problems
