"""Read SDF 1.3–1.11 XML into the object model, filling spec defaults per version.

Version semantics are normalised here (SDFormat's specification, sdformat.org/spec):
``//pose/@frame`` becomes ``relative_to``; an SDF 1.4 axis, and a 1.5/1.6 axis with
``use_parent_model_frame``, gets ``expressed_in="__model__"``; gravity is read from
``//physics`` before 1.6 and from ``//world`` after; ``<include>`` is resolved into a nested
model whose pose, name and ``static`` the include overrides. Unknown elements give an
`SDFWarning` naming the element's path; malformed XML and invalid values raise `SDFError` with
file and line."""

from __future__ import annotations

import difflib
import math
import os
import warnings
from collections.abc import Callable, Iterable
from dataclasses import replace
from pathlib import Path
from typing import TypeVar

from lxml import etree

from ..errors import SDFError, SDFWarning
from . import elements as E
from .frames import validate as validate_frames
from .math import Quaternion, Vector3
from .resolver import PARSER_VERSION, ModelPath, best_model_file

__all__ = ["load_model", "load_world", "parse", "parse_file", "parse_string"]

T = TypeVar("T")
Source = str | os.PathLike[str]

# Child elements SDFormat defines (so they are not "unknown"), per parent element.
_KNOWN: dict[str, set[str]] = {
    "sdf": {"world", "model", "actor", "light"},
    "world": {
        "audio",
        "wind",
        "include",
        "gravity",
        "magnetic_field",
        "atmosphere",
        "gui",
        "physics",
        "scene",
        "light",
        "frame",
        "model",
        "actor",
        "plugin",
        "joint",
        "road",
        "spherical_coordinates",
        "state",
        "population",
    },
    "model": {
        "static",
        "self_collide",
        "allow_auto_disable",
        "enable_wind",
        "pose",
        "frame",
        "link",
        "joint",
        "plugin",
        "gripper",
        "include",
        "model",
    },
    "include": {"uri", "name", "static", "pose", "plugin", "placement_frame", "namespace"},
    "link": {
        "gravity",
        "enable_wind",
        "self_collide",
        "kinematic",
        "must_be_base_link",
        "pose",
        "velocity_decay",
        "frame",
        "inertial",
        "collision",
        "visual",
        "sensor",
        "projector",
        "audio_sink",
        "audio_source",
        "battery",
        "light",
        "particle_emitter",
    },
    "inertial": {
        "mass",
        "pose",
        "inertia",
        "frame",
        "fluid_added_mass",
        "density",
        "auto_inertia_params",
    },
    "collision": {
        "laser_retro",
        "max_contacts",
        "pose",
        "frame",
        "geometry",
        "surface",
        "density",
        "auto_inertia_params",
    },
    "visual": {
        "cast_shadows",
        "laser_retro",
        "transparency",
        "visibility_flags",
        "meta",
        "frame",
        "pose",
        "material",
        "geometry",
        "plugin",
    },
    "geometry": {
        "empty",
        "box",
        "sphere",
        "cylinder",
        "capsule",
        "ellipsoid",
        "cone",
        "plane",
        "mesh",
        "heightmap",
        "image",
        "polyline",
    },
    "surface": {"bounce", "friction", "contact", "soft_contact"},
    "joint": {
        "parent",
        "child",
        "pose",
        "gearbox_ratio",
        "gearbox_reference_body",
        "thread_pitch",
        "screw_thread_pitch",
        "axis",
        "axis2",
        "physics",
        "frame",
        "sensor",
    },
    "axis": {"initial_position", "xyz", "use_parent_model_frame", "dynamics", "limit", "mimic"},
    "light": {
        "cast_shadows",
        "pose",
        "diffuse",
        "specular",
        "attenuation",
        "direction",
        "spot",
        "frame",
        "light_on",
        "visualize",
        "intensity",
    },
    "physics": {
        "max_step_size",
        "update_rate",  # SDF 1.3
        "real_time_factor",
        "real_time_update_rate",
        "max_contacts",
        "gravity",
        "magnetic_field",
        "ode",
        "bullet",
        "simbody",
        "dart",
    },
    "material": {
        "script",
        "shader",
        "render_order",
        "lighting",
        "ambient",
        "diffuse",
        "specular",
        "emissive",
        "shininess",
        "double_sided",
        "pbr",
    },
    "scene": {"ambient", "background", "sky", "shadows", "fog", "grid", "origin_visual"},
}
_KNOWN["axis2"] = _KNOWN["axis"]
_SUPPORTED_GEOMETRY = _KNOWN["geometry"] - {"image"}


