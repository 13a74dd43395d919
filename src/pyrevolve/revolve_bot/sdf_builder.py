"""RevolveBot → SDF object model: the links, joints and controller plugin Revolve generates.

Names follow Revolve (pyrevolve/revolve_bot/revolve_module.py): the core link is ``Core``; each
hinge starts a link ``{slot_chain}_Leg`` joined by ``component_{slot_chain}_ActiveHinge__joint``,
where the slot chain spells the slots from the core (``S``, ``N``, ``E``, ``W``). Other modules
are fixed to the link they hang from. Each link's inertial is the exact sum of its boxes
(centre of mass and parallel-axis inertia; Revolve's builder also moved the link by twice the
centre of mass, which is not repeated here). The controller configuration goes into a
``<plugin name="robot_controller">`` with ``rv:robot_config``, which the simulation reads.
"""

from __future__ import annotations

import copy
import functools
import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
from lxml import etree

from ..numerics import Remembered, dot, float_bits, matmul, weighted_sum
from ..SDF import elements as E
from ..SDF.math import (
    Pose,
    Quat,
    Quaternion,
    Vec,
    Vector3,
    pose_mul,
    pose_transform,
    quat_conjugate,
    quat_matrix,
    quat_mul,
    quat_normalized,
    quat_rotate,
    quat_rpy,
    vec_sub,
)
from ..SDF.parser import canonical_xml
from .brain.base import RV_NS, format_value, rv
from .modules import (
    SLOT_LETTERS,
    ActiveHingeModule,
    Box,
    BrickSensorModule,
    CoreModule,
    RevolveModule,
    Slot,
    TouchSensorModule,
)

if TYPE_CHECKING:
    from .revolve_bot import RevolveBot

__all__ = [
    "CONTROLLER_FILENAME",
    "CONTROLLER_PLUGIN",
    "DEFAULT_UPDATE_RATE",
    "BodyLayout",
    "PartBox",
    "box_frames",
    "collision_boxes",
    "plugin_with_brain",
    "robot_to_model",
]

CONTROLLER_PLUGIN = "robot_controller"
CONTROLLER_FILENAME = "libRobotControlPlugin.so"
DEFAULT_UPDATE_RATE = 8.0  # Hz of simulated time, Revolve's default
SERVO_P_GAIN = 0.9
ROBOT_SURFACE = E.Surface(mu=1.0, mu2=1.0, kp=9.0e4, kd=1.0e7 / 3)


_slot_frames: dict[tuple[int, float, bool], tuple[Slot, Quat]] = {}


def _slot_frame(slot: Slot, orientation_deg: float, flip: bool) -> Quat:
    """The rotation taking the x and y axes to (±normal, tangent turned about the normal),
    remembered per slot (the modules' slots are few and fixed)."""
    key = (id(slot), orientation_deg, flip)
    known = _slot_frames.get(key)
    if known is not None and known[0] is slot:
        return known[1]
    tangent = Quaternion.from_angle_axis(math.radians(orientation_deg), slot.normal).rotate(
        slot.tangent
    )
    n = -slot.normal if flip else slot.normal
    basis = np.column_stack([n.to_array(), tangent.to_array(), n.cross(tangent).to_array()])
    frame = Quaternion.from_matrix(basis).wxyz
    _slot_frames[key] = (slot, frame)
    return frame


def _point(v: Vector3) -> Vec:
    return (v.x, v.y, v.z)


def attach(
    x_parent: tuple[Vec, Quat], parent_slot: Slot, child_slot: Slot, orientation_deg: float
) -> tuple[Vec, Quat]:
    """The pose (position, rotation) of a child whose ``child_slot`` sits on ``parent_slot``
    of a part at ``x_parent``: normals opposed, tangents aligned after turning the child's
    tangent by ``orientation_deg`` about its slot normal. (R = R₂·R₁ᵀ with
    R₁ = [n_c, t_c, n_c×t_c] and R₂ = [−n_p, t_p, −n_p×t_p], as Revolve's ``align``.)"""
    position, rotation = x_parent
    r2 = _slot_frame(parent_slot, 0.0, True)
    r1 = _slot_frame(child_slot, float(orientation_deg), False)
    turned = quat_normalized(quat_mul(quat_mul(rotation, r2), quat_conjugate(r1)))
    p_p = pose_transform(position, rotation, _point(parent_slot.position))
    return vec_sub(p_p, quat_rotate(turned, _point(child_slot.position))), turned


