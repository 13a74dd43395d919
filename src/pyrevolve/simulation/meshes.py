"""Load triangle meshes (Collada, STL, OBJ, ...) in metres, placed the way Gazebo places them.

Gazebo's Collada loader (gazebo-classic ``common/ColladaLoader.cc`` and gz-common) flattens the
scene graph (node matrices, ``<instance_node>``), then scales the whole mesh by
``<asset><unit meter=...>``. It does **not** read ``<up_axis>``: every file is taken as Z-up
(gazebo-classic issue #1305). A sub-mesh is named after the innermost named ``<node>`` that
instances the geometry.

trimesh's own Collada loader applies node matrices but neither the unit (it only records
``scene.units``) nor the up axis, and it drops node names. So Collada files are walked here with
pycollada (which trimesh uses for Collada anyway); every other format goes through trimesh.
"""

from __future__ import annotations

import functools
import math
import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import SDFError
from ..numerics import matmul

__all__ = [
    "MeshData",
    "MeshFileNotFoundError",
    "clear_mesh_cache",
    "load_mesh",
    "submesh_names",
]

# Rotations that take a Collada asset's declared up axis to Z-up (used only on request).
_UP_TO_Z = {
    "Z_UP": np.eye(3),
    # right=+X, up=+Y, in=+Z  ->  (x, y, z) becomes (x, -z, y)
    "Y_UP": np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]),
    # right=-Y, up=+X, in=+Z  ->  (x, y, z) becomes (-y, -z, x)
    "X_UP": np.array([[0.0, -1.0, 0.0], [0.0, 0.0, -1.0], [1.0, 0.0, 0.0]]),
}

# Formats that hold one unnamed mesh (trimesh names it after the file).
_SINGLE_MESH_FORMATS = frozenset({".stl", ".ply", ".off"})

# A face is degenerate when twice its area is below this fraction of the squared bbox diagonal.
_DEGENERATE_REL_AREA = 1e-12


class MeshFileNotFoundError(FileNotFoundError, SDFError):
    """A mesh file that does not exist: catchable as FileNotFoundError or SDFError."""


@dataclass(frozen=True, eq=False)
class MeshData:
    """A triangle mesh in metres: ``vertices`` (N, 3) float64 and ``faces`` (M, 3) int32."""

    vertices: np.ndarray
    faces: np.ndarray

    @property
    def bounds(self) -> np.ndarray:
        """Axis-aligned bounding box as ``[[xmin, ymin, zmin], [xmax, ymax, zmax]]``."""
        return np.stack([self.vertices.min(axis=0), self.vertices.max(axis=0)])

    @property
    def extents(self) -> np.ndarray:
        """Size of the bounding box along x, y, z."""
        lo, hi = self.bounds
        return hi - lo


@dataclass(frozen=True)
class _Piece:
    """One triangle primitive of a file, already in the file's (unit-less) model frame."""

    name: str | None  # Gazebo sub-mesh name (innermost named node), if any
    aliases: tuple[str, ...]  # geometry name/id, also accepted as a sub-mesh name
    vertices: np.ndarray
    faces: np.ndarray


@dataclass(frozen=True)
class _MeshFile:
    pieces: tuple[_Piece, ...]
    unit: float  # metres per file unit
    up_axis: str  # as declared (Collada) or "Z_UP"


def load_mesh(
    path: Path | str,
    *,
    scale: Sequence[float] = (1.0, 1.0, 1.0),
    submesh: str | None = None,
    center: bool = False,
    convert_up_axis: bool = False,
) -> MeshData:
    """Load a mesh file as Gazebo would place it in its visual/collision frame, in metres.

    ``submesh`` keeps only the named sub-mesh (Collada: the ``<node name>``; a geometry's name or
    id is accepted too; other formats: trimesh's node/geometry names); all primitives with that
    name are kept. ``center`` moves the result's bounding-box centre to the origin (SDF
    ``<submesh><center>``). ``scale`` (SDF ``<mesh><scale>``) is applied last.
    ``convert_up_axis=True`` rotates Collada Y_UP/X_UP files to Z-up; Gazebo does not do this,
    so the default keeps Gazebo's placement. Degenerate faces and unused vertices are dropped;
    nothing is merged. Results are cached per (file, mtime, submesh, center, convert_up_axis).

    Raises MeshFileNotFoundError (a FileNotFoundError and SDFError) for a missing file and
    SDFError for an unreadable one, an unknown sub-mesh, or a mesh with no triangles.
    """
    resolved = _resolve(path)
    if len(scale) != 3:
        raise SDFError(f"mesh {resolved}: scale {tuple(scale)} needs 3 values")
    sx, sy, sz = (float(s) for s in scale)
    if not all(math.isfinite(s) and s != 0.0 for s in (sx, sy, sz)):
        raise SDFError(f"mesh {resolved}: scale {tuple(scale)} must be finite and non-zero")
    base = _cached_mesh(
        str(resolved), _mtime(resolved), submesh, bool(center), bool(convert_up_axis)
    )
    if (sx, sy, sz) == (1.0, 1.0, 1.0):
        return base
    vertices = base.vertices * np.array([sx, sy, sz])
    faces = base.faces
    if sx * sy * sz < 0.0:  # a mirror: keep faces wound outwards
        faces = faces[:, ::-1]
    return _frozen(vertices, faces)


