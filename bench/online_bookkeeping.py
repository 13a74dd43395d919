"""What a real arena's bookkeeping costs over bare stepping (issue 21, item 9).

    cd bench && python online_bookkeeping.py [--sizes 10,30] [--seconds 10] [--rounds 3]

For each population size and timestep, two identical scheme C arenas (same seed: the same
random robots, dropped in the birth clinic one per second) are brought to the moment the last
robot is in, with births and culls switched off (their intervals 10⁶ s) so the population stays
as it is. Then, on the same model from the same state:

* **ours**: `Arena.run_for` ``--seconds`` simulated seconds (`Arena.run`'s loop, the passes
  between rules in one stretch of the world): the World with every robot's controller, a
  pose sample of every robot at 5 Hz into its window and ``poses.csv``, the rules' timers,
  ``fitness.csv``/``summary.csv`` every 5 s, and the stability checks;
* **bare**: ``mujoco.rollout`` replaying, step for step, the controls the second arena's
  controllers gave over the same stretch.

Rounds are interleaved (ours, bare, ours, ...) and each is timed in process CPU seconds;
it prints the medians and ``ours/bare``, whose excess over 1 is the bookkeeping's cost, and
the median and quartiles of each round's own ratio (ours and bare of one round ran within a
second of each other, so a load that comes and goes weighs on both alike).
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

import mujoco
import numpy as np
from mujoco import rollout

from _common import machine_note
from pyrevolve.experiment.genotypes import genotype_operators
from pyrevolve.online.arena import Arena
from pyrevolve.online.settings import ArenaSettings
from pyrevolve.simulation.world import World

ROOT = Path(__file__).resolve().parents[1]
GENOTYPE = {"min_parts": 5, "max_parts": 14, "init_n_parts_mu": 9, "init_n_parts_sigma": 3}


def filled_arena(n: int, timestep: float, folder: Path) -> Arena:
    settings = ArenaSettings(
        population_size=n, population_limit=max(n, 9), birth_limit=max(n, 9),
        tournament_size=min(4, max(1, (n - 1) // 2)), timestep=timestep,
        birth_interval=1e6, death_interval=1e6, snapshot_interval=1e6,
    )  # fmt: skip
    operators = genotype_operators(
        "direct_tree", GENOTYPE, seed=5, crossover_probability=0.5, mutation_probability=0.8
    )
    arena = Arena(
        settings, operators, folder, seed=5, world=ROOT / "worlds" / "plane.world",
        model_path=(str(ROOT / "models"),),
    )  # fmt: skip
    while len(arena.residents) < n or arena.queue:
        arena.step()
    arena.step()
    return arena


def time_ours(arena: Arena, seconds: float) -> float:
    started = time.process_time()
    arena.run_for(seconds)  # the loop of `Arena.run`: quiet passes in stretches
    return time.process_time() - started


def physics_state(world: World) -> np.ndarray:
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    state = np.empty(mujoco.mj_stateSize(world.model, spec))
    mujoco.mj_getState(world.model, world.data, state, spec)
    return state


def recorded_controls(arena: Arena, seconds: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The full-physics state and the solver's warm start now, and the control of every step
    of the next ``seconds`` (stepping the arena's world one step at a time, its controllers
    ticking as usual)."""
    world = arena.world
    state, warmstart = physics_state(world), world.data.qacc_warmstart.copy()
    per_pass = round(1.0 / arena.settings.pose_update_frequency / world.model.opt.timestep)
    steps = round(seconds * arena.settings.pose_update_frequency) * per_pass  # as `time_ours`
    control = np.empty((steps, world.model.nu))
    for k in range(steps):
        control[k] = world.data.ctrl
        world.step(1)
    return state, warmstart, control


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sizes", default="10,30")
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("--timesteps", default="0.003,0.005")
    parser.add_argument("--rounds", type=int, default=7)
    args = parser.parse_args()
    print(f"machine: {machine_note()}; mujoco {mujoco.__version__}; {args.seconds:g} s each")
    print(
        " step  robots   RTF ours   RTF bare   ours/bare  (paired: median, quartiles of the"
        " rounds' own ratios)"
    )
    for timestep in (float(v) for v in args.timesteps.split(",")):
        for n in (int(v) for v in args.sizes.split(",")):
            with tempfile.TemporaryDirectory() as scratch:
                timed = filled_arena(n, timestep, Path(scratch) / "timed")
                twin = filled_arena(n, timestep, Path(scratch) / "twin")
                assert timed.world.time == twin.world.time
                ours_s, bare_s = [], []
                for _ in range(args.rounds):
                    state, warmstart, control = recorded_controls(twin, args.seconds)
                    data = mujoco.MjData(twin.world.model)
                    started = time.process_time()
                    states, _ = rollout.rollout(
                        twin.world.model, data, state[None], control[None],
                        initial_warmstart=warmstart[None],
                    )  # fmt: skip
                    bare_s.append(time.process_time() - started)
                    ours_s.append(time_ours(timed, args.seconds))
                    # the same physics, bit for bit: bare and ours both end where the twin is
                    end = physics_state(twin.world)
                    assert np.array_equal(states[0, -1], end), "bare is not the same physics"
                    assert np.array_equal(physics_state(timed.world), end), "nor ours"
                timed.close()
                twin.close()
            ours_m, bare_m = statistics.median(ours_s), statistics.median(bare_s)
            paired = sorted(o / b for o, b in zip(ours_s, bare_s, strict=True))
            quartiles = statistics.quantiles(paired, n=4) if len(paired) > 1 else paired * 3
            print(
                f"{timestep * 1000:4g}ms {n:7d} {args.seconds / ours_m:10.2f} "
                f"{args.seconds / bare_m:10.2f} {ours_m / bare_m:11.3f} "
                f"{statistics.median(paired):10.3f}   {quartiles[0]:.3f}–{quartiles[2]:.3f}"
            )


if __name__ == "__main__":
    started = time.perf_counter()
    main()
    print(f"\n({time.perf_counter() - started:.0f} s)")
