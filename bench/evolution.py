"""Evolution throughput and storage cost.

(a) Evaluations per second of 20 spiders (random CPG weights, 30 s evaluations) with
    ProcessEvaluator(1) and ProcessEvaluator(2): scaling efficiency = rate2 / (2·rate1)
    (target ≥ 90 %), and rate2 against the bare engine, i.e. the same compiled models stepped
    by ``mujoco.rollout`` on 2 threads for the same number of steps (target ≥ 85 %).
    Wall-clock rates (parallel work has no meaningful CPU time); the rounds are interleaved
    and the median of the per-round ratios is reported, which damps a noisy machine,
    together with the ratios of each configuration's best round and the share of CPU time
    the hypervisor stole meanwhile. The 20 spiders share one body, so each worker's
    body-world cache hits after its first evaluation; a row with the cache emptied before
    every evaluation shows what a population of all-different bodies pays for its builds.
(b) Database cost of ``ExperimentStore.save_individual`` (one committed row) over 200 rows,
    against the mean evaluation time (target < 1 %); SQLite, plus PostgreSQL when
    ``REVOLVE_TEST_POSTGRES`` names a server.

    cd bench && python evolution.py
"""

from __future__ import annotations

import os
import statistics
import tempfile
import time
import uuid
from dataclasses import replace
from pathlib import Path

import mujoco
import numpy as np
from mujoco import rollout
from sqlalchemy import delete
from sqlalchemy.orm import Session

from _common import StealMeter, machine_note, replayable_controls
from pyrevolve.experiment import evaluation
from pyrevolve.experiment.evaluation import ROBOT_MODEL, Evaluation, SimulationSettings, evaluate
from pyrevolve.experiment.evaluators import ProcessEvaluator
from pyrevolve.experiment.storage import (
    ExperimentRow,
    ExperimentStore,
    IndividualRow,
    StoredIndividual,
)
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.revolve_bot.sdf_builder import plugin_with_brain
from pyrevolve.simulation.world import World

ROOT = Path(__file__).resolve().parents[1]
SPIDER = ROOT / "experiments" / "examples" / "yaml" / "spider.yaml"
SETTINGS = SimulationSettings(
    world=str(ROOT / "worlds" / "plane.world"),
    model_path=(str(ROOT / "models"),),
    evaluation_time=30.0,
)
POPULATION = 20
ROUNDS = 6


def spiders(n: int = POPULATION, seed: int = 2026) -> list[str]:
    """``n`` spider YAMLs, each with its own uniformly random CPG weights."""
    rng = np.random.default_rng(seed)
    texts = []
    for i in range(n):
        robot = RevolveBot()
        robot.load_file(SPIDER)
        robot._id = f"spider_{i}"
        robot.brain.weights = rng.uniform(0, 1, len(robot.brain.weights)).tolist()
        texts.append(robot.to_yaml())
    return texts


def compiled(robot_yaml: str) -> World:
    """The world an evaluation steps for this robot (`evaluate`'s own fork of its body world)."""
    robot = RevolveBot()
    robot.load_yaml(robot_yaml)
    body = evaluation._body_world(robot, SETTINGS)
    assert body.world is not None and body.plugin is not None
    return body.world.fork(plugins={ROBOT_MODEL: [plugin_with_brain(body.plugin, robot)]})


