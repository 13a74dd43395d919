"""Tournament and multiple selection, and the two population-management schemes."""

from __future__ import annotations

import random
from collections import Counter
from dataclasses import dataclass

import pytest

from pyrevolve.evolution.pop_management import (
    generational_population_management,
    steady_state_population_management,
)
from pyrevolve.evolution.selection import fitness_key, multiple_selection, tournament_selection
from pyrevolve.genotype.random_streams import using_rng


@dataclass(eq=False)
class Ind:
    id: int
    fitness: float | None


def population(n: int = 6) -> list[Ind]:
    return [Ind(i, float(i)) for i in range(n)]


def test_tournament_returns_the_best_of_k_draws_with_replacement() -> None:
    pop = population()
    rng = random.Random(3)
    picks = Counter(tournament_selection(pop, 2, rng=rng).id for _ in range(3000))
    # P(best of two draws = i) = ((i+1)² − i²)/36: rises with fitness, the worst is rare
    assert picks[5] > picks[3] > picks[0] > 0
    assert abs(picks[5] / 3000 - 11 / 36) < 0.03
    assert tournament_selection(pop, 1000, rng=rng).id == 5
    assert tournament_selection([pop[2]], 5, rng=rng) is pop[2]  # with replacement


def test_tournament_counts_missing_fitness_as_minus_infinity() -> None:
    pop = [Ind(0, None), Ind(1, -5.0), Ind(2, float("nan"))]
    assert tournament_selection(pop, 500, rng=random.Random(1)).id == 1
    assert tournament_selection([Ind(0, None)], 3).id == 0


def test_tournament_is_reproducible_and_checks_its_arguments() -> None:
    pop = population()
    a = [tournament_selection(pop, 2, rng=random.Random(8)).id for _ in range(5)]
    b = [tournament_selection(pop, 2, rng=random.Random(8)).id for _ in range(5)]
    assert a == b
    # no rng and no ambient stream: random.Random(0) each call, so the same choice
    assert len({tournament_selection(pop).id for _ in range(5)}) == 1
    with pytest.raises(ValueError, match="empty"):
        tournament_selection([])
    with pytest.raises(ValueError, match="k must be at least 1"):
        tournament_selection(pop, 0)


def test_multiple_selection_picks_distinct_individuals() -> None:
    pop = population(8)
    chosen = multiple_selection(pop, 5, tournament_selection, rng=random.Random(2))
    assert len(chosen) == 5 and len({id(c) for c in chosen}) == 5
    assert len(multiple_selection(pop, 8, tournament_selection, rng=random.Random(2))) == 8
    again = multiple_selection(pop, 5, tournament_selection, rng=random.Random(2))
    assert [c.id for c in again] == [c.id for c in chosen]


def test_multiple_selection_with_a_revolve_style_lambda_uses_the_stream() -> None:
    pop = population(8)

    def selector(individuals: list[Ind]) -> Ind:  # takes no rng, as Revolve's lambdas
        return tournament_selection(individuals, 2)

    a = multiple_selection(pop, 4, selector, rng=random.Random(5))
    b = multiple_selection(pop, 4, selector, rng=random.Random(5))
    assert [i.id for i in a] == [i.id for i in b]
    with using_rng(random.Random(5)):
        c = multiple_selection(pop, 4, selector)
    assert [i.id for i in c] == [i.id for i in a]


def test_multiple_selection_errors_are_clear() -> None:
    with pytest.raises(
        ValueError, match="cannot select 3 distinct individuals from a population of 2"
    ):
        multiple_selection(population(2), 3, tournament_selection)
    pop = population(3)
    with pytest.raises(ValueError, match="not one of the individuals"):
        multiple_selection(pop, 2, lambda individuals: pop[0])


def test_multiple_selection_accepts_deterministic_selectors() -> None:
    pop = population(6)
    best = multiple_selection(pop, 3, lambda individuals: max(individuals, key=fitness_key))
    assert [i.id for i in best] == [5, 4, 3]


def test_steady_state_selects_len_old_survivors_from_old_and_new() -> None:
    old, new = population(4), [Ind(10 + i, 10.0 + i) for i in range(4)]
    survivors = steady_state_population_management(
        old,
        new,
        lambda pop, rng=None: tournament_selection(pop, 200, rng=rng),
        rng=random.Random(1),
    )
    assert len(survivors) == 4 and len({id(s) for s in survivors}) == 4
    assert {s.id for s in survivors} == {10, 11, 12, 13}  # strong pressure keeps the best


def test_generational_returns_the_offspring_and_checks_sizes() -> None:
    old, new = population(3), population(3)
    assert generational_population_management(old, new, tournament_selection) == new
    with pytest.raises(ValueError, match="2 offspring for a population of 3"):
        generational_population_management(old, new[:2])
