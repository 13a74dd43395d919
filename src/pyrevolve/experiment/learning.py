"""CMA-ES and Bayesian-optimisation "infancy" learning of a robot's CPG weights (the infancy
of Revolve's triangle of life: a body's brain learns before its fitness counts).

Every candidate of a generation (CMA-ES's, BO's hypercube, each UCB step) runs on the path
of every evaluation: `evaluate_robot` forks the body's compiled world (built once, shared by
all candidates) with the candidate's weights in the controller, whose planned CPG ticks step
compiled (`simulation.compiled_ticks`) with the GIL released between pose samples; a
generation's candidates run on ``nthread`` threads at once. So the fitness is `evaluate`'s
for the same weights by construction, and learning is as fast as evaluations are.

With ``device="warp"`` (``learning: {device: warp}``) a generation runs instead as one
MuJoCo Warp batch of N worlds (`warp_batch`, imported only then): the same loop, ticks and
pose samples, the CPGs and servo rule as device kernels, the same `RobotManager`s and `score`.
Warp simulates in float32, so its fitness agrees with this path within a tolerance, not
bitwise. The learned weights are evaluated by `evaluate` on the CPU either way.
"""

from __future__ import annotations

import math
import os
import threading
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from ..evolution.robot_manager import RobotManager
from ..numerics import OwnGlobalRandom, one_blas_thread
from ..revolve_bot.brain.base import RV
from ..revolve_bot.brain.cpg import BrainCPG
from ..revolve_bot.controllers.brains import CPGBrain, stable_seed
from ..revolve_bot.controllers.robot_controller import RobotController
from ..revolve_bot.modules import RobotError
from .evaluation import (
    ROBOT_MODEL,
    Evaluation,
    SimulationSettings,
    _body_world,
    _stable_seed,
    evaluate,
    evaluate_robot,
    score,
)

if TYPE_CHECKING:
    from ..revolve_bot import RevolveBot
    from ..simulation.compiler import CompiledModel
    from ..simulation.world import World

__all__ = [
    "LearningResult",
    "evaluate_weights_batch",
    "learn_cpg_weights",
    "learn_cpg_weights_bo",
]

DEVICES = ("cpu", "warp")  # where a learning generation runs


@dataclass
class LearningResult:
    """What `learn_cpg_weights` found."""

    best_weights: list[float]
    best_fitness: float | None  # None: every evaluation failed
    evaluations: int  # simulations run, the initial weights included
    history: list[float | None] = field(default_factory=list)  # best so far, per generation
    seconds: float = 0.0  # wall-clock time
    initial_fitness: float | None = None


def _loaded(robot_yaml: str) -> RevolveBot:
    from ..revolve_bot import RevolveBot

    robot = RevolveBot()
    robot.load_yaml(robot_yaml)
    return robot


def callback_due(callback: list, due: float) -> bool:
    """Whether ``callback`` ([period, next time, kind]) fires at the step that ends at
    ``due``, moving its next time on as `World.add_callback`'s schedule does."""
    period, next_time = callback[0], callback[1]
    if next_time > due:
        return False
    callback[1] = next_time + period * max(1, math.floor((due - next_time) / period) + 1)
    return True


