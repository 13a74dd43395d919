"""Every corpus model and world compiles, simulates 2 s stably, and behaves as its physics says.

The expected behaviours are those of Gazebo (Gazebo with gravity 9.8 on a
ground plane, plugins not running).
"""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import mujoco
import numpy as np
import pytest

from pyrevolve.errors import InstabilityWarning
from pyrevolve.SDF.math import Vector3
from pyrevolve.simulation import World

CORPUS = Path(__file__).parent.parent / "data" / "sdf_models"
MODELS = sorted(
    p.name
    for p in CORPUS.iterdir()
    if p.is_dir() and p.name not in ("worlds", "sun", "ground_plane")
)
WORLDS = sorted(p.name for p in (CORPUS / "worlds").iterdir())


def world_with(name: str) -> World:
    world = World(model_path=[CORPUS])
    world.insert_model(f"model://{name}")
    return world


def z_of(world: World, model: str, link: str) -> float:
    return world.link_pose(model, link).position.z


@pytest.mark.parametrize("name", MODELS)
def test_model_simulates_two_seconds_stably(name: str) -> None:
    world = world_with(name)
    with warnings.catch_warnings():
        warnings.simplefilter("error", InstabilityWarning)
        world.run_for(2.0)
    assert world.stable
    assert math.isclose(world.time, 2.0, abs_tol=1e-6)
    assert np.isfinite(world.data.qpos).all()


@pytest.mark.parametrize("name", WORLDS)
def test_world_simulates_two_seconds_stably(name: str) -> None:
    world = World(CORPUS / "worlds" / name, model_path=[CORPUS])
    with warnings.catch_warnings():
        warnings.simplefilter("error", InstabilityWarning)
        world.run_for(2.0)
    assert world.stable and world.model_names()


# --- behaviour each model's physics implies ------------------------------------------------


def test_ground_plane_holds_a_dropped_cube_at_half_its_size() -> None:
    world = World(CORPUS / "worlds" / "simple_arm.world", model_path=[CORPUS])
    world.insert_model(
        """<sdf version="1.6"><model name="cube"><pose>3 0 0.3 0 0 0</pose><link name="l">
        <collision name="c"><geometry><box><size>0.2 0.2 0.2</size></box></geometry></collision>
        </link></model></sdf>"""
    )
    world.run_for(1.5)
    assert z_of(world, "cube", "l") == pytest.approx(0.1, abs=1e-3)
    assert world.model_velocity("cube")[0].norm() < 1e-3


def test_ground_plane_friction_is_100_and_static() -> None:
    world = World(CORPUS / "worlds" / "simple_arm.world", model_path=[CORPUS])
    geom = world.model.geom("ground_plane::link::collision")
    assert geom.friction[0] == pytest.approx(100.0)
    assert world.record("ground_plane").root_bodies == ["ground_plane::link"]
    assert world.model.body("ground_plane::link").jntnum == 0


def test_sun_is_a_directional_light_with_its_direction() -> None:
    world = World(CORPUS / "worlds" / "simple_arm.world", model_path=[CORPUS])
    light = world.model.light("sun")
    assert light.type == mujoco.mjtLightType.mjLIGHT_DIRECTIONAL
    direction = np.array([-0.5, 0.1, -0.9]) / np.linalg.norm([-0.5, 0.1, -0.9])
    np.testing.assert_allclose(world.model.light_dir[light.id], direction, atol=1e-6)
    assert world.model.light_castshadow[light.id]


