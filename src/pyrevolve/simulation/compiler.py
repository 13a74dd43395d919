"""The one compiler from the SDF object model to a MuJoCo `MjSpec`.

Mapping (SDFormat's specification at sdformat.org, and how Gazebo's ODE physics reads it):

* every link is a body named ``model::link`` (nested: ``model::nested::link``); a joint is a
  MuJoCo joint named ``model::joint``; geoms are ``model::link::collision``;
* a non-static model's root links get a free joint; static models (and links of static
  nested models) are welded to the world; fixed joints (and joints whose every axis has
  lower == upper: Gazebo holds such an axis still) weld by nesting the child body without a
  joint, so masses stay exact;
* universal and revolute2 become two hinges (an axis with lower == upper gets none: welded);
  a screw is a hinge plus a slide coupled by a joint equality; a gearbox is a joint equality
  between the two hinges it couples;
* joints that close a loop in the joint graph: a fixed one is a weld equality, a ball one and a
  free-turning revolute one connect equalities; a prismatic, screw, universal or revolute2 one
  (or a revolute one with limits, damping, friction or a spring) is built as in
  the tree on an auxiliary body ``model::joint::__loop__`` (no geoms, 0.1 % of the child's
  mass, taken from the child) that hangs from the parent and is welded to the child;
* a joint's parent or child may be a frame or a nested model (SDF 1.8): the joint moves the
  link the frame is attached to, or the nested model's canonical link;
* limits, damping, friction (frictionloss), springs map across; ``<gravity>false`` links get
  gravity compensation;
* collisions: links of one model never collide unless ``self_collide``; the SDF bitmasks map
  to contype/conaffinity; friction combines by Gazebo's min rule through geom priorities (a
  lower μ wins), negative μ means "infinite"; the solver uses elliptic friction cones, which
  keep μ ≥ 10 contacts stable; at steps of `COLD_START_TIMESTEP` and longer it starts from the
  unconstrained acceleration rather than the last step's (`new_spec`), and a model of one
  kinematic tree skips constraint-island discovery (`tune_compiled`);
* visual geoms are group 1 and never collide; collision geoms are group 3 (hidden) and the only
  ones counted for ``<inertial auto="true">``.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np

from ..errors import SDFError, SDFWarning
from ..SDF import elements as E
from ..SDF.frames import MODEL_FRAME, model_frame_graph, model_placement
from ..SDF.math import Pose, Quaternion, Vector3
from ..SDF.resolver import ModelPath
from .inertia import balanced_inertia
from .meshes import load_mesh

__all__ = [
    "COLD_START_TIMESTEP",
    "COLLISION_GROUP",
    "INFINITE_FRICTION",
    "VISUAL_GROUP",
    "CompiledModel",
    "add_light",
    "add_model",
    "apply_axis",
    "assign_friction_priorities",
    "inertia_warning",
    "new_spec",
    "remove_model",
    "set_explicit_inertial",
    "set_pose",
    "set_surface",
    "set_visual_look",
    "tune_compiled",
]

VISUAL_GROUP = 1
COLLISION_GROUP = 3
INFINITE_FRICTION = 1e3  # what a negative (Gazebo: infinite) μ becomes
DEFAULT_RGBA = (0.7, 0.7, 0.7, 1.0)
_GAZEBO_COLOURS = {
    "black": (0.1, 0.1, 0.1),
    "blue": (0.1, 0.1, 0.9),
    "green": (0.1, 0.8, 0.1),
    "red": (0.9, 0.1, 0.1),
    "white": (0.95, 0.95, 0.95),
    "grey": (0.6, 0.6, 0.6),
    "gray": (0.6, 0.6, 0.6),
    "darkgrey": (0.35, 0.35, 0.35),
    "lightgrey": (0.8, 0.8, 0.8),
    "yellow": (0.9, 0.9, 0.1),
    "orange": (1.0, 0.5, 0.05),
    "purple": (0.6, 0.1, 0.7),
    "turquoise": (0.1, 0.8, 0.8),
    "wood": (0.6, 0.45, 0.3),
    "greytransparent": (0.5, 0.5, 0.5),
    "darkyellow": (0.7, 0.7, 0.0),
    "gold": (0.85, 0.65, 0.1),
    "skyblue": (0.5, 0.7, 0.95),
    "zincyellow": (0.9, 0.85, 0.2),
    "indigo": (0.3, 0.0, 0.5),
    "bricks": (0.6, 0.3, 0.2),
    "residential": (0.75, 0.7, 0.65),
    "road": (0.3, 0.3, 0.3),
}


@dataclass
class CompiledModel:
    """What one SDF model put into a spec, so it can be found, queried and removed."""

    name: str
    model: E.Model
    pose: Pose
    root_bodies: list[str] = field(default_factory=list)
    bodies: dict[str, str] = field(default_factory=dict)  # scoped link -> MuJoCo body
    auxiliary_bodies: list[str] = field(default_factory=list)  # loop-closure bodies, no link
    joints: dict[str, list[str]] = field(default_factory=dict)  # scoped joint -> MuJoCo joints
    equalities: list[str] = field(default_factory=list)
    excludes: list[str] = field(default_factory=list)
    meshes: list[str] = field(default_factory=list)
    hfields: list[str] = field(default_factory=list)
    actuators: list[str] = field(default_factory=list)  # added by model plugins
    lights: list[str] = field(default_factory=list)
    canonical_body: str = ""
    canonical_to_model: Pose = field(default_factory=Pose)  # X_canonical^-1 * X_model
    plugins: list[tuple[str, E.Plugin]] = field(default_factory=list)  # (scope, plugin)
    initial_positions: dict[str, float] = field(default_factory=dict)  # MuJoCo joint -> q0


STANDARD_GRAVITY = Vector3(0.0, 0.0, -9.8)
# From this step on (plane.world's 5 ms) the constraint solver starts cold, from the
# unconstrained acceleration: a walking robot's contacts change so much from one step to the
# next that Newton needs fewer iterations from there than from the last step's solution (3.0
# against 3.7 per step for spider, 6-13 % off a step; the solution meets the same tolerance).
# At 1-2 ms the warm start is faster, at 3-4 ms the two are within a few per cent
# (bench/step_profile.py --timesteps, bench/RESULTS.md).
COLD_START_TIMESTEP = 0.0045


def new_spec(
    *, timestep: float = 0.001, gravity: Vector3 = STANDARD_GRAVITY, scene: E.Scene | None = None
) -> mujoco.MjSpec:
    """An empty spec with the options every Revolve world uses."""
    spec = mujoco.MjSpec()
    spec.modelname = "revolve_world"
    spec.compiler.degree = False
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_AUTO
    spec.compiler.inertiagrouprange = [COLLISION_GROUP, COLLISION_GROUP]
    spec.compiler.autolimits = False
    spec.option.timestep = timestep
    spec.option.gravity = list(gravity)
    spec.option.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    if timestep >= COLD_START_TIMESTEP:
        spec.option.disableflags |= mujoco.mjtDisableBit.mjDSBL_WARMSTART
    spec.visual.global_.offwidth = 1920
    spec.visual.global_.offheight = 1080
    if scene is not None:
        spec.visual.headlight.ambient = [0.5 * c for c in scene.ambient[:3]]
        spec.visual.headlight.diffuse = [0.3, 0.3, 0.3]
    return spec


def tune_compiled(model: mujoco.MjModel) -> None:
    """Set the options that depend on what the spec compiled to: a model of one kinematic tree
    (an evaluation: one robot on static ground) can only form one constraint island, so
    island discovery is switched off; the simulation is bitwise the same, 1-2 % faster. A spec
    compiles with islands on again, so this is applied after every compile."""
    if model.ntree <= 1:
        model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_ISLAND


# --- geometry ------------------------------------------------------------------------------------


def _quat_between(a: Vector3, b: Vector3) -> Quaternion:
    """The shortest rotation taking direction ``a`` onto ``b``."""
    a, b = a.normalized(), b.normalized()
    d = a.dot(b)
    if d > 1 - 1e-12:
        return Quaternion()
    if d < -1 + 1e-12:
        axis = a.cross(Vector3(1, 0, 0))
        if axis.norm() < 1e-6:
            axis = a.cross(Vector3(0, 1, 0))
        return Quaternion.from_angle_axis(math.pi, axis)
    c = a.cross(b)
    return Quaternion(1 + d, c.x, c.y, c.z).normalized()


def set_pose(element: object, pose: Pose) -> None:
    """Place a spec body, geom or site at ``pose`` in its parent's frame."""
    p, q = pose.position, pose.rotation  # MuJoCo normalises quaternions when it compiles
    element.pos = [p.x, p.y, p.z]  # type: ignore[attr-defined]
    element.quat = [q.w, q.x, q.y, q.z]  # type: ignore[attr-defined]


