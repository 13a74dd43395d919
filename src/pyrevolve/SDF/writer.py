"""Write the object model back to SDF XML, so that ``parse_string(write(x))`` gives ``x`` again.

The writer emits SDF 1.7 (the version whose defaults the dataclasses use) unless the content
needs a newer one: 1.8 for capsules, ellipsoids and light intensities, 1.11 for cones and
automatic inertia (sdformat.org/spec). Fields equal to their dataclass default are left
out to keep the output readable, with one exception: every joint axis gets its full
``<limit>`` and ``<dynamics>``, because the limit defaults changed in SDF 1.10. Floats are
written with ``repr`` so they read back bit for bit (``1e+16``, ``inf``). Nested models and
resolved ``<include>``s are written inline; plugins and sensors are inserted from their stored
XML.
"""

from __future__ import annotations

import math
import os
from collections.abc import Iterable, Iterator
from pathlib import Path

from lxml import etree

from ..errors import SDFError
from . import elements as E
from .math import Vector3
from .parser import _Context  # the parser's own pose reading, to compare stored sensor XML
from .resolver import ModelPath

__all__ = ["required_version", "to_xml", "write"]

Writable = E.SDFRoot | E.World | E.Model | E.Light

BASE_VERSION = "1.7"


# --- text formatting ---------------------------------------------------------------------------


def _num(value: float) -> str:
    """A float as text that parses back to the identical float."""
    x = float(value)
    if math.isnan(x):
        raise SDFError("cannot write NaN to SDF")
    return repr(x)


def _nums(values: Iterable[float]) -> str:
    return " ".join(_num(v) for v in values)


def _flag(value: bool) -> str:
    return "true" if value else "false"


def _sub(parent: etree._Element, tag: str, text: str | None = None, **attrs: str) -> etree._Element:
    el = etree.SubElement(parent, tag, {k: v for k, v in attrs.items() if v})
    if text is not None:
        el.text = text
    return el


def _changed(
    parent: etree._Element, obj: object, default: object, fields: Iterable[tuple[str, str]]
) -> None:
    """Write ``<tag>`` for each (attribute, tag) of ``obj`` that differs from ``default``."""
    for attr, tag in fields:
        value = getattr(obj, attr)
        if value == getattr(default, attr):
            continue
        if isinstance(value, bool):
            _sub(parent, tag, _flag(value))
        elif isinstance(value, int):
            _sub(parent, tag, str(value))
        elif isinstance(value, float):
            _sub(parent, tag, _num(value))
        elif isinstance(value, str):
            _sub(parent, tag, value)
        else:  # vectors and colours
            _sub(parent, tag, _nums(value))


# --- version -----------------------------------------------------------------------------------


def _all_models(models: Iterable[E.Model]) -> Iterator[E.Model]:
    for model in models:
        yield model
        yield from _all_models(model.models)


def required_version(obj: Writable) -> str:
    """The oldest SDF version (1.7 at least) that can express everything in ``obj``."""
    root = _as_root(obj)
    models = list(_all_models([*root.models, *(m for w in root.worlds for m in w.models)]))
    links = [link for model in models for link in model.links]
    shapes = [part.geometry for link in links for part in (*link.collisions, *link.visuals)]
    lights = [
        *root.lights,
        *(li for w in root.worlds for li in w.lights),
        *(li for link in links for li in link.lights),
    ]
    if any(isinstance(g, E.Cone) for g in shapes) or any(
        link.inertial.auto or link.inertial.density != E.Inertial.density for link in links
    ):
        return "1.11"
    if any(isinstance(g, E.Capsule | E.Ellipsoid) for g in shapes) or any(
        light.intensity != E.Light.intensity for light in lights
    ):
        return "1.8"
    return BASE_VERSION


# --- parts -------------------------------------------------------------------------------------


