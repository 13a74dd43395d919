"""MAP-Elites against the steady-state EA on the same evaluation budget (issue 25, item 5).

For each seed, in turn, both algorithms evolve direct-tree robots with the same genotype
settings, evaluations and budget (``size + (generations − 1)·offspring`` evaluations). Each
run is then scored the same way: every individual it evaluated is put, generation by
generation, into an archive of the same cells (the MAP-Elites run's own archive settings),
which gives the coverage and QD-score of what the run found, and its best fitness. Prints
each seed's numbers, the medians, and the ratios MAP-Elites / EA of the medians.

    python bench/quality_diversity.py [--seeds 3] [--generations 8] [--size 10]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from _common import machine_note
from pyrevolve.experiment.config import parse_experiment
from pyrevolve.experiment.report import open_store
from pyrevolve.experiment.runner import ExperimentRun
from pyrevolve.quality_diversity.archive import EliteArchive

ROOT = Path(__file__).resolve().parents[1]
ARCHIVE = {"measures": ["limbs", "length_of_limbs"], "bins": [10, 10], "ranges": [[0, 1], [0, 1]]}


def experiment(algorithm: str, seed: int, output: Path, args: argparse.Namespace) -> dict:
    population: dict[str, Any] = {
        "size": args.size,
        "offspring": args.size,
        "generations": args.generations,
        "crossover_probability": 0.5,
    }
    if algorithm == "map_elites":
        population |= {"algorithm": "map_elites", "archive": {**ARCHIVE, "selection": "curiosity"}}
    return {
        "name": f"{algorithm}-{seed}",
        "seed": seed,
        "output": str(output),
        "genotype_config": {
            "min_parts": 4,
            "max_parts": 16,
            "init_n_parts_mu": 9,
            "init_n_parts_sigma": 3,
            "mutation_p_mutate_oscillators": 0.8,
            "mutation_p_duplicate_subtree": 0.2,
        },
        "population": population,
        "simulation": {
            "world": str(ROOT / "worlds" / "plane.world"),
            "model_path": [str(ROOT / "models")],
            "evaluation_time": args.evaluation_time,
            "grace_time": 1.0,
            "fitness": "displacement_velocity",
        },
        "evaluator": {"type": "process", "workers": args.workers, "timeout": 120},
    }


def score(output: Path, seed: int) -> dict[str, float]:
    """Coverage, QD-score and best fitness of everything the run evaluated."""
    from pyrevolve.quality_diversity.settings import parse_archive

    store = open_store(output)
    archive = EliteArchive(parse_archive(ARCHIVE), seed)
    individuals = store.individuals()
    for number in sorted({i.generation for i in individuals}):
        archive.add([i for i in individuals if i.generation == number])
    fitnesses = [i.fitness for i in individuals if i.fitness is not None]
    store.close()
    stats = archive.stats()
    return {
        "evaluations": len(individuals),
        "coverage": stats.coverage,
        "qd_score": stats.qd_score,
        "best": max(fitnesses),
    }


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--generations", type=int, default=8)
    parser.add_argument("--size", type=int, default=10)
    parser.add_argument("--evaluation-time", type=float, default=10.0)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args(argv)
    print(f"machine: {machine_note()}")
    budget = args.size * args.generations
    print(
        f"budget: {budget} evaluations per run ({args.size} + {args.generations - 1} × "
        f"{args.size}), {args.evaluation_time:g} s each; archive {ARCHIVE['measures']} "
        f"{ARCHIVE['bins'][0]}×{ARCHIVE['bins'][1]}"
    )
    results: dict[str, list[dict[str, float]]] = {"map_elites": [], "steady_state": []}
    with tempfile.TemporaryDirectory() as scratch:
        for seed in range(1, args.seeds + 1):
            for algorithm in results:  # interleaved: both algorithms on each seed in turn
                output = Path(scratch) / f"{algorithm}-{seed}"
                started = time.perf_counter()
                runner = ExperimentRun(
                    parse_experiment(experiment(algorithm, seed, output, args)),
                    report=lambda line: None,
                    progress=False,
                )
                runner.run()
                runner.store.close()
                row = score(output, seed)
                results[algorithm].append(row)
                print(
                    f"seed {seed} {algorithm:>12}: coverage {row['coverage']:6.1%}  QD-score "
                    f"{row['qd_score']:.4f}  best {row['best']:.4f}  ({row['evaluations']} "
                    f"evaluated, {time.perf_counter() - started:.0f} s)"
                )
    medians = {
        a: {k: statistics.median(r[k] for r in rows) for k in ("coverage", "qd_score", "best")}
        for a, rows in results.items()
    }
    for algorithm, m in medians.items():
        print(
            f"median {algorithm:>12}: coverage {m['coverage']:6.1%}  QD-score "
            f"{m['qd_score']:.4f}  best {m['best']:.4f}"
        )
    me, ea = medians["map_elites"], medians["steady_state"]
    print(
        "MAP-Elites / EA (medians): "
        + "  ".join(f"{k} {me[k] / ea[k]:.2f}" for k in ("coverage", "qd_score", "best"))
    )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