def submesh_names(path: Path | str) -> tuple[str, ...]:
    """The names ``load_mesh(path, submesh=...)`` accepts, in file order."""
    resolved = _resolve(path)
    return _names(_cached_file(str(resolved), _mtime(resolved)).pieces)


def clear_mesh_cache() -> None:
    """Forget every cached mesh (files are re-read on the next load)."""
    _cached_mesh.cache_clear()
    _cached_file.cache_clear()


# --------------------------------------------------------------------------- internals


def _resolve(path: Path | str) -> Path:
    p = Path(path).expanduser()
    try:
        resolved = p.resolve(strict=True)
    except FileNotFoundError:
        raise MeshFileNotFoundError(2, "mesh file not found", str(p)) from None
    except OSError as exc:
        raise SDFError(f"cannot read mesh file {p}: {exc.strerror or exc}") from exc
    if not resolved.is_file():
        raise SDFError(f"mesh path {resolved} is not a file")
    return resolved


def _mtime(path: Path) -> int:
    try:
        return os.stat(path).st_mtime_ns
    except OSError as exc:
        raise SDFError(f"cannot read mesh file {path}: {exc.strerror or exc}") from exc


def _frozen(vertices: np.ndarray, faces: np.ndarray) -> MeshData:
    v = np.ascontiguousarray(vertices, dtype=np.float64)
    f = np.ascontiguousarray(faces, dtype=np.int32)
    v.flags.writeable = False
    f.flags.writeable = False
    return MeshData(vertices=v, faces=f)


def _names(pieces: Sequence[_Piece]) -> tuple[str, ...]:
    """Node names first (Gazebo's sub-mesh names), then geometry names/ids."""
    seen: dict[str, None] = {}
    for piece in pieces:
        if piece.name:
            seen.setdefault(piece.name, None)
    for piece in pieces:
        for alias in piece.aliases:
            seen.setdefault(alias, None)
    return tuple(seen)


@functools.lru_cache(maxsize=128)
def _cached_mesh(
    path: str, mtime_ns: int, submesh: str | None, center: bool, convert_up_axis: bool
) -> MeshData:
    mesh_file = _cached_file(path, mtime_ns)
    pieces = mesh_file.pieces
    if submesh is not None:
        chosen = [p for p in pieces if p.name == submesh] or [
            p for p in pieces if submesh in p.aliases
        ]
        if not chosen:
            names = ", ".join(repr(n) for n in _names(pieces)) or "none"
            raise SDFError(f"mesh {path}: no submesh named {submesh!r} (available: {names})")
        pieces = tuple(chosen)

    vertices, faces = _concatenate(pieces)
    vertices = vertices * mesh_file.unit
    if convert_up_axis:
        vertices = matmul(vertices, _UP_TO_Z[mesh_file.up_axis].T)
    vertices, faces = _drop_degenerate(vertices, faces)
    if len(faces) == 0:
        what = f"submesh {submesh!r}" if submesh is not None else "it"
        raise SDFError(f"mesh {path}: {what} contains no triangles")
    if center:
        lo, hi = vertices.min(axis=0), vertices.max(axis=0)
        vertices = vertices - (lo + hi) / 2.0
    return _frozen(vertices, faces)


@functools.lru_cache(maxsize=32)
def _cached_file(path: str, mtime_ns: int) -> _MeshFile:
    del mtime_ns  # part of the cache key only
    if path.lower().endswith(".dae"):
        return _read_collada(Path(path))
    return _read_with_trimesh(Path(path))


def _concatenate(pieces: Sequence[_Piece]) -> tuple[np.ndarray, np.ndarray]:
    vertices, faces, offset = [], [], 0
    for piece in pieces:
        vertices.append(piece.vertices)
        faces.append(piece.faces + offset)
        offset += len(piece.vertices)
    if not vertices:
        return np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64)
    return np.concatenate(vertices), np.concatenate(faces)


