"""Mesh loading: corpus meshes come out in metres where Gazebo puts them; Collada details."""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from pyrevolve.errors import SDFError
from pyrevolve.simulation.meshes import (
    MeshData,
    clear_mesh_cache,
    load_mesh,
    submesh_names,
)

# --------------------------------------------------------------------------- helpers


def _sdf(corpus: Path, model: str) -> ET.Element:
    """The <model> element of a corpus model."""
    model_el = ET.parse(corpus / model / "model.sdf").getroot().find("model")
    assert model_el is not None
    return model_el


def _floats(text: str | None) -> list[float]:
    assert text is not None
    return [float(x) for x in text.split()]


def _collision_box(root: ET.Element, name: str) -> list[float]:
    for coll in root.iter("collision"):
        if coll.get("name") == name:
            return _floats(coll.findtext("geometry/box/size"))
    raise AssertionError(f"no collision box {name}")


def _collision_pose(root: ET.Element, name: str) -> list[float]:
    for coll in root.iter("collision"):
        if coll.get("name") == name:
            return _floats(coll.findtext("pose") or "0 0 0 0 0 0")
    raise AssertionError(f"no collision {name}")


def _box_triangles(lo: tuple[float, float, float], hi: tuple[float, float, float]):
    """8 corners and 12 outward-wound triangles of an axis-aligned box."""
    x0, y0, z0 = lo
    x1, y1, z1 = hi
    v = [
        (x0, y0, z0),
        (x1, y0, z0),
        (x1, y1, z0),
        (x0, y1, z0),
        (x0, y0, z1),
        (x1, y0, z1),
        (x1, y1, z1),
        (x0, y1, z1),
    ]
    f = [
        (0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4),
        (1, 2, 6), (1, 6, 5), (2, 3, 7), (2, 7, 6), (3, 0, 4), (3, 4, 7),
    ]  # fmt: skip
    return v, f


def _geometry_xml(gid: str, verts, faces, name: str | None = None) -> str:
    flat = " ".join(f"{c:g}" for p in verts for c in p)
    idx = " ".join(str(i) for tri in faces for i in tri)
    name_attr = f' name="{name}"' if name else ""
    return f"""
    <geometry id="{gid}"{name_attr}><mesh>
      <source id="{gid}-pos">
        <float_array id="{gid}-arr" count="{3 * len(verts)}">{flat}</float_array>
        <technique_common><accessor source="#{gid}-arr" count="{len(verts)}" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/>
          <param name="Z" type="float"/>
        </accessor></technique_common>
      </source>
      <vertices id="{gid}-vtx"><input semantic="POSITION" source="#{gid}-pos"/></vertices>
      <triangles count="{len(faces)}">
        <input semantic="VERTEX" source="#{gid}-vtx" offset="0"/><p>{idx}</p>
      </triangles>
    </mesh></geometry>"""


def _dae(geometries: str, nodes: str, *, unit: float = 1.0, up: str = "Z_UP", library_nodes=""):
    return f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="u" meter="{unit}"/><up_axis>{up}</up_axis></asset>
  <library_geometries>{geometries}</library_geometries>
  {library_nodes}
  <library_visual_scenes><visual_scene id="Scene">{nodes}</visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#Scene"/></scene>
