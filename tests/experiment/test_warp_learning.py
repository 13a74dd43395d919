"""Learning on MuJoCo Warp (``learning: {device: warp}``): its fitness agrees with the CPU path
within a tolerance and ranks the candidates the same, CMA-ES and BO run on it, an experiment
learns with it end to end, and without the ``[warp]`` extra it is a clear error.

The tests marked ``warp`` need the extra and compile MuJoCo Warp's kernels (about two minutes on
two cores the first time, then read from Warp's kernel cache, ``WARP_CACHE_PATH``); the
default run deselects them (pyproject's addopts), ``pytest -m warp`` runs them (.ci/run does).
Without a GPU they run on Warp's CPU device.

The tolerance. Warp steps in float32 with its own collision and solver code, CPU MuJoCo in
float64. Stepped side by side (the spider, same controls) the two states agree to float32
accuracy (1e-7 to 3e-5 m) until a discrete event that float32 decides the other way: a box
corner at |dist| < 1e-7 m of the ground is a contact in one and not in the other, or a servo
torque lands on either side of its clamp. From that step the trajectories part by ~1e-3 m, and
a gait may stall in one for a few tenths of a second where it walks on in the other: the
physics' own sensitivity, which the CPU path shows too (moving its start state by 1e-5 m
changes its 30 s fitness by up to 8.5 % of the generation's best, 4 perturbations of these 8
candidates). Per-candidate agreement is therefore statistical, and a ranking is defined only
between candidates further apart than that. Measured on 30 s evaluations, 6 generations of 8
(seeds 7, 8, 9; the compiled model with and without the solver's warm start): |difference| at
most 7.0 % of the generation's best (median 1-4 %), rank correlation >= 0.95, the same best
candidate every time, and candidates swapped only when their CPU fitnesses were within 7.9 %
of the best of each other. The test allows 15 % of the best per candidate, and asks for the
same best candidate, the same order of every two candidates more than that apart, and a rank
correlation of at least 0.9. The port itself (tick and sample times, servo rule, CPG, pose and
contact sampling) is checked exactly where no event has parted the states yet: the first two
pose samples (0.2 and 0.4 s, the landing's 52 contacts included).
"""

from __future__ import annotations

import importlib.util
import itertools
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import yaml

from pyrevolve.evolution.robot_manager import RobotManager
from pyrevolve.experiment.config import ExperimentError, parse_experiment
from pyrevolve.experiment.evaluation import SimulationSettings, evaluate, score
from pyrevolve.experiment.learning import (
    LearningSettings,
    _Setup,
    evaluate_weights_batch,
    learn_cpg_weights,
    learn_cpg_weights_bo,
)

REPO = Path(__file__).resolve().parents[2]
SPIDER = (REPO / "experiments/examples/yaml/spider.yaml").read_text()
SETTINGS = SimulationSettings(
    world=str(REPO / "worlds/plane.world"), model_path=(str(REPO / "models"),), evaluation_time=2
)
TOLERANCE = 0.15  # of the generation's best fitness: see the module's docstring


def _weights(n: int) -> list[list[float]]:
    count = len(yaml.safe_load(SPIDER)["brain"]["controller"]["weights"])
    return np.random.default_rng(7).uniform(0.0, 1.0, (n, count)).tolist()


def _experiment(tmp: Path, device: str = "warp") -> dict:
    return {
        "name": "warp",
        "seed": 11,
        "output": str(tmp),
        "genotype_config": {"min_parts": 4, "max_parts": 6, "init_n_parts_mu": 5},
        "population": {"size": 2, "offspring": 2, "generations": 1},
        "simulation": {
            "world": str(REPO / "worlds" / "plane.world"),
            "model_path": [str(REPO / "models")],
            "evaluation_time": 1.0,
        },
        "evaluator": {"type": "serial"},
        "learning": {"type": "cmaes", "budget": 4, "popsize": 2, "device": device},
    }


# --- without the extra: validation and errors (the default run) ---------------------------------
def test_device_is_validated() -> None:
    assert LearningSettings().device == "cpu"
    data = _experiment(Path("unused"), device="gpu")
    with pytest.raises(ExperimentError, match=r"learning.device: unknown 'gpu' \(cpu, warp\)"):
        parse_experiment(data)
    with pytest.raises(ValueError, match="learning device 'gpu'"):
        evaluate_weights_batch(SPIDER, SETTINGS, _weights(1), device="gpu")


