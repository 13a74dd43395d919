"""CMA-ES learning of spider's CPG weights: the batch path (one single-threaded Batch per
thread for each generation) against one evaluation at a time (`evaluate`'s own path).

Both runs do the same CMA-ES (same seed, so the same candidates and fitnesses); the script
checks that they agree bitwise, and prints both wall-clock times and the speed-up for each of
``--rounds`` interleaved rounds, with the share of CPU time the hypervisor stole meanwhile.

    cd bench && python learning.py
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
from pathlib import Path

from _common import StealMeter
from pyrevolve.experiment.evaluation import SimulationSettings
from pyrevolve.experiment.learning import LearningResult, learn_cpg_weights

REPO = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--budget", type=int, default=64)
    parser.add_argument("--popsize", type=int, default=8)
    parser.add_argument("--seconds", type=float, default=30.0, help="evaluation time")
    parser.add_argument("--nthread", type=int, default=2)
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()

    robot = (REPO / "experiments/examples/yaml/spider.yaml").read_text()
    settings = SimulationSettings(
        world=str(REPO / "worlds/plane.world"),
        model_path=(str(REPO / "models"),),
        evaluation_time=args.seconds,
    )
    load = os.getloadavg()[0]
    print(f"machine: {os.cpu_count()} cores, load average {load:.2f} at start")
    print(
        f"spider, CMA-ES budget {args.budget}, popsize {args.popsize}, "
        f"{args.seconds:g} s evaluations (+1 for the initial weights)"
    )

    def run(batch: bool) -> tuple[LearningResult, float, float]:
        wall, cpu = time.perf_counter(), time.process_time()
        result = learn_cpg_weights(
            robot,
            settings,
            budget=args.budget,
            popsize=args.popsize,
            seed=1,
            batch=batch,
            nthread=args.nthread,
        )
        return result, time.perf_counter() - wall, time.process_time() - cpu

    walls: dict[bool, list[float]] = {True: [], False: []}
    results: dict[bool, LearningResult] = {}
    run(True)  # warm-up, untimed: this VM's first seconds of two busy cores run slower
    with StealMeter() as steal:
        for index in range(args.rounds):  # interleaved, alternating which path goes first
            for batch in (True, False) if index % 2 == 0 else (False, True):
                result, wall, cpu = run(batch)
                walls[batch].append(wall)
                results[batch] = result
                label = f"batch (nthread={args.nthread})" if batch else "one at a time"
                print(
                    f"  {label}: {wall:.2f} s wall, {cpu:.2f} s CPU, "
                    f"{result.evaluations} evaluations"
                )
    print(f"  during the runs: {steal}")
    ratios = [s / b for b, s in zip(walls[True], walls[False], strict=True)]
    print(
        f"speed-up (wall, one at a time / batch): median {statistics.median(ratios):.2f}x "
        f"(rounds {', '.join(f'{r:.2f}' for r in ratios)}; target >= 1.8x on 2 cores)"
    )
    batched, single = results[True], results[False]
    print(f"initial fitness {batched.initial_fitness!r}, best {batched.best_fitness!r}")
    same = batched.history == single.history and batched.best_weights == single.best_weights
    print(f"both paths bitwise identical (history and best weights): {same}")


if __name__ == "__main__":
    main()
