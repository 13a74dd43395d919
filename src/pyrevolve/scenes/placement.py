"""Where a scene's companions go: at set positions, or at random without overlap.

Random placement is the online arena's birth clinic (`pyrevolve.online.rules.clinic_spot`:
spots drawn in a disc at the origin, rejected until clear), with the disc ``area`` metres
across, the area-uniform radius, and a spot clear when the companion's footprint keeps
``clearance`` metres from every footprint already there: the evaluated robot's, the objects'
and the companions placed before it. Footprints are planar axis-aligned rectangles: a
robot's is its analyzer bounding box (robots are placed unrotated), an object's the boxes of
its collision geoms.
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import dataclass

from ..online.rules import clinic_spot
from .spec import Companions, SceneError

__all__ = ["PLACEMENT_TRIES", "Footprint", "place_companions"]

PLACEMENT_TRIES = 100  # draws per companion before the scene is given up


@dataclass(frozen=True)
class Footprint:
    """A planar rectangle [x0, x1] × [y0, y1] (metres)."""

    x0: float
    x1: float
    y0: float
    y1: float

    def shifted(self, dx: float, dy: float) -> Footprint:
        return Footprint(self.x0 + dx, self.x1 + dx, self.y0 + dy, self.y1 + dy)

    def apart(self, other: Footprint, gap: float) -> bool:
        """Whether the two are at least ``gap`` apart along x or along y (never overlap)."""
        return (
            self.x0 >= other.x1 + gap
            or other.x0 >= self.x1 + gap
            or self.y0 >= other.y1 + gap
            or other.y0 >= self.y1 + gap
        )


def place_companions(
    companions: Companions,
    footprints: Sequence[Footprint],
    taken: Sequence[Footprint],
    rng: random.Random,
) -> list[tuple[float, float]]:
    """The planar position of each companion (``footprints``: theirs about their own origin,
    in order): the set ones, or random spots clear of ``taken`` and of each other.
    `SceneError` when a companion finds no clear spot in `PLACEMENT_TRIES` draws."""
    if not isinstance(companions.placement, str):
        return [(p[0], p[1]) for p in companions.placement[: len(footprints)]]
    placed = list(taken)
    spots = []
    for number, footprint in enumerate(footprints, start=1):

        def clear(x: float, y: float, footprint: Footprint = footprint) -> bool:
            here = footprint.shifted(x, y)
            return all(here.apart(other, companions.clearance) for other in placed)

        spot = clinic_spot(
            rng,
            clear,
            clinic_diameter=companions.area,
            tries=PLACEMENT_TRIES,
            area_uniform=True,
        )
        if not spot.clear:
            raise SceneError(
                f"scene: companion {number} finds no spot clear of the other robots and objects "
                f"in {PLACEMENT_TRIES} draws within {companions.area:g} m across; give "
                f"scene.companions a larger area"
            )
        placed.append(footprint.shifted(spot.x, spot.y))
        spots.append((spot.x, spot.y))
    return spots
