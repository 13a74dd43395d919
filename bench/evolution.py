"""Evolution throughput and storage cost.

(a) Evaluations per second of 20 spiders (random CPG weights, 30 s evaluations) with
    ProcessEvaluator(1) and ProcessEvaluator(2): scaling efficiency = rate2 / (2·rate1)
    (target ≥ 95 %, i.e. 2 workers ≥ 1.9× one, issue 23), and rate2 against the bare engine,
    i.e. the same compiled models stepped by ``mujoco.rollout`` on 2 threads for the same
    number of steps (target ≥ 95 %, issue 23; issue 5's was 85 %). Wall-clock rates (parallel
    work has no meaningful CPU time); the rounds are interleaved and the median of the
    per-round ratios is reported, which damps a noisy machine, together with the ratios of
    each configuration's best round and the share of CPU time the hypervisor stole meanwhile.
    The 20 spiders share one body, so each worker's body-world cache hits after its first
    evaluation; a row with the cache emptied before every evaluation shows what a population
    of all-different bodies pays for its builds (issue 23's target is for that row).
    ``--before SRC`` also times another source tree (e.g. the last commit's, from
    ``git worktree add``) in the same rounds: its ProcessEvaluator(2), cached and not, run in
    a process of their own with SRC first on the import path. It prints after/before and
    each tree's ratio to the bare rollout, and whether both gave the same fitnesses.
``--breakdown`` instead times where one evaluation's wall time goes, in this process (with
    ``perf_counter`` around the engine's steps, the controller ticks, the pose samples, the setup
    and the measures; 20 spiders, 3 times each, after gc.freeze as a worker does where it can):
    mean µs per evaluation and share of it; ``PYTHONPATH=OTHER/src`` times another tree.
(b) Database cost of ``ExperimentStore.save_individual`` (one committed row) over 200 rows,
    against the mean evaluation time (target < 1 %); SQLite, plus PostgreSQL when
    ``REVOLVE_TEST_POSTGRES`` names a server.

    cd bench && python evolution.py [--rounds 6]
    git worktree add /tmp/before HEAD && python evolution.py --before /tmp/before/src
    python evolution.py --breakdown
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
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


def timed(evaluator: ProcessEvaluator, jobs: list[str]) -> tuple[float, list[Evaluation]]:
    start = time.perf_counter()
    results = evaluator.evaluate_many(jobs, SETTINGS)
    wall = time.perf_counter() - start
    assert all(r.status == "ok" for r in results), [r.message for r in results]
    return wall, results


def serve(jobs_file: str) -> None:
    """The other tree's side of ``--before``: with its evaluators started (and warmed), each
    line on stdin names one (``2`` or ``cold``) to run the jobs on; the wall time and the
    fitnesses go back as a line of JSON."""
    jobs = json.loads(Path(jobs_file).read_text())
    evaluators = {"2": ProcessEvaluator(2), "cold": ProcessEvaluator(2, function=evaluate_uncached)}
    try:
        for evaluator in evaluators.values():
            evaluator.evaluate_many(jobs[:2], SETTINGS)
        print("ready", flush=True)
        for line in sys.stdin:
            wall, results = timed(evaluators[line.strip()], jobs)
            print(json.dumps({"wall": wall, "fitness": [r.fitness for r in results]}), flush=True)
    finally:
        for evaluator in evaluators.values():
            evaluator.close()


class OtherTree:
    """``serve`` running on another source tree, for rounds interleaved with ours."""

    def __init__(self, source: Path, jobs: list[str], folder: str):
        jobs_file = Path(folder) / "jobs.json"
        jobs_file.write_text(json.dumps(jobs))
        env = {**os.environ, "PYTHONPATH": str(source.resolve())}
        self.process = subprocess.Popen(
            [sys.executable, __file__, "--serve", str(jobs_file)],
            env=env,
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            text=True,
            cwd=Path(__file__).parent,
        )
        assert self.process.stdout is not None and self.process.stdin is not None
        ready = self.process.stdout.readline().strip()
        if ready != "ready":
            raise RuntimeError(f"the --before tree did not start ({ready!r})")

    def timed(self, which: str) -> tuple[float, list[float | None]]:
        assert self.process.stdin is not None and self.process.stdout is not None
        self.process.stdin.write(which + "\n")
        self.process.stdin.flush()
        answer = json.loads(self.process.stdout.readline())
        return answer["wall"], answer["fitness"]

    def close(self) -> None:
        if self.process.stdin is not None:
            self.process.stdin.close()
        self.process.wait(timeout=60)


def median_ratio(a: list[float], b: list[float]) -> tuple[float, list[float]]:
    ratios = [x / y for x, y in zip(a, b, strict=True)]
    return statistics.median(ratios), ratios


def print_ratio(label: str, a: list[float], b: list[float], target: str = "") -> None:
    median, ratios = median_ratio(a, b)
    rounds = ", ".join(f"{100 * r:.1f}" for r in ratios)
    print(f"  {label}: median {100 * median:.1f} % (rounds {rounds}{target})")


def throughput(before: Path | None = None, rounds: int = ROUNDS) -> float:
    """Part (a); returns the mean wall time of one evaluation on one worker."""
    jobs = spiders()
    bare = BareRollout(jobs)
    one, two = ProcessEvaluator(1), ProcessEvaluator(2)
    cold = ProcessEvaluator(2, function=evaluate_uncached)
    folder = tempfile.TemporaryDirectory()
    other = OtherTree(before, jobs, folder.name) if before is not None else None
    same_fitness = True
    try:
        # start the workers and warm their caches, and an untimed round: this VM's first
        # seconds of two busy cores run slower
        for evaluator in (one, two, cold):
            evaluator.evaluate_many(jobs[:2], SETTINGS)
        timed(two, jobs)
        bare.run()
        rates: dict[str, list[float]] = {"1": [], "2": [], "bare": [], "cold": []}
        if other is not None:
            rates |= {"before 2": [], "before cold": []}
        eval_seconds: list[float] = []
        with StealMeter() as steal:
            for _ in range(rounds):
                wall1, results = timed(one, jobs)
                wall2, _ = timed(two, jobs)
                wall_bare = bare.run()
                rates["cold"].append(len(jobs) / timed(cold, jobs)[0])
                eval_seconds += [r.seconds for r in results]
                rates["1"].append(len(jobs) / wall1)
                rates["2"].append(len(jobs) / wall2)
                rates["bare"].append(len(jobs) / wall_bare)
                if other is not None:
                    for which in ("2", "cold"):
                        wall, fitness = other.timed(which)
                        rates[f"before {which}"].append(len(jobs) / wall)
                        same_fitness &= fitness == [r.fitness for r in results]
    finally:
        one.close()
        two.close()
        cold.close()
        if other is not None:
            other.close()
        folder.cleanup()
    print(
        f"(a) {len(jobs)} spiders, random CPG weights, {SETTINGS.evaluation_time:g} s "
        f"evaluations ({bare.nstep} steps of {SETTINGS.timestep or 'the world step'}), "
        f"{rounds} interleaved rounds, wall clock:"
    )
    labels = {
        "1": "ProcessEvaluator(1)",
        "2": "ProcessEvaluator(2)",
        "cold": "ProcessEvaluator(2), body-world cache off",
        "before 2": "before: ProcessEvaluator(2)",
        "before cold": "before: ProcessEvaluator(2), body-world cache off",
    }
    for key, label in labels.items():
        if key in rates:
            print(f"  {label}: {', '.join(f'{r:.2f}' for r in rates[key])} evaluations/s")
    print(
        f"  mujoco.rollout, 2 threads, replaying each robot's own controls: "
        f"{', '.join(f'{r:.2f}' for r in rates['bare'])} robots/s "
        f"(replay ends bitwise where the evaluation ended: {bare.replays_exactly()})"
    )
    two_one = [2 * r for r in rates["1"]]
    print_ratio("scaling efficiency rate2/(2·rate1)", rates["2"], two_one, "; target ≥ 95 %")
    print_ratio("rate2 / bare rollout rate", rates["2"], rates["bare"], "; target ≥ 95 %")
    print_ratio(
        "rate2, cache off / bare rollout rate", rates["cold"], rates["bare"], "; target ≥ 95 %"
    )
    if other is not None:
        print_ratio("before: rate2 / bare rollout rate", rates["before 2"], rates["bare"])
        print_ratio(
            "before: rate2, cache off / bare rollout rate", rates["before cold"], rates["bare"]
        )
        print_ratio("after / before, rate2", rates["2"], rates["before 2"])
        print_ratio("after / before, rate2 with the cache off", rates["cold"], rates["before cold"])
        print(f"  the same fitnesses from both trees in every round: {same_fitness}")
    print(f"  during the rounds: {steal}")
    best = {key: max(values) for key, values in rates.items()}
    print(
        f"  from the best round of each: scaling {100 * best['2'] / (2 * best['1']):.1f} %, "
        f"rate2 / bare {100 * best['2'] / best['bare']:.1f} %, "
        f"cache off / bare {100 * best['cold'] / best['bare']:.1f} %"
    )
    return statistics.mean(eval_seconds)


LOOP = "compiled loop (mj_step, planned ticks, samples)"
PREP = "compiled steps: each call's arrays, new CPG plans"
MANAGERS = "(of the samples: RobotManager.update)"


def breakdown(repeat: int = 3, jobs: list[str] | None = None) -> None:
    """``--breakdown``: mean µs per evaluation in each part, and its share of the evaluation
    (of 20 random-weight spiders unless ``jobs`` names the robots)."""
    import collections
    import gc

    from pyrevolve.evolution import measures
    from pyrevolve.evolution.robot_manager import RobotManager
    from pyrevolve.experiment import evaluators
    from pyrevolve.revolve_bot.controllers.robot_controller import RobotController
    from pyrevolve.simulation import compiled_ticks
    from pyrevolve.simulation.samplers import SampleBuffer

    spent: collections.defaultdict[str, float] = collections.defaultdict(float)
    clock = time.perf_counter

    def timed(owner: object, name: str, label: str) -> None:
        function = getattr(owner, name)

        def wrapper(*args: object, **kwargs: object) -> object:
            start = clock()
            try:
                return function(*args, **kwargs)
            finally:
                spent[label] += clock() - start

        setattr(owner, name, wrapper)

    run = compiled_ticks.kernel()
    if run is not None:  # the compiled loop: the engine with the planned ticks and samples

        def compiled(*args: object) -> object:
            start = clock()
            try:
                return run(*args)
            finally:
                spent[LOOP] += clock() - start

        compiled_ticks.kernel = lambda: compiled  # type: ignore[assignment]
    parts = [
        (evaluation, "evaluate", "evaluate"),
        (mujoco, "mj_step", "mj_step (the engine)"),
        (World, "step", "World.step"),
        (World, "_step_compiled", PREP),
        (SampleBuffer, "deliver", "samples: handed over (poses, managers)"),
        (RobotController, "update", "controller ticks"),
        (World, "model_pose", "samples: model_pose"),
        (World, "contact_count", "samples: contact_count"),
        (RobotManager, "update", MANAGERS),
        (RevolveBot, "load_yaml", "setup: load_yaml"),
        (evaluation, "_body_world", "setup: body world lookup"),
        (World, "fork", "setup: World.fork"),
        (RevolveBot, "measure_body", "end: measure_body"),
        (measures.BehaviouralMeasurements, "__init__", "end: behavioural measures"),
        (evaluation, "score", "end: score"),
    ]
    for owner, name, label in parts:
        timed(owner, name, label)
    collecting = [0.0]

    def collector(phase: str, info: dict[str, int]) -> None:
        if phase == "start":
            collecting[0] = clock()
        else:
            spent["garbage collector (inside the others)"] += clock() - collecting[0]

    jobs = spiders() if jobs is None else jobs
    for job in jobs[:3]:
        evaluation.evaluate(job, SETTINGS)
    freeze = getattr(evaluators, "_freeze_long_lived", None)
    if freeze is not None:
        freeze()
    gc.callbacks.append(collector)
    rows: collections.defaultdict[str, list[float]] = collections.defaultdict(list)
    for _ in range(repeat):
        for job in jobs:
            spent.clear()
            evaluation.evaluate(job, SETTINGS)
            handed = spent["samples: handed over (poses, managers)"]  # inside PREP's call
            inside = [k for k in spent if k.startswith(("mj_step", "controller", "samples"))]
            step = spent["World.step"] - sum(spent[k] for k in inside) + handed - spent[PREP]
            spent["stepping loop (World.step less the above)"] = step
            spent[PREP] -= spent[LOOP] + handed
            engine = spent["mj_step (the engine)"] + spent[LOOP]
            spent["outside the engine and the compiled loop"] = spent["evaluate"] - engine
            for key, value in spent.items():
                rows[key].append(value)
    gc.callbacks.remove(collector)
    total = statistics.mean(rows["evaluate"])
    print(
        f"one {SETTINGS.evaluation_time:g} s spider evaluation, {len(jobs)} robots × {repeat}, "
        f"in this process ({'gc frozen as in a worker' if freeze else 'gc as it is'}):"
    )
    for key, values in sorted(rows.items(), key=lambda kv: -statistics.mean(kv[1])):
        mean = statistics.mean(values)
        print(f"  {key:44s} {1e6 * mean:9.0f} µs {100 * mean / total:6.1f} %")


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
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--before", type=Path, help="another source tree (its src/) to time too")
    parser.add_argument("--rounds", type=int, default=ROUNDS, help="interleaved rounds")
    parser.add_argument("--breakdown", action="store_true", help="where an evaluation's time goes")
    parser.add_argument("--serve", help=argparse.SUPPRESS)  # the --before tree's process
    args = parser.parse_args()
    if args.serve:
        serve(args.serve)
        return
    if args.breakdown:
        breakdown()
        return
    started = time.perf_counter()
    print(f"machine: {machine_note()}")
    mean_evaluation = throughput(args.before, args.rounds)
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