class _Context:
    """Per-file parse state: version, file name (for messages), base folder, search path."""

    def __init__(
        self,
        version: tuple[int, int],
        source: str,
        base_dir: Path | None,
        model_path: ModelPath,
        include_stack: tuple[Path, ...] = (),
    ):
        self.version = version
        self.source = source
        self.base_dir = base_dir
        self.model_path = model_path
        self.include_stack = include_stack

    # --- messages ---------------------------------------------------------------------------
    def where(self, el: etree._Element) -> str:
        return f"{self.source}:{el.sourceline}: {_element_path(el)}"

    def error(self, el: etree._Element, problem: str) -> SDFError:
        return SDFError(f"{self.where(el)}: {problem}")

    def warn(self, el: etree._Element, problem: str) -> None:
        warnings.warn(f"{self.where(el)}: {problem}", SDFWarning, stacklevel=2)

    def check_children(self, el: etree._Element, kind: str) -> None:
        known = _KNOWN[kind]
        for child in el:
            if not isinstance(child.tag, str):
                continue  # comments, processing instructions
            tag = etree.QName(child).localname if child.tag.startswith("{") else child.tag
            if tag not in known:
                close = difflib.get_close_matches(tag, sorted(known), n=1)
                hint = f" (did you mean <{close[0]}>?)" if close else ""
                self.warn(child, f"unknown element <{tag}> ignored{hint}")

    # --- typed values -------------------------------------------------------------------------
    def value(self, el: etree._Element, tag: str, default: T, convert: Callable[[str], T]) -> T:
        child = el.find(tag)
        if child is None:
            return default
        text = (child.text or "").strip()
        if not text and convert is not str:
            return default
        try:
            return convert(text)
        except (ValueError, TypeError):
            raise self.error(child, f"invalid value {text!r}") from None

    def attr_flag(self, el: etree._Element, name: str, default: bool) -> bool:
        """A boolean attribute (``auto="true"``); a bad value is an `SDFError` naming the line."""
        text = el.get(name)
        if text is None:
            return default
        try:
            return _bool(text)
        except ValueError:
            raise self.error(el, f"invalid value {text!r} for attribute '{name}'") from None

    def number(self, el: etree._Element, tag: str, default: float) -> float:
        return self.value(el, tag, default, _float)

    def integer(self, el: etree._Element, tag: str, default: int) -> int:
        return self.value(el, tag, default, _int)

    def flag(self, el: etree._Element, tag: str, default: bool) -> bool:
        return self.value(el, tag, default, _bool)

    def vector(self, el: etree._Element, tag: str, default: Vector3) -> Vector3:
        return self.value(el, tag, default, lambda t: Vector3.of(_floats(t, 3)))

    def color(self, el: etree._Element, tag: str, default: E.Color) -> E.Color:
        def convert(text: str) -> E.Color:
            values = _floats(text, None)
            if len(values) == 3:
                values = (*values, 1.0)
            if len(values) != 4:
                raise ValueError(text)
            return (values[0], values[1], values[2], values[3])

        return self.value(el, tag, default, convert)

    def pose(self, el: etree._Element) -> E.FramedPose:
        child = el.find("pose")
        if child is None:
            return E.FramedPose()
        relative_to = child.get("relative_to") or child.get("frame") or ""
        text = (child.text or "").strip()
        if not text:
            return E.FramedPose(relative_to=relative_to)
        try:
            values = _floats(text, None)
            if child.get("rotation_format", "euler_rpy") == "quat_xyzw":
                if len(values) != 7:
                    raise ValueError(text)
                x, y, z, qx, qy, qz, qw = values
                roll, pitch, yaw = Quaternion(qw, qx, qy, qz).get_rpy()
            else:
                if len(values) != 6:
                    raise ValueError(text)
                x, y, z, roll, pitch, yaw = values
                if _bool(child.get("degrees", "false")):
                    roll, pitch, yaw = (math.radians(a) for a in (roll, pitch, yaw))
        except ValueError:
            raise self.error(
                child, f"invalid pose {text!r} (expected x y z roll pitch yaw)"
            ) from None
        return E.FramedPose(x, y, z, roll, pitch, yaw, relative_to)


def _element_path(el: etree._Element) -> str:
    parts = []
    node: etree._Element | None = el
    while node is not None and isinstance(node.tag, str):
        name = node.get("name")
        parts.append(f"{node.tag}[{name}]" if name else node.tag)
        node = node.getparent()
    return "/" + "/".join(reversed(parts))


def _float(text: str) -> float:
    value = float(text)
    if math.isnan(value):
        raise ValueError(text)
    return value


def _int(text: str) -> int:
    return int(text, 0)  # hex bitmasks such as 0xffff are allowed


def _bool(text: str) -> bool:
    low = text.strip().lower()
    if low in ("true", "1"):
        return True
    if low in ("false", "0"):
        return False
    raise ValueError(text)


def _floats(text: str, count: int | None) -> tuple[float, ...]:
    values = tuple(_float(t) for t in text.split())
    if count is not None and len(values) != count:
        raise ValueError(text)
    return values