class _Setup:
    """A robot with a CPG brain and its body's compiled world (the one `evaluate` forks),
    ready to evaluate weight sets."""

    def __init__(self, robot_yaml: str, settings: SimulationSettings, device: str = "cpu"):
        from ..revolve_bot import RevolveBot

        if device not in DEVICES:
            raise ValueError(f"learning device {device!r}: one of {', '.join(DEVICES)}")
        if settings.scene is not None:  # its batches step this robot's controller alone
            raise ValueError(
                "CPG weight learning evaluates a robot alone: settings.scene must be None"
            )
        self.settings = settings
        self.device = device
        robot = RevolveBot()
        robot.load_yaml(robot_yaml)
        brain = robot.brain
        if not isinstance(brain, BrainCPG):
            kind = getattr(brain, "TYPE", None) if brain is not None else "none"
            raise RobotError(
                f"robot '{robot.id}' has brain type {kind!r}: CPG weight learning needs a "
                f"'cpg' brain"
            )
        if not brain.weights:
            raise RobotError(f"robot '{robot.id}': its CPG has no weights (no hinges) to learn")
        self.robot: RevolveBot = robot
        self.robot_yaml = robot_yaml
        self._robots: list[RevolveBot] = [robot]  # one per thread of `evaluate_batch`
        self.brain: BrainCPG = brain
        self.initial_weights = [float(w) for w in brain.weights]
        body = _body_world(robot, settings)
        self.rejected = body.world is None
        if body.world is None:
            return
        robot.simulation_boundaries = body.analysis.bounding_box
        self.world: World = body.world  # never stepped: batches start from its state
        self.name = ROBOT_MODEL
        self.record: CompiledModel = self.world.record(self.name)
        # the body world starts its plugins and makes its data when first asked: one thread
        # at a time (learners of one body on a thread evaluator), as its forks are made
        with body.forking:
            plugins = self.world.plugins(self.name)
            self.start_position = self.world.model_pose(self.name).position
            self.start_time = self.world.time
        controllers = [p for p in plugins if isinstance(p, RobotController)]
        if len(controllers) != 1:
            raise RobotError(f"robot '{robot.id}': no robot controller in its model")
        self.controller = controllers[0]  # its motors and joint ranges: the body's
        self.coordinates = self._coordinates()

    def _coordinates(self) -> list[tuple[int, int]]:
        from ..simulation.plugins import plugin_class

        for _scope, plugin in self.record.plugins:
            if plugin_class(plugin.filename) is RobotController:
                config = plugin.element.find(f"{RV}robot_config")
                coordinates = []
                for el in config.iter(f"{RV}servomotor"):
                    values = (el.get("coordinates") or "0;0").split(";")
                    coordinates.append((int(float(values[0])), int(float(values[1]))))
                return coordinates
        raise RobotError(f"robot '{self.robot.id}': no robot controller plugin")

    def cpg(self, weights: Sequence[float]) -> CPGBrain:
        """The runtime CPG the controller would build for these weights."""
        self.brain.weights = [float(w) for w in weights]
        element = self.brain.controller_element(self.robot)
        return CPGBrain.from_element(element, self.coordinates, seed=stable_seed(self.name))

    def duration(self) -> float:
        return self.settings.grace_time + self.settings.evaluation_time

    # --- one at a time: `evaluate`'s own path (a fork of the world, its RobotController) -------
    def evaluate_one(self, weights: Sequence[float]) -> float | None:
        self.brain.weights = [float(w) for w in weights]
        return evaluate_robot(self.robot, self.settings, measures=False).fitness

    # --- all together: the same forks, on threads ---------------------------------------------
    def evaluate_batch(
        self, weight_sets: Sequence[Sequence[float]], nthread: int | None = None
    ) -> list[float | None]:
        """Every weight set's fitness: each candidate is `evaluate_robot`'s fork of the body
        world, as `evaluate_one` runs it (its controller's planned ticks stepped compiled, the
        GIL released between pose samples), on ``nthread`` threads that take the next
        candidate as they finish one, each with a copy of the robot of its own."""
        n = len(weight_sets)
        if n == 0:
            return []
        if self.rejected:
            return [None] * n
        if self.device == "warp":  # one MuJoCo Warp batch of all candidates
            from .warp_batch import run_group

            brains = [self.cpg(w) for w in weight_sets]
            managers = [
                RobotManager(self.settings, self.robot, self.start_position, self.start_time)
                for _ in range(n)
            ]
            diverged = run_group(self, brains, managers)
            return [
                None if diverged[i] else score(managers[i], self.robot, self.settings)
                for i in range(n)
            ]
        threads = max(1, min(n, nthread if nthread is not None else os.cpu_count() or 1))
        while len(self._robots) < threads:
            self._robots.append(_loaded(self.robot_yaml))
        values: list[float | None] = [None] * n
        pending = list(range(n))[::-1]  # a stack: pop() gives the lowest index
        errors: list[BaseException] = []

        def run(robot: RevolveBot) -> None:
            while pending and not errors:
                try:
                    index = pending.pop()
                except IndexError:  # another thread took the last one
                    return
                try:
                    robot.brain.weights = [float(w) for w in weight_sets[index]]
                    values[index] = evaluate_robot(robot, self.settings, measures=False).fitness
                except BaseException as exc:  # re-raised in the calling thread
                    errors.append(exc)

        workers = [
            threading.Thread(target=run, args=(robot,), daemon=True)
            for robot in self._robots[1:threads]
        ]
        for worker in workers:
            worker.start()
        run(self._robots[0])
        for worker in workers:
            worker.join()
        if errors:
            raise errors[0]
        return values

    def evaluate(
        self, weight_sets: Sequence[Sequence[float]], *, batch: bool, nthread: int | None
    ) -> list[float | None]:
        if not batch and self.device != "cpu":
            raise ValueError(f"batch=False runs World forks on the CPU, not on {self.device!r}")
        try:
            if batch:
                return self.evaluate_batch(weight_sets, nthread)
            return [self.evaluate_one(w) for w in weight_sets]
        finally:
            self.brain.weights = list(self.initial_weights)


