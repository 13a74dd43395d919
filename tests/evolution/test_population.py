"""Individuals, PopulationConfig and Population with fake evaluators: elitism, parents,
reproducibility (however evaluations are run, and after a resume), body rejection."""

from __future__ import annotations

import asyncio
import dataclasses
import itertools
import random
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import pytest

from pyrevolve.evolution.individual import Individual
from pyrevolve.evolution.pop_management import (
    generational_population_management,
    truncation_population_management,
)
from pyrevolve.evolution.population import BatchEvaluator, Population, PopulationConfig
from pyrevolve.evolution.selection import fitness_key, multiple_selection, tournament_selection
from pyrevolve.genotype.direct_tree import (
    DirectTreeCrossoverConfig,
    DirectTreeGenotype,
    DirectTreeGenotypeConfig,
    TreeNode,
    direct_tree_crossover,
    direct_tree_mutation,
    random_tree,
)
from pyrevolve.genotype.direct_tree.tree import BRICK, CORE, HINGE
from pyrevolve.revolve_bot import RevolveBot

SEED = 7
GCONF = DirectTreeGenotypeConfig(
    max_parts=14,
    min_parts=4,
    init_n_parts_mu=7,
    init_n_parts_sigma=2,
    mutation_p_duplicate_subtree=0.5,
    mutation_p_delete_subtree=0.5,
    mutation_p_swap_subtree=0.5,
    mutation_p_mutate_oscillators=0.5,
    mutation_p_mutate_oscillator=0.5,
    seed=SEED,
)
GENERATIONS = 5


def hinge_fitness(robot: RevolveBot) -> float:
    """A deterministic stand-in for a simulation: hinges, plus a little for the weights."""
    weights = robot.brain.weights  # type: ignore[union-attr]
    return len(robot.hinges()) + sum(weights) / (10 * len(weights))


def fitness_function(robot_manager: Any, robot: RevolveBot) -> float:
    return hinge_fitness(robot)


@dataclass
class FakeEvaluator:
    """A `BatchEvaluator` that computes the results in reverse order, yielding in between."""

    seen: list[Individual] = field(default_factory=list)
    batches: list[list[Any]] = field(default_factory=list)

    async def evaluate_many(
        self, jobs: Sequence[tuple[Individual, RevolveBot]]
    ) -> list[tuple[float, dict[str, Any]]]:
        self.batches.append([ind.id for ind, _ in jobs])
        self.seen.extend(ind for ind, _ in jobs)
        results: list[Any] = [None] * len(jobs)
        for i in reversed(range(len(jobs))):
            await asyncio.sleep(0)
            results[i] = (hinge_fitness(jobs[i][1]), {"hinges": len(jobs[i][1].hinges())})
        return results


@dataclass
class FakeQueue:
    """Revolve's SimulatorQueue interface; evaluations finish in a scrambled order."""

    seen: list[Individual] = field(default_factory=list)
    calls: list[tuple[Any, Any]] = field(default_factory=list)

    def test_robot(self, individual: Individual, robot: Any, conf: Any, fitness_fun: Any) -> Any:
        self.seen.append(individual)
        self.calls.append((conf, fitness_fun))

        async def run() -> tuple[Any, None]:
            await asyncio.sleep(0.001 * ((int(individual.id) * 7) % 3))
            return fitness_fun(None, robot), None

        return asyncio.ensure_future(run())


def make_conf(**changes: Any) -> PopulationConfig:
    settings: dict[str, Any] = {
        "population_size": 6,
        "genotype_constructor": random_tree,
        "genotype_conf": GCONF,
        "fitness_function": fitness_function,
        "mutation_operator": direct_tree_mutation,
        "mutation_conf": GCONF,
        "crossover_operator": direct_tree_crossover,
        "crossover_conf": DirectTreeCrossoverConfig(0.8),
        "selection": lambda individuals: tournament_selection(individuals, 2),
        "parent_selection": lambda individuals: multiple_selection(
            individuals, 2, tournament_selection
        ),
        "population_management": truncation_population_management,
        "population_management_selector": None,
        "evaluation_time": 10.0,
        "experiment_name": "test",
        "seed": SEED,
    }
    settings.update(changes)
    return PopulationConfig(**settings)


