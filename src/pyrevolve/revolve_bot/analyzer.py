"""The body analyzer Revolve runs before simulating a robot (its
BodyAnalyzer world plugin, used by `util/supervisor/analyzer_queue.py`):
how many of its parts intersect, and its bounding box, at rest (all joints at 0).

Revolve inserted the robot into a paused Gazebo world and counted the contacts Gazebo
reported. Here the same question is answered from the geometry: every pair of collision
boxes is tested with the separating-axis theorem for oriented boxes, so a body that folds
back onto itself (e.g. a chain of bricks turning the same way three times) is caught.

Parts that are attached to each other meet by design and are never counted: the parts of one
module (a hinge's frame and servo overlap on purpose) and the parts of a module and of its
parent. Bricks are tested as their 38 mm *mating* cube rather than their 41 mm collision box:
a brick's slots sit 19 mm from its centre, so its box reaches 1.5 mm past every face it mates
on, and two bricks in an L or on adjacent faces of one brick would otherwise always overlap by
a 3 mm strip (in Gazebo those share a link, where no contact is generated).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..numerics import dot, matmul, matvec
from ..SDF.math import Vector3
from .modules import SLOT_LETTERS, BrickModule, RevolveModule
from .sdf_builder import BodyLayout, PartBox, collision_boxes

if TYPE_CHECKING:
    from .revolve_bot import RevolveBot

__all__ = ["BodyAnalysis", "BoundingBox", "analyze", "module_of_part"]

TOLERANCE = 1e-6  # m: boxes that overlap by less than this only touch


@dataclass(frozen=True)
class BoundingBox:
    """An axis-aligned box given by its ``min`` and ``max`` corners (metres)."""

    min: Vector3
    max: Vector3

    @property
    def size(self) -> Vector3:
        return self.max - self.min

    @property
    def center(self) -> Vector3:
        return (self.min + self.max) * 0.5


@dataclass(frozen=True)
class BodyAnalysis:
    """``intersections``: the number of intersecting part pairs (``pairs`` names them);
    ``bounding_box``: of all collision boxes at rest, in the robot's model frame."""

    intersections: int
    bounding_box: BoundingBox
    pairs: tuple[tuple[str, str], ...] = ()

    @property
    def has_intersections(self) -> bool:
        return self.intersections > 0


def _chains(robot: RevolveBot) -> dict[str, tuple[RevolveModule, str | None]]:
    """Slot chain (as in part names) → (module, the parent's chain)."""
    out: dict[str, tuple[RevolveModule, str | None]] = {}

    def visit(module: RevolveModule, chain: str, parent: str | None) -> None:
        out[chain] = (module, parent)
        for slot, child in module.iter_children():
            visit(child, chain + SLOT_LETTERS[slot], chain)

    visit(robot.body, "", None)
    return out


def module_of_part(name: str) -> str:
    """The slot chain in a builder part name (``component_{chain}_{TYPE}__{part}``)."""
    return name.split("_")[1]


def _box_arrays(box: PartBox, size: Vector3) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    return (
        np.array(tuple(box.pose.position)),
        box.pose.rotation.to_matrix(),
        np.array(tuple(size)) / 2.0,
    )


def penetration(
    a: tuple[np.ndarray, np.ndarray, np.ndarray], b: tuple[np.ndarray, np.ndarray, np.ndarray]
) -> float:
    """How far two oriented boxes (centre, rotation matrix, half sizes) overlap along their
    least-overlapping separating axis (the 15 axes of the separating-axis theorem); zero or
    negative when they only touch or are apart."""
    ca, ra, ha = a
    cb, rb, hb = b
    d = cb - ca
    if dot(d, d) >= (dot(ha, ha) ** 0.5 + dot(hb, hb) ** 0.5) ** 2:
        return -1.0  # the bounding spheres are apart (most pairs): no need for the axes
    edges = np.cross(ra.T[:, None, :], rb.T[None, :, :]).reshape(9, 3)
    norms = np.linalg.norm(edges, axis=1)
    edges = edges[norms > 1e-9] / norms[norms > 1e-9, None]  # parallel edges add no new axis
    axes = np.concatenate([ra.T, rb.T, edges])
    reach = matvec(np.abs(matmul(axes, ra)), ha) + matvec(np.abs(matmul(axes, rb)), hb)
    return float(np.min(reach - np.abs(matvec(axes, d))))


def _mating_size(module: RevolveModule, box: PartBox) -> Vector3:
    if isinstance(module, BrickModule):
        pitch = 2.0 * module.SLOTS[1].position.y  # 2 × 19 mm
        return Vector3(min(box.size.x, pitch), min(box.size.y, pitch), box.size.z)
    return box.size


def _bounding_box(boxes: list[PartBox]) -> BoundingBox:
    signs = np.array(list(itertools.product((-1.0, 1.0), repeat=3)))
    corners = []
    for box in boxes:
        centre, rotation, half = _box_arrays(box, box.size)
        corners.append(centre + matmul(signs * half, rotation.T))
    points = np.concatenate(corners)
    return BoundingBox(Vector3.of(points.min(axis=0)), Vector3.of(points.max(axis=0)))


def analyze(
    robot: RevolveBot, tolerance: float = TOLERANCE, *, layout: BodyLayout | None = None
) -> BodyAnalysis:
    """Count the robot's self-intersections at rest and measure its bounding box.

    A pair counts when its boxes overlap by more than ``tolerance`` metres and the two parts
    are not attached (not one module, not a module and its parent).
    """
    boxes = collision_boxes(robot, layout)
    chains = _chains(robot)
    names = [module_of_part(box.name) for box in boxes]
    geoms = [
        _box_arrays(box, _mating_size(chains[chain][0], box))
        for box, chain in zip(boxes, names, strict=True)
    ]
    pairs = []
    if len(boxes) > 1:
        # Attached pairs and pairs whose bounding spheres are apart (most of them) are sorted
        # out for all pairs at once; the separating-axis test runs on the few that are left.
        index = {chain: k for k, chain in enumerate(chains)}
        module = np.array([index[c] for c in names])
        parent = np.array([index.get(chains[c][1], -1) for c in names])  # type: ignore[arg-type]
        centres = np.array([g[0] for g in geoms])
        radii = np.sqrt(np.array([dot(g[2], g[2]) for g in geoms]))
        first, second = np.triu_indices(len(boxes), k=1)
        attached = (
            (module[first] == module[second])
            | (parent[first] == module[second])
            | (parent[second] == module[first])
        )
        d = centres[second] - centres[first]
        near = np.einsum("ij,ij->i", d, d) < (radii[first] + radii[second]) ** 2
        for i, j in zip(first[near & ~attached], second[near & ~attached], strict=True):
            if penetration(geoms[i], geoms[j]) > tolerance:
                pairs.append((boxes[i].name, boxes[j].name))
    return BodyAnalysis(len(pairs), _bounding_box(boxes), tuple(pairs))
