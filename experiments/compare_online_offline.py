"""A small online-versus-offline comparison at one birth budget, plotted against births.

    python experiments/compare_online_offline.py [--births N] [--output DIR]

Runs, one after another, with the project's own runners:

* **online**: `experiments/online_demo.yaml` (scheme C of tol-revolve: robots born into one
  world, scored while they live, culled), stopped at N births;
* **the offline baselines** of `experiments/online_baselines/` ((15+15), (15,15), (15+1) and
  the random baseline, random search), each robot evaluated alone for 12 s as tol-revolve's
  ``offline_evolve.py`` did, with as many generations as fit in N births.

Then it draws fitness against births for all of them into ``DIR/fitness_births.png``
(offline: every individual's fitness at its birth, and the best so far; online: every robot's
best fitness at its birth number, and the best fitness among the living over time) and prints
a table: births, final best, mean of the last 15 births, wall time (also in
``DIR/summary.json``). With the defaults (105 births) it takes about 2–3 minutes on 2 cores.

Births mean the same on both sides: offline an evaluated individual (ids count up in birth
order), online a robot inserted into the world (the first 15 included). The fitness is
``online_old_revolve`` on both sides, but it does not measure the same thing: offline it is the
robot's one 12-s evaluation, online the best 12-s window of its whole life.

Each method writes its own experiment folder in DIR; running the command again reuses the
finished ones (and resumes a killed one), so only the table and plot are made again. Other
settings (``--births``, ``--evaluation-time``, ...) need another ``--output``: a stored
experiment refuses to go on with a different configuration.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

HERE = Path(__file__).resolve().parent
ONLINE_FILE = HERE / "online_demo.yaml"
BASELINES = HERE / "online_baselines"
OFFLINE = ("plus_15_15", "comma_15_15", "plus_15_1", "random", "random_search")  # in order
LABELS = {
    "online": "online (scheme C)",
    "plus_15_15": "(15+15)",
    "comma_15_15": "(15,15)",
    "plus_15_1": "(15+1)",
    "random": "random parents & survivors",
    "random_search": "random search",
}
LAST = 15  # the table's "mean of the last births" window: one population's worth


@dataclass
class Curve:
    """One method's results, as plotted and tabulated."""

    method: str
    births: list[int]  # each individual's birth number (1-based)
    fitness: list[float]  # its fitness (offline) or best fitness of its life (online)
    best_x: list[float]  # the best curve: births …
    best_y: list[float]  # … and the best fitness there
    wall: float | None  # seconds this script spent running it (None: not known)

    @property
    def final_best(self) -> float:
        return max(self.fitness, default=math.nan)

    @property
    def last_mean(self) -> float:
        tail = [f for _, f in sorted(zip(self.births, self.fitness, strict=True))[-LAST:]]
        return sum(tail) / len(tail) if tail else math.nan


def offline_generations(births: int, size: int, offspring: int) -> int:
    """The most generations whose births, ``size + (generations − 1)·offspring``, fit in
    ``births`` (at least the initial population's one)."""
    return 1 + max(0, births - size) // offspring


def online_config(args: argparse.Namespace) -> Any:
    """The online demo's experiment, cut to ``args.births`` births."""
    from pyrevolve.experiment.config import parse_experiment

    data = yaml.safe_load(ONLINE_FILE.read_text())
    data.update(name="online", output=str(args.output / "online"), seed=args.seed)
    online = dict(data.get("online") or {})
    online["birth_limit"] = args.births
    online["evaluation_time"] = args.evaluation_time
    online["warmup_time"] = args.warmup_time
    data["online"] = online
    return parse_experiment(data, source=str(ONLINE_FILE))


def offline_config(name: str, args: argparse.Namespace) -> Any:
    """Baseline ``name`` with as many generations as fit in ``args.births`` births."""
    from pyrevolve.experiment.config import parse_experiment

    path = BASELINES / f"{name}.yaml"
    data = yaml.safe_load(path.read_text())
    data.update(name=name, output=str(args.output / name), seed=args.seed)
    population = data["population"]
    size = population["size"]
    if args.births < size:
        raise SystemExit(f"error: --births {args.births} is below the population size {size}")
    population["generations"] = offline_generations(
        args.births, size, population.get("offspring") or size
    )
    data["simulation"]["evaluation_time"] = args.evaluation_time
    data["evaluator"] = {**data.get("evaluator", {}), "type": args.evaluator}
    return parse_experiment(data, source=str(path))


