"""A Dask cluster that loses workers or its scheduler mid-run: infrastructure failures are not
the individuals' failures. No `failed` row is stored for them; a lost worker costs nothing;
a cluster that stays gone stops the run after evaluator.cluster_wait with one error line,
and a rerun on a working cluster ends with the uninterrupted result.

The scheduler and workers are separate processes (the `dask` command line) on 127.0.0.1;
each worker is its own process group, so killing one kills its nanny and evaluation process
too, as when a cluster node goes away.
"""

from __future__ import annotations

import contextlib
import os
import signal
import socket
import sqlite3
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
import yaml

pytest.importorskip("dask.distributed")

from pyrevolve.experiment.config import parse_experiment
from pyrevolve.experiment.report import open_store
from pyrevolve.experiment.runner import ExperimentRun

ROOT = Path(__file__).resolve().parents[2]
DASK = Path(sys.executable).with_name("dask")
CLUSTER_WAIT = 3.0  # seconds the runs below wait for a lost cluster


def experiment(output: Path, evaluator: dict) -> dict:
    """24 evaluations of about 0.25 s each (20 simulated seconds)."""
    return {
        "name": "outage",
        "seed": 11,
        "output": str(output),
        "genotype_config": {
            "min_parts": 4,
            "max_parts": 9,
            "init_n_parts_mu": 6,
            "init_n_parts_sigma": 2,
            "mutation_p_mutate_oscillators": 0.8,
            "mutation_p_duplicate_subtree": 0.2,
        },
        "population": {"size": 6, "offspring": 6, "generations": 4},
        "simulation": {
            "world": str(ROOT / "worlds" / "plane.world"),
            "model_path": [str(ROOT / "models")],
            "evaluation_time": 20.0,
            "grace_time": 0.5,
        },
        "evaluator": {"timeout": 60, **evaluator},
    }


def contents(output: Path) -> list[tuple]:
    store = open_store(output)
    rows = [
        (i.id, i.generation, i.genotype, i.parents, i.fitness, i.status)
        for i in store.individuals()
    ]
    generations = [(g.number, tuple(g.members), g.best) for g in store.generations()]
    store.close()
    return [*rows, *generations]


