"""`Population`: make, vary, evaluate and select individuals, one generation at a time
(Revolve's ``pyrevolve/evolution/population/population.py``).

Reproducibility: ids count up from ``next_robot_id`` and every random draw comes from a stream
named by the experiment seed, a purpose and the id it concerns
(`pyrevolve.genotype.random_streams`): ``("genotype", robot_id)`` for the initial genotypes,
``("parents" | "selection" | "crossover" | "mutation", child_id)`` for each child and
``("survivors", gen_num)`` for survivor selection. Selection draws from the individuals sorted
by id, so neither the order in which evaluations finish nor the order in which a resumed run
reloads its individuals changes anything: the same seed gives the same individuals, serially,
on many workers, or resumed after a crash (``next_gen(gen_num, recovered_individuals)`` makes
only the missing children, with the ids and streams they had).

Evaluation goes through one of:

* a `BatchEvaluator` (``evaluator=``, or passed as ``simulator_queue``): ``await
  evaluator.evaluate_many([(individual, robot), ...])`` returns ``[(fitness, measures), ...]``
  in the same order; the evaluator knows its fitness function and evaluation time;
* a Revolve ``SimulatorQueue``: ``await simulator_queue.test_robot(individual, robot, conf,
  fitness_function)`` per robot, all queued at once.

Before either, a body that intersects itself (``analyzer_queue.test_robot(individual, conf)``
→ ``(collisions, bounding_box)``, or `pyrevolve.revolve_bot.analyzer.analyze` without one)
gets fitness None and is not simulated; otherwise its bounding box becomes
``robot.simulation_boundaries``. With ``objective_functions``, a list returned as "fitness"
is stored in ``individual.objectives`` (fitness stays None).

When ``conf.experiment_management`` is set, its Revolve hooks are called if it has them:
``export_genotype(individual)``, ``export_phenotype(individual)`` (when an individual is made),
``export_behavior_measures(id, measures)`` and ``export_fitness(individual)`` (when evaluated).

With ``conf.environments`` set (the plasticoding paper's runs, Revolve tag
``paper/frontiers2020_plasticoding``), ``Population(...)`` is an
`pyrevolve.evolution.population.environments.EnvironmentsPopulation`: one individual per
environment for each genotype, one simulator queue per environment.
"""

from __future__ import annotations

import asyncio
import copy
import inspect
import logging
import numbers
from collections.abc import AsyncIterator, Awaitable, Callable, Generator, Mapping, Sequence
from typing import Any, Protocol, runtime_checkable

from ...genotype.random_streams import accepts_keyword, call_with_rng, rng_for
from ...revolve_bot.analyzer import analyze
from ...revolve_bot.revolve_bot import RevolveBot
from ..individual import Individual
from .population_config import PopulationConfig

__all__ = ["BatchEvaluator", "EvaluationResult", "Loaded", "Population", "as_child"]

logger = logging.getLogger("revolve")

EvaluationResult = tuple[Any, Any]  # (fitness or None [or objective values], measures or None)


@runtime_checkable
class BatchEvaluator(Protocol):
    """Evaluates many robots at once (serially, on a process pool, on a cluster...)."""

    async def evaluate_many(
        self, jobs: Sequence[tuple[Individual, RevolveBot]]
    ) -> Sequence[EvaluationResult]:
        """One ``(fitness, behavioural_measurements)`` per job, in the order of ``jobs``."""
        ...


class _Objectives:
    """A fitness function returning the values of several objective functions."""

    def __init__(self, functions: Sequence[Callable[..., Any]]):
        self.functions = list(functions)

    def __call__(self, robot_manager: Any, robot: Any) -> list[Any]:
        return [f(robot_manager, robot) for f in self.functions]


def _id_key(individual: Any) -> tuple[int, int, str]:
    value = individual.id
    if isinstance(value, int) and not isinstance(value, bool):
        return (0, value, "")
    return (1, 0, str(value))


def canonical_order(
    individuals: Sequence[Any], reference: Callable[[Any], Individual] | None = None
) -> list[Any]:
    """The individuals sorted by id (integers first, then the rest as text); ``reference``
    gives the `Individual` whose id counts (a multi-environment individual's)."""
    if reference is None:
        return sorted(individuals, key=_id_key)
    return sorted(individuals, key=lambda i: _id_key(reference(i)))


