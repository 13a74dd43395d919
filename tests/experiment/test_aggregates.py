"""The aggregates the dashboard and the report read at scale (`pyrevolve.experiment.aggregates`)
equal the same things computed from every stored row in Python, on a small database with
ties, missing values and (a run with environments) missing evaluations; the report on it is
what it was before it read aggregates (best_individuals.txt and summary.json as recorded then,
the figures the same PNGs as drawn from every row); and a database without the indexes reads
the same, its store adding them."""

from __future__ import annotations

import contextlib
import io
import json
import os
import sqlite3
import uuid
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from small_database import write_database
from sqlalchemy import create_engine
from sqlalchemy.orm import Session

from pyrevolve.experiment import aggregates
from pyrevolve.experiment.aggregates import TABLE_KEYS, IndividualSummary
from pyrevolve.experiment.plots import environments_figure, fitness_figure
from pyrevolve.experiment.reader import ExperimentReader
from pyrevolve.experiment.report import open_store, write_report
from pyrevolve.experiment.storage import IndividualRow, StoredIndividual

GOLDEN = Path(__file__).resolve().parents[1] / "data" / "report_scale"
POSTGRES = os.environ.get("REVOLVE_TEST_POSTGRES", "")
ENVIRONMENTS = ("plane", "tilted5")


@pytest.fixture(scope="module")
def one_world(tmp_path_factory: pytest.TempPathFactory) -> Path:
    output = tmp_path_factory.mktemp("aggregates") / "one_world"
    write_database(output).close()
    return output


@pytest.fixture(scope="module")
def environments(tmp_path_factory: pytest.TempPathFactory) -> Path:
    output = tmp_path_factory.mktemp("aggregates") / "environments"
    write_database(output, environments=ENVIRONMENTS).close()
    return output


def everything(output: Path) -> tuple[list[StoredIndividual], list[Any], dict[int, dict]]:
    """Every stored individual, generation and fitness per environment, read whole."""
    store = open_store(output)
    try:
        results = store.environment_results()
        fitness = {i: {e: r.fitness for e, r in by.items()} for i, by in results.items()}
        return store.individuals(), store.generations(), fitness
    finally:
        store.close()


def value(individual: StoredIndividual, key: str, fitness: dict[int, dict]) -> Any:
    """The table's value of ``key`` for ``individual`` (None: missing)."""
    if key == "parents":
        parents = individual.parents
        return None if not parents else (parents[0], parents[1] if len(parents) > 1 else -1)
    if key.startswith("env:"):
        return fitness.get(individual.id, {}).get(key[4:])
    return {
        "id": individual.id,
        "generation": individual.generation,
        "fitness": individual.fitness,
        "status": individual.status,
        "size": individual.morphology.get("absolute_size"),
        "hinges": individual.morphology.get("hinge_count"),
    }[key]


def expected_order(
    individuals: list[StoredIndividual], key: str, descending: bool, fitness: dict[int, dict]
) -> list[int]:
    """The ids in the table's order: by the value, missing values last, ties by id."""
    by_id = sorted(individuals, key=lambda i: i.id)
    known = [i for i in by_id if value(i, key, fitness) is not None]
    known.sort(key=lambda i: value(i, key, fitness), reverse=descending)  # stable: ties by id
    return [i.id for i in known] + [i.id for i in by_id if value(i, key, fitness) is None]


@contextlib.contextmanager
def database(output: Path) -> Iterator[Session]:
    """A session on the experiment's database (``info["environments"]``: whether it has
    evaluations per environment)."""
    engine = create_engine(f"sqlite:///{output / 'experiment.sqlite'}")
    try:
        with Session(engine) as session:
            session.info["environments"] = "environments" in output.name
            yield session
    finally:
        engine.dispose()


def walk(session: Any, key: str, descending: bool, only: Any = None) -> list[Any]:
    """Every page of 7 rows in turn, from a `Session` (experiment 1) or an
    `ExperimentReader`."""
    pages, offset = [], 0
    while True:
        options = {"key": key, "descending": descending, "offset": offset, "limit": 7}
        if isinstance(session, ExperimentReader):
            page = session.query(
                aggregates.table_page, **options, only=only, environments=session.environments
            )
        else:
            environments = ENVIRONMENTS if session.info["environments"] else ()
            page = aggregates.table_page(
                session, 1, **options, only=only, environments=environments
            )
        pages.append(page)
        offset += 7
        if offset >= page.total:
            return pages


