"""Tournament and multiple selection, and the two population-management schemes."""

from __future__ import annotations

import random
from collections import Counter
from dataclasses import dataclass

import pytest

from pyrevolve.evolution import selection
from pyrevolve.evolution.pop_management import (
    generational_population_management,
    steady_state_population_management,
    truncation_population_management,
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


def test_multiple_selection_errors_are_clear(monkeypatch: pytest.MonkeyPatch) -> None:
    with pytest.raises(
        ValueError, match="cannot select 3 distinct individuals from a population of 2"
    ):
        multiple_selection(population(2), 3, tournament_selection)
    pop = population(3)
    with pytest.raises(ValueError, match="not one of the individuals"):
        multiple_selection(pop, 2, lambda individuals: Ind(99, 0.0))
    # a deterministic selector never gives a second individual: Revolve looped for ever
    monkeypatch.setattr(selection, "MAX_REDRAWS", 50)
    with pytest.raises(ValueError, match="a deterministic selector cannot pick distinct"):
        multiple_selection(pop, 2, lambda individuals: max(individuals, key=fitness_key))


def test_multiple_selection_redraws_from_the_whole_population_as_revolve() -> None:
    """Revolve draws again from everyone until a new individual comes up, so after the middle
    one of fitness 0, 1, 2 a k=2 tournament picks the best with P = (5/9) / (6/9) = 5/6 (from
    the two left it would be 3/4). P(first 1, then 2) = 3/9 · 5/6 = 0.2778 (not 0.25);
    P(first 0, then 2) = 1/9 · 5/8 = 0.0694 (not 0.0833)."""
    pop = [Ind(i, float(i)) for i in range(3)]
    rng = random.Random(2026)
    n = 20_000
    pairs = [
        tuple(i.id for i in multiple_selection(pop, 2, tournament_selection, rng=rng))
        for _ in range(n)
    ]
    assert pairs.count((1, 2)) / n == pytest.approx(15 / 54, abs=0.01)
    assert pairs.count((0, 2)) / n == pytest.approx(5 / 72, abs=0.006)


def test_truncation_keeps_the_fittest_len_old_ties_by_id() -> None:
    old = [Ind(1, 1.0), Ind(2, 5.0), Ind(3, None)]
    new = [Ind(4, 5.0), Ind(5, 2.0), Ind(6, 0.5)]
    survivors = truncation_population_management(old, new)
    assert [i.id for i in survivors] == [2, 4, 5]


def test_steady_state_selects_len_old_survivors_from_old_and_new() -> None:
    old, new = population(4), [Ind(10 + i, 10.0 + i) for i in range(4)]
    kept_best = 0
    for seed in range(200):
        survivors = steady_state_population_management(
            old,
            new,
            lambda pop, rng=None: tournament_selection(pop, 3, rng=rng),
            rng=random.Random(seed),
        )
        assert len(survivors) == 4 and len({id(s) for s in survivors}) == 4
        assert all(any(s is p for p in (*old, *new)) for s in survivors)
        kept_best += any(s.id == 13 for s in survivors)
    # the fittest of 8 wins a 3-tournament with P = 1 - (7/8)^3 = 0.33 per draw: it is among
    # the 4 survivors far more often than a uniform pick would keep it (1/2)
    assert kept_best / 200 > 0.8


def test_generational_returns_the_offspring_and_checks_sizes() -> None:
    old, new = population(3), population(3)
    assert generational_population_management(old, new, tournament_selection) == new
    with pytest.raises(ValueError, match="2 offspring for a population of 3"):
        generational_population_management(old, new[:2])
