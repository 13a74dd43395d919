"""Experiment files are validated before anything runs; storage keeps every individual."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from pyrevolve.errors import RevolveError
from pyrevolve.experiment.config import ExperimentError, load_experiment, parse_experiment
from pyrevolve.experiment.storage import ExperimentStore, StoredIndividual

ROOT = Path(__file__).resolve().parents[2]
WORLD = str(ROOT / "worlds" / "plane.world")


def test_the_demo_experiment_file_is_valid() -> None:
    config = load_experiment(ROOT / "experiments" / "demo.yaml")
    assert config.name == "demo" and config.population.size == 20
    assert config.database_url.endswith("output/demo/experiment.sqlite")


def test_every_field_has_a_default() -> None:
    config = parse_experiment({"simulation": {"world": WORLD}})
    assert config.population.size == 10 and config.offspring_size == 10
    assert config.evaluator.type == "process" and config.evaluator.workers is None
    assert config.simulation.fitness == "displacement_velocity"


@pytest.mark.parametrize(
    ("data", "message"),
    [
        ({"populaton": {}}, r"populaton: unknown key \(known: .*population"),
        ({"population": {"sise": 3}}, r"population\.sise: unknown key"),
        ({"population": {"size": "ten"}}, r"population\.size: expected an integer, got 'ten'"),
        ({"population": {"size": 1}}, "population.size: must be at least 2"),
        (
            {"population": {"size": 6, "offspring": 3, "management": "generational"}},
            r"offspring \(3\) must equal size \(6\)",
        ),
        ({"population": {"management": "elitist"}}, "unknown 'elitist'"),
        ({"simulation": {"fitness": "speed"}}, r"simulation\.fitness: .*'speed'.*displacement"),
        ({"simulation": {"evaluation_time": -1}}, "evaluation_time: must be positive"),
        ({"simulation": {"world": "nope.world"}}, "no such world file 'nope.world'"),
        ({"evaluator": {"type": "cluster"}}, "evaluator.type: unknown 'cluster'"),
        ({"evaluator": {"workers": 0}}, "evaluator.workers: must be at least 1"),
        ({"genotype": "neat"}, "genotype: unknown type 'neat'"),
        ({"seed": 1.5}, "seed: expected an integer"),
    ],
)
def test_bad_experiment_files_fail_before_anything_runs(data: dict, message: str) -> None:
    data.setdefault("simulation", {}).setdefault("world", WORLD)
    with pytest.raises(ExperimentError, match=message):
        parse_experiment(data)


def test_a_file_error_names_the_file(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump({"population": {"size": 0}, "simulation": {"world": WORLD}}))
    with pytest.raises(ExperimentError, match=r"bad\.yaml: population\.size"):
        load_experiment(path)


def row(i: int, fitness: float | None) -> StoredIndividual:
    return StoredIndividual(
        i,
        0,
        f"genotype {i}",
        f"id: robot_{i}",
        (1, 2),
        fitness,
        "ok",
        "",
        {"velocity": 0.1},
        {"absolute_size": 5},
        0.2,
    )


def test_storage_keeps_individuals_and_generations(tmp_path: Path) -> None:
    url = f"sqlite:///{tmp_path / 'e.sqlite'}"
    store = ExperimentStore(url, "exp", seed=3, config={"a": 1})
    assert store.is_new and not store.finished
    store.save_individual(row(1, 0.5))
    store.save_individual(row(2, None))
    store.save_generation(0, [1, 2], [0.5, None], evaluations=2, seconds=1.0)
    store.close()
    again = ExperimentStore(url, "exp", seed=3, config={"a": 1})
    assert not again.is_new
    assert again.individual(1) == row(1, 0.5) and again.individual(2).fitness is None
    (generation,) = again.generations()
    assert generation.members == [1, 2] and generation.best == 0.5 and generation.mean == 0.5
    again.mark_finished()
    assert again.finished
    with pytest.raises(RevolveError, match="different configuration"):
        ExperimentStore(url, "exp", seed=4, config={"a": 1})
