"""μ+λ survivor selection (Revolve's ``pop_management/steady_state.py``)."""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from typing import Any, TypeVar

from ..selection import default_rng, multiple_selection

__all__ = ["steady_state_population_management"]

T = TypeVar("T")


def steady_state_population_management(
    old_individuals: Sequence[T],
    new_individuals: Sequence[T] | Callable[..., T],
    selector: Callable[..., T] | Any,
    rng: random.Random | None = None,
) -> list[T]:
    """``len(old)`` distinct survivors chosen by ``selector`` from old + new
    (`multiple_selection`; ``rng`` as there).

    Tag frontiers2020's form ``steady_state_population_management(selection_pool, selector,
    conf)``: ``conf.population_size`` survivors from the pool, the selector called with
    ``conf.environments`` (multi-environment individuals)."""
    if callable(new_individuals) and not callable(selector):
        pool, chosen_by, conf = list(old_individuals), new_individuals, selector
        return multiple_selection(
            pool, conf.population_size, chosen_by, conf.environments, rng=default_rng(rng)
        )
    assert not callable(new_individuals)
    pool = [*old_individuals, *new_individuals]
    return multiple_selection(pool, len(old_individuals), selector, rng=default_rng(rng))