class _Builder:
    """Adds one top-level SDF model to a spec."""

    def __init__(self, spec: mujoco.MjSpec, model: E.Model, pose: Pose, model_path: ModelPath):
        self.spec = spec
        self.model = model
        self.model_path = model_path
        self.prefix = f"{model.name}::"
        self.record = CompiledModel(model.name, model, pose)
        self.frames = model_frame_graph(model)
        self.x_wm = pose
        self.links: dict[str, tuple[E.Link, E.Model, bool]] = {}  # scoped -> (link, owner, static)
        self.joints: list[tuple[str, str, E.Joint]] = []  # (scoped name, scope prefix, joint)
        self._collect(model, "", model.static)
        self.geom_names: set[str] = set()

    # --- collecting the scoped links and joints ------------------------------------------------
    def _collect(self, model: E.Model, scope: str, static: bool) -> None:
        for link in model.links:
            self.links[scope + link.name] = (link, model, static)
        for joint in model.joints:
            self.joints.append((scope + joint.name, scope, joint))
        for nested in model.models:
            self._collect(nested, f"{scope}{nested.name}::", static or nested.static)
        for plugin in model.plugins:
            self.record.plugins.append((scope, plugin))

    def _scoped_link(self, scope: str, name: str, joint: str) -> str:
        """The link a joint's parent or child moves: a link, or the link a frame is attached
        to, or a nested model's canonical link (SDF 1.8)."""
        if name == "world":
            return "world"
        try:
            link = self.frames.link_of(self.frames.end_key(scope, name))
        except SDFError:
            link = ""
        if link not in self.links:
            raise SDFError(
                f"model '{self.model.name}': joint '{joint}' refers to unknown link '{name}'"
            )
        return link

    def pose_in_model(self, scoped: str) -> Pose:
        """Pose in the model frame of the link, joint, frame or nested model ``scoped``."""
        return self.frames.resolve(scoped)

    def part_pose(self, scoped_link: str, pose: E.FramedPose) -> Pose:
        """A collision's or visual's pose in its link frame; SDF 1.7 lets it be relative to
        any frame of the model (``relative_to``)."""
        scope = scoped_link.rpartition("::")[0]
        frame = pose.relative_to
        if not frame or frame == scoped_link.rpartition("::")[2]:
            return pose.transform
        key = self.frames.end_key(f"{scope}::" if scope else "", frame)
        if key not in self.frames:
            raise SDFError(
                f"model '{self.model.name}' link '{scoped_link}': pose relative to unknown "
                f"frame '{frame}'"
            )
        x_lf = self.pose_in_model(scoped_link).inverse() * self.frames.resolve(key)
        return x_lf * pose.transform

    def body_name(self, scoped: str) -> str:
        return self.prefix + scoped

    # --- the kinematic tree -------------------------------------------------------------------
    def build(self) -> CompiledModel:
        tree_joints: dict[str, list[tuple[str, str, E.Joint]]] = {}  # parent -> edges
        has_parent: set[str] = set()
        gearboxes = []
        for scoped, scope, joint in self.joints:
            parent = self._scoped_link(scope, joint.parent, scoped)
            child = self._scoped_link(scope, joint.child, scoped)
            if child == "world":
                raise SDFError(f"model '{self.model.name}': joint '{scoped}' has 'world' as child")
            if joint.type == "gearbox":
                gearboxes.append((scoped, scope, joint, parent, child))
                continue
            if self.links[child][2] and (parent == "world" or self.links[parent][2]):
                continue  # both ends static: nothing moves
            tree_joints.setdefault(parent, []).append((scoped, child, joint))
            has_parent.add(child)

        placed: dict[str, mujoco.MjsBody] = {}
        loops: list[tuple[str, str, str, E.Joint]] = []

        def place_subtree(root: str) -> None:
            queue = [root]
            while queue:
                parent = queue.pop(0)
                for scoped, child, joint in tree_joints.get(parent, []):
                    if child in placed:
                        loops.append((scoped, parent, child, joint))
                        continue
                    parent_body = self.spec.worldbody if parent == "world" else placed[parent]
                    placed[child] = self._add_body(child, parent, parent_body)
                    self._add_joint(scoped, joint, child, placed[child])
                    queue.append(child)

        place_subtree("world")
        for name, (link, _owner, static) in self.links.items():
            if name in placed:
                continue
            if static or name not in has_parent:
                placed[name] = self._add_body(name, "world", self.spec.worldbody)
                if not static:
                    self._make_free(name, link, placed[name])
                place_subtree(name)
        for name, (link, _owner, _static) in self.links.items():  # directed cycles only
            if name not in placed:
                placed[name] = self._add_body(name, "world", self.spec.worldbody)
                self._make_free(name, link, placed[name])
                place_subtree(name)

        for scoped, parent, child, joint in loops:
            self._add_loop_closure(scoped, parent, child, joint)
        for gearbox in gearboxes:
            self._add_gearbox(*gearbox)
        self._add_self_collision_excludes()
        self._set_canonical()
        return self.record

    def _add_body(self, scoped: str, parent: str, parent_body: mujoco.MjsBody) -> mujoco.MjsBody:
        link, owner, static = self.links[scoped]
        x_m_child = self.pose_in_model(scoped)
        body = parent_body.add_body(name=self.body_name(scoped))
        if parent == "world":
            set_pose(body, self.x_wm * x_m_child)
        else:  # X_WP⁻¹·X_WC, in which the model's world pose cancels
            set_pose(body, self.pose_in_model(parent).inverse() * x_m_child)
        if parent == "world":
            self.record.root_bodies.append(body.name)
        self.record.bodies[scoped] = body.name
        self._set_inertial(body, link, scoped)
        if not link.gravity:
            body.gravcomp = 1.0
        if link.velocity_decay_linear or link.velocity_decay_angular:
            warnings.warn(
                f"model '{self.model.name}' link '{scoped}': <velocity_decay> is not "
                f"modelled in MuJoCo; ignored",
                SDFWarning,
                stacklevel=2,
            )
        for collision in link.collisions:
            self._add_collision(body, scoped, link, collision, static)
        for visual in link.visuals:
            self._add_visual(body, scoped, visual, owner)
        for light in link.lights:
            self.record.lights.append(add_light(body, light, f"{self.body_name(scoped)}::"))
        return body

    def _set_inertial(self, body: mujoco.MjsBody, link: E.Link, scoped: str) -> None:
        inertial = link.inertial
        if inertial.auto:
            if not link.collisions:
                raise SDFError(
                    f"model '{self.model.name}' link '{scoped}': <inertial auto> "
                    f"needs at least one collision"
                )
            return  # MuJoCo computes it from the collision geoms (their density is set)
        note = set_explicit_inertial(body, inertial)
        if note and not self.links[scoped][2]:
            warnings.warn(inertia_warning(self.model.name, scoped, note), SDFWarning, stacklevel=3)

    def _make_free(self, scoped: str, link: E.Link, body: mujoco.MjsBody) -> None:
        if link.kinematic:
            body.mocap = True  # moved by the user, not by forces
            return
        body.add_freejoint(name=f"{self.body_name(scoped)}::__free__")

    # --- joints -------------------------------------------------------------------------------
    def _axis_in_child(
        self, scoped_joint: str, scope: str, axis: E.JointAxis, child: str
    ) -> np.ndarray:
        x_m_child = self.pose_in_model(child)
        if axis.expressed_in in ("", scoped_joint.rpartition("::")[2]):
            frame = self.pose_in_model(scoped_joint)
        elif axis.expressed_in == MODEL_FRAME:
            frame = self.pose_in_model(scope[:-2]) if scope else Pose()
        else:
            name = scope + axis.expressed_in
            if name not in self.frames:
                raise SDFError(
                    f"model '{self.model.name}' joint '{scoped_joint}': axis "
                    f"expressed_in unknown frame '{axis.expressed_in}'"
                )
            frame = self.pose_in_model(name)
        direction = frame.rotation.rotate(axis.xyz.normalized())
        local = x_m_child.rotation.conjugate().rotate(direction)
        return local.to_array()

    def _joint_pos_in_child(self, scoped_joint: str, child: str) -> list[float]:
        x_cj = self.pose_in_model(child).inverse() * self.pose_in_model(scoped_joint)
        return list(x_cj.position)

    def _add_joint(self, scoped: str, joint: E.Joint, child: str, body: mujoco.MjsBody) -> None:
        scope = scoped[: len(scoped) - len(joint.name)]
        name = self.prefix + scoped
        pos = self._joint_pos_in_child(scoped, child)
        kind = self._moving_type(joint)  # zero ranges weld (simple_arm_gripper's wrist joint)
        axis = joint.axis or E.JointAxis()
        if kind == "fixed":
            self.record.joints[scoped] = []
            return
        if kind == "ball":
            j = body.add_joint(name=name, type=mujoco.mjtJoint.mjJNT_BALL, pos=pos)
            if joint.axis is not None:
                j.damping = [axis.damping, 0.0, 0.0]
                j.frictionloss = axis.friction
            self.record.joints[scoped] = [name]
            return
        if kind in ("revolute", "continuous", "prismatic"):
            jtype = (
                mujoco.mjtJoint.mjJNT_SLIDE if kind == "prismatic" else mujoco.mjtJoint.mjJNT_HINGE
            )
            j = body.add_joint(
                name=name, type=jtype, pos=pos, axis=self._axis_in_child(scoped, scope, axis, child)
            )
            apply_axis(j, axis, limited=kind != "continuous")
            self.record.joints[scoped] = [name]
            if axis.initial_position:
                self.record.initial_positions[name] = axis.initial_position
            return
        if kind in ("universal", "revolute2"):
            names = []
            for axis_k, name_k in zip(
                self._two_axes(scoped, joint), (name, f"{name}::axis2"), strict=True
            ):
                if self._zero_range(axis_k):
                    continue  # welded, as Gazebo holds it (MuJoCo rejects lower == upper)
                j = body.add_joint(
                    name=name_k,
                    type=mujoco.mjtJoint.mjJNT_HINGE,
                    pos=pos,
                    axis=self._axis_in_child(scoped, scope, axis_k, child),
                )
                apply_axis(j, axis_k, limited=True)
                names.append(name_k)
            self.record.joints[scoped] = names  # only the hinges that exist
            return
        if kind == "screw":
            direction = self._axis_in_child(scoped, scope, axis, child)
            hinge = body.add_joint(
                name=name, type=mujoco.mjtJoint.mjJNT_HINGE, pos=pos, axis=direction
            )
            apply_axis(hinge, axis, limited=True)
            slide = body.add_joint(
                name=f"{name}::slide", type=mujoco.mjtJoint.mjJNT_SLIDE, pos=pos, axis=direction
            )
            if joint.thread_pitch == 0:
                raise SDFError(f"model '{self.model.name}' joint '{scoped}': thread_pitch is zero")
            # x = screw_thread_pitch·θ/2π with screw_thread_pitch = −2π/thread_pitch (libsdformat)
            self._add_equality(
                f"{name}::screw",
                mujoco.mjtEq.mjEQ_JOINT,
                slide.name,
                hinge.name,
                [0.0, -1.0 / joint.thread_pitch, 0.0, 0.0, 0.0],
            )
            self.record.joints[scoped] = [name, slide.name]
            return
        raise SDFError(
            f"model '{self.model.name}' joint '{scoped}': joint type '{kind}' is not supported"
        )

    def _two_axes(self, scoped: str, joint: E.Joint) -> tuple[E.JointAxis, E.JointAxis]:
        if joint.axis is None and joint.axis2 is None:
            warnings.warn(
                f"model '{self.model.name}' joint '{scoped}': {joint.type} joint has no "
                f"axes; using the joint frame's x and y axes",
                SDFWarning,
                stacklevel=3,
            )
            return E.JointAxis(xyz=Vector3(1, 0, 0)), E.JointAxis(xyz=Vector3(0, 1, 0))
        axis1 = joint.axis or E.JointAxis()
        if joint.axis2 is not None:
            return axis1, joint.axis2
        perpendicular = axis1.xyz.cross(Vector3(0, 0, 1))
        if perpendicular.norm() < 1e-6:
            perpendicular = axis1.xyz.cross(Vector3(1, 0, 0))
        warnings.warn(
            f"model '{self.model.name}' joint '{scoped}': {joint.type} joint has no "
            f"<axis2>; using {tuple(round(v, 6) for v in perpendicular.normalized())}",
            SDFWarning,
            stacklevel=3,
        )
        return axis1, E.JointAxis(xyz=perpendicular.normalized(), expressed_in=axis1.expressed_in)

    def _add_loop_closure(self, scoped: str, parent: str, child: str, joint: E.Joint) -> None:
        """A joint whose child is already in the tree: equality constraints instead (a weld
        for a fixed joint, connects for a hinge or ball), or an auxiliary body carrying the
        joint's DOFs for the joints no equality can express (`_add_loop_body`)."""
        name = self.prefix + scoped
        body1 = self.body_name(child)
        body2 = "world" if parent == "world" else self.body_name(parent)
        pos = self._joint_pos_in_child(scoped, child)
        kind = self._moving_type(joint)
        axis = joint.axis or E.JointAxis()
        # connects leave a hinge free; its limits, damping, friction and spring need a joint
        limited = kind == "revolute" and axis.limited
        damped = bool(axis.damping or axis.friction or axis.spring_stiffness)
        hinge_dynamics = limited or (kind in ("revolute", "continuous") and damped)
        if kind in ("prismatic", "screw", "universal", "revolute2") or hinge_dynamics:
            self._add_loop_body(scoped, parent, child, joint)
            return
        anchors = [pos]
        if kind == "fixed":
            self._add_equality(name, mujoco.mjtEq.mjEQ_WELD, body1, body2, pos)
            self.record.joints[scoped] = []
            return
        if kind in ("revolute", "continuous"):
            axis = self._axis_in_child(
                scoped, scoped[: len(scoped) - len(joint.name)], joint.axis or E.JointAxis(), child
            )
            anchors.append(list(np.asarray(pos) + 0.1 * axis))
        for k, anchor in enumerate(anchors):
            self._add_equality(f"{name}::loop{k}", mujoco.mjtEq.mjEQ_CONNECT, body1, body2, anchor)
        self.record.joints[scoped] = []

    def _add_equality(
        self,
        name: str,
        kind: mujoco.mjtEq,
        name1: str,
        name2: str,
        data: list[float],
        *,
        solimp: tuple[float, ...] | None = None,
    ) -> None:
        """An equality constraint (loop closure or joint coupling), stiff enough to hold:
        its time constant is two physics steps instead of MuJoCo's default 20 ms."""
        objtype = (
            mujoco.mjtObj.mjOBJ_JOINT
            if kind == mujoco.mjtEq.mjEQ_JOINT
            else mujoco.mjtObj.mjOBJ_BODY
        )
        eq = self.spec.add_equality(name=name, type=kind, objtype=objtype, name1=name1, name2=name2)
        eq.data[: len(data)] = data
        eq.solref = [2 * self.spec.option.timestep, 1.0]
        if solimp is not None:
            eq.solimp = list(solimp)
        self.record.equalities.append(eq.name)

    @staticmethod
    def _zero_range(axis: E.JointAxis | None) -> bool:
        """A finite range with lower == upper: Gazebo's ODE holds such an axis still."""
        return axis is not None and axis.limited and axis.lower == axis.upper

    def _moving_type(self, joint: E.Joint) -> str:
        """The joint's type, or "fixed" when none of its axes can move (all zero ranges)."""
        if joint.type in ("revolute", "prismatic", "screw"):
            return "fixed" if self._zero_range(joint.axis) else joint.type
        if joint.type in ("universal", "revolute2"):
            both = self._zero_range(joint.axis) and self._zero_range(joint.axis2)
            return "fixed" if both else joint.type
        return joint.type

    LOOP_BODY_MASS_FRACTION = 1e-3
    # MuJoCo regularises a constraint row by (1 − d)/d times an estimate of its inverse
    # inertia, which for the constraints on the auxiliary body (the weld; the joint's limits,
    # friction and screw coupling) is that of the light body alone, though the (heavier) child
    # moves with it: at the default d ≈ 0.95 they come out hundreds of times too soft (the weld
    # 0.7 mm off for a 2 kg slider under gravity; a screw that slips). d = 0.9999 brings them
    # back to what they are in the tree (the weld 1 µm off).
    LOOP_WELD_SOLIMP = (0.9999, 0.9999, 0.001, 0.5, 2.0)

    def _add_loop_body(self, scoped: str, parent: str, child: str, joint: E.Joint) -> None:
        """Close a loop through a prismatic, screw, universal or revolute2 joint.

        No MuJoCo equality expresses these (a connect frees every rotation, a weld every
        DOF), so the joint is built as in the tree (`_add_joint`: limits, damping, springs,
        the screw's coupling) on an auxiliary body ``model::joint::__loop__``, a child of the
        parent body placed where the child link is, and that body is welded to the child.

        The auxiliary body needs a mass (MuJoCo rejects massless moving bodies): it takes the
        share `LOOP_BODY_MASS_FRACTION` of the child's mass and inertia (same centre of mass and
        axes), the child keeps the rest. Welded, it moves as a part of the child, so the pair
        has the child's mass properties exactly, and the dynamics are those of the SDF up to the
        weld's compliance (µm, see `LOOP_WELD_SOLIMP`). A child with ``<inertial auto>`` (its
        mass known only when MuJoCo compiles) keeps its mass and the auxiliary body adds that
        share of the SDF's ``<mass>`` (1 kg if none). It has no geoms.
        """
        name = self.prefix + scoped
        link = self.links[child][0]
        if parent == "world":
            parent_body = self.spec.worldbody
            pose = self.x_wm * self.pose_in_model(child)
        else:
            parent_body = self.spec.body(self.body_name(parent))
            pose = self.pose_in_model(parent).inverse() * self.pose_in_model(child)
        body = parent_body.add_body(name=f"{name}::__loop__")
        set_pose(body, pose)  # at rest (qpos0) its frame is the child's
        if parent == "world":
            self.record.root_bodies.append(body.name)  # so that remove_model deletes it
        # a body of the model but no link: World counts its DOFs as the model's (to reset them)
        self.record.auxiliary_bodies.append(body.name)
        fraction = self.LOOP_BODY_MASS_FRACTION
        child_body = self.spec.body(self.body_name(child))
        body.explicitinertial = True
        if child_body.explicitinertial:  # a share of the child's mass properties
            body.ipos = list(child_body.ipos)
            body.iquat = list(child_body.iquat)
            for share, target in ((fraction, body), (1.0 - fraction, child_body)):
                target.mass = share * child_body.mass
                target.inertia = [share * v for v in child_body.inertia]
                target.fullinertia = [share * v for v in child_body.fullinertia]  # NaN: unset
        else:  # <inertial auto>: MuJoCo computes the child's when it compiles
            body.mass = fraction * link.inertial.mass
            body.inertia = [fraction * link.inertial.mass * 0.01] * 3
        if not link.gravity:
            body.gravcomp = 1.0
        self._add_joint(scoped, joint, child, body)
        for joint_name in self.record.joints[scoped]:
            # the child's pose is the tree's: an initial position here would break the weld
            self.record.initial_positions.pop(joint_name, None)
        # the joint's limits, friction and (screw) coupling act on the light body too
        for j in body.joints:
            j.solimp_limit = list(self.LOOP_WELD_SOLIMP)
            j.solimp_friction = list(self.LOOP_WELD_SOLIMP)
        coupling = self.spec.equality(f"{name}::screw")
        if coupling is not None:
            coupling.solimp = list(self.LOOP_WELD_SOLIMP)
        # data: the anchor in body2's frame, then in body1's (frames coincide: the same point),
        # their relative orientation (none) and the torque scale
        anchor = self._joint_pos_in_child(scoped, child)
        self._add_equality(
            f"{name}::loop",
            mujoco.mjtEq.mjEQ_WELD,
            self.body_name(child),
            body.name,
            [*anchor, *anchor, 1.0, 0.0, 0.0, 0.0, 1.0],
            solimp=self.LOOP_WELD_SOLIMP,
        )

    def _add_gearbox(
        self, scoped: str, scope: str, joint: E.Joint, parent: str, child: str
    ) -> None:
        reference = self._scoped_link(scope, joint.gearbox_reference_body, scoped)

        def joint_between(a: str, b: str) -> str:
            for other, other_scope, j in self.joints:
                ends = {
                    self._scoped_link(other_scope, j.parent, other),
                    self._scoped_link(other_scope, j.child, other),
                }
                if ends == {a, b} and self.record.joints.get(other):
                    return self.record.joints[other][0]
            raise SDFError(
                f"model '{self.model.name}' gearbox '{scoped}': no revolute joint "
                f"between '{a}' and '{b}'"
            )

        input_joint = joint_between(reference, parent)
        output_joint = joint_between(reference, child)
        self._add_equality(
            self.prefix + scoped,
            mujoco.mjtEq.mjEQ_JOINT,
            output_joint,
            input_joint,
            [0.0, -joint.gearbox_ratio, 0.0, 0.0, 0.0],
        )
        self.record.joints[scoped] = []

    # --- geoms --------------------------------------------------------------------------------
    def _geom_name(self, scoped_link: str, name: str, kind: str) -> str:
        base = f"{self.body_name(scoped_link)}::{name}"
        if base in self.geom_names:
            base = f"{self.body_name(scoped_link)}::{kind}::{name}"
        self.geom_names.add(base)
        return base

    def _add_collision(
        self, body: mujoco.MjsBody, scoped: str, link: E.Link, collision: E.Collision, static: bool
    ) -> None:
        name = self._geom_name(scoped, collision.name, "collision")
        geom = self._add_shape(
            body,
            name,
            collision.geometry,
            self.part_pose(scoped, collision.pose),
            scoped,
            collision=True,
        )
        if geom is None:
            return
        s = collision.surface
        set_surface(geom, s, link.inertial.mass, self.spec.option.timestep, static=static)
        if link.inertial.auto:
            geom.density = link.inertial.density
        if s.restitution > 0:
            warnings.warn(
                f"model '{self.model.name}' collision '{scoped}::{collision.name}': "
                f"<bounce> is not modelled; contacts are inelastic",
                SDFWarning,
                stacklevel=2,
            )

    def _add_visual(
        self, body: mujoco.MjsBody, scoped: str, visual: E.Visual, owner: E.Model
    ) -> None:
        name = self._geom_name(scoped, visual.name, "visual")
        geom = self._add_shape(
            body,
            name,
            visual.geometry,
            self.part_pose(scoped, visual.pose),
            scoped,
            collision=False,
        )
        if geom is None:
            return
        set_visual_look(geom, visual)
        if isinstance(visual.geometry, E.Plane) and not _has_colour(visual.material):
            geom.material = _ground_material(self.spec)  # a checker shows motion in videos

    def _add_shape(
        self,
        body: mujoco.MjsBody,
        name: str,
        geometry: E.Geometry,
        pose: Pose,
        scoped: str,
        *,
        collision: bool,
    ) -> mujoco.MjsGeom | None:
        T = mujoco.mjtGeom
        kind = "collision" if collision else "visual"
        where = f"model '{self.model.name}' link '{scoped}' {kind} '{name.rpartition('::')[2]}'"
        if isinstance(geometry, E.EmptyGeometry):
            return None
        if isinstance(geometry, E.Box):
            geom = body.add_geom(name=name, type=T.mjGEOM_BOX, size=[v / 2 for v in geometry.size])
        elif isinstance(geometry, E.Sphere):
            geom = body.add_geom(name=name, type=T.mjGEOM_SPHERE, size=[geometry.radius, 0, 0])
        elif isinstance(geometry, E.Cylinder):
            geom = body.add_geom(
                name=name, type=T.mjGEOM_CYLINDER, size=[geometry.radius, geometry.length / 2, 0]
            )
        elif isinstance(geometry, E.Capsule):
            geom = body.add_geom(
                name=name, type=T.mjGEOM_CAPSULE, size=[geometry.radius, geometry.length / 2, 0]
            )
        elif isinstance(geometry, E.Ellipsoid):
            geom = body.add_geom(name=name, type=T.mjGEOM_ELLIPSOID, size=list(geometry.radii))
        elif isinstance(geometry, E.Plane):
            half = (
                [geometry.size[0] / 2, geometry.size[1] / 2, 1.0] if not collision else [0, 0, 1.0]
            )
            geom = body.add_geom(name=name, type=T.mjGEOM_PLANE, size=half)
            pose = pose * Pose(rotation=_quat_between(Vector3(0, 0, 1), geometry.normal))
        elif isinstance(geometry, E.Cone):
            mesh = self.spec.add_mesh(name=f"{name}::mesh")
            mesh.make_cone(nedge=48, radius=0.0)  # unit base radius at z=-1, apex at z=+1
            mesh.scale = [geometry.radius, geometry.radius, geometry.length / 2]
            self.record.meshes.append(mesh.name)
            geom = body.add_geom(name=name, type=T.mjGEOM_MESH, meshname=mesh.name)
        elif isinstance(geometry, E.Mesh | E.Polyline):
            vertices, faces = self._mesh_data(geometry, where, collision)
            if vertices is None:
                return None
            mesh = self.spec.add_mesh(name=f"{name}::mesh")
            mesh.uservert = vertices.ravel().tolist()
            if faces is not None:  # without faces MuJoCo uses the vertices' convex hull
                mesh.userface = faces.ravel().tolist()
            if not collision:
                mesh.inertia = mujoco.mjtMeshInertia.mjMESH_INERTIA_SHELL
            self.record.meshes.append(mesh.name)
            geom = body.add_geom(name=name, type=T.mjGEOM_MESH, meshname=mesh.name)
        elif isinstance(geometry, E.Heightmap):
            heights = self._heightmap_image(geometry, where)
            low, high = float(heights.min()), float(heights.max())
            sx, sy, sz = geometry.size
            field_ = self.spec.add_hfield(name=f"{name}::hfield")
            field_.nrow, field_.ncol = heights.shape
            # MuJoCo normalises the data to [0, 1] and stores rows from −y to +y; an image's
            # first row is its top edge (+y), as Gazebo lays heightmaps out
            span = (high - low) * sz
            field_.size = [sx / 2, sy / 2, max(span, 1e-6), max(0.1 * sz, 0.01)]
            field_.userdata = np.flipud(heights).ravel().tolist()
            self.record.hfields.append(field_.name)
            geom = body.add_geom(name=name, type=T.mjGEOM_HFIELD, hfieldname=field_.name)
            pose = pose * Pose(Vector3(geometry.pos.x, geometry.pos.y, geometry.pos.z + low * sz))
        else:  # pragma: no cover - the parser only produces the types above
            raise SDFError(f"{where}: unsupported geometry {type(geometry).__name__}")
        set_pose(geom, pose)
        return geom

    def _heightmap_image(self, geometry: E.Heightmap, where: str) -> np.ndarray:
        """The heightmap image as heights in [0, 1] (black 0, white 1). A ``.npy`` file holds
        such heights as floats, laid out as an image (generated terrains use it: exact)."""
        import imageio.v3 as iio

        base = Path(self.model.source_dir) if self.model.source_dir else None
        try:
            path = self.model_path.resolve(geometry.uri, base)
            if path.suffix.lower() == ".npy":
                heights = np.load(path, allow_pickle=False).astype(float)
                if heights.ndim != 2 or min(heights.shape) < 2:
                    raise ValueError("not a 2-D array of heights")
                return np.clip(heights, 0.0, 1.0)
            image = np.asarray(iio.imread(path), dtype=float)
        except (SDFError, OSError, ValueError) as exc:
            raise SDFError(f"{where}: heightmap {geometry.uri}: {exc}") from None
        if image.ndim == 3:
            image = image[..., :3].mean(axis=2)
        if image.ndim != 2 or min(image.shape) < 2:
            raise SDFError(f"{where}: heightmap {geometry.uri} is not a 2-D image")
        peak = 65535.0 if image.max() > 255 else 255.0
        return image / peak

    def _mesh_data(
        self, geometry: E.Mesh | E.Polyline, where: str, collision: bool
    ) -> tuple[np.ndarray | None, np.ndarray | None]:
        if isinstance(geometry, E.Polyline):
            return _extruded_hull(geometry, where), None
        base = Path(self.model.source_dir) if self.model.source_dir else None
        try:
            path = self.model_path.resolve(geometry.uri, base)
            data = load_mesh(
                path, scale=tuple(geometry.scale), submesh=geometry.submesh, center=geometry.center
            )
        except (SDFError, FileNotFoundError, OSError) as exc:
            if collision:
                raise SDFError(f"{where}: mesh {geometry.uri}: {exc}") from None
            warnings.warn(
                f"{where}: visual mesh {geometry.uri} not loaded ({exc}); the visual is skipped",
                SDFWarning,
                stacklevel=3,
            )
            return None, None
        return data.vertices, data.faces

    # --- collisions between links of this model -------------------------------------------------
    def _add_self_collision_excludes(self) -> None:
        bodies = list(self.record.bodies.items())
        collide = {}
        for scoped, _body in bodies:
            link, owner, _static = self.links[scoped]
            collide[scoped] = link.self_collide or owner.self_collide or self.model.self_collide
        for i, (a, body_a) in enumerate(bodies):
            for b, body_b in bodies[i + 1 :]:
                if collide[a] or collide[b]:
                    continue
                if not (self.links[a][0].collisions and self.links[b][0].collisions):
                    continue
                ex = self.spec.add_exclude(
                    name=f"{body_a}|{body_b}", bodyname1=body_a, bodyname2=body_b
                )
                self.record.excludes.append(ex.name)

    def _set_canonical(self) -> None:
        scoped = self.frames.canonical_link()
        if scoped not in self.record.bodies:
            return
        self.record.canonical_body = self.record.bodies[scoped]
        self.record.canonical_to_model = self.pose_in_model(scoped).inverse()