def _analyzer_and_next_id(analyzer_queue: Any, next_robot_id: int | None) -> tuple[Any, Any]:
    """Revolve's later ``Population(conf, simulator_queue, next_robot_id)``: an integer in the
    analyzer queue's place is the next robot id."""
    if isinstance(analyzer_queue, numbers.Integral) and not isinstance(analyzer_queue, bool):
        if next_robot_id is not None:
            raise TypeError(
                f"Population got next_robot_id twice ({analyzer_queue} in the analyzer "
                f"queue's place and {next_robot_id})"
            )
        return None, int(analyzer_queue)
    return analyzer_queue, next_robot_id


def _evaluation_backend(simulator_queue: Any, evaluator: Any) -> tuple[Any, BatchEvaluator | None]:
    """``(simulator_queue, evaluator)`` checked: a queue with ``test_robot``, or a
    `BatchEvaluator` (given as either)."""
    if (
        evaluator is None
        and not hasattr(simulator_queue, "test_robot")
        and isinstance(simulator_queue, BatchEvaluator)
    ):
        evaluator, simulator_queue = simulator_queue, None
    if evaluator is not None and not isinstance(evaluator, BatchEvaluator):
        raise TypeError(f"evaluator {evaluator!r} has no evaluate_many(jobs) method")
    if simulator_queue is not None and not hasattr(simulator_queue, "test_robot"):
        raise TypeError(f"simulator_queue {simulator_queue!r} has no test_robot method")
    if evaluator is None and simulator_queue is None:
        raise TypeError(
            "a Population needs a way to evaluate robots: a simulator_queue (with "
            "test_robot) or an evaluator (with evaluate_many)"
        )
    return simulator_queue, evaluator


