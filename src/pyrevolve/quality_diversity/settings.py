"""The settings of quality diversity in an experiment file, parsed and checked up front.

``population.archive`` (``algorithm: map_elites``) describes the archive; ``population.novelty``
(``selection: novelty``) the novelty of the steady-state EA. Every problem is one
`SettingsError` naming the key (the experiment file's loader turns it into an
``ExperimentError`` line).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from ..errors import RevolveError
from .measures import MEASURES

__all__ = [
    "ALGORITHMS",
    "SELECTIONS",
    "ArchiveSettings",
    "NoveltySettings",
    "SettingsError",
    "check_measures_for_genotype",
    "parse_archive",
    "parse_novelty",
]

ALGORITHMS = ("steady_state", "map_elites")  # population.algorithm
SELECTIONS = ("fitness", "novelty")  # population.selection
ARCHIVES = ("grid", "cvt")
ELITE_SELECTIONS = ("uniform", "curiosity")
METRICS = ("measures", "revolve2")
COMBINES = ("novelty", "pareto", "weighted")
MAX_GRID_MEASURES = 3
MAX_CELLS = 1_000_000

Range = tuple[float, float]


class SettingsError(RevolveError):
    """A quality-diversity setting with a problem (names the key)."""


@dataclass(frozen=True)
class ArchiveSettings:
    """A MAP-Elites archive: a grid of ``bins`` over ``ranges`` of 1–3 ``measures``, or a
    centroidal Voronoi tessellation of ``cells`` cells (k-means over ``samples`` uniform
    points) for any number of them. Offspring parents are elites drawn ``uniform``\\ ly or by
    ``curiosity``; the QD-score sums the elites' fitness minus ``qd_score_offset``."""

    measures: tuple[str, ...]
    type: str = "grid"
    bins: tuple[int, ...] = ()
    ranges: tuple[Range, ...] = ()
    cells: int = 0
    samples: int = 0
    selection: str = "uniform"
    qd_score_offset: float = 0.0

    @property
    def total_cells(self) -> int:
        return math.prod(self.bins) if self.type == "grid" else self.cells


@dataclass(frozen=True)
class NoveltySettings:
    """Novelty search: each individual's novelty is its mean distance to its ``k`` nearest
    neighbours among the population and the novelty archive (``archive_add`` most novel new
    individuals join it each generation). Distances are Euclidean over ``measures`` (each
    scaled by its range) or, with ``metric: revolve2``, Revolve2's morphological novelty
    distance between bodies (histograms of ``bins`` × ``bins``). Selection uses the novelty
    alone, or ``combine``\\ s it with the fitness: a Pareto front (how many others each
    dominates on (fitness, novelty)) or a ``weight``\\ ed sum of both, min–max scaled."""

    metric: str = "measures"
    measures: tuple[str, ...] = ()
    ranges: tuple[Range, ...] = ()
    k: int = 15
    archive_add: int = 1
    combine: str = "novelty"
    weight: float = 0.5
    bins: int = 20


def _mapping(data: Any, where: str) -> Mapping[str, Any]:
    if not isinstance(data, Mapping):
        raise SettingsError(f"{where}: expected a mapping, got {data!r}")
    return data


def _known(data: Mapping[str, Any], known: Sequence[str], where: str) -> None:
    for key in data:
        if key not in known:
            raise SettingsError(f"{where}.{key}: unknown key (known: {', '.join(sorted(known))})")