def _extruded_hull(polyline: E.Polyline, where: str) -> np.ndarray:
    """Vertices of the polyline outlines extruded from z = 0 to ``height``.

    MuJoCo collides with (and here also draws) their convex hull, which is exact for one
    convex outline; other shapes get a warning.
    """
    points = np.array([p for outline in polyline.outlines for p in outline], dtype=float)
    if len(polyline.outlines) > 1 or not all(_is_convex(o) for o in polyline.outlines):
        warnings.warn(
            f"{where}: <polyline> is simulated as the convex hull of its outlines",
            SDFWarning,
            stacklevel=4,
        )
    bottom = np.column_stack([points, np.zeros(len(points))])
    top = np.column_stack([points, np.full(len(points), polyline.height)])
    return np.vstack([bottom, top])


def _is_convex(outline: tuple[tuple[float, float], ...]) -> bool:
    pts = np.array(outline, dtype=float)
    edges = np.roll(pts, -1, axis=0) - pts
    cross = (
        edges[:, 0] * np.roll(edges, -1, axis=0)[:, 1]
        - edges[:, 1] * np.roll(edges, -1, axis=0)[:, 0]
    )
    cross = cross[np.abs(cross) > 1e-12]
    return bool(np.all(cross > 0) or np.all(cross < 0))


