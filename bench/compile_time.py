"""Compiling a 20-link model from the object model: time per compile and its share of a 30 s
simulation of that model (target: under 2 %).

    python bench/compile_time.py
"""

from __future__ import annotations

import mujoco

from _common import best_of, chain_model, machine_note
from pyrevolve.simulation.compiler import add_model, assign_friction_priorities, new_spec
from pyrevolve.simulation.world import World


def compile_once() -> mujoco.MjModel:
    spec = new_spec()
    add_model(spec, chain_model())
    assign_friction_priorities(spec)
    return spec.compile()


def insert_once() -> None:
    World().insert_model(chain_model())


def main() -> None:
    print(f"machine: {machine_note()}")
    model = compile_once()
    compile_s = best_of(compile_once, repeat=20)
    insert_s = best_of(insert_once, repeat=20)
    data = mujoco.MjData(model)
    steps = round(30.0 / model.opt.timestep)
    sim_s = best_of(
        lambda: (mujoco.mj_resetData(model, data), mujoco.mj_step(model, data, nstep=steps)),
        repeat=3,
    )
    print(f"model: {model.nbody - 1} bodies, {model.njnt} joints, timestep {model.opt.timestep} s")
    print(f"object model -> MjSpec -> MjModel: {compile_s * 1e3:.2f} ms per compile")
    print(f"World() + insert_model (incl. world build and recompile): {insert_s * 1e3:.2f} ms")
    print(f"30 s simulation ({steps} steps): {sim_s:.3f} s")
    share = 100 * compile_s / (compile_s + sim_s)
    print(f"compile share of a 30 s evaluation: {share:.3f} % (target < 2 %)")


if __name__ == "__main__":
    main()
