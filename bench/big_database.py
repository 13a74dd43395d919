"""A database of 100,000 individuals: what the dashboard and `revolve report` cost on it.

``generate`` writes a synthetic experiment, as a long run or a run with environments makes
it, through the project's own storage layer (`ExperimentStore.save_generation`, one bulk
INSERT per generation): a real experiment file's configuration, real random direct-tree
robots (genotype text, phenotype YAML, morphological measures; a pool of them reused under
each individual's own id), fitnesses that rise over the generations with some failed and
rejected bodies, two parents from the previous survivors, and truncation survivors. With
``environments`` every individual also has an evaluation in each environment.

The bench generates 10,000 and 100,000 individuals (one world, and two environments), then
for each:

* starts ``revolve dashboard`` and times its first page as the page loads it (the page and
  its script, the summary, the table's first page, then the plots at once, then the first
  rows' body pictures), its requests once the page is up (table pages in several orders, a
  deep page, survivors only, an individual's page, the summary while nothing changed, a
  plot drawn), and its peak memory;
* runs ``revolve report --no-video`` in a process of its own: wall time and peak resident
  memory (``resource.getrusage``), which must not grow from 10k to 100k.

* runs ``revolve export --format csv`` (and, up to ``--revolve-layout-max`` individuals,
  ``--format revolve --no-images``) in a process of its own: wall time and peak memory.

Then (part ``online``) it generates an online run of 10,000 and 100,000 births
(`generate_online`: one arena, 30 living robots, a birth every 5 s and a log of every living
robot at each birth) and times its ``revolve report --no-video`` and CSV export alike.

A command's peak memory is its process's own ``VmHWM`` (see `revolve`). ``--before SRC``
runs the same requests and commands with another source tree (e.g. the last commit before
this change, from ``git worktree add`` or ``git archive``) on the same databases, right after,
and says whether the report's and the exports' files are byte for byte the same; where that
tree has no ``/api/table``, its table is ``/api/individuals``. ``--parts`` picks what is timed
(dashboard and report go together). Wall-clock seconds: other jobs on the machine slow both
alike.

    cd bench && python big_database.py [--sizes 10000 100000] [--before /tmp/before/src]
        [--parts dashboard report export online]
    python big_database.py --generate 100000 --out /tmp/big [--environments 2 | --online]
"""

from __future__ import annotations

import argparse
import json
import os
import random
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.request
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from _common import machine_note
from pyrevolve.experiment.config import ExperimentConfig, parse_experiment
from pyrevolve.experiment.storage import EnvironmentResult, ExperimentStore, StoredIndividual

ROOT = Path(__file__).resolve().parents[1]
ENVIRONMENTS = ("plane", "tilted5", "tilted10")
BEHAVIOUR_KEYS = ("velocity", "displacement_velocity", "displacement_velocity_hill", "contacts")


@dataclass(frozen=True)
class _Robot:
    """One random robot of the pool: its genotype text (``{id}`` for the id), phenotype YAML
    and morphological measures."""

    genotype: str
    phenotype: str
    morphology: dict[str, Any]


def robot_pool(count: int = 48, seed: int = 7) -> list[_Robot]:
    """``count`` random direct-tree robots of 5 to 30 modules, developed and measured."""
    from pyrevolve.genotype.direct_tree import DirectTreeGenotypeConfig, random_tree

    conf = DirectTreeGenotypeConfig(min_parts=5, max_parts=30, init_n_parts_mu=14, seed=seed)
    pool = []
    for n in range(count):
        genotype = random_tree(conf, 1, rng=random.Random(seed * 1000 + n))
        robot = genotype.develop()
        robot.measure_body()
        text = genotype.to_text().replace("\nid: 1\n", "\nid: {id}\n", 1)
        assert "{id}" in text, "the genotype text has no 'id: 1' line to replace"
        pool.append(_Robot(text, robot.to_yaml(), robot._morphological_measurements.to_dict()))
    return pool