def set_explicit_inertial(body: mujoco.MjsBody, inertial: E.Inertial) -> str | None:
    """Give a spec body the SDF ``<inertial>`` (not ``auto``), its tensor moved inside the
    triangle inequality where MuJoCo would reject it; returns what was changed, if anything."""
    body.explicitinertial = True
    body.mass = inertial.mass
    i = inertial.inertia
    balanced = balanced_inertia(i.ixx, i.iyy, i.izz, i.ixy, i.ixz, i.iyz)
    body.fullinertia = list(balanced.fullinertia)
    pose = inertial.pose.transform
    body.ipos = list(pose.position)
    body.iquat = list(pose.rotation.normalized())
    return balanced.note


def inertia_warning(model: str, link: str, note: str) -> str:
    return (
        f"model '{model}' link '{link}': inertia violates the triangle inequality "
        f"(A + B >= C, which MuJoCo requires); {note}"
    )


def apply_axis(j: mujoco.MjsJoint, axis: E.JointAxis, *, limited: bool) -> None:
    """Give a spec joint an SDF axis's limits (``limited``: if it has any), damping, friction,
    spring and effort limit."""
    if limited and axis.limited:
        j.limited = mujoco.mjtLimited.mjLIMITED_TRUE
        j.range = [axis.lower, axis.upper]
    else:
        j.limited = mujoco.mjtLimited.mjLIMITED_FALSE
    j.damping = [axis.damping, 0.0, 0.0]
    j.frictionloss = axis.friction
    j.stiffness = [axis.spring_stiffness, 0.0, 0.0]
    j.springref = axis.spring_reference
    if 0 < axis.effort < math.inf:
        j.actfrclimited = mujoco.mjtLimited.mjLIMITED_TRUE
        j.actfrcrange = [-axis.effort, axis.effort]