def evaluate_weights_batch(
    robot_yaml: str,
    settings: SimulationSettings,
    weight_sets: Sequence[Sequence[float]],
    *,
    batch: bool = True,
    nthread: int | None = None,
    device: str = "cpu",
) -> list[float | None]:
    """Fitness of the robot with each CPG weight set (None: rejected or unstable).

    Each is a `World` fork of the body world; ``batch=True`` runs them on ``nthread``
    threads, ``batch=False`` one after the other on this one. Both give what `evaluate` gives
    for the robot with those weights. ``device="warp"``: one
    MuJoCo Warp batch, which agrees with them within a tolerance.
    """
    setup = _Setup(robot_yaml, settings, device)
    return setup.evaluate([list(map(float, w)) for w in weight_sets], batch=batch, nthread=nthread)


def learn_cpg_weights(
    robot_yaml: str,
    settings: SimulationSettings,
    *,
    budget: int = 100,
    sigma: float = 0.5,
    popsize: int | None = None,
    seed: int = 0,
    batch: bool = True,
    nthread: int | None = None,
    device: str = "cpu",
) -> LearningResult:
    """CMA-ES on the robot's CPG weights (bounds [0, 1]), maximising ``settings.fitness``.

    ``budget`` is CMA's evaluation budget (whole generations: the last may pass it). The initial
    weights are evaluated too, in the first generation's batch, so the best never falls
    below them. With ``batch`` a generation's candidates (a World fork each) run on ``nthread``
    threads; otherwise one after the other; with ``device="warp"`` as one MuJoCo Warp batch.
    """
    import cma

    start = time.perf_counter()
    setup = _Setup(robot_yaml, settings, device)
    x0 = list(setup.initial_weights)
    initial: float | None
    if len(x0) < 2:  # Revolve skips learning for a single weight (CMA needs 2 dimensions)
        (initial,) = setup.evaluate([x0], batch=batch, nthread=nthread)
        return LearningResult(
            x0, initial, 1, [initial], time.perf_counter() - start, initial_fitness=initial
        )
    options: dict[str, object] = {
        "bounds": [0.0, 1.0],
        "maxfevals": budget,
        "seed": seed % (2**31 - 2) + 1,  # cma reads 0 as "seed from the clock"
        "verbose": -9,
    }
    if popsize is not None:
        options["popsize"] = popsize
    own = OwnGlobalRandom()  # cma seeds and draws from np.random: its own state per learner
    with own.turn(), one_blas_thread():
        es = cma.CMAEvolutionStrategy(x0, sigma, options)
    best_weights, best_fitness = x0, None
    initial = None
    evaluations = 0
    history: list[float | None] = []
    first = True
    while True:
        with own.turn():
            if es.stop() or es.countevals >= budget:
                break
        with own.turn(), one_blas_thread():
            candidates = es.ask()
        weight_sets = [np.clip(np.asarray(c, dtype=float), 0.0, 1.0).tolist() for c in candidates]
        if first:
            weight_sets.append(x0)
        values = setup.evaluate(weight_sets, batch=batch, nthread=nthread)
        evaluations += len(values)
        if first:
            initial = values.pop()
            weight_sets.pop()
            if initial is not None:
                best_fitness = initial
            first = False
        for weights, value in zip(weight_sets, values, strict=True):
            if value is not None and (best_fitness is None or value > best_fitness):
                best_weights, best_fitness = weights, value
        finite = [v for v in values if v is not None]
        worst = min(finite) - 1.0 if finite else 0.0  # failures rank below every success
        with own.turn(), one_blas_thread():
            es.tell(candidates, [-(v if v is not None else worst) for v in values])
        history.append(best_fitness)
    return LearningResult(
        [float(w) for w in best_weights],
        best_fitness,
        evaluations,
        history,
        time.perf_counter() - start,
        initial_fitness=initial,
    )