def experiment_config(
    output: Path, population: int, generations: int, environments: int
) -> ExperimentConfig:
    """The experiment file a run of this size would have had (parsed and checked)."""
    simulation: dict[str, Any] = {
        "world": str(ROOT / "worlds" / "plane.world"),
        "model_path": [str(ROOT / "models")],
        "evaluation_time": 30.0,
    }
    if environments:
        simulation = {
            "environments": {
                name: {"world": str(ROOT / "worlds" / f"{name}.world")}
                for name in ENVIRONMENTS[:environments]
            },
            "front": "total_slaves",
            "model_path": simulation["model_path"],
            "evaluation_time": 30.0,
        }
    return parse_experiment(
        {
            "name": "big",
            "seed": 11,
            "output": str(output),
            "genotype_config": {"min_parts": 5, "max_parts": 30, "init_n_parts_mu": 14},
            "population": {"size": population, "offspring": population, "generations": generations},
            "simulation": simulation,
            "evaluator": {"type": "process", "workers": 2},
        }
    )


def _evaluation(rng: random.Random, generation: int) -> tuple[str, float | None, dict[str, Any]]:
    """A status, fitness and behaviour as an evaluation in generation ``generation`` gives
    them: 2 % rejected bodies, 1 % failed simulations, fitness rising with the generations."""
    draw = rng.random()
    if draw < 0.02:
        return "rejected", None, {}
    if draw < 0.03:
        return "failed", None, {}
    fitness = 0.002 * (1 + generation) ** 0.5 * rng.lognormvariate(0, 0.6)
    behaviour: dict[str, Any] = {key: rng.random() * 0.05 for key in BEHAVIOUR_KEYS}
    behaviour["displacement"] = {"x": rng.gauss(0, 0.3), "y": rng.gauss(0, 0.3), "z": 0.0}
    return "ok", fitness, behaviour


def _new_store(output: Path, config: ExperimentConfig) -> ExperimentStore:
    """The experiment of ``config`` in ``output``, with a synthetic session recorded."""
    output.mkdir(parents=True, exist_ok=True)
    store = ExperimentStore(
        config.database_url, config.name, seed=config.seed, config=config.to_dict()
    )
    store.record_software({"pyrevolve": "synthetic", "mujoco": "-", "python": "-"})
    return store


