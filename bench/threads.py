"""Many bodies in one process: the thread evaluator against one thread and a process pool.

The batch is Revolve2's 22 standard bodies (``robots/revolve2``, each with the CPG brain it
walks with), 30 s evaluations. Each round runs, interleaved, `ThreadEvaluator(1)`,
`ThreadEvaluator(2)`, `ProcessEvaluator(1)` and `ProcessEvaluator(2)` on the same batch,
twice: with each evaluator's body-world cache warm (every body seen before), and with the
cache emptied before every evaluation (a population of all-different bodies, which builds
every world: issue 23's case). It prints the rates (evaluations per wall-clock second), the
medians of the per-round ratios (2 threads / 1 thread, 2 threads / 2 processes, 2 processes
/ 1 process; and over the quiet rounds, with under a quarter of a core busy elsewhere), the
CPU time stolen and how many cores other processes kept busy in each round, and checks that
every evaluator gave the same evaluations bit for bit, cache warm or off. With the cache warm each
round also times the bare engine (``mujoco.rollout`` replaying 20 spiders' own controls,
`evolution.BareRollout`) on 2 threads against 1: the most these two cores give any program.

Memory and start: each evaluator is made in a fresh process of its own and evaluates the
batch twice; the wall time of each batch is printed (the first includes the evaluator's
start: worker processes importing everything, or nothing for threads), and the resident
memory of the processes it uses is read at the end (``Rss`` and the proportional set size,
``Pss``, which counts pages shared between processes once; from ``/proc``): the thread
evaluator's one process against the process pool's parent and workers.

    cd bench && python threads.py [--rounds 5] [--seconds 30] [--starts 3]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

from _common import OtherLoad, StealMeter, machine_note, ratio_line
from evolution import BareRollout, spiders
from pyrevolve.experiment import evaluation
from pyrevolve.experiment.evaluation import Evaluation, SimulationSettings, evaluate
from pyrevolve.experiment.evaluators import Evaluator, ProcessEvaluator
from pyrevolve.experiment.thread_evaluator import ThreadEvaluator

ROOT = Path(__file__).resolve().parents[1]
SETTINGS = SimulationSettings(
    world=str(ROOT / "worlds" / "plane.world"),
    model_path=(str(ROOT / "models"),),
    evaluation_time=30.0,
)


def bodies() -> list[str]:
    """Revolve2's standard bodies, each with its own CPG brain."""
    return [path.read_text() for path in sorted((ROOT / "robots" / "revolve2").glob("*.yaml"))]


def evaluate_uncached(job: str, settings: SimulationSettings) -> Evaluation:
    """`evaluate` with the body-world cache emptied first: the body's world is built."""
    with evaluation._body_worlds_lock:
        evaluation._body_worlds.clear()
    return evaluate(job, settings)


def make(kind: str, workers: int, function: Callable[[str, SimulationSettings], Evaluation]):
    if kind == "thread":
        return ThreadEvaluator(workers, function=function)
    return ProcessEvaluator(workers, function=function)


def memory(pids: list[int]) -> tuple[float, float]:
    """The processes' resident set and proportional set sizes together, in MiB."""
    rss = pss = 0
    for pid in pids:
        for line in Path(f"/proc/{pid}/smaps_rollup").read_text().splitlines():
            key, _, value = line.partition(":")
            if key in ("Rss", "Pss"):
                kib = int(value.split()[0])
                rss += kib if key == "Rss" else 0
                pss += kib if key == "Pss" else 0
    return rss / 1024, pss / 1024


def measure_memory(kind: str, seconds: float) -> None:
    """``--memory KIND``: the batch twice on 2 workers of KIND, new in this process, then the
    memory and the wall time of each batch (the first's includes the evaluator's start) as
    JSON."""
    settings = replace(SETTINGS, evaluation_time=seconds)
    start = time.perf_counter()
    evaluator = make(kind, 2, evaluate)
    try:
        walls = []
        for _ in range(2):
            evaluator.evaluate_many(bodies(), settings)
            walls.append(time.perf_counter() - start)
            start = time.perf_counter()
        pids = [os.getpid()]
        if isinstance(evaluator, ProcessEvaluator):
            pids += [w.process.pid for w in evaluator.workers if w.process.pid]
        rss, pss = memory(pids)
        print(json.dumps({"processes": len(pids), "rss": rss, "pss": pss, "walls": walls}))
    finally:
        evaluator.close()


def memory_of(kind: str, seconds: float) -> dict[str, float]:
    out = subprocess.run(
        [sys.executable, __file__, "--memory", kind, "--seconds", str(seconds)],
        check=True,
        capture_output=True,
        text=True,
        cwd=Path(__file__).parent,
    ).stdout
    return json.loads(out.strip().splitlines()[-1])


