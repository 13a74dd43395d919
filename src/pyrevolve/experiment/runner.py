"""Run an experiment file: Revolve's Population on our evaluators, stored as it goes, resumable.

Resume is exact: every random choice is drawn from a stream keyed by (seed, purpose, id), so
re-running a generation regenerates the same offspring; those already evaluated are read from
the database instead of simulated again. Killing the process at any moment and running the same
command again therefore continues where it stopped and ends with the same experiment.

Ctrl-C (SIGINT) stops a run within moments: evaluations in flight are dropped, no database
write is cut in two, the experiment is recorded as ``interrupted`` and `RunInterrupted` says how
to resume; a second Ctrl-C exits at once (`pyrevolve.experiment.interrupts`). Only one run at a
time holds an experiment (`pyrevolve.experiment.run_lock`); a second is refused with
`ExperimentLocked`, naming the live run's host and PID. A database that cannot be written (a
full disk) ends the run with a `StorageError`: one line naming the file and the problem.
"""

from __future__ import annotations

import asyncio
import contextlib
import functools
import time
from collections.abc import Callable, Sequence
from dataclasses import replace
from typing import Any

from sqlalchemy.exc import OperationalError

from ..evolution import fitness as fitness_functions
from ..evolution.measures import BehaviouralMeasurements
from ..genotype.random_streams import call_with_rng, rng_for
from ..software import software_versions, warn_on_resume
from . import aggregates
from .config import ExperimentConfig
from .evaluation import Evaluation, SceneJob, SimulationSettings
from .evaluators import ClusterUnavailable, Evaluator, make_evaluator
from .genotypes import genotype_operators
from .interrupts import Interrupts, RunInterrupted
from .run_lock import ExperimentLocked, RunLock
from .safe_io import StorageError, storage_errors
from .storage import EnvironmentResult, ExperimentStore, IndividualRow, StoredIndividual

__all__ = [
    "ExperimentLocked",
    "ExperimentRun",
    "RunInterrupted",
    "StorageError",
    "run_experiment",
]

Reporter = Callable[[str], None]


def _make_evaluator_deaf_to_sigint(kind: str, **options: Any) -> Evaluator:
    """`make_evaluator`, with SIGINT blocked while it starts worker processes (and the threads
    that later start more: Dask's), which inherit that: a Ctrl-C sent to the whole process
    group, as a terminal sends it, then reaches only this process, which stops them. A Ctrl-C
    that came meanwhile is delivered when SIGINT is unblocked, as `RunInterrupted`."""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        return make_evaluator(kind, **options)
    from multiprocessing import resource_tracker

    with contextlib.suppress(OSError):  # first: starting it unblocks SIGINT again
        resource_tracker.ensure_running()
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    evaluator = None
    try:
        if kind == "process":
            from multiprocessing import forkserver

            with contextlib.suppress(OSError):  # the evaluator reports a pool that cannot start
                forkserver.ensure_running()  # its forked workers inherit the blocked SIGINT
        evaluator = make_evaluator(kind, **options)
    finally:
        try:
            signal.pthread_sigmask(signal.SIG_SETMASK, previous)  # a held-back Ctrl-C: now
        except RunInterrupted:
            if evaluator is not None:
                _abandon(evaluator)
                evaluator.close()
            raise
    return evaluator


def _abandon(evaluator: Evaluator) -> None:
    """After Ctrl-C the evaluations in flight are dropped: kill the worker processes now
    instead of waiting for their evaluations to end (`Evaluator.close` then tidies up)."""
    for worker in getattr(evaluator, "workers", ()):
        with contextlib.suppress(Exception):
            worker.process.kill()


