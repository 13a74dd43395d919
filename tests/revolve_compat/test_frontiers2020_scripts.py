"""The plasticoding paper's scripts (Revolve tag ``paper/frontiers2020_plasticoding``,
``experiments/karines_experiments``; copied unchanged into
tests/data/revolve_scripts/frontiers2020, see SOURCES.md) run through ./revolve.py
--simulator-cmd=mujoco as the tag's ``run-experiments`` runs them (here one simulator per
environment and 0.5 s evaluations).

They hard-code 100 generations of 100 robots, so each run is killed (SIGKILL) once the data
under test is written, the first runs side by side: baseline2, flat and lava at their first
snapshot (per-environment files, consolidated fitness, snapshots; baseline2 once its
generation 1 is being evaluated, and then started again: the tag's recovery), the plastic ones
once they evaluate in their second environment. watch_best runs on a copy of baseline2's
folder, tilted stops at once as it did at the tag. The robots' pictures are blank here
(`LAUNCH`): drawing them takes ~0.4 s a robot, 40 s of every first generation;
tests/evolution/test_frontiers2020_population.py checks real pictures are drawn and copied."""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import random
import re
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from pyrevolve.evolution.fronts import consolidate

ROOT = Path(__file__).resolve().parents[2]
SCRIPTS = ROOT / "tests" / "data" / "revolve_scripts" / "frontiers2020"
EVALUATION_TIME = "0.5"
POPULATION, OFFSPRING = 100, 50  # the scripts' numbers
GIVE_WAY = 10  # the niceness of the runs beside baseline2's, which the tests wait for most
LAUNCH = f"""
import runpy, sys
sys.path.insert(0, {str(ROOT / "src")!r})
from pyrevolve.experiment import revolve_layout
import pyrevolve.experiment_management as management

def blank_pictures(robot, body, brain):
    for path in (body, brain):
        with open(path, "wb") as file:
            file.write(b"\\x89PNG\\r\\n\\x1a\\n")

revolve_layout.render_pictures = management.render_pictures = blank_pictures
sys.argv[0] = {str(ROOT / "revolve.py")!r}
runpy.run_path(sys.argv[0], run_name="__main__")
"""


def free_ports(n: int) -> int:
    """A first port of ``n`` consecutive free ports (each script's simulators take
    ``port_start + i``)."""
    for base in random.sample(range(20000, 60000, n), 200):
        try:
            with contextlib.ExitStack() as bound:
                for port in range(base, base + n):
                    bound.enter_context(socket.create_server(("127.0.0.1", port)))
        except OSError:
            continue
        return base
    raise RuntimeError("no free ports")


class Run:
    """``revolve.py --simulator-cmd=mujoco --manager SCRIPT`` in ``folder`` (its
    experiments/ go there), output to a file."""

    def __init__(self, folder: Path, script: str, name: str, nice: int = 0, cores: int = 1):
        """``nice``: the run's niceness (a run off the critical path gives way); ``cores``:
        ``--n-cores``, the simulators per environment."""
        self.folder, self.name = folder, name
        self.stamps: dict[Path, int] = {}  # of the files before it started, where wanted
        self.log = folder / f"{name}.{time.monotonic_ns()}.log"
        with open(self.log, "w") as out:
            self.process = subprocess.Popen(
                [
                    sys.executable,
                    str(folder / "launch.py"),
                    "--simulator-cmd=mujoco",
                    "--manager",
                    str(SCRIPTS / script),
                    "--experiment-name",
                    name,
                    "--run",
                    "1",
                    "--n-cores",
                    str(cores),
                    "--evaluation-time",
                    EVALUATION_TIME,
                    "--port-start",
                    str(free_ports(2 * cores + 1)),
                ],
                cwd=folder,
                stdout=out,
                stderr=subprocess.STDOUT,
                env={**os.environ, "PYTHONUNBUFFERED": "1"},
                start_new_session=True,
                preexec_fn=(lambda: os.nice(nice)) if nice else None,
            )

    @property
    def root(self) -> Path:
        return self.folder / "experiments" / self.name

    def output(self) -> str:
        return self.log.read_text()

    def wait_until(self, condition: Callable[[], bool], timeout: float = 120) -> None:
        deadline = time.monotonic() + timeout
        while not condition():
            if self.process.poll() is not None:
                raise AssertionError(f"the run ended: {self.output()[-3000:]}")
            if time.monotonic() > deadline:
                self.kill()
                raise AssertionError(f"no progress: {self.output()[-3000:]}")
            time.sleep(0.05)

    def kill_when(self, condition: Callable[[], bool]) -> None:
        """Kill the run as soon as ``condition()`` holds (watched meanwhile); `stopped`
        says whether it did."""
        self._watch_error: AssertionError | None = None

        def watch() -> None:
            try:
                self.wait_until(condition)
            except AssertionError as error:
                self._watch_error = error
            self.kill()

        self._watcher = threading.Thread(target=watch, daemon=True)
        self._watcher.start()

    def stopped(self) -> None:
        """Wait for `kill_when`'s condition; raise if the run ended or stalled first."""
        self._watcher.join(150)
        if self._watch_error is not None:
            raise self._watch_error

    def kill(self) -> None:
        if self.process.poll() is None:
            os.killpg(self.process.pid, signal.SIGKILL)
        self.process.wait()

    def finish(self, timeout: float = 60) -> str:
        self.process.wait(timeout=timeout)
        return self.output()

    # --- what the run wrote ----------------------------------------------------------------
    def files(self, *parts: str) -> set[str]:
        folder = self.root.joinpath(*parts)
        return {p.name for p in folder.iterdir()} if folder.is_dir() else set()

    def ids(self, *parts: str) -> set[int]:
        """The robot ids in a folder's file names (``fitness_robot_12.txt`` → 12)."""
        found = (re.fullmatch(r"[a-z_]*robot_(\d+)\.\w+", n) for n in self.files(*parts))
        return {int(m.group(1)) for m in found if m}

    def snapshot_complete(self, environment: str, gen: int) -> bool:
        return len(self.files(f"selectedpop_{environment}", f"selectedpop_{gen}")) == 2 * POPULATION

    def text(self, *parts: str) -> str:
        return self.root.joinpath(*parts).read_text()


