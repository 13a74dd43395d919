"""The same experiment stored in PostgreSQL and in SQLite is the same experiment.

Needs a server: set ``REVOLVE_TEST_POSTGRES`` to an SQLAlchemy URL such as
``postgresql+psycopg://revolve:revolve@127.0.0.1:5432/revolve_test`` (``.ci/run`` does).
"""

from __future__ import annotations

import csv
import os
import uuid
from pathlib import Path
from typing import Any

import pytest
from test_experiment_export import _reference_rows, _synthetic, run_tiny

from pyrevolve.cli import main
from pyrevolve.experiment.storage import ExperimentStore

URL = os.environ.get("REVOLVE_TEST_POSTGRES", "")

pytestmark = pytest.mark.skipif(
    not URL,
    reason="REVOLVE_TEST_POSTGRES is not set (a PostgreSQL URL, e.g. "
    "postgresql+psycopg://revolve:revolve@127.0.0.1:5432/revolve_test; .ci/run sets it)",
)


def _contents(store: ExperimentStore) -> tuple[list[Any], list[Any]]:
    """Everything stored except wall-clock timings."""
    individuals = [
        (i.id, i.generation, i.genotype, i.phenotype, i.parents, i.fitness, i.status, i.message,
         i.behaviour, i.morphology)
        for i in store.individuals()
    ]  # fmt: skip
    generations = [
        (g.number, list(g.members), g.best, g.mean, g.worst, g.evaluations)
        for g in store.generations()
    ]
    return individuals, generations


def _rows_without_seconds(path: Path) -> list[dict[str, str]]:
    with path.open(newline="") as handle:
        return [{k: v for k, v in row.items() if k != "seconds"} for row in csv.DictReader(handle)]


def test_postgres_stores_the_same_experiment_as_sqlite(tmp_path: Path) -> None:
    name = f"tiny-{uuid.uuid4().hex[:12]}"
    postgres_run = run_tiny(tmp_path / "postgres", name=name, database=URL)
    postgres = postgres_run.store
    try:
        assert postgres.engine.dialect.name == "postgresql"
        sqlite_run = run_tiny(tmp_path / "sqlite", name=name)
        individuals, generations = _contents(sqlite_run.store)
        software = [s.versions for s in sqlite_run.store.software_sessions()]
        sqlite_run.store.close()
        assert len(individuals) == 8 and len(generations) == 2
        assert postgres.finished
        assert _contents(postgres) == (individuals, generations)
        assert [s.versions for s in postgres.software_sessions()] == software
        assert not (tmp_path / "postgres" / "experiment.sqlite").exists()
        # exporting from the server gives the same table as exporting from the file
        server_csv, file_csv = tmp_path / "postgres.csv", tmp_path / "sqlite.csv"
        argv = ["export", str(tmp_path / "postgres"), "--format", "csv", "-o", str(server_csv)]
        assert main([*argv, "--database", URL, "--name", name]) == 0
        assert (
            main(["export", str(tmp_path / "sqlite"), "--format", "csv", "-o", str(file_csv)]) == 0
        )
        assert _rows_without_seconds(server_csv) == _rows_without_seconds(file_csv)
        # opened again (as a resumed run does), the server still holds the finished experiment
        again = ExperimentStore(URL, name, seed=postgres_run.config.seed, config=postgres.config)
        assert not again.is_new and again.finished
        again.close()
    finally:
        postgres.delete()  # other runs share the database


def test_the_streamed_export_from_the_server_is_the_one_from_the_file(tmp_path: Path) -> None:
    """The survivals unnested by PostgreSQL (json_array_elements_text), its REPEATABLE READ
    snapshot and its server-side cursors give the table SQLite gives, at every page size."""
    from pyrevolve.experiment.export import csv_rows

    name = f"synthetic-{uuid.uuid4().hex[:12]}"
    server = _synthetic(tmp_path, True, url=URL, name=name)
    try:
        local = _synthetic(tmp_path, True, name=name)
        header, rows = csv_rows(local)
        padded = [{k: r.get(k, "") for k in header} for r in rows]
        assert [{k: r.get(k, "") for k in header} for r in _reference_rows(local)] == padded
        local.close()
        for page in (1, 4, 1000):
            assert csv_rows(server, page=page) == (header, rows)
    finally:
        server.delete()