def generate(
    output: Path,
    individuals: int,
    *,
    population: int = 100,
    environments: int = 0,
    seed: int = 1,
) -> Path:
    """Write ``output/experiment.sqlite``: ``individuals`` individuals in generations of
    ``population`` (μ = λ), each with an evaluation in ``environments`` environments (0: a
    one-world run). Returns the database file."""
    generations = max(1, individuals // population)
    config = experiment_config(output, population, generations, environments)
    store = _new_store(output, config)
    names = store.environments
    rng = random.Random(seed)
    pool = robot_pool()
    members: list[StoredIndividual] = []
    next_id = 1
    for number in range(generations):
        made: list[StoredIndividual] = []
        results: list[EnvironmentResult] = []
        for _ in range(population):
            robot = pool[rng.randrange(len(pool))]
            parents = () if number == 0 else tuple(sorted(rng.sample([m.id for m in members], 2)))
            status, fitness, behaviour = _evaluation(rng, number)
            for name in names:
                there, value, measured = _evaluation(rng, number) if status == "ok" else (
                    status, None, {}
                )  # fmt: skip
                results.append(
                    EnvironmentResult(
                        next_id, name, value, there, "", robot.phenotype, measured,
                        robot.morphology, rng.uniform(0.05, 0.4),
                    )
                )  # fmt: skip
            message = {"failed": "unstable", "rejected": "intersecting parts"}.get(status, "")
            made.append(
                StoredIndividual(
                    next_id, number, robot.genotype.replace("{id}", str(next_id), 1),
                    robot.phenotype, parents, fitness, status, message, behaviour,
                    robot.morphology, rng.uniform(0.05, 0.4),
                )
            )  # fmt: skip
            next_id += 1
        pool_now = [*members, *made]
        ranked = sorted(pool_now, key=lambda i: (-(i.fitness or -1e9), i.id))
        members = sorted(ranked[:population], key=lambda i: i.id)
        store.save_generation(
            number,
            [m.id for m in members],
            [m.fitness for m in members],
            population * max(1, len(names)),
            rng.uniform(5, 20),
            made,
            results,
        )
    store.mark_finished()
    store.close()
    return output / "experiment.sqlite"


def generate_online(
    output: Path, individuals: int, *, living: int = 30, log_every: int = 1, seed: int = 1
) -> Path:
    """Write ``output/experiment.sqlite``: an online run (scheme C's records, through the
    tables `pyrevolve.online.store` writes) of ``individuals`` births in one arena. A birth
    every 5 simulated seconds keeps ``living`` robots: each new one replaces the least fit,
    which dies ``culled``; every ``log_every`` births a log of every living robot's sample
    and the population's summary. Robots (genotype, phenotype, measures) from the same pool as
    `generate`; fitness is the best of a robot's samples, None for those never logged."""
    from sqlalchemy import insert
    from sqlalchemy.orm import Session

    from pyrevolve.experiment.storage import IndividualRow, LifeRow, SampleRow, SummaryRow
    from pyrevolve.online.store import database_id

    config = parse_experiment(
        {
            "name": "big_online",
            "seed": 11,
            "output": str(output),
            "genotype": "direct_tree",
            "genotype_config": {"min_parts": 5, "max_parts": 30, "init_n_parts_mu": 14},
            "simulation": {
                "world": str(ROOT / "worlds" / "plane.world"),
                "model_path": [str(ROOT / "models")],
            },
            "online": {"birth_limit": individuals, "population_limit": living},
        }
    )
    store = _new_store(output, config)
    mine = store.experiment_id
    rng = random.Random(seed)
    pool = robot_pool()
    alive: dict[int, dict[str, Any]] = {}  # robot id -> its individual row's values (the
    # rows are written when a robot dies, or at the end: as the arena's updates leave them)
    born: list[dict[str, Any]] = []
    lives: list[dict[str, Any]] = []
    samples: list[dict[str, Any]] = []
    summaries: list[dict[str, Any]] = []
    life_of: dict[int, dict[str, Any]] = {}  # the living robots' lives
    births = 0

    def flush(session: Session) -> None:
        for table, rows in ((IndividualRow, born), (LifeRow, lives), (SampleRow, samples)):
            if rows:
                session.execute(insert(table), rows)
            rows.clear()
        if summaries:
            session.execute(insert(SummaryRow), summaries)
            summaries.clear()

    with Session(store.engine) as session:
        for robot_id in range(1, individuals + 1):
            t = 5.0 * robot_id
            if len(alive) >= living:  # the least fit dies
                dead = min(alive, key=lambda r: (alive[r]["fitness"] or -1.0, r))
                row = alive.pop(dead)
                row.update(status="dead", message="culled")
                born.append(row)
                lives.append({**life_of.pop(dead), "death_time": t, "cause": "culled"})
            robot = pool[rng.randrange(len(pool))]
            parents = sorted(rng.sample(sorted(alive), 2)) if len(alive) >= 2 else []
            births += 1
            individual_id = database_id(0, robot_id)
            alive[robot_id] = {
                "experiment_id": mine, "individual_id": individual_id, "generation": births,
                "genotype": robot.genotype.replace("{id}", str(individual_id), 1),
                "phenotype": robot.phenotype,
                "parents": [database_id(0, p) for p in parents], "fitness": None,
                "status": "alive", "message": "", "behaviour": {},
                "morphology": robot.morphology, "seconds": 0.0,
            }  # fmt: skip
            life_of[robot_id] = (
                {
                    "experiment_id": mine, "run": 0, "individual_id": individual_id,
                    "robot_id": robot_id, "birth": births, "birth_time": t,
                    "death_time": None, "cause": None,
                    "parents": [database_id(0, p) for p in parents],
                }
            )  # fmt: skip
            if robot_id % log_every == 0:
                for other, row in alive.items():
                    fitness = 0.002 * (1 + births / 1000) ** 0.5 * rng.lognormvariate(0, 0.6)
                    row["fitness"] = max(row["fitness"] or 0.0, fitness)
                    samples.append(
                        {
                            "experiment_id": mine, "run": 0, "time": t, "births": births,
                            "individual_id": row["individual_id"],
                            "age": t - 5.0 * other, "fitness": fitness,
                            "displacement": rng.random(), "vel": rng.random() * 0.05,
                            "dvel": rng.random() * 0.05, "x": rng.gauss(0, 2),
                            "y": rng.gauss(0, 2),
                        }
                    )  # fmt: skip
                summaries.append(
                    {
                        "experiment_id": mine, "run": 0, "time": t, "robots": len(alive),
                        "parts": 14 * len(alive), "births": births,
                        "deaths": births - len(alive),
                    }
                )  # fmt: skip
            if robot_id % 2000 == 0:
                flush(session)
        born.extend(alive.values())
        lives.extend(life_of.values())
        flush(session)
        session.commit()
    store.mark_finished()
    store.close()
    return output / "experiment.sqlite"


# --- timing the dashboard and the report ----------------------------------------------------


def _cli(source: Path | None) -> tuple[list[str], dict[str, str]]:
    env = dict(os.environ)
    if source is not None:
        env["PYTHONPATH"] = str(source.resolve())
    return [sys.executable, "-m", "pyrevolve.cli"], env


def _get(url: str) -> tuple[float, bytes]:
    started = time.perf_counter()
    with urllib.request.urlopen(url, timeout=300) as response:
        body = response.read()
    return time.perf_counter() - started, body


class _Dashboard:
    def __init__(self, folder: Path, source: Path | None):
        command, env = _cli(source)
        started = time.perf_counter()
        self.process = subprocess.Popen(
            [*command, "dashboard", str(folder), "--port", "0"],
            env=env,
            stdout=subprocess.PIPE,
            stderr=subprocess.DEVNULL,
            text=True,
        )
        assert self.process.stdout is not None
        self.url = self.process.stdout.readline().split()[1].rstrip("/")
        self.listening = time.perf_counter() - started

    def peak_memory(self) -> float:
        """The server's peak resident memory so far, MiB (``VmHWM``)."""
        status = Path(f"/proc/{self.process.pid}/status").read_text()
        line = next(x for x in status.splitlines() if x.startswith("VmHWM:"))
        return int(line.split()[1]) / 1024

    def close(self) -> None:
        self.process.terminate()
        self.process.wait()


def first_page(dashboard: _Dashboard, paged: bool) -> dict[str, float]:
    """A browser's first visit, in the page's order: the page and its script, the summary,
    the table's first page (all rows where the tree has no paging), then the plots at once,
    then the first 10 rows' body pictures (6 at a time, as a browser fetches); seconds."""
    url = dashboard.url
    started = time.perf_counter()
    times = {"page": _get(url + "/")[0] + _get(url + "/static/dashboard.js")[0]}
    seconds, body = _get(url + "/api/summary")
    times["summary"] = seconds
    summary = json.loads(body)
    version = summary["version"]
    table = "/api/table?sort=fitness&order=desc&offset=0&limit=100" if paged else "/api/individuals"
    times["table"], body = _get(url + table)
    times["table shown"] = time.perf_counter() - started
    plots = {
        "fitness.svg": f"/plot/fitness.svg?v={version}",
        "measures.svg": f"/plot/measures.svg?m=absolute_size,limbs,symmetry,joints,branching,"
        f"coverage&v={version}",
    }
    if summary.get("environments"):
        plots["environments.svg"] = f"/plot/environments.svg?v={version}"
    with ThreadPoolExecutor(len(plots)) as pool:
        futures = {name: pool.submit(_get, url + path) for name, path in plots.items()}
        for name, future in futures.items():
            times[name] = future.result()[0]
    times["first page"] = time.perf_counter() - started
    rows = json.loads(body)
    shown = (rows["rows"] if paged else sorted(rows, key=lambda r: -(r["fitness"] or -1e9)))[:10]
    with ThreadPoolExecutor(6) as pool:  # a browser's connections to one host
        list(pool.map(_get, [f"{url}/body/{row['id']}.png" for row in shown]))
    times["with 10 thumbnails"] = time.perf_counter() - started
    return times


def warm_requests(dashboard: _Dashboard, paged: bool, rounds: int = 5) -> dict[str, float]:
    """Median seconds of requests once the page is up."""
    url = dashboard.url
    summary = json.loads(_get(url + "/api/summary")[1])
    total = summary["individuals"]
    paths = {"summary (unchanged)": "/api/summary"}
    if paged:
        for key in ("fitness", "id", "generation", "size", "status", "parents"):
            paths[f"table by {key}"] = f"/api/table?sort={key}&order=asc&offset=0&limit=100"
        paths["table, deep page"] = (
            f"/api/table?sort=fitness&order=desc&offset={total // 2}&limit=100"
        )
        paths["table, survivors"] = "/api/table?sort=fitness&order=desc&survivors=1&limit=100"
        for environment in summary.get("environments") or []:
            paths[f"table by {environment}"] = f"/api/table?sort=env:{environment}&limit=100"
    else:
        paths["table (all rows)"] = "/api/individuals"
    best = summary["best"]["id"]
    paths["individual page"] = f"/api/individual/{best}"
    out = {}
    for name, path in paths.items():
        out[name] = statistics.median(_get(url + path)[0] for _ in range(rounds))
    out["another measure's plot (drawn)"] = _get(url + "/plot/measures.svg?m=hinge_count")[0]
    return out


_MAIN = (
    "import resource, sys; from pyrevolve.cli import main; code = main(sys.argv[1:]); "
    "hwm = next(l for l in open('/proc/self/status') if l.startswith('VmHWM:')).split()[1]; "
    "print(0, hwm, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss, code)"
)


def revolve(args: list[str], source: Path | None) -> tuple[float, float]:
    """``revolve ARGS`` in a process of its own: (seconds from the process's start to its
    end, its peak RSS in MiB). The peak is the process's own (``VmHWM``): Linux carries the
    forking process's peak into a child's ``ru_maxrss`` across ``exec``, so that one reads
    this benchmark's own size (several hundred MiB once it has generated a database) for a
    command that stays below it."""
    _, env = _cli(source)
    started = time.perf_counter()
    done = subprocess.run(
        [sys.executable, "-c", _MAIN, *args], env=env, capture_output=True, text=True, check=True
    )
    _, hwm, _maxrss, code = done.stdout.split()[-4:]
    assert code == "0", done.stderr
    return time.perf_counter() - started, int(hwm) / 1024


def report(folder: Path, source: Path | None) -> tuple[float, float]:
    """``revolve report --no-video`` in a process of its own (`revolve`)."""
    return revolve(["report", str(folder), "--no-video"], source)


def _digest(paths: list[Path]) -> dict[str, str]:
    """Each file's (a folder's files') SHA-256, by its path below ``paths``' parent."""
    import hashlib

    out = {}
    for path in paths:
        files = sorted(p for p in path.rglob("*") if p.is_file()) if path.is_dir() else [path]
        for file in files:
            out[str(file.relative_to(path.parent))] = hashlib.sha256(file.read_bytes()).hexdigest()
    return out


def _before_after(label: str, run: Any, outputs: list[Path], before: Path | None) -> None:
    """``run(source)`` (it returns (seconds, MiB)) with this tree, then with ``before``'s;
    the second's outputs must be byte for byte the first's."""
    seconds, rss = run(None)
    line = f"  {label}: {seconds:.2f} s, peak RSS {rss:.0f} MiB"
    if before is not None:
        after = _digest(outputs)
        shutil.rmtree(outputs[0]) if outputs[0].is_dir() else None
        seconds, rss = run(before)
        same = "the same files" if _digest(outputs) == after else "OTHER FILES"
        line += f"; before: {seconds:.2f} s, peak RSS {rss:.0f} MiB ({same})"
    print(line, flush=True)


def _exports(folder: Path, before: Path | None, revolve_layout: bool) -> None:
    """``revolve export --format csv`` (and ``revolve --no-images``) now and before."""
    table = folder / "individuals.csv"
    scene = folder / "individuals_scene.csv"
    _before_after(
        "revolve export --format csv",
        lambda source: revolve(
            ["export", str(folder), "--format", "csv", "-o", str(table)], source
        ),
        [table],
        before,
    )
    scene.unlink(missing_ok=True)
    if revolve_layout:
        layout = folder / "revolve"
        _before_after(
            "revolve export --format revolve --no-images",
            lambda source: revolve(
                ["export", str(folder), "--no-images", "-o", str(layout)], source
            ),
            [layout],
            before,
        )
        shutil.rmtree(layout)
    table.unlink()


def _measure(folder: Path, source: Path | None, paged: bool, label: str) -> None:
    dashboard = _Dashboard(folder, source)
    try:
        first = first_page(dashboard, paged)
        warm = warm_requests(dashboard, paged)
        memory = dashboard.peak_memory()
    finally:
        dashboard.close()
    shown = ("first page", "with 10 thumbnails", "table shown")
    parts = ", ".join(f"{k} {1000 * v:.0f}" for k, v in first.items() if k not in shown)
    print(
        f"  {label}dashboard listening after {dashboard.listening:.2f} s, peak RSS "
        f"{memory:.0f} MiB after the requests below"
    )
    print(
        f"  {label}first page: table shown after {first['table shown']:.2f} s, plots too "
        f"after {first['first page']:.2f} s (ms: {parts}); the first 10 body pictures too "
        f"after {first['with 10 thumbnails']:.2f} s"
    )
    print(
        f"  {label}warm (median ms): " + ", ".join(f"{k} {1000 * v:.1f}" for k, v in warm.items())
    )
    seconds, rss = report(folder, source)
    print(f"  {label}revolve report --no-video: {seconds:.2f} s, peak RSS {rss:.0f} MiB")


def _measure_online(folder: Path, before: Path | None) -> None:
    """An online run's ``revolve report --no-video`` and CSV export, now and before."""
    _before_after(
        "revolve report --no-video (online)",
        lambda source: report(folder, source),
        [folder / "report"],
        before,
    )
    _exports(folder, before, revolve_layout=False)


PARTS = ("dashboard", "report", "export", "online")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[10_000, 100_000])
    parser.add_argument("--environments", type=int, default=None, help="only this many (0-3)")
    parser.add_argument("--before", type=Path, help="another source tree, timed alike")
    parser.add_argument("--generate", type=int, help="only write a database of N individuals")
    parser.add_argument("--online", action="store_true", help="--generate: an online run's")
    parser.add_argument("--out", type=Path, help="where --generate writes it")
    parser.add_argument(
        "--parts", nargs="+", choices=PARTS, default=list(PARTS), help="what to time (all)"
    )
    parser.add_argument(
        "--revolve-layout-max", type=int, default=10_000,
        help="time the revolve-format export up to this many individuals (it writes 4 files "
        "each)",
    )  # fmt: skip
    args = parser.parse_args()
    if args.generate:
        started = time.perf_counter()
        if args.online:
            path = generate_online(args.out, args.generate)
        else:
            path = generate(args.out, args.generate, environments=args.environments or 0)
        print(f"{path}: {args.generate} individuals in {time.perf_counter() - started:.1f} s")
        return
    print(machine_note())
    parts = set(args.parts)
    kinds = [0, 2] if args.environments is None else [args.environments]
    with tempfile.TemporaryDirectory() as tmp:
        if parts & {"dashboard", "report", "export"}:
            for environments in kinds:
                for size in args.sizes:
                    folder = Path(tmp) / f"{size}-{environments}"
                    started = time.perf_counter()
                    path = generate(folder, size, environments=environments)
                    megabytes = path.stat().st_size / 2**20
                    print(
                        f"{size} individuals, {environments or 'one'} environment(s): generated "
                        f"in {time.perf_counter() - started:.1f} s ({megabytes:.0f} MiB)",
                        flush=True,
                    )
                    if parts & {"dashboard", "report"}:
                        _measure(folder, None, True, "")
                        if args.before is not None:
                            _measure(folder, args.before, False, "before: ")
                    if "export" in parts:
                        _exports(folder, args.before, size <= args.revolve_layout_max)
                    shutil.rmtree(folder)
        if "online" in parts:
            for size in args.sizes:
                folder = Path(tmp) / f"online-{size}"
                started = time.perf_counter()
                path = generate_online(folder, size)
                megabytes = path.stat().st_size / 2**20
                print(
                    f"{size} individuals, an online run (30 living, a log per birth): "
                    f"generated in {time.perf_counter() - started:.1f} s ({megabytes:.0f} MiB)",
                    flush=True,
                )
                _measure_online(folder, args.before)
                shutil.rmtree(folder)


if __name__ == "__main__":
    main()
