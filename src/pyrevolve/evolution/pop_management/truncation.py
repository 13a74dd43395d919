"""μ+λ survivor selection by truncation: the fittest ``len(old)`` of old and new survive.

`revolve evolve` uses this (an elitist μ+λ: the best never gets lost); Revolve's
``steady_state_population_management`` instead picks the survivors by repeated tournaments,
which manager scripts still use.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from typing import Any, TypeVar

from ..selection import fitness_key

__all__ = ["truncation_population_management"]

T = TypeVar("T")


def truncation_population_management(
    old_individuals: Sequence[T],
    new_individuals: Sequence[T],
    selector: Callable[..., T] | None = None,
    rng: random.Random | None = None,
) -> list[T]:
    """The ``len(old)`` fittest of old + new, fittest first; equal fitness: the lower id
    first. ``selector`` and ``rng`` are accepted for the population's call shape and unused:
    truncation draws nothing."""
    pool = [*old_individuals, *new_individuals]
    ranked = sorted(pool, key=lambda i: (-fitness_key(i), _id(i)))
    return ranked[: len(old_individuals)]


def _id(individual: Any) -> tuple[int, Any]:
    value = getattr(individual, "id", None)
    return (0, value) if isinstance(value, int) else (1, str(value))
