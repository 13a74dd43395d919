"""`EnvironmentsPopulation`: the plasticoding paper's evolution in several environments at once
(Revolve tag ``paper/frontiers2020_plasticoding``, ``pyrevolve/evolution/population.py``).

``Population(conf, simulator_queues, analyzer_queue, next_robot_id)`` with ``conf.environments``
set (``{'plane': 0.03, 'tilted5': 0.1}``) makes one of these. Each member is a dict environment
→ `Individual`: one genotype, copied and developed in each environment (a plastic genotype
develops differently in each), evaluated there by that environment's queue
(``simulator_queues[environment]``) with that environment's fitness function
(``conf.fitness_function[environment]`` when it is a mapping). After each generation's
evaluations the fitnesses are consolidated into the last environment's
``consolidated_fitness`` (`pyrevolve.evolution.fronts`, ``conf.front``), which the tag's
selection (``tournament_selection(individuals, environments, k)``) compares.

As in the tag, ``conf.experiment_management`` (an `EnvironmentsExperimentManagement`) gets the
tag's hooks with the environment: ``export_phenotype(individual, environment)``,
``export_fitness(individual, environment)``, ``export_individual(individual, environment)``
(the pickles a resume loads), and so on. Everything else (ids, named random streams, the
analyzer's check, evaluation, the resume calls) is `Population`'s: the same seed gives the same
run, resumed or not.
"""

from __future__ import annotations

import copy
import inspect
import logging
import os
from collections.abc import Mapping, Sequence
from typing import Any

from ...genotype.random_streams import call_with_rng, rng_for
from ..fronts import consolidate
from ..individual import Individual
from .population import (
    EvaluationResult,
    Population,
    _analyzer_and_next_id,
    _evaluation_backend,
    canonical_order,
)
from .population_config import PopulationConfig

__all__ = ["EnvironmentsPopulation", "Member"]

logger = logging.getLogger("revolve")

Member = dict[str, Individual]  # one individual per environment


def _takes_environments(function: Any) -> bool:
    """Whether a crossover operator takes the tag's ``(environments, parents, genotype_conf,
    crossover_conf)``: four positional arguments besides ``rng`` and ``child_id``, or any
    number."""
    try:
        parameters = inspect.signature(function).parameters.values()
    except (TypeError, ValueError):
        return True
    positional = 0
    for p in parameters:
        if p.kind is p.VAR_POSITIONAL:
            return True
        if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD) and p.name not in (
            "rng",
            "child_id",
        ):
            positional += 1
    return positional >= 4


