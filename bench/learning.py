"""CMA-ES learning of spider's CPG weights: one Batch per generation vs one World at a time.

Both runs do the same CMA-ES (same seed, so the same candidates and fitnesses); the script
checks that they agree bitwise and prints both wall-clock times and the speed-up.
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

from pyrevolve.experiment.evaluation import SimulationSettings
from pyrevolve.experiment.learning import LearningResult, learn_cpg_weights

REPO = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--budget", type=int, default=64)
    parser.add_argument("--popsize", type=int, default=8)
    parser.add_argument("--seconds", type=float, default=30.0, help="evaluation time")
    parser.add_argument("--nthread", type=int, default=2)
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

    batched, batch_wall, batch_cpu = run(True)
    single, single_wall, single_cpu = run(False)
    print(
        f"batch (Batch, nthread={args.nthread}): {batch_wall:.2f} s wall, {batch_cpu:.2f} s CPU, "
        f"{batched.evaluations} evaluations"
    )
    print(
        f"one at a time (World + RobotController): {single_wall:.2f} s wall, "
        f"{single_cpu:.2f} s CPU, {single.evaluations} evaluations"
    )
    print(f"speed-up (wall): {single_wall / batch_wall:.2f}x (target >= 1.8x on 2 cores)")
    print(f"initial fitness {batched.initial_fitness!r}, best {batched.best_fitness!r}")
    same = batched.history == single.history and batched.best_weights == single.best_weights
    print(f"both paths bitwise identical (history and best weights): {same}")


if __name__ == "__main__":
    main()