async def evolve(conf: PopulationConfig, evaluator: Any, generations: int) -> list[Population]:
    population = Population(conf, evaluator)
    await population.init_pop()
    history = [population]
    for gen in range(1, generations + 1):
        population = await population.next_gen(gen)
        history.append(population)
    return history


def snapshot(individuals: Sequence[Individual]) -> list[tuple[Any, ...]]:
    return [(i.id, i.genotype.to_text(), i.fitness, i.parents) for i in individuals]


@pytest.fixture(scope="module")
def run() -> tuple[list[Population], FakeEvaluator]:
    evaluator = FakeEvaluator()
    return asyncio.run(evolve(make_conf(), evaluator, GENERATIONS)), evaluator


# --- Individual -----------------------------------------------------------------------------
def test_individual_fields_id_and_repr() -> None:
    genotype = random_tree(GCONF, 5)
    individual = Individual(genotype)
    assert (individual.fitness, individual.parents, individual.phenotype) == (None, None, None)
    assert individual.failed_eval_attempt_count == 0
    assert individual.behavioural_measurements is None and individual.objectives is None
    assert individual.id == 5 and repr(individual) == "Individual_5(None)"
    robot = individual.develop()
    assert individual.phenotype is robot and robot.id == "robot_5"
    individual.fitness = 1.5
    assert individual.id == 5 and repr(individual) == "Individual_5(1.5)"
    assert Individual(None, robot).id == "robot_5"


# --- PopulationConfig -----------------------------------------------------------------------
def test_config_defaults() -> None:
    conf = make_conf()
    assert conf.offspring_size == conf.population_size == 6
    assert (conf.next_robot_id, conf.grace_time, conf.objective_functions) == (1, 0.0, None)
    assert conf.experiment_management is None
    assert make_conf(grace_time=2.0).total_evaluation_time == 12.0


@pytest.mark.parametrize(
    ("changes", "error", "message"),
    [
        ({"population_size": 0}, ValueError, "population_size must be at least 1"),
        ({"offspring_size": 0}, ValueError, "offspring_size must be at least 1"),
        ({"population_size": 2.5}, TypeError, "population_size must be an integer"),
        ({"objective_functions": [fitness_function]}, ValueError, "exactly one of"),
        ({"fitness_function": None}, ValueError, "exactly one of"),
        ({"parent_selection": None}, TypeError, "parent_selection"),
        ({"crossover_operator": None, "selection": None}, TypeError, "selection"),
        ({"evaluation_time": 0}, ValueError, "evaluation_time must be a finite, positive"),
        ({"grace_time": -1}, ValueError, "grace_time"),
        ({"mutation_operator": 3}, TypeError, "mutation_operator must be callable"),
        (
            {"population_management": generational_population_management, "offspring_size": 4},
            ValueError,
            r"offspring_size \(4\) must equal population_size \(6\)",
        ),
    ],
)
def test_config_is_validated_eagerly(
    changes: dict[str, Any], error: type[Exception], message: str
) -> None:
    with pytest.raises(error, match=message):
        make_conf(**changes)


def test_generational_with_mismatched_sizes_is_a_clear_error() -> None:
    with pytest.raises(ValueError, match="must equal population_size"):
        make_conf(population_management=generational_population_management, offspring_size=3)
    conf = make_conf(population_management=generational_population_management)
    assert conf.offspring_size == 6
    with pytest.raises(ValueError, match="3 offspring for a population of 6"):
        generational_population_management([object()] * 6, [object()] * 3)


def test_population_needs_an_evaluator() -> None:
    with pytest.raises(TypeError, match="needs a way to evaluate robots"):
        Population(make_conf(), None)
    assert isinstance(FakeEvaluator(), BatchEvaluator)
    assert Population(make_conf(), FakeEvaluator()).evaluator is not None
    assert Population(make_conf(next_robot_id=40), FakeQueue()).next_robot_id == 40


