"""The offline baselines of the thesis (experiments/online_baselines/) and the population
options they need: ``parent_selection``, ``management: random`` and ``random_offspring``."""

from __future__ import annotations

import hashlib
import itertools
from pathlib import Path

import pytest

from pyrevolve.experiment.config import ExperimentError, load_experiment, parse_experiment
from pyrevolve.experiment.evaluation import Evaluation, SimulationSettings
from pyrevolve.experiment.reader import ExperimentReader
from pyrevolve.experiment.runner import ExperimentRun

ROOT = Path(__file__).resolve().parents[2]
BASELINES = ROOT / "experiments" / "online_baselines"
WORLD = str(ROOT / "worlds" / "plane.world")

# file: (offspring, generations, management, parent selection)
EXPECTED = {
    "plus_15_15": (15, 200, "steady_state", "tournament_without_replacement"),
    "comma_15_15": (15, 200, "generational", "tournament_without_replacement"),
    "plus_15_1": (1, 2986, "steady_state", "tournament_without_replacement"),
    "random": (15, 200, "random", "random"),
    "random_search": (15, 200, "steady_state", "tournament_without_replacement"),
}


def test_every_baseline_file_loads_with_the_thesis_budget_and_evaluation(monkeypatch) -> None:
    monkeypatch.chdir(ROOT)  # the files name worlds/plane.world relative to the repository
    files = sorted(BASELINES.glob("*.yaml"))
    assert {f.stem for f in files} == set(EXPECTED)
    online = load_experiment(ROOT / "experiments" / "online_demo.yaml")
    for path in files:
        config = load_experiment(path)
        p, s = config.population, config.simulation
        offspring, generations, management, parents = EXPECTED[path.stem]
        assert config.name == path.stem
        assert (p.size, config.offspring_size, p.generations) == (15, offspring, generations)
        assert p.size + (p.generations - 1) * config.offspring_size == 3000, path.name
        assert (p.management, p.parent_selection) == (management, parents)
        assert p.tournament_size == 4
        # each robot alone for 12 s, no warm-up, resting on the ground, as offline_evolve.py
        assert (s.evaluation_time, s.grace_time, s.z_start) == (12.0, 0.0, 0.0)
        assert (s.timestep, s.pose_update_frequency, s.controller_update_rate) == (0.003, 5, 8)
        assert s.fitness == "online_old_revolve"
        # the same robots and variation as the online experiment they are compared with
        assert config.genotype == online.genotype
        assert dict(config.genotype_config) == dict(online.genotype_config)
        assert p.crossover_probability == online.population.crossover_probability
        header = path.read_text().split("\nname:")[0]
        assert "tol-revolve" in header and "births" in header and "minutes on" in header


@pytest.mark.parametrize(
    ("population", "message"),
    [
        (
            {"parent_selection": "roulette"},
            r"^population\.parent_selection: unknown 'roulette' \(one of tournament, "
            r"tournament_without_replacement, random\)$",
        ),
        (
            {"size": 4, "tournament_size": 4, "parent_selection": "tournament_without_replacement"},
            r"^population\.tournament_size: .* 4 distinct individuals, but only 3 of the "
            r"population of 4 .*leaves out the first\)$",
        ),
        (
            {"management": "elitist"},
            r"unknown 'elitist' \(one of steady_state, generational, random\)",
        ),
    ],
)
def test_bad_population_options_are_one_line_errors(population: dict, message: str) -> None:
    with pytest.raises(ExperimentError, match=message):
        parse_experiment({"population": population, "simulation": {"world": WORLD}})


def test_one_parent_tournaments_may_take_the_whole_population() -> None:
    config = parse_experiment(
        {
            "population": {
                "size": 4,
                "tournament_size": 4,
                "parent_selection": "tournament_without_replacement",
                "crossover_probability": 0.0,
            },
            "simulation": {"world": WORLD},
        }
    )
    assert config.population.tournament_size == 4


def test_the_default_parent_selection_leaves_stored_configurations_as_they_were() -> None:
    plain = parse_experiment({"simulation": {"world": WORLD}}).to_dict()
    assert "parent_selection" not in plain["population"]  # older runs still resume
    chosen = parse_experiment(
        {"population": {"parent_selection": "random"}, "simulation": {"world": WORLD}}
    ).to_dict()
    assert chosen["population"]["parent_selection"] == "random"


