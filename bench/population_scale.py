"""A population of 1000: what a generation costs outside the simulation, per individual, at
population 1000 against 100 (target: the same, i.e. a ratio of 1.0: the experiment runner
and the database grow linearly with the population).

Each run is a real `ExperimentRun` (``revolve evolve``'s runner: the population's selection,
crossover and mutation, development, the body check, the store's lookups and commits, the
survivors, the generation's row) with an evaluation that simulates nothing: it reads the
robot's YAML as an evaluator's worker does (`RevolveBot.load_yaml`) and returns a fitness
drawn from a hash of it, with a behaviour as large as a real one. Runs with μ = λ = 1000 and
μ = λ = 100 (ten times the generations: the same number of individuals, so both runs last
about as long and meet the same load) alternate; each round's median per-individual time of
the generations after the first is taken, in CPU time of this process (the serial evaluator
runs everything here, and other jobs on the machine disturb it less than the wall clock),
and the median ratio over the rounds is printed.

    cd bench && python population_scale.py [--rounds 3] [--generations 3]
    python population_scale.py --profile 1000     # where a generation of 1000 spends its time
"""

from __future__ import annotations

import argparse
import cProfile
import hashlib
import itertools
import pstats
import statistics
import tempfile
import time
from pathlib import Path

from _common import StealMeter, machine_note
from pyrevolve.experiment.config import parse_experiment
from pyrevolve.experiment.evaluation import Evaluation, SimulationSettings
from pyrevolve.experiment.runner import ExperimentRun
from pyrevolve.revolve_bot import RevolveBot

ROOT = Path(__file__).resolve().parents[1]


def instant_evaluation(job: str, settings: SimulationSettings) -> Evaluation:
    """No simulation: the robot read from its YAML, a fitness from its hash."""
    robot = RevolveBot()
    robot.load_yaml(job)
    digest = hashlib.sha256(job.encode()).digest()
    fitness = int.from_bytes(digest[:4], "big") / 2**32
    behaviour = {
        "velocity": fitness,
        "displacement": {"x": fitness, "y": 0.0, "z": 0.0, "t": settings.evaluation_time},
        "displacement_velocity": fitness,
        "displacement_velocity_hill": fitness,
        "head_balance": 0.5,
        "contacts": 10.0,
    }
    return Evaluation(fitness, behaviour=behaviour, final_position=(fitness, 0.0, 0.0))


def run(folder: Path, size: int, generations: int) -> list[float]:
    """One experiment of μ = λ = ``size``; the CPU time of each generation (seconds)."""
    config = parse_experiment(
        {
            "name": f"population_{size}",
            "seed": 5,
            "output": str(folder),
            "genotype_config": {"min_parts": 5, "max_parts": 20, "init_n_parts_mu": 10},
            "population": {"size": size, "offspring": size, "generations": generations},
            "simulation": {
                "world": str(ROOT / "worlds" / "plane.world"),
                "model_path": [str(ROOT / "models")],
            },
            "evaluator": {"type": "serial"},
        }
    )
    stamps = [time.process_time()]
    ExperimentRun(
        config,
        report=lambda _: stamps.append(time.process_time()),
        progress=False,
        evaluate_function=instant_evaluation,
    ).run()
    return [b - a for a, b in itertools.pairwise(stamps)]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--generations", type=int, default=3)
    parser.add_argument("--profile", type=int, help="profile one run of this population size")
    args = parser.parse_args()
    if args.profile:
        with tempfile.TemporaryDirectory() as tmp:
            profile = cProfile.Profile()
            profile.runcall(run, Path(tmp) / "run", args.profile, args.generations)
        pstats.Stats(profile).sort_stats("cumulative").print_stats(30)
        return
    print(machine_note())
    sizes = (100, 1000)
    per_individual: dict[int, list[float]] = {size: [] for size in sizes}
    ratios = []
    with StealMeter() as steal, tempfile.TemporaryDirectory() as tmp:
        run(Path(tmp) / "warm", 20, 2)  # imports and caches: not in the first round
        for round_ in range(args.rounds):
            this = {}
            for size in sizes if round_ % 2 == 0 else reversed(sizes):
                generations = args.generations * 1000 // size
                seconds = run(Path(tmp) / f"{round_}-{size}", size, generations)
                this[size] = statistics.median(s / size for s in seconds[1:])
                per_individual[size].append(this[size])
            ratios.append(this[1000] / this[100])
    print(
        f"{args.rounds} interleaved rounds, {args.generations} generations of 1000 and "
        f"{10 * args.generations} of 100 (μ = λ), the "
        f"generations after the first, CPU time per individual:"
    )
    for size in sizes:
        times = ", ".join(f"{1000 * t:.2f}" for t in per_individual[size])
        median = 1000 * statistics.median(per_individual[size])
        print(f"  population {size}: {times} ms (median {median:.2f} ms)")
    rounds = ", ".join(f"{r:.3f}" for r in ratios)
    ratio = statistics.median(ratios)
    print(f"  1000 / 100 per individual: median {ratio:.3f} (rounds {rounds}; target 1.0)")
    print(f"  during the rounds: {steal}")


if __name__ == "__main__":
    main()
