"""The descriptors quality diversity can use: Revolve's morphological and brain measures.

A descriptor is read from an individual *as stored* (`StoredIndividual`): the body measures
from its ``morphology`` (what the evaluation stored), the brain measures from its robot YAML.
Live runs read the rows they have just stored, and resumed runs the same rows, so both see
the very same numbers.

Each measure has a domain: the values Revolve's formula can give (fractions lie in [0, 1];
counts are whole numbers ≥ 0). An archive range outside it can never be hit. Brain measures
exist only for neural-network brains (plasticoding); a CPG brain gives none.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, fields
from typing import Any

import numpy as np

from ..revolve_bot.measure import BrainMeasurements, MorphologicalMeasurements

__all__ = [
    "BODY_MEASURES",
    "BRAIN_MEASURES",
    "MEASURES",
    "Measure",
    "descriptor",
    "descriptors",
]

INF = math.inf


@dataclass(frozen=True)
class Measure:
    """One descriptor: its name (Revolve's), whether it is a body or a brain measure, and
    the interval its values lie in."""

    name: str
    kind: str  # "body" | "brain"
    low: float
    high: float

    @property
    def bounded(self) -> bool:
        """Whether the domain is a finite interval (it then is the default archive range)."""
        return math.isfinite(self.low) and math.isfinite(self.high)


_FRACTIONS = {
    "branching", "limbs", "length_of_limbs", "coverage", "joints", "proportion", "sensors",
    "symmetry", "sensors_reach", "recurrence", "synaptic_reception",
}  # fmt: skip
_SIGMOIDS = {  # sigmoid of a standard deviation: [0.5, 1)
    "dev_period", "dev_phase_offset", "dev_amplitude", "avg_intra_dev_params",
    "avg_inter_dev_params",
}  # fmt: skip
_AT_LEAST_ONE = {"absolute_size", "width", "height"}


def _domain(name: str) -> tuple[float, float]:
    if name in _FRACTIONS:
        return 0.0, 1.0
    if name in _SIGMOIDS:
        return 0.5, 1.0
    if name in _AT_LEAST_ONE:
        return 1.0, INF
    if name.startswith("avg_"):  # a median parameter over 10: any sign
        return -INF, INF
    return 0.0, INF  # a count


BODY_MEASURES: tuple[str, ...] = tuple(f.name for f in fields(MorphologicalMeasurements))
BRAIN_MEASURES: tuple[str, ...] = tuple(f.name for f in fields(BrainMeasurements))
MEASURES: dict[str, Measure] = {
    name: Measure(name, kind, *_domain(name))
    for kind, names in (("body", BODY_MEASURES), ("brain", BRAIN_MEASURES))
    for name in names
}


def _brain_measures(phenotype: str) -> dict[str, Any]:
    from ..revolve_bot import RevolveBot

    robot = RevolveBot()
    robot.load_yaml(phenotype)
    return robot.measure_brain().to_dict()


def descriptor(individual: Any, names: Sequence[str]) -> np.ndarray | None:
    """The values of measures ``names`` of a stored individual, as float64; None when one of
    them has no value (a brain measure of a CPG brain, a row without measures)."""
    values: dict[str, Any] = dict(individual.morphology or {})
    if any(MEASURES[n].kind == "brain" for n in names):
        values.update(_brain_measures(individual.phenotype))
    out = [values.get(n) for n in names]
    if any(v is None for v in out):
        return None
    vector = np.array(out, dtype=np.float64)
    return vector if bool(np.all(np.isfinite(vector))) else None


def descriptors(individuals: Sequence[Any], names: Sequence[str]) -> list[np.ndarray | None]:
    """`descriptor` of each individual, in order."""
    return [descriptor(i, names) for i in individuals]
