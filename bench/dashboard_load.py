"""What watching costs a run: the same experiment (`revolve evolve`, serial evaluator) alone,
then with `revolve dashboard` on it and N browsers' worth of polling (each polls the summary
every 2 s as the page does, and refetches the table and both plots whenever the summary's
version changes). Prints the run's wall time each way, their ratio, and the dashboard's
request latencies (p50/p99). Both runs must store the same individuals (checked).

    python bench/dashboard_load.py                    # 4 pollers, 8 generations
    python bench/dashboard_load.py --pollers 16 --generations 4
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import threading
import time
import urllib.request
from pathlib import Path
from typing import Any

import yaml

from _common import machine_note
from pyrevolve.experiment.reader import ExperimentReader

ROOT = Path(__file__).resolve().parents[1]


def experiment(output: Path, generations: int) -> dict[str, Any]:
    return {
        "name": "bench",
        "seed": 2,
        "output": str(output),
        "genotype_config": {"min_parts": 5, "max_parts": 12, "init_n_parts_mu": 8},
        "population": {"size": 10, "offspring": 10, "generations": generations},
        "simulation": {
            "world": str(ROOT / "worlds" / "plane.world"),
            "model_path": [str(ROOT / "models")],
            "evaluation_time": 10.0,
            "grace_time": 0.5,
        },
        "evaluator": {"type": "serial", "timeout": 120},
    }


def evolve(folder: Path, generations: int) -> subprocess.Popen[bytes]:
    path = folder / "run.yaml"
    path.write_text(yaml.safe_dump(experiment(folder / "out", generations)))
    return subprocess.Popen(
        [sys.executable, "-m", "pyrevolve.cli", "evolve", str(path), "-q", "--no-report"],
        stdout=subprocess.DEVNULL,
    )


def poll(url: str, stop: threading.Event, latencies: list[float]) -> None:
    """One page's traffic: the summary every 2 s; table and plots when it changed."""
    version = None
    while not stop.is_set():
        started = time.perf_counter()
        with urllib.request.urlopen(url + "/api/summary", timeout=60) as response:
            summary = json.loads(response.read())
        latencies.append(time.perf_counter() - started)
        if summary["version"] != version:
            version = summary["version"]
            for path in ("/api/individuals", "/plot/fitness.svg", "/plot/measures.svg"):
                started = time.perf_counter()
                urllib.request.urlopen(url + path, timeout=60).read()
                latencies.append(time.perf_counter() - started)
        stop.wait(2.0)


def watched_run(folder: Path, generations: int, pollers: int) -> tuple[float, list[float]]:
    run = evolve(folder, generations)
    started = time.perf_counter()
    while not (folder / "out" / "experiment.sqlite").exists():
        time.sleep(0.01)
    dashboard = subprocess.Popen(
        [sys.executable, "-m", "pyrevolve.cli", "dashboard", str(folder / "out"), "--port", "0"],
        stdout=subprocess.PIPE,
        text=True,
    )
    assert dashboard.stdout is not None
    url = dashboard.stdout.readline().split()[1].rstrip("/")
    stop, latencies = threading.Event(), []
    threads = [
        threading.Thread(target=poll, args=(url, stop, latencies), daemon=True)
        for _ in range(pollers)
    ]
    for thread in threads:
        thread.start()
    run.wait()
    seconds = time.perf_counter() - started
    stop.set()
    for thread in threads:
        thread.join()
    dashboard.terminate()
    dashboard.wait()
    return seconds, latencies


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pollers", type=int, default=4)
    parser.add_argument("--generations", type=int, default=8)
    args = parser.parse_args()
    print(machine_note())
    with tempfile.TemporaryDirectory() as tmp:
        alone_dir, watched_dir = Path(tmp) / "alone", Path(tmp) / "watched"
        alone_dir.mkdir()
        watched_dir.mkdir()
        started = time.perf_counter()
        evolve(alone_dir, args.generations).wait()
        alone = time.perf_counter() - started
        watched, latencies = watched_run(watched_dir, args.generations, args.pollers)
        with ExperimentReader(alone_dir / "out") as a, ExperimentReader(watched_dir / "out") as b:
            same = [(i.id, i.genotype, i.fitness) for i in a.individuals()] == [
                (i.id, i.genotype, i.fitness) for i in b.individuals()
            ]
    ms = sorted(1000 * s for s in latencies)
    p99 = ms[min(len(ms) - 1, int(0.99 * len(ms)))]
    print(
        f"run alone {alone:.2f} s, watched by {args.pollers} pollers {watched:.2f} s: "
        f"ratio {watched / alone:.3f}; same individuals: {same}"
    )
    print(f"dashboard: {len(ms)} requests, p50 {statistics.median(ms):.1f} ms, p99 {p99:.1f} ms")


if __name__ == "__main__":
    main()