_IDENTITY: tuple[Vec, Quat] = ((0.0, 0.0, 0.0), (1.0, 0.0, 0.0, 0.0))


@dataclass
class _Part:
    """One collision box placed in a link frame."""

    name: str
    chain: str  # the slot chain of its module (as in the name)
    box: Box
    position: Vec  # of the part frame in the link frame; the box centre is at
    rotation: Quat  # (position, rotation) * box.offset
    rgb: tuple[float, float, float]
    centre: Vec = field(init=False)  # the box centre in the link frame (axes: the part's)

    def __post_init__(self) -> None:
        self.centre = pose_transform(self.position, self.rotation, _point(self.box.offset))


@dataclass
class _LinkBuild:
    name: str
    position: Vec  # in the model frame
    rotation: Quat
    parts: list[_Part] = field(default_factory=list)
    sensors: list[E.Sensor] = field(default_factory=list)


class _Builder:
    def __init__(self, robot: RevolveBot):
        self.robot = robot
        self.links: list[_LinkBuild] = []
        self.joints: list[E.Joint] = []
        self.sensors: list[etree._Element] = []
        self.actuators: list[etree._Element] = []

    def build(self, self_collide: bool, visuals: bool = True) -> list[E.Link]:
        """The SDF links of the placed parts, with their summed inertials."""
        return [self._finish(b, self_collide, visuals) for b in self.links]

    def place(self) -> None:
        """Lay out every part in the model frame, with the joints and controller sensors
        (what the body analyzer needs; `build` then makes the links)."""
        core = self.robot.body
        if not isinstance(core, CoreModule):
            raise TypeError("the body's root must be a CoreModule")
        self.robot.update_substrate()
        link = _LinkBuild("Core", *_IDENTITY)
        self.links.append(link)
        self._add_part(link, "", core, core.BOX, _IDENTITY)
        imu = etree.Element("sensor", name="core-imu_sensor", type="imu")
        etree.SubElement(imu, "always_on").text = "true"
        link.sensors.append(
            E.Sensor("core-imu_sensor", "imu", xml=etree.tostring(imu, encoding="unicode"))
        )
        self.sensors.append(
            rv(
                "sensor",
                link="Core",
                sensor="core-imu_sensor",
                type="imu",
                id="Core_sensor",
                part_id=core.id,
            )
        )
        self._children(core, link, _IDENTITY, core.SLOTS, "")

    def _children(
        self,
        module: RevolveModule,
        link: _LinkBuild,
        x_module: tuple[Vec, Quat],
        slots: dict[int, Slot],
        chain: str,
    ) -> None:
        for slot, child in module.iter_children():
            self._place(child, link, x_module, slots[slot], chain + SLOT_LETTERS[slot])

    def _place(
        self,
        module: RevolveModule,
        link: _LinkBuild,
        x_parent: tuple[Vec, Quat],
        slot: Slot,
        chain: str,
    ) -> None:
        if isinstance(module, ActiveHingeModule):
            self._place_hinge(module, link, x_parent, slot, chain)
            return
        assert module.BACK is not None
        x_module = attach(x_parent, slot, module.BACK, module.orientation)
        name = self._add_part(link, chain, module, module.BOX, x_module)  # type: ignore[attr-defined]
        if isinstance(module, TouchSensorModule | BrickSensorModule):
            sensor_name = f"{chain}_{module.TYPE}_sensor"
            contact = etree.Element("sensor", name=sensor_name, type="contact")
            etree.SubElement(
                etree.SubElement(contact, "contact"), "collision"
            ).text = f"{name}_collision"
            etree.SubElement(contact, "always_on").text = "true"
            link.sensors.append(
                E.Sensor(sensor_name, "contact", xml=etree.tostring(contact, encoding="unicode"))
            )
            self.sensors.append(
                rv(
                    "sensor",
                    link=link.name,
                    sensor=sensor_name,
                    type="contact",
                    id=f"{link.name}_sensor",
                    part_id=module.id,
                )
            )
        slots = getattr(module, "SLOTS", {})
        self._children(module, link, x_module, slots, chain)

    def _place_hinge(
        self,
        hinge: ActiveHingeModule,
        link: _LinkBuild,
        x_parent: tuple[Vec, Quat],
        slot: Slot,
        chain: str,
    ) -> None:
        x_frame = attach(x_parent, slot, hinge.FRAME_BACK, hinge.orientation)
        self._add_part(link, chain, hinge, hinge.FRAME, x_frame, "frame")
        x_servo = attach(x_frame, hinge.FRAME_FRONT, hinge.SERVO_BACK, 0.0)
        child = _LinkBuild(
            f"{chain}_Leg", *pose_mul(link.position, link.rotation, x_servo[0], x_servo[1])
        )
        self.links.append(child)
        self._add_part(child, chain, hinge, hinge.SERVO, _IDENTITY, "servo")
        self._add_part(child, chain, hinge, hinge.SERVO2, _IDENTITY, "servo2")
        joint_name = f"component_{chain}_ActiveHinge__joint"
        pose, axis = _hinge_frame(type(hinge))
        self.joints.append(
            E.Joint(
                name=joint_name,
                type="revolute",
                parent=link.name,
                child=child.name,
                pose=pose,
                axis=axis,
            )
        )
        servo = copy.deepcopy(_SERVO)  # (its attributes keep their order)
        servo.set("id", f"{hinge.id}__rotate")
        servo.set("part_id", str(hinge.id))
        servo.set("part_name", joint_name)
        servo.set("joint", joint_name)
        servo.set("coordinates", format_value(list(hinge.substrate_coordinates or (0, 0))))
        self.actuators.append(servo)
        self._children(hinge, child, _IDENTITY, {1: hinge.SERVO_FRONT}, chain)

    @staticmethod
    def _add_part(
        link: _LinkBuild,
        chain: str,
        module: RevolveModule,
        box: Box,
        pose: tuple[Vec, Quat],
        part: str = "box",
    ) -> str:
        """Place one box of ``module`` in ``link``; returns the part's name."""
        name = f"component_{chain}_{module.TYPE}__{part}"
        link.parts.append(_Part(name, chain, box, pose[0], pose[1], module.color))
        return name

    def _finish(self, build: _LinkBuild, self_collide: bool, visuals: bool) -> E.Link:
        collisions, visual_parts = [], []
        for part in build.parts:
            framed = _framed(part.centre, part.rotation)
            geometry = _geometry(part.box)
            collisions.append(
                E.Collision(f"{part.name}_collision", geometry, framed, ROBOT_SURFACE)
            )
            if visuals:
                colour = (*part.rgb, 1.0)
                material = E.Material(ambient=colour, diffuse=colour, specular=_SPECULAR)
                visual_parts.append(E.Visual(f"{part.name}_visual", geometry, framed, material))
        return E.Link(
            name=build.name,
            pose=_framed(build.position, build.rotation),
            inertial=_inertial(build.parts),
            collisions=tuple(collisions),
            visuals=tuple(visual_parts),
            sensors=tuple(build.sensors),
            self_collide=self_collide,
        )


