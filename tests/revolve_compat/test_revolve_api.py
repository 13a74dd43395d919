"""Revolve's public API as its scripts use it: module paths, the master and later signatures of
`Population`, awaitable loads, the later recovery-state calls, analyzer queue, pygazebo names."""

from __future__ import annotations

import asyncio
import subprocess
import sys
import textwrap
from dataclasses import dataclass, field
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import pytest

from pyrevolve.errors import DisconnectError, RevolveError
from pyrevolve.evolution import measures as evolution_measures
from pyrevolve.evolution.individual import Individual
from pyrevolve.evolution.pop_management.steady_state import steady_state_population_management
from pyrevolve.evolution.population import Population, PopulationConfig
from pyrevolve.evolution.selection import multiple_selection, tournament_selection
from pyrevolve.experiment_management import ExperimentManagement
from pyrevolve.genotype.direct_tree import (
    DirectTreeCrossoverConfig,
    DirectTreeGenotypeConfig,
    direct_tree_crossover,
    direct_tree_mutation,
    random_tree,
)
from pyrevolve.revolve_bot import RevolveBot

ROOT = Path(__file__).resolve().parents[2]
GCONF = DirectTreeGenotypeConfig(
    max_parts=10, min_parts=4, init_n_parts_mu=6, init_n_parts_sigma=2, seed=3
)
SIZE, OFFSPRING, GENERATIONS = 4, 2, 4


def hinges(robot_manager: Any, robot: Any) -> float:
    """A deterministic stand-in for a simulation."""
    weights = robot.brain.weights
    return len(robot.hinges()) + sum(weights) / (10 * len(weights))


@dataclass
class Queue:
    """Revolve's SimulatorQueue interface, answering at once."""

    seen: list[Any] = field(default_factory=list)

    def test_robot(self, individual: Any, robot: Any, conf: Any, fitness: Any) -> Any:
        self.seen.append(individual.id)

        async def result() -> tuple[float, None]:
            return fitness(None, robot), None

        return asyncio.ensure_future(result())


def conf(management: Any = None, **changes: Any) -> PopulationConfig:
    values: dict[str, Any] = {
        "population_size": SIZE,
        "genotype_constructor": random_tree,
        "genotype_conf": GCONF,
        "fitness_function": hinges,
        "mutation_operator": direct_tree_mutation,
        "mutation_conf": GCONF,
        "crossover_operator": direct_tree_crossover,
        "crossover_conf": DirectTreeCrossoverConfig(0.8),
        "selection": lambda individuals: tournament_selection(individuals, 2),
        "parent_selection": lambda individuals: multiple_selection(
            individuals, 2, tournament_selection
        ),
        "population_management": steady_state_population_management,
        "population_management_selector": tournament_selection,
        "evaluation_time": 10.0,
        "experiment_name": "api",
        "experiment_management": management,
        "offspring_size": OFFSPRING,
        "seed": 3,
    }
    values.update(changes)
    return PopulationConfig(**values)


def settings(folder: Path, name: str) -> SimpleNamespace:
    return SimpleNamespace(manager=str(folder / "manager.py"), experiment_name=name, run="1")


def record(population: Population) -> list[tuple[int, float | None]]:
    return sorted((i.id, i.fitness) for i in population.individuals)


# --- names and module paths ---------------------------------------------------------------


def test_revolves_module_paths_import() -> None:
    from pyrevolve.tol.manage import measures
    from pyrevolve.util import Time
    from pyrevolve.util.supervisor.analyzer_queue import AnalyzerQueue
    from pyrevolve.util.supervisor.simulator_queue import SimulatorQueue
    from pyrevolve.util.supervisor.simulator_simple_queue import SimulatorSimpleQueue

    assert SimulatorSimpleQueue is SimulatorQueue  # one implementation, two names
    assert measures.contacts is evolution_measures.contacts
    assert measures.BehaviouralMeasurements is evolution_measures.BehaviouralMeasurements
    assert float(Time(1, 5 * 10e8)) == 1.5
    assert AnalyzerQueue(1, None).n_cores == 1


