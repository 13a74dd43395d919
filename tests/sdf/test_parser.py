"""The parser: spec defaults per version, version normalisation, includes, and bad input."""

from __future__ import annotations

import math
import re
import warnings
from pathlib import Path

import pytest

from pyrevolve.errors import SDFError, SDFWarning
from pyrevolve.SDF import elements as E
from pyrevolve.SDF import load_model, load_world, parse, parse_file, parse_string
from pyrevolve.SDF.frames import resolve_model_frames
from pyrevolve.SDF.math import Vector3
from pyrevolve.SDF.resolver import ModelPath, best_model_file


def model_sdf(version: str, body: str) -> str:
    return f'<sdf version="{version}"><model name="m">{body}</model></sdf>'


def one_model(version: str, body: str) -> E.Model:
    return parse_string(model_sdf(version, body)).models[0]


REVOLUTE = """<link name="a"/><link name="b"/>
<joint name="j" type="revolute"><parent>a</parent><child>b</child>{axis}</joint>"""


def axis_of(version: str, axis: str) -> E.JointAxis:
    model = one_model(version, REVOLUTE.format(axis=axis))
    assert model.joint("j").axis is not None
    return model.joint("j").axis


# --- defaults ------------------------------------------------------------------------------------


def test_link_without_inertial_is_one_kilogram_unit_inertia() -> None:
    link = one_model("1.6", '<link name="l"/>').link("l")
    assert link.inertial.mass == 1.0
    inertia = link.inertial.inertia
    assert (inertia.ixx, inertia.iyy, inertia.izz) == (1.0, 1.0, 1.0)
    assert (inertia.ixy, inertia.ixz, inertia.iyz) == (0.0, 0.0, 0.0)
    assert link.gravity and not link.kinematic and not link.self_collide


def test_mass_without_inertia_keeps_unit_inertia(corpus: Path) -> None:
    link = one_model("1.5", '<link name="l"><inertial><mass>5</mass></inertial></link>').link("l")
    assert link.inertial.mass == 5.0
    assert link.inertial.inertia == E.Inertia(1.0, 1.0, 1.0)
    # mj_mech relies on this: every link has only a <mass>
    mech = parse_file(corpus / "mj_mech").models[0]
    assert all(link.inertial.inertia == E.Inertia() for _, link in mech.all_links())
    assert sum(link.inertial.mass for _, link in mech.all_links()) == pytest.approx(1.0)


def test_world_without_physics_gets_defaults(corpus: Path) -> None:
    world = load_world(corpus / "worlds" / "simple_arm.world", model_path=[corpus])
    assert world.physics.max_step_size == 0.001
    assert world.physics.type == "ode"
    assert world.physics.real_time_factor == 1.0
    assert world.gravity == Vector3(0, 0, -9.8)
    bare = parse_string('<sdf version="1.6"><world name="w"/></sdf>').worlds[0]
    assert bare.physics == E.Physics() and bare.gravity == Vector3(0, 0, -9.8)
    assert bare.scene == E.Scene()


def test_1_4_gravity_under_physics_is_read() -> None:
    world = parse_string("""<sdf version="1.4"><world name="w">
        <physics type="ode"><max_step_size>0.002</max_step_size><gravity>0 0 -10</gravity>
        </physics></world></sdf>""").worlds[0]
    assert world.gravity == Vector3(0, 0, -10)
    assert world.physics.max_step_size == 0.002


def test_1_6_gravity_under_world_is_read() -> None:
    world = parse_string("""<sdf version="1.6"><world name="w"><gravity>0 1 -3.7</gravity>
        <physics name="p" default="true" type="ode"><real_time_factor>2</real_time_factor>
        </physics></world></sdf>""").worlds[0]
    assert world.gravity == Vector3(0, 1, -3.7)
    assert world.physics.name == "p" and world.physics.real_time_factor == 2.0


def test_default_physics_profile_is_chosen() -> None:
    world = parse_string("""<sdf version="1.6"><world name="w">
        <physics name="slow" type="ode"><max_step_size>0.01</max_step_size></physics>
        <physics name="fast" default="true" type="ode"><max_step_size>0.0005</max_step_size>
        </physics></world></sdf>""").worlds[0]
    assert (world.physics.name, world.physics.max_step_size) == ("fast", 0.0005)


