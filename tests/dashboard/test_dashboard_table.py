"""The dashboard's paged table (``/api/table``): every page in every order is the stored rows
sorted (missing values last either way, ties by id), with the right totals, of everyone or of
the last generation's survivors; bad parameters are one-line 400s; a plot asked for by many
at once is drawn once."""

from __future__ import annotations

import json
import sys
import threading
import time
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import pytest
from test_dashboard_server import Dashboard

from pyrevolve.dashboard import data as data_module
from pyrevolve.dashboard.data import DEFAULT_MEASURES, DashboardData
from pyrevolve.experiment.reader import ExperimentReader

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "experiment"))
from small_database import write_database

ENVIRONMENTS = ("plane", "tilted5")


@pytest.fixture(scope="module")
def stored(tmp_path_factory: pytest.TempPathFactory) -> Path:
    output = tmp_path_factory.mktemp("table") / "run"
    write_database(output, environments=ENVIRONMENTS).close()
    return output


@pytest.fixture(scope="module")
def dashboard(stored: Path) -> Iterator[Dashboard]:
    served = Dashboard(stored)
    yield served
    code, err = served.stop()
    assert code == 0 and "Traceback" not in err, err


def value(row: dict[str, Any], key: str) -> Any:
    if key == "parents":
        parents = row["parents"]
        return None if not parents else (parents[0], parents[1] if len(parents) > 1 else -1)
    if key.startswith("env:"):
        return row["environments"].get(key[4:])
    return row[key]


def sorted_ids(rows: list[dict[str, Any]], key: str, order: str) -> list[int]:
    """The ids in the table's order, sorted here from every row."""
    by_id = sorted(rows, key=lambda r: r["id"])
    known = [r for r in by_id if value(r, key) is not None]
    known.sort(key=lambda r: value(r, key), reverse=order == "desc")  # stable: ties by id
    return [r["id"] for r in known] + [r["id"] for r in by_id if value(r, key) is None]


def pages(dashboard: Dashboard, query: str, size: int = 12) -> tuple[list[dict], set[int]]:
    """Every page of ``size`` rows of ``/api/table?query``: the rows, and the totals seen."""
    rows: list[dict] = []
    totals = set()
    while True:
        page = dashboard.json(f"/api/table?{query}&offset={len(rows)}&limit={size}")
        assert page["offset"] == len(rows)
        rows += page["rows"]
        totals.add(page["total"])
        if len(rows) >= page["total"] or not page["rows"]:
            return rows, totals


def test_every_page_in_every_order_is_the_stored_rows_sorted(dashboard: Dashboard) -> None:
    everyone = dashboard.json("/api/individuals")
    summary = dashboard.json("/api/summary")
    keys = summary["table_keys"]
    assert keys == ["id", "generation", "fitness", "status", "size", "hinges", "parents"] + [
        f"env:{e}" for e in ENVIRONMENTS
    ]
    survivors = set(summary["generations"][-1]["members"])
    for key in keys:
        for order in ("asc", "desc"):
            rows, totals = pages(dashboard, f"sort={key}&order={order}")
            assert totals == {len(everyone)}
            assert [r["id"] for r in rows] == sorted_ids(everyone, key, order), (key, order)
    for key in ("fitness", "parents", "env:tilted5"):  # (test_aggregates has every order)
        for order in ("asc", "desc"):
            mine = [r for r in everyone if r["id"] in survivors]
            rows, totals = pages(dashboard, f"sort={key}&order={order}&survivors=1", size=4)
            assert totals == {len(survivors)}
            assert [r["id"] for r in rows] == sorted_ids(mine, key, order), (key, order)
    rows, _ = pages(dashboard, "sort=id&order=asc", size=100)
    assert rows == everyone  # the same rows as the whole table, with their environments
    assert {e for r in rows for e in r["environments"]} == set(ENVIRONMENTS)
    default = dashboard.json("/api/table")
    assert [r["id"] for r in default["rows"]] == sorted_ids(everyone, "fitness", "desc")


def test_bad_table_parameters_are_one_line_400s(dashboard: Dashboard) -> None:
    for query, words in [
        ("sort=fitnesss", "sort must be one of id, generation"),
        ("sort=env:lava", "got 'env:lava'"),
        ("order=up", "order must be asc or desc, got 'up'"),
        ("limit=0", "limit must be a whole number from 1 to 1000, got '0'"),
        ("limit=5000", "from 1 to 1000"),
        ("offset=-1", "offset must be a whole number from 0"),
        ("survivors=yes", "survivors must be a whole number from 0 to 1"),
    ]:
        status, body = dashboard.get(f"/api/table?{query}")
        error = json.loads(body)["error"]
        assert status == 400 and words in error and "\n" not in error, (query, error)


def test_a_plot_asked_for_at_once_by_many_is_drawn_once(
    stored: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    drawn = []

    def measures_figure(*args: Any) -> Any:
        drawn.append(threading.get_ident())
        time.sleep(0.2)  # the others ask meanwhile
        return figure(*args)

    figure = data_module.measures_figure
    monkeypatch.setattr(data_module, "measures_figure", measures_figure)
    with ExperimentReader(stored) as reader:
        data = DashboardData(reader, tmp_path)
        with ThreadPoolExecutor(4) as pool:
            svgs = list(pool.map(lambda _: data.measures_svg(DEFAULT_MEASURES), range(4)))
        assert len(drawn) == 1 and all(svg is svgs[0] for svg in svgs)
        data.warm()  # the first page's plots: these measures among them, drawn already
        assert len(drawn) == 1 and b"size (modules)" in svgs[0]