def set_surface(
    geom: mujoco.MjsGeom, surface: E.Surface, mass: float, timestep: float, *, static: bool
) -> None:
    """Make a spec geom the collision geom of an SDF ``<surface>`` on a link of ``mass``:
    group, friction (negative μ: infinite), bitmasks and, for a moving link, Gazebo's soft
    contact."""
    geom.group = COLLISION_GROUP
    geom.rgba = [0.5, 0.5, 0.5, 0.0]
    mu = INFINITE_FRICTION if surface.mu < 0 else surface.mu
    geom.friction = [mu, 0.005, 0.0001]
    if surface.collide_without_contact:
        geom.contype = 0
        geom.conaffinity = 0
    else:
        geom.contype = surface.category_bitmask
        geom.conaffinity = surface.collide_bitmask
    solref = _soft_contact_solref(surface.kp, surface.kd, mass, timestep)
    if solref is not None and not static:
        geom.solref = solref


def set_visual_look(geom: mujoco.MjsGeom, visual: E.Visual) -> None:
    """Make a spec geom the visual geom of ``visual``: drawn in its colour, never colliding
    nor weighing."""
    geom.group = VISUAL_GROUP
    geom.contype = 0
    geom.conaffinity = 0
    geom.density = 0
    rgba = list(_visual_rgba(visual.material))
    rgba[3] *= 1.0 - visual.transparency
    geom.rgba = rgba