def test_joint_limit_defaults_per_version() -> None:
    old = axis_of("1.6", "<axis><xyz>0 0 1</xyz></axis>")
    assert (old.lower, old.upper, old.effort, old.velocity) == (-1e16, 1e16, -1.0, -1.0)
    new = axis_of("1.10", "<axis><xyz>0 0 1</xyz></axis>")
    assert (new.lower, new.upper) == (-math.inf, math.inf)
    assert (new.effort, new.velocity) == (math.inf, math.inf)
    # a partly given <limit> gets the same per-version defaults
    partial = axis_of("1.10", "<axis><xyz>0 0 1</xyz><limit><lower>-1</lower></limit></axis>")
    assert (partial.lower, partial.upper) == (-1.0, math.inf)
    assert not old.limited and not new.limited and not partial.limited
    assert axis_of("1.6", "<axis><limit><lower>-1</lower><upper>2</upper></limit></axis>").limited


def test_collide_bitmask_default_per_version() -> None:
    collision = (
        '<link name="l"><collision name="c"><geometry><sphere/></geometry></collision></link>'
    )
    assert one_model("1.4", collision).link("l").collisions[0].surface.collide_bitmask == 1
    assert one_model("1.5", collision).link("l").collisions[0].surface.collide_bitmask == 0xFFFF
    hexed = collision.replace(
        "</geometry>",
        "</geometry><surface><contact><collide_bitmask>0xAB</collide_bitmask></contact></surface>",
    )
    assert one_model("1.4", hexed).link("l").collisions[0].surface.collide_bitmask == 0xAB


def test_surface_and_material_values(corpus: Path) -> None:
    ground = parse_file(corpus / "ground_plane").models[0]
    collision = ground.links[0].collisions[0]
    assert isinstance(collision.geometry, E.Plane)
    assert (collision.surface.mu, collision.surface.mu2) == (100.0, 50.0)
    material = ground.links[0].visuals[0].material
    assert material is not None and material.script_name == "Gazebo/Grey"
    assert material.script_uris == ("file://media/materials/scripts/gazebo.material",)
    ball = parse_file(corpus / "cricket_ball").models[0].links[0]
    assert ball.collisions[0].surface.kp == 1e5 and ball.collisions[0].surface.kd == 100.0


def test_sun_light(corpus: Path) -> None:
    sun = parse_file(corpus / "sun").lights[0]
    assert (sun.name, sun.type, sun.cast_shadows) == ("sun", "directional", True)
    assert sun.pose.z == 10.0
    assert sun.direction == Vector3(-0.5, 0.1, -0.9)
    assert sun.diffuse == (0.8, 0.8, 0.8, 1.0)
    assert sun.attenuation_range == 1000.0


# --- version normalisation -----------------------------------------------------------------------


def test_1_4_axis_is_in_the_model_frame() -> None:
    assert axis_of("1.4", "<axis><xyz>1 0 0</xyz></axis>").expressed_in == "__model__"


def test_1_5_axis_default_is_the_joint_frame() -> None:
    assert axis_of("1.5", "<axis><xyz>1 0 0</xyz></axis>").expressed_in == ""
    flagged = "<axis><xyz>1 0 0</xyz><use_parent_model_frame>true</use_parent_model_frame></axis>"
    assert axis_of("1.5", flagged).expressed_in == "__model__"
    assert axis_of("1.6", flagged.replace("true", "1")).expressed_in == "__model__"
    off = flagged.replace("true", "false")
    assert axis_of("1.6", off).expressed_in == ""


def test_1_7_expressed_in_is_kept() -> None:
    axis = axis_of("1.7", '<axis><xyz expressed_in="a">0 1 0</xyz></axis>')
    assert axis.expressed_in == "a" and axis.xyz == Vector3(0, 1, 0)
    assert axis_of("1.7", "<axis><xyz>0 1 0</xyz></axis>").expressed_in == ""
    # use_parent_model_frame is not a 1.7 element: there only expressed_in counts
    legacy = "<axis><xyz>0 1 0</xyz><use_parent_model_frame>true</use_parent_model_frame></axis>"
    assert axis_of("1.7", legacy).expressed_in == ""


