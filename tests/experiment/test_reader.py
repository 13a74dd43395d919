"""ExperimentReader: reads what a run stored, never writes (not even SQLite's log files), and
can be polled while ``revolve evolve`` writes without changing the run's result."""

from __future__ import annotations

import itertools
import os
import shutil
import sqlite3
import subprocess
import sys
import tempfile
import time
import uuid
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import yaml
from sqlalchemy import text
from sqlalchemy.exc import DBAPIError

from pyrevolve.errors import RevolveError
from pyrevolve.experiment.config import parse_experiment
from pyrevolve.experiment.reader import ExperimentReader, GenerationStats
from pyrevolve.experiment.runner import ExperimentRun
from pyrevolve.experiment.storage import ExperimentStore, StoredIndividual

ROOT = Path(__file__).resolve().parents[2]
POSTGRES = os.environ.get("REVOLVE_TEST_POSTGRES", "")


def small_experiment(
    output: Path, *, size: int = 6, generations: int = 3, name: str = "readme"
) -> dict[str, Any]:
    return {
        "name": name,
        "seed": 5,
        "output": str(output),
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
            "evaluation_time": 1.0,
            "grace_time": 0.25,
        },
        "evaluator": {"type": "serial", "timeout": 60},
    }


def run_experiment(data: dict[str, Any]) -> None:
    runner = ExperimentRun(parse_experiment(data), report=lambda line: None, progress=False)
    try:
        runner.run()
    finally:
        runner.store.close()


