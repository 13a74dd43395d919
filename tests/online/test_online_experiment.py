"""``revolve evolve`` with an ``online:`` section: repetitions, the experiment database, and
a run stopped by Ctrl-C and SIGKILLs at random moments that ends as one never stopped."""

from __future__ import annotations

import csv
import json
import os
import random
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml
from arena_support import GENOTYPE, ROOT

from pyrevolve.experiment.config import ExperimentError, parse_experiment
from pyrevolve.experiment.run_lock import ExperimentLocked
from pyrevolve.online.experiment import OnlineExperimentRun
from pyrevolve.online.records import RECORDS
from pyrevolve.online.store import ID_STRIDE


def online_experiment(output: Path, **online: object) -> dict:
    return {
        "name": "online_test",
        "seed": 3,
        "output": str(output),
        "genotype": "direct_tree",
        "genotype_config": GENOTYPE,
        "population": {"crossover_probability": 0.5},
        "simulation": {
            "world": str(ROOT / "worlds" / "plane.world"),
            "model_path": [str(ROOT / "models")],
        },
        "online": {
            "population_size": 6,
            "population_limit": 10,
            "birth_limit": 16,
            "tournament_size": 2,
            "evaluation_time": 4.0,
            "warmup_time": 1.0,
            "timestep": 0.005,
            "snapshot_interval": 10.0,
            "repetitions": 2,
            **online,
        },
    }


def run_in_process(data: dict) -> None:
    run = OnlineExperimentRun(parse_experiment(data), report=lambda line: None, progress=False)
    try:
        assert run.run()
    finally:
        run.store.close()


def database(output: Path) -> dict[str, list[tuple]]:
    """What the database holds of the run, without row numbers and wall-clock times."""
    queries = {
        "individual": "select individual_id, generation, genotype, phenotype, parents, fitness,"
        " status, message, morphology from individual order by individual_id",
        "online_life": "select run, individual_id, robot_id, birth, birth_time, death_time, cause,"
        " parents from online_life order by run, birth",
        "online_sample": "select run, time, births, individual_id, age, fitness, displacement,"
        " vel, dvel from online_sample order by run, time, id",
        "online_summary": "select run, time, robots, parts, births, deaths from online_summary"
        " order by run, time",
        "status": "select status from experiment",
    }
    with sqlite3.connect(output / "experiment.sqlite") as connection:
        return {name: connection.execute(sql).fetchall() for name, sql in queries.items()}


def records(output: Path) -> dict[str, bytes]:
    return {
        f"run_{r}/{name}": (output / f"run_{r}" / name).read_bytes()
        for r in (0, 1)
        for name in RECORDS
    }


@pytest.fixture(scope="module")
def reference(tmp_path_factory: pytest.TempPathFactory) -> Path:
    output = tmp_path_factory.mktemp("reference")
    run_in_process(online_experiment(output))
    return output


def test_the_database_holds_every_robot_as_the_records_tell_it(reference: Path) -> None:
    stored = database(reference)
    assert stored["status"] == [("finished",)]
    for run in (0, 1):
        folder = reference / f"run_{run}"
        with open(folder / "robots.csv", newline="") as handle:
            robots = list(csv.DictReader(handle))
        with open(folder / "deaths.csv", newline="") as handle:
            deaths = {int(r["robot_id"]): float(r["world_age"]) for r in csv.DictReader(handle)}
        with open(folder / "fitness.csv", newline="") as handle:
            samples = list(csv.DictReader(handle))
        lives = [row for row in stored["online_life"] if row[0] == run]
        assert len(robots) == len(lives) == 16
        for robot, life in zip(robots, lives, strict=True):
            robot_id = int(robot["id"])
            assert life[1] == run * ID_STRIDE + robot_id and life[2] == robot_id
            assert life[4] == float(robot["t_birth"])
            assert life[5] == deaths.get(robot_id)
            assert life[6] == ("culled" if robot_id in deaths else None)
            parents = [int(robot[p]) + run * ID_STRIDE for p in ("parent1", "parent2") if robot[p]]
            assert json.loads(life[7]) == parents
        mine = [row for row in stored["online_sample"] if row[0] == run]
        assert len(mine) == len(samples)
        for row, sample in zip(mine, samples, strict=True):
            assert row[3] == run * ID_STRIDE + int(sample["robot_id"])
            assert row[5] == float(sample["fitness"])
        best = {}
        for row in mine:
            best[row[3]] = max(best.get(row[3], row[5]), row[5])
        individuals = {row[0]: row for row in stored["individual"]}
        for individual_id, value in best.items():
            assert individuals[individual_id][5] == value  # the best fitness of its life
    assert records(reference)["run_0/robots.csv"] != records(reference)["run_1/robots.csv"]


