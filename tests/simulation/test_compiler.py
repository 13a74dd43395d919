"""The SDF → MjSpec mapping, element by element."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from pyrevolve.errors import SDFError, SDFWarning
from pyrevolve.SDF import parse_string
from pyrevolve.simulation import World
from pyrevolve.simulation.compiler import COLLISION_GROUP, INFINITE_FRICTION, VISUAL_GROUP


def model_sdf(body: str, version: str = "1.6") -> str:
    return f'<sdf version="{version}"><model name="m">{body}</model></sdf>'


def link(name: str, pose: str = "0 0 1 0 0 0", extra: str = "", mass: float = 1.0) -> str:
    return f"""<link name="{name}"><pose>{pose}</pose><inertial><mass>{mass}</mass><inertia>
      <ixx>0.01</ixx><iyy>0.01</iyy><izz>0.01</izz></inertia></inertial>
      <collision name="c"><geometry><box><size>0.1 0.1 0.1</size></box></geometry></collision>
      {extra}</link>"""


def joint(name: str, kind: str, parent: str, child: str, extra: str = "") -> str:
    return (
        f'<joint name="{name}" type="{kind}"><parent>{parent}</parent><child>{child}</child>'
        f"{extra}</joint>"
    )


def world_of(body: str, version: str = "1.6") -> World:
    world = World()
    world.insert_model(model_sdf(body, version))
    return world


def test_names_are_scoped_and_geometry_sizes_map_to_half_extents() -> None:
    world = world_of(
        """<link name="l"><collision name="box"><geometry><box><size>0.2 0.4 0.6</size></box>
        </geometry></collision><collision name="cyl"><geometry><cylinder><radius>0.1</radius>
        <length>0.5</length></cylinder></geometry></collision><collision name="cap"><geometry>
        <capsule><radius>0.1</radius><length>0.3</length></capsule></geometry></collision>
        <collision name="ell"><geometry><ellipsoid><radii>0.1 0.2 0.3</radii></ellipsoid>
        </geometry></collision><visual name="box"><geometry><sphere><radius>0.3</radius></sphere>
        </geometry></visual></link>""",
        version="1.8",
    )
    m = world.model
    np.testing.assert_allclose(m.geom("m::l::box").size, [0.1, 0.2, 0.3])
    np.testing.assert_allclose(m.geom("m::l::cyl").size[:2], [0.1, 0.25])
    np.testing.assert_allclose(m.geom("m::l::cap").size[:2], [0.1, 0.15])
    np.testing.assert_allclose(m.geom("m::l::ell").size, [0.1, 0.2, 0.3])
    visual = m.geom("m::l::visual::box")  # same name as a collision: kept apart
    assert visual.group[0] == VISUAL_GROUP and visual.contype[0] == 0 == visual.conaffinity[0]
    assert m.geom("m::l::box").group[0] == COLLISION_GROUP


def test_inertial_defaults_and_explicit_values() -> None:
    world = world_of(
        '<link name="a"><pose>0 0 1 0 0 0</pose></link>'
        '<link name="b"><pose>1 0 1 0 0 0</pose><inertial><mass>2</mass>'
        "<pose>0.1 0 0 0 0 0</pose><inertia><ixx>0.3</ixx><iyy>0.2</iyy><izz>0.4</izz>"
        "<ixy>0.01</ixy></inertia></inertial></link>"
    )
    m = world.model
    assert m.body("m::a").mass[0] == 1.0
    np.testing.assert_allclose(m.body("m::a").inertia, [1, 1, 1])
    b = m.body("m::b")
    assert b.mass[0] == 2.0
    np.testing.assert_allclose(b.ipos, [0.1, 0, 0])
    principal = np.sort(np.linalg.eigvalsh([[0.3, 0.01, 0], [0.01, 0.2, 0], [0, 0, 0.4]]))
    np.testing.assert_allclose(np.sort(b.inertia), principal, rtol=1e-9)


def test_triangle_inequality_violations_are_balanced_with_a_warning() -> None:
    body = (
        '<link name="a"><pose>0 0 1 0 0 0</pose><inertial><mass>1</mass><inertia>'
        "<ixx>0.1</ixx><iyy>0.1</iyy><izz>1</izz></inertia></inertial></link>"
    )
    with pytest.warns(SDFWarning, match="triangle inequality"):
        world = world_of(body)
    np.testing.assert_allclose(np.sort(world.model.body("m::a").inertia), [0.1, 0.1, 0.2])


def test_joint_types_map_to_mujoco_joints() -> None:
    limits = "<limit><lower>-0.5</lower><upper>0.7</upper></limit>"
    dynamics = (
        "<dynamics><damping>0.3</damping><friction>0.2</friction>"
        "<spring_reference>0.1</spring_reference><spring_stiffness>4</spring_stiffness></dynamics>"
    )
    world = world_of(
        link("base", "0 0 1 0 0 0")
        + link("r", "0.3 0 1 0 0 0")
        + link("c", "0.6 0 1 0 0 0")
        + link("p", "0.9 0 1 0 0 0")
        + link("b", "1.2 0 1 0 0 0")
        + link("u", "1.5 0 1 0 0 0")
        + link("s", "1.8 0 1 0 0 0")
        + link("f", "2.1 0 1 0 0 0")
        + joint("jr", "revolute", "base", "r", f"<axis><xyz>0 1 0</xyz>{limits}{dynamics}</axis>")
        + joint("jc", "continuous", "base", "c", "<axis><xyz>0 0 1</xyz></axis>")
        + joint("jp", "prismatic", "base", "p", f"<axis><xyz>1 0 0</xyz>{limits}</axis>")
        + joint("jb", "ball", "base", "b")
        + joint(
            "ju",
            "universal",
            "base",
            "u",
            "<axis><xyz>1 0 0</xyz></axis><axis2><xyz>0 1 0</xyz></axis2>",
        )
        + joint(
            "js",
            "screw",
            "base",
            "s",
            "<thread_pitch>20</thread_pitch><axis><xyz>0 0 1</xyz></axis>",
        )
        + joint("jf", "fixed", "base", "f")
    )
    m = world.model
    T = mujoco.mjtJoint
    jr = m.joint("m::jr")
    assert jr.type[0] == T.mjJNT_HINGE and m.jnt_limited[jr.id]
    np.testing.assert_allclose(jr.range, [-0.5, 0.7])
    assert m.dof_damping[jr.dofadr[0]] == pytest.approx(0.3)
    assert m.dof_frictionloss[jr.dofadr[0]] == pytest.approx(0.2)
    assert m.jnt_stiffness[jr.id] == pytest.approx(4.0)
    assert m.qpos_spring[jr.qposadr[0]] == pytest.approx(0.1)
    assert m.joint("m::jc").type[0] == T.mjJNT_HINGE and not m.jnt_limited[m.joint("m::jc").id]
    assert m.joint("m::jp").type[0] == T.mjJNT_SLIDE
    assert m.joint("m::jb").type[0] == T.mjJNT_BALL
    assert world.record("m").joints["ju"] == ["m::ju", "m::ju::axis2"]
    np.testing.assert_allclose(m.joint("m::ju::axis2").axis, [0, 1, 0])
    assert world.record("m").joints["js"] == ["m::js", "m::js::slide"]
    assert world.record("m").joints["jf"] == []
    # the fixed child is welded into its parent's subtree, so its mass is still there
    assert m.body("m::f").parentid[0] == m.body("m::base").id
    assert world.total_mass("m") == pytest.approx(8.0)


def test_screw_joint_couples_translation_to_rotation() -> None:
    world = world_of(
        link("base", "0 0 1 0 0 0")
        + link("s", "0 0 1.5 0 0 0")
        + joint("fix", "fixed", "world", "base")
        + joint(
            "js",
            "screw",
            "base",
            "s",
            "<thread_pitch>20</thread_pitch><axis><xyz>0 0 1</xyz></axis>",
        )
    )
    world.data.joint("m::js").qvel[0] = 2.0
    world.run_for(0.5)
    angle, slide = world.joint_position("m", "js")
    assert abs(angle) > 0.1
    assert slide == pytest.approx(-angle / 20, rel=0.02)  # x = −θ / thread_pitch


def test_kinematic_loop_becomes_an_equality_constraint() -> None:
    world = world_of(
        link("a", "0 0 1 0 0 0")
        + link("b", "0.5 0 1 0 0 0")
        + link("c", "0.5 0 0.5 0 0 0")
        + joint("fix", "fixed", "world", "a")
        + joint("ab", "revolute", "a", "b", "<axis><xyz>0 1 0</xyz></axis>")
        + joint("bc", "revolute", "b", "c", "<axis><xyz>0 1 0</xyz></axis>")
        + joint("ac", "revolute", "a", "c", "<axis><xyz>0 1 0</xyz></axis>")
    )
    # a is placed first, so b and c hang from it and b-c closes the loop
    assert [n for n in world.record("m").equalities if "::loop" in n] == [
        "m::bc::loop0",
        "m::bc::loop1",
    ]
    world.run_for(1.0)
    # the triangle a-b-c cannot fall: c stays where the loop holds it
    assert world.link_pose("m", "c").position.z == pytest.approx(0.5, abs=0.01)


def test_links_of_a_model_do_not_collide_unless_self_collide() -> None:
    overlapping = link("a", "0 0 1 0 0 0") + link("b", "0.05 0 1 0 0 0")
    world = world_of(overlapping)
    assert world.record("m").excludes == ["m::a|m::b"]
    world = world_of("<self_collide>true</self_collide>" + overlapping)
    assert world.record("m").excludes == []


def test_bitmasks_and_collide_without_contact() -> None:
    body = """<link name="l"><pose>0 0 1 0 0 0</pose><collision name="ghost"><geometry><box>
      <size>1 1 1</size></box></geometry><surface><contact><collide_without_contact>true
      </collide_without_contact></contact></surface></collision><collision name="masked">
      <geometry><box><size>1 1 1</size></box></geometry><surface><contact>
      <collide_bitmask>0x02</collide_bitmask><category_bitmask>0x04</category_bitmask></contact>
      </surface></collision></link>"""
    m = world_of(body).model
    assert m.geom("m::l::ghost").contype[0] == 0 == m.geom("m::l::ghost").conaffinity[0]
    assert m.geom("m::l::masked").contype[0] == 4 and m.geom("m::l::masked").conaffinity[0] == 2


def test_friction_priorities_follow_gazebos_min_rule() -> None:
    body = """<link name="l"><pose>0 0 1 0 0 0</pose><collision name="slippery"><geometry>
      <sphere><radius>0.1</radius></sphere></geometry><surface><friction><ode><mu>0.3</mu>
      </ode></friction></surface></collision><collision name="sticky"><geometry><sphere>
      <radius>0.1</radius></sphere></geometry><surface><friction><ode><mu>-1</mu></ode>
      </friction></surface></collision></link>"""
    m = world_of(body).model
    ground, slippery, sticky = (
        m.geom(n) for n in ("ground_plane::link::collision", "m::l::slippery", "m::l::sticky")
    )
    assert sticky.friction[0] == INFINITE_FRICTION
    # the geom with the smaller μ has the higher priority, so its μ is used for the pair
    assert slippery.priority[0] > ground.priority[0] > sticky.priority[0]


def test_gravity_false_and_static_and_kinematic() -> None:
    world = world_of(link("floating", extra="<gravity>false</gravity>"))
    assert world.model.body_gravcomp[world.model.body("m::floating").id] == 1.0
    world.run_for(0.5)
    assert world.link_pose("m", "floating").position.z == pytest.approx(1.0, abs=1e-6)

    static = World()
    static.insert_model(
        model_sdf(
            "<static>true</static>"
            + link("a")
            + link("b", "1 0 1 0 0 0")
            + joint("j", "revolute", "a", "b")
        )
    )
    assert static.model.njnt == 0  # everything welded to the world
    static.run_for(0.5)
    assert static.link_pose("m", "b").position.z == pytest.approx(1.0)

    kinematic = world_of(link("k", extra="<kinematic>true</kinematic>"))
    assert kinematic.model.body_mocapid[kinematic.model.body("m::k").id] >= 0


def test_axis_frames_follow_the_version_rules() -> None:
    """A joint frame rolled 90° about x: its z axis is the model's −y."""
    axis = "<axis><xyz>0 0 1</xyz>{extra}</axis>"
    pose = "<pose>0 0 0 1.5707963267948966 0 0</pose>"
    body = link("a") + link("b", "0.3 0 1 0 0 0")

    def axis_in_world(version: str, extra: str = "") -> np.ndarray:
        world = world_of(
            body + joint("j", "revolute", "a", "b", pose + axis.format(extra=extra)), version
        )
        m, d = world.model, world.data
        jid = m.joint("m::j").id
        return d.xmat[m.jnt_bodyid[jid]].reshape(3, 3) @ m.jnt_axis[jid]

    np.testing.assert_allclose(axis_in_world("1.4"), [0, 0, 1], atol=1e-9)  # model frame
    np.testing.assert_allclose(axis_in_world("1.5"), [0, -1, 0], atol=1e-9)  # joint frame
    np.testing.assert_allclose(
        axis_in_world("1.5", "<use_parent_model_frame>true</use_parent_model_frame>"),
        [0, 0, 1],
        atol=1e-9,
    )
    expressed = body + joint(
        "j", "revolute", "a", "b", pose + '<axis><xyz expressed_in="__model__">0 0 1</xyz></axis>'
    )
    world = world_of(expressed, "1.7")
    m = world.model
    jid = m.joint("m::j").id
    np.testing.assert_allclose(
        world.data.xmat[m.jnt_bodyid[jid]].reshape(3, 3) @ m.jnt_axis[jid], [0, 0, 1], atol=1e-9
    )


