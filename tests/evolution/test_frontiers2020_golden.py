"""The multi-environment population against Revolve itself (tag
``paper/frontiers2020_plasticoding``, ae99a098): its ``Population.consolidate_fitness`` for every
front, and its ``tournament_selection``, ``multiple_selection`` and
``steady_state_population_management`` after ``random.seed(s)``, on the same individuals
(`tests/data/revolve_golden/frontiers2020_population/README.md` says how the cases were made).
"""

from __future__ import annotations

import asyncio
import json
import random
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import pytest

from pyrevolve.evolution.fronts import consolidate
from pyrevolve.evolution.individual import Individual
from pyrevolve.evolution.pop_management.steady_state import steady_state_population_management
from pyrevolve.evolution.population import Population, PopulationConfig
from pyrevolve.evolution.population.environments import EnvironmentsPopulation
from pyrevolve.evolution.selection import multiple_selection, tournament_selection

DATA = Path(__file__).resolve().parents[1] / "data" / "revolve_golden" / "frontiers2020_population"


def cases(name: str) -> list[dict[str, Any]]:
    return json.loads((DATA / f"{name}.json").read_text())


CONSOLIDATE = cases("consolidate_fitness")
TOURNAMENTS = cases("tournament_selection")
MULTIPLE = cases("multiple_selection")
STEADY = cases("steady_state")


def test_the_golden_set_is_complete() -> None:
    assert (len(CONSOLIDATE), len(TOURNAMENTS), len(MULTIPLE), len(STEADY)) == (300, 96, 90, 54)
    fronts = {(len(c["environments"]), c["front"]) for c in CONSOLIDATE}
    for environments in (2, 3):
        assert {f for n, f in fronts if n == environments} == {
            None,
            "slaves",
            "total_slaves",
            "masters",
            "total_masters",
        }
    assert any(None in row for c in CONSOLIDATE for row in c["fitness"])  # missing fitness
    assert any(c["initial_consolidated"] is not None for c in CONSOLIDATE)


def population(environments: list[str], front: str | None) -> EnvironmentsPopulation:
    conf = PopulationConfig(
        population_size=1,
        genotype_constructor=lambda conf, robot_id: None,
        genotype_conf=None,
        fitness_function=lambda robot_manager, robot: 0.0,
        mutation_operator=lambda genotype, conf: genotype,
        mutation_conf=None,
        crossover_operator=None,
        crossover_conf=None,
        selection=lambda individuals: individuals[0],
        parent_selection=None,
        population_management=steady_state_population_management,
        population_management_selector=tournament_selection,
        evaluation_time=1.0,
        experiment_name="golden",
        environments={e: 0.03 for e in environments},
        front=front,
    )
    queue = SimpleNamespace(test_robot=None)
    made = Population(conf, {e: queue for e in environments})
    assert isinstance(made, EnvironmentsPopulation)
    return made


def member(environments: list[str], row: list[Any], initial: Any) -> dict[str, Individual]:
    out = {}
    for environment, fitness in zip(environments, row, strict=True):
        individual = Individual(genotype=None)
        individual.fitness, individual.consolidated_fitness = fitness, initial
        out[environment] = individual
    return out


@pytest.mark.parametrize("index", range(len(CONSOLIDATE)))
def test_consolidated_fitness_is_the_tags(index: int) -> None:
    case = CONSOLIDATE[index]
    environments, expected = case["environments"], case["consolidated"]
    members = [member(environments, row, case["initial_consolidated"]) for row in case["fitness"]]
    asyncio.run(population(environments, case["front"]).consolidate_fitness(members))
    got = [{e: m[e].consolidated_fitness for e in environments} for m in members]
    assert got == expected
    for got_row, expected_row in zip(got, expected, strict=True):  # ints stay ints
        for e in environments:
            assert type(got_row[e]) is type(expected_row[e])
    values = consolidate(case["fitness"], case["front"])
    if values is not None:
        assert values == [row[environments[-1]] for row in expected]


def selection_population(case: dict[str, Any]) -> list[dict[str, Individual]]:
    environments, last = case["environments"], case["environments"][-1]
    individuals = []
    for value, others in zip(case["values"], case["others"], strict=True):
        one = {e: Individual(genotype=None) for e in environments}
        one[last].consolidated_fitness = value
        for environment, other in others.items():
            one[environment].consolidated_fitness = other
        individuals.append(one)
    return individuals


def envs(case: dict[str, Any]) -> dict[str, float]:
    return {e: 0.03 for e in case["environments"]}


@pytest.mark.parametrize("case", TOURNAMENTS, ids=[f"seed{c['seed']}" for c in TOURNAMENTS])
def test_tournament_selection_is_the_tags(case: dict[str, Any]) -> None:
    individuals = selection_population(case)
    rng = random.Random(case["seed"])
    picks = [
        individuals.index(tournament_selection(individuals, envs(case), case["k"], rng=rng))
        for _ in case["picks"]
    ]
    assert picks == case["picks"]


@pytest.mark.parametrize("case", MULTIPLE, ids=[f"seed{c['seed']}" for c in MULTIPLE])
def test_multiple_selection_is_the_tags(case: dict[str, Any]) -> None:
    individuals = selection_population(case)
    chosen = multiple_selection(
        individuals,
        case["size"],
        tournament_selection,
        envs(case),
        rng=random.Random(case["seed"]),
    )
    assert [individuals.index(c) for c in chosen] == case["chosen"]


@pytest.mark.parametrize("case", STEADY, ids=[f"seed{c['seed']}" for c in STEADY])
def test_steady_state_management_is_the_tags(case: dict[str, Any]) -> None:
    individuals = selection_population(case)
    conf = SimpleNamespace(population_size=case["population_size"], environments=envs(case))
    survivors = steady_state_population_management(
        individuals, tournament_selection, conf, rng=random.Random(case["seed"])
    )
    assert [individuals.index(s) for s in survivors] == case["survivors"]