def canonical_xml(el: etree._Element) -> str:
    """The element as text with comments and whitespace-only text removed (stable round trip)."""
    if _clean(el):  # (an element built in code, as a robot's plugin: its text as it is)
        return etree.tostring(el, encoding="unicode", with_tail=False)
    copy = etree.fromstring(etree.tostring(el))
    for node in copy.iter():
        if not isinstance(node.tag, str):
            continue
        if node.text is not None and not node.text.strip():
            node.text = None
        if node.tail is not None and not node.tail.strip():
            node.tail = None
    for comment in copy.xpath("//comment()"):
        parent = comment.getparent()
        if parent is not None:
            parent.remove(comment)
    if copy.tail is not None:
        copy.tail = None
    return etree.tostring(copy, encoding="unicode")


def _clean(el: etree._Element) -> bool:
    """Whether `canonical_xml` has nothing to remove below ``el``: no comments or processing
    instructions, no whitespace-only (or empty) text or tails."""
    for node in el.iter():
        if not isinstance(node.tag, str):
            return False
        text = node.text
        if text is not None and not text.strip():
            return False
        tail = node.tail
        if tail is not None and node is not el and not tail.strip():
            return False
    return True


# --- geometry, surface, material ----------------------------------------------------------------


def _geometry(ctx: _Context, owner: etree._Element) -> E.Geometry:
    geom = owner.find("geometry")
    if geom is None:  # libsdformat fills in an empty geometry
        return E.EmptyGeometry()
    ctx.check_children(geom, "geometry")
    shapes = [c for c in geom if isinstance(c.tag, str) and c.tag in _KNOWN["geometry"]]
    if not shapes:
        raise ctx.error(geom, "<geometry> has no shape")
    shape = shapes[0]
    tag = shape.tag
    if tag not in _SUPPORTED_GEOMETRY:
        raise ctx.error(shape, f"geometry <{tag}> is not supported (use a mesh or heightmap)")
    if tag == "empty":
        return E.EmptyGeometry()
    if tag == "box":
        size = ctx.vector(shape, "size", Vector3(1, 1, 1))
        if min(size) <= 0:
            raise ctx.error(shape, f"box size must be positive, got {tuple(size)}")
        return E.Box(size)
    if tag == "sphere":
        return E.Sphere(_positive(ctx, shape, "radius", 1.0))
    if tag == "cylinder":
        return E.Cylinder(
            _positive(ctx, shape, "radius", 1.0), _positive(ctx, shape, "length", 1.0)
        )
    if tag == "capsule":
        return E.Capsule(_positive(ctx, shape, "radius", 0.5), ctx.number(shape, "length", 1.0))
    if tag == "cone":
        return E.Cone(_positive(ctx, shape, "radius", 1.0), _positive(ctx, shape, "length", 1.0))
    if tag == "ellipsoid":
        radii = ctx.vector(shape, "radii", Vector3(1, 1, 1))
        if min(radii) <= 0:
            raise ctx.error(shape, f"ellipsoid radii must be positive, got {tuple(radii)}")
        return E.Ellipsoid(radii)
    if tag == "plane":
        size = ctx.value(shape, "size", (1.0, 1.0), lambda t: _floats(t, 2))
        normal = ctx.vector(shape, "normal", Vector3(0, 0, 1))
        if normal.norm() == 0:
            raise ctx.error(shape, "plane normal must not be zero")
        return E.Plane(normal, (size[0], size[1]))
    if tag == "mesh":
        uri = ctx.value(shape, "uri", "", str)
        if not uri:
            raise ctx.error(shape, "mesh needs a <uri>")
        sub = shape.find("submesh")
        submesh = center = None
        if sub is not None:
            submesh = ctx.value(sub, "name", "", str) or None
            center = ctx.flag(sub, "center", False)
        return E.Mesh(uri, ctx.vector(shape, "scale", Vector3(1, 1, 1)), submesh, bool(center))
    if tag == "heightmap":
        return E.Heightmap(
            ctx.value(shape, "uri", "", str),
            ctx.vector(shape, "size", Vector3(1, 1, 1)),
            ctx.vector(shape, "pos", Vector3()),
        )
    # polyline: one or more outlines sharing a height
    outlines = []
    height = 1.0
    for poly in geom.findall("polyline"):
        points = []
        for p in poly.findall("point"):
            try:
                x, y = _floats(p.text or "", 2)
            except ValueError:
                raise ctx.error(p, f"invalid point {p.text!r}") from None
            points.append((x, y))
        if len(points) < 3:
            raise ctx.error(poly, "polyline needs at least 3 points")
        outlines.append(tuple(points))
        height = ctx.number(poly, "height", 1.0)
    return E.Polyline(tuple(outlines), height)


def _positive(ctx: _Context, el: etree._Element, tag: str, default: float) -> float:
    value = ctx.number(el, tag, default)
    if value <= 0:
        raise ctx.error(
            el.find(tag) if el.find(tag) is not None else el,
            f"<{tag}> must be positive, got {value}",
        )
    return value