def _pose(parent: etree._Element, pose: E.FramedPose) -> None:
    if pose == E.FramedPose():
        return
    _sub(parent, "pose", _nums(pose.values), relative_to=pose.relative_to)


def _geometry(parent: etree._Element, geometry: E.Geometry) -> None:
    geom = _sub(parent, "geometry")
    match geometry:
        case E.EmptyGeometry():
            _sub(geom, "empty")
        case E.Box(size=size):
            _sub(_sub(geom, "box"), "size", _nums(size))
        case E.Sphere(radius=radius):
            _sub(_sub(geom, "sphere"), "radius", _num(radius))
        case E.Cylinder() | E.Capsule() | E.Cone():
            shape = _sub(geom, type(geometry).__name__.lower())
            _sub(shape, "radius", _num(geometry.radius))
            _sub(shape, "length", _num(geometry.length))
        case E.Ellipsoid(radii=radii):
            _sub(_sub(geom, "ellipsoid"), "radii", _nums(radii))
        case E.Plane(normal=normal, size=size):
            shape = _sub(geom, "plane")
            _sub(shape, "normal", _nums(normal))
            _sub(shape, "size", _nums(size))
        case E.Mesh():
            shape = _sub(geom, "mesh")
            _sub(shape, "uri", geometry.uri)
            if geometry.submesh is not None or geometry.center:
                sub = _sub(shape, "submesh")
                if geometry.submesh is not None:
                    _sub(sub, "name", geometry.submesh)
                if geometry.center:
                    _sub(sub, "center", "true")
            if geometry.scale != Vector3(1.0, 1.0, 1.0):
                _sub(shape, "scale", _nums(geometry.scale))
        case E.Heightmap():
            shape = _sub(geom, "heightmap")
            if geometry.uri:
                _sub(shape, "uri", geometry.uri)
            _sub(shape, "size", _nums(geometry.size))
            if geometry.pos != Vector3():
                _sub(shape, "pos", _nums(geometry.pos))
        case E.Polyline():
            if not geometry.outlines:
                raise SDFError("cannot write a polyline geometry without outlines")
            for outline in geometry.outlines:
                shape = _sub(geom, "polyline")
                for point in outline:
                    _sub(shape, "point", _nums(point))
                _sub(shape, "height", _num(geometry.height))
        case _:
            raise TypeError(f"cannot write geometry {geometry!r}")


def _surface(parent: etree._Element, surface: E.Surface) -> None:
    default = E.Surface()
    if surface == default:
        return
    surf = _sub(parent, "surface")
    if (surface.mu, surface.mu2, surface.torsional) != (default.mu, default.mu2, default.torsional):
        friction = _sub(surf, "friction")
        if surface.torsional != default.torsional:
            _sub(_sub(friction, "torsional"), "coefficient", _num(surface.torsional))
        if (surface.mu, surface.mu2) != (default.mu, default.mu2):
            _changed(_sub(friction, "ode"), surface, default, [("mu", "mu"), ("mu2", "mu2")])
    bounce_fields = [("restitution", "restitution_coefficient"), ("bounce_threshold", "threshold")]
    if any(getattr(surface, a) != getattr(default, a) for a, _ in bounce_fields):
        _changed(_sub(surf, "bounce"), surface, default, bounce_fields)
    contact_fields = [
        ("collide_without_contact", "collide_without_contact"),
        ("collide_bitmask", "collide_bitmask"),
        ("category_bitmask", "category_bitmask"),
    ]
    ode_fields = [(f, f) for f in ("soft_cfm", "soft_erp", "kp", "kd", "max_vel", "min_depth")]
    if any(getattr(surface, a) != getattr(default, a) for a, _ in (*contact_fields, *ode_fields)):
        contact = _sub(surf, "contact")
        _changed(contact, surface, default, contact_fields)
        if any(getattr(surface, a) != getattr(default, a) for a, _ in ode_fields):
            _changed(_sub(contact, "ode"), surface, default, ode_fields)


