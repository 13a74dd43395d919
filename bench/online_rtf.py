"""Real-time factor of an online arena against bare MuJoCo on the same model (issue 21, item 9).

    cd bench && python online_rtf.py [--sizes 5,10,...,50] [--seconds 5] [--timesteps 0.003,0.005]

As Revolve's ``benchmark2.py``: copies of one robot (spider) on a grid, 5 per row, 0.6 m apart,
in the online world (plane.world's 100 × 100 m ground). For each population size and timestep:

* **ours**: what an arena does per simulated second: ``World.run_for`` with every robot's CPG
  controller (8 Hz) and a pose sample of every robot into its `RobotManager` at 5 Hz, taken by
  the compiled loop (`World.add_sampler`) in stretches of 5 s, as an arena between its logs;
* **bare**: ``mujoco.rollout`` on the same compiled model from the same initial state,
  replaying the very controls the robots' brains gave in a run of ours (the same walking
  physics, without our controllers and samples).

Each is timed in process CPU seconds, best of ``--repeat`` runs; it prints the real-time factor
(simulated / CPU seconds), the cost per robot-step, ``ours/bare`` (the bookkeeping's cost) and
the per-robot-step cost relative to one robot alone.
"""

from __future__ import annotations

import argparse
import time
import warnings
from dataclasses import replace
from pathlib import Path

import mujoco
from mujoco import rollout

from _common import best_of, machine_note, replayable_controls
from pyrevolve.evolution.robot_manager import RobotManager
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.SDF.math import Pose, Vector3
from pyrevolve.SDF.parser import parse_file
from pyrevolve.simulation import compiled_ticks
from pyrevolve.simulation.world import World

ROOT = Path(__file__).resolve().parents[1]
SPACING = 0.6
PER_ROW = 5
CONTROLLER_RATE = 8.0  # the robots' brains tick at 8 Hz (to_sdf_model's default)
STRETCH = 5.0  # an arena's passes between two logs (every 5 s) run as one stretch


def arena_world(n: int, timestep: float) -> World:
    robot = RevolveBot()
    robot.load_file(ROOT / "experiments/examples/yaml/spider.yaml")
    sdf = parse_file(ROOT / "worlds/plane.world", model_path=(ROOT / "models",)).worlds[0]
    models = []
    for i in range(n):
        row, column = divmod(i, PER_ROW)
        position = Vector3(column * SPACING, row * SPACING, 0.05)
        models.append(replace(robot.to_sdf_model(position), name=f"spider{i}"))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return World(
            replace(sdf, models=(*sdf.models, *models)),
            model_path=(str(ROOT / "models"),),
            timestep=timestep,
        )


def ours(n: int, timestep: float, seconds: float) -> float:
    world = arena_world(n, timestep)
    names = [f"spider{i}" for i in range(n)]
    conf = type("Conf", (), {"evaluation_time": 12.0, "warmup_time": 3.0})()
    robot = type("Robot", (), {"id": 0, "size": staticmethod(lambda: 9)})()
    managers = [RobotManager(conf, robot, world.model_pose(m).position, 0.0) for m in names]

    def sample(now: float, poses: list[Pose], contacts: object) -> None:
        for manager, pose in zip(managers, poses, strict=True):
            manager.update(now, pose)

    def run() -> None:  # as an arena between its rules: 5 s stretches (its log interval)
        world.add_sampler(names, 0.2, sample)
        left = seconds
        while left > 1e-9:
            world.run_for(min(STRETCH, left))
            left -= STRETCH

    return best_of(run, repeat=1)


def bare(n: int, timestep: float, seconds: float) -> float:
    world = arena_world(n, timestep)
    state, control = replayable_controls(world, seconds, CONTROLLER_RATE)
    model, data = world.model, mujoco.MjData(world.model)
    steps = round(seconds / timestep)
    return best_of(
        lambda: rollout.rollout(model, data, state[None], control[None], nstep=steps), repeat=1
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sizes", default="1,5,10,15,20,25,30,35,40,45,50,100")
    parser.add_argument("--seconds", type=float, default=5.0)
    parser.add_argument("--timesteps", default="0.003,0.005")
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    sizes = [int(v) for v in args.sizes.split(",")]
    compiled_ticks.kernel()  # loaded (or compiled, once per machine) before any timing
    print(f"machine: {machine_note()}; mujoco {mujoco.__version__}; {args.seconds:g} s each")
    for timestep in (float(v) for v in args.timesteps.split(",")):
        print(f"\ntimestep {timestep * 1000:g} ms")
        print(" robots   RTF ours   RTF bare   µs/robot-step ours   ours/bare   vs 1 robot")
        alone = None
        for n in sizes:
            ours_s = min(ours(n, timestep, args.seconds) for _ in range(args.repeat))
            bare_s = min(bare(n, timestep, args.seconds) for _ in range(args.repeat))
            steps = round(args.seconds / timestep)
            per = ours_s / (steps * n) * 1e6
            alone = per if alone is None and n == 1 else alone
            relative = f"{per / alone:10.2f}" if alone else "         -"
            print(
                f"{n:7d} {args.seconds / ours_s:10.2f} {args.seconds / bare_s:10.2f} "
                f"{per:20.1f} {ours_s / bare_s:11.3f} {relative}"
            )


if __name__ == "__main__":
    started = time.perf_counter()
    main()
    print(f"\n({time.perf_counter() - started:.0f} s)")