@pytest.fixture(scope="module")
def finished(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A finished experiment (3 generations of 6), its folder never written to again."""
    output = tmp_path_factory.mktemp("finished")
    run_experiment(small_experiment(output))
    return output


def stored_by_the_store(output: Path, tmp: Path) -> tuple[list[StoredIndividual], list[Any]]:
    """What ExperimentStore reads back, from a copy (opening a store writes)."""
    copy = tmp / "copy"
    copy.mkdir()
    shutil.copy(output / "experiment.sqlite", copy / "experiment.sqlite")
    with ExperimentReader(copy) as reader:
        name, seed, config = reader.name, reader.seed, reader.config
    store = ExperimentStore(
        f"sqlite:///{copy / 'experiment.sqlite'}", name, seed=seed, config=config
    )
    try:
        return store.individuals(), store.generations()
    finally:
        store.close()


def folder_state(folder: Path) -> dict[str, tuple[int, int]]:
    """Every file in ``folder`` with its modification time and size."""
    return {p.name: (p.stat().st_mtime_ns, p.stat().st_size) for p in sorted(folder.iterdir())}


def without_seconds(individuals: list[StoredIndividual], generations: list[Any]) -> list[Any]:
    rows: list[Any] = [
        (i.id, i.generation, i.genotype, i.phenotype, i.parents, i.fitness, i.status,
         i.behaviour, i.morphology)
        for i in individuals
    ]  # fmt: skip
    rows += [(g.number, tuple(g.members), g.best, g.mean, g.worst) for g in generations]
    return rows


# --- what it reads ---------------------------------------------------------------------------


def test_it_reads_what_the_run_stored(finished: Path, tmp_path: Path) -> None:
    individuals, generations = stored_by_the_store(finished, tmp_path)
    with ExperimentReader(finished) as reader:
        assert (reader.name, reader.seed) == ("readme", 5)
        assert reader.config["population"]["size"] == 6
        assert reader.config["simulation"]["evaluation_time"] == 1.0
        assert reader.url == f"sqlite:///{finished / 'experiment.sqlite'}"
        assert reader.status() == "finished"
        assert reader.individuals() == individuals
        assert len(individuals) == 18
        assert reader.individual(individuals[4].id) == individuals[4]
        assert reader.individual(10_000) is None
        assert reader.generations() == [
            GenerationStats(
                g.number, tuple(g.members), g.best, g.mean, g.worst, g.evaluations, g.seconds
            )
            for g in generations
        ]
        assert [g.number for g in reader.generations()] == [0, 1, 2]
        version = reader.version()
        assert version[0] == "finished"
        assert version[2] == 18 and version[4] == 3  # individuals and generations stored
        assert reader.version() == version  # nothing new: the same fingerprint


def test_ancestry_reaches_generation_zero_through_parents(finished: Path) -> None:
    with ExperimentReader(finished) as reader:
        everyone = {i.id: i for i in reader.individuals()}
        last = reader.generations()[-1]
        for member in last.members:
            ancestry = reader.ancestry(member)
            assert ancestry[member] == everyone[member]
            expected, todo = set(), [member]  # the same walk over everything stored
            while todo:
                current = todo.pop()
                if current not in expected:
                    expected.add(current)
                    todo.extend(everyone[current].parents)
            assert set(ancestry) == expected
            assert list(ancestry) == sorted(ancestry)
            for individual in ancestry.values():
                if individual.generation == 0:
                    assert individual.parents == ()
                for parent in individual.parents:
                    assert ancestry[parent].generation < individual.generation
            if everyone[member].generation > 0:
                assert min(i.generation for i in ancestry.values()) == 0
        assert reader.ancestry(10_000) == {}


# --- never writing ---------------------------------------------------------------------------


def test_a_closed_database_is_read_without_writing_anything(finished: Path, tmp_path: Path) -> None:
    folder = tmp_path / "closed"
    shutil.copytree(finished, folder)
    assert not (folder / "experiment.sqlite-wal").exists()  # closed: no write-ahead log
    before = folder_state(folder)
    with ExperimentReader(folder) as reader:
        assert reader.status() == "finished"
        reader.version(), reader.individuals(), reader.generations(), reader.ancestry(18)
        with pytest.raises(DBAPIError, match="readonly"), reader.engine.begin() as connection:
            connection.execute(text("UPDATE experiment SET status = 'running'"))
        with pytest.raises(DBAPIError, match="readonly"), reader.engine.begin() as connection:
            connection.execute(text("CREATE TABLE extra (x INTEGER)"))
        assert folder_state(folder) == before  # no -wal or -shm made, nothing touched
    assert folder_state(folder) == before


def test_a_live_database_is_read_through_the_writers_log(finished: Path, tmp_path: Path) -> None:
    folder = tmp_path / "live"
    shutil.copytree(finished, folder)
    database = folder / "experiment.sqlite"
    writer = sqlite3.connect(database)  # a run: its commits stay in the log until it closes
    try:
        writer.execute("PRAGMA journal_mode=WAL")
        main_file = database.stat().st_mtime_ns, database.stat().st_size
        with ExperimentReader(folder) as reader:
            version = reader.version()
            writer.execute("UPDATE experiment SET status = 'interrupted'")
            writer.commit()
            assert reader.status() == "interrupted"  # read from the log
            assert reader.version() != version
            with pytest.raises(DBAPIError, match="readonly"), reader.engine.begin() as connection:
                connection.execute(text("UPDATE experiment SET status = 'finished'"))
            assert reader.status() == "interrupted"
        assert (database.stat().st_mtime_ns, database.stat().st_size) == main_file
        assert sorted(p.name for p in folder.iterdir()) == sorted(
            [*os.listdir(finished), "experiment.sqlite-shm", "experiment.sqlite-wal"]
        )  # only the writer's log files are new
    finally:
        writer.close()


READ_IT = """
import sys
from pyrevolve.experiment.reader import ExperimentReader
with ExperimentReader(sys.argv[1]) as reader:
    print(reader.status(), len(reader.individuals()), len(reader.generations()))
"""


@pytest.fixture
def read_only_folder() -> Iterator[Path]:
    """A folder to make read-only; its modes are restored so that it can be removed."""
    folder = Path(tempfile.mkdtemp(prefix="revolve-reader-"))
    try:
        yield folder
    finally:
        for path in [folder, *folder.iterdir()]:
            path.chmod(0o755 if path.is_dir() else 0o644)
        shutil.rmtree(folder)


def without_privileges(command: list[str]) -> list[str]:
    """``command`` run so that file modes bind it. Root may write anywhere through its
    capabilities (CAP_DAC_OVERRIDE); setpriv drops them all, keeping the user, so the process
    still reads everything root owns: the checkout and its venv, wherever they lie and however
    private their folders are (another user could not enter a ``mktemp -d`` checkout)."""
    if os.geteuid() != 0:
        return command
    setpriv = shutil.which("setpriv")
    if setpriv is None:
        pytest.skip("running as root without setpriv: no process that file modes bind")
    return [setpriv, "--bounding-set=-all", "--inh-caps=-all", "--ambient-caps=-all", *command]


def read_as_someone_else(folder: Path) -> subprocess.CompletedProcess[str]:
    """Read the experiment in ``folder``, made read-only, in a process that cannot write it."""
    for path in folder.iterdir():
        path.chmod(0o444)
    folder.chmod(0o555)
    command = without_privileges([sys.executable, "-c", READ_IT, str(folder)])
    env = {**os.environ, "HOME": str(folder)}
    return subprocess.run(command, capture_output=True, text=True, timeout=120, env=env, cwd="/")


def cannot_write(folder: Path) -> None:
    """The reading process really cannot write ``folder`` (else the test proves nothing)."""
    probe = "open(__import__('sys').argv[1] + '/probe', 'w')"
    command = without_privileges([sys.executable, "-c", probe, str(folder)])
    result = subprocess.run(command, capture_output=True, text=True, timeout=60)
    assert result.returncode != 0 and "Permission denied" in result.stderr


def test_a_read_only_folder_is_read(finished: Path, read_only_folder: Path) -> None:
    shutil.copy(finished / "experiment.sqlite", read_only_folder / "experiment.sqlite")
    result = read_as_someone_else(read_only_folder)
    assert result.returncode == 0, result.stderr
    cannot_write(read_only_folder)
    assert result.stdout.split() == ["finished", "18", "3"]
    assert os.listdir(read_only_folder) == ["experiment.sqlite"]


KILLED_RUN = """
import os, sqlite3, sys
writer = sqlite3.connect(sys.argv[1])
writer.execute("PRAGMA journal_mode=WAL")
writer.execute("UPDATE experiment SET status = 'running'")
writer.execute("DELETE FROM generation WHERE number = 2")
writer.commit()
os._exit(0)  # killed: its commits are only in the log it leaves
"""


def test_a_killed_runs_log_is_read_in_a_read_only_folder(
    finished: Path, read_only_folder: Path
) -> None:
    database = read_only_folder / "experiment.sqlite"
    shutil.copy(finished / "experiment.sqlite", database)
    subprocess.run([sys.executable, "-c", KILLED_RUN, str(database)], check=True, timeout=60)
    assert (read_only_folder / "experiment.sqlite-wal").stat().st_size > 0
    result = read_as_someone_else(read_only_folder)
    assert result.returncode == 0, result.stderr
    assert result.stdout.split() == ["running", "18", "2"]


# --- reading while a run writes --------------------------------------------------------------


def test_polling_a_running_experiment_changes_nothing(tmp_path: Path) -> None:
    live, quiet = tmp_path / "live", tmp_path / "quiet"
    data = small_experiment(live, size=8, generations=4, name="polled")
    path = tmp_path / "polled.yaml"
    path.write_text(yaml.safe_dump(data))
    command = [sys.executable, "-m", "pyrevolve.cli", "evolve", str(path), "--no-report", "-q"]
    process = subprocess.Popen(
        command, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True
    )
    versions: list[tuple[Any, ...]] = []
    reader: ExperimentReader | None = None
    try:
        deadline = time.monotonic() + 240
        while time.monotonic() < deadline:
            running = process.poll() is None
            if reader is None:
                try:
                    reader = ExperimentReader(live)
                except RevolveError:  # not created yet
                    if not running:
                        break
                    time.sleep(0.02)
                    continue
            version = reader.version()
            if not versions or version != versions[-1]:
                versions.append(version)
                reader.individuals(), reader.generations()  # what a dashboard reads then
                last = reader.individuals()[-1:] or [None]
                if last[0] is not None:
                    assert last[0].id in reader.ancestry(last[0].id)
            if not running:
                break
            time.sleep(0.02)
        _, errors = process.communicate(timeout=60)
        assert process.returncode == 0, errors
        assert reader is not None
        assert reader.status() == "finished"
        final = reader.individuals(), reader.generations()
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()
        if reader is not None:
            reader.close()
    counts = [v[2:] for v in versions]  # individuals, last id, generations, last id, sessions...
    assert all(
        all(a <= b for a, b in zip(older, newer, strict=True))
        for older, newer in itertools.pairwise(counts)
    )
    assert versions[-1][0] == "finished" and versions[-1][2] == 32
    assert len(versions) >= 4  # really read during the run, not only after it
    run_experiment(small_experiment(quiet, size=8, generations=4, name="polled"))
    with ExperimentReader(quiet) as unread:
        assert without_seconds(*final) == without_seconds(
            unread.individuals(), unread.generations()
        )


# --- errors ----------------------------------------------------------------------------------


def test_errors_are_one_line_naming_the_file_or_url(finished: Path, tmp_path: Path) -> None:
    def message(*args: Any, **kwargs: Any) -> str:
        with pytest.raises(RevolveError) as caught:
            ExperimentReader(*args, **kwargs)
        text = str(caught.value)
        assert "\n" not in text
        return text

    missing = tmp_path / "nothing"
    assert (
        message(missing)
        == f"{missing / 'experiment.sqlite'}: no experiment database (no such file)"
    )
    assert not missing.exists()
    garbage = tmp_path / "garbage"
    garbage.mkdir()
    (garbage / "experiment.sqlite").write_bytes(b"not a database at all" * 100)
    assert message(garbage).startswith(f"{garbage / 'experiment.sqlite'}: file is not a database")
    empty = tmp_path / "empty"
    empty.mkdir()
    sqlite3.connect(empty / "experiment.sqlite").close()
    assert message(empty) == f"{empty / 'experiment.sqlite'}: the database holds no experiment"
    assert os.listdir(empty) == ["experiment.sqlite"]
    where = finished / "experiment.sqlite"
    assert (
        message(finished, name="other")
        == f"{where}: no experiment named 'other' (it holds 'readme')"
    )
    url = "postgresql+psycopg://revolve:secret@127.0.0.1:1/nowhere"
    text = message(database=url)
    assert text.startswith("postgresql+psycopg://revolve:***@127.0.0.1:1/nowhere: ")
    assert "secret" not in text
    assert "not a database URL" in message(database="no such thing://")
    assert "hidden" not in message(database="postgres ql://me:hidden@host/db")
    assert "not supported" in message(database="mysql+pymysql://u:p@127.0.0.1/x")
    assert "needed" in message()


@pytest.mark.skipif(not POSTGRES, reason="REVOLVE_TEST_POSTGRES is not set (a PostgreSQL URL)")
def test_postgresql_is_read_in_read_only_transactions(finished: Path) -> None:
    with ExperimentReader(finished) as local:
        name, seed, config, individuals = (
            f"read-{uuid.uuid4().hex[:12]}",
            local.seed,
            local.config,
            local.individuals(),
        )
    store = ExperimentStore(POSTGRES, name, seed=seed, config=config)
    try:
        for individual in individuals:
            store.save_individual(individual)
        with ExperimentReader(database=POSTGRES, name=name) as reader:
            assert reader.individuals() == individuals
            assert reader.ancestry(individuals[-1].id)[individuals[-1].id] == individuals[-1]
            assert reader.status() == "running"
            with pytest.raises(DBAPIError, match="read-only"), reader.engine.begin() as connection:
                connection.execute(
                    text("UPDATE experiment SET status = 'finished' WHERE name = :n"), {"n": name}
                )
            assert reader.status() == "running"
    finally:
        store.delete()