@pytest.mark.parametrize("which", ["one_world", "environments"])
def test_table_pages_in_every_order_are_every_row_sorted(which: str, request: Any) -> None:
    output = request.getfixturevalue(which)
    individuals, generations, fitness = everything(output)
    survivors = list(generations[-1].members)
    with database(output) as session:
        keys = [*TABLE_KEYS, *(f"env:{e}" for e in ENVIRONMENTS if session.info["environments"])]
        assert len(keys) == (9 if which == "environments" else 7)
        for key in keys:
            for descending in (True, False):
                pages = walk(session, key, descending)
                assert {p.total for p in pages} == {len(individuals)}
                shown = [r.id for p in pages for r in p.rows]
                assert shown == expected_order(individuals, key, descending, fitness), key
                mine = [i for i in individuals if i.id in survivors]
                pages = walk(session, key, descending, only=survivors)
                assert {p.total for p in pages} == {len(survivors)}
                shown = [r.id for p in pages for r in p.rows]
                assert shown == expected_order(mine, key, descending, fitness), key
        page = aggregates.table_page(session, 1, offset=len(individuals), limit=5)
        assert page.total == len(individuals) and page.rows == []  # past the end
        rows = walk(session, "id", False)[0]
        everyone = aggregates.table_page(
            session, 1, key="id", descending=False, limit=30, environments=ENVIRONMENTS
        )
    by_id = {i.id: i for i in individuals}
    assert rows.rows == [IndividualSummary.of(by_id[i]) for i in sorted(by_id)[:7]]
    assert everyone.rows == [IndividualSummary.of(by_id[i]) for i in sorted(by_id)]
    expected = {i: {e: f[e] for e in ENVIRONMENTS if e in f} for i, f in fitness.items()}
    assert everyone.environments == expected  # ({} for a one-world run)
    ties = [i.fitness for i in individuals]
    assert len(set(ties)) < len(ties) and None in ties  # the orders were put to the test
    assert any(not i.morphology for i in individuals) and any(
        len(i.parents) == 1 for i in individuals
    )


def test_counts_best_and_series_equal_every_row_in_python(environments: Path) -> None:
    individuals, generations, fitness = everything(environments)
    scored = sorted(
        (i for i in individuals if i.fitness is not None), key=lambda i: (-i.fitness, i.id)
    )
    with ExperimentReader(environments) as reader:
        overview = reader.query(aggregates.overview)
        ranked = reader.query(aggregates.ranked, 4)
        best = reader.query(aggregates.best_per_environment, ENVIRONMENTS)
        numbers, series = reader.query(aggregates.environment_series, ENVIRONMENTS)
        shown = [g.number for g in generations[::2]]
        morphology = reader.query(aggregates.survivors_morphology, shown)
    statuses: dict[str, int] = {}
    for individual in individuals:
        statuses[individual.status] = statuses.get(individual.status, 0) + 1
    assert overview == aggregates.Overview(
        len(individuals), dict(sorted(statuses.items())), (scored[0].id, scored[0].fitness)
    )
    assert ranked == scored[:4]
    for environment in ENVIRONMENTS:
        there = [(-f[environment], i) for i, f in fitness.items() if f.get(environment) is not None]
        top = min(there)
        assert best[environment] == (top[1], -top[0])
    assert numbers == [g.number for g in generations]
    for g, number in zip(generations, numbers, strict=True):
        assert g.number == number
        for environment in ENVIRONMENTS:
            values = [
                float(f)
                for i in g.members
                if (f := fitness.get(i, {}).get(environment)) is not None
            ]
            k = numbers.index(number)
            assert series[environment][0][k] == (max(values) if values else None)
            assert series[environment][1][k] == (sum(values) / len(values) if values else None)
    by_id = {i.id: i for i in individuals}
    assert morphology == {
        g.number: [by_id[i].morphology for i in g.members] for g in generations[::2]
    }


def test_ancestry_survival_and_children_equal_every_row_in_python(one_world: Path) -> None:
    individuals, generations, _ = everything(one_world)
    by_id = {i.id: i for i in individuals}
    parents = 0
    with ExperimentReader(one_world) as reader:
        for individual in individuals[::3]:
            survived = reader.query(aggregates.survived, individual.id, individual.generation)
            assert survived == [g.number for g in generations if individual.id in g.members]
            children = reader.query(aggregates.children_of, individual.id, survived)
            assert children == [i.id for i in individuals if individual.id in i.parents]
            parents += bool(children)
            lineage = reader.query(aggregates.lineage, individual.id)
            expected, todo = set(), [individual.id]
            while todo:
                current = todo.pop()
                if current not in expected:
                    expected.add(current)
                    todo.extend(by_id[current].parents)
            assert lineage == [IndividualSummary.of(by_id[i]) for i in sorted(expected)]
        assert reader.query(aggregates.lineage, 10_000) == []
    assert parents >= 3  # not only childless ones