class StoredEvaluator:
    """The population's batch evaluator: results come from the database when the individual
    was evaluated before (a resumed run), otherwise from the evaluator, and are stored at once.

    With ``environment`` (a run with ``simulation.environments``: one of these per
    environment, all on the same evaluator, ``settings`` with that environment's world) each
    result is the individual's evaluation there, stored as an `EnvironmentResult`; the
    individual's own row follows with its generation (`ExperimentRun._finish_generation`).

    With a scene whose companions come from the population, each job is a `SceneJob`: the
    robot with the companions drawn for it (stream ``(seed, "companions", id)``) from the
    others the batch evaluates and the ``members`` the generation is bred from, in id order,
    so a resumed run draws the same. A scene evaluation's rows (one per robot and object) are
    committed with the individual's row or environment result."""

    def __init__(
        self,
        store: ExperimentStore,
        evaluator: Evaluator,
        settings: SimulationSettings,
        on_result: Callable[[Any, bool], None] | None = None,
        interrupts: Interrupts | None = None,
        environment: str | None = None,
    ):
        self.store = store
        self.environment = environment
        self.interrupts = interrupts or Interrupts()
        self.evaluator = evaluator
        self.settings = settings
        self.generation = 0
        self.on_result = on_result
        self.evaluated = 0
        self.reused = 0
        self.members: Sequence[Any] = ()  # the population the generation is bred from

    async def evaluate_many(
        self, pairs: Sequence[tuple[Any, Any]]
    ) -> list[tuple[float | None, Any]]:
        results: list[tuple[float | None, Any] | None] = [None] * len(pairs)
        todo = []
        for i, (individual, _robot) in enumerate(pairs):
            stored = self._stored(individual.id)
            if stored is not None:
                self.reused += 1
                results[i] = (stored.fitness, _measures(stored.behaviour))
                if self.on_result is not None:
                    self.on_result(stored, True)
            else:
                todo.append(i)
        jobs = self._jobs(pairs, todo)

        def store_result(k: int, evaluation: Evaluation) -> None:
            i = todo[k]
            individual, robot = pairs[i]
            robot.measure_body()
            if self.environment is not None:
                self._store_environment_result(k, individual.id, evaluation, robot, jobs[k])
                return
            row = StoredIndividual(
                id=individual.id,
                generation=self.generation,
                genotype=individual.genotype.to_text(),
                phenotype=evaluation.phenotype or str(jobs[k]),
                parents=tuple(_parent_ids(individual)),
                fitness=evaluation.fitness,
                status=evaluation.status,
                message=evaluation.message,
                behaviour=evaluation.behaviour,
                morphology=robot._morphological_measurements.to_dict(),
                seconds=evaluation.seconds,
            )
            with self.interrupts.deferred():  # Ctrl-C waits for the row to be committed
                # committed (with its scene) before the next one is looked at
                self.store.save_individual(row, evaluation.scene)
            self.evaluated += 1
            results[i] = (evaluation.fitness, _measures(evaluation.behaviour))
            if self.on_result is not None:
                self.on_result(row, False)

        self._results, self._todo = results, todo
        # blocking is fine here: the population awaits this batch and nothing else runs
        self.evaluator.evaluate_many(jobs, self.settings, store_result)
        return [r for r in results if r is not None]

    def _jobs(self, pairs: Sequence[tuple[Any, Any]], todo: Sequence[int]) -> list[str]:
        """The jobs of the pairs ``todo`` indexes: each robot's YAML, a `SceneJob` with its
        companions when the scene draws them from the population."""
        jobs = [pairs[i][1].to_yaml() for i in todo]
        scene = self.settings.scene
        if scene is None or scene.companions is None or not scene.companions.from_population:
            return jobs
        pool = {individual.id: robot for individual, robot in pairs}
        for member in self.members:
            pool.setdefault(member.id, member.phenotype)
        ids = sorted(pool)
        texts: dict[int, str] = {}
        for k, i in enumerate(todo):
            own = pairs[i][0].id
            others = [j for j in ids if j != own]
            rng = rng_for(self.settings.seed, "companions", own)
            drawn = rng.sample(others, min(scene.companions.count, len(others)))
            for j in drawn:
                if j not in texts:
                    texts[j] = pool[j].to_yaml()
            jobs[k] = SceneJob(jobs[k], tuple((j, texts[j]) for j in drawn))
        return jobs

    def _stored(self, individual_id: int) -> Any:
        if self.environment is None:
            return self.store.individual(individual_id)
        return self.store.environment_result(individual_id, self.environment)

    def _store_environment_result(
        self, k: int, individual_id: int, evaluation: Evaluation, robot: Any, job: str
    ) -> None:
        assert self.environment is not None
        row = environment_result(individual_id, robot, self.environment, str(job), evaluation)
        with self.interrupts.deferred():
            self.store.save_environment_result(row, evaluation.scene)
        self.evaluated += 1
        self._results[self._todo[k]] = (evaluation.fitness, _measures(evaluation.behaviour))
        if self.on_result is not None:
            self.on_result(row, False)