def _whole(value: Any, where: str, low: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise SettingsError(f"{where}: expected a whole number, got {value!r}")
    if value < low:
        raise SettingsError(f"{where}: must be at least {low}, got {value}")
    return value


def _number(value: Any, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise SettingsError(f"{where}: expected a finite number, got {value!r}")
    return float(value)


def _choice(value: Any, options: Sequence[str], where: str) -> str:
    if value not in options:
        raise SettingsError(f"{where}: unknown {value!r} (one of {', '.join(options)})")
    return str(value)


def _measures(value: Any, where: str) -> tuple[str, ...]:
    if isinstance(value, str):
        value = [value]
    if not isinstance(value, list | tuple) or not value:
        raise SettingsError(f"{where}: expected a list of measure names, got {value!r}")
    for name in value:
        if name not in MEASURES:
            raise SettingsError(
                f"{where}: unknown measure {name!r} (Revolve's morphological and brain "
                f"measures: {', '.join(MEASURES)})"
            )
    doubled = [n for i, n in enumerate(value) if n in value[:i]]
    if doubled:
        raise SettingsError(f"{where}: measure {doubled[0]!r} is given twice")
    return tuple(value)


def _ranges(value: Any, measures: tuple[str, ...], where: str, *, required: bool) -> tuple:
    """One [low, high] per measure (default: each measure's domain); each must be able to hold
    a value of its measure."""
    if value is None:
        unbounded = [n for n in measures if not MEASURES[n].bounded]
        if unbounded and required:
            raise SettingsError(
                f"{where}: required for {unbounded[0]!r}, whose values have no natural bounds "
                f"(give one [low, high] per measure)"
            )
        if unbounded:
            return ()
        return tuple((MEASURES[n].low, MEASURES[n].high) for n in measures)
    if not isinstance(value, list | tuple) or len(value) != len(measures):
        raise SettingsError(
            f"{where}: expected one [low, high] per measure ({len(measures)}), got {value!r}"
        )
    out = []
    for i, (name, pair) in enumerate(zip(measures, value, strict=True)):
        at = f"{where}[{i}]"
        if not isinstance(pair, list | tuple) or len(pair) != 2:
            raise SettingsError(f"{at}: expected [low, high] for {name!r}, got {pair!r}")
        low, high = _number(pair[0], at), _number(pair[1], at)
        if not low < high:
            raise SettingsError(f"{at}: [{low:g}, {high:g}] is empty (low must be below high)")
        m = MEASURES[name]
        if high <= m.low or low >= m.high:
            raise SettingsError(
                f"{at}: [{low:g}, {high:g}] can never be hit: {name} lies in "
                f"[{m.low:g}, {m.high:g}]"
            )
        out.append((low, high))
    return tuple(out)


def parse_archive(data: Any, where: str = "population.archive") -> ArchiveSettings:
    """``population.archive`` checked; grid by default for 1–3 measures, CVT for more."""
    data = _mapping(data, where)
    _known(data, ("measures", "type", "bins", "ranges", "cells", "samples", "selection",
                  "qd_score_offset"), where)  # fmt: skip
    if "measures" not in data:
        raise SettingsError(f"{where}.measures: required (the measures the archive spans)")
    measures = _measures(data["measures"], f"{where}.measures")
    default = "grid" if len(measures) <= MAX_GRID_MEASURES else "cvt"
    kind = _choice(data.get("type", default), ARCHIVES, f"{where}.type")
    ranges = _ranges(data.get("ranges"), measures, f"{where}.ranges", required=True)
    selection = _choice(data.get("selection", "uniform"), ELITE_SELECTIONS, f"{where}.selection")
    offset = _number(data.get("qd_score_offset", 0.0), f"{where}.qd_score_offset")
    if kind == "grid":
        for key in ("cells", "samples"):
            if key in data:
                raise SettingsError(f"{where}.{key}: only for a cvt archive (a grid has bins)")
        if len(measures) > MAX_GRID_MEASURES:
            raise SettingsError(
                f"{where}.measures: a grid archive spans 1 to {MAX_GRID_MEASURES} measures, "
                f"got {len(measures)} (type: cvt spans more)"
            )
        bins = data.get("bins", 10)
        if not isinstance(bins, list | tuple):
            bins = [bins] * len(measures)
        if len(bins) != len(measures):
            raise SettingsError(
                f"{where}.bins: expected one number of bins per measure ({len(measures)}), "
                f"got {list(bins)!r}"
            )
        bins = tuple(_whole(b, f"{where}.bins[{i}]", 1) for i, b in enumerate(bins))
        settings = ArchiveSettings(measures, kind, bins, ranges, 0, 0, selection, offset)
    else:
        if "bins" in data:
            raise SettingsError(f"{where}.bins: only for a grid archive (a cvt archive has cells)")
        cells = _whole(data.get("cells", 100), f"{where}.cells", 1)
        samples = _whole(data.get("samples", max(10_000, 20 * cells)), f"{where}.samples", cells)
        settings = ArchiveSettings(measures, kind, (), ranges, cells, samples, selection, offset)
    if settings.total_cells > MAX_CELLS:
        raise SettingsError(
            f"{where}: {settings.total_cells} cells is more than {MAX_CELLS:,} (fewer bins)"
        )
    return settings


def parse_novelty(data: Any, where: str = "population.novelty") -> NoveltySettings:
    """``population.novelty`` checked."""
    data = _mapping(data, where)
    _known(data, ("metric", "measures", "ranges", "k", "archive_add", "combine", "weight",
                  "bins"), where)  # fmt: skip
    metric = _choice(data.get("metric", "measures"), METRICS, f"{where}.metric")
    measures: tuple[str, ...] = ()
    ranges: tuple = ()
    if metric == "measures":
        if "measures" not in data:
            raise SettingsError(
                f"{where}.measures: required with metric 'measures' (the measures novelty is "
                f"computed over; metric: revolve2 compares whole bodies instead)"
            )
        measures = _measures(data["measures"], f"{where}.measures")
        ranges = _ranges(data.get("ranges"), measures, f"{where}.ranges", required=False)
    else:
        for key in ("measures", "ranges"):
            if key in data:
                raise SettingsError(
                    f"{where}.{key}: not used by metric 'revolve2' (it compares whole bodies)"
                )
    weight = _number(data.get("weight", 0.5), f"{where}.weight")
    if not 0.0 <= weight <= 1.0:
        raise SettingsError(f"{where}.weight: must be in [0, 1], got {weight:g}")
    return NoveltySettings(
        metric=metric,
        measures=measures,
        ranges=ranges,
        k=_whole(data.get("k", 15), f"{where}.k", 1),
        archive_add=_whole(data.get("archive_add", 1), f"{where}.archive_add", 0),
        combine=_choice(data.get("combine", "novelty"), COMBINES, f"{where}.combine"),
        weight=weight,
        bins=_whole(data.get("bins", 20), f"{where}.bins", 1),
    )


def check_measures_for_genotype(measures: Sequence[str], genotype: str, where: str) -> None:
    """Brain measures exist only for neural-network brains: refuse them where the genotype
    develops CPG brains (every robot would give none, so none could be placed)."""
    brain = [n for n in measures if MEASURES[n].kind == "brain"]
    if brain and genotype != "plasticoding":
        raise SettingsError(
            f"{where}: {brain[0]!r} is a brain measure, which only neural-network brains have "
            f"(plasticoding); {genotype} robots have CPG brains, so none would have a value"
        )