def _drop_degenerate(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Remove faces with repeated/invalid indices, non-finite corners or zero area, then the
    vertices no face uses (they would otherwise widen MuJoCo's convex hull)."""
    faces = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
    if len(faces) == 0 or len(vertices) == 0:
        return np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int32)
    ok = (faces >= 0).all(axis=1) & (faces < len(vertices)).all(axis=1)
    faces = faces[ok]
    a, b, c = faces[:, 0], faces[:, 1], faces[:, 2]
    ok = (a != b) & (b != c) & (a != c)
    ok &= np.isfinite(vertices).all(axis=1)[faces].all(axis=1)
    used_v = vertices[np.unique(faces[ok])] if ok.any() else vertices[:0]
    if len(used_v):
        diag2 = float(np.sum((used_v.max(axis=0) - used_v.min(axis=0)) ** 2))
        with np.errstate(invalid="ignore", over="ignore"):
            cross = np.cross(vertices[b] - vertices[a], vertices[c] - vertices[a])
            ok &= np.linalg.norm(cross, axis=1) > _DEGENERATE_REL_AREA * diag2
    faces = faces[ok]
    used, inverse = np.unique(faces, return_inverse=True)
    return vertices[used], inverse.reshape(-1, 3).astype(np.int32)


def _read_collada(path: Path) -> _MeshFile:
    import collada
    from collada import common, scene

    # Broken/unsupported references (missing textures, odd extras) are skipped, as Gazebo does.
    ignore = [common.DaeUnsupportedError, common.DaeBrokenRefError, common.DaeIncompleteError]
    try:
        doc = collada.Collada(str(path), ignore=ignore)
    except Exception as exc:  # pycollada and lxml raise many types for a bad file
        raise SDFError(f"cannot read Collada mesh {path}: {exc}") from exc

    visual_scene = doc.scene if doc.scene is not None else (doc.scenes[0] if doc.scenes else None)
    if visual_scene is None:
        raise SDFError(f"Collada mesh {path} has no visual scene")

    pieces: list[_Piece] = []

    def add_geometry(geometry, matrix: np.ndarray, name: str | None) -> None:
        if geometry is None:
            return
        aliases = tuple(dict.fromkeys(a for a in (geometry.name, geometry.id) if a))
        for primitive in geometry.primitives:
            if isinstance(primitive, collada.polylist.Polylist):  # Polygons subclass it too
                primitive = primitive.triangleset()
            if not isinstance(primitive, collada.triangleset.TriangleSet):
                continue  # lines and other non-surface primitives
            if primitive.vertex is None or primitive.vertex_index is None:
                continue
            if len(primitive.vertex_index) == 0:
                continue
            positions = np.asarray(primitive.vertex, dtype=np.float64).reshape(-1, 3)
            faces = np.asarray(primitive.vertex_index, dtype=np.int64).reshape(-1, 3)
            world = matmul(positions, matrix[:3, :3].T) + matrix[:3, 3]
            pieces.append(_Piece(name=name, aliases=aliases, vertices=world, faces=faces))

    def walk(node, parent: np.ndarray, name: str | None) -> None:
        if isinstance(node, scene.GeometryNode):
            add_geometry(node.geometry, parent, name)
        elif isinstance(node, scene.ControllerNode):
            controller = node.controller
            bind = np.asarray(
                getattr(controller, "bind_shape_matrix", np.eye(4)), dtype=np.float64
            ).reshape(4, 4)
            add_geometry(getattr(controller, "geometry", None), matmul(parent, bind), name)
        elif isinstance(node, scene.Node):
            # <instance_node> (NodeNode) shares the referenced node's name and transforms
            target = node.node if isinstance(node, scene.NodeNode) else node
            matrix = matmul(parent, np.asarray(node.matrix, dtype=np.float64))
            own = getattr(target, "name", None)
            for child in node.children or ():
                walk(child, matrix, own or name)

    for root in visual_scene.nodes:
        walk(root, np.eye(4), None)

    asset = doc.assetInfo
    unit = asset.unitmeter if asset is not None else None
    unit = float(unit) if unit is not None and math.isfinite(unit) and unit > 0 else 1.0
    up_axis = str(getattr(asset, "upaxis", None) or "Y_UP")  # Collada's default is Y_UP
    if up_axis not in _UP_TO_Z:
        up_axis = "Y_UP"
    return _MeshFile(pieces=tuple(pieces), unit=unit, up_axis=up_axis)


def _read_with_trimesh(path: Path) -> _MeshFile:
    import trimesh

    suffix = path.suffix.lower()
    # OBJ: one sub-mesh per object/group, as Gazebo's OBJ loader has; no material merging
    options = (
        {"split_objects": True, "split_groups": True, "group_material": False}
        if suffix == ".obj"
        else {}
    )
    try:
        loaded = trimesh.load_scene(str(path), process=False, **options)
    except Exception as exc:  # trimesh raises ValueError, KeyError, struct errors, ...
        raise SDFError(f"cannot read mesh {path}: {exc}") from exc

    single = suffix in _SINGLE_MESH_FORMATS  # trimesh names these after the file: not a submesh
    pieces: list[_Piece] = []
    for node_name in loaded.graph.nodes_geometry:
        transform, geometry_name = loaded.graph[node_name]
        geometry = loaded.geometry.get(geometry_name)
        if not isinstance(geometry, trimesh.Trimesh) or len(geometry.faces) == 0:
            continue
        matrix = np.asarray(transform, dtype=np.float64)
        world = matmul(np.asarray(geometry.vertices, dtype=np.float64), matrix[:3, :3].T)
        world = world + matrix[:3, 3]
        name = None if single else str(node_name)
        aliases = () if single or geometry_name == node_name else (str(geometry_name),)
        pieces.append(_Piece(name=name, aliases=aliases, vertices=world, faces=geometry.faces))
    if not pieces:
        raise SDFError(f"mesh {path} holds no triangles")
    return _MeshFile(pieces=tuple(pieces), unit=1.0, up_axis="Z_UP")
