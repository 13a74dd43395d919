"""The plasticoding paper's multi-environment evolution (Revolve tag
``paper/frontiers2020_plasticoding``) in process: the tag's script flow on fake simulator queues
writes the tag's experiment folder, a run interrupted anywhere and resumed the tag's way ends as
the uninterrupted one, and the tag's forms of the fitness functions, selection, `Individual`
and `RevolveBot` calls sit beside Revolve master's."""

from __future__ import annotations

import asyncio
import hashlib
import pickle
from collections.abc import Callable
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import pytest

import pyrevolve.experiment_management as experiment_management
from pyrevolve.evolution import fitness
from pyrevolve.evolution.fronts import check_front, consolidate
from pyrevolve.evolution.individual import Individual
from pyrevolve.evolution.measures import BehaviouralMeasurements
from pyrevolve.evolution.pop_management.steady_state import steady_state_population_management
from pyrevolve.evolution.population import Population, PopulationConfig
from pyrevolve.evolution.population.environments import EnvironmentsPopulation
from pyrevolve.evolution.selection import multiple_selection, tournament_selection
from pyrevolve.experiment_management import EnvironmentsExperimentManagement, ExperimentManagement
from pyrevolve.genotype.plasticoding import (
    CrossoverConfig,
    MutationConfig,
    PlasticodingConfig,
    random_initialization,
    standard_crossover,
    standard_mutation,
)
from pyrevolve.util.supervisor.supervisor_multi import DynamicSimSupervisor, resolve_world

ENVIRONMENTS = {"plane": 0.03, "tilted5": 0.1}
GENERATIONS, POPULATION, OFFSPRING = 3, 6, 3


class Interrupted(Exception):
    """Stands for the kill: raised by a queue in the middle of a run."""


class FakeQueue:
    """A SimulatorQueue's ``test_robot``: a fitness made from the robot's YAML and the
    environment (ties and None included), ``BehaviouralMeasurements()``; raises `Interrupted`
    once ``budget`` evaluations (shared by all queues) are spent."""

    def __init__(self, environment: str, budget: list[int]):
        self.environment, self.budget = environment, budget

    def test_robot(self, individual: Any, robot: Any, conf: Any, fitness_fun: Callable) -> Any:
        future = asyncio.get_running_loop().create_future()
        self.budget[0] -= 1
        if self.budget[0] < 0:
            future.set_exception(Interrupted())
        else:
            future.set_result((fitness_fun(None, robot), BehaviouralMeasurements()))
            EVALUATIONS[0] += 1
        return future


def score(environment: str) -> Callable[[Any, Any], float | None]:
    def fitness_function(robot_manager: Any, robot: Any) -> float | None:
        digest = hashlib.sha256((robot.to_yaml() + environment).encode()).digest()
        return None if digest[0] % 9 == 0 else round(digest[1] / 255, 1)

    return fitness_function


def _blank(robot: Any, body: Path, brain: Path) -> None:
    for path in (body, brain):
        Path(path).write_bytes(robot.to_yaml().encode())


@pytest.fixture(autouse=True)
def quick_pictures(monkeypatch: pytest.MonkeyPatch) -> None:
    """Drawing takes ~0.4 s a robot; these tests check where pictures go, not what they show."""

    monkeypatch.setattr(experiment_management, "render_pictures", _blank)


def settings(name: str = "exp") -> SimpleNamespace:
    return SimpleNamespace(
        experiment_name=name, run="1", recovery_enabled=True, export_phenotype=True
    )


EVALUATIONS: list[int] = []  # of the last run, counted by its queues


