"""The DifferentialCPG's topology from the hinges' grid (substrate) coordinates.

Revolve keeps the CPG neurons in a map sorted by (x, y, z), so hinges are ordered by their
(x, y) coordinate; two hinges are coupled when ``|Δx| + |Δy| == 2`` (diagonal neighbours, or
two cells apart in a line); directly adjacent hinges are not. The weight vector is one weight
per hinge in that order, then one per coupled pair in sorted order (Revolve's
cpprevolve/revolve/gazebo/brains/DifferentialCPG.cpp).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from .modules import ActiveHingeModule
    from .revolve_bot import RevolveBot

__all__ = ["coupled_pairs", "cpg_topology", "hinge_order"]

Coordinate = tuple[int, int]


def hinge_order(coordinates: Sequence[Coordinate]) -> list[int]:
    """Indices of ``coordinates`` in the CPG's neuron order (ties keep body order)."""
    return sorted(range(len(coordinates)), key=lambda i: (coordinates[i], i))


def coupled_pairs(coordinates: Sequence[Coordinate]) -> list[tuple[int, int]]:
    """Coupled hinge pairs (positions in `hinge_order`), in the order their weights come."""
    ordered = [coordinates[i] for i in hinge_order(coordinates)]
    pairs = []
    for a in range(len(ordered)):
        for b in range(a + 1, len(ordered)):
            (x1, y1), (x2, y2) = ordered[a], ordered[b]
            if abs(x1 - x2) + abs(y1 - y2) == 2:
                pairs.append((a, b))
    return pairs


def cpg_topology(robot: RevolveBot) -> tuple[list[ActiveHingeModule], list[tuple[int, int]]]:
    """The robot's hinges in CPG order and its coupled pairs."""
    from .modules import ActiveHingeModule

    robot.update_substrate()
    hinges = [m for m in robot.body.walk() if isinstance(m, ActiveHingeModule)]
    coordinates = [m.substrate_coordinates or (0, 0) for m in hinges]
    return [hinges[i] for i in hinge_order(coordinates)], coupled_pairs(coordinates)