class BareRollout:
    """The robots' compiled models stepped by ``mujoco.rollout``, replaying the very controls
    their brains produced in a real evaluation (so the same walking physics, without our
    controller, sampling or model building). The replay is checked to end where the
    evaluation ended."""

    def __init__(self, jobs: list[str], threads: int = 2):
        self.models, states, controls, finals = [], [], [], []
        seconds = SETTINGS.grace_time + SETTINGS.evaluation_time
        for job in jobs:
            world = compiled(job)
            model = world.model
            self.nstep = round(seconds / model.opt.timestep)
            state, control = replayable_controls(world, seconds, SETTINGS.controller_update_rate)
            self.models.append(model)
            states.append(state)
            controls.append(control)
            finals.append(world.data.qpos.copy())
        self.initial = np.array(states)
        self.control = np.array(controls)
        self.finals = finals
        self.datas = [mujoco.MjData(self.models[0]) for _ in range(threads)]

    def run(self) -> float:
        start = time.perf_counter()
        state, _ = rollout.rollout(
            self.models, self.datas, self.initial, self.control, nstep=self.nstep
        )
        wall = time.perf_counter() - start
        self.last_state = state
        return wall

    def replays_exactly(self) -> bool:
        spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
        data = mujoco.MjData(self.models[0])
        for model, final, state in zip(
            self.models, self.finals, self.last_state[:, -1], strict=True
        ):
            mujoco.mj_setState(model, data, state, spec)
            if not np.array_equal(data.qpos, final):
                return False
        return True


def evaluate_uncached(job: str, settings: SimulationSettings) -> Evaluation:
    """`evaluate` with the worker's body-world cache emptied first: every evaluation builds
    its world, as before the cache (the 20 spiders share one body, so the cache always hits)."""
    evaluation._body_worlds.clear()
    return evaluate(job, settings)


def timed(evaluator: ProcessEvaluator, jobs: list[str]) -> tuple[float, list[float]]:
    start = time.perf_counter()
    results = evaluator.evaluate_many(jobs, SETTINGS)
    wall = time.perf_counter() - start
    assert all(r.status == "ok" for r in results), [r.message for r in results]
    return wall, [r.seconds for r in results]


def throughput() -> float:
    """Part (a); returns the mean wall time of one evaluation on one worker."""
    jobs = spiders()
    bare = BareRollout(jobs)
    one, two = ProcessEvaluator(1), ProcessEvaluator(2)
    cold = ProcessEvaluator(2, function=evaluate_uncached)
    try:
        # start the workers and warm their caches, and an untimed round: this VM's first
        # seconds of two busy cores run slower
        for evaluator in (one, two, cold):
            evaluator.evaluate_many(jobs[:2], SETTINGS)
        timed(two, jobs)
        bare.run()
        rates: dict[str, list[float]] = {"1": [], "2": [], "bare": [], "cold": []}
        eval_seconds: list[float] = []
        with StealMeter() as steal:
            for _ in range(ROUNDS):
                wall1, seconds = timed(one, jobs)
                wall2, _ = timed(two, jobs)
                wall_bare = bare.run()
                rates["cold"].append(len(jobs) / timed(cold, jobs)[0])
                eval_seconds += seconds
                rates["1"].append(len(jobs) / wall1)
                rates["2"].append(len(jobs) / wall2)
                rates["bare"].append(len(jobs) / wall_bare)
    finally:
        one.close()
        two.close()
        cold.close()
    scaling = [r2 / (2 * r1) for r1, r2 in zip(rates["1"], rates["2"], strict=True)]
    to_bare = [r2 / rb for r2, rb in zip(rates["2"], rates["bare"], strict=True)]
    print(
        f"(a) {len(jobs)} spiders, random CPG weights, {SETTINGS.evaluation_time:g} s "
        f"evaluations ({bare.nstep} steps of {SETTINGS.timestep or 'the world step'}), "
        f"{ROUNDS} interleaved rounds, wall clock:"
    )
    for key, label in (("1", "ProcessEvaluator(1)"), ("2", "ProcessEvaluator(2)")):
        print(f"  {label}: {', '.join(f'{r:.2f}' for r in rates[key])} evaluations/s")
    print(
        f"  mujoco.rollout, 2 threads, replaying each robot's own controls: "
        f"{', '.join(f'{r:.2f}' for r in rates['bare'])} robots/s "
        f"(replay ends bitwise where the evaluation ended: {bare.replays_exactly()})"
    )
    print(
        f"  scaling efficiency rate2/(2·rate1): median {100 * statistics.median(scaling):.1f} % "
        f"(rounds {', '.join(f'{100 * s:.1f}' for s in scaling)}; target ≥ 90 %)"
    )
    print(
        f"  rate2 / bare rollout rate: median {100 * statistics.median(to_bare):.1f} % "
        f"(rounds {', '.join(f'{100 * s:.1f}' for s in to_bare)}; target ≥ 85 %)"
    )
    cold = [rc / rb for rc, rb in zip(rates["cold"], rates["bare"], strict=True)]
    print(
        f"  ProcessEvaluator(2) with the body-world cache off: "
        f"{', '.join(f'{r:.2f}' for r in rates['cold'])} evaluations/s, "
        f"median {100 * statistics.median(cold):.1f} % of bare"
    )
    print(f"  during the rounds: {steal}")
    best = {key: max(values) for key, values in rates.items()}
    print(
        f"  from the best round of each: scaling {100 * best['2'] / (2 * best['1']):.1f} %, "
        f"rate2 / bare {100 * best['2'] / best['bare']:.1f} %"
    )
    return statistics.mean(eval_seconds)