def test_cone_and_polyline_become_meshes_with_the_right_volume() -> None:
    cone = """<link name="cone"><pose>0 0 0.5 0 0 0</pose><inertial auto="true"><density>2
      </density></inertial><collision name="c"><geometry><cone><radius>0.5</radius>
      <length>1</length></cone></geometry></collision></link>"""
    world = World()
    world.insert_model(model_sdf(cone, "1.11"))
    assert world.total_mass("m") == pytest.approx(2 * math.pi * 0.25 / 3, rel=0.01)
    square = "".join(f"<point>{x} {y}</point>" for x, y in ((0, 0), (0.4, 0), (0.4, 0.2), (0, 0.2)))
    poly = f"""<link name="p"><pose>0 0 0.3 0 0 0</pose><inertial auto="true"/>
      <collision name="c"><geometry><polyline>{square}<height>0.1</height></polyline></geometry>
      </collision></link>"""
    world = World()
    world.insert_model(model_sdf(poly, "1.11"))
    assert world.total_mass("m") == pytest.approx(1000 * 0.4 * 0.2 * 0.1, rel=1e-6)
    world.run_for(1.0)
    assert world.link_pose("m", "p").position.z == pytest.approx(0.0, abs=1e-3)


def test_mesh_errors_collision_is_fatal_visual_is_a_warning(tmp_path) -> None:
    visual_only = """<link name="l"><visual name="v"><geometry><mesh><uri>gone.dae</uri></mesh>
      </geometry></visual></link>"""
    with pytest.warns(SDFWarning, match="visual mesh gone.dae not loaded"):
        world = world_of(visual_only)
    assert "m::l::v" not in [world.model.geom(i).name for i in range(world.model.ngeom)]
    with pytest.raises(SDFError, match=r"collision 'c'.*gone.stl"):
        world_of(
            '<link name="l"><collision name="c"><geometry><mesh><uri>gone.stl</uri></mesh>'
            "</geometry></collision></link>"
        )