def test_double_pendulum_swings_and_conserves_energy() -> None:
    world = world_with("double_pendulum_with_base")
    name = "double_pendulum_with_base"
    assert world.total_mass(name) == pytest.approx(102.0)
    energy0 = None
    for _ in range(4):
        mujoco.mj_energyPos(world.model, world.data)
        mujoco.mj_energyVel(world.model, world.data)
        energy = float(world.data.energy.sum())
        energy0 = energy if energy0 is None else energy0
        assert energy == pytest.approx(energy0, rel=0.02, abs=0.5)
        world.run_for(0.5)
    upper = world.joint_position(name, "upper_joint")[0]
    lower = world.joint_position(name, "lower_joint")[0]
    assert abs(upper) > 0.2 and abs(lower) > 0.2  # both arms swing
    base = world.link_pose(name, "base").position
    assert base.z == pytest.approx(0.0, abs=0.01)  # the 100 kg base stands still


def test_simple_arm_14_and_15_files_give_the_same_joint_axes() -> None:
    results = []
    for filename in ("model-1_4.sdf", "model.sdf"):
        world = World(model_path=[CORPUS])
        world.insert_model(CORPUS / "simple_arm" / filename)
        m = world.model
        results.append(
            {
                m.joint(i).name: (m.jnt_axis[i].copy(), m.jnt_pos[i].copy())
                for i in range(m.njnt)
                if m.jnt_type[i] != mujoco.mjtJoint.mjJNT_FREE
            }
        )
    assert results[0].keys() == results[1].keys() and len(results[0]) == 4
    for name, (axis, pos) in results[0].items():
        np.testing.assert_allclose(axis, results[1][name][0], atol=1e-12)
        np.testing.assert_allclose(pos, results[1][name][1], atol=1e-12)


def test_simple_arm_wrist_slides_to_its_lower_limit_and_pan_joints_stay() -> None:
    world = world_with("simple_arm")
    assert world.total_mass("simple_arm") == pytest.approx(103.5)
    world.run_for(1.0)
    assert world.joint_position("simple_arm", "arm_wrist_lift_joint")[0] == pytest.approx(
        -0.8, abs=0.01
    )
    for joint in ("arm_shoulder_pan_joint", "arm_elbow_pan_joint"):
        assert abs(world.joint_position("simple_arm", joint)[0]) < 1e-6


def test_simple_arm_gripper_nests_both_models_and_holds_the_load() -> None:
    world = world_with("simple_arm_gripper")
    record = world.record("simple_arm_gripper")
    assert (
        "simple_arm::arm_wrist_roll" in record.bodies and "simple_gripper::riser" in record.bodies
    )
    assert world.total_mass("simple_arm_gripper") == pytest.approx(114.8)
    # the zero-range wrist joint is a weld: the gripper hangs from the wrist
    assert record.joints["arm_gripper_joint"] == []
    world.run_for(1.5)
    lift = world.joint_position("simple_arm_gripper", "simple_arm::arm_wrist_lift_joint")[0]
    assert lift == pytest.approx(-0.8, abs=0.02)
    base = world.link_pose("simple_arm_gripper", "simple_arm::arm_base")
    assert abs(base.rotation.get_rpy()[0]) < 0.01 and abs(base.rotation.get_rpy()[1]) < 0.01


def test_box_on_frictionless_plane_slides_with_gazebo_min_friction() -> None:
    world = World(CORPUS / "worlds" / "box_plane_low_friction_test.world", model_path=[CORPUS])
    world.run_for(0.2)
    world.data.joint("box::link::__free__").qvel[0] = 1.0  # a tangential push
    world.run_for(1.0)
    vx = world.model_velocity("box")[0].x
    # Gazebo: min(0.1, 0) = 0, slides forever; MuJoCo's max rule would decelerate to 0.02 m/s
    assert vx == pytest.approx(1.0, abs=0.01)


def test_ragdoll_stands_with_per_link_gravity() -> None:
    world = world_with("ragdoll")
    head0 = z_of(world, "ragdoll", "head")
    assert world.total_mass("ragdoll") == pytest.approx(83.0)
    m = world.model
    off = [n for n in world.record("ragdoll").bodies.values() if m.body_gravcomp[m.body(n).id] == 1]
    assert len(off) == 22
    world.run_for(2.0)
    assert z_of(world, "ragdoll", "head") == pytest.approx(head0, abs=0.02)