def timed(evaluator: Evaluator, jobs: list[str], settings: SimulationSettings):
    """The evaluator's rate on the batch (evaluations per wall-clock second), and what it gave
    (less the time each took)."""
    start = time.perf_counter()
    results = evaluator.evaluate_many(jobs, settings)
    rate = len(jobs) / (time.perf_counter() - start)
    assert all(r.status == "ok" for r in results), [r.message for r in results]
    return rate, [r.to_dict() | {"seconds": 0} for r in results]


def throughput(rounds: int, seconds: float) -> None:
    jobs = bodies()
    settings = replace(SETTINGS, evaluation_time=seconds)
    spider_jobs = spiders()
    engine = {n: BareRollout(spider_jobs, threads=n) for n in (1, 2)}
    configs = [("thread", 1), ("thread", 2), ("process", 1), ("process", 2)]
    reference: list[dict] | None = None  # the same with the cache warm and off
    same = True
    for cached in (True, False):
        function = evaluate if cached else evaluate_uncached
        evaluators: dict[str, Evaluator] = {f"{k}{n}": make(k, n, function) for k, n in configs}
        rates: dict[str, list[float]] = {name: [] for name in evaluators}
        others: list[float] = []
        try:
            for evaluator in evaluators.values():  # workers started, caches warm
                evaluator.evaluate_many(jobs, settings)
            bare = {n: [] for n in (1, 2)} if cached else None  # the engine's own scaling
            with StealMeter() as steal:
                for index in range(rounds):
                    order = list(evaluators.items())
                    if index % 2:
                        order.reverse()
                    with OtherLoad() as load:
                        for name, evaluator in order:
                            rate, dicts = timed(evaluator, jobs, settings)
                            rates[name].append(rate)
                            reference = reference or dicts
                            same &= dicts == reference
                        if bare is not None:
                            for threads, replay in engine.items():
                                bare[threads].append(len(replay.models) / replay.run())
                    others.append(load.cores)
        finally:
            for evaluator in evaluators.values():
                evaluator.close()
        cache = "warm" if cached else "off (every body's world built)"
        print(f"{len(jobs)} bodies, {seconds:g} s evaluations, body-world cache {cache}:")
        for name, values in rates.items():
            print(f"  {name}: {', '.join(f'{v:.2f}' for v in values)} evaluations/s")
        if bare is not None:
            print(
                "  " + ratio_line(
                    "the bare engine on this machine (mujoco.rollout, 20 spiders' own controls)"
                    ", 2 threads / 1", bare[2], bare[1], others,
                )
            )  # fmt: skip
        for label, top, bottom in (
            ("2 threads / 1 thread (target ≥ 1.9)", "thread2", "thread1"),
            ("2 processes / 1 process (target ≥ 1.9)", "process2", "process1"),
            ("2 threads / 2 processes", "thread2", "process2"),
        ):
            print("  " + ratio_line(label, rates[top], rates[bottom], others))
        print(f"  during the rounds: {steal}")
        print("  cores kept busy by other processes, per round: " + _listed(others))
    print(f"every evaluator's evaluations the same, cache warm and off, bit for bit: {same}")


def _listed(values: list[float]) -> str:
    return ", ".join(f"{v:.2f}" for v in values)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rounds", type=int, default=5, help="interleaved rounds (0: none)")
    parser.add_argument("--seconds", type=float, default=30.0, help="evaluation time")
    parser.add_argument(
        "--starts", type=int, default=3, help="fresh-process runs of each (0: none)"
    )
    parser.add_argument("--memory", help=argparse.SUPPRESS)  # a memory run's own process
    args = parser.parse_args()
    if args.memory:
        measure_memory(args.memory, args.seconds)
        return
    print(f"machine: {machine_note()}")
    if args.rounds:  # 0: only the memory and start-up part
        throughput(args.rounds, args.seconds)
    if not args.starts:
        return
    print(
        f"a new evaluator of 2 workers in a new process, the batch twice, {args.starts} times "
        "each, interleaved: memory after (all the evaluator's processes) and the wall time of "
        "each batch (the first with the start and every body's world built), medians:"
    )
    runs: dict[str, list[dict]] = {"thread": [], "process": []}
    for index in range(args.starts):
        for kind in ("thread", "process") if index % 2 == 0 else ("process", "thread"):
            runs[kind].append(memory_of(kind, args.seconds))
    for kind, measured in runs.items():
        rss, pss = (statistics.median(m[key] for m in measured) for key in ("rss", "pss"))
        first, second = (statistics.median(m["walls"][k] for m in measured) for k in (0, 1))
        print(
            f"  {kind}: {measured[0]['processes']:.0f} process(es), RSS {rss:.0f} MiB, PSS "
            f"{pss:.0f} MiB; first batch {first:.2f} s, second {second:.2f} s (difference "
            f"{first - second:+.2f} s)"
        )


if __name__ == "__main__":
    main()