@pytest.fixture(scope="module")
def reference(tmp_path_factory: pytest.TempPathFactory) -> list[tuple]:
    """The uninterrupted experiment (every evaluator gives the same one)."""
    output = tmp_path_factory.mktemp("reference")
    ExperimentRun(
        parse_experiment(experiment(output, {"type": "serial"})),
        report=lambda line: None,
        progress=False,
    ).run()
    result = contents(output)
    assert len(result) == 24 + 4 and all(row[5] == "ok" for row in result[:24])
    return result


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Cluster:
    """A scheduler and workers, each a process group of its own; everything is killed at the
    end."""

    def __init__(self, logs: Path):
        self.logs = logs
        self.port = free_port()
        self.address = f"tcp://127.0.0.1:{self.port}"
        self.processes: list[subprocess.Popen] = []
        self.scheduler = self._start(
            "scheduler",
            ["scheduler", "--host", "127.0.0.1", "--port", str(self.port), "--no-dashboard"],
        )
        self.workers: list[subprocess.Popen] = []

    def _start(self, name: str, arguments: list[str]) -> subprocess.Popen:
        log = open(self.logs / f"{name}-{len(self.processes)}.log", "w")  # noqa: SIM115
        process = subprocess.Popen(
            [str(DASK), *arguments],
            cwd=ROOT,
            stdout=log,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
        log.close()
        self.processes.append(process)
        return process

    def add_workers(self, n: int) -> None:
        for _ in range(n):
            self.workers.append(
                self._start(
                    "worker",
                    [
                        "worker",
                        self.address,
                        "--nthreads",
                        "1",
                        "--host",
                        "127.0.0.1",
                        "--no-dashboard",
                    ],
                )
            )
        self.wait_for_workers(len([w for w in self.workers if w.poll() is None]))

    def wait_for_workers(self, n: int) -> None:
        from dask.distributed import Client

        with Client(self.address, timeout=30, set_as_default=False) as client:
            client.wait_for_workers(n, timeout=60)

    @staticmethod
    def kill(process: subprocess.Popen) -> None:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
        process.wait()

    def kill_workers(self) -> None:
        for worker in self.workers:
            self.kill(worker)

    def close(self) -> None:
        for process in self.processes:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(process.pid, signal.SIGKILL)
            process.wait()


@pytest.fixture
def clusters(tmp_path: Path) -> Iterator[list[Cluster]]:
    """Make clusters with ``clusters.append(Cluster(tmp_path))``; all are killed at the end."""
    made: list[Cluster] = []
    yield made
    for cluster in made:
        cluster.close()


def evolve_command(tmp: Path, data: dict) -> list[str]:
    path = tmp / "experiment.yaml"
    path.write_text(yaml.safe_dump(data))
    return [sys.executable, "-m", "pyrevolve.cli", "evolve", str(path), "--no-report", "-q"]


def stored(db: Path) -> int:
    try:
        with sqlite3.connect(db, timeout=0.1) as connection:
            return connection.execute("select count(*) from individual").fetchone()[0]
    except sqlite3.Error:
        return 0


def run_until_stored(command: list[str], db: Path, individuals: int) -> subprocess.Popen:
    """Start ``command``; return it once its database holds ``individuals`` individuals."""
    process = subprocess.Popen(
        command, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    deadline = time.monotonic() + 60
    while stored(db) < individuals:
        assert process.poll() is None, process.communicate()
        assert time.monotonic() < deadline, "the run did not get going"
        time.sleep(0.01)
    return process


def finish(process: subprocess.Popen, timeout: float = 60) -> tuple[int, str, float]:
    """(exit status, stderr, seconds it took to end)."""
    started = time.monotonic()
    _, stderr = process.communicate(timeout=timeout)
    return process.returncode, stderr, time.monotonic() - started


def assert_stopped_resumably(output: Path, code: int, stderr: str) -> None:
    """The run ended with one error line, nothing stored as failed, not finished."""
    assert code == 2, stderr
    lines = stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: the Dask "), stderr
    assert "run the same command again" in lines[0]
    store = open_store(output)
    individuals = store.individuals()
    assert not store.finished and 0 < len(individuals) < 24
    assert all(i.status == "ok" for i in individuals), [i.message for i in individuals]
    store.close()


def waiting_run(tmp_path: Path, clusters: list[Cluster]) -> tuple[Cluster, Path, dict]:
    """A cluster of 2 workers, and an experiment on it that waits CLUSTER_WAIT s for a lost
    cluster: (the cluster, the experiment's output folder, the experiment)."""
    clusters.append(cluster := Cluster(tmp_path))
    cluster.add_workers(2)
    output = tmp_path / "run"
    data = experiment(
        output, {"type": "dask", "address": cluster.address, "cluster_wait": CLUSTER_WAIT}
    )
    return cluster, output, data


def test_a_lost_worker_costs_nothing(
    tmp_path: Path, clusters: list[Cluster], reference: list[tuple]
) -> None:
    clusters.append(cluster := Cluster(tmp_path))
    cluster.add_workers(2)
    output = tmp_path / "run"
    data = experiment(output, {"type": "dask", "address": cluster.address})
    process = run_until_stored(evolve_command(tmp_path, data), output / "experiment.sqlite", 9)
    cluster.kill(cluster.workers[0])  # in generation 1, busy with an evaluation
    code, stderr, _ = finish(process)
    assert code == 0, stderr
    assert contents(output) == reference


def test_a_cluster_without_workers_stops_the_run_which_a_rerun_completes(
    tmp_path: Path, clusters: list[Cluster], reference: list[tuple]
) -> None:
    cluster, output, data = waiting_run(tmp_path, clusters)
    command = evolve_command(tmp_path, data)
    process = run_until_stored(command, output / "experiment.sqlite", 9)
    cluster.kill_workers()
    code, stderr, seconds = finish(process)
    assert_stopped_resumably(output, code, stderr)
    assert f"has had no workers for {CLUSTER_WAIT:g} s" in stderr
    assert CLUSTER_WAIT - 0.5 < seconds < CLUSTER_WAIT + 10  # the bounded wait, then out
    cluster.add_workers(2)
    rerun = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert rerun.returncode == 0, rerun.stderr
    assert "resuming experiment" in rerun.stdout
    assert contents(output) == reference


# `revolve evolve` whose workers all die just after an evaluation finished and before its
# result is fetched (so the result is lost with them): the DaskEvaluator's fetch is wrapped to
# kill them first. The run must still stop after cluster_wait with its one error line.
WORKERS_DIE_BEFORE_A_FETCH = """
import os, signal, sys
import pyrevolve.experiment.dask_evaluator as dask_evaluator
from pyrevolve.cli import main

fetch = dask_evaluator.DaskEvaluator._fetch
groups = [int(pid) for pid in sys.argv[2].split(",")]

def killing_fetch(self, future, wake):
    for group in groups:
        try:
            os.killpg(group, signal.SIGKILL)
        except ProcessLookupError:
            pass
    return fetch(self, future, wake)

dask_evaluator.DaskEvaluator._fetch = killing_fetch
sys.exit(main(["evolve", sys.argv[1], "--no-report", "-q"]))
"""


@contextlib.contextmanager
def busy_cores(n: int) -> Iterator[None]:
    """``n`` processes spinning on the CPU meanwhile (the timing a loaded machine has)."""
    spinners = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(n)]
    try:
        yield
    finally:
        for spinner in spinners:
            spinner.kill()
            spinner.wait()


@pytest.mark.parametrize("load", [0, 2], ids=["idle", "busy"])
def test_a_result_lost_with_its_workers_still_stops_the_run_with_one_line(
    tmp_path: Path, clusters: list[Cluster], load: int
) -> None:
    cluster, output, data = waiting_run(tmp_path, clusters)
    path = tmp_path / "experiment.yaml"
    path.write_text(yaml.safe_dump(data))
    groups = ",".join(str(w.pid) for w in cluster.workers)
    command = [sys.executable, "-c", WORKERS_DIE_BEFORE_A_FETCH, str(path), groups]
    with busy_cores(load):
        started = time.monotonic()
        result = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=120)
        seconds = time.monotonic() - started
    assert result.returncode == 2, result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: the Dask cluster"), result.stderr
    assert f"has had no workers for {CLUSTER_WAIT:g} s" in lines[0]
    assert "AllExit" not in result.stderr and "never retrieved" not in result.stderr
    assert seconds < CLUSTER_WAIT + 25  # not held up fetching the lost result (30 s)
    store = open_store(output)
    assert store.individuals() == [] and not store.finished  # the lost result is not stored
    store.close()