def _collision(parent: etree._Element, collision: E.Collision) -> None:
    el = _sub(parent, "collision", name=collision.name)
    _pose(el, collision.pose)
    _changed(
        el,
        collision,
        E.Collision(""),
        [("laser_retro", "laser_retro"), ("max_contacts", "max_contacts")],
    )
    _geometry(el, collision.geometry)
    _surface(el, collision.surface)


def _material(parent: etree._Element, material: E.Material) -> None:
    el = _sub(parent, "material")
    if material.script_name or material.script_uris:
        script = _sub(el, "script")
        for uri in material.script_uris:
            _sub(script, "uri", uri)
        if material.script_name:
            _sub(script, "name", material.script_name)
    _changed(
        el,
        material,
        E.Material(),
        [(f, f) for f in ("lighting", "ambient", "diffuse", "specular", "emissive")],
    )


def _visual(parent: etree._Element, visual: E.Visual) -> None:
    el = _sub(parent, "visual", name=visual.name)
    _pose(el, visual.pose)
    _changed(
        el,
        visual,
        E.Visual(""),
        [("cast_shadows", "cast_shadows"), ("transparency", "transparency")],
    )
    _geometry(el, visual.geometry)
    if visual.material is not None:  # an empty <material/> still differs from none
        _material(el, visual.material)


def _inertial(parent: etree._Element, inertial: E.Inertial) -> None:
    default = E.Inertial()
    if inertial == default:
        return
    el = _sub(parent, "inertial", auto="true" if inertial.auto else "")
    _pose(el, inertial.pose)
    _changed(el, inertial, default, [("mass", "mass"), ("density", "density")])
    if inertial.inertia != default.inertia:
        inertia = _sub(el, "inertia")
        for key in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz"):
            _sub(inertia, key, _num(getattr(inertial.inertia, key)))


def _xml_element(xml: str, what: str, attrs: dict[str, str]) -> etree._Element:
    """Stored XML as an element, with ``attrs`` (the object's own fields) taking precedence."""
    try:
        el = etree.fromstring(xml)
    except etree.XMLSyntaxError as exc:
        raise SDFError(f"{what} holds malformed XML: {exc.msg}") from None
    for key, value in attrs.items():
        if el.get(key, "") != value:
            el.set(key, value)
    return el


def _stored_pose(el: etree._Element) -> E.FramedPose:
    """The pose the parser will read from an element's ``<pose>`` child."""
    ctx = _Context((1, 7), "<stored xml>", None, ModelPath(use_env=False))
    return ctx.pose(el)


def _sensor(parent: etree._Element, sensor: E.Sensor) -> None:
    if not sensor.xml:
        el = _sub(parent, "sensor", name=sensor.name, type=sensor.type)
        _pose(el, sensor.pose)
        return
    el = _xml_element(
        sensor.xml, f"sensor '{sensor.name}'", {"name": sensor.name, "type": sensor.type}
    )
    if _stored_pose(el) != sensor.pose:  # the object was changed after parsing: it wins
        for old in el.findall("pose"):
            el.remove(old)
        _pose(el, sensor.pose)
        pose = el.find("pose")
        if pose is not None:
            el.remove(pose)
            el.insert(0, pose)
    parent.append(el)


def _plugin(parent: etree._Element, plugin: E.Plugin) -> None:
    if not plugin.xml:
        _sub(parent, "plugin", name=plugin.name, filename=plugin.filename)
        return
    parent.append(
        _xml_element(
            plugin.xml,
            f"plugin '{plugin.name}'",
            {"name": plugin.name, "filename": plugin.filename},
        )
    )