def test_stopped_by_ctrl_c_and_killed_at_random_moments_it_ends_as_an_unstopped_run(
    tmp_path: Path, reference: Path
) -> None:
    data = online_experiment(tmp_path)
    data["evaluator"] = {"type": "serial"}  # in the runner's process (workers: the next test)
    path = tmp_path / "online.yaml"
    path.write_text(yaml.safe_dump(data))
    command = [sys.executable, "-m", "pyrevolve.cli", "evolve", str(path), "--no-report", "-q"]
    rng = random.Random(5)
    # the first stop is a Ctrl-C; then SIGKILLs, each once a random number of robots is stored
    for i, births in enumerate(sorted(rng.sample(range(3, 30), 4))):
        process = subprocess.Popen(
            command, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
            start_new_session=True,
        )  # fmt: skip
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and process.poll() is None:
            if _count(tmp_path / "experiment.sqlite") >= births:
                break
            time.sleep(0.01)
        time.sleep(rng.uniform(0.0, 0.2))
        assert process.poll() is None, process.stderr.read()
        if i == 0:
            process.send_signal(signal.SIGINT)
            _, stderr = process.communicate(timeout=60)
            assert process.returncode == 130
            line = stderr.strip().splitlines()[-1]
            assert line.startswith("interrupted: experiment 'online_test' stopped in run ")
            assert "; each run goes on from its last snapshot: `revolve evolve " in line
            assert database(tmp_path)["status"] == [("interrupted",)]
        else:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait()
            process.stderr.close()
    result = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    assert "resuming from its snapshot" in result.stdout or "run 1" in result.stdout
    assert records(tmp_path) == records(reference)
    assert database(tmp_path) == database(reference)


def _count(db: Path) -> int:
    try:
        with sqlite3.connect(db, timeout=0.1) as connection:
            return connection.execute("select count(*) from individual").fetchone()[0]
    except sqlite3.Error:
        return 0


def test_the_report_of_an_online_run(reference: Path) -> None:
    import imageio.v2 as iio2

    from pyrevolve.experiment.report import write_report

    files = write_report(reference, video=True, video_seconds=1.0)
    expected = {"fitness", "population", "best_table", "best_yaml", "best_sdf", "summary"}
    assert expected <= set(files)
    assert files["fitness"].name == "fitness_births.png" and files["fitness"].stat().st_size
    summary = json.loads(files["summary"].read_text())
    stored = database(reference)
    assert summary["births"] == len(stored["online_life"]) == 32 and summary["runs"] == [0, 1]
    best = max(stored["individual"], key=lambda row: (row[5] is not None, row[5] or 0))
    assert summary["best_id"] == best[0] and summary["best_fitness"] == best[5]
    table = files["best_table"].read_text().splitlines()
    assert table[-10].split()[:2] == ["1", str(best[0])] and len(table) >= 11
    if "video" in files:  # headless rendering works here: one frame, then 30 a second
        reader = iio2.get_reader(str(files["video"]), format="FFMPEG")  # type: ignore[arg-type]
        try:
            assert reader.count_frames() == 31
        finally:
            reader.close()
    else:
        assert (reference / "report" / "video_unavailable.txt").exists()


def test_the_csv_export_of_an_online_run_has_each_robots_life(reference: Path) -> None:
    from pyrevolve.experiment.export import export

    path = export(reference, "csv", dest=reference / "export" / "individuals.csv")
    with open(path, newline="") as handle:
        rows = list(csv.DictReader(handle))
    lives = {row[1]: row for row in database(reference)["online_life"]}
    assert len(rows) == len(lives) == 32
    for row in rows:
        life = lives[int(row["id"])]
        assert (int(row["run"]), float(row["birth_time"]), row["cause"]) == (
            life[0],
            life[4],
            life[6] or "",
        )
        assert row["status"] == ("dead" if life[5] is not None else "alive")