_SPECULAR = (0.1, 0.1, 0.1, 1.0)
_framed_poses: Remembered[E.FramedPose] = Remembered()
_inertials: Remembered[E.Inertial] = Remembered()


def _framed(position: Vec, rotation: Quat) -> E.FramedPose:
    """`E.FramedPose.of` a pose, remembered: a robot's parts share few rotations, and the
    same pose always gives the same roll, pitch, yaw (and, once asked, transform)."""
    return _framed_poses.get(
        float_bits((*position, *rotation)),
        lambda: E.FramedPose(*position, *quat_rpy(rotation)),
    )


@functools.lru_cache(maxsize=64)
def _geometry(box: Box) -> E.Box:
    return E.Box(box.size)


def _inertial(parts: list[_Part]) -> E.Inertial:
    """`_link_inertial` of a link's parts, remembered: the limbs of a population are made of
    few kinds of links with their parts in the same places."""
    key = (
        tuple(p.box for p in parts),
        float_bits(v for p in parts for v in (*p.position, *p.rotation)),
    )
    return _inertials.get(
        key, lambda: _link_inertial([(p.box, p.position, p.rotation) for p in parts])
    )


def _link_inertial(parts: list[tuple[Box, Vec, Quat]]) -> E.Inertial:
    """Mass, centre of mass and inertia (about the centre of mass, link axes) of the boxes,
    each with its part frame's position and rotation in the link: Σ R·I_box·Rᵀ +
    m·(|d|²·E − d·dᵀ), vectorised over the parts."""
    solid = [part for part in parts if part[0].mass > 0.0]
    masses = np.array([box.mass for box, _, _ in solid])
    centres = np.array([pose_transform(p, q, _point(box.offset)) for box, p, q in solid])
    sizes = np.array([_point(box.size) for box, _, _ in solid]) ** 2
    rotations = np.array([quat_matrix(q) for _, _, q in solid])
    total = float(masses.sum())
    com = weighted_sum(masses, centres) / total
    moments = masses[:, None] / 12 * (sizes.sum(axis=1)[:, None] - sizes)  # (y²+z², x²+z², x²+y²)
    rotated = matmul(rotations * moments[:, None, :], np.swapaxes(rotations, 1, 2)).sum(axis=0)
    d = centres - com
    outer = d[:, :, None] * d[:, None, :]
    shift = dot(masses, (d * d).sum(axis=1)) * np.eye(3) - weighted_sum(masses, outer)
    tensor = rotated + shift
    return E.Inertial(
        mass=total,
        pose=E.FramedPose(*com.tolist()),
        inertia=E.Inertia(
            ixx=float(tensor[0, 0]),
            iyy=float(tensor[1, 1]),
            izz=float(tensor[2, 2]),
            ixy=float(tensor[0, 1]),
            ixz=float(tensor[0, 2]),
            iyz=float(tensor[1, 2]),
        ),
    )