def _light(parent: etree._Element, light: E.Light) -> None:
    default = E.Light("")
    el = _sub(parent, "light", name=light.name, type=light.type)
    _pose(el, light.pose)
    _changed(
        el,
        light,
        default,
        [
            ("cast_shadows", "cast_shadows"),
            ("diffuse", "diffuse"),
            ("specular", "specular"),
            ("direction", "direction"),
            ("intensity", "intensity"),
        ],
    )
    attenuation = [
        ("attenuation_range", "range"),
        ("attenuation_constant", "constant"),
        ("attenuation_linear", "linear"),
        ("attenuation_quadratic", "quadratic"),
    ]
    if any(getattr(light, a) != getattr(default, a) for a, _ in attenuation):
        att = _sub(el, "attenuation")
        for attr, tag in attenuation:
            _sub(att, tag, _num(getattr(light, attr)))
    spot = [
        ("spot_inner_angle", "inner_angle"),
        ("spot_outer_angle", "outer_angle"),
        ("spot_falloff", "falloff"),
    ]
    if any(getattr(light, a) != getattr(default, a) for a, _ in spot):
        spot_el = _sub(el, "spot")
        for attr, tag in spot:
            _sub(spot_el, tag, _num(getattr(light, attr)))


def _link(parent: etree._Element, link: E.Link) -> None:
    default = E.Link("")
    el = _sub(parent, "link", name=link.name)
    _pose(el, link.pose)
    _changed(
        el,
        link,
        default,
        [(f, f) for f in ("gravity", "kinematic", "self_collide", "must_be_base_link")],
    )
    if (link.velocity_decay_linear, link.velocity_decay_angular) != (0.0, 0.0):
        decay = _sub(el, "velocity_decay")
        _sub(decay, "linear", _num(link.velocity_decay_linear))
        _sub(decay, "angular", _num(link.velocity_decay_angular))
    _inertial(el, link.inertial)
    for collision in link.collisions:
        _collision(el, collision)
    for visual in link.visuals:
        _visual(el, visual)
    for sensor in link.sensors:
        _sensor(el, sensor)
    for light in link.lights:
        _light(el, light)


def _axis(parent: etree._Element, tag: str, axis: E.JointAxis) -> None:
    el = _sub(parent, tag)
    if axis.initial_position != 0.0:
        _sub(el, "initial_position", _num(axis.initial_position))
    _sub(el, "xyz", _nums(axis.xyz), expressed_in=axis.expressed_in)
    # Always explicit: the limit defaults differ between SDF versions (±1e16 vs ±inf).
    limit = _sub(el, "limit")
    for key in ("lower", "upper", "effort", "velocity"):
        _sub(limit, key, _num(getattr(axis, key)))
    dynamics = _sub(el, "dynamics")
    for key in ("damping", "friction", "spring_reference", "spring_stiffness"):
        _sub(dynamics, key, _num(getattr(axis, key)))


def _joint(parent: etree._Element, joint: E.Joint) -> None:
    el = _sub(parent, "joint", name=joint.name, type=joint.type)
    _sub(el, "parent", joint.parent)
    _sub(el, "child", joint.child)
    _pose(el, joint.pose)
    _changed(
        el,
        joint,
        E.Joint("", "", "", ""),
        [
            ("thread_pitch", "thread_pitch"),
            ("gearbox_ratio", "gearbox_ratio"),
            ("gearbox_reference_body", "gearbox_reference_body"),
        ],
    )
    if joint.axis is not None:
        _axis(el, "axis", joint.axis)
    if joint.axis2 is not None:
        _axis(el, "axis2", joint.axis2)
    for sensor in joint.sensors:
        _sensor(el, sensor)


def _frame(parent: etree._Element, frame: E.Frame) -> None:
    el = _sub(parent, "frame", name=frame.name, attached_to=frame.attached_to)
    _pose(el, frame.pose)


def _model(parent: etree._Element, model: E.Model) -> None:
    el = _sub(parent, "model", name=model.name, canonical_link=model.canonical_link)
    _changed(
        el,
        model,
        E.Model(""),
        [(f, f) for f in ("static", "self_collide", "allow_auto_disable", "enable_wind")],
    )
    _pose(el, model.pose)
    for frame in model.frames:
        _frame(el, frame)
    for link in model.links:
        _link(el, link)
    for joint in model.joints:
        _joint(el, joint)
    for nested in model.models:  # nested models and resolved includes, inline
        _model(el, nested)
    for plugin in model.plugins:
        _plugin(el, plugin)