def hashed_fitness(job: str, settings: SimulationSettings) -> Evaluation:
    """A fast stand-in evaluation: a fitness in [0, 1) fixed by the robot's description."""
    return Evaluation(int(hashlib.sha256(job.encode()).hexdigest()[:8], 16) / 2**32, "ok")


def evolve(tmp: Path, name: str, **population: object) -> tuple[dict, list]:
    """A small run with stand-in fitness; its individuals by id and its generations."""
    data = {
        "name": name,
        "seed": 3,
        "output": str(tmp / name),
        "genotype_config": {"min_parts": 4, "max_parts": 9, "init_n_parts_mu": 6},
        "population": {"size": 6, "offspring": 6, "generations": 5, **population},
        "simulation": {"world": WORLD, "model_path": [str(ROOT / "models")]},
        "evaluator": {"type": "serial"},
    }
    ExperimentRun(
        parse_experiment(data),
        report=lambda line: None,
        progress=False,
        evaluate_function=hashed_fitness,
    ).run()
    with ExperimentReader(tmp / name) as reader:
        return {i.id: i for i in reader.individuals()}, reader.generations()


def test_the_runner_chooses_parents_and_survivors_by_the_options(tmp_path: Path) -> None:
    def fitness(individuals: dict, ids: object) -> list[float]:
        return [individuals[i].fitness for i in ids]

    # tol-revolve's tournaments: with 5 of the 6 entering, the second parent is the best of
    # the five that are not the first; the worst parent of a generation never wins
    individuals, generations = evolve(
        tmp_path,
        "tournaments",
        tournament_size=5,
        parent_selection="tournament_without_replacement",
    )
    for before, now in itertools.pairwise(generations):
        pool = set(before.members)
        worst = min(pool, key=lambda i: individuals[i].fitness)
        children = [i for i in individuals.values() if i.generation == now.number]
        assert len(children) == 6
        for child in children:
            first, second = child.parents
            assert {first, second} <= pool and worst not in child.parents
            assert individuals[second].fitness == max(fitness(individuals, pool - {first}))
        # steady state: the best 6 of parents and children survive
        everyone = sorted(pool | {c.id for c in children}, key=lambda i: -individuals[i].fitness)
        assert set(now.members) == set(everyone[:6])

    # the random baseline: any two parents, any six survivors
    individuals, generations = evolve(
        tmp_path, "random", parent_selection="random", management="random"
    )
    worst_was_a_parent = survivors_not_the_best = False
    for before, now in itertools.pairwise(generations):
        pool = set(before.members)
        worst = min(pool, key=lambda i: individuals[i].fitness)
        children = {i.id for i in individuals.values() if i.generation == now.number}
        for child in children:
            parents = individuals[child].parents
            assert len(set(parents)) == 2 and set(parents) <= pool
            worst_was_a_parent |= worst in parents
        assert len(set(now.members)) == 6 and set(now.members) <= pool | children
        everyone = sorted(pool | children, key=lambda i: -individuals[i].fitness)
        survivors_not_the_best |= set(now.members) != set(everyone[:6])
    assert worst_was_a_parent and survivors_not_the_best


def test_random_search_evaluates_new_random_robots_and_keeps_the_best(tmp_path: Path) -> None:
    """tol-revolve's --disable-evolution: every generation's offspring are new random robots
    (no parents, each as generation 0's would be made), and the best of all survive."""
    individuals, generations = evolve(tmp_path, "search", random_offspring=True)
    assert len(individuals) == 6 * 5
    assert all(not i.parents for i in individuals.values())
    ids = sorted(individuals)
    assert len({individuals[i].genotype for i in ids}) == len(ids)  # all different robots
    for before, now in itertools.pairwise(generations):
        children = {i.id for i in individuals.values() if i.generation == now.number}
        everyone = sorted(set(before.members) | children, key=lambda i: -individuals[i].fitness)
        assert set(now.members) == set(everyone[:6])
    unchanged = parse_experiment({"simulation": {"world": WORLD}}).to_dict()
    assert "random_offspring" not in unchanged["population"]  # older runs still resume