def test_the_device_defines_a_run_and_cpu_is_what_older_runs_stored(tmp_path: Path) -> None:
    cpu = parse_experiment(_experiment(tmp_path, device="cpu")).to_dict()
    assert "device" not in cpu["learning"]  # a run stored before `device` existed resumes
    data = _experiment(tmp_path, device="warp")
    if importlib.util.find_spec("mujoco_warp") is not None:  # else validation refuses it
        assert parse_experiment(data).to_dict()["learning"]["device"] == "warp"


def test_without_the_extra_warp_is_a_clear_error(monkeypatch: pytest.MonkeyPatch) -> None:
    from pyrevolve.experiment.warp_batch import WarpUnavailable

    for name in ("mujoco_warp", "warp"):
        monkeypatch.setitem(sys.modules, name, None)  # import fails as if not installed
    with pytest.raises(ExperimentError, match=r"pip install -e '\.\[warp\]'"):
        parse_experiment(_experiment(Path("unused")))
    with pytest.raises(WarpUnavailable, match=r"needs the optional MuJoCo Warp.*\[warp\]"):
        learn_cpg_weights(SPIDER, SETTINGS, budget=4, popsize=2, device="warp")
    # the CPU path needs nothing of it
    assert parse_experiment(_experiment(Path("unused"), device="cpu")).learning.device == "cpu"
    assert evaluate_weights_batch(SPIDER, SETTINGS, _weights(1))[0] is not None


