"""The individuals' table rows the dashboard sends, offline and online alike."""

from __future__ import annotations

import math
from typing import Any

from ..experiment.aggregates import IndividualSummary

__all__ = ["number", "table_row"]


def number(value: Any) -> float | None:
    """JSON-safe number (NaN and infinities become null)."""
    if value is None:
        return None
    value = float(value)
    return value if math.isfinite(value) else None


def table_row(
    individual: IndividualSummary, environments: dict[str, float | None] | None = None
) -> dict[str, Any]:
    """An individual as a row of the table (an online robot's generation is its birth's
    number); a run with environments adds ``environments``: the fitness in each (the row's
    ``fitness`` is then the consolidated one)."""
    extra = {} if environments is None else {
        "environments": {e: number(f) for e, f in environments.items()}
    }  # fmt: skip
    return {
        **extra,
        "id": individual.id,
        "generation": individual.generation,
        "fitness": number(individual.fitness),
        "status": individual.status,
        "message": individual.message,
        "size": individual.size,
        "hinges": individual.hinges,
        "parents": list(individual.parents),
        "seconds": number(individual.seconds),
    }