# --- evolution --------------------------------------------------------------------------------
def test_mu_plus_lambda_never_loses_its_best(run: tuple[list[Population], FakeEvaluator]) -> None:
    history, _ = run
    best = [max(fitness_key(i) for i in p.individuals) for p in history]
    assert len(history) == GENERATIONS + 1
    assert all(len(p.individuals) == 6 for p in history)
    assert all(a <= b for a, b in itertools.pairwise(best))
    assert best[-1] > best[0]  # and it does improve


def test_ids_count_up_and_offspring_record_their_parents(
    run: tuple[list[Population], FakeEvaluator],
) -> None:
    history, evaluator = run
    ids = [i.id for i in evaluator.seen]
    assert sorted(ids) == list(range(1, 6 * (GENERATIONS + 1) + 1))
    assert evaluator.batches[0] == [1, 2, 3, 4, 5, 6]
    assert history[-1].next_robot_id == 6 * (GENERATIONS + 1) + 1
    by_gen = {g: [i for i in evaluator.seen if (i.id - 1) // 6 == g] for g in range(6)}
    assert all(i.parents is None for i in by_gen[0])
    for gen in range(1, GENERATIONS + 1):
        previous = {i.id for i in history[gen - 1].individuals}
        for child in by_gen[gen]:
            assert child.parents is not None and len(set(child.parents)) == 2
            assert set(child.parents) <= previous
            assert child.fitness == hinge_fitness(child.phenotype)
            assert child.behavioural_measurements == {"hinges": len(child.phenotype.hinges())}


def test_same_seed_same_experiment_however_evaluated(
    run: tuple[list[Population], FakeEvaluator],
) -> None:
    history, evaluator = run
    queue = FakeQueue()
    again = asyncio.run(evolve(make_conf(), queue, GENERATIONS))
    assert snapshot(sorted(queue.seen, key=lambda i: i.id)) == snapshot(
        sorted(evaluator.seen, key=lambda i: i.id)
    )
    assert [snapshot(p.individuals) for p in again] == [snapshot(p.individuals) for p in history]
    assert all(f is fitness_function for _, f in queue.calls)
    other, conf = FakeEvaluator(), dataclasses.replace(GCONF, seed=SEED + 1)
    asyncio.run(evolve(make_conf(seed=SEED + 1, genotype_conf=conf, mutation_conf=conf), other, 1))
    assert snapshot(other.seen) != snapshot(evaluator.seen[:12])


def reload(individual: Individual) -> Individual:
    """An individual as a resumed run reads it back: genotype text and fitness."""
    copy = Individual(DirectTreeGenotype.from_text(individual.genotype.to_text()))
    copy.develop()
    copy.fitness, copy.parents = individual.fitness, individual.parents
    return copy


def test_a_resumed_run_regenerates_the_same_individuals(
    run: tuple[list[Population], FakeEvaluator],
) -> None:
    history, evaluator = run
    by_id = {i.id: i for i in evaluator.seen}
    # crash during generation 2, after offspring 13 and 14 were stored
    survivors = [reload(i) for i in history[1].individuals]
    random.Random(3).shuffle(survivors)  # reloaded in another order
    population = Population(make_conf(), FakeEvaluator(), next_robot_id=15)
    population.individuals = survivors
    resumed = asyncio.run(population.next_gen(2, [reload(by_id[13]), reload(by_id[14])]))
    assert snapshot(resumed.individuals) == snapshot(history[2].individuals)
    made = population.evaluator.seen  # type: ignore[union-attr]
    assert snapshot(made) == snapshot([by_id[i] for i in range(15, 19)])
    assert resumed.next_robot_id == 19


def test_without_crossover_children_copy_one_parent_without_changing_it() -> None:
    conf = make_conf(crossover_operator=None, population_size=4)
    evaluator = FakeEvaluator()

    async def go() -> None:
        population = Population(conf, evaluator=evaluator)
        await population.init_pop()
        texts = {i.id: i.genotype.to_text() for i in population.individuals}
        await population.next_gen(1)
        assert {i.id: i.genotype.to_text() for i in population.individuals} == texts

    asyncio.run(go())
    children = evaluator.seen[4:]
    assert all(len(c.parents or []) == 1 and c.genotype.id == c.id for c in children)


# --- evaluation paths -------------------------------------------------------------------------
def folded_individual(robot_id: int) -> Individual:
    """A body whose third brick overlaps the core."""
    tree = TreeNode(
        CORE,
        "core",
        0,
        {1: TreeNode(BRICK, "a", 0, {2: TreeNode(BRICK, "b", 0, {2: TreeNode(HINGE, "c")})})},
    )
    individual = Individual(DirectTreeGenotype(robot_id, tree))
    individual.develop()
    return individual


def test_self_intersecting_bodies_get_no_fitness_and_are_not_simulated() -> None:
    evaluator = FakeEvaluator()
    population = Population(make_conf(), evaluator=evaluator)
    bad, good = folded_individual(1), Individual(random_tree(GCONF, 2))
    good.develop()
    asyncio.run(population.evaluate([bad, good], 0))
    assert bad.fitness is None and bad.behavioural_measurements is None
    assert evaluator.batches == [[2]]
    assert good.fitness == hinge_fitness(good.phenotype)
    assert good.phenotype.simulation_boundaries is not None
    queue = FakeQueue()
    assert asyncio.run(Population(make_conf(), queue).evaluate_single_robot(bad)) == (None, None)
    assert queue.seen == []


def test_analyzer_queue_decides_rejection() -> None:
    class Analyzer:
        def __init__(self) -> None:
            self.seen: list[Any] = []

        async def test_robot(self, individual: Individual, conf: Any) -> tuple[int, Any]:
            self.seen.append(individual.id)
            return (1 if individual.id == 2 else 0), "bbox"

    analyzer, queue = Analyzer(), FakeQueue()
    population = Population(make_conf(), queue, analyzer)
    individuals = [Individual(random_tree(GCONF, i)) for i in (1, 2)]
    for i in individuals:
        i.develop()
    asyncio.run(population.evaluate(individuals, 0))
    assert analyzer.seen == [1, 2] and [i.id for i in queue.seen] == [1]
    assert individuals[1].fitness is None and individuals[0].fitness is not None
    assert individuals[0].phenotype.simulation_boundaries == "bbox"
    conf, fitness_fun = queue.calls[0]
    assert conf is population.conf and fitness_fun is fitness_function


def test_objective_functions_fill_objectives() -> None:
    def hinges(rm: Any, robot: RevolveBot) -> float:
        return float(len(robot.hinges()))

    def modules(rm: Any, robot: RevolveBot) -> float:
        return float(robot.size())

    conf = make_conf(fitness_function=None, objective_functions=[hinges, modules])
    individual = Individual(random_tree(GCONF, 3))
    individual.develop()
    asyncio.run(Population(conf, FakeQueue()).evaluate([individual], 0))
    robot = individual.phenotype
    assert individual.objectives == [len(robot.hinges()), robot.size()]
    assert individual.fitness is None


def test_experiment_management_hooks_are_called() -> None:
    class Recorder:
        def __init__(self) -> None:
            self.calls: list[tuple[str, Any]] = []

        def export_genotype(self, individual: Individual) -> None:
            self.calls.append(("genotype", individual.id))

        def export_phenotype(self, individual: Individual) -> None:
            self.calls.append(("phenotype", individual.id))

        def export_fitness(self, individual: Individual) -> None:
            self.calls.append(("fitness", individual.id))

        def export_behavior_measures(self, robot_id: Any, measures: Any) -> None:
            self.calls.append(("behaviour", robot_id))

    recorder = Recorder()
    population = Population(
        make_conf(population_size=2, experiment_management=recorder), FakeEvaluator()
    )
    asyncio.run(population.init_pop())
    made = [("genotype", 1), ("phenotype", 1), ("genotype", 2), ("phenotype", 2)]
    assert recorder.calls[:4] == made
    assert sorted(recorder.calls[4:]) == [
        ("behaviour", 1),
        ("behaviour", 2),
        ("fitness", 1),
        ("fitness", 2),
    ]