def test_corpus_axes(corpus: Path) -> None:
    pioneer = parse_file(corpus / "pioneer2dx").models[0]
    assert pioneer.joint("left_wheel_hinge").axis.expressed_in == "__model__"
    cart = parse_file(corpus / "cart_front_steer").models[0]
    steer = cart.joint("wheel_front_left_steer_spin")
    assert steer.type == "universal" and steer.axis.expressed_in == ""
    assert steer.axis.xyz == Vector3(0, -1, 0)
    assert steer.axis2 is not None and steer.axis2.xyz == Vector3(0, 0, 1)
    # simple_arm: the 1.4 file and the 1.5 file (use_parent_model_frame) give the same joints
    arm14 = parse_file(corpus / "simple_arm" / "model-1_4.sdf").models[0]
    arm15 = parse_file(corpus / "simple_arm" / "model.sdf").models[0]
    assert arm14.joints == arm15.joints
    assert {j.axis.expressed_in for j in arm15.joints} == {"__model__"}


def test_1_5_pose_frame_is_read_as_relative_to() -> None:
    model = one_model(
        "1.5", '<link name="a"/><link name="b"><pose frame="a">1 2 3 0 0 0</pose></link>'
    )
    assert model.link("b").pose == E.FramedPose(1, 2, 3, relative_to="a")
    model = one_model(
        "1.7", '<link name="a"/><link name="b"><pose relative_to="a">1 0 0 0 0 0</pose></link>'
    )
    assert model.link("b").pose.relative_to == "a"
    empty = one_model("1.7", '<link name="a"><pose relative_to="__model__"/></link>')
    assert empty.link("a").pose == E.FramedPose(relative_to="__model__")


def test_pose_rotation_formats() -> None:
    degrees = one_model("1.9", '<link name="a"><pose degrees="true">0 0 0 90 0 0</pose></link>')
    assert degrees.link("a").pose.roll == pytest.approx(math.pi / 2)
    s = math.sqrt(0.5)
    quat = one_model(
        "1.9", f'<link name="a"><pose rotation_format="quat_xyzw">1 2 3 0 {s} 0 {s}</pose></link>'
    )
    pose = quat.link("a").pose
    assert pose.values == pytest.approx((1, 2, 3, 0, math.pi / 2, 0), abs=1e-12)


# --- includes and the model path -----------------------------------------------------------------


def test_mud_world_include_overrides(corpus: Path) -> None:
    world = parse_file(corpus / "worlds" / "mud.world", model_path=[corpus]).worlds[0]
    pendulums = {
        m.name: m for m in world.models if m.source_uri.endswith("double_pendulum_with_base")
    }
    assert set(pendulums) == {"pendulum_thick_mud", "pendulum_thin_mud", "pendulum_no_mud"}
    assert [
        pendulums[n].pose.x for n in ("pendulum_thick_mud", "pendulum_thin_mud", "pendulum_no_mud")
    ] == [-2.0, 0.0, 2.0]
    # the include pose replaces the model's own pose; everything else is the same model
    original = parse_file(corpus / "double_pendulum_with_base").models[0]
    assert pendulums["pendulum_no_mud"].links == original.links
    assert pendulums["pendulum_no_mud"].joints == original.joints
    assert world.model("mud_pit_thin").static
    assert world.model("mud_pit_thin").links[0].collisions[0].surface.collide_without_contact
    assert world.model("mud_pit_thin").plugins[0].filename == "libMudPlugin.so"


def test_include_name_pose_static_override(tmp_path: Path, corpus: Path) -> None:
    original = parse_file(corpus / "wood_cube_10cm").models[0]
    assert not original.static
    world = parse_string(
        """<sdf version="1.6"><world name="w"><include>
        <uri>model://wood_cube_10cm</uri><name>cube2</name><static>true</static>
        <pose>1 2 3 0 0 0.5</pose>
        <plugin name="extra" filename="libextra.so"/>
        </include></world></sdf>""",
        model_path=[corpus],
    ).worlds[0]
    cube = world.model("cube2")
    assert cube.static and cube.pose == E.FramedPose(1, 2, 3, 0, 0, 0.5)
    assert cube.links == original.links
    assert cube.plugins[-1].name == "extra"
    assert cube.source_uri == "model://wood_cube_10cm"