def _surface(ctx: _Context, collision: etree._Element) -> E.Surface:
    default_collide = 1 if ctx.version < (1, 5) else 0xFFFF
    surf = collision.find("surface")
    if surf is None:
        return E.Surface(collide_bitmask=default_collide)
    ctx.check_children(surf, "surface")
    values: dict[str, object] = {"collide_bitmask": default_collide}
    friction = surf.find("friction")
    if friction is not None:
        ode = friction.find("ode")
        if ode is not None:
            values["mu"] = ctx.number(ode, "mu", 1.0)
            values["mu2"] = ctx.number(ode, "mu2", 1.0)
        torsional = friction.find("torsional")
        if torsional is not None:
            values["torsional"] = ctx.number(torsional, "coefficient", 1.0)
    bounce = surf.find("bounce")
    if bounce is not None:
        values["restitution"] = ctx.number(bounce, "restitution_coefficient", 0.0)
        values["bounce_threshold"] = ctx.number(bounce, "threshold", 100000.0)
    contact = surf.find("contact")
    if contact is not None:
        values["collide_without_contact"] = ctx.flag(contact, "collide_without_contact", False)
        values["collide_bitmask"] = ctx.integer(contact, "collide_bitmask", default_collide)
        values["category_bitmask"] = ctx.integer(contact, "category_bitmask", 0xFFFF)
        ode = contact.find("ode")
        if ode is not None:
            values["kp"] = ctx.number(ode, "kp", 1e12)
            values["kd"] = ctx.number(ode, "kd", 1.0)
            values["max_vel"] = ctx.number(ode, "max_vel", 0.01)
            values["min_depth"] = ctx.number(ode, "min_depth", 0.0)
            values["soft_cfm"] = ctx.number(ode, "soft_cfm", 0.0)
            values["soft_erp"] = ctx.number(ode, "soft_erp", 0.2)
    return E.Surface(**values)  # type: ignore[arg-type]


def _material(ctx: _Context, visual: etree._Element) -> E.Material | None:
    mat = visual.find("material")
    if mat is None:
        return None
    ctx.check_children(mat, "material")
    black = (0.0, 0.0, 0.0, 1.0)
    script = mat.find("script")
    script_name, uris = "", ()
    if script is not None:
        script_name = ctx.value(script, "name", "", str)
        uris = tuple((u.text or "").strip() for u in script.findall("uri"))
    return E.Material(
        ambient=ctx.color(mat, "ambient", black),
        diffuse=ctx.color(mat, "diffuse", black),
        specular=ctx.color(mat, "specular", black),
        emissive=ctx.color(mat, "emissive", black),
        script_name=script_name,
        script_uris=uris,
        lighting=ctx.flag(mat, "lighting", True),
    )


# --- link, joint, light --------------------------------------------------------------------------


def _inertial(ctx: _Context, link: etree._Element) -> E.Inertial:
    el = link.find("inertial")
    if el is None:
        return E.Inertial()
    ctx.check_children(el, "inertial")
    auto = ctx.attr_flag(el, "auto", False)
    mass = ctx.number(el, "mass", 1.0)
    if mass < 0 or (mass == 0 and not auto):
        raise ctx.error(el, f"link mass must be positive, got {mass}")
    inertia = E.Inertia()
    ie = el.find("inertia")
    if ie is not None:
        inertia = E.Inertia(
            ixx=ctx.number(ie, "ixx", 1.0),
            iyy=ctx.number(ie, "iyy", 1.0),
            izz=ctx.number(ie, "izz", 1.0),
            ixy=ctx.number(ie, "ixy", 0.0),
            ixz=ctx.number(ie, "ixz", 0.0),
            iyz=ctx.number(ie, "iyz", 0.0),
        )
        if min(inertia.ixx, inertia.iyy, inertia.izz) < 0:
            raise ctx.error(ie, "inertia diagonal must not be negative")
    return E.Inertial(mass, ctx.pose(el), inertia, auto, ctx.number(el, "density", 1000.0))


def _sensor(ctx: _Context, el: etree._Element) -> E.Sensor:
    name = el.get("name", "")
    return E.Sensor(name, el.get("type", ""), ctx.pose(el), canonical_xml(el))


def _light(ctx: _Context, el: etree._Element) -> E.Light:
    ctx.check_children(el, "light")
    kind = el.get("type", "point")
    if kind not in ("point", "directional", "spot"):
        raise ctx.error(el, f"unknown light type '{kind}' (point, directional, spot)")
    att = el.find("attenuation")
    spot = el.find("spot")
    values: dict[str, object] = {}
    if att is not None:
        values.update(
            attenuation_range=ctx.number(att, "range", 10.0),
            attenuation_constant=ctx.number(att, "constant", 1.0),
            attenuation_linear=ctx.number(att, "linear", 1.0),
            attenuation_quadratic=ctx.number(att, "quadratic", 0.0),
        )
    if spot is not None:
        values.update(
            spot_inner_angle=ctx.number(spot, "inner_angle", 0.0),
            spot_outer_angle=ctx.number(spot, "outer_angle", 0.0),
            spot_falloff=ctx.number(spot, "falloff", 0.0),
        )
    return E.Light(
        name=el.get("name", ""),
        type=kind,
        pose=ctx.pose(el),
        cast_shadows=ctx.flag(el, "cast_shadows", False),
        diffuse=ctx.color(el, "diffuse", (1.0, 1.0, 1.0, 1.0)),
        specular=ctx.color(el, "specular", (0.1, 0.1, 0.1, 1.0)),
        direction=ctx.vector(el, "direction", Vector3(0, 0, -1)),
        intensity=ctx.number(el, "intensity", 1.0),
        **values,  # type: ignore[arg-type]
    )


