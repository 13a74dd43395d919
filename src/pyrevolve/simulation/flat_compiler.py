"""The SDF compiler's lean path for flat models: bit for bit what `compiler.add_model` puts into
a spec, in a fraction of the time (issue 23: a new body's world within 3 % of an evaluation).

A model is *flat* when nothing in it needs the frame graph or the compiler's general cases: no
nested models, frames, placement frame or canonical link named, every pose in its default
frame, uniquely and plainly named links with explicit inertials and box geometry only, and
revolute joints, each axis in its joint's frame, that join those links into trees. Revolve's
robots (`revolve_bot.sdf_builder.robot_to_model`) are flat; every other model takes the general
way. Poses are composed as the frame graph composes them (a link's pose is its ``<pose>``, a
joint's is its child's composed with its own) and the elements go into the spec in the
general compiler's order, so the compiled model is the same array for array
(tests/simulation/test_flat_compiler.py).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import mujoco

from ..errors import SDFWarning
from ..SDF import elements as E
from ..SDF.frames import is_reserved, model_placement
from ..SDF.math import (
    Pose,
    Quat,
    Vec,
    pose_inverse,
    pose_mul,
    quat_conjugate,
    quat_rotate,
    vec_normalized,
)
from ..SDF.resolver import ModelPath
from .compiler import (
    CompiledModel,
    add_model,
    apply_axis,
    inertia_warning,
    remove_model,
    set_explicit_inertial,
    set_pose,
    set_surface,
    set_visual_look,
)

__all__ = ["FlatPlan", "add_flat_model", "add_model_fast", "flat_plan"]

_BOX = mujoco.mjtGeom.mjGEOM_BOX
_HINGE = mujoco.mjtJoint.mjJNT_HINGE


@dataclass(frozen=True)
class FlatPlan:
    """A flat model's links in the order the compiler places them (each tree breadth first
    from its root, the roots in link order), each with its parent link and joint (None for a
    root, which floats)."""

    order: tuple[tuple[E.Link, E.Link | None, E.Joint | None], ...]


def _plain_name(name: str) -> bool:
    return bool(name) and "::" not in name and not is_reserved(name)


def _in_link_frame(pose: E.FramedPose, link: E.Link) -> bool:
    return pose.relative_to in ("", link.name)


def _flat_link(link: E.Link) -> bool:
    return (
        _plain_name(link.name)
        and not link.pose.relative_to
        and not link.inertial.auto
        and link.gravity
        and not link.kinematic
        and not (link.velocity_decay_linear or link.velocity_decay_angular or link.lights)
        and all(
            isinstance(c.geometry, E.Box)
            and _in_link_frame(c.pose, link)
            and not c.surface.restitution > 0
            for c in link.collisions
        )
        and all(
            isinstance(v.geometry, E.Box) and _in_link_frame(v.pose, link) for v in link.visuals
        )
    )


def _flat_joint(joint: E.Joint) -> bool:
    axis = joint.axis or E.JointAxis()
    return (
        joint.type == "revolute"
        and _plain_name(joint.name)
        and not joint.pose.relative_to
        and not axis.expressed_in
        and not (axis.limited and axis.lower == axis.upper)  # such an axis is welded
    )


def flat_plan(model: E.Model) -> FlatPlan | None:
    """How the lean path builds ``model``, or None when the model is not flat."""
    if model.models or model.frames or model.placement_frame or model.canonical_link:
        return None
    if model.static or not model.links:
        return None
    links: dict[str, E.Link] = {}
    for link in model.links:
        if link.name in links or not _flat_link(link):
            return None
        links[link.name] = link
    tree: dict[str, list[E.Joint]] = {}
    children: set[str] = set()
    names = set(links)
    for joint in model.joints:
        if joint.name in names or not _flat_joint(joint):
            return None  # a name the frame graph could confuse, or a joint of another kind
        names.add(joint.name)
        if joint.parent not in links or joint.child not in links or joint.child in children:
            return None  # (a link named "world" is not flat either: "world" names the world)
        children.add(joint.child)
        tree.setdefault(joint.parent, []).append(joint)
    order: list[tuple[E.Link, E.Link | None, E.Joint | None]] = []
    for name, link in links.items():
        if name in children:
            continue
        order.append((link, None, None))
        queue = [link]
        while queue:
            parent = queue.pop(0)
            for joint in tree.get(parent.name, ()):
                child = links[joint.child]
                order.append((child, parent, joint))
                queue.append(child)
    if len(order) != len(links):
        return None  # a cycle of joints: the general compiler closes loops
    return FlatPlan(tuple(order))


def add_flat_model(
    spec: mujoco.MjSpec, model: E.Model, pose: Pose, plan: FlatPlan
) -> CompiledModel:
    """Add flat ``model`` (its `flat_plan`) to ``spec`` with its model frame at ``pose``."""
    prefix = f"{model.name}::"
    record = CompiledModel(model.name, model, pose)
    record.plugins.extend(("", plugin) for plugin in model.plugins)
    timestep = spec.option.timestep
    bodies: dict[str, mujoco.MjsBody] = {}
    geom_names: set[str] = set()
    try:
        placed = _values(pose)
        for link, parent, joint in plan.order:
            body_name = prefix + link.name
            x_mc = _values(link.pose.transform)
            # (the spec's element adders take keywords at several times the cost of setting
            # the attributes one by one)
            if parent is None:
                body = spec.worldbody.add_body()
                body.pos, body.quat = pose_mul(*placed, *x_mc)
                record.root_bodies.append(body_name)
            else:  # X_MP⁻¹·X_MC
                body = bodies[parent.name].add_body()
                body.pos, body.quat = pose_mul(
                    *pose_inverse(*_values(parent.pose.transform)), *x_mc
                )
            body.name = body_name
            bodies[link.name] = body
            record.bodies[link.name] = body_name
            note = set_explicit_inertial(body, link.inertial)
            if note:
                warnings.warn(
                    inertia_warning(model.name, link.name, note), SDFWarning, stacklevel=2
                )
            mass = link.inertial.mass
            for collision in link.collisions:
                geom = _add_box(body, geom_names, collision, "collision")
                set_surface(geom, collision.surface, mass, timestep, static=False)
            for visual in link.visuals:
                set_visual_look(_add_box(body, geom_names, visual, "visual"), visual)
            if joint is None:
                body.add_freejoint(name=f"{body_name}::__free__")
            else:
                _add_hinge(body, prefix, joint, x_mc, record)
        _exclude_self_collisions(spec, model, record)
    except Exception:
        remove_model(spec, record)
        raise
    first = plan.order[0][0]
    record.canonical_body = record.bodies[first.name]
    record.canonical_to_model = first.pose.transform.inverse()
    return record


def _add_box(
    body: mujoco.MjsBody, taken: set[str], part: E.Collision | E.Visual, kind: str
) -> mujoco.MjsGeom:
    """A box geom for a collision or visual, named as the compiler names it: ``body::name``,
    or ``body::kind::name`` if that is taken."""
    name = f"{body.name}::{part.name}"
    if name in taken:
        name = f"{body.name}::{kind}::{part.name}"
    taken.add(name)
    geom = body.add_geom()
    geom.name = name
    geom.type = _BOX
    geom.size = [v / 2 for v in part.geometry.size]  # type: ignore[union-attr]
    set_pose(geom, part.pose.transform)
    return geom


def _values(pose: Pose) -> tuple[Vec, Quat]:
    p = pose.position
    return (p.x, p.y, p.z), pose.rotation.wxyz


def _add_hinge(
    body: mujoco.MjsBody, prefix: str, joint: E.Joint, x_mc: tuple[Vec, Quat], record: CompiledModel
) -> None:
    """A revolute joint on its child's body: position and axis in the child's frame, from the
    joint's pose in the model frame (X_MC·X_CJ), composed as the compiler composes them."""
    p_mj, q_mj = pose_mul(*x_mc, *_values(joint.pose.transform))
    axis = joint.axis or E.JointAxis()
    xyz = axis.xyz
    direction = quat_rotate(q_mj, vec_normalized((xyz.x, xyz.y, xyz.z)))
    name = prefix + joint.name
    hinge = body.add_joint()
    hinge.name = name
    hinge.type = _HINGE
    hinge.pos = pose_mul(*pose_inverse(*x_mc), p_mj, q_mj)[0]
    hinge.axis = quat_rotate(quat_conjugate(x_mc[1]), direction)
    apply_axis(hinge, axis, limited=True)
    record.joints[joint.name] = [name]
    if axis.initial_position:
        record.initial_positions[name] = axis.initial_position


def _exclude_self_collisions(spec: mujoco.MjSpec, model: E.Model, record: CompiledModel) -> None:
    """Links that do not self-collide never touch another link with collisions."""
    links = {link.name: link for link in model.links}
    bodies = [
        (name, body, bool(links[name].collisions))
        for name, body in record.bodies.items()
        if not (links[name].self_collide or model.self_collide)
    ]
    for i, (_a, body_a, solid_a) in enumerate(bodies):
        for _b, body_b, solid_b in bodies[i + 1 :]:
            if solid_a and solid_b:
                ex = spec.add_exclude(name=f"{body_a}|{body_b}", bodyname1=body_a, bodyname2=body_b)
                record.excludes.append(ex.name)


def add_model_fast(
    spec: mujoco.MjSpec,
    model: E.Model,
    *,
    pose: Pose | None = None,
    model_path: ModelPath | None = None,
) -> CompiledModel:
    """`compiler.add_model`, by the lean path when ``model`` is flat."""
    plan = flat_plan(model)
    if plan is None:
        return add_model(spec, model, pose=pose, model_path=model_path)
    return add_flat_model(spec, model, pose if pose is not None else model_placement(model), plan)