def test_include_pose_replaces_rather_than_composes(tmp_path: Path) -> None:
    folder = tmp_path / "posed"
    folder.mkdir()
    (folder / "model.config").write_text(
        '<model><name>posed</name><sdf version="1.6">model.sdf</sdf></model>'
    )
    (folder / "model.sdf").write_text(
        model_sdf("1.6", '<pose>5 5 5 0 0 1</pose><link name="l"/>').replace('"m"', '"posed"')
    )
    world = parse_string(
        """<sdf version="1.6"><world name="w">
        <include><uri>model://posed</uri><pose>1 0 0 0 0 0</pose></include>
        <include><uri>model://posed</uri><name>own</name></include>
        </world></sdf>""",
        model_path=[tmp_path],
    ).worlds[0]
    assert world.model("posed").pose == E.FramedPose(1, 0, 0)
    assert world.model("own").pose == E.FramedPose(5, 5, 5, 0, 0, 1)  # no override: its own


def test_sun_include_is_a_world_light(corpus: Path) -> None:
    world = parse_file(corpus / "worlds" / "simple_arm.world", model_path=[corpus]).worlds[0]
    assert [light.name for light in world.lights] == ["sun"]
    assert world.lights[0].type == "directional"
    assert "sun" not in [m.name for m in world.models]


def test_nested_includes(corpus: Path) -> None:
    model = parse_file(corpus / "simple_arm_gripper", model_path=[corpus]).models[0]
    assert [m.name for m in model.models] == ["simple_arm", "simple_gripper"]
    names = [name for name, _ in model.all_links()]
    assert "simple_arm::arm_base" in names and "simple_arm::arm_wrist_roll" in names
    assert "simple_gripper::riser" in names and "simple_gripper::palm" in names
    assert len(names) == 11
    joint = model.joint("arm_gripper_joint")
    assert (joint.parent, joint.child) == ("simple_arm::arm_wrist_roll", "simple_gripper::riser")
    assert model.model("simple_gripper").pose.values == (1.8, 0, 1, 0, 0, 0)
    assert model.total_mass() == pytest.approx(
        parse_file(corpus / "simple_arm").models[0].total_mass()
        + parse_file(corpus / "simple_gripper").models[0].total_mass()
    )
    frames = resolve_model_frames(model)
    # the riser sits at (-0.15, 0, 0.5) in the gripper, which the include puts at (1.8, 0, 1)
    assert frames["simple_gripper::riser"].position.to_array() == pytest.approx([1.65, 0, 1.5])


def test_gazebo_model_path_env(monkeypatch: pytest.MonkeyPatch, corpus: Path) -> None:
    for var in ("GAZEBO_MODEL_PATH", "SDF_PATH", "GZ_SIM_RESOURCE_PATH"):
        monkeypatch.delenv(var, raising=False)
    text = (corpus / "worlds" / "simple_arm.world").read_text()
    with pytest.raises(SDFError, match="model://"):
        parse_string(text)
    monkeypatch.setenv("GAZEBO_MODEL_PATH", f"/nonexistent/models:{corpus}")
    world = parse_string(text).worlds[0]
    assert [m.name for m in world.models] == ["ground_plane", "simple_arm"]
    assert load_model("model://table").name == "table"
    assert corpus.absolute() in ModelPath().paths


def test_model_config_picks_highest_supported_version(tmp_path: Path, corpus: Path) -> None:
    assert best_model_file(corpus / "ground_plane").name == "model.sdf"
    assert parse_file(corpus / "ground_plane").version == "1.5"
    folder = tmp_path / "multi"
    folder.mkdir()
    (folder / "model.config").write_text("""<?xml version="1.0"?><model><name>x</name>
        <sdf version="1.6">six.sdf</sdf><sdf version="1.12">twelve.sdf</sdf>
        <sdf version="1.4">four.sdf</sdf></model>""")
    for name, version in (("six", "1.6"), ("twelve", "1.12"), ("four", "1.4")):
        (folder / f"{name}.sdf").write_text(model_sdf(version, f'<link name="{name}"/>'))
    assert best_model_file(folder).name == "six.sdf"
    assert load_model(folder).links[0].name == "six"