def _link(ctx: _Context, el: etree._Element) -> E.Link:
    ctx.check_children(el, "link")
    collisions = []
    for c in el.findall("collision"):
        ctx.check_children(c, "collision")
        collisions.append(
            E.Collision(
                name=c.get("name", ""),
                geometry=_geometry(ctx, c),
                pose=ctx.pose(c),
                surface=_surface(ctx, c),
                max_contacts=ctx.integer(c, "max_contacts", 10),
                laser_retro=ctx.number(c, "laser_retro", 0.0),
                location=ctx.where(c),
            )
        )
    visuals = []
    for v in el.findall("visual"):
        ctx.check_children(v, "visual")
        visuals.append(
            E.Visual(
                name=v.get("name", ""),
                geometry=_geometry(ctx, v),
                pose=ctx.pose(v),
                material=_material(ctx, v),
                transparency=ctx.number(v, "transparency", 0.0),
                cast_shadows=ctx.flag(v, "cast_shadows", True),
                location=ctx.where(v),
            )
        )
    decay = el.find("velocity_decay")
    return E.Link(
        name=el.get("name", ""),
        pose=ctx.pose(el),
        inertial=_inertial(ctx, el),
        collisions=tuple(collisions),
        visuals=tuple(visuals),
        sensors=tuple(_sensor(ctx, s) for s in el.findall("sensor")),
        lights=tuple(_light(ctx, li) for li in el.findall("light")),
        gravity=ctx.flag(el, "gravity", True),
        kinematic=ctx.flag(el, "kinematic", False),
        self_collide=ctx.flag(el, "self_collide", False),
        must_be_base_link=ctx.flag(el, "must_be_base_link", False),
        velocity_decay_linear=ctx.number(decay, "linear", 0.0) if decay is not None else 0.0,
        velocity_decay_angular=ctx.number(decay, "angular", 0.0) if decay is not None else 0.0,
        location=ctx.where(el),
    )


def _axis(ctx: _Context, joint: etree._Element, tag: str) -> E.JointAxis | None:
    el = joint.find(tag)
    if el is None:
        return None
    ctx.check_children(el, tag)
    xyz_el = el.find("xyz")
    xyz = ctx.vector(el, "xyz", Vector3(0, 0, 1))
    if xyz.norm() == 0:
        raise ctx.error(xyz_el if xyz_el is not None else el, "joint axis must not be zero")
    if ctx.version < (1, 5):
        expressed_in = "__model__"
    elif ctx.version < (1, 7):
        expressed_in = "__model__" if ctx.flag(el, "use_parent_model_frame", False) else ""
    else:
        expressed_in = xyz_el.get("expressed_in", "") if xyz_el is not None else ""
    unlimited = math.inf if ctx.version >= (1, 10) else E.INFINITE_LIMIT
    unenforced = math.inf if ctx.version >= (1, 10) else -1.0
    values: dict[str, float] = {}
    limit = el.find("limit")
    if limit is not None:
        values.update(
            lower=ctx.number(limit, "lower", -unlimited),
            upper=ctx.number(limit, "upper", unlimited),
            effort=ctx.number(limit, "effort", unenforced),
            velocity=ctx.number(limit, "velocity", unenforced),
        )
        if values["lower"] > values["upper"]:
            raise ctx.error(limit, f"joint limit lower {values['lower']} > upper {values['upper']}")
    else:
        values.update(lower=-unlimited, upper=unlimited, effort=unenforced, velocity=unenforced)
    dyn = el.find("dynamics")
    if dyn is not None:
        values.update(
            damping=ctx.number(dyn, "damping", 0.0),
            friction=ctx.number(dyn, "friction", 0.0),
            spring_reference=ctx.number(dyn, "spring_reference", 0.0),
            spring_stiffness=ctx.number(dyn, "spring_stiffness", 0.0),
        )
        for key in ("damping", "friction", "spring_stiffness"):
            if values[key] < 0:
                raise ctx.error(dyn.find(key), f"<{key}> must not be negative, got {values[key]}")
    return E.JointAxis(
        xyz=xyz,
        expressed_in=expressed_in,
        initial_position=ctx.number(el, "initial_position", 0.0),
        **values,
    )