def test_pygazebo_names_are_served_and_a_real_pygazebo_wins(tmp_path: Path) -> None:
    from pygazebo.connection import DisconnectError as from_connection
    from pygazebo.pygazebo import DisconnectError as from_pygazebo

    assert from_pygazebo is from_connection is DisconnectError
    assert issubclass(DisconnectError, ConnectionResetError)
    real = tmp_path / "pygazebo"
    real.mkdir()
    (real / "__init__.py").write_text("REAL = True\n")
    (real / "pygazebo.py").write_text("class DisconnectError(Exception):\n    pass\n")
    script = textwrap.dedent(
        """
        import pyrevolve, pygazebo
        from pygazebo.pygazebo import DisconnectError
        from pyrevolve.errors import DisconnectError as ours
        print(pygazebo.REAL, DisconnectError is ours)
        """
    )
    result = subprocess.run(
        [sys.executable, "-c", script],
        capture_output=True,
        text=True,
        env={"PYTHONPATH": str(tmp_path), "PATH": ""},
        timeout=60,
    )
    assert result.stdout.split() == ["True", "False"], result.stderr


def test_render_body_writes_png_or_pdf_by_the_extension(tmp_path: Path) -> None:
    robot = RevolveBot()
    robot.load_file(ROOT / "experiments" / "examples" / "yaml" / "spider.yaml")
    robot.render_body(tmp_path / "body.png")
    robot.render_brain(tmp_path / "brain.pdf")
    assert (tmp_path / "body.png").read_bytes()[:4] == b"\x89PNG"
    assert (tmp_path / "brain.pdf").read_bytes()[:5] == b"%PDF-"


# --- Population signatures -----------------------------------------------------------------


def test_population_takes_the_master_and_the_later_signature() -> None:
    queue = Queue()
    later = Population(conf(), queue, 7)  # Population(conf, simulator_queue, next_robot_id)
    assert later.next_robot_id == 7 and later.analyzer_queue is None
    master = Population(conf(), queue, None, 7)
    assert master.next_robot_id == 7
    with pytest.raises(TypeError, match="next_robot_id twice"):
        Population(conf(), queue, 7, 8)


def test_measure_individuals_false_skips_the_morphological_measures() -> None:
    async def first(measure: bool) -> Individual:
        population = Population(conf(measure_individuals=measure), Queue())
        await population.init_pop()
        return population.individuals[0]

    assert asyncio.run(first(True)).phenotype._morphological_measurements is not None
    assert getattr(asyncio.run(first(False)).phenotype, "_morphological_measurements", None) is None


def test_an_analyzer_queue_rejects_self_intersecting_bodies_before_simulation() -> None:
    from pyrevolve.util.supervisor.analyzer_queue import AnalyzerQueue

    async def run() -> tuple[Population, Queue]:
        analyzer = AnalyzerQueue(1, None)
        await analyzer.start()
        queue = Queue()
        population = Population(conf(), queue, analyzer, 1)
        await population.init_pop()
        await analyzer.stop()
        return population, queue

    population, queue = asyncio.run(run())
    assert sorted(queue.seen) == [i.id for i in population.individuals if i.fitness is not None]
    robot = RevolveBot()
    robot.load_file(ROOT / "experiments" / "examples" / "yaml" / "spider.yaml")

    async def analyse() -> tuple[int, Any]:
        return await AnalyzerQueue(1, None).test_robot(SimpleNamespace(phenotype=robot))

    collisions, box = asyncio.run(analyse())
    assert collisions == 0 and box.size.x > 0.2


# --- recovery, in both of Revolve's forms ---------------------------------------------------