def test_load_model_and_world_need_exactly_one(corpus: Path) -> None:
    world_file = corpus / "worlds" / "mud.world"
    with pytest.raises(
        SDFError, match=rf"{re.escape(str(world_file))}: expected exactly one <model>"
    ):
        load_model(world_file, model_path=[corpus])
    with pytest.raises(SDFError, match=r"^SDF text: expected exactly one <world>, found 0"):
        load_world(model_sdf("1.6", '<link name="l"/>'))


def test_parse_accepts_text_path_and_uri(corpus: Path) -> None:
    by_text = parse((corpus / "table" / "model.sdf").read_text(), model_path=[corpus])
    by_path = parse(corpus / "table" / "model.sdf")
    by_uri = parse("model://table", model_path=[corpus])
    assert by_text.models == by_path.models == by_uri.models


# --- bad input -----------------------------------------------------------------------------------


def test_malformed_xml_reports_line_and_column(tmp_path: Path) -> None:
    path = tmp_path / "bad.sdf"
    path.write_text(
        '<sdf version="1.6">\n  <model name="m">\n    <link name="l">\n  </model>\n</sdf>'
    )
    with pytest.raises(SDFError, match=r"malformed XML") as info:
        parse_file(path)
    assert re.search(rf"{re.escape(str(path))}:4:\d+: ", str(info.value))


def test_misspelled_element_warns_with_path_and_hint() -> None:
    body = '<link name="l"><colision name="c"><geometry><box/></geometry></colision></link>'
    with pytest.warns(SDFWarning) as record:
        model = one_model("1.6", body)
    messages = [str(w.message) for w in record]
    assert len(messages) == 1
    assert "/sdf/model[m]/link[l]" in messages[0]
    assert "<colision>" in messages[0] and "did you mean <collision>?" in messages[0]
    assert model.link("l").collisions == ()


def test_unknown_element_without_close_match_warns() -> None:
    with pytest.warns(SDFWarning, match=r"/sdf/model\[m\]/frobnicate.*unknown element") as record:
        one_model("1.6", '<link name="l"/><frobnicate/>')
    assert "did you mean" not in str(record[0].message)


def test_known_elements_do_not_warn(corpus: Path) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        # (not an unknown element: libsdformat's rename of a clashing joint in SDF < 1.7)
        warnings.filterwarnings("ignore", r".*taken by a sibling; renamed '\w+_joint'")
        for path in [*corpus.glob("*/model.sdf"), *corpus.glob("worlds/*")]:
            parse_file(path, model_path=[corpus])


def test_invalid_number_names_element_and_line() -> None:
    text = model_sdf(
        "1.6",
        '\n<link name="l">\n<collision name="c"><geometry><sphere>\n'
        "<radius>abc</radius></sphere></geometry></collision></link>",
    )
    with pytest.raises(SDFError) as info:
        parse_string(text, source="robot.sdf")
    message = str(info.value)
    assert message.startswith("robot.sdf:4:")
    assert "/sdf/model[m]/link[l]/collision[c]/geometry/sphere/radius" in message
    assert "'abc'" in message


def test_negative_mass() -> None:
    with pytest.raises(SDFError, match=r"link\[l\]/inertial.*mass must be positive, got -1"):
        one_model("1.6", '<link name="l"><inertial><mass>-1</mass></inertial></link>')


def test_unknown_joint_type() -> None:
    with pytest.raises(SDFError, match=r"joint\[j\].*unknown joint type 'piston'"):
        one_model("1.4", REVOLUTE.format(axis="").replace("revolute", "piston"))


def test_missing_file(tmp_path: Path) -> None:
    missing = tmp_path / "nope.sdf"
    with pytest.raises(SDFError, match=r"nope\.sdf.*no such file"):
        parse_file(missing)
    with pytest.raises(SDFError, match="no such file"):
        parse(str(missing))


