"""A small stored experiment written directly through `ExperimentStore` (no simulation), made
to have every case the table's orders and the aggregates must get right: fitnesses that tie
and fitnesses that are missing (failed and rejected bodies), sizes and hinge counts that tie
or are missing, one or two parents, and in a run with environments fitnesses missing in one
environment. Seeded: the same database every time."""

from __future__ import annotations

import random
from pathlib import Path

from pyrevolve.experiment.config import parse_experiment
from pyrevolve.experiment.storage import EnvironmentResult, ExperimentStore, StoredIndividual
from pyrevolve.revolve_bot import RevolveBot

ROOT = Path(__file__).resolve().parents[2]
ROBOTS = ("spider", "gecko", "snake", "babyA", "spider9", "gecko7")
VERSIONS = {"pyrevolve": "0.0-test", "mujoco": "4.2.0", "python": "3.11.7"}


def robots() -> list[tuple[str, dict]]:
    """The example robots' YAMLs and morphological measures."""
    out = []
    for name in ROBOTS:
        robot = RevolveBot()
        robot.load_file(ROOT / "experiments" / "examples" / "yaml" / f"{name}.yaml")
        robot.measure_body()
        out.append((robot.to_yaml(), robot._morphological_measurements.to_dict()))
    return out


def write_database(
    output: Path,
    *,
    environments: tuple[str, ...] = (),
    population: int = 6,
    generations: int = 5,
    database: str | None = None,
    name: str = "small",
) -> ExperimentStore:
    """``output/experiment.sqlite`` (or experiment ``name`` at ``database``), returned open:
    ``population · generations`` individuals."""
    simulation: dict = {"world": str(ROOT / "worlds" / "plane.world"), "evaluation_time": 1.0}
    if environments:
        simulation = {
            "environments": {
                e: {"world": str(ROOT / "worlds" / f"{e}.world")} for e in environments
            },
            "front": "total_slaves",
            "evaluation_time": 1.0,
        }
    config = parse_experiment(
        {
            "name": name,
            "seed": 9,
            "output": str(output),
            **({"database": database} if database else {}),
            "population": {"size": population, "offspring": population, "generations": generations},
            "simulation": {**simulation, "model_path": [str(ROOT / "models")]},
            "evaluator": {"type": "serial"},
        }
    )
    output.mkdir(parents=True, exist_ok=True)
    store = ExperimentStore(
        config.database_url, config.name, seed=config.seed, config=config.to_dict()
    )
    store.record_software(VERSIONS)
    rng = random.Random(4)
    pool = robots()
    members: list[StoredIndividual] = []
    next_id = 1
    for number in range(generations):
        made, results = [], []
        for _ in range(population):
            phenotype, morphology = pool[rng.randrange(len(pool))]
            status = rng.choice(["ok"] * 6 + ["failed", "rejected"])
            fitness = rng.choice([0.25, 0.5, 0.5, 0.75, 1.0, 1.25]) if status == "ok" else None
            count = 0 if number == 0 else rng.choice([1, 2, 2])
            parents = tuple(sorted(rng.sample([m.id for m in members], count)))
            for e in environments:
                if rng.random() < 0.15:
                    continue  # no evaluation there
                there = None if fitness is None else rng.choice([0.1, 0.2, 0.2, 0.3])
                results.append(
                    EnvironmentResult(next_id, e, there, status, "", phenotype, {}, morphology, 0.1)
                )
            message = "" if status == "ok" else f"{status} body"
            if status == "rejected" and rng.random() < 0.5:
                morphology = {}  # no measures: last in the orders by size and hinges
            made.append(
                StoredIndividual(
                    next_id, number, f"genotype {next_id}", phenotype, parents, fitness, status,
                    message, {"velocity": 0.01 * next_id}, morphology, 0.5,
                )
            )  # fmt: skip
            next_id += 1
        ranked = sorted([*members, *made], key=lambda i: (-(i.fitness or -1.0), i.id))
        members = sorted(ranked[:population], key=lambda i: i.id)
        fitnesses = [m.fitness for m in members]
        store.save_generation(
            number, [m.id for m in members], fitnesses, population, 1.0, made, results
        )
    store.mark_finished()
    return store