def _soft_contact_solref(kp: float, kd: float, mass: float, timestep: float) -> list[float] | None:
    """MuJoCo's direct (−stiffness, −damping) solref for a Gazebo contact kp (N/m), kd (N·s/m).

    MuJoCo's reference acceleration is per unit mass, so both are divided by the link's mass.
    Contacts too stiff to integrate at this timestep (natural period under 2 steps, e.g.
    Gazebo's default kp = 1e12) return None: they are rigid, which MuJoCo's default models.
    """
    mass = max(mass, 1e-9)
    if kp <= 0 or 1.0 / math.sqrt(kp / mass) < 2 * timestep:
        return None
    return [-kp / mass, -max(kd, 0.0) / mass]


GROUND_MATERIAL = "__revolve_ground"


def _has_colour(material: E.Material | None) -> bool:
    return material is not None and any(
        tuple(c[:3]) != (0.0, 0.0, 0.0) for c in (material.diffuse, material.ambient)
    )


def _ground_material(spec: mujoco.MjSpec) -> str:
    """A grey checker (12.5 cm squares) for ground planes that give no colour of their own."""
    if spec.material(GROUND_MATERIAL) is None:
        spec.add_texture(
            name=f"{GROUND_MATERIAL}_checker",
            type=mujoco.mjtTexture.mjTEXTURE_2D,
            builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER,
            width=256,
            height=256,
            rgb1=[0.62, 0.62, 0.62],
            rgb2=[0.5, 0.5, 0.5],
        )
        material = spec.add_material(name=GROUND_MATERIAL, texrepeat=[4.0, 4.0], texuniform=True)
        material.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = f"{GROUND_MATERIAL}_checker"
    return GROUND_MATERIAL