def environment_result(
    individual_id: int,
    robot: Any,
    environment: str,
    job: str,
    evaluation: Evaluation | None = None,
) -> EnvironmentResult:
    """Individual ``individual_id``'s evaluation in ``environment`` (``robot``: as developed
    there) as stored; no ``evaluation``: its body was rejected before any simulation, its
    parts intersecting."""
    if evaluation is None:
        evaluation = Evaluation(None, "rejected", message="intersecting parts")
    return EnvironmentResult(
        id=individual_id,
        environment=environment,
        fitness=evaluation.fitness,
        status=evaluation.status,
        message=evaluation.message,
        phenotype=evaluation.phenotype or job,
        behaviour=evaluation.behaviour,
        morphology=robot._morphological_measurements.to_dict(),
        seconds=evaluation.seconds,
    )


class _Ranked:
    """A member of a run with environments (environment → `Individual`) as the one-world
    selection and survivor rules see it: its id and its consolidated fitness (the last
    environment's ``consolidated_fitness``, `pyrevolve.evolution.fronts`)."""

    __slots__ = ("fitness", "id", "member")

    def __init__(self, member: Any, last: str):
        self.member = member
        self.id = member[last].id
        self.fitness = member[last].consolidated_fitness


def _status(results: Sequence[EnvironmentResult]) -> str:
    """An individual's status over its environments: the worst (failed, rejected, ok)."""
    statuses = {r.status for r in results}
    return next((s for s in ("failed", "rejected") if s in statuses), "ok")


def _parent_ids(individual: Any) -> list[int]:
    return [p if isinstance(p, int) else p.id for p in (individual.parents or [])]


def _measures(behaviour: dict[str, Any]) -> Any:
    if not behaviour:
        return None
    try:
        return BehaviouralMeasurements.from_dict(behaviour)
    except (KeyError, TypeError, ValueError):
        return behaviour


