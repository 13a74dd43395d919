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


# --- streaming: rows read a page at a time, merged by id ----------------------------------


def _synthetic(
    tmp_path: Path, environments: bool = False, url: str = "", name: str = "synthetic"
) -> ExperimentStore:
    """23 individuals with gaps in what each has: survivals in some generations (one in two
    non-adjacent ones, some in none), a behaviour key only the 17th has, a morphology key that
    collides with a behaviour key, and (with ``environments``) fitness in 0, 1 or 2 of them."""
    from pyrevolve.experiment.storage import EnvironmentResult

    config: dict[str, Any] = {"name": name}
    if environments:
        config["environments"] = [{"name": "plane"}, {"name": "hill"}]
    url = url or f"sqlite:///{tmp_path / 'experiment.sqlite'}"
    store = ExperimentStore(url, name, seed=1, config=config)
    individuals = []
    for i in range(1, 24):
        behaviour: dict[str, Any] = {"velocity": i / 10, "displacement": {"x": i, "y": -i}}
        if i == 17:
            behaviour["late_key"] = "only here"
        morphology = {"absolute_size": i % 7, "velocity": i}  # collides: morphology.velocity
        status = "failed" if i % 9 == 0 else "ok"
        fitness = None if status == "failed" else i / 100
        individuals.append(
            StoredIndividual(
                i, i // 5, f"g{i}", f"id: robot{i}\n", (i - 2, i - 1) if i > 2 else (),
                fitness, status, "", behaviour, morphology, float(i),
            )
        )  # fmt: skip
    store.save_individuals(individuals)
    members = {0: [3, 1, 2], 1: [3, 5, 8], 2: [8, 12], 3: [3, 20, 21], 4: [23]}
    for number, survivors in members.items():
        store.save_generation(number, survivors, [0.1] * len(survivors), 3, 1.0)
    if environments:
        for i in range(1, 24):
            for environment in ("plane", "hill")[: i % 3]:
                store.save_environment_result(
                    EnvironmentResult(i, environment, i / 1000, "ok", "", "", {}, {}, 0.1)
                )
    return store


def _reference_rows(store: ExperimentStore) -> list[dict[str, str]]:
    """The CSV rows as the export wrote them when it held every individual in memory."""
    survived: dict[int, list[int]] = {}
    for generation in store.generations():
        for member in generation.members:
            survived.setdefault(member, []).append(generation.number)
    results = store.environment_results()
    rows = []
    for ind in store.individuals():
        row: dict[str, Any] = {
            "id": ind.id, "generation": ind.generation,
            "parents": ";".join(map(str, ind.parents)), "fitness": ind.fitness,
            **{
                f"fitness.{e}": getattr(results.get(ind.id, {}).get(e), "fitness", None)
                for e in store.environments
            },
            "status": ind.status, "message": ind.message, "seconds": ind.seconds,
            **flatten(ind.behaviour),
            **{("morphology.velocity" if k == "velocity" else k): v
               for k, v in ind.morphology.items()},
            "survived_generations": ";".join(map(str, survived.get(ind.id, []))),
        }  # fmt: skip
        rows.append({k: "" if v is None else spelled(v) for k, v in row.items()})
    return rows


@pytest.mark.parametrize("environments", [False, True])
def test_csv_pages_neither_drop_nor_repeat_a_row(tmp_path: Path, environments: bool) -> None:
    from pyrevolve.experiment.export import csv_rows, export_csv

    store = _synthetic(tmp_path, environments)
    try:
        expected = _reference_rows(store)
        header, rows = csv_rows(store)
        assert header[-1] == "survived_generations" and "late_key" in header
        assert "morphology.velocity" in header and header.count("velocity") == 1
        assert [{k: r.get(k, "") for k in header} for r in expected] == [
            {k: r.get(k, "") for k in header} for r in rows
        ]
        assert [r["survived_generations"] for r in rows][:5] == ["0", "0", "0;1;3", "", "1"]
        written = {}
        for page in (1, 2, 3, 5, 22, 23, 24, 1000):  # every boundary, and one page for all
            path = export_csv(store, tmp_path / f"page{page}.csv", page=page)
            written[page] = path.read_bytes()
            assert csv_rows(store, page=page) == (header, rows)
        assert len(set(written.values())) == 1
        with (tmp_path / "page1.csv").open(newline="") as handle:
            assert [{k: v for k, v in r.items()} for r in csv.DictReader(handle)] == [
                {k: r.get(k, "") for k in header} for r in expected
            ]
    finally:
        store.close()