async def uninterrupted(folder: Path) -> Population:
    management = ExperimentManagement(settings(folder, "whole"))
    management.create_exp_folders()
    population = Population(conf(management), Queue(), 1)
    await population.init_pop()
    management.export_snapshots(population.individuals, 0)
    for gen in range(1, GENERATIONS):
        population = await population.next_gen(gen)
        management.export_snapshots(population.individuals, gen)
    return population


def test_the_later_recovery_state_resumes_to_the_uninterrupted_run(tmp_path: Path) -> None:
    """``update_recovery_state`` after each generation, ``read_recovery_state()``, a
    ``Population(conf, queue, next_robot_id)`` and ``await population.load_pop(gen)``: the
    script form of Revolve's later manager_pop_lava.py."""

    async def killed_after(generation: int) -> None:
        management = ExperimentManagement(settings(tmp_path, "resumed"))
        management.create_exp_folders()
        population = Population(conf(management), Queue(), 1)
        await population.init_pop()
        management.export_snapshots(population.individuals, 0)
        management.update_recovery_state(0, population.next_robot_id)
        for gen in range(1, generation + 1):
            population = await population.next_gen(gen)
            management.export_snapshots(population.individuals, gen)
            management.update_recovery_state(gen, population.next_robot_id)
        await population.next_gen(generation + 1)  # evaluated, never recorded: "killed"

    async def resumed() -> Population:
        management = ExperimentManagement(settings(tmp_path, "resumed"))
        assert not management.experiment_is_new()
        gen_num, next_robot_id = management.read_recovery_state()
        assert (gen_num, next_robot_id) == (1, 1 + SIZE + OFFSPRING)
        population = Population(conf(management), Queue(), next_robot_id)
        await population.load_pop(gen_num)
        while gen_num < GENERATIONS - 1:
            gen_num += 1
            population = await population.next_gen(gen_num)
            management.update_recovery_state(gen_num, population.next_robot_id)
        return population

    asyncio.run(killed_after(1))
    assert record(asyncio.run(resumed())) == record(asyncio.run(uninterrupted(tmp_path)))


def test_the_master_recovery_awaits_its_loads(tmp_path: Path) -> None:
    """Revolve master's manager_pop.py awaits load_snapshot and load_offspring (the ported
    tutorial-era script calls them plainly: both work)."""

    async def killed() -> None:
        management = ExperimentManagement(settings(tmp_path, "resumed"))
        management.create_exp_folders()
        population = Population(conf(management), Queue(), 1)
        await population.init_pop()
        management.export_snapshots(population.individuals, 0)
        population = await population.next_gen(1)  # evaluated; its snapshot never written

    async def resumed() -> Population:
        management = ExperimentManagement(settings(tmp_path, "resumed"))
        gen_num, has_offspring, next_robot_id = management.read_recovery_state(SIZE, OFFSPRING)
        assert (gen_num, has_offspring, next_robot_id) == (0, True, 1 + SIZE + OFFSPRING)
        population = Population(conf(management), Queue(), next_robot_id)
        await population.load_snapshot(gen_num)
        assert len(population.individuals) == SIZE
        individuals = await population.load_offspring(gen_num, SIZE, OFFSPRING, next_robot_id)
        assert [i.id for i in individuals] == [5, 6]
        one = await population.load_individual("robot_5")  # Revolve's phenotype id
        assert one.fitness == individuals[0].fitness
        gen_num += 1
        population = await population.next_gen(gen_num, individuals)
        while gen_num < GENERATIONS - 1:
            gen_num += 1
            population = await population.next_gen(gen_num)
        return population

    asyncio.run(killed())
    assert record(asyncio.run(resumed())) == record(asyncio.run(uninterrupted(tmp_path)))


def test_read_recovery_state_without_a_recorded_state_says_what_to_do(tmp_path: Path) -> None:
    management = ExperimentManagement(settings(tmp_path, "new"))
    management.create_exp_folders()
    with pytest.raises(RevolveError, match="never called update_recovery_state"):
        management.read_recovery_state()
    with pytest.raises(TypeError, match="both population_size and offspring_size"):
        management.read_recovery_state(4)
