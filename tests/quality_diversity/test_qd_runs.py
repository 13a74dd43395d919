"""Whole quality-diversity runs, tiny: a MAP-Elites run killed (SIGKILL) on a process pool and
resumed on Dask ends as the uninterrupted serial run, archive records included; a CVT run
reports its heatmap and serves it to the dashboard; a novelty run stopped by Ctrl-C resumes to
the uninterrupted result, its novelty archive included."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
import yaml
from sqlalchemy import select
from sqlalchemy.orm import Session

from pyrevolve.experiment.config import parse_experiment
from pyrevolve.experiment.evaluation import evaluate
from pyrevolve.experiment.report import open_store, write_report
from pyrevolve.experiment.runner import ExperimentRun, RunInterrupted
from pyrevolve.experiment.storage import EliteRow, QDGenerationRow

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "reliability"))
from evolve_helpers import evolve_command, kill_session, start, stored, wait_until  # noqa: E402


def experiment(output: Path, population: dict[str, Any], **evaluator: Any) -> dict[str, Any]:
    return {
        "name": "qd",
        "seed": 5,
        "output": str(output),
        "genotype_config": {"min_parts": 4, "max_parts": 10, "init_n_parts_mu": 7},
        "population": {"size": 4, "offspring": 4, "generations": 3, **population},
        "simulation": {
            "world": str(ROOT / "worlds" / "plane.world"),
            "model_path": [str(ROOT / "models")],
            "evaluation_time": 0.5,
            "grace_time": 0.1,
        },
        "evaluator": {"type": "serial", "timeout": 60, **evaluator},
    }


MAP_ELITES = {
    "algorithm": "map_elites",
    "archive": {"measures": ["limbs", "length_of_limbs"], "bins": [4, 4], "selection": "curiosity"},
}


def run(data: dict[str, Any], **options: Any) -> ExperimentRun:
    runner = ExperimentRun(
        parse_experiment(data), report=lambda line: None, progress=False, **options
    )
    try:
        runner.run()
    finally:
        runner.store.close()
    return runner


def contents(output: Path) -> list[tuple]:
    """Everything a run decides: individuals, generations, archive and novelty records."""
    store = open_store(output)
    rows: list[tuple] = [
        (i.id, i.generation, i.genotype, i.parents, i.fitness, i.status)
        for i in store.individuals()
    ]
    rows += [(g.number, tuple(g.members), g.best) for g in store.generations()]
    with Session(store.engine) as session:
        rows += [
            (e.generation, e.cell, e.individual_id, e.fitness, tuple(e.measures))
            for e in session.scalars(select(EliteRow).order_by(EliteRow.id))
        ]
        rows += [
            (q.number, q.qd_score, q.coverage, q.elites, q.best, tuple(q.novelty_archive or ()))
            for q in session.scalars(select(QDGenerationRow).order_by(QDGenerationRow.number))
        ]
    store.close()
    return rows


def test_map_elites_killed_on_processes_and_resumed_on_dask_is_the_serial_run(
    tmp_path: Path,
) -> None:
    pytest.importorskip("dask.distributed")
    run(experiment(tmp_path / "serial", MAP_ELITES))
    reference = contents(tmp_path / "serial")
    assert any(len(r) == 5 for r in reference)  # elites were stored
    killed = tmp_path / "killed"
    path = tmp_path / "killed.yaml"
    path.write_text(yaml.safe_dump(experiment(killed, MAP_ELITES, type="process", workers=2)))
    process = start(evolve_command(path))
    wait_until(lambda: stored(killed) >= 6, process)  # in generation 1
    kill_session(process)  # SIGKILL: the run and its workers, at once
    store = open_store(killed)
    assert not store.finished and len(store.individuals()) < 12  # really killed mid-run
    store.close()
    path.write_text(yaml.safe_dump(experiment(killed, MAP_ELITES, type="dask", workers=1)))
    result = subprocess.run(
        evolve_command(path), cwd=ROOT, capture_output=True, text=True, timeout=300
    )
    assert result.returncode == 0, result.stderr
    assert "resuming experiment 'qd' after generation" in result.stdout
    assert contents(killed) == reference


def test_a_cvt_run_reports_its_archive_and_the_dashboard_links_each_cell_to_its_elite(
    tmp_path: Path,
) -> None:
    from pyrevolve.dashboard.data import DashboardData
    from pyrevolve.experiment.reader import ExperimentReader

    archive = {"measures": ["limbs", "length_of_limbs", "joints"], "type": "cvt", "cells": 8}
    population = {"algorithm": "map_elites", "archive": archive, "generations": 2}
    run(experiment(tmp_path, population))
    files = write_report(tmp_path, video=False)
    assert {"archive", "qd"} <= set(files) and files["archive"].stat().st_size > 5000
    store = open_store(tmp_path)
    last = store.generations()[-1]
    store.close()
    with ExperimentReader(tmp_path) as reader:
        view = DashboardData(reader, tmp_path).archive()
    assert view is not None and not view["exact"]  # three measures shown over two
    assert view["elites"] == len(last.members) and 0 < view["coverage"] <= 1
    assert {c["id"] for c in view["cells"]} <= set(last.members)  # each cell: an elite


NOVELTY = {
    "selection": "novelty",
    "novelty": {"measures": ["limbs", "joints"], "k": 3, "archive_add": 2, "combine": "pareto"},
}
_calls = {"count": 0, "stop_at": None}


def ctrl_c_after(job: str, settings: Any) -> Any:
    """An evaluation; the ``stop_at``-th sends this process Ctrl-C."""
    _calls["count"] += 1
    if _calls["count"] == _calls["stop_at"]:
        os.kill(os.getpid(), signal.SIGINT)
    return evaluate(job, settings)


def test_a_novelty_run_stopped_by_ctrl_c_resumes_to_the_uninterrupted_result(
    tmp_path: Path,
) -> None:
    run(experiment(tmp_path / "reference", NOVELTY))
    reference = contents(tmp_path / "reference")
    assert reference[-1][-1]  # the novelty archive is stored
    data = experiment(tmp_path / "stopped", NOVELTY)
    _calls.update(count=0, stop_at=10)  # in generation 2 (individuals 9-12)
    with pytest.raises(RunInterrupted):
        run(data, evaluate_function=ctrl_c_after)
    assert [g.number for g in open_store(tmp_path / "stopped").generations()] == [0, 1]
    run(data)
    assert contents(tmp_path / "stopped") == reference