@pytest.mark.parametrize(
    ("name", "chassis", "mass"),
    [
        ("cart_front_steer", "chassis", 12.0),
        ("cart_rigid_suspension", "chassis", 12.0),
        ("pioneer2dx", "chassis", 8.67),
        ("trisphere_cycle", "frame", 14.5),
        ("follower_vehicle", "chassis", 6.24),
    ],
)
def test_vehicles_rest_on_their_wheels(name: str, chassis: str, mass: float) -> None:
    world = world_with(name)
    assert world.total_mass(name) == pytest.approx(mass, rel=0.01)
    start = world.link_pose(name, chassis)
    world.run_for(1.0)
    end = world.link_pose(name, chassis)
    assert (end.position - start.position).norm() < 0.01
    assert end.rotation.is_close(start.rotation, 2e-3)
    touching = {
        (c.link1, c.collision1) if c.model1 == name else (c.link2, c.collision2)
        for c in world.contacts(name)
    }
    assert len(touching) >= 3  # three or four wheels (pioneer2dx: two and its castor)
    assert (chassis, "collision") not in touching


def test_pioneer3at_drops_one_centimetre_onto_its_four_wheels() -> None:
    world = world_with("pioneer3at")
    z0 = z_of(world, "pioneer3at", "chassis")
    world.run_for(1.0)
    assert z_of(world, "pioneer3at", "chassis") == pytest.approx(z0 - 0.01, abs=0.004)
    wheels = {
        c.link1 if c.model1 == "pioneer3at" else c.link2 for c in world.contacts("pioneer3at")
    }
    assert len(wheels) == 4 and all("wheel" in w for w in wheels)


def test_pioneer2dx_wheels_spin_about_the_model_y_axis() -> None:
    world = world_with("pioneer2dx")
    for joint in ("left_wheel_hinge", "right_wheel_hinge"):
        jid = world.model.joint(f"pioneer2dx::{joint}").id
        body = world.model.jnt_bodyid[jid]
        axis_world = world.data.xmat[body].reshape(3, 3) @ world.model.jnt_axis[jid]
        assert abs(abs(axis_world[1]) - 1.0) < 1e-6


def test_cart_front_steer_steering_axis_is_near_vertical() -> None:
    world = world_with("cart_front_steer")
    m, d = world.model, world.data
    steering = [
        m.joint(i).name for i in range(m.njnt) if m.joint(i).name.endswith("_steering_joint")
    ] or [n[0] for n in world.record("cart_front_steer").joints.values() if len(n) == 2]
    assert steering
    for name in steering:
        jid = m.joint(name).id
        axis = d.xmat[m.jnt_bodyid[jid]].reshape(3, 3) @ m.jnt_axis[jid]
        assert abs(axis[2]) > math.cos(math.radians(10))  # ≈ vertical (5° caster)


def test_cart_soft_suspension_rises_to_the_upper_stop() -> None:
    world = world_with("cart_soft_suspension")
    z0 = z_of(world, "cart_soft_suspension", "chassis")
    world.run_for(1.0)
    assert z_of(world, "cart_soft_suspension", "chassis") - z0 == pytest.approx(0.0375, abs=0.003)


def test_mass_on_rails_stays_put_despite_overlapping_links() -> None:
    world = world_with("mass_on_rails")
    world.run_for(2.0)
    assert abs(world.joint_position("mass_on_rails", world_joint(world, "mass_on_rails"))[0]) < 0.01


def world_joint(world: World, model: str) -> str:
    return next(name for name, mj in world.record(model).joints.items() if mj)