def _visual_rgba(material: E.Material | None) -> tuple[float, float, float, float]:
    if material is None:
        return DEFAULT_RGBA
    black = (0.0, 0.0, 0.0)
    if tuple(material.diffuse[:3]) != black:
        return material.diffuse
    if tuple(material.ambient[:3]) != black:
        return material.ambient
    if material.script_name:
        key = material.script_name.rpartition("/")[2].lower()
        if key in _GAZEBO_COLOURS:
            return (*_GAZEBO_COLOURS[key], 1.0)
    if tuple(material.emissive[:3]) != black:
        return material.emissive
    return DEFAULT_RGBA


def add_light(parent: mujoco.MjsBody, light: E.Light, prefix: str) -> str:
    """Add an SDF light to a body (the world body for world lights); returns its name."""
    pose = light.pose.transform
    ml = parent.add_light(name=f"{prefix}{light.name or 'light'}")
    ml.type = {
        "directional": mujoco.mjtLightType.mjLIGHT_DIRECTIONAL,
        "spot": mujoco.mjtLightType.mjLIGHT_SPOT,
        "point": mujoco.mjtLightType.mjLIGHT_POINT,
    }[light.type]
    ml.pos = list(pose.position)
    ml.dir = list(pose.rotation.rotate(light.direction.normalized()))
    ml.castshadow = light.cast_shadows
    ml.diffuse = list(light.diffuse[:3])
    ml.specular = list(light.specular[:3])
    ml.attenuation = [
        light.attenuation_constant,
        light.attenuation_linear,
        light.attenuation_quadratic,
    ]
    ml.range = light.attenuation_range
    if light.type == "spot" and light.spot_outer_angle > 0:
        ml.cutoff = math.degrees(light.spot_outer_angle)
        ml.exponent = max(light.spot_falloff, 0.0)
    return ml.name