def robot_to_model(
    robot: RevolveBot,
    pose: Pose | Vector3 | None = None,
    *,
    update_rate: float = DEFAULT_UPDATE_RATE,
    self_collide: bool = True,
    layout: BodyLayout | None = None,
    visuals: bool = True,
) -> E.Model:
    """The robot as an SDF model with its controller plugin, at ``pose`` in the world
    (from ``layout`` when the body is laid out already); without visual elements if not
    ``visuals`` (nothing then draws it: an evaluation)."""
    if not update_rate > 0:
        raise ValueError(f"controller update rate must be positive, got {update_rate}")
    builder = BodyLayout.of(robot, layout).builder
    links, joints = builder.build(self_collide, visuals), builder.joints
    config = rv("robot_config")
    etree.SubElement(config, f"{{{RV_NS}}}update_rate").text = repr(float(update_rate))
    brain = etree.SubElement(config, f"{{{RV_NS}}}brain")
    brain.extend(_brain_elements(robot))
    sensors = etree.SubElement(brain, f"{{{RV_NS}}}sensors")
    sensors.extend(copy.deepcopy(e) for e in builder.sensors)  # the layout keeps its own
    actuators = etree.SubElement(brain, f"{{{RV_NS}}}actuators")
    actuators.extend(copy.deepcopy(e) for e in builder.actuators)
    battery = etree.SubElement(config, f"{{{RV_NS}}}battery", initial_charge="0")
    etree.SubElement(battery, "voltage").text = "0.0"
    plugin = etree.Element("plugin", name=CONTROLLER_PLUGIN, filename=CONTROLLER_FILENAME)
    plugin.append(config)
    etree.cleanup_namespaces(plugin, top_nsmap={"rv": RV_NS})
    return E.Model(
        name=str(robot.id),
        pose=E.FramedPose.of(pose if pose is not None else Vector3(0.0, 0.0, 0.25)),
        links=tuple(links),
        joints=tuple(joints),
        plugins=(E.Plugin(CONTROLLER_PLUGIN, CONTROLLER_FILENAME, canonical_xml(plugin)),),
    )


