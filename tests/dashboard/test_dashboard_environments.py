"""The dashboard of a run with environments (``simulation.environments``): the individuals
table has each one's fitness per environment, the summary names them, a plot shows them; a
database from before the per-environment table reads as before."""

from __future__ import annotations

import shutil
import sqlite3
import sys
from pathlib import Path

import pytest

from pyrevolve.dashboard.data import DashboardData
from pyrevolve.experiment.config import parse_experiment
from pyrevolve.experiment.reader import ExperimentReader
from pyrevolve.experiment.report import open_store
from pyrevolve.experiment.runner import ExperimentRun

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "experiment"))
from test_environments_experiment import experiment


@pytest.fixture(scope="module")
def finished(tmp_path_factory: pytest.TempPathFactory) -> Path:
    output = tmp_path_factory.mktemp("environments") / "run"
    data = experiment(output)
    data["population"] = {"size": 3, "offspring": 2, "generations": 2}
    ExperimentRun(parse_experiment(data), report=lambda _: None, progress=False).run()
    return output


def test_the_table_and_pages_show_the_fitness_in_each_environment(
    finished: Path, tmp_path: Path
) -> None:
    store = open_store(finished)
    results = store.environment_results()
    store.close()
    with ExperimentReader(finished) as reader:
        data = DashboardData(reader, tmp_path)
        summary = data.summary()
        assert summary["environments"] == ["plane", "tilted5"]
        assert summary["front"] == "total_slaves"
        rows = data.rows()
        assert [r["id"] for r in rows] == list(range(1, 6))
        for row in rows:
            expected = {e: r.fitness for e, r in results[row["id"]].items()}
            assert row["environments"] == {e: expected[e] for e in ("plane", "tilted5")}
        assert data.individual(1)["environments"] == rows[0]["environments"]
        svg = data.environments_svg()
        assert b"<svg" in svg and b"tilted5" in svg


def test_a_database_without_the_environments_table_reads_as_before(
    finished: Path, tmp_path: Path
) -> None:
    old = tmp_path / "old"
    shutil.copytree(finished, old)
    with sqlite3.connect(old / "experiment.sqlite") as connection:
        connection.execute("drop table individual_environment")
    with ExperimentReader(old) as reader:
        assert reader.environment_fitnesses() == {}
        data = DashboardData(reader, tmp_path / "scratch")
        assert len(data.rows()) == 5 and data.summary()["individuals"] == 5