def test_missing_model_uri_lists_searched_paths(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, corpus: Path
) -> None:
    for var in ("GAZEBO_MODEL_PATH", "SDF_PATH", "GZ_SIM_RESOURCE_PATH"):
        monkeypatch.delenv(var, raising=False)
    text = '<sdf version="1.6"><world name="w"><include><uri>model://nope</uri></include></world></sdf>'
    with pytest.raises(SDFError) as info:
        parse_string(text, model_path=[tmp_path, corpus])
    message = str(info.value)
    assert "model://nope not found" in message
    assert str(tmp_path) in message and str(corpus.absolute()) in message
    assert "/sdf/world[w]/include" in message


def test_duplicate_link_names() -> None:
    with pytest.raises(SDFError, match=r"/sdf/model\[m\]/link\[l\]: link name 'l' is not unique"):
        one_model("1.6", '<link name="l"/><link name="l"/>')


def test_unsupported_image_geometry() -> None:
    body = (
        '<link name="l"><visual name="v"><geometry><image><uri>x.png</uri></image></geometry>'
        "</visual></link>"
    )
    with pytest.raises(SDFError, match=r"geometry/image.*geometry <image> is not supported"):
        one_model("1.6", body)


def test_pose_with_five_numbers() -> None:
    with pytest.raises(SDFError, match=r"link\[l\]/pose.*invalid pose '1 2 3 4 5'"):
        one_model("1.6", '<link name="l"><pose>1 2 3 4 5</pose></link>')


def test_invalid_boolean_attribute_is_an_sdf_error() -> None:
    with pytest.raises(SDFError, match=r":1: .*inertial.*invalid value 'yes' for attribute 'auto'"):
        one_model("1.11", '<link name="l"><inertial auto="yes"/></link>')
    with pytest.raises(SDFError, match="attribute 'default'"):
        parse_string('<sdf version="1.6"><world name="w"><physics default="maybe"/></world></sdf>')


def test_other_bad_values() -> None:
    with pytest.raises(SDFError, match=r"joint limit lower 2\.0 > upper 1\.0"):
        axis_of("1.6", "<axis><limit><lower>2</lower><upper>1</upper></limit></axis>")
    with pytest.raises(SDFError, match="joint axis must not be zero"):
        axis_of("1.6", "<axis><xyz>0 0 0</xyz></axis>")
    with pytest.raises(SDFError, match=r"SDF version 1\.2 is not supported \(1\.3 to 1\.11\)"):
        parse_string('<sdf version="1.2"/>')
    with pytest.raises(SDFError, match="expected <sdf>"):
        parse_string("<model/>")
    with pytest.raises(SDFError, match="joint child must not be 'world'"):
        one_model("1.7", REVOLUTE.format(axis="").replace("<child>b", "<child>world"))
    with pytest.raises(SDFError, match="at least one link"):
        one_model("1.7", "")
    with pytest.raises(SDFError, match="box size must be positive"):
        one_model(
            "1.6",
            '<link name="l"><collision name="c"><geometry><box><size>1 0 1</size>'
            "</box></geometry></collision></link>",
        )


def test_frame_cycle_and_unknown_relative_to() -> None:
    cycle = (
        '<link name="a"><pose relative_to="b"/></link><link name="b"><pose relative_to="a"/></link>'
    )
    with pytest.raises(SDFError, match=r"relative_to cycle: (a -> b -> a|b -> a -> b)$"):
        one_model("1.7", cycle)  # reported once, not once per member
    model = parse_string(model_sdf("1.7", cycle), validate=False).models[0]
    with pytest.raises(SDFError, match=r"cycle: (a -> b -> a|b -> a -> b)"):
        resolve_model_frames(model)
    with pytest.raises(SDFError, match="link 'a' is relative to unknown frame 'nowhere'"):
        one_model("1.7", '<link name="a"><pose relative_to="nowhere"/></link>')


def test_sdf_1_3_physics_moves_to_its_1_4_places() -> None:
    """libsdformat's 1.3 -> 1.4 conversion: update_rate and ode/solver/dt become
    real_time_update_rate and max_step_size."""
    world = parse_string("""<sdf version="1.3"><world name="w"><physics type="ode">
        <update_rate>250</update_rate><ode><solver><dt>0.004</dt></solver></ode>
        </physics></world></sdf>""").worlds[0]
    assert world.physics.real_time_update_rate == 250.0
    assert world.physics.max_step_size == 0.004
