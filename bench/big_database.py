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

``--before SRC`` runs the same dashboard and report requests with another source tree (e.g.
the last commit before this change, from ``git worktree add`` or ``git archive``) on the
same databases; where that tree has no ``/api/table``, its table is ``/api/individuals``.
Wall-clock seconds: other jobs on the machine slow both alike.

    cd bench && python big_database.py [--sizes 10000 100000] [--before /tmp/before/src]
    python big_database.py --generate 100000 --out /tmp/big [--environments 2]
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
    output.mkdir(parents=True, exist_ok=True)
    store = ExperimentStore(
        config.database_url, config.name, seed=config.seed, config=config.to_dict()
    )
    store.record_software({"pyrevolve": "synthetic", "mujoco": "-", "python": "-"})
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


_REPORT = (
    "import resource, sys; from pyrevolve.cli import main; "
    "code = main(['report', sys.argv[1], '--no-video']); "
    "print(0, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss, code)"
)


def report(folder: Path, source: Path | None) -> tuple[float, float]:
    """``revolve report --no-video`` in a process of its own: (seconds from the process's
    start to its end, peak RSS in MiB)."""
    _, env = _cli(source)
    started = time.perf_counter()
    done = subprocess.run(
        [sys.executable, "-c", _REPORT, str(folder)],
        env=env,
        capture_output=True,
        text=True,
        check=True,
    )
    _, rss, code = done.stdout.split()[-3:]
    assert code == "0", done.stderr
    return time.perf_counter() - started, int(rss) / 1024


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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[10_000, 100_000])
    parser.add_argument("--environments", type=int, default=None, help="only this many (0-3)")
    parser.add_argument("--before", type=Path, help="another source tree, timed alike")
    parser.add_argument("--generate", type=int, help="only write a database of N individuals")
    parser.add_argument("--out", type=Path, help="where --generate writes it")
    args = parser.parse_args()
    if args.generate:
        started = time.perf_counter()
        path = generate(args.out, args.generate, environments=args.environments or 0)
        print(f"{path}: {args.generate} individuals in {time.perf_counter() - started:.1f} s")
        return
    print(machine_note())
    kinds = [0, 2] if args.environments is None else [args.environments]
    with tempfile.TemporaryDirectory() as tmp:
        for environments in kinds:
            for size in args.sizes:
                folder = Path(tmp) / f"{size}-{environments}"
                started = time.perf_counter()
                path = generate(folder, size, environments=environments)
                megabytes = path.stat().st_size / 2**20
                print(
                    f"{size} individuals, {environments or 'one'} environment(s): generated in "
                    f"{time.perf_counter() - started:.1f} s ({megabytes:.0f} MiB)"
                )
                _measure(folder, None, True, "")
                if args.before is not None:
                    _measure(folder, args.before, False, "before: ")
                shutil.rmtree(folder)


if __name__ == "__main__":
    main()
