"""CMA-ES and Bayesian-optimisation "infancy" learning of a robot's CPG weights (the infancy
of Revolve's triangle of life: a body's brain learns before its fitness counts).

Every CMA generation is evaluated as `mujoco.batch.Batch`es of the robot's compiled model
(the one `evaluate` forks), one per thread: a group's candidates step in lockstep, and at
every brain tick their CPGs (one RK4 matrix each) and servo commands are computed together in
numpy. The result is bitwise what `evaluate` gives for the same weights (the one-at-a-time
path, ``batch=False``, is `evaluate`'s own: a fork of the world with its `RobotController`):
same insertion height, CPG reset state, tick times (first tick at ``t = period``), servo rule,
and pose samples with their ground-contact counts for the fitness.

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

import mujoco
import mujoco.batch
import numpy as np

from ..evolution.robot_manager import RobotManager
from ..numerics import OwnGlobalRandom, matvec, one_blas_thread
from ..revolve_bot.brain.base import RV
from ..revolve_bot.brain.cpg import BrainCPG
from ..revolve_bot.controllers.brains import CPGBrain, cpg_output, stable_seed
from ..revolve_bot.controllers.robot_controller import MAX_SERVO_SPEED, RobotController
from ..revolve_bot.modules import RobotError
from ..simulation.world import model_frame_pose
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

_DIVERGENCE = [
    int(mujoco.mjtWarning.mjWARN_BADQPOS),
    int(mujoco.mjtWarning.mjWARN_BADQVEL),
    int(mujoco.mjtWarning.mjWARN_BADQACC),
]
_CHECK_EVERY = 100  # steps between stability checks, as in World.step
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
        controllers = [p for p in self.world.plugins(self.name) if isinstance(p, RobotController)]
        if len(controllers) != 1:
            raise RobotError(f"robot '{robot.id}': no robot controller in its model")
        self.controller = controllers[0]  # its motors and joint ranges: the body's
        self.coordinates = self._coordinates()
        self.start_position = self.world.model_pose(self.name).position
        self.start_time = self.world.time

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

    # --- all together: Batches, one per thread -------------------------------------------------
    def evaluate_batch(
        self, weight_sets: Sequence[Sequence[float]], nthread: int | None = None
    ) -> list[float | None]:
        """Every weight set's fitness. The candidates are split into one group per thread;
        each thread steps its group as one single-threaded `mujoco.batch.Batch` (GIL released)
        and computes the group's CPGs and servo commands together in numpy. The threads never
        wait for each other: one Batch stepping all candidates on two threads had to meet
        at every brain tick and pose sample, and scaled 1.4–1.6× where this scales ~1.9×."""
        n = len(weight_sets)
        if n == 0:
            return []
        if self.rejected:
            return [None] * n
        brains = [self.cpg(w) for w in weight_sets]
        managers = [
            RobotManager(self.settings, self.robot, self.start_position, self.start_time)
            for _ in range(n)
        ]
        if self.device == "warp":  # one MuJoCo Warp batch of all candidates
            from .warp_batch import run_group

            diverged = run_group(self, brains, managers)
            return [
                None if diverged[i] else score(managers[i], self.robot, self.settings)
                for i in range(n)
            ]
        threads = max(1, min(n, nthread if nthread is not None else os.cpu_count() or 1))
        groups = [g.tolist() for g in np.array_split(np.arange(n), threads)]
        failed = np.zeros(n, dtype=bool)
        errors: list[BaseException] = []

        def run(group: list[int]) -> None:
            try:
                failed[group] = self._run_group(
                    [brains[i] for i in group], [managers[i] for i in group]
                )
            except BaseException as exc:  # re-raised in the calling thread
                errors.append(exc)

        workers = [threading.Thread(target=run, args=(g,), daemon=True) for g in groups[1:]]
        for worker in workers:
            worker.start()
        run(groups[0])
        for worker in workers:
            worker.join()
        if errors:
            raise errors[0]
        return [
            None if failed[i] else score(managers[i], self.robot, self.settings) for i in range(n)
        ]

    def _run_group(self, brains: list[CPGBrain], managers: list[RobotManager]) -> np.ndarray:
        """Simulate one group in lockstep on this thread; returns which ones diverged."""
        n = len(brains)
        settings, ctl = self.settings, self.controller
        model, data = self.world.model, self.world.data
        period = ctl.period
        steps = np.stack([b.rk4_matrix(period) for b in brains])  # (n, 2k, 2k)
        state = np.stack([b.state for b in brains])  # (n, 2k)
        scale = np.stack([b._scale for b in brains])  # sf·b per oscillator
        bounds = np.array([b.bound for b in brains])[:, None]
        motor_to_cpg = brains[0]._motor_to_cpg

        batch = mujoco.batch.Batch(model, n, 1, persistent=True)
        initial = np.empty(mujoco.mj_stateSize(model, mujoco.mjtState.mjSTATE_INTEGRATION))
        mujoco.mj_getState(model, data, initial, mujoco.mjtState.mjSTATE_INTEGRATION)
        batch.state[:] = initial
        qpos, qvel, ctrl = batch.bind("qpos"), batch.bind("qvel"), batch.bind("ctrl")
        sim_time = batch.bind("time")
        xpos, xquat, qacc = batch.bind("xpos"), batch.bind("xquat"), batch.bind("qacc")
        ncon = batch.bind("ncon")
        scratch = mujoco.MjData(model)  # one simulation's data, to read its contacts
        counts = batch.warning[..., 1]  # mjWarningStat: (lastinfo, number)
        start_counts = counts[:, _DIVERGENCE].copy()
        record = self.record
        body = (
            mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, record.canonical_body)
            if record.canonical_body
            else -1
        )
        failed = np.zeros(n, dtype=bool)
        sample_period = 1.0 / settings.pose_update_frequency
        # [period, next time, kind] in World's callback order: the controller, then the sampler
        callbacks = [
            [period, self.start_time + period, 0],
            [sample_period, self.start_time + sample_period, 1],
        ]
        dt = model.opt.timestep
        remaining = round(self.duration() / dt)
        ids = np.arange(n)
        while remaining > 0:
            now_time = float(sim_time[ids[0]])
            nearest = min(c[1] for c in callbacks)
            to_next = max(1, math.ceil((nearest - now_time) / dt - 1e-9))
            chunk = min(remaining, to_next, _CHECK_EVERY)
            batch.step(ids if len(ids) < n else None, chunk, mujoco.mjtStage.mjSTAGE_POS)
            remaining -= chunk
            failed |= (counts[:, _DIVERGENCE] > start_counts).any(axis=1)
            failed |= ~np.isfinite(qpos).all(axis=1) | ~np.isfinite(qvel).all(axis=1)
            failed |= ~np.isfinite(qacc).all(axis=1)
            ids = np.flatnonzero(~failed)
            if not len(ids):
                break
            t = float(sim_time[ids[0]])
            due = t + 0.5 * dt
            for callback in callbacks:
                if not callback_due(callback, due):
                    continue
                kind = callback[2]
                if kind == 0:  # brain tick: CPGBrain.update and RobotController.apply, n at once
                    state = matvec(steps, state)
                    sorted_out = cpg_output(state[:, 1::2], bounds, scale)
                    out = sorted_out[:, motor_to_cpg]
                    target = ctl._low + np.minimum(np.maximum(out, 1e-5), 0.99999) * ctl._span
                    command = ctl._gain * (target - qpos[:, ctl._qpos])
                    command = np.minimum(np.maximum(command, -MAX_SERVO_SPEED), MAX_SERVO_SPEED)
                    ctrl[np.ix_(ids, ctl._ctrl)] = command[ids]
                else:  # pose sample: mjSTAGE_POS made body poses and contacts current
                    for i in ids:
                        pose = (
                            record.pose
                            if body < 0
                            else model_frame_pose(record, xpos[i, body], xquat[i, body])
                        )
                        contacts = 0  # `World.contact_count` on the simulation's own data
                        if ncon[i]:
                            data_i = batch.get_data(int(i), scratch)
                            contacts = self.world.contact_count(self.name, data_i)
                        managers[i].update(float(sim_time[i]), pose, contacts=contacts)
        return failed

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

    ``batch=True`` runs them as `mujoco.batch.Batch`es, one per thread; ``batch=False`` one
    `World` fork each.
    Both give what `evaluate` gives for the robot with those weights. ``device="warp"``: one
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
    below them. With ``batch`` a generation runs as one Batch per thread; otherwise one World
    fork per candidate; with ``device="warp"`` as one MuJoCo Warp batch.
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