def add_model(
    spec: mujoco.MjSpec,
    model: E.Model,
    *,
    pose: Pose | None = None,
    model_path: ModelPath | None = None,
) -> CompiledModel:
    """Add ``model`` to ``spec`` with its model frame at ``pose`` in the world (default: where
    its own ``<pose>`` and ``placement_frame`` put it).

    Raises `SDFError` for models that cannot be simulated. On error the spec may hold a part of
    the model: callers remove it with `remove_model` using ``partial_record``.
    """
    builder = _Builder(
        spec, model, pose if pose is not None else model_placement(model), model_path or ModelPath()
    )
    try:
        return builder.build()
    except Exception:
        remove_model(spec, builder.record)
        raise


def remove_model(spec: mujoco.MjSpec, record: CompiledModel) -> None:
    """Delete everything ``record`` added to ``spec``."""
    for name in record.actuators:
        element = spec.actuator(name)
        if element is not None:
            spec.delete(element)
    for name in record.equalities:
        element = spec.equality(name)
        if element is not None:
            spec.delete(element)
    for name in record.excludes:
        element = spec.exclude(name)
        if element is not None:
            spec.delete(element)
    for name in record.root_bodies:
        element = spec.body(name)
        if element is not None:
            spec.delete(element)
    for name in record.meshes:
        element = spec.mesh(name)
        if element is not None:
            spec.delete(element)
    for name in record.hfields:
        element = spec.hfield(name)
        if element is not None:
            spec.delete(element)


def assign_friction_priorities(spec: mujoco.MjSpec) -> None:
    """Make contacts use the smaller μ of the two geoms (Gazebo's rule; MuJoCo's is the max).

    A geom with a smaller sliding friction gets a higher priority, and MuJoCo uses the
    higher-priority geom's friction for the pair.
    """
    geoms = [g for g in spec.geoms if g.group == COLLISION_GROUP]
    values = sorted({float(g.friction[0]) for g in geoms}, reverse=True)
    rank = {v: i for i, v in enumerate(values)}
    for g in geoms:
        g.priority = rank[float(g.friction[0])]