def _joint(ctx: _Context, el: etree._Element) -> E.Joint:
    ctx.check_children(el, "joint")
    kind = el.get("type", "").lower()
    if kind not in E.JOINT_TYPES:
        raise ctx.error(
            el, f"unknown joint type '{el.get('type', '')}' (one of {', '.join(E.JOINT_TYPES)})"
        )
    parent = ctx.value(el, "parent", "", str)
    child = ctx.value(el, "child", "", str)
    if not parent or not child:
        raise ctx.error(el, "joint needs <parent> and <child>")
    if child == "world" and ctx.version >= (1, 7):
        raise ctx.error(el, "joint child must not be 'world'")
    thread_pitch = ctx.number(el, "thread_pitch", 1.0)
    if el.find("screw_thread_pitch") is not None:  # 1.10+: m/rev, right-handed
        stp = ctx.number(el, "screw_thread_pitch", 1.0)
        if stp == 0:
            raise ctx.error(el.find("screw_thread_pitch"), "screw_thread_pitch must not be zero")
        thread_pitch = -2 * math.pi / stp
    return E.Joint(
        name=el.get("name", ""),
        type=kind,
        parent=parent,
        child=child,
        pose=ctx.pose(el),
        axis=_axis(ctx, el, "axis"),
        axis2=_axis(ctx, el, "axis2"),
        thread_pitch=thread_pitch,
        gearbox_ratio=ctx.number(el, "gearbox_ratio", 1.0),
        gearbox_reference_body=ctx.value(el, "gearbox_reference_body", "", str),
        sensors=tuple(_sensor(ctx, s) for s in el.findall("sensor")),
        location=ctx.where(el),
    )


def _frame(ctx: _Context, el: etree._Element) -> E.Frame:
    return E.Frame(el.get("name", ""), el.get("attached_to", ""), ctx.pose(el), ctx.where(el))


def _plugin(ctx: _Context, el: etree._Element) -> E.Plugin:
    filename = el.get("filename", "")
    if not filename:
        raise ctx.error(el, "plugin needs a filename attribute")
    return E.Plugin(el.get("name", ""), filename, canonical_xml(el))


# --- model, include, world ----------------------------------------------------------------------


def _model(ctx: _Context, el: etree._Element) -> E.Model:
    ctx.check_children(el, "model")
    name = el.get("name", "")
    if not name:
        raise ctx.error(el, "model needs a name attribute")
    if "::" in name and ctx.version >= (1, 8):
        raise ctx.error(el, f"model name '{name}' must not contain '::'")
    links = tuple(_link(ctx, li) for li in el.findall("link"))
    joints = tuple(_joint(ctx, j) for j in el.findall("joint"))
    frames = tuple(_frame(ctx, f) for f in el.findall("frame"))
    nested = [_model(ctx, m) for m in el.findall("model")]
    plugins = [_plugin(ctx, p) for p in el.findall("plugin")]
    for inc in el.findall("include"):
        included = _include(ctx, inc)
        if not isinstance(included, E.Model):
            raise ctx.error(inc, "a model may only include models")
        nested.append(included)
    if ctx.version < (1, 7):  # before 1.7 joints and links had separate names
        taken = {m.name for m in nested} | {link.name for link in links}
        joints = _renamed(ctx, el, taken, joints, "joint")
        frames = _renamed(ctx, el, taken, frames, "frame")
    if not links and not nested and not ctx.flag(el, "static", False) and ctx.version >= (1, 7):
        raise ctx.error(el, "a non-static model needs at least one link")
    return E.Model(
        name=name,
        pose=ctx.pose(el),
        static=ctx.flag(el, "static", False),
        self_collide=ctx.flag(el, "self_collide", False),
        allow_auto_disable=ctx.flag(el, "allow_auto_disable", True),
        enable_wind=ctx.flag(el, "enable_wind", False),
        canonical_link=el.get("canonical_link", ""),
        placement_frame=el.get("placement_frame", ""),
        links=links,
        joints=joints,
        models=tuple(nested),
        frames=frames,
        plugins=tuple(plugins),
        source_dir=str(ctx.base_dir) if ctx.base_dir else "",
        location=ctx.where(el),
    )


def _renamed(
    ctx: _Context, el: etree._Element, taken: set[str], items: Iterable[T], kind: str
) -> tuple[T, ...]:
    """``items`` (joints or frames), each whose name is in ``taken`` renamed ``name_kind`` with
    a warning, as libsdformat does where names now share one frame namespace: joints and
    frames reusing a link's name in files before SDF 1.7, world frames reusing a model's."""
    out = []
    for item in items:
        name = item.name  # type: ignore[attr-defined]
        if name in taken:
            new = f"{name}_{kind}"
            ctx.warn(el, f"{kind} name '{name}' is taken by a sibling; renamed '{new}'")
            item = replace(item, name=new)  # type: ignore[type-var]
            name = new
        taken.add(name)
        out.append(item)
    return tuple(out)