def _physics(parent: etree._Element, physics: E.Physics) -> None:
    default = E.Physics()
    if physics == default:
        return
    el = etree.SubElement(parent, "physics", name=physics.name, type=physics.type)  # even if ""
    _changed(
        el,
        physics,
        default,
        [
            (f, f)
            for f in ("max_step_size", "real_time_factor", "real_time_update_rate", "max_contacts")
        ],
    )


def _world(parent: etree._Element, world: E.World) -> None:
    default = E.World()
    el = etree.SubElement(parent, "world", name=world.name)
    # gravity and magnetic_field live under <world> from SDF 1.6 on; gravity always, for clarity
    _sub(el, "gravity", _nums(world.gravity))
    _changed(el, world, default, [("magnetic_field", "magnetic_field")])
    _physics(el, world.physics)
    if world.scene != default.scene:
        _changed(
            _sub(el, "scene"),
            world.scene,
            default.scene,
            [(f, f) for f in ("ambient", "background", "shadows", "grid")],
        )
    for light in world.lights:
        _light(el, light)
    for frame in world.frames:
        _frame(el, frame)
    for model in world.models:
        _model(el, model)
    for plugin in world.plugins:
        _plugin(el, plugin)


# --- entry points --------------------------------------------------------------------------------


def _as_root(obj: Writable) -> E.SDFRoot:
    if isinstance(obj, E.SDFRoot):
        return obj
    if isinstance(obj, E.World):
        return E.SDFRoot(worlds=(obj,))
    if isinstance(obj, E.Model):
        return E.SDFRoot(models=(obj,))
    if isinstance(obj, E.Light):
        return E.SDFRoot(lights=(obj,))
    raise TypeError(f"cannot write {type(obj).__name__} as SDF (SDFRoot, World, Model or Light)")


def _check_writable(root: E.SDFRoot, version: str) -> None:
    """Refuse what an SDF 1.4–1.6 file may hold but the version written cannot express."""
    for model in _all_models([*root.models, *(m for w in root.worlds for m in w.models)]):
        if "::" in model.name and version != BASE_VERSION:
            raise SDFError(
                f"cannot write model '{model.name}' as SDF {version}: "
                "names may not contain '::' from SDF 1.8 on"
            )
        if not model.static and not model.links and not model.models:
            raise SDFError(
                f"cannot write model '{model.name}' as SDF {version}: "
                "a non-static model needs at least one link"
            )
        for joint in model.joints:
            if joint.child == "world":
                raise SDFError(
                    f"cannot write joint '{joint.name}' of model '{model.name}' "
                    f"as SDF {version}: its child may not be 'world'"
                )


def to_xml(obj: Writable) -> etree._Element:
    """The ``<sdf>`` element for ``obj``; a world, model or light is wrapped in one."""
    root = _as_root(obj)
    version = required_version(root)
    _check_writable(root, version)
    sdf = etree.Element("sdf", version=version)
    for world in root.worlds:
        _world(sdf, world)
    for model in root.models:
        _model(sdf, model)
    for light in root.lights:
        _light(sdf, light)
    return sdf


def write(obj: Writable, path: str | os.PathLike[str] | None = None) -> str:
    """Pretty-printed SDF text for ``obj`` (with an XML declaration), also saved to ``path``."""
    tree = to_xml(obj)
    etree.indent(tree, space="  ")
    text = etree.tostring(tree, encoding="unicode", pretty_print=True)
    text = '<?xml version="1.0" encoding="UTF-8"?>\n' + text
    if path is not None:
        Path(path).write_text(text, encoding="utf-8")
    return text