def test_a_lost_scheduler_stops_the_run_which_a_rerun_on_a_new_cluster_completes(
    tmp_path: Path, clusters: list[Cluster], reference: list[tuple]
) -> None:
    cluster, output, data = waiting_run(tmp_path, clusters)
    process = run_until_stored(evolve_command(tmp_path, data), output / "experiment.sqlite", 9)
    cluster.kill(cluster.scheduler)
    code, stderr, seconds = finish(process)
    assert_stopped_resumably(output, code, stderr)
    assert f"unreachable for {CLUSTER_WAIT:g} s" in stderr
    assert seconds < CLUSTER_WAIT + 15
    cluster.close()
    clusters.append(fresh := Cluster(tmp_path))  # another address: resuming may change it
    fresh.add_workers(2)
    data["evaluator"]["address"] = fresh.address
    rerun = subprocess.run(
        evolve_command(tmp_path, data), cwd=ROOT, capture_output=True, text=True, timeout=120
    )
    assert rerun.returncode == 0, rerun.stderr
    assert contents(output) == reference


# The evaluators themselves: what is the individual's failure and what the cluster's.


def fake(job: str, settings: object) -> object:
    """Fitness = the job's length after 'sleepS:' (which sleeps S s first); 'hang' never
    returns, 'crash' kills its process, 'raise' raises."""
    from pyrevolve.experiment.evaluation import Evaluation

    if job == "hang":
        time.sleep(3600)
    if job == "crash":
        os._exit(13)
    if job == "raise":
        raise RuntimeError("broken robot")
    if job.startswith("sleep"):
        seconds, job = job[5:].split(":")
        time.sleep(float(seconds))
    return Evaluation(float(len(job)), "ok")


