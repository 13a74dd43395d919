"""`revolve export`: Revolve's folder layout and the CSV table hold what the database holds."""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Any

import pytest

from pyrevolve.cli import main
from pyrevolve.experiment.config import parse_experiment
from pyrevolve.experiment.export import export, flatten
from pyrevolve.experiment.report import open_store
from pyrevolve.experiment.runner import ExperimentRun
from pyrevolve.experiment.storage import ExperimentStore, StoredIndividual

ROOT = Path(__file__).resolve().parents[2]


def tiny_experiment(output: Path, name: str = "tiny", database: str = "") -> dict[str, Any]:
    """Population 4, 2 generations, 1 s evaluations, evaluated in this process."""
    data: dict[str, Any] = {
        "name": name,
        "seed": 5,
        "output": str(output),
        "genotype_config": {"min_parts": 4, "max_parts": 8, "init_n_parts_mu": 6},
        "population": {"size": 4, "offspring": 4, "generations": 2},
        "simulation": {
            "world": str(ROOT / "worlds" / "plane.world"),
            "model_path": [str(ROOT / "models")],
            "evaluation_time": 1.0,
            "grace_time": 0.2,
        },
        "evaluator": {"type": "serial", "timeout": 60},
    }
    if database:
        data["database"] = database
    return data


def run_tiny(output: Path, **options: Any) -> ExperimentRun:
    runner = ExperimentRun(
        parse_experiment(tiny_experiment(output, **options)),
        report=lambda line: None,
        progress=False,
    )
    runner.run()
    return runner


@pytest.fixture(scope="module")
def experiment_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    output = tmp_path_factory.mktemp("tiny")
    run_tiny(output).store.close()
    return output


def key_values(path: Path) -> dict[str, str]:
    return dict(line.split(" ", 1) for line in path.read_text().splitlines())


def spelled(value: Any) -> str:
    return repr(value) if isinstance(value, float) else str(value)


def test_revolve_layout_matches_the_database(experiment_dir: Path, tmp_path: Path) -> None:
    dest = tmp_path / "revolve"
    assert main(["export", str(experiment_dir), "--format", "revolve", "-o", str(dest)]) == 0
    store = open_store(experiment_dir)
    individuals, generations = store.individuals(), store.generations()
    store.close()
    assert len(individuals) == 8 and [g.number for g in generations] == [0, 1]
    data = dest / "data_fullevolution"
    fitness = [line.split(",") for line in (data / "fitness.csv").read_text().splitlines()]
    assert fitness == [[str(i.id), spelled(i.fitness)] for i in individuals]
    for ind in individuals:
        assert (data / "phenotypes" / f"{ind.id}.yaml").read_text() == ind.phenotype
        assert (data / "genotypes" / f"genotype_{ind.id}.txt").read_text() == ind.genotype
        morphology = key_values(data / "descriptors" / f"phenotype_measurements_{ind.id}.txt")
        assert morphology == {k: spelled(v) for k, v in ind.morphology.items()}
        behaviour = key_values(data / "descriptors" / "behavioural" / f"behavior_desc_{ind.id}.txt")
        assert behaviour == {k: spelled(v) for k, v in flatten(ind.behaviour).items()}
        assert "displacement.x" in behaviour or ind.status != "ok"
    failed = {i.id for i in individuals if i.status == "failed"}
    assert {int(p.stem) for p in (data / "failed_eval_robots").glob("*.yaml")} == failed
    for generation in generations:
        folder = dest / f"selectedpop_{generation.number}"
        for kind in ("body", "brain"):
            images = sorted(folder.glob(f"{kind}_*.png"))
            assert {int(p.stem.removeprefix(f"{kind}_")) for p in images} == set(generation.members)
            assert all(p.read_bytes().startswith(b"\x89PNG") for p in images)


def test_no_images_and_the_default_destination(experiment_dir: Path, tmp_path: Path) -> None:
    copy = tmp_path / "copy"
    copy.mkdir()
    (copy / "experiment.sqlite").write_bytes((experiment_dir / "experiment.sqlite").read_bytes())
    path = export(copy, "revolve", images=False)
    assert path == copy / "revolve"
    assert (path / "selectedpop_1").is_dir() and not list(path.rglob("*.png"))


def test_csv_has_one_row_per_individual(experiment_dir: Path, tmp_path: Path) -> None:
    dest = tmp_path / "all.csv"
    assert main(["export", str(experiment_dir), "--format", "csv", "-o", str(dest)]) == 0
    store = open_store(experiment_dir)
    individuals, generations = store.individuals(), store.generations()
    store.close()
    with dest.open(newline="") as handle:
        rows = list(csv.DictReader(handle))
    assert [int(r["id"]) for r in rows] == [i.id for i in individuals]
    for row, ind in zip(rows, individuals, strict=True):
        assert int(row["generation"]) == ind.generation
        assert row["parents"] == ";".join(map(str, ind.parents))
        assert row["fitness"] == ("" if ind.fitness is None else repr(ind.fitness))
        assert row["status"] == ind.status and float(row["seconds"]) == ind.seconds
        for key, value in {**flatten(ind.behaviour), **ind.morphology}.items():
            assert row[key] == ("" if value is None else spelled(value)), key
        survived = [g.number for g in generations if ind.id in g.members]
        assert row["survived_generations"] == ";".join(map(str, survived))
    assert {"displacement.x", "velocity", "absolute_size", "hinge_count"} <= set(rows[0])
    assert rows[0]["survived_generations"].startswith("0")  # generation 0 has no parents
    assert all(r["parents"] == "" for r in rows if r["generation"] == "0")


def test_failed_individuals_and_named_experiments(tmp_path: Path) -> None:
    url = f"sqlite:///{tmp_path / 'experiment.sqlite'}"
    for name in ("first", "second"):
        store = ExperimentStore(url, name, seed=1, config={"name": name})
        ok = StoredIndividual(
            1,
            0,
            "genome 1",
            "id: robot1\n",
            (),
            0.5,
            "ok",
            "",
            {"velocity": 0.1, "displacement": None},
            {"hinge_count": 2},
            1.0,
        )
        failed = StoredIndividual(
            2,
            0,
            "genome 2",
            "id: robot2\n",
            (),
            None,
            "failed",
            "worker process died",
            {},
            {"hinge_count": 3},
            2.0,
        )
        store.save_individual(ok)
        if name == "second":
            store.save_individual(failed)
        store.save_generation(0, [1], [0.5], 2, 3.0)
        store.close()
    dest = export(tmp_path, "revolve", name="second", images=False)
    data = dest / "data_fullevolution"
    assert (data / "fitness.csv").read_text() == "1,0.5\n2,None\n"
    failed_dir = data / "failed_eval_robots"
    assert sorted(p.name for p in failed_dir.iterdir()) == ["2.txt", "2.yaml", "genotype_2.txt"]
    assert (failed_dir / "2.txt").read_text() == "worker process died\n"
    assert (data / "descriptors/behavioural/behavior_desc_1.txt").read_text() == (
        "velocity 0.1\ndisplacement None\n"
    )
    rows = list(csv.DictReader(export(tmp_path, "csv", name="first").open()))
    assert [r["id"] for r in rows] == ["1"] and rows[0]["displacement"] == ""
    assert main(["export", str(tmp_path), "--name", "third"]) == 2
    assert main(["export", str(tmp_path / "nowhere")]) == 2