def test_heightmap_terrain_holds_a_ball_at_the_image_height(tmp_path) -> None:
    import imageio.v3 as iio

    # a 33×33 ramp rising along +x from black (0) to white (2 m), and one bright top row (+y)
    ramp = np.tile(np.linspace(0, 255, 33), (33, 1)).astype(np.uint8)
    ramp[0, :] = 255
    iio.imwrite(tmp_path / "ramp.png", ramp)
    terrain = """<sdf version="1.6"><model name="terrain"><static>true</static><link name="l">
      <collision name="c"><geometry><heightmap><uri>ramp.png</uri><size>8 8 2</size>
      <pos>0 0 0.5</pos></heightmap></geometry></collision></link></model></sdf>"""
    (tmp_path / "terrain.sdf").write_text(terrain)
    world = World()
    world.insert_model(tmp_path / "terrain.sdf")
    field = world.model.hfield("terrain::l::c::hfield")
    assert tuple(field.nrow) + tuple(field.ncol) == (33, 33)
    data = world.model.hfield_data[field.adr[0] : field.adr[0] + 33 * 33].reshape(33, 33)
    assert data[-1].min() == 1.0 and data[0, 0] == 0.0  # MuJoCo's last row is the image's top
    for x in (-2.0, 0.0, 2.0):
        name = f"ball{x}"
        world.insert_model(sphere(name, x, 3.5))
    world.run_for(1.5)
    for x in (-2.0, 0.0, 2.0):
        # at x the ramp is at 0.5 + 2·(x + 4)/8; a 0.1 m ball on a 14° slope rests r/cos above it
        surface = 0.5 + 2 * (x + 4) / 8
        z = world.link_pose(f"ball{x}", "l").position.z
        assert z == pytest.approx(surface + 0.1 / math.cos(math.atan(0.25)), abs=0.03), x


