"""Whole experiments: μ+λ keeps its best, every individual is stored with its parents, the seed
fixes the result for any evaluator, a killed run resumes to the same result, faults are retried."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml
from faulty_robots import crash_or_hang

from pyrevolve.experiment.config import parse_experiment
from pyrevolve.experiment.report import open_store, write_report
from pyrevolve.experiment.runner import ExperimentRun

ROOT = Path(__file__).resolve().parents[2]


def experiment(
    tmp: Path,
    *,
    evaluator: str = "serial",
    workers: int | None = None,
    generations: int = 3,
    size: int = 6,
    evaluation_time: float = 1.5,
    name: str = "small",
) -> dict:
    return {
        "name": name,
        "seed": 11,
        "output": str(tmp),
        "genotype_config": {
            "min_parts": 4,
            "max_parts": 9,
            "init_n_parts_mu": 6,
            "init_n_parts_sigma": 2,
            "mutation_p_mutate_oscillators": 0.8,
            "mutation_p_duplicate_subtree": 0.2,
        },
        "population": {"size": size, "offspring": size, "generations": generations},
        "simulation": {
            "world": str(ROOT / "worlds" / "plane.world"),
            "model_path": [str(ROOT / "models")],
            "evaluation_time": evaluation_time,
            "grace_time": 0.5,
        },
        "evaluator": {"type": evaluator, "workers": workers, "timeout": 60},
    }


def run(data: dict, **options: object) -> ExperimentRun:
    runner = ExperimentRun(
        parse_experiment(data), report=lambda line: None, progress=False, **options
    )
    runner.run()
    return runner


def contents(output: Path) -> list[tuple]:
    store = open_store(output)
    rows = [
        (i.id, i.generation, i.genotype, i.parents, i.fitness, i.status)
        for i in store.individuals()
    ]
    generations = [(g.number, tuple(g.members), g.best) for g in store.generations()]
    store.close()
    return [*rows, *generations]


def test_steady_state_keeps_its_best_and_stores_everyone(tmp_path: Path) -> None:
    run(experiment(tmp_path))
    store = open_store(tmp_path)
    generations = store.generations()
    assert [g.number for g in generations] == [0, 1, 2]
    best = [g.best for g in generations]
    assert best == sorted(best)  # never worse from one generation to the next
    individuals = store.individuals()
    assert [i.id for i in individuals] == list(range(1, 19))  # 6 + 2 × 6, all stored
    assert all(i.parents == () for i in individuals if i.generation == 0)
    ids = {i.id for i in individuals}
    assert all(i.parents and set(i.parents) <= ids for i in individuals if i.generation > 0)
    assert store.finished
    files = write_report(tmp_path, video=False)
    assert files["fitness"].stat().st_size > 10_000 and files["best_yaml"].read_text().startswith(
        "id:"
    )


def test_same_seed_same_experiment_serially_and_with_two_processes(tmp_path: Path) -> None:
    run(experiment(tmp_path / "serial"))
    run(experiment(tmp_path / "process", evaluator="process", workers=2))
    assert contents(tmp_path / "serial") == contents(tmp_path / "process")


def test_evaluation_threads_give_the_serial_experiment_learning_included(tmp_path: Path) -> None:
    def learning(output: Path, evaluator: str, workers: int | None = None) -> dict:
        data = experiment(output, evaluator=evaluator, workers=workers, generations=1, size=4)
        data["learning"] = {"type": "cmaes", "budget": 4, "popsize": 2}  # 2 learners at once
        data["simulation"]["evaluation_time"] = 1.0
        return data

    run(learning(tmp_path / "serial", "serial"))
    run(learning(tmp_path / "thread", "thread", workers=2))
    assert contents(tmp_path / "thread") == contents(tmp_path / "serial")
    phenotypes = []
    for folder in ("serial", "thread"):
        store = open_store(tmp_path / folder)
        phenotypes.append([(i.phenotype, i.message) for i in store.individuals()])
        store.close()
    assert phenotypes[0] == phenotypes[1]
    assert any("learned over" in message for _, message in phenotypes[0])


def test_dask_gives_the_same_experiment(tmp_path: Path) -> None:
    pytest.importorskip("dask.distributed")
    run(experiment(tmp_path / "process", evaluator="process", workers=2, generations=2))
    run(experiment(tmp_path / "dask", evaluator="dask", workers=2, generations=2))
    assert contents(tmp_path / "process") == contents(tmp_path / "dask")


def test_a_finished_experiment_says_so(tmp_path: Path) -> None:
    data = experiment(tmp_path, generations=1, size=3)
    run(data)
    lines: list[str] = []
    again = ExperimentRun(parse_experiment(data), report=lines.append, progress=False)
    assert again.run() is False and "already finished" in lines[0]


def test_killed_runs_resume_to_the_uninterrupted_result(tmp_path: Path) -> None:
    reference, killed = tmp_path / "reference", tmp_path / "killed"
    data = experiment(reference, evaluator="process", workers=2, generations=4, evaluation_time=4.0)
    run(data)
    data["output"] = str(killed)
    path = tmp_path / "killed.yaml"
    path.write_text(yaml.safe_dump(data))
    command = [sys.executable, "-m", "pyrevolve.cli", "evolve", str(path), "--no-report", "-q"]
    for stop_after in (3, 9, 16):  # individuals stored: in generation 0, 1 and 2
        kill_when_stored(command, killed, stop_after)
        store = open_store(killed)
        assert not store.finished and len(store.individuals()) < 24  # really killed mid-run
        store.close()
    result = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    assert contents(killed) == contents(reference)


def kill_when_stored(command: list[str], output: Path, individuals: int) -> None:
    """Run ``command`` and SIGKILL it (the runner and its workers, at once) as soon as its
    database holds ``individuals`` individuals."""
    process = subprocess.Popen(
        command,
        cwd=ROOT,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and process.poll() is None:
        db = output / "experiment.sqlite"
        if db.exists() and _count(db) >= individuals:
            break
        time.sleep(0.005)
    os.killpg(process.pid, signal.SIGKILL)
    process.wait()


def _count(db: Path) -> int:
    import sqlite3

    try:
        with sqlite3.connect(db, timeout=0.1) as connection:
            return connection.execute("select count(*) from individual").fetchone()[0]
    except sqlite3.Error:
        return 0


def test_crashing_and_hanging_robots_are_recorded_as_failed_and_the_run_completes(
    tmp_path: Path,
) -> None:
    data = experiment(tmp_path, evaluator="process", workers=2, generations=2, size=4)
    data["evaluator"]["timeout"] = 3
    runner = run(data, evaluate_function=crash_or_hang)
    store = open_store(tmp_path)
    status = {i.id: (i.status, i.message) for i in store.individuals()}
    assert status[2][0] == "failed" and "died" in status[2][1] and "3 attempts" in status[2][1]
    assert status[3][0] == "failed" and "longer than 3 s" in status[3][1]
    assert all(s == "ok" for i, (s, _) in status.items() if i not in (2, 3))
    assert store.finished and len(store.generations()) == 2
    assert runner.store.finished


def test_plasticoding_experiments_run_and_are_reproducible(tmp_path: Path) -> None:
    def plasticoding(out: Path, evaluator: str) -> dict:
        data = experiment(out, evaluator=evaluator, workers=2, generations=2, size=4)
        data["genotype"] = "plasticoding"
        data["genotype_config"] = {"max_structural_modules": 15, "i_iterations": 2}
        return data

    run(plasticoding(tmp_path / "serial", "serial"))
    run(plasticoding(tmp_path / "process", "process"))
    assert contents(tmp_path / "serial") == contents(tmp_path / "process")
    store = open_store(tmp_path / "serial")
    # Revolve's grammar text: one line per letter, the core's rule among them
    assert all(
        any(line.split()[0] == "C" for line in i.genotype.splitlines()) for i in store.individuals()
    )
    assert len(store.generations()) == 2


def test_learning_records_the_learned_fitness_and_weights(tmp_path: Path) -> None:
    data = experiment(tmp_path, generations=1, size=3, evaluation_time=2.0)
    data["learning"] = {"type": "cmaes", "budget": 8, "popsize": 4}
    run(data)
    store = open_store(tmp_path)
    learned = [i for i in store.individuals() if "learned over" in i.message]
    assert learned, [i.message for i in store.individuals()]
    gains = []
    for individual in learned:
        initial = float(individual.message.split("fitness ")[1].split(" ->")[0])
        assert individual.fitness >= initial  # learning keeps the best, the initial included
        gains.append(individual.fitness / initial)
    # on this seed, 8 CMA-ES evaluations make robot 1 walk about 7 times as fast (1.1e-4 ->
    # 7.5e-4); a learner that returned its start would give 1
    assert max(gains) > 3.0, gains


KILL_IN_COMMIT = """
import os, sys, time
from sqlalchemy.orm import Session
marker, count = sys.argv[1], int(sys.argv[2])
original = Session.commit
calls = []
def slow_commit(self):
    calls.append(1)
    if len(calls) == count:  # inside this write: tell the test, then wait to be killed
        self.flush()
        open(marker, "w").close()
        time.sleep(60)
    return original(self)