class ExperimentRun:
    """An experiment being run (or resumed) from its configuration."""

    def __init__(
        self,
        config: ExperimentConfig,
        *,
        report: Reporter = print,
        progress: bool = True,
        evaluate_function: Any = None,
        resume_hint: str = "",
    ):
        """Opens (or creates) the experiment's database, holding its run lock from here to the
        end of `run` (`ExperimentLocked` if a live run holds it). ``resume_hint`` ends the line
        a Ctrl-C prints (default: "run it again to resume")."""
        self.config = config
        self.resume_hint = resume_hint or "run it again to resume"
        self.generation = 0  # the generation being made (for the Ctrl-C line)
        self.offspring: list[Any] = []  # a run with environments: the last generation's
        self.bred: dict[int, str] = {}  # and each genotype's text before development
        self.interrupts = Interrupts(self._stopped_at_once)
        self.report = report
        self.progress = progress
        self.settings = replace(config.simulation, seed=config.seed)
        self.evaluate_function = evaluate_function  # tests inject faulty evaluations here
        self.operators = genotype_operators(
            config.genotype,
            config.genotype_config,
            seed=config.seed,
            crossover_probability=config.population.crossover_probability,
            mutation_probability=config.population.mutation_probability,
        )
        self.novelty: Any = None  # selection: novelty (`pyrevolve.quality_diversity.novelty`)
        if config.population.selection == "novelty":
            from ..quality_diversity.novelty import NoveltySelection

            self.novelty = NoveltySelection(
                config.population.novelty, lambda i: self.store.individual(i)
            )
        config.output_dir.mkdir(parents=True, exist_ok=True)
        self.lock = RunLock(config.database_url, config.name, config.output_dir)
        self.lock.acquire()  # before the database is touched: no second run writes to it
        try:
            with storage_errors(config.database_url):
                self.store = ExperimentStore(
                    config.database_url, config.name, seed=config.seed, config=config.to_dict()
                )
        except BaseException:
            self.lock.release()
            raise

    def population_config(self, evaluator: StoredEvaluator) -> Any:
        from ..evolution.pop_management.generational import generational_population_management
        from ..evolution.pop_management.random_survivors import random_population_management
        from ..evolution.pop_management.truncation import truncation_population_management
        from ..evolution.population import PopulationConfig
        from ..evolution.selection import (
            multiple_selection,
            random_parents,
            random_selection,
            tournament_parents_without_replacement,
            tournament_selection,
            tournament_without_replacement,
        )

        c = self.config
        k = c.population.tournament_size
        ops = self.operators
        rule = c.population.parent_selection

        def selection(individuals: list[Any], rng: Any = None) -> Any:
            if rule == "random":
                return random_selection(individuals, rng=rng)
            if rule == "tournament_without_replacement":
                return tournament_without_replacement(individuals, k, rng=rng)
            return tournament_selection(individuals, k, rng=rng)

        def parent_selection(individuals: list[Any], rng: Any = None) -> list[Any]:
            if rule == "random":
                return random_parents(individuals, rng=rng)
            if rule == "tournament_without_replacement":
                return tournament_parents_without_replacement(individuals, k, rng=rng)
            return multiple_selection(individuals, 2, selection, rng=rng)

        # steady state: μ+λ keeping the best μ (truncation; ties by id); random: μ+λ keeping
        # μ drawn at random; generational: μ,λ
        management = {
            "generational": generational_population_management,
            "random": random_population_management,
        }.get(c.population.management, truncation_population_management)
        rules = (selection, parent_selection, management)
        if self.novelty is not None:  # the rules compare scores (novelty, with the fitness)
            rules = self.novelty.rules(*rules)
        constructor, mutation = ops.constructor, ops.mutation
        if c.environments:  # (new names: the rules above read `selection` when they run)
            rules = self._on_members(*rules)
            constructor, mutation = self._bred_texts(constructor, mutation)
        return PopulationConfig(
            population_size=c.population.size,
            genotype_constructor=constructor,
            genotype_conf=ops.conf,
            fitness_function=fitness_functions.get(c.simulation.fitness),
            mutation_operator=mutation,
            mutation_conf=ops.mutation_conf,
            crossover_operator=ops.crossover if c.population.crossover_probability > 0 else None,
            crossover_conf=ops.crossover_conf,
            selection=rules[0],
            parent_selection=rules[1],
            population_management=rules[2],
            population_management_selector=None,
            evaluation_time=c.simulation.evaluation_time,
            grace_time=c.simulation.grace_time,
            experiment_name=c.name,
            offspring_size=c.offspring_size,
            seed=c.seed,
            random_offspring=c.population.random_offspring,
            environments={name: e.z_start for name, e in c.environments.items()} or None,
            front=c.front,
        )

    def _on_members(self, selection: Any, parent_selection: Any, management: Any) -> Any:
        """The rules of `population_config` for members environment → `Individual`, compared
        by their consolidated fitness; the survivor rule also keeps each generation's
        offspring (``self.offspring``: their rows are stored with the generation)."""
        last = list(self.config.environments)[-1]

        def ranked(members: Sequence[Any]) -> list[_Ranked]:
            return [_Ranked(m, last) for m in members]

        def on_selection(members: list[Any], rng: Any = None) -> Any:
            return selection(ranked(members), rng=rng).member

        def on_parent_selection(members: list[Any], rng: Any = None) -> list[Any]:
            return [r.member for r in parent_selection(ranked(members), rng=rng)]

        def on_management(old: Any, new: Any, _conf: Any = None, rng: Any = None) -> list[Any]:
            self.offspring = list(new)  # the tag's (pool, offspring, conf) call
            return [r.member for r in management(ranked(old), ranked(new), None, rng=rng)]

        return on_selection, on_parent_selection, on_management

    def _bred_texts(self, constructor: Any, mutation: Any) -> tuple[Any, Any]:
        """The constructor and mutation, keeping the text of each genotype as bred
        (``self.bred``, by id): developing in an environment may change a genotype (a plastic
        one keeps the rules it expressed there), so the row stores, and a resume develops
        again, the genotype from before its development."""

        def construct(conf: Any, robot_id: int, rng: Any = None) -> Any:
            genotype = call_with_rng(constructor, conf, robot_id, rng=rng)
            self.bred[robot_id] = genotype.to_text()
            return genotype

        def mutate(genotype: Any, mutation_conf: Any, rng: Any = None) -> Any:
            mutated = call_with_rng(mutation, genotype, mutation_conf, rng=rng)
            self.bred[genotype.id] = (genotype if mutated is None else mutated).to_text()
            return mutated

        return construct, mutate

    def _environment_settings(self) -> dict[str, SimulationSettings]:
        """Each environment's settings: the run's, with that environment's world and z_start."""
        return {
            name: replace(self.settings, world=e.world, z_start=e.z_start)
            for name, e in self.config.environments.items()
        }

    def run(self) -> bool:
        """Run to the end; returns False if the experiment had already finished.

        Ctrl-C raises `RunInterrupted` (its message: where the run stopped and how to resume)
        with the experiment recorded as interrupted; a database that cannot be written raises
        `StorageError`. Either way the run lock is released and a rerun resumes."""
        url = self.config.database_url
        try:
            with self.interrupts, storage_errors(url):
                self.lock.acquire()
                if self.store.status == "interrupted":
                    self.store.set_status("running")
                try:
                    return self._run_to_the_end()
                except RunInterrupted:
                    raise RunInterrupted(self._stopped()) from None
        finally:
            self.lock.release()

    def _stopped(self) -> str:
        """The experiment is stopped by Ctrl-C: record that; the line that says so."""
        stored = ""
        with contextlib.suppress(Exception):  # a full disk, a lost server: the line still comes
            self.store.set_status("interrupted")
            stored = f" with {self._stored_count()} individuals stored"
        return (
            f"interrupted: experiment '{self.config.name}' stopped in generation "
            f"{self.generation}{stored}; {self.resume_hint}"
        )

    def _stored_count(self) -> int:
        return self.store.query(aggregates.count_individuals)

    def _stopped_at_once(self) -> str:
        """The line of a second Ctrl-C, which ends the process at once."""
        return (
            f"interrupted: experiment '{self.config.name}' stopped at once in generation "
            f"{self.generation}; {self.resume_hint}"
        )

    def _run_to_the_end(self) -> bool:
        if self.store.finished:
            self.report(
                f"experiment '{self.config.name}' has already finished "
                f"({self.config.database_url}); `revolve report {self.config.output_dir}` "
                f"shows its results"
            )
            return False
        self._record_software()
        e = self.config.evaluator
        options: dict[str, Any] = {"max_attempts": e.max_attempts}
        if self.evaluate_function is not None:
            options["function"] = self.evaluate_function
        elif self.config.learning.type != "none":
            options["function"] = functools.partial(_learn, learning=self.config.learning)
        if e.type == "dask":
            options["address"] = e.address
            options["cluster_wait"] = e.cluster_wait
        evaluator = _make_evaluator_deaf_to_sigint(
            e.type, workers=e.workers, timeout=e.timeout, **options
        )
        try:
            asyncio.run(self._run(evaluator))
        except (RunInterrupted, OperationalError):  # Ctrl-C, or the database cannot be written
            _abandon(evaluator)  # the evaluations in flight are dropped: no waiting for them
            raise
        except ClusterUnavailable as exc:  # the workers' failure, not the individuals'
            raise ClusterUnavailable(
                f"{exc}; experiment '{self.config.name}' stopped with everything evaluated "
                f"so far saved: run the same command again to continue it"
            ) from None
        finally:
            evaluator.close()
        self.store.mark_finished()
        return True

    def _record_software(self) -> None:
        """Record this session's software; warn when a resumed run's differs from the last."""
        current = software_versions()
        if not self.store.is_new:
            sessions = self.store.software_sessions()
            recorded = sessions[-1].versions if sessions else None
            warn_on_resume(f"experiment '{self.config.name}'", recorded, current)
        self.store.record_software(current)

    async def _run(self, evaluator: Evaluator) -> None:
        from ..evolution.individual import Individual
        from ..evolution.population import Population

        c = self.config
        counter = _Progress(self, c.population.size)
        batch = StoredEvaluator(
            self.store, evaluator, self.settings, counter.result, self.interrupts
        )
        batches = {  # a run with environments: one per environment, on the same evaluator
            name: StoredEvaluator(
                self.store, evaluator, settings, counter.result, self.interrupts, name
            )
            for name, settings in self._environment_settings().items()
        }
        jobs = max(1, len(batches))  # evaluations per individual
        population = Population(self.population_config(batch), None, evaluator=batches or batch)
        if c.population.algorithm == "map_elites":
            from ..quality_diversity.map_elites import MapElites

            await MapElites(self, population, batch, counter).run_to_the_end()
            return
        generations = self.store.generations()
        if generations and batches:
            last = generations[-1]
            gen_num = last.number
            population.individuals = self._resumed_members(population, generations)
            population.next_robot_id = 1 + c.population.size + gen_num * c.offspring_size
            self.report(
                f"resuming experiment '{c.name}' after generation {gen_num} "
                f"({self._stored_count()} individuals stored)"
            )
        elif generations:
            last = generations[-1]
            gen_num = last.number
            individuals = []
            for member in last.members:
                stored = self.store.individual(member)
                individual = Individual(self.operators.from_text(stored.genotype, member))
                individual.fitness = stored.fitness
                individual.parents = list(stored.parents)
                individual.develop()
                individuals.append(individual)
            population.individuals = individuals
            population.next_robot_id = 1 + c.population.size + gen_num * c.offspring_size
            if self.novelty is not None:
                self.novelty.resume(self.store, generations)
            self.report(
                f"resuming experiment '{c.name}' after generation {gen_num} "
                f"({self._stored_count()} individuals stored)"
            )
        else:
            gen_num = 0
            batch.generation = self.generation = 0
            counter.start(0, c.population.size * jobs)
            try:
                await population.init_pop()
            finally:
                counter.stop()
            self._finish_generation(0, population, counter)
        while gen_num < c.population.generations - 1:
            gen_num += 1
            batch.generation = self.generation = gen_num
            batch.members = population.individuals  # companions may come from them too
            for name, each in batches.items():
                each.generation = gen_num
                each.members = [member[name] for member in population.individuals]
            counter.start(gen_num, c.offspring_size * jobs)
            try:
                population = await population.next_gen(gen_num)
            finally:
                counter.stop()
            self._finish_generation(gen_num, population, counter)

    def _resumed_members(self, population: Any, generations: Sequence[Any]) -> list[Any]:
        """A run with environments resumed: the last generation's survivors, developed in
        each environment, with their fitness there and their consolidated fitness as that
        generation computed it (over its selection pool: the previous survivors and its
        offspring; generation 0: the initial population)."""
        from ..evolution.fronts import consolidate

        names = list(self.config.environments)
        last = generations[-1]
        pool = list(last.members)
        if last.number > 0:
            made = self.store.query(aggregates.summaries, IndividualRow.generation == last.number)
            pool = [*generations[-2].members, *(i.id for i in made)]
        results = self.store.query(aggregates.environment_fitnesses, pool, names)
        members = []
        for member_id in last.members:
            stored = self.store.individual(member_id)
            assert stored is not None  # a generation's members are stored before it
            genotype = self.operators.from_text(stored.genotype, member_id)
            member = population._new_individual(genotype, list(stored.parents))
            for name, individual in member.items():
                individual.fitness = results[member_id][name]
                individual.evaluated = True
            members.append(member)
        table = [[results[i][name] for name in names] for i in pool]
        value = dict(zip(pool, consolidate(table, self.config.front) or [], strict=True))
        for member in members:
            member[names[-1]].consolidated_fitness = value[member[names[-1]].id]
        return members

    def _made_in(self, number: int, members: Sequence[Any]) -> tuple[list[Any], list[Any]]:
        """A run with environments: the rows of the members generation ``number`` made, and
        their evaluations not stored yet (environments where their body was rejected)."""
        last = list(self.config.environments)[-1]
        rows, missing = [], []
        for member in members:
            results = []
            for name, individual in member.items():
                result = self.store.environment_result(individual.id, name)
                if result is None:  # rejected: never simulated there
                    robot = individual.phenotype
                    robot.measure_body()
                    result = environment_result(individual.id, robot, name, robot.to_yaml())
                    missing.append(result)
                results.append(result)
            reference, there = member[last], results[-1]
            rows.append(
                StoredIndividual(
                    id=reference.id,
                    generation=number,
                    genotype=self.bred.pop(reference.id, None) or reference.genotype.to_text(),
                    phenotype=there.phenotype,
                    parents=tuple(_parent_ids(reference)),
                    fitness=reference.consolidated_fitness,
                    status=_status(results),
                    message="; ".join(
                        f"{r.environment}: {r.message}" for r in results if r.message
                    ),
                    behaviour=there.behaviour,
                    morphology=there.morphology,
                    seconds=sum(r.seconds for r in results),
                )
            )
        return rows, missing

    def _finish_generation(self, number: int, population: Any, counter: _Progress) -> None:
        rows: list[Any] = []
        missing: list[Any] = []
        if self.config.environments:  # members environment -> Individual
            last = list(self.config.environments)[-1]
            made = population.individuals if number == 0 else self.offspring
            rows, missing = self._made_in(number, made)
            members = [m[last].id for m in population.individuals]
            fitnesses = [m[last].consolidated_fitness for m in population.individuals]
        else:
            members = [ind.id for ind in population.individuals]
            fitnesses = [ind.fitness for ind in population.individuals]
        records = []
        if self.novelty is not None:
            records = self.novelty.records(self.store.experiment_id, number, population.individuals)
        seconds = counter.stop()
        with self.interrupts.deferred():
            self.store.save_generation(
                number, members, fitnesses, counter.evaluated, seconds, rows, missing, records
            )
        values = [f for f in fitnesses if f is not None]
        rate = counter.evaluated / seconds if seconds > 0 else 0.0
        best = max(values) if values else float("nan")
        mean = sum(values) / len(values) if values else float("nan")
        worst = min(values) if values else float("nan")
        self.report(
            f"generation {number}: best {best:.4f}  mean {mean:.4f}  worst {worst:.4f}  "
            f"{counter.evaluated} evaluated ({rate:.1f}/s), {counter.reused} resumed, "
            f"{counter.failed} failed, {counter.rejected} rejected"
        )