def sphere(name: str, x: float, z: float) -> str:
    return f"""<sdf version="1.6"><model name="{name}"><pose>{x} -1 {z} 0 0 0</pose>
      <link name="l"><collision name="c"><geometry><sphere><radius>0.1</radius></sphere>
      </geometry><surface><friction><ode><mu>-1</mu></ode></friction></surface></collision>
      </link></model></sdf>"""


def test_missing_heightmap_image_is_a_clear_error() -> None:
    body = (
        '<link name="l"><collision name="c"><geometry><heightmap><uri>h.png</uri>'
        "</heightmap></geometry></collision></link>"
    )
    with pytest.raises(SDFError, match=r"heightmap h\.png"):
        world_of(body)


def test_lights_and_physics_settings() -> None:
    root = parse_string(
        """<sdf version="1.6"><world name="w"><gravity>0 0 -3.7</gravity>
        <physics type="ode"><max_step_size>0.002</max_step_size></physics>
        <light name="spot" type="spot"><pose>0 0 3 0 0 0</pose><cast_shadows>true</cast_shadows>
        <spot><inner_angle>0.3</inner_angle><outer_angle>0.6</outer_angle></spot></light>
        </world></sdf>"""
    )
    world = World(root.worlds[0])
    m = world.model
    assert m.opt.timestep == 0.002
    np.testing.assert_allclose(m.opt.gravity, [0, 0, -3.7])
    light = m.light("spot")
    assert light.type == mujoco.mjtLightType.mjLIGHT_SPOT
    assert m.light_cutoff[light.id] == pytest.approx(math.degrees(0.6))
    assert World(root.worlds[0], timestep=0.0005).model.opt.timestep == 0.0005


def test_universal_joint_without_axes_warns() -> None:
    with pytest.warns(SDFWarning, match="no axes"):
        world = world_of(link("a") + link("b", "0.3 0 1 0 0 0") + joint("u", "universal", "a", "b"))
    assert len(world.record("m").joints["u"]) == 2
