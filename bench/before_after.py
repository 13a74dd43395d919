"""Evaluation time of this checkout against another source tree (an earlier commit), in one run.

    git worktree add /tmp/before COMMIT
    python bench/before_after.py --before /tmp/before/src [--rounds 7]

Each round times the same evaluations (spider, gecko and babyA on plane.world, 20 s each, three
times, after one warm-up evaluation that builds their worlds) once with ``--before`` first on
the import path and once with this checkout's ``src``, each in a fresh process, alternating, so
that the machine's noise falls on both alike. It prints every round and the median of the
after/before ratios; the fitnesses both trees gave are printed too, to see whether they agree.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ROBOTS = ("spider", "gecko", "babyA")

ROUND = """
import json, sys, time
from pathlib import Path
from pyrevolve.experiment.evaluation import SimulationSettings, evaluate
root = Path(sys.argv[1])
settings = SimulationSettings(world=str(root / "worlds/plane.world"),
                              model_path=(str(root / "models"),), evaluation_time=20)
robots = [(root / f"experiments/examples/yaml/{n}.yaml").read_text() for n in sys.argv[2:]]
fitness = [evaluate(r, settings).fitness for r in robots]  # builds and caches their worlds
start = time.perf_counter()
for _ in range(3):
    for r in robots:
        evaluate(r, settings)
print(json.dumps({"seconds": time.perf_counter() - start, "fitness": fitness}))
"""


def one_round(source: Path) -> dict:
    env = {**os.environ, "PYTHONPATH": str(source)}
    result = subprocess.run(
        [sys.executable, "-c", ROUND, str(ROOT), *ROBOTS],
        env=env,
        capture_output=True,
        text=True,
        check=True,
    )
    return json.loads(result.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--before", type=Path, required=True, help="the other tree's src/")
    parser.add_argument("--rounds", type=int, default=7)
    args = parser.parse_args()
    ratios = []
    for k in range(args.rounds):
        before, after = one_round(args.before.resolve()), one_round(ROOT / "src")
        ratios.append(after["seconds"] / before["seconds"])
        print(
            f"round {k + 1}: before {before['seconds']:.3f} s, after {after['seconds']:.3f} s, "
            f"after/before {ratios[-1]:.3f}"
        )
    print(f"fitness before: {before['fitness']}")
    print(f"fitness after:  {after['fitness']}")
    print(f"median after/before over {args.rounds} rounds: {statistics.median(ratios):.3f}")


if __name__ == "__main__":
    main()
