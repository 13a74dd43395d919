"""A robot as URDF or as a standalone MuJoCo MJCF file.

URDF (`robot_to_urdf`): the links, boxes and revolute joints of the robot's SDF model, named
``robot_{id}`` as Revolve's URDF builder named it. URDF places a joint at its child link's
origin, while SDF gives the joint its own frame inside the child link; so here each child
link's frame *is* its joint frame, and everything the link carries (inertial, visuals,
collisions) is re-expressed in that frame. The controller plugin goes into a ``<gazebo>``
element, as in Revolve, and a ``<mujoco>`` element keeps MuJoCo's URDF importer from fusing
links or dropping visuals.

MJCF (`robot_to_mjcf`): the robot compiled exactly as `World` compiles it, on the default
world's ground plane and under its sun, with one velocity servo per hinge. The brain is not
part of the file: the actuators hold whatever ``ctrl`` the user gives them.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from lxml import etree

from ..errors import RevolveError
from ..SDF import elements as E
from ..SDF.frames import MODEL_FRAME, FrameGraph, model_frame_graph
from ..SDF.math import Pose, Vector3

if TYPE_CHECKING:
    from .revolve_bot import RevolveBot

__all__ = ["MUJOCO_URDF_COMPILER", "model_to_urdf", "robot_to_mjcf", "robot_to_urdf"]

#: Compiler options for MuJoCo's URDF importer (it fuses fixed links and drops visuals otherwise).
MUJOCO_URDF_COMPILER = {"discardvisual": "false", "fusestatic": "false"}

_URDF_JOINT_TYPES = {"revolute", "continuous", "prismatic", "fixed"}


def _num(value: float) -> str:
    """A float written exactly (shortest round-trip form), without ``-0``."""
    value = float(value)
    if value == 0:
        return "0"
    text = repr(value)
    return text[:-2] if text.endswith(".0") else text


def _nums(values: object) -> str:
    return " ".join(_num(v) for v in values)  # type: ignore[attr-defined]


def _origin(parent: etree._Element, pose: Pose) -> None:
    """An ``<origin xyz rpy>`` child (omitted for the identity)."""
    rpy = pose.rotation.get_rpy()
    xyz = tuple(pose.position)
    if all(float(v) == 0 for v in (*xyz, *rpy)):
        return
    etree.SubElement(parent, "origin", xyz=_nums(xyz), rpy=_nums(rpy))


def _geometry(parent: etree._Element, geometry: E.Geometry, where: str) -> None:
    el = etree.SubElement(parent, "geometry")
    if isinstance(geometry, E.Box):
        etree.SubElement(el, "box", size=_nums(geometry.size))
    elif isinstance(geometry, E.Sphere):
        etree.SubElement(el, "sphere", radius=_num(geometry.radius))
    elif isinstance(geometry, E.Cylinder):
        etree.SubElement(el, "cylinder", radius=_num(geometry.radius), length=_num(geometry.length))
    elif isinstance(geometry, E.Mesh):
        etree.SubElement(el, "mesh", filename=geometry.uri, scale=_nums(geometry.scale))
    else:
        raise RevolveError(f"{where}: {type(geometry).__name__} geometry has no URDF equivalent")


def _check_relative(pose: E.FramedPose, where: str) -> None:
    if pose.relative_to:
        raise RevolveError(f"{where}: poses relative to '{pose.relative_to}' are not supported")


def model_to_urdf(model: E.Model, name: str | None = None) -> etree._Element:
    """The ``<robot>`` element of an SDF model whose links and joints form one tree.

    Raises `RevolveError` for what URDF cannot say (nested models, loops, joint types other
    than revolute, continuous, prismatic and fixed).
    """
    if model.models:
        raise RevolveError(f"model '{model.name}': nested models cannot be written as URDF")
    graph = model_frame_graph(model)
    names = {link.name for link in model.links}
    parent_joint: dict[str, E.Joint] = {}
    for joint in model.joints:
        if joint.type not in _URDF_JOINT_TYPES:
            raise RevolveError(
                f"model '{model.name}' joint '{joint.name}': {joint.type} joints have no URDF form"
            )
        if joint.parent == "world" or joint.child == "world":
            raise RevolveError(f"model '{model.name}' joint '{joint.name}': URDF has no 'world'")
        for end in (joint.parent, joint.child):
            if end not in names:
                raise RevolveError(
                    f"model '{model.name}' joint '{joint.name}': unknown link '{end}'"
                )
        if joint.child in parent_joint:
            raise RevolveError(
                f"model '{model.name}': link '{joint.child}' has two parent joints "
                f"('{parent_joint[joint.child].name}', '{joint.name}'); URDF needs a tree"
            )
        parent_joint[joint.child] = joint
    roots = [link.name for link in model.links if link.name not in parent_joint]
    if len(roots) != 1:
        raise RevolveError(
            f"model '{model.name}': URDF needs exactly one root link, found "
            f"{', '.join(roots) or 'none (the joints form a loop)'}"
        )
    reached, todo = {roots[0]}, [roots[0]]
    while todo:
        parent = todo.pop()
        for joint in model.joints:
            if joint.parent == parent and joint.child not in reached:
                reached.add(joint.child)
                todo.append(joint.child)
    if reached != names:
        raise RevolveError(
            f"model '{model.name}': links {', '.join(sorted(names - reached))} are not "
            f"connected to the root link '{roots[0]}' (the joints form a loop)"
        )

    # the URDF frame of every link: its parent joint's frame, or its own for the root
    frame: dict[str, Pose] = {}
    for link in model.links:
        joint = parent_joint.get(link.name)
        frame[link.name] = graph.resolve(joint.name if joint else link.name)

    robot = etree.Element("robot", name=name if name is not None else model.name)
    extension = etree.SubElement(robot, "mujoco")
    etree.SubElement(extension, "compiler", MUJOCO_URDF_COMPILER)
    for link in model.links:
        _link(robot, link, frame[link.name].inverse() * graph.resolve(link.name))
    for joint in model.joints:
        _joint(robot, joint, frame[joint.parent].inverse() * frame[joint.child], graph, model)
    if model.plugins:
        gazebo = etree.SubElement(robot, "gazebo")
        for plugin in model.plugins:
            gazebo.append(plugin.element)
    return robot


def _link(robot: etree._Element, link: E.Link, x_ul: Pose) -> None:
    """A ``<link>``; ``x_ul`` is the SDF link frame in the URDF link frame."""
    where = f"link '{link.name}'"
    el = etree.SubElement(robot, "link", name=link.name)
    inertial = link.inertial
    _check_relative(inertial.pose, where)
    iel = etree.SubElement(el, "inertial")
    _origin(iel, x_ul * inertial.pose.transform)
    etree.SubElement(iel, "mass", value=_num(inertial.mass))
    t = inertial.inertia
    etree.SubElement(
        iel,
        "inertia",
        ixx=_num(t.ixx),
        ixy=_num(t.ixy),
        ixz=_num(t.ixz),
        iyy=_num(t.iyy),
        iyz=_num(t.iyz),
        izz=_num(t.izz),
    )
    for visual in link.visuals:
        _check_relative(visual.pose, f"{where} visual '{visual.name}'")
        vel = etree.SubElement(el, "visual", name=visual.name)
        _origin(vel, x_ul * visual.pose.transform)
        _geometry(vel, visual.geometry, f"{where} visual '{visual.name}'")
        if visual.material is not None:
            material = etree.SubElement(vel, "material", name=f"{visual.name}_material")
            etree.SubElement(material, "color", rgba=_nums(visual.material.diffuse))
    for collision in link.collisions:
        _check_relative(collision.pose, f"{where} collision '{collision.name}'")
        cel = etree.SubElement(el, "collision", name=collision.name)
        _origin(cel, x_ul * collision.pose.transform)
        _geometry(cel, collision.geometry, f"{where} collision '{collision.name}'")


def _joint(
    robot: etree._Element, joint: E.Joint, origin: Pose, graph: FrameGraph, model: E.Model
) -> None:
    """A ``<joint>``; ``origin`` is the child's URDF frame (= the joint frame) in the parent's."""
    axis = joint.axis or E.JointAxis()
    kind = joint.type
    if kind == "revolute" and not axis.limited:
        kind = "continuous"
    el = etree.SubElement(robot, "joint", name=joint.name, type=kind)
    _origin(el, origin)
    etree.SubElement(el, "parent", link=joint.parent)
    etree.SubElement(el, "child", link=joint.child)
    if kind == "fixed":
        return
    etree.SubElement(el, "axis", xyz=_nums(_axis_in_joint(joint, axis, graph, model)))
    if kind in ("revolute", "prismatic"):
        effort = axis.effort if axis.effort >= 0 else E.INFINITE_LIMIT
        velocity = axis.velocity if axis.velocity >= 0 else E.INFINITE_LIMIT
        etree.SubElement(
            el,
            "limit",
            lower=_num(axis.lower),
            upper=_num(axis.upper),
            effort=_num(effort),
            velocity=_num(velocity),
        )
    if axis.damping or axis.friction:
        etree.SubElement(el, "dynamics", damping=_num(axis.damping), friction=_num(axis.friction))


def _axis_in_joint(joint: E.Joint, axis: E.JointAxis, graph: FrameGraph, model: E.Model) -> Vector3:
    """The joint axis as a unit vector in the joint frame."""
    direction = axis.xyz.normalized()
    if axis.expressed_in in ("", joint.name):
        return direction
    x_mj = graph.resolve(joint.name)
    if axis.expressed_in == MODEL_FRAME:
        x_mf = Pose()
    elif axis.expressed_in in graph:
        x_mf = graph.resolve(axis.expressed_in)
    else:
        raise RevolveError(
            f"model '{model.name}' joint '{joint.name}': axis expressed in unknown frame "
            f"'{axis.expressed_in}'"
        )
    return x_mj.rotation.conjugate().rotate(x_mf.rotation.rotate(direction))


def robot_to_urdf(robot: RevolveBot) -> str:
    """The robot as URDF text (robot name ``robot_{id}``)."""
    model = robot.to_sdf_model(Pose())
    element = model_to_urdf(model, f"robot_{robot.id}")
    etree.cleanup_namespaces(element)
    text = etree.tostring(element, pretty_print=True, encoding="unicode")
    return '<?xml version="1.0"?>\n' + text


def robot_to_mjcf(
    robot: RevolveBot,
    pose: Pose | Vector3 | None = None,
    *,
    timestep: float = 0.001,
    update_rate: float = 8.0,
) -> str:
    """A standalone MJCF: the robot at ``pose`` (default 0.25 m up) on a ground plane, with
    its hinge servos as velocity actuators (``ctrl`` = target joint speed, rad/s)."""
    from ..SDF.parser import parse_string
    from ..simulation.compiler import add_light, add_model, assign_friction_priorities, new_spec
    from ..simulation.world import DEFAULT_WORLD_SDF
    from .controllers import RobotController
    from .sdf_builder import CONTROLLER_FILENAME

    ground = parse_string(DEFAULT_WORLD_SDF).worlds[0]
    spec = new_spec(timestep=timestep, gravity=ground.gravity, scene=ground.scene)
    spec.modelname = f"robot_{robot.id}"
    for light in ground.lights:
        add_light(spec.worldbody, light, "")
    for model in ground.models:
        add_model(spec, model)
    record = add_model(spec, robot.to_sdf_model(pose, update_rate=update_rate))
    for _scope, plugin in record.plugins:
        if plugin.filename == CONTROLLER_FILENAME:
            RobotController.prepare(spec, record, plugin)
    assign_friction_priorities(spec)
    try:
        spec.compile()
    except ValueError as exc:
        raise RevolveError(f"robot '{robot.id}' does not compile for MuJoCo: {exc}") from None
    return spec.to_xml()