def _brain_elements(robot: RevolveBot) -> list[etree._Element]:
    """The ``rv:learner`` and ``rv:controller`` of the robot's brain."""
    if robot.brain is None:
        return [rv("learner", type="offline"), rv("controller", type="none")]
    return [robot.brain.learner_element(), robot.brain.controller_element(robot)]


def plugin_with_brain(plugin: E.Plugin, robot: RevolveBot) -> E.Plugin:
    """A controller plugin made by `robot_to_model` for a robot of the same body as ``robot``,
    with ``robot``'s brain in place of its own: equal to ``robot_to_model(robot)``'s plugin,
    without building the body again."""
    element = plugin.element
    brain = element.find(f"{{{RV_NS}}}robot_config/{{{RV_NS}}}brain")
    if brain is None:
        raise ValueError(f"plugin {plugin.name!r} has no rv:robot_config/rv:brain")
    for tag in ("learner", "controller"):
        old = brain.find(f"{{{RV_NS}}}{tag}")
        if old is not None:
            brain.remove(old)
    for index, new in enumerate(_brain_elements(robot)):
        brain.insert(index, new)
    etree.cleanup_namespaces(element, top_nsmap={"rv": RV_NS})
    return E.Plugin(plugin.name, plugin.filename, canonical_xml(element))


def _servo_template() -> etree._Element:
    """An ``rv:servomotor`` with Revolve's PID gains, its per-hinge attributes to be set."""
    servo = rv(
        "servomotor", type="position", id="", part_id="", part_name="", joint="", coordinates=""
    )
    pid = etree.SubElement(servo, f"{{{RV_NS}}}pid")
    for tag, value in (
        ("p", SERVO_P_GAIN),
        ("i", 0.0),
        ("d", 0.0),
        ("i_max", 0.0),
        ("i_min", 0.0),
    ):
        etree.SubElement(pid, f"{{{RV_NS}}}{tag}").text = repr(value)
    return servo


_SERVO = _servo_template()


@functools.cache
def _hinge_frame(hinge: type[ActiveHingeModule]) -> tuple[E.FramedPose, E.JointAxis]:
    """A hinge joint's pose in its child link and its axis, the same for every hinge."""
    limit = hinge.LIMIT
    axis = E.JointAxis(
        xyz=hinge.JOINT_AXIS,
        lower=-limit,
        upper=limit,
        effort=hinge.EFFORT,
        velocity=hinge.VELOCITY,
    )
    return E.FramedPose.of(Pose(hinge.JOINT_OFFSET)), axis


@dataclass(frozen=True)
class PartBox:
    """One collision box of the built robot at rest (all joints at 0)."""

    name: str  # the part name, e.g. ``component_SN_ActiveHinge__servo`` (no ``_collision``)
    link: str  # the link it belongs to
    size: Vector3  # full size along the box's own axes
    pose: Pose  # of the box centre, in the model frame


class BodyLayout:
    """A robot's parts placed in its model frame. The body analyzer's boxes and the SDF model
    are both made from it, so a caller that needs both lays the body out once."""

    def __init__(self, robot: RevolveBot):
        self.robot = robot
        self.builder = _Builder(robot)
        self.builder.place()

    @classmethod
    def of(cls, robot: RevolveBot, layout: BodyLayout | None) -> BodyLayout:
        if layout is None:
            return cls(robot)
        if layout.robot is not robot:
            raise ValueError("the layout is of another robot")
        return layout


def collision_boxes(robot: RevolveBot, layout: BodyLayout | None = None) -> list[PartBox]:
    """Every collision box the builder places, with its pose in the model frame, in build
    order; the body analyzer and the renderer read the robot's geometry from here."""
    return [
        PartBox(name, link, size, Pose(Vector3(*position), Quaternion(*rotation)))
        for name, link, size, position, rotation in box_frames(BodyLayout.of(robot, layout))
    ]


def box_frames(layout: BodyLayout) -> list[tuple[str, str, Vector3, Vec, Quat]]:
    """`collision_boxes` as plain values: part name, link, size, the box centre's position
    and rotation in the model frame."""
    frames = []
    for link in layout.builder.links:
        for part in link.parts:
            position, rotation = pose_mul(link.position, link.rotation, part.centre, part.rotation)
            frames.append((part.name, link.name, part.box.size, position, rotation))
    return frames
