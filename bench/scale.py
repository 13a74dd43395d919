"""Evaluation time against robot size: random direct-tree robots of 5 to 60 modules, each
evaluated as `revolve evolve` does (`evaluate`: 30 s on plane.world, CPG brain, pose samples,
measures), with its body world cached (the body seen before in the worker) and built afresh
(cache off: a new body), against bare MuJoCo stepping the same compiled model for the same
steps (``mujoco.rollout``, one thread, replaying the controls the robot's brain produced;
checked to end bitwise where the evaluation ended).

CPU time (``time.process_time``) per evaluation, interleaved rounds, medians; per size the
ratios to the bare stepping, and how each grows with the modules (the slope of log time
against log modules between 10 and 60 modules: 1 is linear).

    cd bench && python scale.py [--rounds 3] [--robots 2] [--sizes 5 10 20 30 40 50 60]
"""

from __future__ import annotations

import argparse
import random
import statistics
import time

import mujoco
import numpy as np
from mujoco import rollout

from _common import StealMeter, machine_note, replayable_controls
from evolution import SETTINGS, compiled
from pyrevolve.experiment import evaluation
from pyrevolve.experiment.evaluation import evaluate
from pyrevolve.genotype.direct_tree import DirectTreeGenotypeConfig, random_tree
from pyrevolve.revolve_bot.analyzer import analyze

SIZES = (5, 10, 20, 30, 40, 50, 60)


def robots(modules: int, count: int, seed: int = 3) -> list[str]:
    """``count`` random robots of exactly ``modules`` modules (CPG brains), as YAML; bodies
    whose parts intersect are skipped (they are never simulated)."""
    conf = DirectTreeGenotypeConfig(
        min_parts=modules, max_parts=modules, init_n_parts_mu=modules, init_n_parts_sigma=0.0
    )
    out: list[str] = []
    n = 0
    while len(out) < count:
        genotype = random_tree(conf, 1000 * modules + n, rng=random.Random(seed * 10**6 + n))
        n += 1
        robot = genotype.develop()
        robot.measure_body()
        size = robot._morphological_measurements.absolute_size
        if size != modules or analyze(robot).has_intersections:
            continue
        out.append(robot.to_yaml())
    return out


class Bare:
    """One robot's compiled evaluation model stepped by ``mujoco.rollout`` on one thread,
    replaying the controls its brain produced in a real evaluation."""

    def __init__(self, job: str):
        world = compiled(job)
        self.model = world.model
        seconds = SETTINGS.grace_time + SETTINGS.evaluation_time
        self.nstep = round(seconds / self.model.opt.timestep)
        self.initial, self.control = replayable_controls(
            world, seconds, SETTINGS.controller_update_rate
        )
        self.final = world.data.qpos.copy()
        self.data = mujoco.MjData(self.model)

    def run(self) -> float:
        start = time.process_time()
        state, _ = rollout.rollout(
            self.model, self.data, self.initial, self.control, nstep=self.nstep
        )
        seconds = time.process_time() - start
        self.last = state.reshape(-1, state.shape[-1])[-1]  # the final full-physics state
        return seconds

    def replays_exactly(self) -> bool:
        data = mujoco.MjData(self.model)
        mujoco.mj_setState(self.model, data, self.last, mujoco.mjtState.mjSTATE_FULLPHYSICS)
        return bool(np.array_equal(data.qpos, self.final))


def timed(job: str, cached: bool) -> float:
    if not cached:
        evaluation._body_worlds.clear()
    start = time.process_time()
    result = evaluate(job, SETTINGS)
    seconds = time.process_time() - start
    assert result.status == "ok", result.message
    return seconds


def slope(sizes: list[int], times: list[float]) -> float:
    """The least-squares slope of log time against log modules."""
    x = np.log(np.asarray(sizes, float))
    y = np.log(np.asarray(times, float))
    return float(np.polyfit(x, y, 1)[0])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--robots", type=int, default=2, help="robots of each size")
    parser.add_argument("--sizes", type=int, nargs="+", default=list(SIZES))
    args = parser.parse_args()
    print(machine_note())
    jobs = {size: robots(size, args.robots) for size in args.sizes}
    bare = {size: [Bare(job) for job in jobs[size]] for size in args.sizes}
    for size in args.sizes:  # warm: the body worlds cached, the world file parsed
        for job in jobs[size]:
            timed(job, True)
    kinds = ("cached", "cache off", "bare")
    times: dict[tuple[int, str], list[float]] = {(s, k): [] for s in args.sizes for k in kinds}
    with StealMeter() as steal:
        for round_ in range(args.rounds):
            order = args.sizes if round_ % 2 == 0 else list(reversed(args.sizes))
            for size in order:
                for job, replay in zip(jobs[size], bare[size], strict=True):
                    times[size, "cached"].append(timed(job, True))
                    times[size, "cache off"].append(timed(job, False))
                    times[size, "bare"].append(replay.run())
    exact = all(r.replays_exactly() for rs in bare.values() for r in rs)
    steps = bare[args.sizes[0]][0].nstep
    print(
        f"{args.robots} random robots of each size, one {SETTINGS.evaluation_time:g} s "
        f"evaluation each ({steps} steps), {args.rounds} interleaved rounds, CPU ms per "
        f"evaluation (medians):"
    )
    print(
        f"{'modules':>7} {'bodies':>6} {'dofs':>4} {'geoms':>5} {'bare':>8} {'cached':>8} "
        f"{'cache off':>9} {'cached/bare':>11} {'off/bare':>8}"
    )
    medians: dict[str, list[float]] = {k: [] for k in kinds}
    for size in args.sizes:
        model = bare[size][0].model
        m = {k: statistics.median(times[size, k]) for k in kinds}
        for k in kinds:
            medians[k].append(m[k])
        print(
            f"{size:>7} {model.nbody:>6} {model.nv:>4} {model.ngeom:>5} {1000 * m['bare']:>8.1f} "
            f"{1000 * m['cached']:>8.1f} {1000 * m['cache off']:>9.1f} "
            f"{m['cached'] / m['bare']:>11.3f} {m['cache off'] / m['bare']:>8.3f}"
        )
    grown = [s for s in args.sizes if s >= 10]
    if len(grown) >= 2:
        pick = [args.sizes.index(s) for s in grown]
        growth = ", ".join(f"{k} {slope(grown, [medians[k][i] for i in pick]):.2f}" for k in kinds)
        print(f"growth with the modules, {grown[0]} to {grown[-1]} (log-log slope): {growth}")
    print(f"replays end bitwise where the evaluations ended: {exact}")
    print(f"during the rounds: {steal}")


if __name__ == "__main__":
    main()