Session.commit = slow_commit
from pyrevolve.cli import main
sys.exit(main(sys.argv[3:]))
"""


def test_a_run_killed_during_a_database_write_resumes_to_the_same_result(tmp_path: Path) -> None:
    reference, killed = tmp_path / "reference", tmp_path / "killed"
    data = experiment(reference, evaluator="serial", generations=3, size=4, evaluation_time=1.0)
    run(data)
    data["output"] = str(killed)
    path = tmp_path / "killed.yaml"
    path.write_text(yaml.safe_dump(data))
    marker = tmp_path / "in_commit"
    # commits: the experiment row, the software row, individuals 1-4, generation 0; no. 8
    # writes individual 5
    process = subprocess.Popen(
        [
            sys.executable,
            "-c",
            KILL_IN_COMMIT,
            str(marker),
            "8",
            "evolve",
            str(path),
            "-q",
            "--no-report",
        ],
        cwd=ROOT,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    deadline = time.monotonic() + 120
    while not marker.exists() and time.monotonic() < deadline and process.poll() is None:
        time.sleep(0.01)
    assert marker.exists(), "the run never reached the write"
    os.killpg(process.pid, signal.SIGKILL)  # mid-transaction: the row was flushed, not committed
    process.wait()
    store = open_store(killed)
    # the half-written row of individual 5 is not there; the four before it are
    assert [i.id for i in store.individuals()] == [1, 2, 3, 4] and not store.finished
    store.close()
    command = [sys.executable, "-m", "pyrevolve.cli", "evolve", str(path), "-q", "--no-report"]
    result = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    assert contents(killed) == contents(reference)


def test_a_resume_on_other_software_warns_names_both_and_still_finishes(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    import json
    import sqlite3

    import mujoco

    from pyrevolve.cli import main

    data = experiment(tmp_path, generations=2, size=3, evaluation_time=1.0)
    run(data)
    reference = contents(tmp_path)
    # as if killed during generation 1 of a run started under another MuJoCo
    with sqlite3.connect(tmp_path / "experiment.sqlite") as db:
        db.execute("update experiment set status = 'running', finished = null")
        db.execute("delete from generation where number = 1")
        db.execute("delete from individual where generation = 1 and individual_id > 4")
        (versions,) = db.execute("select versions from software").fetchone()
        edited = {**json.loads(versions), "mujoco": "3.3.0"}
        db.execute("update software set versions = ?", (json.dumps(edited),))
    path = tmp_path / "experiment.yaml"
    path.write_text(yaml.safe_dump(data))
    assert main(["evolve", str(path), "-q", "--no-report"]) == 0
    warnings = [line for line in capsys.readouterr().err.splitlines() if "bitwise" in line]
    assert len(warnings) == 1 and warnings[0].startswith("warning: experiment 'small' ran with")
    assert "mujoco 3.3.0" in warnings[0] and f"mujoco {mujoco.__version__}" in warnings[0]
    assert contents(tmp_path) == reference  # the run finished (same software in fact)
    store = open_store(tmp_path)
    sessions = store.software_sessions()
    store.close()
    assert [s.from_generation for s in sessions] == [0, 1]
    assert sessions[1].versions["mujoco"] == mujoco.__version__
    files = write_report(tmp_path, video=False)
    table = files["best_table"].read_text().splitlines()
    assert "mujoco 3.3.0" in table[0] and table[1].startswith("# software (from generation 1):")
    summary = json.loads(files["summary"].read_text())
    assert [s["mujoco"] for s in summary["software"]] == ["3.3.0", mujoco.__version__]


def test_a_resume_on_the_same_software_does_not_warn(tmp_path: Path) -> None:
    import sqlite3
    import warnings

    data = experiment(tmp_path, generations=1, size=3, evaluation_time=1.0)
    run(data)
    with sqlite3.connect(tmp_path / "experiment.sqlite") as db:
        db.execute("update experiment set status = 'running', finished = null")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        run(data)
    store = open_store(tmp_path)
    assert len(store.software_sessions()) == 2
    store.close()


def cppnwin_bo(tmp: Path, evaluator: str, workers: int | None = None) -> dict:
    """CPPNWIN bodies whose CPG brains BO learns before their fitness counts."""
    data = experiment(tmp, evaluator=evaluator, workers=workers, generations=2, size=3)
    data["seed"] = 6  # random CPPNWIN bodies often have fewer than two hinges: here 4 of 6 learn
    data["genotype"] = "cppnwin"
    data["genotype_config"] = {"max_parts": 8}
    data["population"].update(crossover_probability=1.0, mutation_probability=1.0)
    data["simulation"]["evaluation_time"] = 1.0
    data["learning"] = {"type": "bo", "budget": 5, "init_samples": 2}
    return data


def test_cppnwin_with_bo_learning_is_the_same_under_every_evaluator_and_resumes(
    tmp_path: Path,
) -> None:
    pytest.importorskip("dask.distributed")
    reference = tmp_path / "serial"
    run(cppnwin_bo(reference, "serial"))
    rows = contents(reference)
    store = open_store(reference)
    learned = [i for i in store.individuals() if "learned over 5 evaluations" in i.message]
    store.close()
    assert len(learned) == 4, rows  # bodies with at least two CPG weights learn
    run(cppnwin_bo(tmp_path / "process", "process", workers=2))
    assert contents(tmp_path / "process") == rows
    run(cppnwin_bo(tmp_path / "dask", "dask", workers=2))
    assert contents(tmp_path / "dask") == rows
    # SIGKILL mid-run, then resume
    killed = tmp_path / "killed"
    path = tmp_path / "killed.yaml"
    path.write_text(yaml.safe_dump(cppnwin_bo(killed, "process", workers=2)))
    command = [sys.executable, "-m", "pyrevolve.cli", "evolve", str(path), "--no-report", "-q"]
    kill_when_stored(command, killed, 4)  # into generation 1
    store = open_store(killed)
    assert not store.finished and len(store.individuals()) < 6
    store.close()
    result = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    assert contents(killed) == rows