def test_survivals_gathered_without_json_functions_match_the_database_s(tmp_path: Path) -> None:
    from sqlalchemy.orm import Session

    from pyrevolve.experiment.export import _survivals_gathered, _survivals_stream

    store = _synthetic(tmp_path)
    try:
        with Session(store.engine) as session:
            unnested = [tuple(r) for r in _survivals_stream(session, store.experiment_id, 2)]
            gathered = list(_survivals_gathered(session, store.experiment_id, 2))
        assert unnested == gathered and unnested[:4] == [(1, 0), (2, 0), (3, 0), (3, 1)]
    finally:
        store.close()


def test_the_export_holds_no_individual_and_reads_one_snapshot(tmp_path: Path) -> None:
    """The export never asks for every individual at once, and what a run adds while it
    reads is not half in it."""
    from pyrevolve.experiment.export import _snapshot, export_revolve

    store = _synthetic(tmp_path)
    try:

        def refused() -> None:
            raise AssertionError("the export read every individual at once")

        store.individuals = refused  # type: ignore[method-assign]
        export_csv_path = export(tmp_path, "csv")
        assert len(list(csv.DictReader(export_csv_path.open()))) == 23
        layout = export_revolve(store, tmp_path / "revolve", images=False, page=4)
        fitness = (layout / "data_fullevolution" / "fitness.csv").read_text().splitlines()
        assert [line.split(",")[0] for line in fitness] == [str(i) for i in range(1, 24)]
        with _snapshot(store) as session:
            from sqlalchemy import func, select

            from pyrevolve.experiment.storage import IndividualRow

            count = select(func.count()).select_from(IndividualRow)
            assert session.scalar(count) == 23
            store.save_individual(
                StoredIndividual(24, 5, "g", "id: r\n", (), 1.0, "ok", "", {}, {}, 0.0)
            )
            assert session.scalar(count) == 23  # the snapshot's
    finally:
        store.close()


def test_scene_rows_are_exported_beside_the_table(tmp_path: Path) -> None:
    from pyrevolve.experiment.evaluation import SceneResult
    from pyrevolve.experiment.export import SCENE_COLUMNS, export_csv, scene_path

    store = _synthetic(tmp_path)
    try:
        assert not scene_path(export_csv(store, tmp_path / "plain.csv")).exists()
        robot = SceneResult(0, "robot", "robot", "evaluated", (0.0, 0.0, 0.05), (0.1, 0.2, 0.03),
                            0.25, {"velocity": 0.5, "displacement": {"x": 0.1}})  # fmt: skip
        companion = SceneResult(1, "companion_1", "robot", "individual 3", (1.0, 0.0, 0.05),
                                (1.0, 0.1, 0.03), None, {"contacts": 2}, 3)  # fmt: skip
        ball = SceneResult(2, "ball", "object", "ball", (0.0, 0.9, 0.1), (0.0, 0.9, 0.1))
        store.save_individual(
            StoredIndividual(30, 6, "g", "id: r\n", (), 1.0, "ok", "", {}, {}, 0.0),
            [ball, robot, companion],  # stored out of slot order
        )
        path = export_csv(store, tmp_path / "all.csv", page=2)
        assert scene_path(path) == tmp_path / "all_scene.csv"
        with scene_path(path).open(newline="") as handle:
            reader = csv.DictReader(handle)
            rows = list(reader)
        assert reader.fieldnames == [
            *SCENE_COLUMNS, "velocity", "displacement.x", "contacts"
        ]  # fmt: skip
        assert [r["slot"] for r in rows] == ["0", "1", "2"]
        assert rows[0]["fitness"] == "0.25" and rows[0]["displacement.x"] == "0.1"
        assert rows[1]["companion_id"] == "3" and rows[1]["contacts"] == "2"
        assert rows[1]["fitness"] == "" and rows[2]["kind"] == "object"
        assert (rows[0]["end.x"], rows[0]["end.y"], rows[0]["end.z"]) == ("0.1", "0.2", "0.03")
        assert {r["id"] for r in rows} == {"30"}
    finally:
        store.close()
