"""URDF and MJCF export of robots, checked against the SDF model as `World` compiles it."""

from __future__ import annotations

import math
from pathlib import Path

import mujoco
import numpy as np
import pytest
from lxml import etree

from pyrevolve.errors import RevolveError
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.revolve_bot.export import model_to_urdf, robot_to_mjcf, robot_to_urdf
from pyrevolve.SDF import elements as E
from pyrevolve.SDF.math import Vector3
from pyrevolve.simulation.world import World

EXAMPLES = Path(__file__).resolve().parents[2] / "experiments" / "examples" / "yaml"


def load(name: str) -> RevolveBot:
    robot = RevolveBot()
    robot.load_file(EXAMPLES / name)
    return robot


@pytest.fixture(scope="module")
def spider() -> RevolveBot:
    return load("spider.yaml")


def urdf_model(robot: RevolveBot) -> tuple[mujoco.MjModel, mujoco.MjData]:
    model = mujoco.MjSpec.from_string(robot_to_urdf(robot)).compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data


def world_inertia(model: mujoco.MjModel, data: mujoco.MjData, body: int) -> np.ndarray:
    r = data.ximat[body].reshape(3, 3)
    return r @ np.diag(model.body_inertia[body]) @ r.T


def test_urdf_elements(spider: RevolveBot) -> None:
    root = etree.fromstring(robot_to_urdf(spider).encode())
    assert root.tag == "robot" and root.get("name") == "robot_example_spider"
    compiler = root.find("mujoco/compiler")
    assert compiler is not None and compiler.attrib == {
        "discardvisual": "false",
        "fusestatic": "false",
    }
    links = root.findall("link")
    joints = root.findall("joint")
    assert len(links) == 9 and len(joints) == 8
    assert all(link.find("inertial/mass") is not None for link in links)
    for joint in joints:
        assert joint.get("type") == "revolute"
        assert joint.find("axis").get("xyz") == "0 1 0"  # the servo's y, in the child frame
        limit = joint.find("limit").attrib
        assert float(limit["lower"]) == -math.pi / 4 and float(limit["upper"]) == math.pi / 4
        assert (float(limit["effort"]), float(limit["velocity"])) == (0.17658, 5.235988)
    assert root.find("gazebo/plugin").get("filename") == "libRobotControlPlugin.so"
    assert spider.to_urdf() == robot_to_urdf(spider)


@pytest.mark.filterwarnings("ignore::pyrevolve.errors.RobotWarning")  # brainless robots
@pytest.mark.parametrize(
    "name", ["spider.yaml", "babyC.yaml", "gecko12.yaml", "Single_link.yaml", "robot_5.yaml"]
)
def test_urdf_matches_the_compiled_sdf_model(name: str) -> None:
    robot = load(name)
    m, d = urdf_model(robot)
    world = World()
    prefix = world.insert_model(robot.to_sdf_model(Vector3(0, 0, 0))) + "::"
    wm, wd = world.model, world.data
    mass = world.total_mass(prefix[:-2])
    assert abs(m.body_mass.sum() - mass) <= 1e-9 * mass
    assert m.njnt == len(robot.hinges()) == wm.njnt - 1  # the world adds the free joint
    for j in range(m.njnt):
        w = wm.joint(prefix + m.joint(j).name).id
        assert np.abs(d.xanchor[j] - wd.xanchor[w]).max() < 1e-9
        assert np.abs(d.xaxis[j] - wd.xaxis[w]).max() < 1e-9
        assert np.allclose(m.jnt_range[j], wm.jnt_range[w], rtol=0, atol=1e-12)
    for b in range(1, m.nbody):
        w = wm.body(prefix + m.body(b).name).id
        assert abs(m.body_mass[b] - wm.body_mass[w]) < 1e-12
        assert np.abs(d.xipos[b] - wd.xipos[w]).max() < 1e-9
        assert np.abs(world_inertia(m, d, b) - world_inertia(wm, wd, w)).max() < 1e-12
    # visuals and collisions are kept, each in its place
    assert m.ngeom == wm.ngeom - 2  # less the ground plane's two geoms
    for g in range(m.ngeom):
        geom = m.geom(g)
        w = wm.geom(f"{prefix}{m.body(geom.bodyid[0]).name}::{geom.name}").id
        assert np.abs(d.geom_xpos[g] - wd.geom_xpos[w]).max() < 1e-9
        assert np.abs(d.geom_xmat[g] - wd.geom_xmat[w]).max() < 1e-9
        assert np.allclose(m.geom_size[g], wm.geom_size[w])


def test_urdf_needs_a_tree() -> None:
    links = tuple(E.Link(n, inertial=E.Inertial(mass=1.0)) for n in ("a", "b", "c"))
    joints = (
        E.Joint("ab", "revolute", "a", "b", axis=E.JointAxis(lower=-1, upper=1)),
        E.Joint("cb", "revolute", "c", "b", axis=E.JointAxis(lower=-1, upper=1)),
    )
    with pytest.raises(RevolveError, match="link 'b' has two parent joints"):
        model_to_urdf(E.Model("loop", links=links, joints=joints))
    cycle = (
        E.Joint("bc", "fixed", "b", "c"),
        E.Joint("cb", "fixed", "c", "b"),
    )
    with pytest.raises(RevolveError, match="links b, c are not connected to the root link 'a'"):
        model_to_urdf(E.Model("cycle", links=links, joints=cycle))
    with pytest.raises(RevolveError, match="ball joints have no URDF form"):
        model_to_urdf(E.Model("m", links=links[:2], joints=(E.Joint("j", "ball", "a", "b"),)))


def test_urdf_axis_expressed_in_the_model_frame() -> None:
    """An axis given in the model frame is rotated into the (rotated) joint frame."""
    links = (
        E.Link("a", inertial=E.Inertial(mass=1.0)),
        E.Link("b", pose=E.FramedPose(0, 0, 1, 0, 0, math.pi / 2), inertial=E.Inertial(mass=1.0)),
    )
    axis = E.JointAxis(xyz=Vector3(1, 0, 0), expressed_in="__model__")
    root = model_to_urdf(
        E.Model("m", links=links, joints=(E.Joint("j", "continuous", "a", "b", axis=axis),))
    )
    xyz = [float(v) for v in root.find("joint/axis").get("xyz").split()]
    assert np.allclose(xyz, [0, -1, 0], atol=1e-12)  # model x is the child's −y
    assert root.find("joint").get("type") == "continuous"


def test_mjcf_is_a_standalone_model(spider: RevolveBot) -> None:
    xml = robot_to_mjcf(spider)
    assert spider.to_mjcf() == xml
    m = mujoco.MjModel.from_xml_string(xml)
    assert m.nu == 8 and m.njnt == 9  # 8 servos; 8 hinges and the robot's free joint
    robot_bodies = [b for b in range(m.nbody) if m.body(b).name.startswith("example_spider::")]
    mass = sum(m.body_mass[b] for b in robot_bodies)
    assert abs(mass - 0.2572) < 1e-6  # MuJoCo's XML writer keeps 6 significant digits
    assert np.allclose(m.actuator_forcerange, [-0.17658, 0.17658])
    core = m.body("example_spider::Core").id
    d = mujoco.MjData(m)
    mujoco.mj_step(m, d, nstep=1000)  # it falls onto the ground plane and rests there
    mujoco.mj_forward(m, d)
    assert 0.02 < d.xpos[core][2] < 0.1 and np.isfinite(d.qpos).all()
