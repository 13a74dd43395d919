"""Robot benchmarks (issue 3).

1. Build time: YAML → RevolveBot → SDF object model → compiled MuJoCo model, for spider and a
   30-module robot (target: under 10 ms).
2. A 30 s evaluation of spider with its CPG in the World, versus bare ``mj_step`` on the same
   compiled model replaying the same control sequence (target: controller and bookkeeping under
   10 %). The replay must reproduce our trajectory bit for bit, which is checked.
3. Timestep: spider's displacement over 20 random CPG weight sets at the default step of
   Revolve's plane.world (5 ms) and at 1 ms, to show the finer step gives the same gait.

    python bench/robot_eval.py
    python bench/robot_eval.py --gait-only --save gait-4.1.json   # part 3, kept for comparing
    python bench/robot_eval.py --gait-only --compare gait-4.0.1.json  # ... with another version
"""

from __future__ import annotations

import argparse
import copy
import json
import statistics
import time
from pathlib import Path

import mujoco
import numpy as np

from _common import best_of, machine_note
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.revolve_bot.controllers import RobotController
from pyrevolve.SDF.math import Vector3
from pyrevolve.simulation.compiler import add_model, assign_friction_priorities, new_spec
from pyrevolve.simulation.world import World
from pyrevolve.software import describe, software_versions

ROOT = Path(__file__).resolve().parents[1]
SPIDER = ROOT / "experiments" / "examples" / "yaml" / "spider.yaml"
BIG = ROOT / "experiments" / "examples" / "yaml" / "babyC.yaml"  # 32 modules
PLANE = ROOT / "worlds" / "plane.world"
MODELS = ROOT / "models"


def build(path: Path) -> mujoco.MjModel:
    robot = RevolveBot()
    robot.load_file(path)
    spec = new_spec(timestep=0.005)
    record = add_model(spec, robot.to_sdf_model(Vector3(0, 0, 0.05)))
    RobotController.prepare(spec, record, record.plugins[0][1])
    assign_friction_priorities(spec)
    return spec.compile()


def evaluation(seconds: float = 30.0, rounds: int = 5) -> None:
    robot = RevolveBot()
    robot.load_file(SPIDER)
    world = World(PLANE, model_path=[MODELS])
    world.insert_model(robot.to_sdf_model(Vector3(0, 0, 0.05)))
    model = copy.copy(world.model)
    start = mujoco.MjData(model)
    mujoco.mj_copyData(start, model, world.data)
    steps_per_tick = round(0.125 / model.opt.timestep)
    total = round(seconds / model.opt.timestep)

    # 1. record the controls the brain sets at each of its ticks (this run is not timed)
    controls: list[np.ndarray] = []
    remove = world.add_callback(lambda w: controls.append(w.data.ctrl.copy()), 0.125)
    world.run_for(seconds)
    remove()
    final = world.data.qpos.copy()

    def ours() -> None:
        world.reset()
        world.run_for(seconds)

    def replay() -> mujoco.MjData:
        data = mujoco.MjData(model)  # fresh: a deep-copied MjData steps slower
        mujoco.mj_copyData(data, model, start)
        done = 0
        for ctrl in controls:
            mujoco.mj_step(model, data, nstep=steps_per_tick)
            done += steps_per_tick
            data.ctrl[:] = ctrl
        mujoco.mj_step(model, data, nstep=total - done)
        return data

    identical = np.array_equal(replay().qpos, final)
    ratios, ours_times, bare_times = [], [], []
    for _ in range(rounds):  # interleaved, each round gives a ratio
        t0 = time.process_time()
        ours()
        t1 = time.process_time()
        replay()
        t2 = time.process_time()
        ours_times.append(t1 - t0)
        bare_times.append(t2 - t1)
        ratios.append((t1 - t0) / (t2 - t1))
    ratio = statistics.median(ratios)
    print(
        f"30 s spider evaluation at dt={model.opt.timestep} s ({total} steps, 8 Hz CPG), "
        f"median of {rounds} interleaved rounds:"
    )
    print(
        f"  World.run_for with the controller: {statistics.median(ours_times):.3f} s CPU "
        f"({seconds / statistics.median(ours_times):,.0f} simulated s per CPU s)"
    )
    print(f"  bare mj_step replaying the same controls: {statistics.median(bare_times):.3f} s CPU")
    print(
        f"  overhead: {100 * (ratio - 1):+.1f} % (target < 10 %); "
        f"replay bitwise identical to our run: {identical}"
    )


