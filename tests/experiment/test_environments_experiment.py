"""An experiment in several environments (``simulation.environments``, issue 22 item 3): each
individual developed and evaluated in every environment, its fitness there stored, consolidated
on the front for selection, a killed run resuming to the uninterrupted one, report and export
showing the fitness per environment, and one-line errors for bad input."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest
from faulty import Killed, killing_after

from pyrevolve.evolution.fronts import consolidate
from pyrevolve.experiment.config import ExperimentError, parse_experiment
from pyrevolve.experiment.export import export_csv
from pyrevolve.experiment.report import open_store, write_report
from pyrevolve.experiment.runner import ExperimentRun

ROOT = Path(__file__).resolve().parents[2]
PLANE, TILTED = str(ROOT / "worlds" / "plane.world"), str(ROOT / "worlds" / "tilted5.world")


def experiment(output: Path, **simulation: object) -> dict:
    return {
        "name": "environments",
        "seed": 3,
        "output": str(output),
        "genotype": "plasticoding",
        "genotype_config": {"plastic": True, "max_structural_modules": 8, "i_iterations": 2},
        "population": {"size": 4, "offspring": 4, "generations": 2},
        "simulation": {
            "environments": {
                "plane": {"world": PLANE},
                "tilted5": {"world": TILTED, "z_start": 0.1},
            },
            "front": "total_slaves",
            "model_path": [str(ROOT / "models")],
            "evaluation_time": 1.0,
            "grace_time": 0.2,
            **simulation,
        },
        "evaluator": {"type": "serial"},
    }


def run(data: dict, **options: object) -> ExperimentRun:
    runner = ExperimentRun(
        parse_experiment(data), report=lambda line: None, progress=False, **options
    )
    runner.run()
    return runner


def contents(output: Path) -> list:
    store = open_store(output)
    rows = [
        (i.id, i.generation, i.genotype, i.parents, i.fitness, i.status)
        for i in store.individuals()
    ]
    results = sorted(
        (i, e, r.fitness, r.status, r.phenotype)
        for i, by in store.environment_results().items()
        for e, r in by.items()
    )
    generations = [(g.number, tuple(g.members), g.best, g.mean) for g in store.generations()]
    store.close()
    return [rows, results, generations]


def test_environments_run_consolidate_resume_report_and_export(tmp_path: Path) -> None:
    reference, killed = tmp_path / "reference", tmp_path / "killed"
    run(experiment(reference))
    store = open_store(reference)
    individuals = store.individuals()
    results = store.environment_results()
    assert [i.id for i in individuals] == list(range(1, 9))
    assert all(set(results[i.id]) == {"plane", "tilted5"} for i in individuals)
    plastic = [
        i
        for i in individuals
        if results[i.id]["plane"].phenotype != results[i.id]["tilted5"].phenotype
    ]
    assert plastic  # plastic genotypes: other bodies in the other environment
    # each individual's stored fitness: the front over the pool of the generation that made it
    generations = store.generations()
    table = lambda ids: [[results[i][e].fitness for e in ("plane", "tilted5")] for i in ids]  # noqa: E731
    pools = {0: list(generations[0].members), 1: [*generations[0].members, *range(5, 9)]}
    for number, pool in pools.items():
        expected = dict(zip(pool, consolidate(table(pool), "total_slaves"), strict=True))
        made = [i for i in individuals if i.generation == number]
        assert [i.fitness for i in made] == [expected[i.id] for i in made]
        survivors = generations[number].members
        assert generations[number].best == max(expected[i] for i in survivors)
    store.close()

    data = experiment(killed)
    for evaluations in (3, 7):  # in generation 0 (first environment), then in generation 1
        with pytest.raises(Killed):
            run(data, evaluate_function=killing_after(evaluations))
    run(data)
    assert contents(killed) == contents(reference)

    files = write_report(reference, video=False)
    assert files["environments"].stat().st_size > 10_000
    table_text = files["best_table"].read_text()
    assert "# best per environment" in table_text and "tilted5:" in table_text
    path = export_csv(open_store(reference), tmp_path / "individuals.csv")
    with path.open() as handle:
        rows = list(csv.DictReader(handle))
    assert rows[0].keys() >= {"fitness", "fitness.plane", "fitness.tilted5"}
    assert [float(r["fitness.tilted5"]) for r in rows] == [
        results[int(r["id"])]["tilted5"].fitness for r in rows
    ]


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"world": PLANE}, "simulation.environments: give simulation.world"),
        ({"front": None}, "simulation.front: required with 2 environments"),
        ({"front": "best"}, "simulation.front: unknown 'best'"),
        ({"environments": {"plane": {"world": PLANE}}}, "simulation.front: only with 2 or more"),
        (
            {"environments": {"plane": {"world": "nowhere.world"}, "tilted5": {"world": TILTED}}},
            "simulation.environments.plane.world: no such world file 'nowhere.world'",
        ),
        (
            {"environments": {"moon": {"world": PLANE}, "tilted5": {"world": TILTED}}},
            "simulation.environments.moon: a plastic genotype develops only in",
        ),
        (
            {"environments": {"plane": {"world": PLANE, "gravity": 1}, "tilted5": TILTED}},
            "simulation.environments.plane.gravity: unknown key",
        ),
    ],
)
def test_bad_environments_are_one_line_errors_naming_the_key(
    tmp_path: Path, change: dict, message: str
) -> None:
    data = experiment(tmp_path)
    data["simulation"].update(change)
    if data["simulation"].get("front", "") is None:
        del data["simulation"]["front"]
    with pytest.raises(ExperimentError) as error:
        parse_experiment(data)
    assert str(error.value).startswith(message) and "\n" not in str(error.value)


def test_one_world_runs_store_as_before(tmp_path: Path) -> None:
    data = experiment(tmp_path)
    del data["simulation"]["environments"], data["simulation"]["front"]
    data["simulation"]["world"] = PLANE
    config = parse_experiment(data)
    assert not config.environments and "environments" not in config.to_dict()
