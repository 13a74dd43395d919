"""Selection of individuals (Revolve's ``pyrevolve/evolution/selection.py``).

Every function takes an optional ``rng`` (`random.Random`). Without one it uses the ambient
stream (`pyrevolve.genotype.random_streams.using_rng`, which the population sets for each
draw, so Revolve-style ``lambda individuals: ...`` selectors stay reproducible), and outside
one a fresh ``random.Random(0)``: deterministic, but then every call makes the same choice, so
pass ``rng`` when calling these yourself.

The plasticoding paper's multi-environment forms (Revolve tag ``paper/frontiers2020_plasticoding``)
are the same functions given the environments: ``tournament_selection(population, environments,
k)`` and ``multiple_selection(population, size, selector, environments)``, where each individual
is a mapping environment → `Individual` and is judged by the ``consolidated_fitness`` of the
*last* environment (`pyrevolve.evolution.fronts`).
"""

from __future__ import annotations

import math
import random
from collections.abc import Callable, Mapping, Sequence
from itertools import repeat
from operator import is_
from typing import Any, TypeVar

from ..genotype.random_streams import call_with_rng, current_rng

__all__ = [
    "consolidated_key",
    "fitness_key",
    "multiple_selection",
    "random_parents",
    "random_selection",
    "tournament_parents_without_replacement",
    "tournament_selection",
    "tournament_without_replacement",
]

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


def consolidated_key(individual: Mapping[str, Any], environments: Mapping[str, Any]) -> Any:
    """A multi-environment individual's ``consolidated_fitness`` in the last environment, None
    counting as −∞ (Revolve tag frontiers2020's ``_compare_maj_fitness``)."""
    value = getattr(individual[_last(environments)], "consolidated_fitness", None)
    return -math.inf if value is None else value


def _last(environments: Mapping[str, Any]) -> str:
    if not environments:
        raise ValueError("environments is empty")
    return list(environments)[-1]


def tournament_selection(
    population: Sequence[T],
    environments: Mapping[str, Any] | int | None = None,
    k: int = 2,
    rng: random.Random | None = None,
) -> T:
    """The best of ``k`` individuals drawn uniformly *with replacement* (ties: the first
    drawn); a fitness of None counts as −∞.

    ``tournament_selection(population, k)`` (Revolve master) compares ``fitness``;
    ``tournament_selection(population, environments, k)`` (tag frontiers2020: ``environments``
    a mapping) compares the last environment's ``consolidated_fitness``."""
    envs = environments
    if envs is not None and not isinstance(envs, Mapping):  # master's (population, k, rng)
        if isinstance(k, random.Random):
            rng = k
        elif k != 2:
            raise TypeError(f"tournament_selection: k given twice ({envs} and {k})")
        envs, k = None, envs
    if not population:
        raise ValueError("tournament_selection: the population is empty")
    if k < 1:
        raise ValueError(f"tournament_selection: k must be at least 1, got {k}")
    rng = default_rng(rng)
    key: Callable[[Any], Any] = (
        fitness_key if envs is None else lambda individual: consolidated_key(individual, envs)
    )
    best = population[rng.randrange(len(population))]
    for _ in range(k - 1):
        candidate = population[rng.randrange(len(population))]
        if key(candidate) > key(best):
            best = candidate
    return best


def tournament_without_replacement(
    population: Sequence[T], k: int = 4, rng: random.Random | None = None
) -> T:
    """The best of ``k`` *distinct* individuals drawn uniformly (ties: the one drawn last), as
    tol-revolve's offline evolution chose a parent (``offline_evolve.py`` ``select_parent``:
    ``sorted(random.sample(parents, k), key=fitness)[-1]``); a fitness of None counts as −∞.
    Needs at least ``k`` individuals, where `tournament_selection` draws with replacement."""
    if k < 1:
        raise ValueError(f"tournament_without_replacement: k must be at least 1, got {k}")
    if len(population) < k:
        raise ValueError(
            f"tournament_without_replacement: a tournament of {k} needs {k} individuals, "
            f"got {len(population)}"
        )
    drawn = default_rng(rng).sample(list(population), k)
    return sorted(drawn, key=fitness_key)[-1]  # stable: of equal fitness, the last drawn


def tournament_parents_without_replacement(
    population: Sequence[T], k: int = 4, rng: random.Random | None = None
) -> list[T]:
    """Two parents as tol-revolve's offline and online evolution chose them (``select_parents``):
    the first wins a `tournament_without_replacement` of ``k`` among all, the second one among
    the others. So the second tournament is drawn from the population without the first
    parent, where `multiple_selection` redraws a whole tournament that returned it again.
    Needs at least ``k + 1`` individuals."""
    if len(population) < k + 1:
        raise ValueError(
            f"tournament_parents_without_replacement: two tournaments of {k} (the second "
            f"without the first winner) need {k + 1} individuals, got {len(population)}"
        )
    rng = default_rng(rng)
    first = tournament_without_replacement(population, k, rng=rng)
    second = tournament_without_replacement([i for i in population if i is not first], k, rng)
    return [first, second]


def random_selection(population: Sequence[T], rng: random.Random | None = None) -> T:
    """One individual drawn uniformly, whatever its fitness (a no-selection baseline)."""
    if not population:
        raise ValueError("random_selection: the population is empty")
    return population[default_rng(rng).randrange(len(population))]


def random_parents(population: Sequence[T], rng: random.Random | None = None) -> list[T]:
    """Two distinct individuals drawn uniformly, whatever their fitness: tol-revolve's offline
    baseline (``--disable-selection``: ``random.sample(parents, 2)``)."""
    if len(population) < 2:
        raise ValueError(f"random_parents: needs 2 individuals, got {len(population)}")
    return default_rng(rng).sample(list(population), 2)


MAX_REDRAWS = 1_000_000
"""Consecutive draws of already chosen individuals after which `multiple_selection` gives up:
a random selector gets there with negligible probability, a deterministic one at once."""


def multiple_selection(
    population: Sequence[T],
    selection_size: int,
    selection_function: Callable[..., T],
    environments: Mapping[str, Any] | random.Random | None = None,
    rng: random.Random | None = None,
) -> list[T]:
    """``selection_size`` *distinct* individuals, in the order chosen, as Revolve chose them:
    ``selection_function(population)`` is called on the whole population again and again, and
    an individual it returns that was chosen already is drawn again. (So a deterministic
    selector, which returns the same individual every time, cannot be used: after
    `MAX_REDRAWS` fruitless draws this raises ValueError, where Revolve looped for ever.)
    ``rng`` is passed to the selector when it takes one and is the ambient stream while it
    runs. Given ``environments`` (a mapping: tag frontiers2020's form), the selector is called
    as ``selection_function(population, environments)``."""
    if isinstance(environments, random.Random):  # Revolve master's form with rng positional
        environments, rng = None, environments
    extra = () if environments is None else (environments,)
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
        candidate = call_with_rng(selection_function, members, *extra, rng=rng)
        # by identity, in C (a large population's parents are drawn a child at a time)
        if not any(map(is_, members, repeat(candidate))):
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