def test_a_second_run_on_the_same_experiment_is_refused(tmp_path: Path) -> None:
    config = parse_experiment(online_experiment(tmp_path))
    first = OnlineExperimentRun(config, report=lambda line: None, progress=False)
    try:
        with pytest.raises(ExperimentLocked, match="PID"):
            OnlineExperimentRun(config, report=lambda line: None, progress=False)
    finally:
        first.lock.release()
        first.store.close()


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"population": {"size": 30}}, r"population.size: not used by an online experiment"),
        ({"simulation": {"evaluation_time": 9}}, r"simulation.evaluation_time: not used by an"),
        ({"online": {"kill_fraction": 0}}, r"online.kill_fraction: must be in \(0, 1\]"),
        ({"online": {"repetitions": 0}}, "online.repetitions: must be at least 1"),
        ({"online": {"area_uniform_clinic": "yes"}}, "online.area_uniform_clinic: expected true"),
        ({"online": {"births": 3}}, "online.births: unknown key"),
    ],
)
def test_bad_online_settings_are_one_line_errors(change: dict, message: str) -> None:
    data = online_experiment(Path("unused"))
    for section, values in change.items():
        data[section] = {**data[section], **values}
    with pytest.raises(ExperimentError, match=message):
        parse_experiment(data)


def test_the_online_demo_runs_with_births_deaths_and_its_records(tmp_path: Path) -> None:
    """experiments/online_demo.yaml as shipped (paths relative to the repository), cut to
    its first 20 births."""
    data = yaml.safe_load((ROOT / "experiments" / "online_demo.yaml").read_text())
    for key in ("world",):
        data["simulation"][key] = str(ROOT / data["simulation"][key])
    data["simulation"]["model_path"] = [str(ROOT / p) for p in data["simulation"]["model_path"]]
    data["online"]["birth_limit"] = 20
    data["output"] = str(tmp_path)
    config = parse_experiment(data)
    settings = config.online.settings
    assert settings.population_size == 15 and settings.timestep == 0.003
    run_in_process(data)
    stored = database(tmp_path)
    assert len(stored["online_life"]) == 20
    assert any(life[6] == "culled" for life in stored["online_life"])
    assert all((tmp_path / "run_0" / name).stat().st_size > 100 for name in RECORDS)


def test_a_meet_experiment_stores_battery_deaths_and_reports(tmp_path: Path) -> None:
    from pyrevolve.experiment.report import write_report

    data = online_experiment(tmp_path)
    data["online"] = {
        "scheme": "meet", "population_size": 8, "evaluation_time": 4.0, "warmup_time": 1.0,
        "timestep": 0.005, "initial_world_charge": 8000, "charge_rate": 80,
        "initial_charge_mean": 500, "initial_charge_sigma": 150, "max_charge": 1500,
        "discharge_fraction": 1.0, "gestation_period": 10, "part_limit": 70,
        "stable_time": 60, "snapshot_interval": 20,
    }  # fmt: skip
    config = parse_experiment(data)
    assert config.online.scheme == "meet" and config.to_dict()["online"]["part_limit"] == 70
    run_in_process(data)
    stored = database(tmp_path)
    causes = {life[6] for life in stored["online_life"]}
    assert causes == {"battery", None}  # died of an empty battery, or alive at the end
    with open(tmp_path / "run_0" / "results.csv") as handle:
        assert handle.read().splitlines() == ["run,result", "0,stable"]
    files = write_report(tmp_path, video=False)
    assert files["population"].stat().st_size > 0
    with pytest.raises(ExperimentError, match=r"online\.scheme: unknown 'ecosystem'"):
        parse_experiment({**data, "online": {"scheme": "ecosystem"}})
    with pytest.raises(ExperimentError, match=r"online\.birth_limit: unknown key"):
        parse_experiment({**data, "online": {"scheme": "meet", "birth_limit": 10}})


