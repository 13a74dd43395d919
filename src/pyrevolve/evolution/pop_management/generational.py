"""μ,λ survivor selection with λ = μ (Revolve's ``pop_management/generational.py``)."""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from typing import Any, TypeVar

__all__ = ["generational_population_management"]

T = TypeVar("T")


def generational_population_management(
    old_individuals: Sequence[T],
    new_individuals: Sequence[T],
    selector: Callable[..., Any] | None = None,
    rng: random.Random | None = None,
) -> list[T]:
    """The new individuals replace the old ones (``selector`` and ``rng`` are unused)."""
    if len(old_individuals) != len(new_individuals):
        raise ValueError(
            f"generational population management needs as many offspring as individuals: "
            f"{len(new_individuals)} offspring for a population of {len(old_individuals)} "
            "(set offspring_size = population_size)"
        )
    return list(new_individuals)