def test_demo_joint_types_prismatic_spring_oscillates_with_its_period() -> None:
    world = world_with("demo_joint_types")
    joint = "prismatic_demo"
    samples = []
    for _ in range(1500):
        world.step(1)
        samples.append(world.joint_position("demo_joint_types", joint)[0])
    x = np.array(samples)
    # 1 kg on a 100 N/m spring under gravity: centre −m g / k = −0.098 m, period 2π/10 = 0.63 s
    assert (x.max() + x.min()) / 2 == pytest.approx(-0.098, abs=0.01)
    crossings = np.flatnonzero(np.diff(np.sign(x + 0.098)) > 0)
    period = np.diff(crossings).mean() * world.timestep
    assert period == pytest.approx(2 * math.pi / 10, rel=0.03)


def test_demo_joint_types_gearbox_turns_the_output_at_minus_five_times() -> None:
    world = world_with("demo_joint_types")
    record = world.record("demo_joint_types")
    assert "demo_joint_types::gearbox_demo" in record.equalities
    world.run_for(1.0)
    inp = world.joint_position("demo_joint_types", "gearbox_input_joint")[0]
    out = world.joint_position("demo_joint_types", "gearbox_output_joint")[0]
    assert abs(inp) > 0.05
    assert out == pytest.approx(-5 * inp, rel=0.02, abs=1e-3)


def test_demo_joint_damping_arms_match_their_damping_ratios() -> None:
    world = world_with("demo_joint_damping")
    name = "demo_joint_damping"
    joints = sorted(n for n, mj in world.record(name).joints.items() if mj)
    m = world.model
    damping = {j: m.dof_damping[m.joint(f"{name}::{j}").dofadr[0]] for j in joints}
    trace = {j: [] for j in joints}
    for _ in range(1500):
        world.step(1)
        for j in joints:
            trace[j].append(world.joint_position(name, j)[0])
    target = -math.pi / 4
    by_damping = sorted(joints, key=lambda j: damping[j])
    ringing, critical, creeping = (np.array(trace[j]) for j in by_damping)
    assert ringing.min() < target - 0.1  # c = 0.05: overshoots
    assert critical.min() > target - 0.02 and critical[300] == pytest.approx(target, abs=0.05)
    assert creeping[300] > target / 2  # c = 5: slow creep
    assert critical[-1] == pytest.approx(target, abs=0.01)
    # overdamped: the slow mode x = target·(1 − exp(−t·k/c)) with k = 7, c = 5
    t = 1500 * world.timestep
    assert creeping[-1] == pytest.approx(target * (1 - math.exp(-t * 7 / 5)), abs=0.01)
    early, late = np.abs(ringing[:300] - target).max(), np.abs(ringing[-300:] - target).max()
    assert late < 0.5 * early  # c = 0.05 rings down over about a second


def test_wood_cube_settles_with_sub_millimetre_penetration() -> None:
    world = world_with("wood_cube_10cm")
    world.run_for(1.0)
    assert z_of(world, "wood_cube_10cm", "link") == pytest.approx(0.05, abs=1e-3)


def test_cricket_ball_rests_at_its_radius_and_rolls_when_pushed() -> None:
    world = world_with("cricket_ball")
    world.run_for(0.5)
    assert z_of(world, "cricket_ball", "link") == pytest.approx(0.0375, abs=5e-4)
    world.data.joint("cricket_ball::link::__free__").qvel[0] = 0.5
    world.run_for(1.0)
    assert world.model_velocity("cricket_ball")[0].norm() > 0.25  # rolls on (2/7 lost to spin)


def test_static_tables_do_not_move_and_support_a_cube() -> None:
    world = world_with("table")
    world.insert_model(
        """<sdf version="1.6"><model name="cube"><pose>0 0 1.3 0 0 0</pose><link name="l">
        <collision name="c"><geometry><box><size>0.1 0.1 0.1</size></box></geometry></collision>
        </link></model></sdf>"""
    )
    world.run_for(1.0)
    assert z_of(world, "cube", "l") == pytest.approx(1.015 + 0.05, abs=2e-3)
    assert world.model.body("table::link").jntnum == 0