def png(figure: Any) -> bytes:
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png")
    return buffer.getvalue()


@pytest.mark.parametrize("which", ["one_world", "environments"])
def test_the_report_is_what_it_was_before_it_read_aggregates(which: str, request: Any) -> None:
    output = request.getfixturevalue(which)
    files = write_report(output, video=False)
    golden = GOLDEN / which
    assert files["best_table"].read_text() == (golden / "best_individuals.txt").read_text()
    summary = json.loads(files["summary"].read_text())
    assert all(session.pop("started") > 0 for session in summary["software"])
    assert summary == json.loads((golden / "summary.json").read_text())
    _, generations, fitness = everything(output)
    assert files["fitness"].read_bytes() == png(fitness_figure("small", generations))
    if which == "environments":  # the figure as drawn from every row before
        series = {}
        for environment in ENVIRONMENTS:
            values = [
                [f for i in g.members if (f := fitness.get(i, {}).get(environment)) is not None]
                for g in generations
            ]
            series[environment] = (
                [max(v) if v else None for v in values],
                [sum(v) / len(v) if v else None for v in values],
            )
        numbers = [g.number for g in generations]
        drawn = png(environments_figure("small", numbers, ENVIRONMENTS, series))
        assert files["environments"].read_bytes() == drawn


def test_a_database_without_the_indexes_reads_the_same_and_its_store_adds_them(
    one_world: Path, tmp_path: Path
) -> None:
    def indexes(path: Path) -> set[str]:
        with sqlite3.connect(path) as connection:
            rows = connection.execute("SELECT name FROM sqlite_master WHERE type = 'index'")
            return {name for (name,) in rows if name.startswith("ix_individual_")}

    added = {
        f"ix_individual_{k}"
        for k in ("fitness", "generation", "status", "size", "hinges", "parents")
    }
    assert added <= indexes(one_world / "experiment.sqlite")
    old = tmp_path / "old"
    old.mkdir()
    (old / "experiment.sqlite").write_bytes((one_world / "experiment.sqlite").read_bytes())
    with sqlite3.connect(old / "experiment.sqlite") as connection:
        for name in added:
            connection.execute(f"DROP INDEX {name}")
    assert not added & indexes(old / "experiment.sqlite")
    with ExperimentReader(one_world) as new, ExperimentReader(old) as before:
        for key in ("fitness", "size", "parents"):
            page = {"key": key, "descending": False, "limit": 100}
            assert before.query(aggregates.table_page, **page) == new.query(
                aggregates.table_page, **page
            )
    assert not added & indexes(old / "experiment.sqlite")  # read-only: nothing added
    store = open_store(old)
    store.close()
    assert added <= indexes(old / "experiment.sqlite")
    with ExperimentReader(old) as reader:
        query = IndividualRow.generation == 0
        assert [i.generation for i in reader.query(aggregates.summaries, query)] == [0] * 6


@pytest.mark.skipif(not POSTGRES, reason="REVOLVE_TEST_POSTGRES is not set (a PostgreSQL URL)")
def test_postgresql_gives_what_sqlite_gives(environments: Path, tmp_path: Path) -> None:
    name = f"small-{uuid.uuid4().hex[:12]}"
    store = write_database(tmp_path, environments=ENVIRONMENTS, database=POSTGRES, name=name)
    try:
        survivors = list(store.generations()[-1].members)
        with database(environments) as local, ExperimentReader(database=POSTGRES, name=name) as pg:
            for key in [*TABLE_KEYS, *(f"env:{e}" for e in ENVIRONMENTS)]:
                for descending in (True, False):
                    for only in (None, survivors):
                        assert walk(pg, key, descending, only) == walk(
                            local, key, descending, only
                        ), key
            for query, args in [
                (aggregates.overview, ()),
                (aggregates.ranked, (10,)),
                (aggregates.best_per_environment, (ENVIRONMENTS,)),
                (aggregates.environment_series, (ENVIRONMENTS,)),
                (aggregates.survivors_morphology, ([0, 2, 4],)),
                (aggregates.lineage, (29,)),
                (aggregates.survived, (6, 0)),
                (aggregates.children_of, (6, [0, 1, 2, 3, 4])),
            ]:
                assert pg.query(query, *args) == query(local, 1, *args), query.__name__
    finally:
        store.delete()