async def the_tags_script(
    name: str, budget: int = 10**9, front: str | None = "total_slaves", plastic: bool = False
) -> None:
    """The body of the tag's baseline2.py / plastic2.py (its flow and calls, smaller numbers),
    on fake queues that stop the run after ``budget`` evaluations."""
    environments = ENVIRONMENTS
    genotype_conf = PlasticodingConfig(max_structural_modules=8, plastic=plastic)
    management = ExperimentManagement(settings(name), environments)
    do_recovery = not management.experiment_is_new()
    if do_recovery:
        gen_num, has_offspring, next_robot_id = management.read_recovery_state(
            POPULATION, OFFSPRING
        )
        if gen_num == GENERATIONS - 1:
            return
    else:
        gen_num, next_robot_id = 0, 1
    conf = PopulationConfig(
        population_size=POPULATION,
        genotype_constructor=random_initialization,
        genotype_conf=genotype_conf,
        fitness_function={e: score(e) for e in environments},
        mutation_operator=standard_mutation,
        mutation_conf=MutationConfig(mutation_prob=0.8, genotype_conf=genotype_conf),
        crossover_operator=standard_crossover,
        crossover_conf=CrossoverConfig(crossover_prob=0.8),
        selection=lambda individuals: tournament_selection(individuals, environments, 2),
        parent_selection=lambda individuals: multiple_selection(
            individuals, 2, tournament_selection, environments
        ),
        population_management=steady_state_population_management,
        population_management_selector=tournament_selection,
        evaluation_time=1,
        offspring_size=OFFSPRING,
        experiment_name=name,
        experiment_management=management,
        environments=environments,
        front=front,
    )
    shared = [budget]
    queues = {e: FakeQueue(e, shared) for e in environments}
    EVALUATIONS[:] = [0]
    population = Population(conf, queues, None, next_robot_id)
    if do_recovery:
        if gen_num >= 0:
            await population.load_snapshot(gen_num)
        if has_offspring:
            individuals = await population.load_offspring(
                gen_num, POPULATION, OFFSPRING, next_robot_id
            )
            gen_num += 1
            if gen_num == 0:
                await population.init_pop(individuals)
            else:
                population = await population.next_gen(gen_num, individuals)
            management.export_snapshots(population.individuals, gen_num)
    else:
        management.create_exp_folders()
        await population.init_pop()
        management.export_snapshots(population.individuals, gen_num)
    while gen_num < GENERATIONS - 1:
        gen_num += 1
        population = await population.next_gen(gen_num)
        management.export_snapshots(population.individuals, gen_num)


def run(name: str, **options: Any) -> bool:
    """True when the run finished, False when it was interrupted."""
    try:
        asyncio.run(the_tags_script(name, **options))
    except Interrupted:
        return False
    return True


def evaluations() -> int:
    """The evaluations the last run made (its queues' results)."""
    return EVALUATIONS[0]


def texts(root: Path) -> dict[str, str]:
    """Every file but the pickles, software.json and status.txt, by path: what to compare."""
    skip = {"software.json", "status.txt"}
    return {
        str(p.relative_to(root)): p.read_text()
        for p in sorted(root.rglob("*"))
        if p.is_file() and p.suffix != ".pkl" and p.name not in skip
    }


