"""The MAP-Elites archive: pyribs' `GridArchive` (1–3 measures) or `CVTArchive` (any number),
each cell holding the fittest individual whose descriptor falls in it, stored by its id.

An archive is a deterministic function of the individuals added to it, in order: a run adds
each generation's evaluations one by one in id order, and a resumed run adds the stored
generations' evaluations again to get the very same archive. A cell keeps the fittest; an
equally fit newcomer does not replace its elite, so among equals the lowest id stays. (One at
a time: pyribs' batch ``add`` compiles a numba kernel on its first call, seconds per run.)
Descriptors outside the ranges fall into the nearest edge cell (pyribs clips them). A CVT's
centroids are k-means clusters of uniform samples, seeded from the experiment's seed; the run
stores them, so a resume on another machine uses the very same cells.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..genotype.random_streams import seed_for
from .measures import descriptor
from .settings import ArchiveSettings

__all__ = ["Elite", "EliteArchive", "Projection", "QDStats"]

PROJECTION_BINS = 20  # a CVT archive (or a 3-D grid) is shown over its first two measures


@dataclass(frozen=True)
class Elite:
    """An individual in the archive: its id, cell (pyribs' index), fitness and descriptor."""

    id: int
    cell: int
    fitness: float
    measures: tuple[float, ...]


@dataclass(frozen=True)
class QDStats:
    """The archive's statistics after a generation (pyribs' `ArchiveStats`)."""

    qd_score: float  # the sum over elites of (fitness − qd_score_offset)
    coverage: float  # elites / cells
    elites: int
    cells: int
    best: float | None  # the best elite's fitness


@dataclass(frozen=True)
class Projection:
    """The archive over (at most) its first two measures, one elite per shown cell (the
    fittest; ties: the lowest id): what the heatmaps draw. ``archive`` is a pyribs
    `GridArchive` holding exactly those elites (the archive itself when it is a 1-D or 2-D
    grid); ``cells`` are ``(column, row, id, fitness)``."""

    measures: tuple[str, ...]
    edges: tuple[tuple[float, ...], ...]
    cells: tuple[tuple[int, int, int, float], ...]
    archive: Any
    exact: bool  # False: several cells of the archive share a shown cell


class EliteArchive:
    """An archive of ``settings`` (``centroids``: a CVT's stored cells; none: computed)."""

    def __init__(
        self,
        settings: ArchiveSettings,
        seed: int,
        centroids: Sequence[Sequence[float]] | None = None,
    ):
        from ribs.archives import CVTArchive, GridArchive, k_means_centroids

        self.settings = settings
        common = {
            "solution_dim": (),
            "solution_dtype": np.int64,
            "objective_dtype": np.float64,
            "measures_dtype": np.float64,
            "qd_score_offset": settings.qd_score_offset,
        }
        if settings.type == "grid":
            self.archive = GridArchive(dims=list(settings.bins), ranges=settings.ranges, **common)
            self.centroids: np.ndarray | None = None
        else:
            if centroids is None:
                centroids, _ = k_means_centroids(
                    centroids=settings.cells,
                    ranges=settings.ranges,
                    samples=settings.samples,
                    seed=seed_for(seed, "cvt centroids") % 2**32,
                )
            self.centroids = np.asarray(centroids, dtype=np.float64)
            self.archive = CVTArchive(centroids=self.centroids, ranges=settings.ranges, **common)

    def add(self, individuals: Sequence[Any]) -> list[Elite]:
        """Add one batch of stored individuals (sorted by id); returns those now elites (in
        id order). Individuals without a fitness or a descriptor are not placed."""
        placed = []
        for individual in sorted(individuals, key=lambda i: i.id):
            vector = descriptor(individual, self.settings.measures)
            if individual.fitness is not None and vector is not None:
                placed.append((individual.id, float(individual.fitness), vector))
        self._put(placed)
        ids = {p[0] for p in placed}
        return [e for e in self.elites() if e.id in ids]

    def restore(self, elites: Sequence[Elite]) -> None:
        """Put stored elites back (one per cell, as stored)."""
        self._put([(e.id, e.fitness, e.measures) for e in elites])

    def _put(self, entries: Sequence[tuple[int, float, Any]], archive: Any = None) -> None:
        """Add ``(id, fitness, descriptor)`` entries one by one, in id order."""
        archive = self.archive if archive is None else archive
        for individual_id, fitness, vector in sorted(entries, key=lambda e: e[0]):
            archive.add_single(np.int64(individual_id), fitness, np.asarray(vector, np.float64))

    def elites(self) -> list[Elite]:
        """Every elite, by id."""
        data = self.archive.data()
        elites = [
            Elite(int(i), int(c), float(f), tuple(float(v) for v in m))
            for i, c, f, m in zip(
                data["solution"], data["index"], data["objective"], data["measures"], strict=True
            )
        ]
        return sorted(elites, key=lambda e: e.id)

    def stats(self) -> QDStats:
        s = self.archive.stats
        return QDStats(
            qd_score=float(s.qd_score),
            coverage=float(s.coverage),
            elites=int(s.num_elites),
            cells=int(self.archive.cells),
            best=None if s.num_elites == 0 else float(s.obj_max),
        )

    def projection(self) -> Projection:
        """The archive over its first two measures (`Projection`)."""
        from ribs.archives import GridArchive

        s = self.settings
        shown = s.measures[:2]
        exact = s.type == "grid" and len(s.measures) <= 2
        if exact:
            grid = self.archive
        else:
            bins = list(s.bins[:2]) if s.type == "grid" else [PROJECTION_BINS] * len(shown)
            grid = GridArchive(
                solution_dim=(),
                solution_dtype=np.int64,
                dims=bins,
                ranges=s.ranges[:2],
                qd_score_offset=s.qd_score_offset,
            )
            self._put([(e.id, e.fitness, e.measures[:2]) for e in self.elites()], grid)
        data = grid.data()
        where = grid.int_to_grid_index(data["index"]) if len(data["index"]) else []
        cells = sorted(
            (int(g[0]), int(g[1]) if len(g) > 1 else 0, int(i), float(f))
            for g, i, f in zip(where, data["solution"], data["objective"], strict=True)
        )
        edges = tuple(tuple(float(v) for v in b) for b in grid.boundaries)
        return Projection(shown, edges, tuple(cells), grid, exact)
