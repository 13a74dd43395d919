"""``parse(write(x)) == x`` for every file in the corpus, and what the writer emits."""

from __future__ import annotations

import math
import re
from dataclasses import replace
from pathlib import Path

import pytest
from lxml import etree

from pyrevolve.errors import SDFError
from pyrevolve.SDF import elements as E
from pyrevolve.SDF import parse_file, parse_string, to_xml, write
from pyrevolve.SDF.math import Vector3

CORPUS = Path(__file__).parents[1] / "data" / "sdf_models"
FILES = sorted([*CORPUS.glob("*/model*.sdf"), *CORPUS.glob("worlds/*")])


def declared_version(path: Path) -> tuple[int, int] | None:
    match = re.search(rb"<sdf\s+version=[\"'](\d+)\.(\d+)", path.read_bytes())
    return (int(match[1]), int(match[2])) if match else None


SUPPORTED = [p for p in FILES if (v := declared_version(p)) is not None and v >= (1, 3)]
TOO_OLD = [p for p in FILES if p not in SUPPORTED]


def written_version(text: str) -> tuple[int, int]:
    match = re.search(r'<sdf version="(\d+)\.(\d+)"', text)
    assert match, text[:200]
    return int(match[1]), int(match[2])


def content(root: E.SDFRoot) -> tuple:
    return root.worlds, root.models, root.lights


def test_corpus_is_complete() -> None:
    # every model folder's files, the four worlds; the 1.2 files (<gazebo version="1.2">,
    # which libsdformat 12 rejects too) are kept for rejection
    assert len(SUPPORTED) == 51
    assert len(TOO_OLD) == 7
    assert {p.name for p in CORPUS.glob("worlds/*")} == {
        "box_plane_low_friction_test.world",
        "mud.world",
        "shapes.sdf",
        "simple_arm.world",
    }