@pytest.fixture(scope="module")
def folder(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A working folder as the tag's scripts expect: worlds/ and models/ (the checkout's),
    experiments/ (written by the runs)."""
    base = tmp_path_factory.mktemp("frontiers2020")
    for name in ("worlds", "models"):
        (base / name).symlink_to(ROOT / name)
    (base / "launch.py").write_text(LAUNCH)
    return base


FIRST_RUNS = {  # script: environments, front
    "baseline2.py": (["plane", "tilted5"], "total_slaves"),
    "flat.py": (["plane"], None),
    "lava.py": (["lava"], None),
    "plastic2.py": (["plane", "tilted5"], "total_slaves"),
    "plastic2_lava.py": (["plane", "lava"], "total_slaves"),
}
PLASTIC = ("plastic2.py", "plastic2_lava.py")


def baseline2(folder: Path) -> Run:
    """A run of baseline2.py, two simulators per environment (it waits on them: one evaluation
    at a time would leave the cores idle half the time)."""
    return Run(folder, "baseline2.py", "baseline2", cores=2)


def killed_when(run: Run, script: str) -> Callable[[], bool]:
    """When a first run has written what its test checks: baseline2 once it evaluates its
    generation 1, the plastic ones once they have evaluated 10 robots (all 100 are made
    then), the others once their first snapshot is complete."""
    first, last = FIRST_RUNS[script][0][0], FIRST_RUNS[script][0][-1]
    if script == "baseline2.py":
        return lambda: len(run.ids("data_fullevolution", first, "fitness")) > POPULATION
    if script in PLASTIC:
        return lambda: len(run.ids("data_fullevolution", first, "fitness")) >= 10
    return lambda: run.snapshot_complete(last, 0)


@pytest.fixture(scope="module")
def runs(folder: Path) -> Iterator[dict[str, Run]]:
    """The scripts' first runs, all at once (each alone keeps about one core busy), each
    killed once what its test checks is written (`killed_when`)."""
    started = {
        script: Run(folder, script, script.removesuffix(".py"), nice=GIVE_WAY)
        for script in FIRST_RUNS
        if script != "baseline2.py"
    }
    started["baseline2.py"] = baseline2(folder)  # resumed afterwards: it sets the pace
    for script, run in started.items():
        run.kill_when(killed_when(run, script))
    started["tilted.py"] = Run(folder, "tilted.py", "tilted", nice=GIVE_WAY)  # stops by itself
    try:
        yield started
    finally:
        for run in started.values():
            run.kill()


def check_first_generation(run: Run, environments: list[str], front: str | None) -> None:
    """Generation 0 as the tag writes it: the 100 robots in every environment, their
    consolidated fitness, and the snapshot of the 100 survivors in every environment."""
    ids = range(1, POPULATION + 1)
    everyone = set(ids)
    assert everyone <= run.ids("data_fullevolution", "genotypes")
    assert everyone <= run.ids("data_fullevolution", "consolidated_fitness")
    table = []
    for environment in environments:
        data = ("data_fullevolution", environment)
        for sub in ("fitness", "individuals", "phenotypes", "phenotype_images"):
            assert everyone <= run.ids(*data, sub), sub
        descriptors = run.files(*data, "descriptors")
        assert all(f"behavior_desc_robot_{i}.txt" in descriptors for i in ids)
        assert all(f"phenotype_desc_robot_{i}.txt" in descriptors for i in ids)
        assert run.snapshot_complete(environment, 0)
        table.append([run.text(*data, "fitness", f"fitness_robot_{i}.txt") for i in ids])
    rows = zip(*table, strict=True)
    fitness = [[None if v == "None" else float(v) for v in row] for row in rows]
    assert sum(row[-1] is not None for row in fitness) > POPULATION // 2
    consolidated = [
        run.text(
            "data_fullevolution", "consolidated_fitness", f"consolidated_fitness_robot_{i}.txt"
        )
        for i in ids
    ]
    expected = consolidate(fitness, front)
    assert expected is not None
    assert consolidated == [str(v) for v in expected]


def test_the_scripts_are_the_tags_unchanged() -> None:
    listed = re.findall(
        r"^\| `(\w+\.py)` \| `([0-9a-f]{8})` \|", (SCRIPTS / "SOURCES.md").read_text(), re.M
    )
    assert {name for name, _ in listed} == {p.name for p in SCRIPTS.glob("*.py")}
    assert len(listed) == 8
    for name, blob in listed:
        data = (SCRIPTS / name).read_bytes()
        assert hashlib.sha1(b"blob %d\0" % len(data) + data).hexdigest()[:8] == blob, name


def test_baseline2_runs_its_first_generation_and_resumes_after_a_kill(
    folder: Path, runs: dict[str, Run]
) -> None:
    """baseline2.py (plane and tilted5, front total_slaves): killed while generation 1 is
    evaluated, then started again: it recovers snapshot 0 and the unfinished offspring,
    evaluates only what is left and goes on."""
    run = runs["baseline2.py"]
    run.stopped()
    tilted = run.ids("data_fullevolution", "tilted5", "fitness")
    assert len(tilted) < POPULATION + OFFSPRING  # killed before generation 1's consolidation
    check_first_generation(run, ["plane", "tilted5"], "total_slaves")
    assert "worlds/plane.world" in run.output() and "worlds/tilted5.world" in run.output()
    made = run.ids("data_fullevolution", "tilted5", "individuals")
    assert max(made) > POPULATION  # generation 1 was under way
    plane = run.root / "data_fullevolution" / "plane" / "fitness"
    evaluated = {p.name: (p.stat().st_mtime_ns, p.read_text()) for p in plane.iterdir()}
    genotypes = run.root / "data_fullevolution" / "genotypes"
    genotype = {p.name: p.read_text() for p in genotypes.iterdir()}

    watch_best(folder, runs)  # on a copy of this folder, beside the resume
    time.sleep(0.5)  # its simulators notice and exit
    resumed = baseline2(folder)
    generation_1 = set(range(POPULATION + 1, POPULATION + OFFSPRING + 1))
    resumed.wait_until(
        lambda: (
            resumed.snapshot_complete("tilted5", 1)
            and generation_1 <= resumed.ids("data_fullevolution", "consolidated_fitness")
        )
    )
    resumed.kill()
    output = resumed.output()
    assert f"Recovered snapshot 0, pop with {POPULATION} individuals" in output
    assert "Recovered unfinished offspring 1" in output
    for environment in ("plane", "tilted5"):
        assert generation_1 <= resumed.ids("data_fullevolution", environment, "fitness")
        assert resumed.snapshot_complete(environment, 1)
    # nothing made twice: the robots made before the kill kept their genotype; nothing
    # evaluated twice but what the kill caught between a robot's fitness file and its pickle
    # (the tag writes them in that order, and resumes from the pickle): at most one robot per
    # simulator, evaluated again to the very same fitness
    for name, text in genotype.items():
        assert (genotypes / name).read_text() == text
    again = []
    for name, (stamp, text) in evaluated.items():
        assert (plane / name).read_text() == text
        if (plane / name).stat().st_mtime_ns != stamp:
            again.append(name)
    assert len(again) <= 2, again  # baseline2 runs two simulators per environment
    sessions = json.loads(resumed.text("software.json"))
    assert [s["from_generation"] for s in sessions] == [0, 1]  # the start and the resume


@pytest.mark.parametrize("script", ["flat.py", "lava.py"])
def test_the_first_generation_of(script: str, runs: dict[str, Run]) -> None:
    """flat.py (plane) and lava.py (lava: floor_is_lava, after its assertion that the robot
    touched the floor) to their first snapshot."""
    run = runs[script]
    run.stopped()
    check_first_generation(run, *FIRST_RUNS[script])
    world = FIRST_RUNS[script][0][-1]
    assert f"worlds/{world}.world" in run.output()
    assert "failed on simulator" not in run.output()  # no evaluation failed (lava: no assert)


@pytest.mark.parametrize("script", PLASTIC)
def test_a_plastic_script_develops_each_robot_per_environment(
    script: str, runs: dict[str, Run]
) -> None:
    """plastic2.py (plane, tilted5) and plastic2_lava.py (plane, lava), until they have
    evaluated 10 robots: each genotype became a robot per environment, exported with its
    pictures and pickle. On the hill some are other robots; in lava none is, as at the tag:
    the clauses test only the conditions of ``environmental_conditions``, by default
    ``['hill']``, which plastic2_lava.py leaves as it is, and lava is no hill."""
    run = runs[script]
    run.stopped()
    first, second = FIRST_RUNS[script][0]
    everyone = set(range(1, POPULATION + 1))
    assert everyone <= run.ids("data_fullevolution", "genotypes")
    for environment in (first, second):
        for sub in ("individuals", "phenotypes", "phenotype_images"):
            assert everyone <= run.ids("data_fullevolution", environment, sub)
    assert len(run.ids("data_fullevolution", first, "fitness")) >= 10
    assert "[['hill', '=='" in run.text("data_fullevolution", "genotypes", "genotype_robot_1.txt")
    assert f"worlds/{second}.world" in run.output()
    assert "failed on simulator" not in run.output()  # contacts asserted: none failed
    mine = run.root / "data_fullevolution" / first / "phenotypes"
    theirs = run.root / "data_fullevolution" / second / "phenotypes"
    differ = [p.name for p in mine.iterdir() if p.read_text() != (theirs / p.name).read_text()]
    assert bool(differ) == (second == "tilted5")


def test_watch_best_watches_the_best_of_a_snapshot(folder: Path, runs: dict[str, Run]) -> None:
    """watch_best.py loads snapshot 61 of its experiment (here baseline2's snapshot 0, renamed),
    prints the 3 best by consolidated fitness and evaluates them again in every environment
    without writing anything: they walk as they did (the same fitness, bit for bit)."""
    watch = watch_best(folder, runs)
    output = watch.finish()
    assert watch.process.returncode == 0, output[-3000:]
    best = re.findall(r"^robot_(\d+)\nconsolidated_fitness (\S+)$", output, re.MULTILINE)
    assert len(best) == 3
    snapshot = watch.ids("selectedpop_tilted5", "selectedpop_61")
    assert {int(i) for i, _ in best} <= snapshot
    consolidated = sorted(
        float(
            watch.text(
                "data_fullevolution", "consolidated_fitness", f"consolidated_fitness_robot_{i}.txt"
            )
        )
        for i in snapshot
    )
    assert sorted(float(v) for _, v in best) == consolidated[-3:]
    for environment in ("plane", "tilted5"):
        part = output.partition(f"\n{environment}\n")[2]
        for i, _ in best:
            recorded = watch.text(
                "data_fullevolution", environment, "fitness", f"fitness_robot_{i}.txt"
            )
            assert f"generation 61: individual {i} has a fitness of {recorded}\n" in part
    assert stamps(watch.root) == watch.stamps  # it wrote nothing


def stamps(root: Path) -> dict[Path, int]:
    return {p: p.stat().st_mtime_ns for p in root.rglob("*") if p.is_file()}


def watch_best(folder: Path, runs: dict[str, Run]) -> Run:
    """watch_best.py on a copy of baseline2's first run whose snapshot 0 is renamed 61 (the
    snapshot the script loads), started once that run is stopped."""
    if "watch_best.py" not in runs:
        runs["baseline2.py"].stopped()
        source, copy = folder / "experiments" / "baseline2", folder / "experiments" / "watch"
        shutil.copytree(source, copy)
        for environment in ("plane", "tilted5"):
            snapshots = copy / f"selectedpop_{environment}"
            (snapshots / "selectedpop_0").rename(snapshots / "selectedpop_61")
        before = stamps(copy)
        runs["watch_best.py"] = Run(folder, "watch_best.py", "watch", nice=GIVE_WAY)
        runs["watch_best.py"].stamps = before
    return runs["watch_best.py"]


def test_tilted_stops_at_once_as_at_the_tag(runs: dict[str, Run]) -> None:
    """tilted.py's ``fitness_function = {...}`` line is inside its fitness function, after the
    return, so ``PopulationConfig(fitness_function=fitness_function)`` is a NameError, as it
    was at the tag."""
    run = runs["tilted.py"]
    output = run.finish()
    assert run.process.returncode != 0
    assert "NameError: name 'fitness_function' is not defined" in output