def _include(ctx: _Context, el: etree._Element) -> E.Model | E.Light:
    ctx.check_children(el, "include")
    uri = ctx.value(el, "uri", "", str)
    if not uri:
        raise ctx.error(el, "include needs a <uri>")
    try:
        path = ctx.model_path.resolve(uri, ctx.base_dir)
    except SDFError as exc:
        raise ctx.error(el, str(exc)) from None
    if path.is_dir():
        path = best_model_file(path)
    if not path.is_file():
        raise ctx.error(el, f"included file {path} does not exist")
    if path.resolve() in ctx.include_stack:
        raise ctx.error(el, f"include cycle through {path}")
    root = _parse_file(path, ctx.model_path, (*ctx.include_stack, path.resolve()))
    if root.models:
        model = root.models[0]
        overrides: dict[str, object] = {"source_uri": uri}
        if el.find("name") is not None:
            overrides["name"] = ctx.value(el, "name", model.name, str)
        if el.find("pose") is not None:
            overrides["pose"] = ctx.pose(el)
        if el.find("static") is not None:
            overrides["static"] = ctx.flag(el, "static", model.static)
        if el.find("placement_frame") is not None:
            overrides["placement_frame"] = ctx.value(el, "placement_frame", "", str)
        extra = tuple(_plugin(ctx, p) for p in el.findall("plugin"))
        if extra:
            overrides["plugins"] = model.plugins + extra
        return replace(model, **overrides)  # type: ignore[arg-type]
    if root.lights:
        light = root.lights[0]
        overrides = {}
        if el.find("name") is not None:
            overrides["name"] = ctx.value(el, "name", light.name, str)
        if el.find("pose") is not None:
            overrides["pose"] = ctx.pose(el)
        return replace(light, **overrides)  # type: ignore[arg-type]
    raise ctx.error(el, f"{path} contains no model or light to include")


def _physics(ctx: _Context, el: etree._Element) -> tuple[E.Physics, Vector3 | None]:
    profiles = el.findall("physics")
    if not profiles:
        return E.Physics(), None
    chosen = next((p for p in profiles if ctx.attr_flag(p, "default", False)), profiles[0])
    ctx.check_children(chosen, "physics")
    step = ctx.number(chosen, "max_step_size", 0.001)
    update_rate = ctx.number(chosen, "real_time_update_rate", 1000.0)
    if ctx.version < (1, 4):  # libsdformat's 1.3 -> 1.4 conversion moves these
        update_rate = ctx.number(chosen, "update_rate", update_rate)
        for engine in ("ode/solver", "bullet"):
            if chosen.find(f"{engine}/dt") is not None:
                step = ctx.number(chosen.find(engine), "dt", step)
    if step <= 0:
        raise ctx.error(chosen, f"max_step_size must be positive, got {step}")
    physics = E.Physics(
        name=chosen.get("name", "default_physics"),
        type=chosen.get("type", "ode"),
        max_step_size=step,
        real_time_factor=ctx.number(chosen, "real_time_factor", 1.0),
        real_time_update_rate=update_rate,
        max_contacts=ctx.integer(chosen, "max_contacts", 20),
    )
    gravity = None
    if chosen.find("gravity") is not None:
        gravity = ctx.vector(chosen, "gravity", Vector3(0, 0, -9.8))
    return physics, gravity


def _world(ctx: _Context, el: etree._Element) -> E.World:
    ctx.check_children(el, "world")
    physics, physics_gravity = _physics(ctx, el)
    gravity = ctx.vector(el, "gravity", Vector3(0, 0, -9.8))
    if el.find("gravity") is None and physics_gravity is not None:
        gravity = physics_gravity  # the 1.4/1.5 location
    models = [_model(ctx, m) for m in el.findall("model")]
    lights = [_light(ctx, li) for li in el.findall("light")]
    for inc in el.findall("include"):
        included = _include(ctx, inc)
        (models if isinstance(included, E.Model) else lights).append(included)  # type: ignore[arg-type]
    scene = E.Scene()
    scene_el = el.find("scene")
    if scene_el is not None:
        ctx.check_children(scene_el, "scene")
        scene = E.Scene(
            ambient=ctx.color(scene_el, "ambient", scene.ambient),
            background=ctx.color(scene_el, "background", scene.background),
            shadows=ctx.flag(scene_el, "shadows", True),
            grid=ctx.flag(scene_el, "grid", True),
        )
    return E.World(
        name=el.get("name", "default"),
        physics=physics,
        gravity=gravity,
        magnetic_field=ctx.vector(el, "magnetic_field", E.World.magnetic_field),
        scene=scene,
        models=tuple(models),
        lights=tuple(lights),
        frames=_renamed(
            ctx,
            el,
            {m.name for m in models},
            (_frame(ctx, f) for f in el.findall("frame")),
            "frame",
        ),
        plugins=tuple(_plugin(ctx, p) for p in el.findall("plugin")),
        location=ctx.where(el),
    )


# --- entry points --------------------------------------------------------------------------------


