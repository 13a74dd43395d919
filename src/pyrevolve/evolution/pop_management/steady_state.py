"""μ+λ survivor selection (Revolve's ``pop_management/steady_state.py``)."""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from typing import TypeVar

from ..selection import default_rng, multiple_selection

__all__ = ["steady_state_population_management"]

T = TypeVar("T")


def steady_state_population_management(
    old_individuals: Sequence[T],
    new_individuals: Sequence[T],
    selector: Callable[..., T],
    rng: random.Random | None = None,
) -> list[T]:
    """``len(old)`` distinct survivors chosen by ``selector`` from old + new
    (`multiple_selection`; ``rng`` as there)."""
    pool = [*old_individuals, *new_individuals]
    return multiple_selection(pool, len(old_individuals), selector, rng=default_rng(rng))