class EnvironmentsPopulation(Population):
    """A population whose members are dicts environment → `Individual` (see the module)."""

    def __init__(
        self,
        conf: PopulationConfig,
        simulator_queue: Mapping[str, Any] | None = None,
        analyzer_queue: Any = None,
        next_robot_id: int | None = None,
        *,
        evaluator: Mapping[str, Any] | None = None,
    ):
        assert conf.environments is not None
        analyzer_queue, next_robot_id = _analyzer_and_next_id(analyzer_queue, next_robot_id)
        queues = simulator_queue if simulator_queue is not None else evaluator
        if not isinstance(queues, Mapping):
            raise TypeError(
                "a multi-environment population needs one simulator queue (or evaluator) per "
                f"environment, {{environment: queue}}; got {queues!r}"
            )
        missing = [e for e in conf.environments if e not in queues]
        if missing:
            raise TypeError(f"no simulator queue for environment {', '.join(missing)}")
        self.backends = {e: _evaluation_backend(queues[e], None) for e in conf.environments}
        self.simulator_queue = simulator_queue
        self.evaluator = evaluator
        self._setup(conf, analyzer_queue, next_robot_id)

    @property
    def environments(self) -> list[str]:
        assert self.conf.environments is not None
        return list(self.conf.environments)

    @property
    def last_environment(self) -> str:
        """The reference environment (the tag's ``list(environments)[-1]``)."""
        return self.environments[-1]

    def _reference(self, member: Any) -> Individual:
        return member[self.last_environment] if isinstance(member, Mapping) else member

    def _canonical(self, individuals: Sequence[Any]) -> list[Any]:
        return canonical_order(individuals, self._reference)

    def _crossover_arguments(self, parents: list[Any]) -> tuple[Any, ...]:
        conf = self.conf
        if _takes_environments(conf.crossover_operator):
            return (conf.environments, parents, conf.genotype_conf, conf.crossover_conf)
        references = [self._reference(p) for p in parents]
        return (references, conf.genotype_conf, conf.crossover_conf)

    # --- making members -----------------------------------------------------------------------
    def _new_individual(self, genotype: Any, parents: list[Any] | None = None) -> Member:
        """The tag's ``_new_individual``: a copy of the genotype per environment, developed
        there; the first environment's genotype is exported, then each environment's
        phenotype, pictures, measures and pickle."""
        member: Member = {}
        for environment in self.environments:
            individual = Individual(copy.deepcopy(genotype))
            individual.parents = parents
            individual.develop_and_measure(environment)
            member[environment] = individual
            if len(member) == 1:
                self._hook("export_genotype", individual)
        for environment, individual in member.items():
            self._hook("export_phenotype", individual, environment)
            pictures = os.path.join("data_fullevolution", environment, "phenotype_images")
            self._hook("export_phenotype_images", pictures, individual)
            self._hook("export_phenotype_measurements", individual, environment)
            self._hook("export_individual", individual, environment)
        return member

    def _load(self, robot_id: int | str) -> Member:
        """Member ``robot_id`` as pickled; one whose pickle is broken is made anew with that
        id and no fitness (as the tag did)."""
        member = self._management().load_individual(robot_id, self.conf)
        if member is None:
            number = int(str(robot_id).removeprefix("robot_"))
            member = self._new_individual(self._new_genotype(number))
        return member

    # --- generations --------------------------------------------------------------------------
    async def _evaluate_new(self, recovered: list[Any], new: list[Any], gen_num: int) -> None:
        for environment in self.environments:  # recovered members may be half evaluated
            await self.evaluate(recovered + new, gen_num, environment)

    async def _evaluated_population(self) -> None:
        await self.consolidate_fitness(self.individuals)

    async def _survivors(self, pool: list[Any], offspring: list[Any], gen_num: int) -> Any:
        """The tag's: consolidate old and new together, then
        ``population_management(selection_pool, selector, conf)`` (or ``(old, new, conf)``
        without a selector)."""
        conf = self.conf
        selection_pool = pool + offspring
        await self.consolidate_fitness(selection_pool)
        rng = rng_for(conf.seed, "survivors", gen_num)
        if conf.population_management_selector is not None:
            arguments = (selection_pool, conf.population_management_selector, conf)
        else:
            arguments = (pool, offspring, conf)
        return call_with_rng(conf.population_management, *arguments, rng=rng)

    async def consolidate_fitness(self, individuals: Sequence[Member]) -> None:
        """Each member's ``consolidated_fitness`` in the last environment, from its fitness in
        every environment (`pyrevolve.evolution.fronts.consolidate` with ``conf.front``);
        exported with the member's last-environment pickle."""
        last = self.last_environment
        table = [[member[e].fitness for e in self.environments] for member in individuals]
        values = consolidate(table, self.conf.front)
        if values is not None:
            for member, value in zip(individuals, values, strict=True):
                member[last].consolidated_fitness = value
        for member in individuals:
            self._hook("export_consolidated_fitness", member[last])
            self._hook("export_individual", member[last], last)

    # --- evaluation ---------------------------------------------------------------------------
    async def evaluate_single_robot(  # type: ignore[override]
        self, individual: Individual, environment: str
    ) -> EvaluationResult:
        """``(fitness, behavioural_measurements)`` of ``individual`` in ``environment``."""
        queue, evaluator = self.backends[environment]
        fitness_function = self._fitness_function(environment)
        return await self._evaluate_one(individual, queue, evaluator, fitness_function)

    async def evaluate(  # type: ignore[override]
        self,
        new_individuals: Sequence[Member],
        gen_num: int,
        environment: str,
        type_simulation: str = "evolve",
    ) -> None:
        """Evaluate in ``environment`` the members not evaluated there yet (all queued at
        once); each result is recorded as it comes, and with ``type_simulation`` ``'evolve'``
        exported (behaviour, fitness, pickle); ``'watch'`` only runs them."""
        individuals = [m[environment] for m in new_individuals if not m[environment].evaluated]
        for individual in individuals:
            logger.info(f"Evaluating individual (gen {gen_num}) {individual.id} ...")
            individual.evaluated = True
        queue, evaluator = self.backends[environment]
        fitness_function = self._fitness_function(environment)
        results = self._results(individuals, queue, evaluator, fitness_function)
        async for individual, (fitness, measures) in results:
            self._record(individual, fitness, measures, gen_num)
            if type_simulation == "evolve":
                robot_id = individual.phenotype_id
                self._hook("export_behavior_measures", robot_id, measures, environment)
                self._hook("export_fitness", individual, environment)
                self._hook("export_individual", individual, environment)