def unimportable() -> object:
    """A function that only this process has: its module cannot be imported elsewhere."""
    import types

    module = types.ModuleType("pyrevolve_test_absent_module")
    exec("def evaluate(job, settings):\n    return None\n", module.__dict__)
    sys.modules[module.__name__] = module
    return module.evaluate


def test_dask_timeouts_count_on_the_worker_and_robot_failures_stay_failed() -> None:
    from pyrevolve.experiment.dask_evaluator import DaskEvaluator
    from pyrevolve.experiment.evaluation import SimulationSettings

    # one worker, 1.5 s per evaluation: the third 1 s job starts 2 s after it was submitted
    jobs = ["sleep1:a", "sleep1:bb", "sleep1:ccc", "hang", "crash", "raise", "dddd"]
    with DaskEvaluator(workers=1, timeout=1.5, max_attempts=2, function=fake) as evaluator:
        results = evaluator.evaluate_many(jobs, SimulationSettings())
    assert [r.fitness for r in results] == [1.0, 2.0, 3.0, None, None, None, 4.0]
    assert results[3].message == "evaluation took longer than 1.5 s (2 attempts)"
    assert results[4].message == "worker process died (exit code 13) (2 attempts)"
    assert results[5].message == "RuntimeError: broken robot"
    assert [r.status for r in results] == ["ok"] * 3 + ["failed"] * 3 + ["ok"]


def test_workers_that_cannot_evaluate_fail_no_individual() -> None:
    from pyrevolve.experiment.dask_evaluator import DaskEvaluator
    from pyrevolve.experiment.evaluation import SimulationSettings
    from pyrevolve.experiment.evaluators import ClusterUnavailable, ProcessEvaluator

    done: list[int] = []
    with (
        ProcessEvaluator(1, function=unimportable()) as pool,  # type: ignore[arg-type]
        pytest.raises(ClusterUnavailable, match="keep failing to start"),
    ):
        pool.evaluate_many(["a", "b"], SimulationSettings(), lambda i, e: done.append(i))
    # Dask's workers drop the connection to a scheduler that sends them what they cannot
    # unpickle: the cluster then has no workers
    evaluator = DaskEvaluator(workers=1, cluster_wait=2, function=unimportable())  # type: ignore[arg-type]
    with evaluator, pytest.raises(ClusterUnavailable, match="no workers for 2 s"):
        evaluator.evaluate_many(["a", "b"], SimulationSettings(), lambda i, e: done.append(i))
    assert done == []
    started = time.monotonic()
    with pytest.raises(ClusterUnavailable, match="cannot reach the Dask scheduler"):
        DaskEvaluator(f"tcp://127.0.0.1:{free_port()}", cluster_wait=1)
    assert time.monotonic() - started < 10


def test_cluster_wait_is_checked_and_a_resumed_run_may_use_another_cluster(
    tmp_path: Path,
) -> None:
    from pyrevolve.experiment.config import ExperimentError
    from pyrevolve.experiment.storage import ExperimentStore

    data = experiment(tmp_path, {"type": "dask", "cluster_wait": 0})
    with pytest.raises(ExperimentError, match=r"evaluator\.cluster_wait: must be positive"):
        parse_experiment(data)
    data["evaluator"] = {"type": "dask", "address": "tcp://127.0.0.1:1", "cluster_wait": 5}
    config = parse_experiment(data)
    url = f"sqlite:///{tmp_path / 'e.sqlite'}"
    ExperimentStore(url, "e", seed=1, config=config.to_dict()).close()
    data["evaluator"] = {"type": "process", "workers": 2}  # how evaluations run may change
    again = ExperimentStore(url, "e", seed=1, config=parse_experiment(data).to_dict())
    assert not again.is_new
    again.close()
    data["evaluator"]["timeout"] = 5  # what they give may not
    with pytest.raises(Exception, match="different configuration"):
        ExperimentStore(url, "e", seed=1, config=parse_experiment(data).to_dict())