</COLLADA>
"""


def _write_box_dae(path: Path, size, *, unit=1.0, up="Z_UP", translate=(0, 0, 0)) -> Path:
    v, f = _box_triangles((0, 0, 0), tuple(size))
    node = (
        f'<node id="n" name="box"><translate>{" ".join(map(str, translate))}</translate>'
        '<instance_geometry url="#g"/></node>'
    )
    path.write_text(_dae(_geometry_xml("g", v, f), node, unit=unit, up=up))
    return path


@pytest.fixture(autouse=True)
def _fresh_cache():
    clear_mesh_cache()
    yield
    clear_mesh_cache()


# --------------------------------------------------------------------------- corpus


def test_pioneer3at_wheel_matches_sdf_cylinder(corpus: Path):
    root = _sdf(corpus, "pioneer3at")
    cylinder = next(root.iter("cylinder"))  # every wheel collision is the same cylinder
    radius = float(cylinder.findtext("radius") or "nan")
    length = float(cylinder.findtext("length") or "nan")
    mesh = load_mesh(corpus / "pioneer3at/meshes/wheel.dae")
    ext = mesh.extents
    # wheel axis is the mesh z axis (the SDF link rolls it by 90 deg onto y)
    assert ext[0] == pytest.approx(2 * radius, abs=0.005)
    assert ext[1] == pytest.approx(2 * radius, abs=0.005)
    assert length <= ext[2] <= 1.4 * length  # tyre plus hub
    assert np.abs(mesh.bounds.mean(axis=0)).max() < 0.005  # centred on the axle


def test_pioneer3at_chassis_near_collision_box(corpus: Path):
    box = _collision_box(_sdf(corpus, "pioneer3at"), "collision")
    ext = load_mesh(corpus / "pioneer3at/meshes/chassis.dae").extents
    assert ext[0] == pytest.approx(box[0], rel=0.05)
    assert ext[2] == pytest.approx(box[2], rel=0.1)
    assert box[1] <= ext[1] <= 1.35 * box[1]  # the visual has side panels over the box


def test_pioneer2dx_chassis_near_collision_box(corpus: Path):
    box = _collision_box(_sdf(corpus, "pioneer2dx"), "collision")
    mesh = load_mesh(corpus / "pioneer2dx/meshes/chassis.dae")
    ext = mesh.extents
    for i in range(3):
        assert box[i] <= ext[i] <= 1.4 * box[i]
    assert np.abs(mesh.bounds.mean(axis=0)[:2]).max() < 0.01


def test_quadrotor_rests_on_ground(corpus: Path):
    link_z = _floats(_sdf(corpus, "quadrotor").findtext("link/pose"))[2]
    mesh = load_mesh(corpus / "quadrotor/meshes/quadrotor_base.dae")
    assert mesh.bounds[0, 2] == pytest.approx(-link_z, abs=0.002)  # bottom at z=0 in Gazebo
    ext = mesh.extents
    assert ext[0] == pytest.approx(ext[1], rel=1e-3)
    assert 0.5 < ext[0] < 1.0 and 0.1 < ext[2] < 0.3


def test_cafe_table_inches_become_metres(corpus: Path):
    root = _sdf(corpus, "cafe_table")
    top = _collision_box(root, "surface")
    top_z = _collision_pose(root, "surface")[2] + top[2] / 2
    mesh = load_mesh(corpus / "cafe_table/meshes/cafe_table.dae")  # unit = 0.0254 m
    assert mesh.extents[0] == pytest.approx(top[0], abs=0.01)
    assert mesh.extents[1] == pytest.approx(top[1], abs=0.01)
    assert mesh.bounds[1, 2] == pytest.approx(top_z, abs=0.005)  # ~0.775 m
    assert mesh.bounds[0, 2] == pytest.approx(0.0, abs=1e-6)


def test_cinder_block_matches_collision_boxes(corpus: Path):
    root = _sdf(corpus, "cinder_block")
    left = _collision_box(root, "left")
    side_y = _collision_pose(root, "left")[1]
    mesh = load_mesh(corpus / "cinder_block/meshes/cinder_block.dae")
    expected = [left[0], 2 * abs(side_y) + left[1], left[2]]  # about 0.435 x 0.203 x 0.203
    assert mesh.extents == pytest.approx(expected, abs=0.002)
    assert mesh.bounds[0, 2] == pytest.approx(0.0, abs=1e-6)


def test_arm_stl_in_millimetres_with_sdf_scale(corpus: Path):
    root = _sdf(corpus, "demo_joint_damping")
    link = next(lk for lk in root.iter("link") if lk.get("name") == "link_over_damping")
    scale = _floats(link.findtext("visual/geometry/mesh/scale"))
    visual_z = _floats(link.findtext("visual/pose"))[2]
    inertial_z = _floats(link.findtext("inertial/pose"))[2]
    raw = load_mesh(corpus / "demo_joint_damping/meshes/arm.stl")
    mesh = load_mesh(corpus / "demo_joint_damping/meshes/arm.stl", scale=scale)
    assert raw.extents == pytest.approx([60.0, 60.0, 260.0], rel=1e-6)  # STL has no unit
    assert mesh.extents == pytest.approx([0.06, 0.06, 0.26], rel=1e-6)
    # the mesh's middle sits at the link's centre of mass once the visual pose is applied
    assert mesh.bounds[:, 2].mean() + visual_z == pytest.approx(inertial_z, abs=0.015)


@pytest.mark.parametrize(
    "rel",
    [
        "pioneer2dx/meshes/chassis.dae",
        "pioneer3at/meshes/chassis.dae",
        "pioneer3at/meshes/wheel.dae",
        "quadrotor/meshes/quadrotor_base.dae",
        "cafe_table/meshes/cafe_table.dae",
        "cinder_block/meshes/cinder_block.dae",
        "demo_joint_damping/meshes/arm.stl",
    ],
)
def test_corpus_mesh_arrays_are_well_formed(corpus: Path, rel: str):
    mesh = load_mesh(corpus / rel)
    assert isinstance(mesh, MeshData)
    assert mesh.vertices.dtype == np.float64 and mesh.vertices.shape[1] == 3
    assert mesh.faces.dtype == np.int32 and mesh.faces.shape[1] == 3
    assert len(mesh.faces) > 0
    assert mesh.faces.min() >= 0 and mesh.faces.max() < len(mesh.vertices)
    assert len(np.unique(mesh.faces)) == len(mesh.vertices)  # no unused vertices
    f = mesh.faces
    assert np.all((f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2]))
    assert not mesh.vertices.flags.writeable  # cached data is shared: read-only


def test_corpus_submesh_by_node_name(corpus: Path):
    path = corpus / "pioneer2dx/meshes/chassis.dae"
    names = submesh_names(path)
    assert {"chassis", "chassis_top", "sonarbank"} <= set(names)
    whole = load_mesh(path)
    part = load_mesh(path, submesh="chassis_top")
    assert 0 < len(part.faces) < len(whole.faces)
    assert np.all(part.bounds[0] >= whole.bounds[0] - 1e-9)
    assert np.all(part.bounds[1] <= whole.bounds[1] + 1e-9)


# --------------------------------------------------------------------------- Collada rules


def test_trimesh_collada_ignores_unit_and_up_axis(tmp_path: Path):
    """The facts this module relies on: trimesh keeps file units and axes untouched."""
    trimesh = pytest.importorskip("trimesh")
    path = _write_box_dae(tmp_path / "y.dae", (1, 5, 2), unit=0.01, up="Y_UP")
    scene = trimesh.load(str(path))
    assert scene.extents == pytest.approx([1, 5, 2])
    assert "0.01" in str(scene.units)


def test_y_up_left_as_is_like_gazebo(tmp_path: Path):
    path = _write_box_dae(tmp_path / "y.dae", (0.1, 0.5, 0.2), up="Y_UP")
    assert load_mesh(path).extents == pytest.approx([0.1, 0.5, 0.2])


def test_y_up_converted_to_z_up_on_request(tmp_path: Path):
    path = _write_box_dae(tmp_path / "y.dae", (0.1, 0.5, 0.2), up="Y_UP")
    mesh = load_mesh(path, convert_up_axis=True)
    assert mesh.extents == pytest.approx([0.1, 0.2, 0.5])  # file's Y (up) is now Z
    assert mesh.bounds[0, 2] == pytest.approx(0.0)  # +Y went to +Z, not -Z
    assert mesh.bounds[1, 1] == pytest.approx(0.0)  # +Z (towards viewer) went to -Y
    z_up = _write_box_dae(tmp_path / "z.dae", (0.1, 0.5, 0.2), up="Z_UP")
    assert load_mesh(z_up, convert_up_axis=True).extents == pytest.approx([0.1, 0.5, 0.2])


def test_unit_scales_vertices_and_node_translations(tmp_path: Path):
    path = _write_box_dae(tmp_path / "cm.dae", (10, 20, 30), unit=0.01, translate=(100, 0, 0))
    mesh = load_mesh(path)
    assert mesh.extents == pytest.approx([0.1, 0.2, 0.3])
    assert mesh.bounds[0] == pytest.approx([1.0, 0.0, 0.0])


def test_scale_applied_after_everything(tmp_path: Path):
    path = _write_box_dae(tmp_path / "cm.dae", (10, 20, 30), unit=0.01)
    assert load_mesh(path, scale=(2, 2, 2)).extents == pytest.approx([0.2, 0.4, 0.6])
    assert load_mesh(path, scale=(1, 2, 3)).extents == pytest.approx([0.1, 0.4, 0.9])
    assert load_mesh(path).extents == pytest.approx([0.1, 0.2, 0.3])  # cache not scaled


def _signed_volume(mesh: MeshData) -> float:
    v = mesh.vertices[mesh.faces]
    return float(np.einsum("ij,ij->i", v[:, 0], np.cross(v[:, 1], v[:, 2])).sum() / 6.0)


def test_mirroring_scale_keeps_faces_outward(tmp_path: Path):
    path = _write_box_dae(tmp_path / "b.dae", (1, 2, 3))
    assert _signed_volume(load_mesh(path)) == pytest.approx(6.0)
    assert _signed_volume(load_mesh(path, scale=(-1, 1, 1))) == pytest.approx(6.0)


def test_bad_scale_rejected(tmp_path: Path):
    path = _write_box_dae(tmp_path / "b.dae", (1, 1, 1))
    with pytest.raises(SDFError, match="scale"):
        load_mesh(path, scale=(1, 0, 1))


def test_nested_nodes_matrices_and_instance_node(tmp_path: Path):
    v, f = _box_triangles((0, 0, 0), (1, 2, 3))
    # parent: translate +10 x; child: rotate 90 deg about z (x->y, y->-x)
    rot = "0 -1 0 0  1 0 0 0  0 0 1 0  0 0 0 1"
    lib = (
        '<library_nodes><node id="lib" name="shared"><translate>0 0 5</translate>'
        '<instance_geometry url="#g"/></node></library_nodes>'
    )
    nodes = (
        '<node id="p" name="parent"><translate>10 0 0</translate>'
        f'<node id="c" name="child"><matrix>{rot}</matrix><instance_geometry url="#g"/></node>'
        "</node>"
        '<node id="i" name="holder"><translate>0 100 0</translate>'
        '<instance_node url="#lib"/></node>'
    )
    path = tmp_path / "nested.dae"
    path.write_text(_dae(_geometry_xml("g", v, f, name="boxgeom"), nodes, library_nodes=lib))

    child = load_mesh(path, submesh="child")
    assert child.bounds == pytest.approx(np.array([[8.0, 0.0, 0.0], [10.0, 1.0, 3.0]]))
    shared = load_mesh(path, submesh="shared")  # named after the instanced library node
    assert shared.bounds == pytest.approx(np.array([[0.0, 100.0, 5.0], [1.0, 102.0, 8.0]]))
    assert set(submesh_names(path)) == {"child", "shared", "boxgeom", "g"}
    assert len(load_mesh(path).faces) == 24
    # a geometry name/id selects every instance of it
    assert len(load_mesh(path, submesh="boxgeom").faces) == 24


def test_submesh_selection_center_and_errors(tmp_path: Path):
    va, fa = _box_triangles((0, 0, 0), (1, 1, 1))
    vb, fb = _box_triangles((0, 0, 0), (2, 2, 2))
    geoms = _geometry_xml("ga", va, fa) + _geometry_xml("gb", vb, fb)
    nodes = (
        '<node id="a" name="left"><translate>-5 0 0</translate>'
        '<instance_geometry url="#ga"/></node>'
        '<node id="b" name="right"><translate>5 0 0</translate>'
        '<instance_geometry url="#gb"/></node>'
    )
    path = tmp_path / "two.dae"
    path.write_text(_dae(geoms, nodes, unit=0.5))

    left = load_mesh(path, submesh="left")
    assert left.bounds == pytest.approx(np.array([[-2.5, 0, 0], [-2.0, 0.5, 0.5]]))
    right = load_mesh(path, submesh="right", center=True)
    assert right.bounds == pytest.approx(np.array([[-0.5] * 3, [0.5] * 3]))
    assert load_mesh(path, submesh="right", center=True, scale=(2, 2, 2)).bounds == (
        pytest.approx(np.array([[-1.0] * 3, [1.0] * 3]))
    )
    with pytest.raises(SDFError, match=r"no submesh named 'middle'.*'left', 'right'") as err:
        load_mesh(path, submesh="middle")
    assert str(path) in str(err.value)


def test_degenerate_faces_dropped_nothing_merged(tmp_path: Path):
    v, f = _box_triangles((0, 0, 0), (1, 1, 1))
    v = [*v, (0.0, 0.0, 0.0), (0.5, 0.0, 0.0), (2.0, 0.0, 0.0)]  # a duplicate and a line
    f = [*f, (0, 0, 1), (8, 9, 10), (0, 1, 8)]  # repeated index, collinear, zero area
    path = tmp_path / "degen.dae"
    path.write_text(
        _dae(_geometry_xml("g", v, f), '<node name="n"><instance_geometry url="#g"/></node>')
    )
    mesh = load_mesh(path)
    assert len(mesh.faces) == 12
    assert len(mesh.vertices) == 8  # the unused extra vertices are gone, none merged
    assert mesh.extents == pytest.approx([1, 1, 1])


def test_polylist_is_triangulated(tmp_path: Path):
    quad = """<geometry id="q"><mesh>
      <source id="q-pos"><float_array id="q-arr" count="12">0 0 0 1 0 0 1 1 0 0 1 0</float_array>
        <technique_common><accessor source="#q-arr" count="4" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/>
          <param name="Z" type="float"/></accessor></technique_common></source>
      <vertices id="q-vtx"><input semantic="POSITION" source="#q-pos"/></vertices>
      <polylist count="1"><input semantic="VERTEX" source="#q-vtx" offset="0"/>
        <vcount>4</vcount><p>0 1 2 3</p></polylist>
    </mesh></geometry>"""
    path = tmp_path / "quad.dae"
    path.write_text(_dae(quad, '<node name="n"><instance_geometry url="#q"/></node>'))
    mesh = load_mesh(path)
    assert len(mesh.faces) == 2 and mesh.extents == pytest.approx([1, 1, 0])


# --------------------------------------------------------------------------- other formats


def test_obj_objects_are_submeshes(tmp_path: Path):
    path = tmp_path / "two.obj"
    path.write_text(
        "o first\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
        "o second\nv 0 0 5\nv 2 0 5\nv 0 2 5\nf 4 5 6\n"
    )
    whole = load_mesh(path)
    assert len(whole.faces) == 2
    names = submesh_names(path)
    assert len(names) >= 2
    picked = [load_mesh(path, submesh=n) for n in names]
    assert sorted(len(p.faces) for p in picked)[:2] == [1, 1]


def test_stl_written_by_trimesh(tmp_path: Path):
    trimesh = pytest.importorskip("trimesh")
    path = tmp_path / "box.stl"
    trimesh.creation.box(extents=(0.1, 0.2, 0.3)).export(path)
    mesh = load_mesh(path)
    assert mesh.extents == pytest.approx([0.1, 0.2, 0.3])
    assert len(mesh.faces) == 12
    with pytest.raises(SDFError, match=r"available: none"):
        load_mesh(path, submesh="anything")


# --------------------------------------------------------------------------- errors, cache


def test_missing_file_is_file_not_found_and_sdf_error(tmp_path: Path):
    missing = tmp_path / "nope.dae"
    with pytest.raises(FileNotFoundError) as err:
        load_mesh(missing)
    assert isinstance(err.value, SDFError)
    assert str(missing) in str(err.value)


@pytest.mark.parametrize("name", ["broken.dae", "broken.stl", "broken.obj"])
def test_unreadable_file_is_sdf_error(tmp_path: Path, name: str):
    path = tmp_path / name
    path.write_bytes(b"\x00\x01 this is not a mesh <COLLADA")
    with pytest.raises(SDFError) as err:
        load_mesh(path)
    assert str(path) in str(err.value)


def test_directory_is_sdf_error(tmp_path: Path):
    with pytest.raises(SDFError, match="not a file"):
        load_mesh(tmp_path)


def test_cache_keyed_on_mtime(tmp_path: Path):
    path = _write_box_dae(tmp_path / "c.dae", (1, 1, 1))
    first = load_mesh(path)
    assert load_mesh(path) is first
    assert load_mesh(str(path)) is first  # str and Path resolve to one key
    assert load_mesh(path, center=True) is not first
    _write_box_dae(path, (3, 1, 1))
    stat = path.stat()
    os.utime(path, ns=(stat.st_atime_ns, stat.st_mtime_ns + 10_000_000))
    assert load_mesh(path).extents == pytest.approx([3, 1, 1])
