"""Stored results do not depend on which BLAS kernel numpy's OpenBLAS runs, nor on its threads.

OpenBLAS picks its kernel for the processor, or the one ``OPENBLAS_CORETYPE`` names (some
machines set it), and the kernels round sums differently. Each case below runs in fresh
processes under several kernels (unset, and the ones this processor can run), one of them on
one BLAS thread, and compares what they stored:

* an evolution experiment (process evaluator): every stored row is equal to the bit;
* CMA-ES learning: the robot's own weights and the first generation score the same to the bit,
  and the weights each kernel's run learned score, evaluated here, exactly what that run
  recorded. Later generations may differ: cma's eigendecomposition and sampling run on BLAS
  and LAPACK (README, "Versions and reproducibility", says which results can differ).
"""

from __future__ import annotations

import json
import os
import platform
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
import yaml

from pyrevolve.experiment.evaluation import SimulationSettings
from pyrevolve.experiment.learning import evaluate_weights_batch

ROOT = Path(__file__).resolve().parents[2]
SETTINGS = SimulationSettings(
    world=str(ROOT / "worlds" / "plane.world"),
    model_path=(str(ROOT / "models"),),
    evaluation_time=3.0,
)


def kernels() -> list[tuple[str, dict[str, str]]]:
    """(name, the OPENBLAS_* variables to set) for the kernels this processor can run."""
    chosen: list[tuple[str, dict[str, str]]] = [("default", {})]
    machine = platform.machine().lower()
    if machine in ("x86_64", "amd64"):
        try:
            flags = Path("/proc/cpuinfo").read_text().split()
        except OSError:
            flags = []
        if "avx2" in flags and "fma" in flags:
            chosen.append(("Haswell", {"OPENBLAS_CORETYPE": "Haswell"}))
        if "avx" in flags:
            chosen.append(("Sandybridge", {"OPENBLAS_CORETYPE": "Sandybridge"}))
    elif machine in ("aarch64", "arm64"):
        chosen.append(("ARMV8", {"OPENBLAS_CORETYPE": "ARMV8"}))
    name, variables = chosen[-1]
    chosen[-1] = (f"{name}, 1 thread", {**variables, "OPENBLAS_NUM_THREADS": "1"})
    return chosen


def environment(variables: dict[str, str]) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith("OPENBLAS_")}
    return {**env, **variables}


# In each process: which kernel numpy's OpenBLAS runs, then the case, as JSON on stdout.
KERNEL = """
import json, numpy, scipy.linalg, threadpoolctl
print(json.dumps(sorted({i.get("architecture", "?") for i in threadpoolctl.threadpool_info()
                         if i.get("internal_api") == "openblas"})))
"""

EXPERIMENT = """
import sqlite3, sys, json
from pyrevolve.cli import main
assert main(["evolve", sys.argv[1], "--no-report", "-q"]) == 0
db = sqlite3.connect(sys.argv[2])
print(json.dumps({
    "individuals": db.execute(
        "SELECT individual_id, generation, genotype, phenotype, parents, fitness, status,"
        " message, behaviour, morphology FROM individual ORDER BY individual_id").fetchall(),
    "generations": db.execute(
        "SELECT number, members, best, mean, worst, evaluations FROM generation"
        " ORDER BY number").fetchall(),
}))
"""

LEARNING = """
import json, sys
from pyrevolve.experiment.evaluation import SimulationSettings
from pyrevolve.experiment.learning import learn_cpg_weights
settings = SimulationSettings(world=sys.argv[2], model_path=(sys.argv[3],), evaluation_time=3.0)
result = learn_cpg_weights(open(sys.argv[1]).read(), settings, budget=32, popsize=8, seed=3)
print(json.dumps({"initial": result.initial_fitness, "history": result.history,
                  "weights": result.best_weights, "best": result.best_fitness}))
"""


def run_case(script: str, arguments: list[str], variables: dict[str, str]) -> tuple[list, Any]:
    """(the OpenBLAS kernels the process ran, the case's JSON output)."""
    result = subprocess.run(
        [sys.executable, "-c", KERNEL + script, *arguments],
        cwd=ROOT,
        env=environment(variables),
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert result.returncode == 0, result.stderr
    lines = result.stdout.strip().splitlines()
    return json.loads(lines[0]), json.loads(lines[-1]) if script else None


@pytest.fixture(scope="module")
def distinct_kernels() -> list[tuple[str, dict[str, str]]]:
    chosen = kernels()
    seen = {tuple(run_case("", [], variables)[0]) for _, variables in chosen[:2]}
    if len(chosen) < 2 or len(seen) < 2:
        pytest.skip(f"this processor runs one OpenBLAS kernel only ({seen}): nothing to compare")
    return chosen


def test_an_experiment_stores_the_same_results_under_every_blas_kernel(
    tmp_path: Path, distinct_kernels: list[tuple[str, dict[str, str]]]
) -> None:
    stored: dict[str, Any] = {}
    ran: set[tuple[str, ...]] = set()
    for name, variables in distinct_kernels:
        output = tmp_path / name.replace(", ", "-").replace(" ", "-")
        data = {
            "name": "blas",
            "seed": 7,
            "output": str(output),
            "genotype_config": {"min_parts": 5, "max_parts": 12, "init_n_parts_mu": 8},
            "population": {"size": 6, "offspring": 6, "generations": 3},
            "simulation": {
                "world": str(ROOT / "worlds" / "plane.world"),
                "model_path": [str(ROOT / "models")],
                "evaluation_time": 6.0,
                "grace_time": 1.0,
            },
            "evaluator": {"type": "process", "workers": 2, "timeout": 120},
        }
        path = tmp_path / f"{output.name}.yaml"
        path.write_text(yaml.safe_dump(data))
        kernel, stored[name] = run_case(
            EXPERIMENT, [str(path), str(output / "experiment.sqlite")], variables
        )
        ran.add(tuple(kernel))
    assert len(ran) >= 2  # the kernels really differed
    reference = stored["default"]
    assert len(reference["individuals"]) == 6 + 2 * 6  # generation 0, then 2 of offspring
    fitnesses = [row[5] for row in reference["individuals"]]
    assert len(set(fitnesses)) > 9 and all(f is not None for f in fitnesses)  # real gaits
    for name, result in stored.items():
        assert result == reference, f"{name} stored other results than the default kernel"


def test_cma_es_learning_differs_only_in_what_lapack_proposes(
    tmp_path: Path, distinct_kernels: list[tuple[str, dict[str, str]]]
) -> None:
    spider = yaml.safe_load((ROOT / "experiments/examples/yaml/spider.yaml").read_text())
    weights = spider["brain"]["controller"]["weights"]
    spider["brain"]["controller"]["weights"] = [0.5] * len(weights)  # still: a gait to find
    robot = tmp_path / "still.yaml"
    robot.write_text(yaml.safe_dump(spider))
    arguments = [str(robot), str(ROOT / "worlds" / "plane.world"), str(ROOT / "models")]
    runs = {
        name: run_case(LEARNING, arguments, variables)[1] for name, variables in distinct_kernels
    }
    reference = runs["default"]
    assert reference["initial"] < 1e-9 < reference["best"]
    for name, run in runs.items():
        # before CMA's first update every kernel samples and scores the same candidates
        assert run["initial"] == reference["initial"], name
        assert run["history"][0] == reference["history"][0], name
        assert len(run["history"]) == len(reference["history"]) == 4, name
        # whatever a kernel's run learned, its score is the same here, on this kernel
        (again,) = evaluate_weights_batch(robot.read_text(), SETTINGS, [run["weights"]])
        assert again == run["best"], name