def _learn(job: str, settings: SimulationSettings, learning: Any) -> Evaluation:
    from .learning import learn_and_evaluate

    return learn_and_evaluate(job, settings, learning)


class _Progress:
    """A progress bar per generation (rich, on stderr) plus counters for the summary line."""

    def __init__(self, run: ExperimentRun, size: int):
        self.run = run
        self.bar: Any = None
        self.task: Any = None

    def start(self, generation: int, total: int) -> None:
        self.evaluated = self.reused = self.failed = self.rejected = 0
        self.started = time.perf_counter()
        if self.run.progress:
            from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeElapsedColumn

            self.bar = Progress(
                "[progress.description]{task.description}",
                BarColumn(),
                MofNCompleteColumn(),
                TimeElapsedColumn(),
                transient=True,
            )
            self.bar.start()
            self.task = self.bar.add_task(f"generation {generation}", total=total)

    def result(self, row: StoredIndividual, reused: bool) -> None:
        if reused:
            self.reused += 1
        else:
            self.evaluated += 1
        self.failed += row.status == "failed"
        self.rejected += row.status == "rejected"
        if self.bar is not None:
            self.bar.advance(self.task)

    def stop(self) -> float:
        if self.bar is not None:
            self.bar.stop()
            self.bar = None
        return time.perf_counter() - self.started


def run_experiment(config: ExperimentConfig, **options: Any) -> ExperimentRun:
    run = ExperimentRun(config, **options)
    run.run()
    return run