def _reporter(method: str, every: int) -> Callable[[str], None]:
    """Prints the runner's lines prefixed with the method; of its per-generation lines only
    every ``every``-th (the (15+1) run has one per birth)."""

    def report(line: str) -> None:
        if line.startswith("generation "):
            number = line.split(":", 1)[0].removeprefix("generation ")
            if number.isdigit() and int(number) % every:
                return
        print(f"[{method}] {line}", flush=True)

    return report


def run_method(method: str, config: Any, births: int, timings: dict[str, float]) -> None:
    """Run (or resume, or reuse when finished) one method's experiment; record its time.
    ``births``: the online run's birth limit (offline, its generations give the births)."""
    from pyrevolve.experiment.runner import ExperimentRun
    from pyrevolve.online.experiment import OnlineExperimentRun

    if config.online is not None:
        runner_class: Any = OnlineExperimentRun
        every = 1
    else:
        runner_class = ExperimentRun
        p = config.population
        births = p.size + (p.generations - 1) * config.offspring_size
        every = max(1, p.size // config.offspring_size)
    print(f"[{method}] {LABELS[method]}: {births} births", flush=True)
    started = time.perf_counter()
    run = runner_class(config, progress=False, report=_reporter(method, every))
    if run.run():
        timings[method] = time.perf_counter() - started
    print(f"[{method}] done in {time.perf_counter() - started:.1f} s", flush=True)


def offline_curve(method: str, output: Path, wall: float | None) -> Curve:
    """Every individual at its birth (ids are given in birth order); failed or rejected ones
    count as births with fitness 0, as they cost an evaluation."""
    from pyrevolve.experiment.reader import ExperimentReader

    with ExperimentReader(output) as reader:
        individuals = sorted(reader.individuals(), key=lambda i: i.id)
    births = list(range(1, len(individuals) + 1))
    fitness = [i.fitness if i.fitness is not None else 0.0 for i in individuals]
    best, best_y = -math.inf, []
    for value in fitness:
        best = max(best, value)
        best_y.append(best)
    return Curve(method, births, fitness, [float(b) for b in births], best_y, wall)


def online_curve(output: Path, wall: float | None) -> Curve:
    """Every robot at its birth number with the best fitness of its life, and the best
    fitness among the living at every log (`pyrevolve.online.store.fitness_by_log`)."""
    from pyrevolve.experiment.reader import ExperimentReader
    from pyrevolve.experiment.report import open_store
    from pyrevolve.online.store import fitness_by_log

    with ExperimentReader(output) as reader:
        robots = sorted(reader.individuals(), key=lambda i: i.generation)
    store = open_store(output)
    try:
        logs = fitness_by_log(store)
    finally:
        store.engine.dispose()
    births = [r.generation for r in robots]
    fitness = [r.fitness if r.fitness is not None else 0.0 for r in robots]
    best_x = [float(row[2]) for row in logs]
    best_y = [float(row[3]) for row in logs]
    return Curve("online", births, fitness, best_x, best_y, wall)


def plot(curves: Sequence[Curve], path: Path, title: str) -> None:
    """Fitness against births: points per individual, a line for each method's best."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(figsize=(10, 6), dpi=110)
    colours = plt.get_cmap("tab10")
    styles = ("-", "--", "-.", ":", (0, (5, 1, 1, 1)))  # the offline runs share generation 0
    for n, curve in enumerate(curves):
        colour, style = colours(n), styles[n % len(styles)]
        axes.scatter(curve.births, curve.fitness, s=9, alpha=0.35, color=colour, linewidths=0)
        if curve.method == "online":
            label = f"{LABELS[curve.method]}: best living robot (dots: each robot's best)"
            axes.plot(
                curve.best_x, curve.best_y, color=colour, ls=style, lw=1.0, marker=".", ms=2,
                label=label,
            )  # fmt: skip
        else:
            label = f"{LABELS[curve.method]}: best so far (dots: each individual)"
            axes.step(
                curve.best_x, curve.best_y, where="post", color=colour, ls=style, lw=1.8,
                label=label,
            )  # fmt: skip
    axes.set_xlabel("# of births")
    axes.set_ylabel("fitness (online_old_revolve: 5·straight-line speed + path speed, m/s)")
    axes.set_title(title)
    axes.grid(alpha=0.3)
    axes.legend(fontsize=8, loc="upper left")
    figure.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path, format="png")
    plt.close(figure)


def table(curves: Sequence[Curve]) -> str:
    """The summary table, one line per method."""
    head = f"{'method':<28} {'births':>6} {'final best':>10} {'mean last 15':>12} {'wall s':>7}"
    lines = [head, "-" * len(head)]
    for c in curves:
        wall = f"{c.wall:7.1f}" if c.wall is not None else f"{'-':>7}"
        lines.append(
            f"{LABELS[c.method]:<28} {len(c.births):>6} {c.final_best:>10.4f} "
            f"{c.last_mean:>12.4f} {wall}"
        )
    return "\n".join(lines)


def parse_args(argv: Sequence[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--births", type=int, default=105, help="birth budget (default 105)")
    parser.add_argument(
        "--output", type=Path, default=Path("output/compare_online_offline"),
        help="folder for the experiments, the plot and summary.json",
    )  # fmt: skip
    parser.add_argument("--seed", type=int, default=11, help="seed of every run (default 11)")
    parser.add_argument(
        "--evaluation-time", type=float, default=12.0,
        help="seconds of each offline evaluation and of the online speed window (default 12)",
    )  # fmt: skip
    parser.add_argument(
        "--warmup-time", type=float, default=3.0,
        help="online warm-up before a robot's window starts, s (default 3; offline has none)",
    )  # fmt: skip
    parser.add_argument(
        "--evaluator", choices=("process", "serial"), default="process",
        help="offline evaluator (default process: one worker per core)",
    )  # fmt: skip
    parser.add_argument(
        "--methods", nargs="+", choices=("online", *OFFLINE), default=["online", *OFFLINE],
        help="which methods to run (default: all)",
    )  # fmt: skip
    args = parser.parse_args(argv)
    if args.births < 15:
        parser.error(f"--births must be at least the population size 15, got {args.births}")
    if not args.evaluation_time > 0 or args.warmup_time < 0:
        parser.error("--evaluation-time must be positive and --warmup-time not negative")
    return args


def main(argv: Sequence[str] | None = None) -> int:
    args = parse_args(argv)
    args.output.mkdir(parents=True, exist_ok=True)
    timings_file = args.output / "timings.json"
    timings: dict[str, float] = (
        json.loads(timings_file.read_text()) if timings_file.is_file() else {}
    )
    configs = {  # every file is checked before anything runs
        method: online_config(args) if method == "online" else offline_config(method, args)
        for method in args.methods
    }
    started = time.perf_counter()
    for method, config in configs.items():
        run_method(method, config, args.births, timings)
        timings_file.write_text(json.dumps(timings, indent=1))
    curves = [
        online_curve(config.output_dir, timings.get(method))
        if method == "online"
        else offline_curve(method, config.output_dir, timings.get(method))
        for method, config in configs.items()
    ]
    png = args.output / "fitness_births.png"
    plot(
        curves,
        png,
        f"Online vs offline at {args.births} births (seed {args.seed}, "
        f"{args.evaluation_time:g} s evaluations)",
    )
    summary = [
        {
            "method": c.method,
            "label": LABELS[c.method],
            "births": len(c.births),
            "final_best": c.final_best,
            "mean_last_15": c.last_mean,
            "wall_seconds": c.wall,
        }
        for c in curves
    ]
    (args.output / "summary.json").write_text(json.dumps(summary, indent=1))
    print()
    print(table(curves))
    print(f"\nplot: {png}  (all runs: {time.perf_counter() - started:.0f} s)")
    return 0


if __name__ == "__main__":  # the offline runs' worker processes import this file
    sys.exit(main())
