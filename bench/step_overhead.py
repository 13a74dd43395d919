"""Stepping overhead of World.run_for over bare mujoco.mj_step on the same compiled model,
measured in one run, interleaved to cancel machine noise (target: under 5 %).

    python bench/step_overhead.py
"""

from __future__ import annotations

import copy
import time

import mujoco

from _common import chain_model, machine_note
from pyrevolve.simulation.world import World

SECONDS = 10.0
ROUNDS = 5


def main() -> None:
    print(f"machine: {machine_note()}")
    world = World()
    world.insert_model(chain_model())
    model = copy.copy(world.model)
    data = mujoco.MjData(model)
    steps = round(SECONDS / model.opt.timestep)
    bare_loop, bare_nstep, ours = [], [], []
    for _ in range(ROUNDS):
        mujoco.mj_resetData(model, data)
        start = time.perf_counter()
        mujoco.mj_step(model, data, nstep=steps)
        bare_nstep.append(time.perf_counter() - start)

        mujoco.mj_resetData(model, data)
        start = time.perf_counter()
        for _ in range(steps):
            mujoco.mj_step(model, data)
        bare_loop.append(time.perf_counter() - start)

        world.reset()
        start = time.perf_counter()
        world.run_for(SECONDS)
        ours.append(time.perf_counter() - start)
    b1, b2, w = min(bare_nstep), min(bare_loop), min(ours)
    print(f"{steps} steps of a {model.nbody - 1}-body model, best of {ROUNDS} interleaved rounds")
    print(f"bare mj_step(nstep={steps}): {b1:.3f} s  ({steps / b1:,.0f} steps/s)")
    print(f"bare Python loop of mj_step: {b2:.3f} s  ({steps / b2:,.0f} steps/s)")
    print(f"World.run_for({SECONDS}):      {w:.3f} s  ({steps / w:,.0f} steps/s)")
    print(f"overhead vs mj_step(nstep):  {100 * (w / b1 - 1):+.2f} % (target < 5 %)")
    print(f"overhead vs Python loop:     {100 * (w / b2 - 1):+.2f} %")


if __name__ == "__main__":
    main()
