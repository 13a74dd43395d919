"""tol-revolve's offline selection rules: tournaments without replacement (the second parent's
among the others), random parents, and random survivors (the no-fitness baseline)."""

from __future__ import annotations

import random
from collections import Counter
from dataclasses import dataclass

import pytest

from pyrevolve.evolution.pop_management import random_population_management
from pyrevolve.evolution.selection import (
    multiple_selection,
    random_parents,
    random_selection,
    tournament_parents_without_replacement,
    tournament_selection,
    tournament_without_replacement,
)
from pyrevolve.genotype.random_streams import using_rng


@dataclass(eq=False)
class Ind:
    id: int
    fitness: float | None


def population(n: int = 6) -> list[Ind]:
    return [Ind(i, float(i)) for i in range(n)]


def test_a_tournament_without_replacement_never_lets_the_worst_win() -> None:
    pop = population()
    rng = random.Random(5)
    picks = Counter(tournament_without_replacement(pop, 2, rng=rng).id for _ in range(6000))
    # the best of 2 distinct of 6: P(i) = i / C(6, 2), so 0 never wins and 5 wins a third
    assert picks[0] == 0
    for i in range(1, 6):
        assert abs(picks[i] / 6000 - i / 15) < 0.02
    # with replacement the worst wins when it is drawn twice (1/36)
    with_replacement = Counter(tournament_selection(pop, 2, rng=rng).id for _ in range(6000))
    assert with_replacement[0] > 60
    assert tournament_without_replacement(pop, 6, rng=rng).id == 5  # everyone: the best


def test_a_tournament_without_replacement_counts_none_as_minus_infinity_and_checks_size() -> None:
    pop = [Ind(0, None), Ind(1, -5.0), Ind(2, float("nan"))]
    assert tournament_without_replacement(pop, 3, rng=random.Random(1)).id == 1
    with pytest.raises(ValueError, match="a tournament of 4 needs 4 individuals, got 3"):
        tournament_without_replacement(pop, 4, rng=random.Random(1))
    with pytest.raises(ValueError, match="k must be at least 1"):
        tournament_without_replacement(pop, 0)


def test_ties_go_to_the_one_drawn_last_as_in_tol_revolve() -> None:
    pop = [Ind(i, 1.0) for i in range(5)]
    for seed in range(20):
        drawn = random.Random(seed).sample(pop, 3)
        assert tournament_without_replacement(pop, 3, rng=random.Random(seed)) is drawn[-1]


def test_the_second_parents_tournament_leaves_out_the_first() -> None:
    pop = population(5)
    rng = random.Random(2)

    def best_of_the_rest(first: Ind) -> Ind:
        return max((i for i in pop if i is not first), key=lambda i: i.fitness)

    for _ in range(200):
        first, second = tournament_parents_without_replacement(pop, 4, rng=rng)
        assert second is best_of_the_rest(first)  # all 4 others enter: their best wins

    def redrawn(individuals: list[Ind]) -> list[Ind]:  # the `tournament` rule, for contrast
        return multiple_selection(individuals, 2, lambda p: tournament_selection(p, 4), rng=rng)

    pairs = [redrawn(pop) for _ in range(400)]
    assert sum(second is best_of_the_rest(first) for first, second in pairs) < 380
    with pytest.raises(ValueError, match="need 5 individuals, got 4"):
        tournament_parents_without_replacement(pop[:4], 4, rng=rng)


def test_parent_choice_is_reproducible_from_the_stream() -> None:
    pop = population(8)

    def draws(seed: int) -> list[int]:
        rng = random.Random(seed)
        return [
            p.id for _ in range(10) for p in tournament_parents_without_replacement(pop, 3, rng)
        ]

    assert draws(4) == draws(4) and draws(4) != draws(5)
    with using_rng(random.Random(9)):  # no rng: the ambient stream, as the population sets it
        ambient = [p.id for p in tournament_parents_without_replacement(pop, 3)]
    assert ambient == [
        p.id for p in tournament_parents_without_replacement(pop, 3, random.Random(9))
    ]


def test_random_parents_are_two_distinct_individuals_whatever_their_fitness() -> None:
    pop = population(4)
    rng = random.Random(7)
    pairs = Counter(frozenset(p.id for p in random_parents(pop, rng=rng)) for _ in range(6000))
    assert all(len(pair) == 2 for pair in pairs)
    assert len(pairs) == 6  # every pair of 4, each about 1/6 of the time: fitness plays no part
    assert all(abs(n / 6000 - 1 / 6) < 0.02 for n in pairs.values())
    singles = Counter(random_selection(pop, rng=rng).id for _ in range(4000))
    assert all(abs(singles[i] / 4000 - 1 / 4) < 0.03 for i in range(4))
    with pytest.raises(ValueError, match="needs 2 individuals, got 1"):
        random_parents(pop[:1], rng=rng)
    with pytest.raises(ValueError, match="empty"):
        random_selection([], rng=rng)


def test_random_survivors_ignore_fitness() -> None:
    old, new = population(4), [Ind(i, 100.0 + i) for i in range(4, 8)]
    rng = random.Random(3)
    kept = Counter()
    for _ in range(4000):
        survivors = random_population_management(old, new, None, rng=rng)
        assert len(survivors) == 4 and len({s.id for s in survivors}) == 4
        assert all(any(s is i for i in old + new) for s in survivors)
        kept.update(s.id for s in survivors)
    # each of the 8 survives half the time: the much fitter children no more than the parents
    assert all(abs(kept[i] / 4000 - 0.5) < 0.03 for i in range(8))
    a = [s.id for s in random_population_management(old, new, rng=random.Random(1))]
    assert a == [s.id for s in random_population_management(old, new, rng=random.Random(1))]
    assert len(random_population_management(old, new[:1], rng=rng)) == 4  # μ+1 as well