def displacement(weights: list[float], timestep: float) -> float:
    robot = RevolveBot()
    robot.load_file(SPIDER)
    robot.brain.weights = weights
    world = World(PLANE, model_path=[MODELS], timestep=timestep)
    name = world.insert_model(robot.to_sdf_model(Vector3(0, 0, 0.05)))
    world.run_for(1.0)
    start = world.model_pose(name).position
    world.run_for(29.0)
    return (world.model_pose(name).position - start).norm()


def timestep_study(n: int = 20) -> dict[str, list[float]]:
    rng = np.random.default_rng(2026)
    sets = [rng.uniform(0, 1, 18).tolist() for _ in range(n)]
    gait = {
        "dt = 5 ms": [displacement(w, 0.005) for w in sets],
        "dt = 1 ms": [displacement(w, 0.001) for w in sets],
    }
    corr = float(np.corrcoef(gait["dt = 5 ms"], gait["dt = 1 ms"])[0, 1])
    print(f"spider, {n} random CPG weight sets (seed 2026), displacement in 29 s:")
    for label, values in gait.items():
        print(f"  {label}: {_statistics(values)}")
    print(f"  correlation between the two per weight set: {corr:.2f}")
    return gait


def _statistics(values: list[float]) -> str:
    q = np.percentile(values, [25, 50, 75])
    return (
        f"median {q[1]:.3f} m, quartiles {q[0]:.3f}–{q[2]:.3f} m, "
        f"mean {statistics.mean(values):.3f} m"
    )


def compare(gait: dict[str, list[float]], path: Path) -> None:
    """How far this run's gaits are from those saved by a run on other software."""
    other = json.loads(path.read_text())
    print(f"compared with {path.name}: {describe(other['software'])}")
    for label, values in gait.items():
        mine, theirs = np.array(values), np.array(other["gait"][label])
        if np.array_equal(mine, theirs):
            print(f"  {label}: bitwise identical for all {len(mine)} weight sets")
            continue
        diff = np.abs(mine - theirs)
        corr = float(np.corrcoef(mine, theirs)[0, 1])
        print(
            f"  {label}: there {_statistics(list(theirs))}; per weight set |difference| "
            f"median {np.median(diff):.1e} m, max {diff.max():.1e} m, "
            f"{int(np.sum(diff == 0))} of {len(mine)} identical; correlation {corr:.3f}"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--gait-only", action="store_true", help="only part 3 (the gaits)")
    parser.add_argument("--save", type=Path, help="write part 3's displacements to this JSON")
    parser.add_argument("--compare", type=Path, help="compare part 3 with a saved JSON")
    args = parser.parse_args()
    print(f"machine: {machine_note()}")
    print(f"software: {describe(software_versions())}")
    if not args.gait_only:
        timings()
    gait = timestep_study()
    if args.save:
        args.save.write_text(json.dumps({"software": software_versions(), "gait": gait}))
    if args.compare:
        compare(gait, args.compare)


def timings() -> None:
    for path in (SPIDER, BIG):
        model = build(path)
        seconds = best_of(lambda p=path: build(p), repeat=10)
        print(
            f"build {path.name} ({model.nbody - 1} bodies, {model.nu} servos): "
            f"{seconds * 1e3:.2f} ms (target < 10 ms)"
        )
    evaluation()


if __name__ == "__main__":
    main()