def test_a_lost_worker_resumes_its_run_from_the_snapshot(tmp_path: Path, reference: Path) -> None:
    """Each repetition's worker dies after its first snapshot; the retried task goes on from
    it (not from the start), nothing is stored as failed, and the experiment ends as one
    whose workers never died."""
    from crashing import crash_after_first_snapshot

    data = online_experiment(tmp_path)
    data["evaluator"] = {"type": "process", "workers": 2, "max_attempts": 2}
    config = parse_experiment(data)
    run = OnlineExperimentRun(
        config, report=lambda line: None, progress=False,
        evaluate_function=crash_after_first_snapshot,
    )  # fmt: skip
    try:
        assert run.run()
    finally:
        run.store.close()
    for r in (0, 1):
        crashed = float((tmp_path / f"crashed_{r}").read_text())
        assert crashed == pytest.approx(10.0, abs=0.3)
        assert float((tmp_path / f"resumed_{r}").read_text()) == crashed  # not from the start
    assert records(tmp_path) == records(reference)
    assert database(tmp_path) == database(reference)


def test_repetitions_on_a_dask_cluster_give_the_same_experiment(
    tmp_path: Path, reference: Path
) -> None:
    data = online_experiment(tmp_path)
    data["evaluator"] = {"type": "dask", "workers": 2}
    run_in_process(data)
    assert records(tmp_path) == records(reference)
    assert database(tmp_path) == database(reference)


@pytest.mark.parametrize("page", [1, 3, 1000])
def test_the_online_report_s_streams_give_the_whole_run_s_figures(
    reference: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, page: int
) -> None:
    """The report reads the dots, the logs and the population rows a page at a time into
    arrays: at every page size they hold every row once, and its figures are those drawn from
    every individual, life and row held at once, byte for byte."""
    import io

    from matplotlib.figure import Figure
    from sqlalchemy import select
    from sqlalchemy.orm import Session

    from pyrevolve.experiment.report import open_store
    from pyrevolve.experiment.storage import SummaryRow
    from pyrevolve.online import store as online_store
    from pyrevolve.online.plots import fitness_births_figure, population_figure

    def png(figure: Figure) -> bytes:
        out = io.BytesIO()
        figure.savefig(out, format="png")
        return out.getvalue()

    store = open_store(reference)
    try:
        every = {i.id: i.fitness for i in store.individuals()}
        lives = online_store.lives(store)
        logs = online_store.fitness_by_log(store)
        whole = png(fitness_births_figure(store.name, logs, lives, every))
        with Session(store.engine) as session:  # the rows as the report once held them
            summary_rows = list(
                session.scalars(select(SummaryRow).order_by(SummaryRow.run, SummaryRow.time))
            )
            whole_population = png(population_figure(store.name, summary_rows))
        monkeypatch.setattr(online_store, "_PAGE", page)
        births, fitnesses = store.query(online_store.best_dots)
        expected = [(life.birth, every[life.individual_id]) for life in lives]
        assert list(zip(births.tolist(), fitnesses.tolist(), strict=True)) == [
            (b, f) for b, f in expected if f is not None
        ]
        assert len(births) == len(lives) - sum(f is None for _, f in expected)
        assert png(fitness_births_figure(store.name, logs, dots=(births, fitnesses))) == whole
        columns = store.query(online_store.log_columns)
        assert sorted(columns) == [0, 1]
        assert [
            (run, births, best, mean)
            for run, series in sorted(columns.items())
            for births, best, mean in zip(*(c.tolist() for c in series), strict=True)
        ] == [(r[0], r[2], r[3], r[4]) for r in logs]
        drawn = fitness_births_figure(store.name, columns, dots=(births, fitnesses))
        assert png(drawn) == whole
        rows = store.query(online_store.summaries)
        assert [tuple(r) for r in rows] == database(reference)["online_summary"]
        assert png(population_figure(store.name, rows)) == whole_population
        summary_columns = store.query(online_store.summary_columns)
        assert [
            (run, *values)
            for run, series in sorted(summary_columns.items())
            for values in zip(*(c.tolist() for c in series), strict=True)
        ] == [(r.run, r.time, r.robots, r.births, r.deaths) for r in rows]
        assert png(population_figure(store.name, summary_columns)) == whole_population
        counts = store.query(online_store.life_counts)
        assert (counts.births, counts.runs) == (len(lives), [0, 1])
        assert counts.deaths == sum(life.death_time is not None for life in lives)
    finally:
        store.close()
