"""Bayesian optimisation against CMA-ES on Revolve robots, at equal evaluation budgets.

For each robot (Revolve's spider, gecko and babyA from experiments/examples/yaml, with every
CPG weight 0.5, i.e. standing still, so each learner starts from the same place), both
learners of `pyrevolve.experiment.learning` tune the CPG weights for the same number of
simulations; the script prints the best fitness after every learner's evaluations and the
final table, and draws best fitness against evaluations used (``learners.png``). Several
seeds per learner, since one run of either is noisy.

    cd bench && python learners.py --budget 49 --seeds 3
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
from pathlib import Path

from pyrevolve.experiment.evaluation import SimulationSettings
from pyrevolve.experiment.learning import LearningResult, learn_cpg_weights, learn_cpg_weights_bo
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.revolve_bot.brain import BrainCPG
from pyrevolve.revolve_bot.cpg_topology import cpg_topology

REPO = Path(__file__).resolve().parents[1]
ROBOTS = ("spider.yaml", "gecko.yaml", "babyA.yaml")


def still_robot(name: str) -> str:
    """The robot with a CPG brain whose every weight is 0.5 (all connections 0)."""
    robot = RevolveBot()
    robot.load_file(REPO / "experiments/examples/yaml" / name)
    hinges, pairs = cpg_topology(robot)
    controller = {"signal_factor_all": 4.0}
    robot._brain = BrainCPG(controller, [0.5] * (len(hinges) + len(pairs)))
    return robot.to_yaml()


def curve(result: LearningResult, popsize: int | None, budget: int) -> list[tuple[int, float]]:
    """(evaluations used, best fitness so far) after each step of a learner's history."""
    points: list[tuple[int, float]] = []
    if popsize is None:  # BO: the first batch, then one per step
        first = result.evaluations - (len(result.history) - 1)
        for i, best in enumerate(result.history):
            points.append((first + i, float(best or 0.0)))
    else:  # CMA-ES: the initial weights ride in the first generation
        for g, best in enumerate(result.history):
            points.append((min(budget, 1 + popsize * (g + 1)), float(best or 0.0)))
    return points


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--budget", type=int, default=49, help="1 + a multiple of --popsize")
    parser.add_argument("--popsize", type=int, default=8)
    parser.add_argument("--init-samples", type=int, default=10)
    parser.add_argument("--seconds", type=float, default=10.0, help="evaluation time")
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--nthread", type=int, default=2)
    parser.add_argument("--png", default="learners.png")
    args = parser.parse_args()
    if (args.budget - 1) % args.popsize:
        parser.error("--budget must be 1 + a multiple of --popsize (CMA-ES runs whole generations)")

    settings = SimulationSettings(
        world=str(REPO / "worlds/plane.world"),
        model_path=(str(REPO / "models"),),
        evaluation_time=args.seconds,
    )
    print(f"machine: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f} at start")
    print(
        f"budget {args.budget} evaluations of {args.seconds:g} s; CMA-ES popsize "
        f"{args.popsize}; BO {args.init_samples} LHS samples; seeds 1..{args.seeds}"
    )
    table: list[tuple[str, str, list[float], float]] = []
    curves: dict[tuple[str, str], list[list[tuple[int, float]]]] = {}
    for name in ROBOTS:
        robot = still_robot(name)
        # CMA-ES: whole generations of popsize, plus the initial weights: the same total
        cma_budget = args.budget - 1
        for learner in ("CMA-ES", "BO"):
            finals, seconds = [], 0.0
            for seed in range(1, args.seeds + 1):
                start = time.perf_counter()
                if learner == "BO":
                    result = learn_cpg_weights_bo(
                        robot,
                        settings,
                        budget=args.budget,
                        init_samples=args.init_samples,
                        seed=seed,
                        nthread=args.nthread,
                    )
                    points = curve(result, None, args.budget)
                else:
                    result = learn_cpg_weights(
                        robot,
                        settings,
                        budget=cma_budget,
                        popsize=args.popsize,
                        seed=seed,
                        nthread=args.nthread,
                    )
                    points = curve(result, args.popsize, args.budget)
                seconds += time.perf_counter() - start
                finals.append(float(result.best_fitness or 0.0))
                curves.setdefault((name, learner), []).append(points)
                print(
                    f"{name:12s} {learner:6s} seed {seed}: {result.evaluations} evaluations, "
                    f"best {finals[-1]:.5f} ({time.perf_counter() - start:.1f} s)",
                    flush=True,
                )
            table.append((name, learner, finals, seconds))

    print()
    print("| robot | learner | best fitness per seed | mean | wall time |")
    print("|---|---|---|---|---|")
    for name, learner, finals, seconds in table:
        values = ", ".join(f"{v:.4f}" for v in finals)
        print(
            f"| {name.removesuffix('.yaml')} | {learner} | {values} | "
            f"{statistics.mean(finals):.4f} | {seconds:.0f} s |"
        )
    for name in ROBOTS:
        cma = statistics.mean(
            f for n, lr, fs, _ in table if n == name and lr == "CMA-ES" for f in fs
        )
        bo = statistics.mean(f for n, lr, fs, _ in table if n == name and lr == "BO" for f in fs)
        print(f"{name.removesuffix('.yaml')}: BO / CMA-ES mean best = {bo / cma:.2f}")
    _plot(curves, Path(args.png), args.budget)
    print(f"wrote {args.png}")


def _plot(curves: dict, path: Path, budget: int) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(ROBOTS), figsize=(4.2 * len(ROBOTS), 3.4), sharex=True)
    for ax, name in zip(axes, ROBOTS, strict=True):
        for learner, colour in (("CMA-ES", "tab:blue"), ("BO", "tab:orange")):
            for i, points in enumerate(curves[(name, learner)]):
                xs, ys = zip(*points, strict=True)
                label = learner if i == 0 else None
                ax.step(xs, ys, where="post", color=colour, alpha=0.8, label=label)
        ax.set_title(name.removesuffix(".yaml"))
        ax.set_xlabel("evaluations")
        ax.set_xlim(0, budget)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("best fitness so far")
    axes[0].legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    main()