def test_cafe_table_top_is_at_0775() -> None:
    world = world_with("cafe_table")
    world.insert_model(
        """<sdf version="1.6"><model name="cube"><pose>0 0 1.0 0 0 0</pose><link name="l">
        <collision name="c"><geometry><box><size>0.1 0.1 0.1</size></box></geometry></collision>
        </link></model></sdf>"""
    )
    world.run_for(1.0)
    assert z_of(world, "cube", "l") == pytest.approx(0.775 + 0.05, abs=3e-3)


def test_quadrotor_falls_and_rests_on_its_frame() -> None:
    world = world_with("quadrotor")
    world.run_for(2.0)
    assert world.model_velocity("quadrotor")[0].norm() < 1e-2
    assert any(c.model1 == "quadrotor" or c.model2 == "quadrotor" for c in world.contacts())


def test_textured_shapes_are_three_free_unit_mass_bodies_resting() -> None:
    world = world_with("textured_shapes")
    record = world.record("textured_shapes")
    assert len(record.root_bodies) == 3
    for body in record.root_bodies:
        assert world.model.body(body).mass[0] == pytest.approx(1.0)
        np.testing.assert_allclose(world.model.body(body).inertia, [1, 1, 1])
    world.run_for(1.0)
    for link in record.bodies:
        assert world.link_velocity("textured_shapes", link)[0].norm() < 1e-2


def test_mj_mech_stands_on_its_femurs() -> None:
    world = world_with("mj_mech")
    assert world.total_mass("mj_mech") == pytest.approx(1.0)
    world.run_for(2.0)
    body = world.record("mj_mech").canonical_body
    z = world.data.body(body).xpos[2]
    assert z > 0.02  # the chassis has not collapsed onto the ground


def test_cinder_block_rests_stably() -> None:
    world = world_with("cinder_block")
    assert world.total_mass("cinder_block") == pytest.approx(5.0)
    start = world.link_pose("cinder_block", "link").position
    world.run_for(1.5)
    assert (world.link_pose("cinder_block", "link").position - start).norm() < 0.01


def test_mud_world_three_pendulums_swing_identically() -> None:
    world = World(CORPUS / "worlds" / "mud.world", model_path=[CORPUS])
    names = ["pendulum_thick_mud", "pendulum_thin_mud", "pendulum_no_mud"]
    xs = [world.model_pose(n).position.x for n in names]
    assert xs == pytest.approx([-2.0, 0.0, 2.0])
    world.run_for(1.0)
    angles = [world.joint_position(n, "upper_joint")[0] for n in names]
    assert abs(angles[0]) > 0.2
    assert angles == pytest.approx([angles[0]] * 3, abs=1e-6)
    # the mud boxes collide without contact: nothing touches them
    assert not [c for c in world.contacts() if "mud_pit" in c.model1 + c.model2]


def test_simple_arm_world_uses_default_physics() -> None:
    world = World(CORPUS / "worlds" / "simple_arm.world", model_path=[CORPUS])
    assert world.timestep == 0.001
    np.testing.assert_allclose(world.model.opt.gravity, [0, 0, -9.8])
    assert set(world.model_names()) == {"ground_plane", "simple_arm"}


def test_shapes_world_cone_mass_comes_from_density_and_all_rest() -> None:
    world = World(CORPUS / "worlds" / "shapes.sdf", model_path=[CORPUS])
    assert world.total_mass("cone") == pytest.approx(math.pi * 0.25 / 3, rel=0.01)
    starts = {n: world.model_pose(n).position for n in world.model_names()}
    world.run_for(1.0)
    for name, start in starts.items():
        assert (world.model_pose(name).position - start).norm() < 0.01, name


def test_vector_pose_insertion_places_a_model() -> None:
    world = world_with("cricket_ball")
    world.insert_model("model://wood_cube_10cm", Vector3(1, 2, 0), name="cube2")
    assert world.link_pose("cube2", "link").position.x == pytest.approx(1.0)
    assert world.link_pose("cube2", "link").position.y == pytest.approx(2.0)