def test_nothing_imports_warp_unless_a_warp_batch_runs() -> None:
    code = (
        "import sys\n"
        "import pyrevolve.experiment.runner, pyrevolve.experiment.learning\n"
        "import pyrevolve.experiment.warp_batch\n"
        "loaded = [m for m in ('warp', 'mujoco_warp') if m in sys.modules]\n"
        "assert not loaded, loaded\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True, timeout=120)


# --- with the extra (pytest -m warp) -------------------------------------------------------------
@pytest.fixture(scope="module")
def setup() -> _Setup:
    pytest.importorskip("mujoco_warp", reason="needs the [warp] extra")
    return _Setup(SPIDER, SETTINGS)


def _managers(setup: _Setup, runner, weight_sets: list[list[float]]) -> list[RobotManager]:
    brains = [setup.cpg(w) for w in weight_sets]
    managers = [
        RobotManager(setup.settings, setup.robot, setup.start_position, setup.start_time)
        for _ in weight_sets
    ]
    assert not runner(brains, managers).any()  # none diverged
    return managers


def _cpu_managers(
    setup: _Setup, weight_sets: list[list[float]], monkeypatch: pytest.MonkeyPatch
) -> list[RobotManager]:
    """The robot manager of each weight set's evaluation on the CPU path (`evaluate_robot`'s
    fork of the body world, as a learner evaluates a candidate)."""
    from pyrevolve.experiment import evaluation

    made: list[RobotManager] = []

    class Recorded(RobotManager):
        def __init__(self, *args: object, **kwargs: object) -> None:
            super().__init__(*args, **kwargs)  # type: ignore[arg-type]
            made.append(self)

    with monkeypatch.context() as patch:
        patch.setattr(evaluation, "RobotManager", Recorded)
        managers = []
        for weights in weight_sets:
            assert setup.evaluate_one(weights) is not None  # none diverged
            managers.append(made[-1])
    return managers


@pytest.mark.warp
@pytest.mark.filterwarnings("ignore::pyrevolve.experiment.warp_batch.WarpDeviceWarning")
def test_warp_agrees_with_the_cpu_path_and_ranks_the_same(
    setup: _Setup, monkeypatch: pytest.MonkeyPatch
) -> None:
    from pyrevolve.experiment.warp_batch import run_group

    settings = replace(SETTINGS, evaluation_time=30.0)  # an experiment's evaluation
    long = _Setup(SPIDER, settings)
    weight_sets = _weights(8)
    on_cpu = _cpu_managers(long, weight_sets, monkeypatch)
    on_warp = _managers(long, lambda b, m: run_group(long, b, m), weight_sets)
    for cpu_manager, warp_manager in zip(on_cpu, on_warp, strict=True):
        assert list(warp_manager._times) == list(cpu_manager._times)  # the same sample times
        # before any event parts the states: the same poses and contact counts
        assert list(warp_manager._contacts)[:2] == list(cpu_manager._contacts)[:2]
        for a, b in list(zip(cpu_manager._positions, warp_manager._positions, strict=True))[:2]:
            assert (a - b).norm() < 1e-5
    cpu = np.array([score(m, long.robot, settings) for m in on_cpu])
    warp = np.array([score(m, long.robot, settings) for m in on_warp])
    assert cpu.tolist() == evaluate_weights_batch(SPIDER, settings, weight_sets)
    best = np.abs(cpu).max()
    # measured (seed 7): at most 7.0 % of the best (4.1 % without the solver's warm start)
    assert (np.abs(warp - cpu) <= TOLERANCE * best).all(), (cpu, warp)
    assert np.argmax(warp) == np.argmax(cpu)
    for i, j in itertools.permutations(range(len(cpu)), 2):
        if cpu[i] - cpu[j] > TOLERANCE * best:  # told apart by more than the tolerance
            assert warp[i] > warp[j], (i, j, cpu, warp)
    ranks = np.corrcoef(np.argsort(np.argsort(cpu)), np.argsort(np.argsort(warp)))[0, 1]
    assert ranks >= 0.9, (cpu, warp)  # measured 0.952 (0.976)


@pytest.mark.warp
def test_without_a_gpu_warp_says_it_runs_on_its_cpu_device(
    setup: _Setup, monkeypatch: pytest.MonkeyPatch
) -> None:
    import warp as wp

    from pyrevolve.experiment import warp_batch

    monkeypatch.setattr(warp_batch, "_device", None)
    monkeypatch.delenv(warp_batch.DEVICE_ENV, raising=False)
    monkeypatch.setattr(wp, "is_cuda_available", lambda: False)
    with pytest.warns(warp_batch.WarpDeviceWarning, match="runs on its CPU device"):
        assert warp_batch.warp_device() == "cpu"
    monkeypatch.setattr(warp_batch, "_device", None)
    monkeypatch.setenv(warp_batch.DEVICE_ENV, "cuda:7")
    with pytest.raises(warp_batch.WarpUnavailable, match="REVOLVE_WARP_DEVICE='cuda:7'"):
        warp_batch.warp_device()


@pytest.mark.warp
@pytest.mark.filterwarnings("ignore::pyrevolve.experiment.warp_batch.WarpDeviceWarning")
def test_cmaes_and_bo_learn_on_warp(setup: _Setup) -> None:
    # a generation is reproducible, and a candidate's fitness does not depend on its batch
    weight_sets = _weights(3)
    generation = evaluate_weights_batch(SPIDER, SETTINGS, weight_sets, device="warp")
    assert evaluate_weights_batch(SPIDER, SETTINGS, weight_sets, device="warp") == generation
    assert evaluate_weights_batch(SPIDER, SETTINGS, weight_sets[1:2], device="warp") == [
        generation[1]
    ]
    cmaes = learn_cpg_weights(SPIDER, SETTINGS, budget=8, popsize=4, seed=3, device="warp")
    assert cmaes.evaluations == 9 and len(cmaes.history) == 2
    assert cmaes.best_fitness is not None and cmaes.best_fitness >= cmaes.initial_fitness
    (check,) = evaluate_weights_batch(SPIDER, SETTINGS, [cmaes.best_weights], device="warp")
    assert check == cmaes.best_fitness
    cpu_initial = evaluate(SPIDER, SETTINGS).fitness
    assert abs(cmaes.initial_fitness - cpu_initial) <= TOLERANCE * cpu_initial
    # BO: the own weights and 2 samples as one batch, then 2 UCB steps (batches of one)
    bo = learn_cpg_weights_bo(SPIDER, SETTINGS, budget=5, init_samples=2, seed=4, device="warp")
    assert bo.evaluations == 5 and len(bo.history) == 3
    assert bo.initial_fitness == cmaes.initial_fitness
    (check,) = evaluate_weights_batch(SPIDER, SETTINGS, [bo.best_weights], device="warp")
    assert check == bo.best_fitness


@pytest.mark.warp
@pytest.mark.filterwarnings("ignore::pyrevolve.experiment.warp_batch.WarpDeviceWarning")
def test_an_experiment_learns_on_warp_end_to_end(setup: _Setup, tmp_path: Path) -> None:
    from pyrevolve.experiment.report import open_store
    from pyrevolve.experiment.runner import ExperimentRun

    config = parse_experiment(_experiment(tmp_path))
    assert config.learning.device == "warp"
    ExperimentRun(config, report=lambda line: None, progress=False).run()
    store = open_store(tmp_path)
    individuals = store.individuals()
    store.close()
    learned = [i for i in individuals if "learned over" in i.message]
    assert learned, [(i.status, i.message) for i in individuals]
    for individual in learned:
        # the recorded fitness is `evaluate`'s (CPU) of the weights Warp learned
        assert individual.phenotype is not None
        assert evaluate(individual.phenotype, config.simulation).fitness == individual.fitness
