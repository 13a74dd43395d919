"""The SDF object model: plain dataclasses for worlds, models, links, joints and their parts.

The parser fills every field, so a value here is what the file says or the SDFormat default
for the file's version (sdformat.org/spec). Version differences are normalised on
parsing: a pose's frame is always in ``relative_to`` (1.5/1.6 ``@frame`` included) and a
joint axis's frame is always in ``expressed_in`` (``"__model__"`` for SDF 1.4 and for
``use_parent_model_frame``). The dataclass defaults are the SDF 1.7 defaults, which is the
version the writer emits. Objects compare by value, so ``parse(write(x)) == x`` is testable.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from lxml import etree

from .math import Pose, Quaternion, Vector3

__all__ = [
    "Box",
    "Capsule",
    "Collision",
    "Color",
    "Cone",
    "Cylinder",
    "Ellipsoid",
    "EmptyGeometry",
    "Frame",
    "FramedPose",
    "Geometry",
    "Heightmap",
    "Inertia",
    "Inertial",
    "Joint",
    "JointAxis",
    "Light",
    "Link",
    "Material",
    "Mesh",
    "Model",
    "Physics",
    "Plane",
    "Plugin",
    "Polyline",
    "SDFRoot",
    "Scene",
    "Sensor",
    "Sphere",
    "Surface",
    "Visual",
    "World",
]

Color = tuple[float, float, float, float]

# Shared immutable defaults (Vector3 is frozen, so one instance can serve every dataclass).
_ZERO = Vector3()
_ONES = Vector3(1.0, 1.0, 1.0)
_UP = Vector3(0.0, 0.0, 1.0)
_DOWN = Vector3(0.0, 0.0, -1.0)
_STANDARD_GRAVITY = Vector3(0.0, 0.0, -9.8)
_EARTH_FIELD = Vector3(5.5645e-6, 22.8758e-6, -42.3884e-6)  # tesla, the SDF default


@dataclass(frozen=True)
class FramedPose:
    """An SDF ``<pose>``: x y z roll pitch yaw, relative to the frame ``relative_to``.

    An empty ``relative_to`` means the element's default frame (SDFormat's pose frame semantics).
    """

    x: float = 0.0
    y: float = 0.0
    z: float = 0.0
    roll: float = 0.0
    pitch: float = 0.0
    yaw: float = 0.0
    relative_to: str = ""

    @classmethod
    def of(cls, pose: Pose | Vector3 | FramedPose | None, relative_to: str = "") -> FramedPose:
        """Convert a math `Pose`, a position-only `Vector3` or None (identity)."""
        if pose is None:
            return cls(relative_to=relative_to)
        if isinstance(pose, FramedPose):
            return pose
        if isinstance(pose, Vector3):
            return cls(pose.x, pose.y, pose.z, relative_to=relative_to)
        r, p, y = pose.rotation.get_rpy()
        return cls(*pose.position, r, p, y, relative_to=relative_to)

    @property
    def transform(self) -> Pose:
        """The pose as a rigid transform (computed once: compiling asks for it often)."""
        cached = self.__dict__.get("_transform")
        if cached is None:
            rotation = Quaternion.from_rpy(self.roll, self.pitch, self.yaw)
            cached = self.__dict__["_transform"] = Pose(Vector3(self.x, self.y, self.z), rotation)
        return cached

    @property
    def values(self) -> tuple[float, float, float, float, float, float]:
        return (self.x, self.y, self.z, self.roll, self.pitch, self.yaw)


# --- geometry -------------------------------------------------------------------------------


@dataclass(frozen=True)
class EmptyGeometry:
    pass


@dataclass(frozen=True)
class Box:
    size: Vector3 = _ONES  # full side lengths


@dataclass(frozen=True)
class Sphere:
    radius: float = 1.0


@dataclass(frozen=True)
class Cylinder:
    radius: float = 1.0
    length: float = 1.0  # along local z


@dataclass(frozen=True)
class Capsule:
    radius: float = 0.5
    length: float = 1.0  # the cylindrical part only


@dataclass(frozen=True)
class Ellipsoid:
    radii: Vector3 = _ONES


@dataclass(frozen=True)
class Cone:
    radius: float = 1.0
    length: float = 1.0


@dataclass(frozen=True)
class Plane:
    normal: Vector3 = _UP
    size: tuple[float, float] = (1.0, 1.0)  # visual extent; the collision plane is infinite


@dataclass(frozen=True)
class Mesh:
    uri: str = ""
    scale: Vector3 = _ONES
    submesh: str | None = None
    center: bool = False


@dataclass(frozen=True)
class Heightmap:
    uri: str = ""
    size: Vector3 = _ONES
    pos: Vector3 = _ZERO


@dataclass(frozen=True)
class Polyline:
    """Extruded 2-D outlines (one tuple of xy points per ``<polyline>``)."""

    outlines: tuple[tuple[tuple[float, float], ...], ...] = ()
    height: float = 1.0


Geometry = (
    EmptyGeometry
    | Box
    | Sphere
    | Cylinder
    | Capsule
    | Ellipsoid
    | Cone
    | Plane
    | Mesh
    | Heightmap
    | Polyline
)


# --- link parts -----------------------------------------------------------------------------


@dataclass(frozen=True)
class Surface:
    """Contact properties of a collision (ODE friction and contact, bounce, bitmasks)."""

    mu: float = 1.0
    mu2: float = 1.0
    torsional: float = 1.0
    restitution: float = 0.0
    bounce_threshold: float = 100000.0
    kp: float = 1e12
    kd: float = 1.0
    max_vel: float = 0.01
    min_depth: float = 0.0
    soft_cfm: float = 0.0
    soft_erp: float = 0.2
    collide_without_contact: bool = False
    collide_bitmask: int = 0xFFFF
    category_bitmask: int = 0xFFFF


@dataclass(frozen=True)
class Collision:
    name: str
    geometry: Geometry = EmptyGeometry()
    pose: FramedPose = FramedPose()
    surface: Surface = Surface()
    max_contacts: int = 10
    laser_retro: float = 0.0
    location: str = field(default="", compare=False, repr=False)  # "file:line: /sdf/..."


@dataclass(frozen=True)
class Material:
    ambient: Color = (0.0, 0.0, 0.0, 1.0)
    diffuse: Color = (0.0, 0.0, 0.0, 1.0)
    specular: Color = (0.0, 0.0, 0.0, 1.0)
    emissive: Color = (0.0, 0.0, 0.0, 1.0)
    script_name: str = ""  # an OGRE material name such as "Gazebo/Grey"
    script_uris: tuple[str, ...] = ()
    lighting: bool = True


@dataclass(frozen=True)
class Visual:
    name: str
    geometry: Geometry = EmptyGeometry()
    pose: FramedPose = FramedPose()
    material: Material | None = None
    transparency: float = 0.0
    cast_shadows: bool = True
    location: str = field(default="", compare=False, repr=False)


@dataclass(frozen=True)
class Inertia:
    """The inertia tensor about the centre of mass (products with SDF's −m·x·y sign)."""

    ixx: float = 1.0
    iyy: float = 1.0
    izz: float = 1.0
    ixy: float = 0.0
    ixz: float = 0.0
    iyz: float = 0.0


@dataclass(frozen=True)
class Inertial:
    """Mass properties; ``auto`` (SDF 1.11) computes them from the collisions and ``density``."""

    mass: float = 1.0
    pose: FramedPose = FramedPose()
    inertia: Inertia = Inertia()
    auto: bool = False
    density: float = 1000.0


@dataclass(frozen=True)
class Sensor:
    """A sensor, kept as its XML so later layers (robot controllers) can read it."""

    name: str
    type: str
    pose: FramedPose = FramedPose()
    xml: str = ""

    @property
    def element(self) -> etree._Element:
        return etree.fromstring(self.xml)


@dataclass(frozen=True)
class Light:
    name: str
    type: str = "point"  # point | directional | spot
    pose: FramedPose = FramedPose()
    cast_shadows: bool = False
    diffuse: Color = (1.0, 1.0, 1.0, 1.0)
    specular: Color = (0.1, 0.1, 0.1, 1.0)
    attenuation_range: float = 10.0
    attenuation_constant: float = 1.0
    attenuation_linear: float = 1.0
    attenuation_quadratic: float = 0.0
    direction: Vector3 = _DOWN
    spot_inner_angle: float = 0.0
    spot_outer_angle: float = 0.0
    spot_falloff: float = 0.0
    intensity: float = 1.0


@dataclass(frozen=True)
class Plugin:
    """A ``<plugin>``, kept verbatim as XML (whitespace-only text removed)."""

    name: str
    filename: str
    xml: str = ""

    @property
    def element(self) -> etree._Element:
        return etree.fromstring(self.xml)


@dataclass(frozen=True)
class Link:
    name: str
    pose: FramedPose = FramedPose()
    inertial: Inertial = Inertial()
    collisions: tuple[Collision, ...] = ()
    visuals: tuple[Visual, ...] = ()
    sensors: tuple[Sensor, ...] = ()
    lights: tuple[Light, ...] = ()
    gravity: bool = True
    kinematic: bool = False
    self_collide: bool = False
    must_be_base_link: bool = False
    velocity_decay_linear: float = 0.0
    velocity_decay_angular: float = 0.0
    location: str = field(default="", compare=False, repr=False)


INFINITE_LIMIT = 1e16  # SDF 1.4–1.9 default joint limit, read as "unlimited"


@dataclass(frozen=True)
class JointAxis:
    """A joint axis. ``expressed_in``: "" = the joint frame, "__model__" = the model frame."""

    xyz: Vector3 = _UP
    expressed_in: str = ""
    lower: float = -INFINITE_LIMIT
    upper: float = INFINITE_LIMIT
    effort: float = -1.0
    velocity: float = -1.0
    damping: float = 0.0
    friction: float = 0.0
    spring_reference: float = 0.0
    spring_stiffness: float = 0.0
    initial_position: float = 0.0

    @property
    def limited(self) -> bool:
        """True if the position range is finite (±1e16 and ±inf count as unlimited)."""
        return (
            math.isfinite(self.lower)
            and math.isfinite(self.upper)
            and abs(self.lower) < INFINITE_LIMIT
            and abs(self.upper) < INFINITE_LIMIT
        )


JOINT_TYPES = (
    "revolute",
    "continuous",
    "prismatic",
    "ball",
    "fixed",
    "universal",
    "revolute2",
    "screw",
    "gearbox",
)


@dataclass(frozen=True)
class Joint:
    name: str
    type: str
    parent: str
    child: str
    pose: FramedPose = FramedPose()
    axis: JointAxis | None = None
    axis2: JointAxis | None = None
    thread_pitch: float = 1.0  # rad/m, gazebo-classic reading (screw joints)
    gearbox_ratio: float = 1.0
    gearbox_reference_body: str = ""
    sensors: tuple[Sensor, ...] = ()
    location: str = field(default="", compare=False, repr=False)


@dataclass(frozen=True)
class Frame:
    name: str
    attached_to: str = ""
    pose: FramedPose = FramedPose()
    location: str = field(default="", compare=False, repr=False)


@dataclass(frozen=True)
class Model:
    """A model; nested models and resolved ``<include>``s live in ``models``.

    ``placement_frame`` (SDF 1.8) names the frame of this model that ``pose`` places: the model
    frame then sits wherever that puts it.
    """

    name: str
    pose: FramedPose = FramedPose()
    placement_frame: str = ""
    static: bool = False
    self_collide: bool = False
    allow_auto_disable: bool = True
    enable_wind: bool = False
    canonical_link: str = ""
    links: tuple[Link, ...] = ()
    joints: tuple[Joint, ...] = ()
    models: tuple[Model, ...] = ()
    frames: tuple[Frame, ...] = ()
    plugins: tuple[Plugin, ...] = ()
    source_uri: str = field(default="", compare=False)  # the include URI it came from
    source_dir: str = field(default="", compare=False)  # folder relative mesh URIs start from
    location: str = field(default="", compare=False, repr=False)

    def link(self, name: str) -> Link:
        for link in self.links:
            if link.name == name:
                return link
        raise KeyError(f"model '{self.name}' has no link '{name}'")

    def joint(self, name: str) -> Joint:
        for joint in self.joints:
            if joint.name == name:
                return joint
        raise KeyError(f"model '{self.name}' has no joint '{name}'")

    def model(self, name: str) -> Model:
        for model in self.models:
            if model.name == name:
                return model
        raise KeyError(f"model '{self.name}' has no nested model '{name}'")

    def all_links(self, prefix: str = "") -> list[tuple[str, Link]]:
        """Every link of this model and its nested models, with its scoped name (a::b::link)."""
        out = [(prefix + link.name, link) for link in self.links]
        for nested in self.models:
            out.extend(nested.all_links(f"{prefix}{nested.name}::"))
        return out

    def all_joints(self, prefix: str = "") -> list[tuple[str, Joint]]:
        out = [(prefix + joint.name, joint) for joint in self.joints]
        for nested in self.models:
            out.extend(nested.all_joints(f"{prefix}{nested.name}::"))
        return out

    def total_mass(self) -> float:
        return sum(link.inertial.mass for _, link in self.all_links())


@dataclass(frozen=True)
class Physics:
    name: str = "default_physics"
    type: str = "ode"
    max_step_size: float = 0.001
    real_time_factor: float = 1.0
    real_time_update_rate: float = 1000.0
    max_contacts: int = 20


@dataclass(frozen=True)
class Scene:
    ambient: Color = (0.4, 0.4, 0.4, 1.0)
    background: Color = (0.7, 0.7, 0.7, 1.0)
    shadows: bool = True
    grid: bool = True


@dataclass(frozen=True)
class World:
    name: str = "default"
    physics: Physics = Physics()
    gravity: Vector3 = _STANDARD_GRAVITY
    magnetic_field: Vector3 = _EARTH_FIELD
    scene: Scene = Scene()
    models: tuple[Model, ...] = ()
    lights: tuple[Light, ...] = ()
    frames: tuple[Frame, ...] = ()
    plugins: tuple[Plugin, ...] = ()
    location: str = field(default="", compare=False, repr=False)

    def model(self, name: str) -> Model:
        for model in self.models:
            if model.name == name:
                return model
        raise KeyError(f"world '{self.name}' has no model '{name}'")


@dataclass(frozen=True)
class SDFRoot:
    """What an ``<sdf>`` document holds: worlds, models and lights (e.g. the `sun` model)."""

    version: str = "1.7"
    worlds: tuple[World, ...] = ()
    models: tuple[Model, ...] = ()
    lights: tuple[Light, ...] = ()
