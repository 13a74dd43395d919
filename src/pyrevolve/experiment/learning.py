"""CMA-ES "infancy" learning of a robot's CPG weights (`reference/revolve.md` §4.2).

Every CMA generation is evaluated as one `mujoco.batch.Batch` of the robot's compiled model:
all candidates step in lockstep, and at every brain tick their CPGs (one RK4 matrix each) and
servo commands are computed together in numpy. The result is bitwise what `evaluate` gives
for the same weights (the one-at-a-time path, ``batch=False``, runs the ordinary `World`
with its `RobotController`): same insertion height, CPG reset state, tick times (first tick
at ``t = period``), servo rule and pose samples for the fitness.
"""

from __future__ import annotations

import math
import os
import queue
import threading
import time
import warnings
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING

import mujoco
import mujoco.batch
import numpy as np

from ..evolution import fitness as fitness_functions
from ..evolution.robot_manager import RobotManager
from ..revolve_bot.brain.base import RV
from ..revolve_bot.brain.cpg import BrainCPG
from ..revolve_bot.controllers.brains import CPGBrain, stable_seed
from ..revolve_bot.controllers.robot_controller import MAX_SERVO_SPEED, RobotController
from ..revolve_bot.modules import RobotError
from ..SDF.math import Pose, Quaternion, Vector3
from .evaluation import Evaluation, SimulationSettings, _parsed_world, _stable_seed, evaluate

if TYPE_CHECKING:
    from ..revolve_bot import RevolveBot
    from ..simulation.compiler import CompiledModel
    from ..simulation.world import World

__all__ = ["LearningResult", "evaluate_weights_batch", "learn_cpg_weights"]

_DIVERGENCE = [
    int(mujoco.mjtWarning.mjWARN_BADQPOS),
    int(mujoco.mjtWarning.mjWARN_BADQVEL),
    int(mujoco.mjtWarning.mjWARN_BADQACC),
]
_CHECK_EVERY = 100  # steps between stability checks, as in World.step


@dataclass
class LearningResult:
    """What `learn_cpg_weights` found."""

    best_weights: list[float]
    best_fitness: float | None  # None: every evaluation failed
    evaluations: int  # simulations run, the initial weights included
    history: list[float | None] = field(default_factory=list)  # best so far, per generation
    seconds: float = 0.0  # wall-clock time
    initial_fitness: float | None = None