class Population:
    """``Population(conf, simulator_queue, analyzer_queue=None, next_robot_id=None, *,
    evaluator=None)``; ``next_robot_id`` defaults to ``conf.next_robot_id``.

    Revolve's later form ``Population(conf, simulator_queue, next_robot_id)`` works too: an
    integer in the analyzer queue's place is the next robot id (an analyzer queue is never an
    integer, so the two forms cannot be confused). With ``conf.environments`` set this makes
    an `EnvironmentsPopulation` (``simulator_queue``: one queue per environment).
    """

    def __new__(cls, conf: PopulationConfig, *args: Any, **kwargs: Any) -> Any:
        if cls is Population and getattr(conf, "environments", None) is not None:
            from .environments import EnvironmentsPopulation

            cls = EnvironmentsPopulation
        return super().__new__(cls)

    def __init__(
        self,
        conf: PopulationConfig,
        simulator_queue: Any = None,
        analyzer_queue: Any = None,
        next_robot_id: int | None = None,
        *,
        evaluator: BatchEvaluator | None = None,
    ):
        analyzer_queue, next_robot_id = _analyzer_and_next_id(analyzer_queue, next_robot_id)
        self.simulator_queue, self.evaluator = _evaluation_backend(simulator_queue, evaluator)
        self._setup(conf, analyzer_queue, next_robot_id)

    def _setup(
        self, conf: PopulationConfig, analyzer_queue: Any, next_robot_id: int | None
    ) -> None:
        self.conf = conf
        self.analyzer_queue = analyzer_queue
        self.individuals: list[Any] = []
        self.next_robot_id = conf.next_robot_id if next_robot_id is None else next_robot_id

    def __repr__(self) -> str:
        return f"Population({len(self.individuals)} individuals, next id {self.next_robot_id})"

    # --- making individuals -----------------------------------------------------------------
    def _take_id(self) -> int:
        robot_id = self.next_robot_id
        self.next_robot_id += 1
        return robot_id

    def _hook(self, name: str, *args: Any) -> None:
        hook = getattr(self.conf.experiment_management, name, None)
        if callable(hook):
            hook(*args)

    def _new_individual(self, genotype: Any, parents: list[Any] | None = None) -> Individual:
        individual = Individual(genotype)
        individual.parents = parents
        if self.conf.measure_individuals:
            individual.develop_and_measure()
        else:
            individual.develop()
        self._hook("export_genotype", individual)
        self._hook("export_phenotype", individual)
        return individual

    def _new_genotype(self, robot_id: int) -> Any:
        conf = self.conf
        rng = rng_for(conf.seed, "genotype", robot_id)
        return call_with_rng(conf.genotype_constructor, conf.genotype_conf, robot_id, rng=rng)

    def _reference(self, member: Any) -> Individual:
        """The `Individual` that stands for a population member (itself here)."""
        return member

    def _crossover_arguments(self, parents: list[Any]) -> tuple[Any, ...]:
        return (parents, self.conf.genotype_conf, self.conf.crossover_conf)

    def _offspring(self, pool: list[Any], child_id: int) -> Any:
        conf, seed = self.conf, self.conf.seed
        if conf.crossover_operator is not None:
            assert conf.parent_selection is not None
            rng = rng_for(seed, "parents", child_id)
            parents = list(call_with_rng(conf.parent_selection, pool, rng=rng))
            extra = (
                {"child_id": child_id}
                if accepts_keyword(conf.crossover_operator, "child_id")
                else {}
            )
            genotype = call_with_rng(
                conf.crossover_operator,
                *self._crossover_arguments(parents),
                rng=rng_for(seed, "crossover", child_id),
                **extra,
            )
            parents = [self._reference(p) for p in parents]
        else:
            assert conf.selection is not None
            rng = rng_for(seed, "selection", child_id)
            parent = self._reference(call_with_rng(conf.selection, pool, rng=rng))
            parents, genotype = [parent], parent.genotype
        genotype = as_child(genotype, child_id, [p.genotype for p in parents])
        mutated = call_with_rng(
            conf.mutation_operator,
            genotype,
            conf.mutation_conf,
            rng=rng_for(seed, "mutation", child_id),
        )
        if mutated is not None:  # Revolve's operators may mutate in place and return None
            genotype = mutated
        _set_id(genotype, child_id)
        return self._new_individual(genotype, parents=[p.id for p in parents])

    # --- generations ------------------------------------------------------------------------
    async def init_pop(self, recovered_individuals: Sequence[Individual] = ()) -> None:
        """Create and evaluate ``population_size - len(recovered)`` new individuals; the
        recovered ones come first."""
        recovered = list(recovered_individuals)
        missing = self.conf.population_size - len(recovered)
        if missing < 0:
            raise ValueError(
                f"{len(recovered)} recovered individuals for a population of "
                f"{self.conf.population_size}"
            )
        new = [self._new_individual(self._new_genotype(self._take_id())) for _ in range(missing)]
        await self._evaluate_new(recovered, new, 0)
        self.individuals = recovered + new
        await self._evaluated_population()

    async def _evaluate_new(self, recovered: list[Any], new: list[Any], gen_num: int) -> None:
        """Evaluate a generation's new members (those recovered were evaluated)."""
        await self.evaluate(new, gen_num)

    async def _evaluated_population(self) -> None:
        """Called once the initial population is evaluated (nothing to do here)."""

    def _canonical(self, individuals: Sequence[Any]) -> list[Any]:
        return canonical_order(individuals)

    async def _survivors(self, pool: list[Any], offspring: list[Any], gen_num: int) -> Any:
        """``population_management(pool, offspring, selector)``, drawing from the
        generation's stream."""
        conf = self.conf
        return call_with_rng(
            conf.population_management,
            pool,
            offspring,
            conf.population_management_selector,
            rng=rng_for(conf.seed, "survivors", gen_num),
        )

    async def next_gen(
        self, gen_num: int, recovered_individuals: Sequence[Individual] = ()
    ) -> Population:
        """The next generation: ``offspring_size - len(recovered)`` new children are made and
        evaluated, then ``population_management`` picks the survivors."""
        conf = self.conf
        if not self.individuals:
            raise RuntimeError("next_gen on an empty population: call init_pop first")
        recovered = list(recovered_individuals)
        assert conf.offspring_size is not None
        missing = conf.offspring_size - len(recovered)
        if missing < 0:
            raise ValueError(
                f"{len(recovered)} recovered offspring, but offspring_size is {conf.offspring_size}"
            )
        pool = self._canonical(self.individuals)
        if conf.random_offspring:  # random search: new robots, no parents
            new = [
                self._new_individual(self._new_genotype(self._take_id())) for _ in range(missing)
            ]
        else:
            new = [self._offspring(pool, self._take_id()) for _ in range(missing)]
        await self._evaluate_new(recovered, new, gen_num)
        survivors = await self._survivors(pool, self._canonical(recovered + new), gen_num)
        population = Population(
            conf,
            self.simulator_queue,
            self.analyzer_queue,
            self.next_robot_id,
            evaluator=self.evaluator,
        )
        population.individuals = list(survivors)
        return population

    # --- resuming (Revolve's recovery, through conf.experiment_management) -------------------
    def _management(self) -> Any:
        management = self.conf.experiment_management
        if management is None or not hasattr(management, "load_individual"):
            raise RuntimeError(
                "loading individuals needs conf.experiment_management (an ExperimentManagement)"
            )
        return management

    async def load_individual(self, robot_id: int | str) -> Individual:
        """Individual ``robot_id`` (or ``"robot_{id}"``) as the experiment folder recorded
        it (a coroutine, as in Revolve)."""
        return self._load(robot_id)

    def _load(self, robot_id: int | str) -> Individual:
        return self._management().load_individual(robot_id, self.conf)

    def load_snapshot(self, gen_num: int) -> Loaded:
        """The survivors of generation ``gen_num`` (those in its ``selectedpop`` folder)
        become the population; -1 (no snapshot yet) leaves it empty. Call it or await it."""
        self.individuals = [self._load(i) for i in self._management().snapshot_ids(gen_num)]
        return Loaded(self.individuals)

    async def load_pop(self, gen_num: int) -> None:
        """Revolve's later name of `load_snapshot` (a coroutine there)."""
        self.load_snapshot(gen_num)

    def load_offspring(
        self, last_snapshot: int, population_size: int, offspring_size: int, next_robot_id: int
    ) -> Loaded:
        """The individuals evaluated after snapshot ``last_snapshot`` (-1: none), i.e. ids
        ``population_size + last_snapshot·offspring_size + 1`` up to ``next_robot_id − 1``; the
        population continues with ``next_robot_id``. Call it or await it."""
        start = 0 if last_snapshot < 0 else population_size + last_snapshot * offspring_size
        individuals = [self._load(i) for i in range(start + 1, next_robot_id)]
        self.next_robot_id = next_robot_id
        return Loaded(individuals)

    # --- evaluation ---------------------------------------------------------------------------
    def _fitness_function(self, environment: str | None = None) -> Callable[..., Any]:
        """The fitness function (``conf.fitness_function[environment]`` when it is a
        mapping, as the tag frontiers2020 gave one per environment)."""
        if self.conf.objective_functions is not None:
            return _Objectives(self.conf.objective_functions)
        function = self.conf.fitness_function
        assert function is not None
        return function[environment] if isinstance(function, Mapping) else function

    async def _body_rejected(self, individual: Individual) -> bool:
        """True (and logged) when the body intersects itself; else store its bounding box."""
        robot = individual.phenotype
        if self.analyzer_queue is not None:
            collisions, bounding_box = await self.analyzer_queue.test_robot(individual, self.conf)
        elif isinstance(robot, RevolveBot):
            analysis = analyze(robot)
            collisions, bounding_box = analysis.intersections, analysis.bounding_box
        else:
            return False
        if collisions > 0:
            logger.info("discarding robot %s: %d self-intersections", individual.id, collisions)
            return True
        robot.simulation_boundaries = bounding_box
        return False

    async def evaluate_single_robot(self, individual: Individual) -> EvaluationResult:
        """``(fitness, behavioural_measurements)``, or ``(None, None)`` for a rejected body."""
        return await self._evaluate_one(
            individual, self.simulator_queue, self.evaluator, self._fitness_function()
        )

    async def _evaluate_one(
        self,
        individual: Individual,
        simulator_queue: Any,
        evaluator: BatchEvaluator | None,
        fitness_function: Callable[..., Any],
    ) -> EvaluationResult:
        if evaluator is not None:
            return (await self._evaluate_batch([individual], evaluator))[0]
        if await self._body_rejected(individual):
            return None, None
        return await simulator_queue.test_robot(
            individual, individual.phenotype, self.conf, fitness_function
        )

    async def _evaluate_batch(
        self, individuals: list[Individual], evaluator: BatchEvaluator
    ) -> list[EvaluationResult]:
        results: list[EvaluationResult] = [(None, None)] * len(individuals)
        accepted = [i for i, ind in enumerate(individuals) if not await self._body_rejected(ind)]
        if accepted:
            jobs = [(individuals[i], individuals[i].phenotype) for i in accepted]
            outputs = _one_result(await evaluator.evaluate_many(jobs), len(jobs))
            for i, output in zip(accepted, outputs, strict=True):
                results[i] = output
        return results

    async def _results(
        self,
        individuals: list[Individual],
        simulator_queue: Any,
        evaluator: BatchEvaluator | None,
        fitness_function: Callable[..., Any],
    ) -> AsyncIterator[tuple[Individual, EvaluationResult]]:
        """``(individual, result)`` in order, all evaluations started at once. A batch
        evaluator is awaited in the caller's own task (an interrupt raised inside it, Ctrl-C,
        leaves through the caller, not through a task nobody awaits any more); a simulator
        queue's evaluations run as tasks, each result given as soon as it is there."""
        if evaluator is not None:
            results = await self._evaluate_batch(individuals, evaluator)
            for pair in zip(individuals, results, strict=True):
                yield pair
            return
        pending = [
            asyncio.ensure_future(
                self._evaluate_one(individual, simulator_queue, None, fitness_function)
            )
            for individual in individuals
        ]
        async for pair in _in_order(individuals, pending):
            yield pair

    async def evaluate(self, new_individuals: Sequence[Individual], gen_num: int) -> None:
        """Evaluate ``new_individuals`` (all queued at once) and record the results."""
        individuals = list(new_individuals)
        results = self._results(
            individuals, self.simulator_queue, self.evaluator, self._fitness_function()
        )
        async for individual, (fitness, measures) in results:
            self._record(individual, fitness, measures, gen_num)
            self._hook("export_behavior_measures", individual.id, measures)
            self._hook("export_fitness", individual)

    def _record(self, individual: Individual, fitness: Any, measures: Any, gen_num: int) -> None:
        if isinstance(fitness, list | tuple):
            individual.objectives = list(fitness)
            individual.fitness = None
        else:
            individual.fitness = fitness
        individual.behavioural_measurements = measures
        if individual.phenotype is not None and hasattr(
            individual.phenotype, "_behavioural_measurements"
        ):
            individual.phenotype._behavioural_measurements = measures
        logger.info(
            "generation %d: individual %s has a fitness of %s",
            gen_num,
            individual.id,
            individual.fitness,
        )


