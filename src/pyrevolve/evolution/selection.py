"""Selection of individuals (Revolve's ``pyrevolve/evolution/selection.py``).

Every function takes an optional ``rng`` (`random.Random`). Without one it uses the ambient
stream (`pyrevolve.genotype.random_streams.using_rng`, which the population sets for each
draw, so Revolve-style ``lambda individuals: ...`` selectors stay reproducible), and outside
one a fresh ``random.Random(0)``: deterministic, but then every call makes the same choice, so
pass ``rng`` when calling these yourself.
"""

from __future__ import annotations

import math
import random
from collections.abc import Callable, Sequence
from typing import Any, TypeVar

from ..genotype.random_streams import call_with_rng, current_rng

__all__ = ["fitness_key", "multiple_selection", "tournament_selection"]

T = TypeVar("T")


def default_rng(rng: random.Random | None) -> random.Random:
    """``rng``, else the ambient stream, else ``random.Random(0)``."""
    if rng is not None:
        return rng
    ambient = current_rng()
    return ambient if ambient is not None else random.Random(0)


def fitness_key(individual: Any) -> float:
    """An individual's fitness for comparisons: None (or NaN) counts as −∞."""
    fitness = getattr(individual, "fitness", None)
    if fitness is None:
        return -math.inf
    value = float(fitness)
    return -math.inf if math.isnan(value) else value


def tournament_selection(
    population: Sequence[T], k: int = 2, rng: random.Random | None = None
) -> T:
    """The best of ``k`` individuals drawn uniformly *with replacement* (ties: the first
    drawn); a fitness of None counts as −∞."""
    if not population:
        raise ValueError("tournament_selection: the population is empty")
    if k < 1:
        raise ValueError(f"tournament_selection: k must be at least 1, got {k}")
    rng = default_rng(rng)
    best = population[rng.randrange(len(population))]
    for _ in range(k - 1):
        candidate = population[rng.randrange(len(population))]
        if fitness_key(candidate) > fitness_key(best):
            best = candidate
    return best


MAX_REDRAWS = 1_000_000
"""Consecutive draws of already chosen individuals after which `multiple_selection` gives up:
a random selector gets there with negligible probability, a deterministic one at once."""


def multiple_selection(
    population: Sequence[T],
    selection_size: int,
    selection_function: Callable[..., T],
    rng: random.Random | None = None,
) -> list[T]:
    """``selection_size`` *distinct* individuals, in the order chosen, as Revolve chose them:
    ``selection_function(population)`` is called on the whole population again and again, and
    an individual it returns that was chosen already is drawn again. (So a deterministic
    selector, which returns the same individual every time, cannot be used: after
    `MAX_REDRAWS` fruitless draws this raises ValueError, where Revolve looped for ever.)
    ``rng`` is passed to the selector when it takes one and is the ambient stream while it
    runs."""
    if selection_size < 0:
        raise ValueError(f"multiple_selection: selection_size must be >= 0, got {selection_size}")
    if selection_size > len(population):
        raise ValueError(
            f"multiple_selection: cannot select {selection_size} distinct individuals from a "
            f"population of {len(population)}"
        )
    rng = default_rng(rng)
    members = list(population)
    chosen: list[T] = []
    redraws = 0
    while len(chosen) < selection_size:
        candidate = call_with_rng(selection_function, members, rng=rng)
        if not any(candidate is m for m in members):
            raise ValueError(
                f"multiple_selection: the selector returned {candidate!r}, which is not one of "
                "the individuals it was given"
            )
        if any(candidate is c for c in chosen):
            redraws += 1
            if redraws >= MAX_REDRAWS:
                raise ValueError(
                    f"multiple_selection: the selector returned only individuals chosen "
                    f"already, {MAX_REDRAWS} times in a row; a deterministic selector cannot "
                    f"pick distinct individuals (use truncation_population_management)"
                )
            continue
        redraws = 0
        chosen.append(candidate)
    return chosen