def _parse_root(
    root: etree._Element,
    source: str,
    base_dir: Path | None,
    model_path: ModelPath,
    include_stack: tuple[Path, ...] = (),
) -> E.SDFRoot:
    if root.tag != "sdf":
        raise SDFError(f"{source}:{root.sourceline}: root element is <{root.tag}>, expected <sdf>")
    version_text = root.get("version", "")
    try:
        major, _, minor = version_text.partition(".")
        version = (int(major), int(minor))
    except ValueError:
        raise SDFError(
            f"{source}:{root.sourceline}: <sdf> needs a version attribute such as "
            f'version="1.6", got {version_text!r}'
        ) from None
    if not (1, 3) <= version <= PARSER_VERSION:
        raise SDFError(
            f"{source}:{root.sourceline}: SDF version {version_text} is not supported "
            f"(1.3 to {PARSER_VERSION[0]}.{PARSER_VERSION[1]})"
        )
    ctx = _Context(version, source, base_dir, model_path, include_stack)
    ctx.check_children(root, "sdf")
    if root.find("actor") is not None:
        ctx.warn(root.find("actor"), "actors are not simulated; ignored")
    worlds = tuple(_world(ctx, w) for w in root.findall("world"))
    models = tuple(_model(ctx, m) for m in root.findall("model"))
    lights = tuple(_light(ctx, li) for li in root.findall("light"))
    return E.SDFRoot(version_text, worlds, models, lights)


def _parse_bytes(data: bytes, source: str) -> etree._Element:
    parser = etree.XMLParser(
        remove_comments=False, resolve_entities=False, no_network=True, huge_tree=False
    )
    try:
        return etree.fromstring(data, parser)
    except etree.XMLSyntaxError as exc:
        line, col = exc.position
        raise SDFError(f"{source}:{line}:{col}: malformed XML: {exc.msg}") from None


def _parse_file(
    path: Path, model_path: ModelPath, include_stack: tuple[Path, ...] = ()
) -> E.SDFRoot:
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise SDFError(f"{path}: cannot read file: {exc.strerror}") from None
    root = _parse_bytes(data, str(path))
    return _parse_root(root, str(path), path.parent, model_path, include_stack)


def _as_model_path(model_path: Iterable[Source] | ModelPath) -> ModelPath:
    return model_path if isinstance(model_path, ModelPath) else ModelPath(model_path)


def _checked(root: E.SDFRoot, validate: bool) -> E.SDFRoot:
    """``root``, after raising the first problem `frames.validate` finds (when asked)."""
    if validate:
        problems = validate_frames(root)
        if problems:
            more = len(problems) - 1
            suffix = f" (and {more} more problem{'s' * (more > 1)}: revolve check lists them)"
            raise SDFError(problems[0] + (suffix if more else ""))
    return root


def parse_string(
    text: str | bytes,
    *,
    model_path: Iterable[Source] | ModelPath = (),
    base_dir: Source | None = None,
    source: str = "<string>",
    validate: bool = True,
) -> E.SDFRoot:
    """Parse SDF text. Relative URIs resolve against ``base_dir``. ``validate=False`` skips
    the frame and name checks (`pyrevolve.SDF.validate` lists what they find)."""
    data = text.encode() if isinstance(text, str) else text
    root = _parse_bytes(data.strip(), source)
    parsed = _parse_root(
        root, source, Path(base_dir) if base_dir else None, _as_model_path(model_path)
    )
    return _checked(parsed, validate)


def parse_file(
    path: Source, *, model_path: Iterable[Source] | ModelPath = (), validate: bool = True
) -> E.SDFRoot:
    """Parse an SDF file (a ``.sdf``/``.world`` file, or a model folder with model.config)."""
    p = Path(path)
    if p.is_dir():
        p = best_model_file(p)
    if not p.exists():
        raise SDFError(f"{p}: no such file")
    return _checked(_parse_file(p, _as_model_path(model_path)), validate)


def parse(
    source: Source | bytes,
    *,
    model_path: Iterable[Source] | ModelPath = (),
    validate: bool = True,
) -> E.SDFRoot:
    """Parse SDF given as text (anything starting with ``<``), a file path, or ``model://NAME``."""
    if isinstance(source, bytes):
        return parse_string(source, model_path=model_path, validate=validate)
    text = os.fspath(source)
    if text.lstrip().startswith("<"):
        return parse_string(text, model_path=model_path, validate=validate)
    if text.startswith("model://"):
        mp = _as_model_path(model_path)
        return parse_file(mp.resolve(text), model_path=mp, validate=validate)
    return parse_file(text, model_path=model_path, validate=validate)


def _describe(source: Source | bytes) -> str:
    """How a message names what was parsed: the path or URI, or "SDF text"."""
    if isinstance(source, bytes) or os.fspath(source).lstrip().startswith("<"):
        return "SDF text"
    return os.fspath(source)


def load_model(source: Source | bytes, *, model_path: Iterable[Source] | ModelPath = ()) -> E.Model:
    """The single model in SDF text, a file, or ``model://NAME``."""
    root = parse(source, model_path=model_path)
    if len(root.models) != 1:
        found = len(root.models)
        raise SDFError(f"{_describe(source)}: expected exactly one <model>, found {found}")
    return root.models[0]


def load_world(source: Source | bytes, *, model_path: Iterable[Source] | ModelPath = ()) -> E.World:
    """The world in an SDF world file (or text)."""
    root = parse(source, model_path=model_path)
    if len(root.worlds) != 1:
        found = len(root.worlds)
        raise SDFError(f"{_describe(source)}: expected exactly one <world>, found {found}")
    return root.worlds[0]