@pytest.mark.parametrize("path", SUPPORTED, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_round_trip(path: Path, corpus: Path) -> None:
    original = parse_file(path, model_path=[corpus])
    text = write(original)
    assert text.startswith("<?xml ")
    again = parse_string(text)
    assert content(again) == content(original)
    # and the written text is a fixed point
    assert write(again) == text
    needed = (1, 7)
    if "<capsule>" in text or "<ellipsoid>" in text:
        needed = (1, 8)
    if "<cone>" in text or 'auto="true"' in text:
        needed = (1, 11)
    assert written_version(text) == needed
    assert again.version == "{}.{}".format(*needed)


@pytest.mark.parametrize("path", TOO_OLD, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_pre_1_4_files_are_rejected(path: Path) -> None:
    with pytest.raises(SDFError, match=r"not supported|root element is <gazebo>"):
        parse_file(path)


def test_shapes_world_needs_1_11(corpus: Path) -> None:
    world = parse_file(corpus / "worlds" / "shapes.sdf").worlds[0]
    assert written_version(write(world)) == (1, 11)
    assert any(
        isinstance(c.geometry, E.Cone)
        for _, link in world.model("cone").all_links()
        for c in link.collisions
    )


def test_version_follows_features() -> None:
    def model_with(geometry: E.Geometry, inertial: E.Inertial | None = None) -> E.Model:
        link = E.Link(
            "l", inertial=inertial or E.Inertial(), collisions=(E.Collision("c", geometry),)
        )
        return E.Model("m", links=(link,))

    assert written_version(write(model_with(E.Box()))) == (1, 7)
    assert written_version(write(model_with(E.Capsule()))) == (1, 8)
    assert written_version(write(model_with(E.Ellipsoid()))) == (1, 8)
    assert written_version(write(model_with(E.Cone()))) == (1, 11)
    assert written_version(write(model_with(E.Box(), E.Inertial(auto=True)))) == (1, 11)
    nested = E.Model("outer", models=(model_with(E.Capsule()),))
    assert written_version(write(nested)) == (1, 8)
    assert written_version(write(E.World(models=(nested,)))) == (1, 8)


def test_infinite_and_huge_floats_round_trip_exactly() -> None:
    axis = E.JointAxis(lower=-math.inf, upper=math.inf, effort=1e16, velocity=0.1 + 0.2)
    link_a, link_b = E.Link("a"), E.Link("b", pose=E.FramedPose(1 / 3, -2e-310, 1e300))
    joint = E.Joint("j", "revolute", "a", "b", axis=axis)
    model = E.Model("m", links=(link_a, link_b), joints=(joint,))
    text = write(model)
    assert "<lower>-inf</lower>" in text and "<upper>inf</upper>" in text
    assert "<effort>1e+16</effort>" in text
    again = parse_string(text).models[0]
    assert again == model
    assert again.joint("j").axis.velocity == 0.1 + 0.2
    assert again.link("b").pose.y == -2e-310


@pytest.mark.parametrize("version", ["1.6", "1.10"])
def test_limits_are_always_written(version: str) -> None:
    """A 1.6 default limit (±1e16) must stay 1e16 although 1.10+ would default to inf."""
    sdf = f"""<sdf version="{version}"><model name="m"><link name="a"/><link name="b"/>
      <joint name="j" type="revolute"><parent>a</parent><child>b</child>
        <axis><xyz>0 1 0</xyz></axis></joint></model></sdf>"""
    model = parse_string(sdf).models[0]
    axis_el = to_xml(model).find("model/joint/axis")
    assert [c.tag for c in axis_el.find("limit")] == ["lower", "upper", "effort", "velocity"]
    assert [c.tag for c in axis_el.find("dynamics")] == [
        "damping",
        "friction",
        "spring_reference",
        "spring_stiffness",
    ]
    assert parse_string(write(model)).models[0] == model


def test_poses_and_axes_carry_their_frames() -> None:
    link = E.Link("l", pose=E.FramedPose(1, 0, 0, relative_to="f"))
    other = E.Link("k", pose=E.FramedPose(relative_to="l"))  # identity, but relative to l
    joint = E.Joint(
        "j",
        "revolute",
        "l",
        "k",
        axis=E.JointAxis(xyz=Vector3(1, 0, 0), expressed_in="__model__"),
        axis2=E.JointAxis(),
    )
    frame = E.Frame("f", attached_to="base", pose=E.FramedPose(0, 0, 1))
    links = (E.Link("base"), link, other)
    model = E.Model("m", links=links, joints=(joint,), frames=(frame,))
    root = to_xml(model)
    assert root.find("model/link[@name='l']/pose").get("relative_to") == "f"
    assert root.find("model/link[@name='k']/pose").get("relative_to") == "l"
    assert root.find("model/joint/axis/xyz").get("expressed_in") == "__model__"
    assert "expressed_in" not in root.find("model/joint/axis2/xyz").attrib
    assert root.find("model/frame").get("attached_to") == "base"
    assert "relative_to" not in root.find("model/frame/pose").attrib
    assert parse_string(write(model)).models[0] == model


def test_defaults_are_left_out() -> None:
    model = E.Model("m", links=(E.Link("l", collisions=(E.Collision("c", E.Sphere(0.5)),)),))
    root = to_xml(model)
    assert root.get("version") == "1.7"
    link = root.find("model/link")
    assert [c.tag for c in link] == ["collision"]
    assert [c.tag for c in link.find("collision")] == ["geometry"]


def test_everything_non_default_round_trips() -> None:
    surface = E.Surface(
        mu=0.5,
        mu2=-1.0,
        torsional=0.3,
        restitution=0.2,
        bounce_threshold=3.0,
        kp=1e5,
        kd=100.0,
        max_vel=0.1,
        min_depth=0.001,
        soft_cfm=0.01,
        soft_erp=0.3,
        collide_without_contact=True,
        collide_bitmask=1,
        category_bitmask=0xAB,
    )
    material = E.Material(
        ambient=(0.1, 0.2, 0.3, 1.0),
        diffuse=(1.0, 0.0, 0.0, 0.5),
        specular=(0.1, 0.1, 0.1, 1.0),
        emissive=(0.0, 0.0, 1.0, 1.0),
        script_name="Gazebo/Grey",
        script_uris=(
            "file://media/materials/scripts/gazebo.material",
            "model://x/materials/scripts",
        ),
        lighting=False,
    )
    link_light = E.Light(
        "lamp",
        "spot",
        E.FramedPose(0, 0, 0.1),
        True,
        (0.5, 0.5, 0.5, 1.0),
        (0.2, 0.2, 0.2, 1.0),
        20.0,
        0.5,
        0.1,
        0.01,
        Vector3(0, 1, -1),
        0.1,
        0.5,
        1.0,
        2.0,
    )
    sensor = E.Sensor(
        "s",
        "contact",
        E.FramedPose(0, 0, 1),
        '<sensor name="s" type="contact"><pose>0 0 1 0 0 0</pose>'
        "<contact><collision>c</collision></contact></sensor>",
    )
    link = E.Link(
        "base",
        pose=E.FramedPose(0, 0, 0.5, 0.1, 0.2, 0.3),
        inertial=E.Inertial(
            2.0, E.FramedPose(0.1, 0, 0), E.Inertia(0.1, 0.2, 0.3, 0.01, -0.02, 0.03)
        ),
        collisions=(
            E.Collision("box", E.Box(Vector3(1, 2, 3)), E.FramedPose(0, 0, 1), surface, 5, 0.5),
            E.Collision("plane", E.Plane(Vector3(0, 1, 1), (3.0, 4.0))),
            E.Collision("mesh", E.Mesh("model://m/meshes/a.dae", Vector3(2, 2, 2), "sub", True)),
            E.Collision("centered", E.Mesh("a.stl", submesh=None, center=True)),
            E.Collision("hm", E.Heightmap("model://m/h.png", Vector3(10, 10, 2), Vector3(1, 0, 0))),
            E.Collision(
                "poly", E.Polyline((((0, 0), (1, 0), (1, 1)), ((2, 2), (3, 2), (3, 3))), 0.25)
            ),
            E.Collision("empty", E.EmptyGeometry()),
        ),
        visuals=(
            E.Visual("v", E.Cylinder(0.2, 0.4), E.FramedPose(0, 0, 1), material, 0.5, False),
            E.Visual("black", E.Sphere(), material=E.Material()),  # an empty <material/>
            E.Visual("bare", E.Sphere()),
        ),
        sensors=(sensor,),
        lights=(link_light,),
        gravity=False,
        kinematic=True,
        self_collide=True,
        must_be_base_link=True,
        velocity_decay_linear=0.01,
        velocity_decay_angular=0.02,
    )
    arm = E.Link("arm")
    joints = (
        E.Joint(
            "hinge",
            "revolute",
            "base",
            "arm",
            E.FramedPose(0, 0, 1, relative_to="base"),
            E.JointAxis(
                Vector3(0, 1, 0), "__model__", -1.0, 1.0, 10.0, 2.0, 0.1, 0.2, 0.3, 4.0, 0.5
            ),
        ),
        E.Joint(
            "screw",
            "screw",
            "world",
            "base",
            thread_pitch=-31.4,
            axis=E.JointAxis(),
            axis2=E.JointAxis(Vector3(1, 0, 0)),
        ),
        E.Joint(
            "gear", "gearbox", "base", "arm", gearbox_ratio=-5.0, gearbox_reference_body="base"
        ),
    )
    plugin = E.Plugin(
        "p", "libp.so", '<plugin name="p" filename="libp.so"><a x="1">t</a><b/></plugin>'
    )
    inner = E.Model("inner", E.FramedPose(1, 0, 0), links=(E.Link("l"),))
    model = E.Model(
        "robot",
        E.FramedPose(0, 0, 0.2, relative_to="spot"),
        static=True,
        self_collide=True,
        allow_auto_disable=False,
        enable_wind=True,
        canonical_link="base",
        links=(link, arm),
        joints=joints,
        models=(inner,),
        frames=(E.Frame("tip", "arm", E.FramedPose(0, 0, 1)),),
        plugins=(plugin,),
    )
    sun = E.Light("sun", "directional", E.FramedPose(0, 0, 10), cast_shadows=True)
    world = E.World(
        "w",
        E.Physics("fast", "bullet", 0.002, 2.0, 500.0, 50),
        Vector3(0, 0, -10),
        Vector3(1, 2, 3),
        E.Scene((0.1, 0.1, 0.1, 1.0), (0.0, 0.0, 0.0, 1.0), False, False),
        models=(model,),
        lights=(sun,),
        frames=(E.Frame("spot", pose=E.FramedPose(5, 0, 0)),),
        plugins=(E.Plugin("wp", "libw.so", '<plugin name="wp" filename="libw.so"/>'),),
    )
    root = E.SDFRoot("1.5", worlds=(world,), models=(inner,), lights=(sun,))
    text = write(root)
    again = parse_string(text)
    assert again.worlds == root.worlds
    assert again.models == root.models
    assert again.lights == root.lights
    assert written_version(text) == (1, 8)  # the light intensity is a 1.8 element
    xml = etree.fromstring(text.encode())
    assert xml.find("world/gravity").text == "0.0 0.0 -10.0"  # under <world>, the 1.6+ place
    assert xml.find("world/physics/gravity") is None


def test_writes_and_returns_text(tmp_path: Path, corpus: Path) -> None:
    world = parse_file(corpus / "worlds" / "simple_arm.world", model_path=[corpus]).worlds[0]
    out = tmp_path / "out.world"
    text = write(world, out)
    assert out.read_text(encoding="utf-8") == text
    assert parse_file(out).worlds == (world,)


def test_light_and_world_are_wrapped(corpus: Path) -> None:
    sun = parse_file(corpus / "sun").lights[0]
    root = to_xml(sun)
    assert root.tag == "sdf" and [c.tag for c in root] == ["light"]
    assert parse_string(write(sun)).lights == (sun,)
    world = to_xml(E.World())
    assert [c.tag for c in world] == ["world"]
    assert world.find("world/gravity").text == "0.0 0.0 -9.8"  # always written, under <world>
    assert world.find("world/physics") is None  # default physics is left to the parser
    odd = E.World("", E.Physics(name="", type=""))
    assert parse_string(write(odd)).worlds == (odd,)


def test_included_models_are_written_inline(corpus: Path) -> None:
    model = parse_file(corpus / "simple_arm_gripper", model_path=[corpus]).models[0]
    text = write(model)
    assert "<include" not in text and "model://simple_arm" not in text
    root = etree.fromstring(text.encode())
    assert [m.get("name") for m in root.findall("model/model")] == ["simple_arm", "simple_gripper"]
    assert parse_string(text).models[0] == model


def test_sensor_and_plugin_xml_is_kept_verbatim(corpus: Path) -> None:
    world = parse_file(corpus / "worlds" / "mud.world", model_path=[corpus]).worlds[0]
    pit = world.model("mud_pit_thin")
    root = to_xml(world)
    plugin = root.find("world/model[@name='mud_pit_thin']/plugin")
    assert [e.text for e in plugin.findall("link_name")] == [
        "pendulum_thin_mud::lower_link",
        "pendulum_thick_mud::lower_link",
    ]
    assert root.find("world/model[@name='mud_pit_thin']/link/sensor/update_rate").text == "1000"
    again = parse_string(write(world)).worlds[0].model("mud_pit_thin")
    assert again.plugins == pit.plugins
    assert again.links[0].sensors == pit.links[0].sensors


def test_1_4_collide_bitmask_is_kept(corpus: Path) -> None:
    model = parse_file(corpus / "simple_arm" / "model-1_4.sdf").models[0]
    assert model.links[0].collisions[0].surface.collide_bitmask == 1
    text = write(model)
    assert "<collide_bitmask>1</collide_bitmask>" in text
    assert parse_string(text).models[0].links[0].collisions[0].surface.collide_bitmask == 1


def test_axis_frames_of_old_versions_survive(corpus: Path) -> None:
    # 1.4 axes are in the model frame; written as 1.7 they must say so explicitly
    m14 = parse_file(corpus / "simple_arm" / "model-1_4.sdf").models[0]
    m15 = parse_file(corpus / "simple_arm" / "model.sdf").models[0]
    assert m14.joints == m15.joints  # (the links differ: 1.4's collide_bitmask default is 1)
    root = to_xml(m14)
    assert {x.get("expressed_in") for x in root.iter("xyz")} == {"__model__"}


def test_bad_objects_are_refused() -> None:
    with pytest.raises(TypeError):
        write(E.Link("l"))  # type: ignore[arg-type]
    with pytest.raises(SDFError, match="NaN"):
        write(E.Model("m", links=(E.Link("l", pose=E.FramedPose(math.nan)),)))
    # legal in SDF 1.5/1.6 files, but not expressible in the 1.7+ the writer emits
    with pytest.raises(SDFError, match="at least one link"):
        write(E.Model("plugins_only"))
    assert "<static>true</static>" in write(E.Model("marker", static=True))
    with pytest.raises(SDFError, match="may not be 'world'"):
        write(E.Model("m", links=(E.Link("a"),), joints=(E.Joint("j", "fixed", "a", "world"),)))
    capsule = E.Link("l", collisions=(E.Collision("c", E.Capsule()),))
    with pytest.raises(SDFError, match="'::'"):
        write(E.Model("a::b", links=(capsule,)))


def test_inconsistent_sensor_fields_win_over_stale_xml() -> None:
    sensor = E.Sensor("s", "contact", E.FramedPose(), '<sensor name="s" type="contact"/>')
    moved = replace(sensor, name="t", pose=E.FramedPose(0, 0, 1))
    model = E.Model("m", links=(E.Link("l", sensors=(moved,)),))
    again = parse_string(write(model)).models[0].links[0].sensors[0]
    assert (again.name, again.type, again.pose) == ("t", "contact", E.FramedPose(0, 0, 1))
