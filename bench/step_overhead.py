"""Stepping overhead of World.run_for over bare mujoco.mj_step on the same compiled model
(target: under 5 %). The runs are interleaved and each round gives a ratio, so load on this
shared machine affects both sides of a ratio alike; the median ratio is reported.

    python bench/step_overhead.py
"""

from __future__ import annotations

import copy
import statistics
import time

import mujoco

from _common import chain_model, machine_note
from pyrevolve.simulation.world import World

SECONDS = 5.0
ROUNDS = 15


def timed(fn) -> float:
    """CPU seconds of ``fn()`` (process time: what other jobs on the machine do not inflate)."""
    start = time.process_time()
    fn()
    return time.process_time() - start


def main() -> None:
    print(f"machine: {machine_note()}")
    world = World()
    world.insert_model(chain_model())
    model = copy.copy(world.model)
    data = mujoco.MjData(model)
    steps = round(SECONDS / model.opt.timestep)

    def bare_nstep() -> None:
        mujoco.mj_resetData(model, data)
        mujoco.mj_step(model, data, nstep=steps)

    def bare_loop() -> None:
        mujoco.mj_resetData(model, data)
        for _ in range(steps):
            mujoco.mj_step(model, data)

    def ours() -> None:
        world.reset()
        world.run_for(SECONDS)

    vs_nstep, vs_loop, rates = [], [], []
    for k in range(ROUNDS):
        order = [bare_nstep, bare_loop, ours] if k % 2 else [ours, bare_loop, bare_nstep]
        t = {fn.__name__: timed(fn) for fn in order}
        vs_nstep.append(t["ours"] / t["bare_nstep"])
        vs_loop.append(t["ours"] / t["bare_loop"])
        rates.append(steps / t["bare_nstep"])
    print(f"{steps} steps of a {model.nbody - 1}-body model per run, {ROUNDS} interleaved rounds")
    print(f"bare mj_step(nstep) speed: median {statistics.median(rates):,.0f} steps/s")
    print(
        f"World.run_for / mj_step(nstep): median {statistics.median(vs_nstep):.4f} "
        f"(overhead {100 * (statistics.median(vs_nstep) - 1):+.2f} %, target < 5 %)"
    )
    print(f"World.run_for / Python loop of mj_step: median {statistics.median(vs_loop):.4f}")


if __name__ == "__main__":
    main()
