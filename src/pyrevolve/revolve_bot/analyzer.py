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
from ..SDF.math import Vector3, quat_matrix
from .modules import SLOT_LETTERS, BrickModule, RevolveModule
from .sdf_builder import BodyLayout, box_frames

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
    return float(_least_overlaps(ca[None], ra[None], ha[None], cb[None], rb[None], hb[None])[0])


def _least_overlaps(
    ca: np.ndarray, ra: np.ndarray, ha: np.ndarray, cb: np.ndarray, rb: np.ndarray, hb: np.ndarray
) -> np.ndarray:
    """`penetration`'s overlap along the least-overlapping of the 15 axes, for n pairs of
    boxes at once (centres (n, 3), rotation matrices (n, 3, 3), half sizes (n, 3)): each
    pair's number is the one it gives alone, the same operations on the same values."""
    d = cb - ca
    rows_a, rows_b = np.swapaxes(ra, 1, 2), np.swapaxes(rb, 1, 2)  # each box's axes, as rows
    edges = np.cross(rows_a[:, :, None, :], rows_b[:, None, :, :]).reshape(-1, 9, 3)
    norms = np.linalg.norm(edges, axis=2)
    parallel = ~(norms > 1e-9)  # parallel edges add no new axis
    edges = edges / np.where(parallel, 1.0, norms)[:, :, None]
    axes = np.concatenate([rows_a, rows_b, edges], axis=1)
    reach = matvec(np.abs(matmul(axes, ra)), ha) + matvec(np.abs(matmul(axes, rb)), hb)
    overlaps = reach - np.abs(matvec(axes, d))
    overlaps[:, 6:][parallel] = np.inf
    return overlaps.min(axis=1)


def _mating_size(module: RevolveModule, size: Vector3) -> Vector3:
    if isinstance(module, BrickModule):
        pitch = 2.0 * module.SLOTS[1].position.y  # 2 × 19 mm
        return Vector3(min(size.x, pitch), min(size.y, pitch), size.z)
    return size


_CORNERS = np.array(list(itertools.product((-1.0, 1.0), repeat=3)))  # the 8 corner signs


def _bounding_box(centres: np.ndarray, rotations: np.ndarray, halves: np.ndarray) -> BoundingBox:
    """Of the boxes (centres (n, 3), rotation matrices (n, 3, 3), half sizes (n, 3)): every
    corner centre + R·(±half), for all boxes at once."""
    offsets = matmul(_CORNERS[None, :, :] * halves[:, None, :], np.swapaxes(rotations, 1, 2))
    points = (centres[:, None, :] + offsets).reshape(-1, 3)
    return BoundingBox(Vector3.of(points.min(axis=0)), Vector3.of(points.max(axis=0)))


def analyze(
    robot: RevolveBot, tolerance: float = TOLERANCE, *, layout: BodyLayout | None = None
) -> BodyAnalysis:
    """Count the robot's self-intersections at rest and measure its bounding box.

    A pair counts when its boxes overlap by more than ``tolerance`` metres and the two parts
    are not attached (not one module, not a module and its parent).
    """
    frames = box_frames(BodyLayout.of(robot, layout))
    chains = _chains(robot)
    names = [module_of_part(name) for name, *_ in frames]
    centres = np.array([position for *_, position, _ in frames])
    rotations = np.array([quat_matrix(rotation) for *_, rotation in frames])
    sizes = [size for _, _, size, _, _ in frames]
    halves = np.array([(s.x, s.y, s.z) for s in sizes]) / 2.0
    pairs = []
    if len(frames) > 1:
        # Attached pairs and pairs whose bounding spheres are apart (most of them) are sorted
        # out for all pairs at once; the separating-axis test runs on the few that are left.
        mating = [_mating_size(chains[c][0], s) for c, s in zip(names, sizes, strict=True)]
        reach = np.array([(s.x, s.y, s.z) for s in mating]) / 2.0
        index = {chain: k for k, chain in enumerate(chains)}
        module = np.array([index[c] for c in names])
        parent = np.array([index.get(chains[c][1], -1) for c in names])  # type: ignore[arg-type]
        radii = np.sqrt(np.multiply(reach, reach).sum(axis=1))
        first, second = np.triu_indices(len(frames), k=1)
        attached = (
            (module[first] == module[second])
            | (parent[first] == module[second])
            | (parent[second] == module[first])
        )
        d = centres[second] - centres[first]
        near = np.einsum("ij,ij->i", d, d) < (radii[first] + radii[second]) ** 2
        left, right = first[near & ~attached], second[near & ~attached]
        overlaps = _least_overlaps(
            centres[left],
            rotations[left],
            reach[left],
            centres[right],
            rotations[right],
            reach[right],
        )
        for i, j, overlap in zip(left, right, overlaps, strict=True):
            # the overlap `penetration` gives the pair, unless its bounding spheres are apart
            # (then it is -1): the same pairs count, the test of the spheres only where needed
            if overlap > tolerance:
                a, b = (centres[i], rotations[i], reach[i]), (centres[j], rotations[j], reach[j])
                if penetration(a, b) > tolerance:
                    pairs.append((frames[i][0], frames[j][0]))
    return BodyAnalysis(len(pairs), _bounding_box(centres, rotations, halves), tuple(pairs))