@pytest.fixture(scope="module")
def whole(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("whole")
    with pytest.MonkeyPatch.context() as patch:
        patch.chdir(folder)
        patch.setattr(experiment_management, "render_pictures", _blank)
        assert run("exp")
    WHOLE_EVALUATIONS[:] = [evaluations()]
    return folder / "experiments" / "exp"


WHOLE_EVALUATIONS = [0]


def test_the_tags_folder_layout(whole: Path) -> None:
    total = POPULATION + (GENERATIONS - 1) * OFFSPRING
    data = whole / "data_fullevolution"
    ids = [f"robot_{i}" for i in range(1, total + 1)]
    assert sorted(p.name for p in (data / "genotypes").iterdir()) == sorted(
        f"genotype_{i}.txt" for i in ids
    )
    assert {p.name for p in (data / "consolidated_fitness").iterdir()} == {
        f"consolidated_fitness_{i}.txt" for i in ids
    }
    for environment in ENVIRONMENTS:
        folder = data / environment
        assert {p.name for p in (folder / "fitness").iterdir()} == {f"fitness_{i}.txt" for i in ids}
        assert {p.name for p in (folder / "individuals").iterdir()} == {
            f"individual_{i}.pkl" for i in ids
        }
        assert {p.name for p in (folder / "phenotypes").iterdir()} == {f"{i}.yaml" for i in ids}
        names = {p.name for p in (folder / "descriptors").iterdir()}
        assert names == {f"phenotype_desc_{i}.txt" for i in ids} | {
            f"behavior_desc_{i}.txt" for i in ids
        }
        assert len(list((folder / "phenotype_images").iterdir())) == 2 * total
        for gen in range(GENERATIONS):
            snapshot = whole / f"selectedpop_{environment}" / f"selectedpop_{gen}"
            assert len(list(snapshot.glob("body_robot_*.png"))) == POPULATION
            assert len(list(snapshot.glob("brain_robot_*.png"))) == POPULATION
    behaviour = (data / "plane" / "descriptors" / "behavior_desc_robot_1.txt").read_text()
    assert behaviour.splitlines()[0] == "velocity None"  # the tag's items(): no displacement
    assert (
        "hinge_count" in (data / "plane" / "descriptors" / "phenotype_desc_robot_1.txt").read_text()
    )


def test_the_files_hold_what_the_individuals_hold(whole: Path) -> None:
    data = whole / "data_fullevolution"
    with open(data / "tilted5" / "individuals" / "individual_robot_4.pkl", "rb") as file:
        last = pickle.load(file)
    with open(data / "plane" / "individuals" / "individual_robot_4.pkl", "rb") as file:
        first = pickle.load(file)
    assert isinstance(last, Individual) and last.evaluated and first.evaluated
    assert (data / "tilted5" / "fitness" / "fitness_robot_4.txt").read_text() == str(last.fitness)
    assert (data / "plane" / "fitness" / "fitness_robot_4.txt").read_text() == str(first.fitness)
    consolidated = (data / "consolidated_fitness" / "consolidated_fitness_robot_4.txt").read_text()
    assert consolidated == str(last.consolidated_fitness) and first.consolidated_fitness is None
    assert last.fitness == score("tilted5")(None, last.phenotype)
    # the genotype file is the first environment's copy
    genotype = (data / "genotypes" / "genotype_robot_4.txt").read_text()
    assert genotype == first.genotype.to_text()


@pytest.mark.parametrize("budget", [5, 9, 16, 20, 23])
def test_an_interrupted_run_resumes_to_the_same_experiment(
    whole: Path, budget: int, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Stopped after ``budget`` evaluations (6 + 6 in generation 0, 3 + 3 in each next one,
    fewer where a body is rejected: in generation 0 in the first environment, in the second,
    in generation 1 in the second, in generation 2 in the first, in the second), then run
    again: the same files as the uninterrupted run."""
    monkeypatch.chdir(tmp_path)
    assert not run("exp", budget=budget)
    assert evaluations() == budget
    folder = tmp_path / "experiments" / "exp"
    assert texts(folder) != texts(whole)
    assert run("exp")
    assert evaluations() == WHOLE_EVALUATIONS[0] - budget  # nothing evaluated twice
    assert texts(folder) == texts(whole)
    assert run("exp")  # complete: nothing more to do
    assert texts(folder) == texts(whole)


def test_read_recovery_state_is_the_tags(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    management = ExperimentManagement(settings(), ENVIRONMENTS)
    assert isinstance(management, EnvironmentsExperimentManagement)
    assert management.experiment_is_new()
    assert not run("exp", budget=POPULATION + 2)  # gen 0 done in plane, 2 in tilted5
    assert not management.experiment_is_new()
    assert management.read_recovery_state(POPULATION, OFFSPRING) == (-1, True, POPULATION + 1)
    assert run("exp")
    # a snapshot without all its pictures is not complete; a half-written file is not counted
    last = management.snapshot_folder("tilted5", 2)
    next(last.glob("body_*.png")).unlink()
    (
        management.environment_folder("tilted5")
        / "individuals"
        / ".individual_robot_99.partial.pkl"
    ).write_bytes(b"")
    total = POPULATION + 2 * OFFSPRING
    assert management.read_recovery_state(POPULATION, OFFSPRING) == (1, True, total + 1)
    assert management.snapshot_ids(1) == sorted(management.snapshot_ids(1))


def test_a_broken_pickle_becomes_a_new_individual(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    assert not run("exp", budget=3)  # in generation 0: the resume loads robot 2
    management = ExperimentManagement(settings(), ENVIRONMENTS)
    (management.environment_folder("plane") / "individuals" / "individual_robot_2.pkl").write_bytes(
        b""
    )
    assert management.load_individual(2) is None
    assert run("exp")  # robot 2 is made again (the tag: a new robot with that id)
    fitness_file = management.environment_folder("plane") / "fitness" / "fitness_robot_2.txt"
    assert fitness_file.is_file()


def test_a_plastic_genotype_develops_per_environment(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    assert run("plastic", plastic=True, front="slaves")
    data = tmp_path / "experiments" / "plastic" / "data_fullevolution"
    differ = [
        p.name
        for p in (data / "plane" / "phenotypes").iterdir()
        if p.read_text() != (data / "tilted5" / "phenotypes" / p.name).read_text()
    ]
    assert differ  # the same genotype, another body or brain on the hill


def test_one_environment_consolidates_to_the_fitness(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    management = ExperimentManagement(settings(), {"lava": 0.03})
    conf = _conf({"lava": 0.03}, management, front=None)
    population = Population(conf, {"lava": FakeQueue("lava", [10**9])})
    management.create_exp_folders()
    asyncio.run(population.init_pop())
    for member in population.individuals:
        assert member["lava"].consolidated_fitness == member["lava"].fitness


def _conf(environments: dict[str, float], management: Any, **extra: Any) -> PopulationConfig:
    genotype_conf = PlasticodingConfig(max_structural_modules=8)
    options: dict[str, Any] = {
        "population_size": 4,
        "genotype_constructor": random_initialization,
        "genotype_conf": genotype_conf,
        "fitness_function": score("x"),
        "mutation_operator": standard_mutation,
        "mutation_conf": MutationConfig(mutation_prob=0.8, genotype_conf=genotype_conf),
        "crossover_operator": standard_crossover,
        "crossover_conf": CrossoverConfig(crossover_prob=0.8),
        "selection": None,
        "parent_selection": lambda individuals: multiple_selection(
            individuals, 2, tournament_selection, environments
        ),
        "population_management": steady_state_population_management,
        "population_management_selector": tournament_selection,
        "evaluation_time": 1,
        "offspring_size": 2,
        "experiment_name": "exp",
        "experiment_management": management,
        "environments": environments,
    }
    options.update(extra)
    return PopulationConfig(**options)


def test_the_config_checks_front_environments_and_fitness_functions() -> None:
    environments = {"plane": 0.03, "lava": 0.03}
    with pytest.raises(ValueError, match="front must be one of"):
        _conf(environments, None, front="everyone")
    with pytest.raises(ValueError, match="no function for lava"):
        _conf(environments, None, fitness_function={"plane": score("plane")})
    with pytest.raises(TypeError, match="non-empty mapping"):
        _conf({}, None)
    conf = _conf(environments, None, front="masters")
    queues = {e: FakeQueue(e, [1]) for e in environments}
    assert isinstance(Population(conf, queues, None, 7), EnvironmentsPopulation)
    assert Population(conf, queues, 7).next_robot_id == 7  # the later (conf, queues, id)
    with pytest.raises(TypeError, match="no simulator queue for environment lava"):
        Population(conf, {"plane": FakeQueue("plane", [1])})
    with pytest.raises(TypeError, match="one simulator queue"):
        Population(conf, FakeQueue("plane", [1]))
    assert check_front(None) is None and consolidate([], "slaves") == []
    assert consolidate([[1.0, 2.0], [0.5, 3.0]], None) is None  # several environments, no front


def test_revolve_masters_population_is_unchanged() -> None:
    conf = _conf({"plane": 0.03}, None)
    conf.environments = None
    assert type(Population(conf, FakeQueue("plane", [1]))) is Population


# --- the tag's forms beside master's ------------------------------------------------------------
def test_selection_dispatches_on_the_environments() -> None:
    import random

    plain = [Individual(None) for _ in range(5)]
    for i, individual in enumerate(plain):
        individual.fitness = float(i)
    assert tournament_selection(plain, 50, rng=random.Random(1)) is plain[4]
    assert tournament_selection(plain, 50, random.Random(1)) is plain[4]  # master's positional rng
    with pytest.raises(TypeError, match="k given twice"):
        tournament_selection(plain, 3, 4)
    members = [{"a": Individual(None), "b": Individual(None)} for _ in range(5)]
    for i, member in enumerate(members):
        member["b"].consolidated_fitness = float(-i)  # only the last environment counts
        member["a"].consolidated_fitness = float(i)
    environments = {"a": 0.03, "b": 0.1}
    assert tournament_selection(members, environments, 50, rng=random.Random(1)) is members[0]
    chosen = multiple_selection(
        members, 5, tournament_selection, environments, rng=random.Random(3)
    )
    assert sorted(map(id, chosen)) == sorted(map(id, members))
    assert len(multiple_selection(plain, 3, tournament_selection, random.Random(2))) == 3


def test_the_tags_fitness_forms(paths: Any, fake_robot: Any) -> None:
    def body(hinges: int, size: int) -> Any:
        robot = fake_robot(absolute_size=size)
        robot._morphological_measurements = SimpleNamespace(
            absolute_size=size,
            measurements_to_dict=lambda: {"hinge_count": hinges, "absolute_size": size},
        )
        return robot

    up, walker, rock = paths.straight_line(direction=(0.0, 1.0)), body(2, 4), body(0, 4)
    assert fitness.displacement_velocity_hill(up, walker) == pytest.approx(0.1)  # master's
    assert fitness.displacement_velocity_hill(up, rock) == pytest.approx(0.1)
    assert fitness.displacement_velocity_hill(up, walker, False) == pytest.approx(0.1)
    assert fitness.displacement_velocity_hill(up, rock, False) == -0.1  # no hinges
    assert fitness.displacement_velocity_hill(up, walker, True) == pytest.approx(0.1 / 16)
    down = paths.straight_line(direction=(0.0, -1.0))
    assert fitness.displacement_velocity_hill(down, walker, False) == pytest.approx(-0.01)
    assert fitness.displacement_velocity_hill(down, walker, True) == pytest.approx(-0.01 * 16)
    assert fitness.size_penalty(None, SimpleNamespace(phenotype=walker)) == 0.25
    # no contacts (0.0001): master's uses the raw speed, the tag's the hill fitness
    assert fitness.floor_is_lava(down, walker) == pytest.approx(-0.1 * 0.0001)
    assert fitness.floor_is_lava(down, walker, False) == pytest.approx(-0.01 * 0.0001)
    assert fitness.floor_is_lava(up, rock, False) == pytest.approx(-0.1 * 0.0001)


def test_individual_and_robot_take_the_tags_arguments(tmp_path: Path, monkeypatch: Any) -> None:
    conf = PlasticodingConfig(max_structural_modules=8)
    individual = Individual(random_initialization(conf, 3))
    robot = individual.develop("plane")
    assert individual.phenotype_id == "robot_3" and individual.id == 3
    assert not individual.evaluated and individual.consolidated_fitness is None
    robot.measure_phenotype("any experiment name")
    (tmp_path / "descriptors").mkdir()
    master = robot.export_phenotype_measurements(tmp_path)
    assert master == tmp_path / "descriptors" / "phenotype_desc_robot_3.txt"
    monkeypatch.chdir(tmp_path)
    tag = tmp_path / "experiments" / "e" / "data_fullevolution" / "plane" / "descriptors"
    tag.mkdir(parents=True)
    written = robot.export_phenotype_measurements("e", "plane")
    assert written == Path(
        "experiments/e/data_fullevolution/plane/descriptors/phenotype_desc_robot_3.txt"
    )
    assert written.read_text() == master.read_text()
    assert master.read_text().startswith("branching ")
    (tmp_path / "individuals").mkdir()
    individual.consolidated_fitness = 2
    individual.export_individual(tmp_path)
    individual.export_consolidated_fitness(tmp_path)
    assert (tmp_path / "consolidated_fitness_robot_3.txt").read_text() == "2"
    with open(tmp_path / "individuals" / "individual_robot_3.pkl", "rb") as file:
        assert pickle.load(file).consolidated_fitness == 2


def test_a_bare_world_name_is_a_world_in_worlds(tmp_path: Path) -> None:
    assert resolve_world("tilted5").endswith("worlds/tilted5.world")
    assert resolve_world("lava").endswith("worlds/lava.world")
    assert resolve_world("default") == "default"  # the simulator's built-in world
    assert resolve_world("worlds/plane.world") == "worlds/plane.world"
    supervisor = DynamicSimSupervisor(world_file="tilted10", simulator_cmd="debug")
    assert Path(supervisor.world_file).name == "tilted10.world"
    assert Path(supervisor.world_file).is_file()


def test_pictures_are_drawn_once_and_copied(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Real pictures: each robot drawn once; a copy (another environment, a snapshot) is the
    same bytes."""
    monkeypatch.undo()
    monkeypatch.chdir(tmp_path)
    drawn = []
    real = experiment_management.render_pictures

    def counting(robot: Any, body: Path, brain: Path) -> None:
        drawn.append(robot.id)
        real(robot, body, brain)

    monkeypatch.setattr(experiment_management, "render_pictures", counting)
    management = ExperimentManagement(settings(), ENVIRONMENTS)
    conf = _conf(ENVIRONMENTS, management, population_size=2)
    population = Population(conf, {e: FakeQueue(e, [10**9]) for e in ENVIRONMENTS})
    management.create_exp_folders()
    asyncio.run(population.init_pop())
    management.export_snapshots(population.individuals, 0)
    assert sorted(drawn) == ["robot_1", "robot_2"]
    images = management.environment_folder("plane") / "phenotype_images"
    for folder in (
        management.environment_folder("tilted5") / "phenotype_images",
        management.snapshot_folder("plane", 0),
        management.snapshot_folder("tilted5", 0),
    ):
        for name in ("body_robot_1.png", "brain_robot_2.png"):
            assert (folder / name).read_bytes() == (images / name).read_bytes()
    assert (images / "body_robot_1.png").read_bytes().startswith(b"\x89PNG")
