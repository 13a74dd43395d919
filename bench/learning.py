"""CMA-ES and BO learning of spider's CPG weights: how fast a generation's candidates run.

Each round runs, interleaved (the order reversed every other round, after an untimed warm-up
of each), the same CMA-ES (same seed, so the same candidates) with its generations on
``--nthread`` threads ("batch") and one candidate at a time on one thread (`evaluate`'s own
path). It prints the wall and CPU time of each run, the median of the per-round ratios (one
at a time / batch: issue 23's "2 threads ≥ 1.9× one"), the CPU time stolen and the cores other
processes kept busy in each round (and the medians over the quiet rounds, with under a
quarter of a core busy elsewhere), and whether every run learned the same, bit for bit.

With ``--before SRC`` (another source tree's ``src``, e.g. from ``git worktree add``), the
rounds also run that tree's CMA-ES batch and both trees' BO (``--bo-budget`` simulations: the
own weights and the hypercube as one batch, then one UCB step at a time), the other tree in a
process of its own with SRC first on the import path, and print before / after per learner.

    cd bench && python learning.py [--rounds 5] [--before /tmp/before/src]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from _common import OtherLoad, StealMeter, ratio_line
from pyrevolve.experiment.evaluation import SimulationSettings
from pyrevolve.experiment.learning import learn_cpg_weights, learn_cpg_weights_bo

REPO = Path(__file__).resolve().parents[1]


def learn(args: argparse.Namespace, what: str) -> dict[str, Any]:
    """One learning run (``cmaes``, ``cmaes one`` for one candidate at a time, or ``bo``): its
    wall and CPU seconds and what it learned, as JSON gives it back."""
    robot = (REPO / "experiments/examples/yaml/spider.yaml").read_text()
    settings = SimulationSettings(
        world=str(REPO / "worlds/plane.world"),
        model_path=(str(REPO / "models"),),
        evaluation_time=args.seconds,
    )
    wall, cpu = time.perf_counter(), time.process_time()
    if what == "bo":
        result = learn_cpg_weights_bo(
            robot, settings, budget=args.bo_budget, seed=1, nthread=args.nthread
        )
    else:
        result = learn_cpg_weights(
            robot,
            settings,
            budget=args.budget,
            popsize=args.popsize,
            seed=1,
            batch=what == "cmaes",
            nthread=args.nthread,
        )
    run = {
        "wall": time.perf_counter() - wall,
        "cpu": time.process_time() - cpu,
        "evaluations": result.evaluations,
        "learned": [result.history, result.best_weights, result.best_fitness],
    }
    return json.loads(json.dumps(run))  # as the other tree's come back


def serve(args: argparse.Namespace) -> None:
    """The ``--before`` tree's side: each line on stdin names a run; it goes back as JSON."""
    print("ready", flush=True)
    for line in sys.stdin:
        print(json.dumps(learn(args, line.strip())), flush=True)


class OtherTree:
    """`serve` on another source tree, for rounds interleaved with this one's."""

    def __init__(self, source: Path, argv: list[str]):
        self.process = subprocess.Popen(
            [sys.executable, __file__, *argv, "--serve"],
            env={**os.environ, "PYTHONPATH": str(source.resolve())},
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            text=True,
            cwd=Path(__file__).parent,
        )
        assert self.process.stdin is not None and self.process.stdout is not None
        self.stdin, self.stdout = self.process.stdin, self.process.stdout
        if (ready := self.stdout.readline().strip()) != "ready":
            raise RuntimeError(f"the --before tree did not start ({ready!r})")

    def learn(self, what: str) -> dict[str, Any]:
        self.stdin.write(what + "\n")
        self.stdin.flush()
        return json.loads(self.stdout.readline())

    def close(self) -> None:
        self.stdin.close()
        self.process.wait(timeout=60)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--budget", type=int, default=64)
    parser.add_argument("--popsize", type=int, default=8)
    parser.add_argument("--bo-budget", type=int, default=20)
    parser.add_argument("--seconds", type=float, default=30.0, help="evaluation time")
    parser.add_argument("--nthread", type=int, default=2)
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--before", type=Path, help="another source tree (its src/) to time too")
    parser.add_argument("--serve", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.serve:
        serve(args)
        return
    print(f"machine: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f} at start")
    bo = f", BO budget {args.bo_budget}" if args.before else ""
    print(
        f"spider, CMA-ES budget {args.budget}, popsize {args.popsize} (+1 for the initial "
        f"weights){bo}, {args.seconds:g} s evaluations, batches on {args.nthread} threads"
    )
    runs: dict[str, Callable[[], dict[str, Any]]] = {
        "cmaes batch": lambda: learn(args, "cmaes"),
        "cmaes one at a time": lambda: learn(args, "cmaes one"),
    }
    other = None
    if args.before:
        options = ("budget", "popsize", "bo_budget", "seconds", "nthread")
        argv = [f"--{k.replace('_', '-')}={getattr(args, k)}" for k in options]
        other = OtherTree(args.before, argv)
        runs["cmaes batch, before"] = lambda: other.learn("cmaes")
        runs["bo"] = lambda: learn(args, "bo")
        runs["bo, before"] = lambda: other.learn("bo")
    try:
        measured: dict[str, list[dict[str, Any]]] = {name: [] for name in runs}
        others: list[float] = []
        for run in runs.values():  # warm-up, untimed: this VM's first busy seconds run slower
            run()
        with StealMeter() as steal:
            for index in range(args.rounds):
                order = list(runs.items())[:: -1 if index % 2 else 1]
                with OtherLoad() as load:
                    for name, run in order:
                        measured[name].append(result := run())
                        print(
                            f"  {name}: {result['wall']:.2f} s wall, {result['cpu']:.2f} s CPU, "
                            f"{result['evaluations']} simulations"
                        )
                others.append(load.cores)
    finally:
        if other is not None:
            other.close()
    walls = {name: [r["wall"] for r in results] for name, results in measured.items()}
    print(f"  during the runs: {steal}")
    print(
        "  cores kept busy by other processes, per round: " + ", ".join(f"{c:.2f}" for c in others)
    )
    label = f"cmaes, one at a time / batch on {args.nthread} threads (wall; target ≥ 1.9 on 2)"
    print(ratio_line(label, walls["cmaes one at a time"], walls["cmaes batch"], others))
    if args.before:
        for learner in ("cmaes batch", "bo"):
            before, after = walls[f"{learner}, before"], walls[learner]
            print(ratio_line(f"{learner}, before / after (wall)", before, after, others))
    for learner in ("cmaes", "bo"):
        learned = [
            r["learned"] for name, rs in measured.items() if name.startswith(learner) for r in rs
        ]
        if learned:
            same = all(x == learned[0] for x in learned)
            print(f"{learner}: every run learned the same, bit for bit (history, weights): {same}")


if __name__ == "__main__":
    main()