class _Setup:
    """A robot with a CPG brain, compiled once into a world, ready to evaluate weight sets."""

    def __init__(self, robot_yaml: str, settings: SimulationSettings):
        from ..revolve_bot import RevolveBot
        from ..revolve_bot.analyzer import analyze

        self.settings = settings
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
        analysis = analyze(robot)
        self.rejected = bool(analysis.has_intersections)
        robot.simulation_boundaries = analysis.bounding_box
        self.z = settings.z_start - float(analysis.bounding_box.min.z)
        self.world = self.new_world()
        self.name = self.world.model_names()[-1]
        self.record: CompiledModel = self.world.record(self.name)
        controllers = [p for p in self.world.plugins(self.name) if isinstance(p, RobotController)]
        if len(controllers) != 1 or not isinstance(controllers[0].brain, CPGBrain):
            raise RobotError(f"robot '{robot.id}': no CPG robot controller in its model")
        self.controller = controllers[0]
        self.coordinates = self._coordinates()
        self.start_position = self.world.model_pose(self.name).position
        self.start_time = self.world.time

    def new_world(self, weights: Sequence[float] | None = None) -> World:
        """A fresh world with the robot inserted as `evaluate` does (optionally new weights)."""
        from ..simulation.world import World

        settings = self.settings
        if weights is not None:
            self.brain.weights = [float(w) for w in weights]
        model = self.robot.to_sdf_model(
            Vector3(0.0, 0.0, self.z), update_rate=settings.controller_update_rate
        )
        sdf_world = _parsed_world(str(Path(settings.world)), tuple(settings.model_path))
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return World(
                replace(sdf_world, models=(*sdf_world.models, model)),
                model_path=settings.model_path,
                timestep=settings.timestep,
            )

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

    def score(self, manager: RobotManager) -> float | None:
        fitness_functions.seed(_stable_seed(self.settings.seed, str(self.robot.id)))
        value = fitness_functions.get(self.settings.fitness)(manager, self.robot)
        return None if value is None else float(value)

    def duration(self) -> float:
        return self.settings.grace_time + self.settings.evaluation_time

    # --- one at a time: the ordinary World + RobotController ----------------------------------
    def evaluate_one(self, weights: Sequence[float]) -> float | None:
        if self.rejected:
            return None
        settings = self.settings
        world = self.new_world(weights)
        name = self.name
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            manager = RobotManager(
                settings, self.robot, world.model_pose(name).position, world.time
            )

            def sample(w: World) -> None:
                manager.update(w.time, w.model_pose(name))

            world.add_callback(sample, 1.0 / settings.pose_update_frequency)
            world.run_for(self.duration())
        if not world.stable:
            return None
        return self.score(manager)

    # --- all together: one Batch ---------------------------------------------------------------
    def evaluate_batch(
        self, weight_sets: Sequence[Sequence[float]], nthread: int | None = None
    ) -> list[float | None]:
        n = len(weight_sets)
        if n == 0:
            return []
        if self.rejected:
            return [None] * n
        settings, ctl = self.settings, self.controller
        model, data = self.world.model, self.world.data
        brains = [self.cpg(w) for w in weight_sets]
        period = ctl.period
        steps = np.stack([b.rk4_matrix(period) for b in brains])  # (n, 2k, 2k)
        state = np.stack([b.state for b in brains])  # (n, 2k)
        factors = np.stack([b.factors for b in brains])
        bounds = np.array([b.bound for b in brains])[:, None]
        order = brains[0].order

        threads = nthread if nthread is not None else min(n, os.cpu_count() or 1)
        batch = mujoco.batch.Batch(model, n, max(1, threads), persistent=True)
        initial = np.empty(mujoco.mj_stateSize(model, mujoco.mjtState.mjSTATE_INTEGRATION))
        mujoco.mj_getState(model, data, initial, mujoco.mjtState.mjSTATE_INTEGRATION)
        batch.state[:] = initial
        qpos, qvel, ctrl = batch.bind("qpos"), batch.bind("qvel"), batch.bind("ctrl")
        sim_time = batch.bind("time")
        xpos, xquat, qacc = batch.bind("xpos"), batch.bind("xquat"), batch.bind("qacc")
        counts = batch.warning[..., 1]  # mjWarningStat: (lastinfo, number)
        start_counts = counts[:, _DIVERGENCE].copy()

        managers = [
            RobotManager(settings, self.robot, self.start_position, self.start_time)
            for _ in range(n)
        ]
        record = self.record
        body = (
            mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, record.canonical_body)
            if record.canonical_body
            else -1
        )
        failed = np.zeros(n, dtype=bool)
        # RobotManager.update is pure Python: it runs in a thread while Batch steps (GIL released)
        samples: queue.Queue[tuple[np.ndarray, ...] | None] = queue.Queue()

        def consume() -> None:
            while (item := samples.get()) is not None:
                for i, t, p, q in zip(*item, strict=True):
                    if body < 0:
                        pose = record.pose
                    else:
                        pose = Pose(Vector3.of(p), Quaternion.of(q)) * record.canonical_to_model
                    managers[i].update(float(t), pose)

        consumer = threading.Thread(target=consume, daemon=True)
        consumer.start()
        sample_period = 1.0 / settings.pose_update_frequency
        # [period, next time, kind] in World's callback order: the controller, then the sampler
        callbacks = [
            [period, self.start_time + period, 0],
            [sample_period, self.start_time + sample_period, 1],
        ]
        dt = model.opt.timestep
        remaining = round(self.duration() / dt)
        ids = np.arange(n)
        try:
            while remaining > 0:
                now_time = float(sim_time[ids[0]]) if len(ids) else 0.0
                nearest = min(c[1] for c in callbacks)
                to_next = max(1, math.ceil((nearest - now_time) / dt - 1e-9))
                chunk = min(remaining, to_next, _CHECK_EVERY)
                if len(ids):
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
                    cb_period, next_time, kind = callback
                    if next_time > due:
                        continue
                    callback[1] = next_time + cb_period * max(
                        1, math.floor((due - next_time) / cb_period) + 1
                    )
                    if kind == 0:  # brain tick: CPG step, output mapping, servo rule
                        state = np.matmul(steps, state[:, :, None])[:, :, 0]
                        a = state[:, 1::2]
                        sorted_out = (
                            factors * bounds * (2.0 / (1.0 + 2.718 ** (-2.0 * a / bounds)) - 1.0)
                        )
                        out = np.empty_like(sorted_out)
                        out[:, order] = sorted_out
                        target = ctl._low + np.clip(out, 1e-5, 0.99999) * ctl._span
                        command = np.clip(
                            ctl._gain * (target - qpos[:, ctl._qpos]),
                            -MAX_SERVO_SPEED,
                            MAX_SERVO_SPEED,
                        )
                        ctrl[np.ix_(ids, ctl._ctrl)] = command[ids]
                    else:  # pose sample: copied now, fed to the managers by the consumer thread
                        samples.put((ids, sim_time[ids].copy(), xpos[ids, body], xquat[ids, body]))
        finally:
            samples.put(None)
            consumer.join()
        return [None if failed[i] else self.score(managers[i]) for i in range(n)]

    def evaluate(
        self, weight_sets: Sequence[Sequence[float]], *, batch: bool, nthread: int | None
    ) -> list[float | None]:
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
) -> list[float | None]:
    """Fitness of the robot with each CPG weight set (None: rejected or unstable).

    ``batch=True`` runs them all as one `mujoco.batch.Batch`; ``batch=False`` one `World` each.
    Both give what `evaluate` gives for the robot with those weights.
    """
    setup = _Setup(robot_yaml, settings)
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
) -> LearningResult:
    """CMA-ES on the robot's CPG weights (bounds [0, 1]), maximising ``settings.fitness``.

    ``budget`` is CMA's evaluation budget (whole generations: the last may pass it). The initial
    weights are evaluated too, in the first generation's batch, so the best never falls
    below them. With ``batch`` each generation is one Batch; otherwise one World per candidate.
    """
    import cma

    start = time.perf_counter()
    setup = _Setup(robot_yaml, settings)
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
    es = cma.CMAEvolutionStrategy(x0, sigma, options)
    best_weights, best_fitness = x0, None
    initial = None
    evaluations = 0
    history: list[float | None] = []
    first = True
    while not es.stop() and es.countevals < budget:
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


@dataclass(frozen=True)
class LearningSettings:
    """Per-individual learning before its fitness is recorded (Revolve's "infancy")."""

    type: str = "none"  # none | cmaes
    budget: int = 50  # evaluations per individual
    sigma: float = 0.5
    popsize: int | None = None
    nthread: int | None = 1  # threads of one batch (the evaluator already runs one per core)


def learn_and_evaluate(
    robot_yaml: str, settings: SimulationSettings, learning: LearningSettings
) -> Evaluation:
    """CMA-ES on the robot's CPG weights, then the evaluation of the best weights; the
    robot with the learned weights is returned in ``Evaluation.phenotype`` (the genotype is not
    changed: what is inherited is the body and the original weights)."""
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
    result = learn_cpg_weights(
        robot_yaml,
        settings,
        budget=learning.budget,
        sigma=learning.sigma,
        popsize=learning.popsize,
        seed=_stable_seed(settings.seed, "learning", str(robot.id)),
        nthread=learning.nthread,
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