def row(i: int, phenotype: str) -> StoredIndividual:
    result = evaluate(phenotype, replace(SETTINGS, evaluation_time=0.5))
    robot = RevolveBot()
    robot.load_yaml(phenotype)
    return StoredIndividual(
        id=i,
        generation=i // 20,
        genotype="x" * 2000,  # about a direct-tree genotype's text
        phenotype=phenotype,
        parents=(max(1, i - 20), max(1, i - 19)),
        fitness=result.fitness,
        status=result.status,
        message="",
        behaviour=result.behaviour,
        morphology=robot.measure_body().to_dict(),
        seconds=result.seconds,
    )


def storage_cost(url: str, label: str, mean_evaluation: float, n: int = 200) -> None:
    """Part (b) for one database."""
    template = row(1, spiders(1)[0])
    name = f"bench-{uuid.uuid4().hex[:12]}"
    store = ExperimentStore(url, name, seed=0, config={"bench": True})
    try:
        walls, cpus = [], []
        for i in range(1, n + 1):
            individual = replace(template, id=i, generation=i // 20)
            w, c = time.perf_counter(), time.process_time()
            store.save_individual(individual)
            walls.append(time.perf_counter() - w)
            cpus.append(time.process_time() - c)
        wall, cpu = statistics.mean(walls), statistics.mean(cpus)
        print(
            f"  {label}: {1e3 * wall:.2f} ms wall ({1e3 * statistics.median(walls):.2f} median, "
            f"{1e3 * cpu:.2f} ms CPU) per row = {100 * wall / mean_evaluation:.3f} % of an "
            f"evaluation (target < 1 %)"
        )
    finally:
        with Session(store.engine) as session:
            session.execute(
                delete(IndividualRow).where(IndividualRow.experiment_id == store.experiment_id)
            )
            session.execute(delete(ExperimentRow).where(ExperimentRow.id == store.experiment_id))
            session.commit()
        store.close()


def main() -> None:
    started = time.perf_counter()
    print(f"machine: {machine_note()}")
    mean_evaluation = throughput()
    print(
        f"(b) save_individual, 200 committed rows, versus the mean {SETTINGS.evaluation_time:g} s "
        f"evaluation ({mean_evaluation:.3f} s wall on one worker):"
    )
    with tempfile.TemporaryDirectory() as folder:
        storage_cost(f"sqlite:///{Path(folder) / 'bench.sqlite'}", "SQLite", mean_evaluation)
    postgres = os.environ.get("REVOLVE_TEST_POSTGRES")
    if postgres:
        storage_cost(postgres, "PostgreSQL", mean_evaluation)
    else:
        print("  PostgreSQL: skipped (REVOLVE_TEST_POSTGRES is not set)")
    print(f"total bench time {time.perf_counter() - started:.0f} s")


if __name__ == "__main__":
    main()