class Loaded(list[Individual]):
    """Individuals a ``load_*`` call has read. Revolve's tutorial-era scripts use the list as
    returned; its later scripts ``await`` these calls, which gives the same list."""

    def __await__(self) -> Generator[Any, None, Loaded]:
        yield from ()
        return self


async def _in_order(
    individuals: list[Individual], pending: list[Awaitable[EvaluationResult]]
) -> AsyncIterator[tuple[Individual, EvaluationResult]]:
    """``(individual, result)`` as each result in turn is there; if one fails, the others are
    cancelled (or, done already, their outcome dropped)."""
    try:
        for individual, result in zip(individuals, pending, strict=True):
            yield individual, await result
    finally:
        for result in pending:
            if not isinstance(result, asyncio.Future):
                continue
            if not result.done():
                result.cancel()
            elif not result.cancelled():
                result.exception()  # retrieved: no "exception was never retrieved" later


def _one_result(results: Any, expected: int) -> list[EvaluationResult]:
    out = [tuple(r) for r in results]
    if len(out) != expected:
        raise RuntimeError(f"the evaluator returned {len(out)} results for {expected} robots")
    for r in out:
        if len(r) != 2:
            raise RuntimeError(f"an evaluation result must be (fitness, measures), got {r!r}")
    return out  # type: ignore[return-value]


def _set_id(genotype: Any, new_id: Any) -> None:
    if getattr(genotype, "id", None) != new_id:
        genotype.id = new_id


def as_child(genotype: Any, child_id: int, parent_genotypes: list[Any]) -> Any:
    """``genotype`` with id ``child_id``, copied first when it is a parent's own object (Revolve
    renamed and mutated the parent's genotype in place)."""
    if any(genotype is g for g in parent_genotypes):
        clone = getattr(genotype, "clone", None)
        if callable(clone):
            try:
                takes_id = len(inspect.signature(clone).parameters) >= 1
            except (TypeError, ValueError):
                takes_id = False
            genotype = clone(child_id) if takes_id else clone()
        else:
            genotype = copy.deepcopy(genotype)
    _set_id(genotype, child_id)
    return genotype