def learn_cpg_weights_bo(
    robot_yaml: str,
    settings: SimulationSettings,
    *,
    budget: int = 50,
    init_samples: int | None = None,
    seed: int = 0,
    batch: bool = True,
    nthread: int | None = None,
    device: str = "cpu",
) -> LearningResult:
    """Bayesian optimisation of the robot's CPG weights (`BayesianOptimizer` with the kernel
    and UCB settings of Revolve's bo-cpg experiments), maximising ``settings.fitness``.

    ``budget`` counts every simulation, the robot's own weights included. The initial
    samples (``init_samples``, default a fifth of the budget) and the own weights run as one
    batch; the UCB steps then run one at a time, each depending on all before it. A failed
    simulation is told to the GP as the worst value seen, so it is not proposed again.
    With ``device="warp"`` the batch, and each step (a batch of one), run on MuJoCo Warp.
    """
    from ..revolve_bot.brain.bo_cpg import BO_DEFAULTS
    from ..revolve_bot.controllers.bayes_opt import BayesianOptimizer

    start = time.perf_counter()
    setup = _Setup(robot_yaml, settings, device)
    x0 = list(setup.initial_weights)
    n_init = max(1, min(budget - 1, init_samples if init_samples else budget // 5))
    optimizer = BayesianOptimizer(
        len(x0),
        n_init_samples=n_init,
        noise=BO_DEFAULTS["kernel_noise"],
        sigma_sq=BO_DEFAULTS["kernel_sigma_sq"],
        length=BO_DEFAULTS["kernel_l"],
        alpha=BO_DEFAULTS["acqui_ucb_alpha"],
        seed=seed,
    )
    first = [x0, *optimizer.ask_initial().tolist()][:budget]
    values = setup.evaluate(first, batch=batch, nthread=nthread)
    initial = values[0]
    tried: list[tuple[list[float], float | None]] = list(zip(first, values, strict=True))
    history: list[float | None] = []

    def best() -> tuple[list[float], float | None]:
        scored = [(w, v) for w, v in tried if v is not None]
        return max(scored, key=lambda item: item[1]) if scored else (x0, None)  # type: ignore[arg-type,return-value]

    def tell(weights: list[float], value: float | None) -> None:
        finite = [v for _w, v in tried if v is not None]
        optimizer.tell(weights, value if value is not None else min(finite, default=0.0))

    for weights, value in tried:
        tell(weights, value)
    history.append(best()[1])
    while len(tried) < budget:
        weights = optimizer.ask().tolist()
        (value,) = setup.evaluate([weights], batch=batch, nthread=nthread)
        tried.append((weights, value))
        tell(weights, value)
        history.append(best()[1])
    best_weights, best_fitness = best()
    return LearningResult(
        [float(w) for w in best_weights],
        best_fitness,
        len(tried),
        history,
        time.perf_counter() - start,
        initial_fitness=initial,
    )


@dataclass(frozen=True)
class LearningSettings:
    """Per-individual learning before its fitness is recorded (Revolve's "infancy")."""

    type: str = "none"  # none | cmaes | bo
    budget: int = 50  # evaluations per individual
    sigma: float = 0.5  # cmaes: initial step size
    popsize: int | None = None  # cmaes
    init_samples: int | None = None  # bo: Latin-hypercube samples (default budget // 5)
    nthread: int | None = 1  # threads of one batch (the evaluator already runs one per core)
    device: str = "cpu"  # cpu | warp: a generation as one MuJoCo Warp batch (the [warp] extra)


def learn_and_evaluate(
    robot_yaml: str, settings: SimulationSettings, learning: LearningSettings
) -> Evaluation:
    """CMA-ES or BO on the robot's CPG weights, then the evaluation of the best weights; the
    robot with the learned weights is returned in ``Evaluation.phenotype`` (the genotype is not
    changed: what is inherited is the body and the original weights). The learned weights'
    fitness is `evaluate`'s, on the CPU, whichever ``learning.device`` learned them."""
    from ..revolve_bot import RevolveBot
    from ..revolve_bot.brain import BrainCPG

    robot = RevolveBot()
    robot.load_yaml(robot_yaml)
    if (
        learning.type == "none"
        or not isinstance(robot.brain, BrainCPG)
        or len(robot.brain.weights) < 2
    ):
        return evaluate(robot_yaml, settings)
    seed = _stable_seed(settings.seed, "learning", str(robot.id))
    if learning.type == "bo":
        result = learn_cpg_weights_bo(
            robot_yaml,
            settings,
            budget=learning.budget,
            init_samples=learning.init_samples,
            seed=seed,
            nthread=learning.nthread,
            device=learning.device,
        )
    else:
        result = learn_cpg_weights(
            robot_yaml,
            settings,
            budget=learning.budget,
            sigma=learning.sigma,
            popsize=learning.popsize,
            seed=seed,
            nthread=learning.nthread,
            device=learning.device,
        )
    robot.brain.weights = list(result.best_weights)
    learned = robot.to_yaml()
    evaluation = evaluate(learned, settings)
    evaluation.phenotype = learned
    evaluation.message = (
        f"learned over {result.evaluations} evaluations: fitness "
        f"{result.initial_fitness} -> {result.best_fitness}"
    )
    evaluation.seconds += result.seconds
    return evaluation
