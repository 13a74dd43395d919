"""The per-step cost of a walking robot on the CPU (issue 13, item 5).

1. Profile: spider walking in the world `evaluate` builds (plane.world, 5 ms step), MuJoCo's own
   timers per phase (``mjcb_time``: libgomp's ``omp_get_wtime`` through ctypes, so the timer
   costs no Python call; Python's clock if libgomp is missing), with the settings before and
   after this item's changes; then contacts, constraint rows, Newton iterations and line-search
   evaluations per step, and the geom pairs that reach the narrow phase (a contact filter that
   applies MuJoCo's own bitmask rule and counts; MuJoCo 4 no longer reports its broad- and
   mid-phase pair counts in ``mjData``).
2. Speed-up, before against after in the same run (ratios of CPU time, interleaved rounds):
   bare ``mj_step`` replaying the controls a CPG gave, for spider, gecko and babyA, and the
   whole 30 s evaluation (`World.run_for` with the controller) of spider.
3. Gait check: for each robot, 20 random CPG weight sets (seed 2026), the displacement in 29 s
   after a 1 s settle, after against before: Pearson correlation (target >= 0.98) and median
   |relative change| (target < 5 %). Both are also compared with a tightly converged solution
   (solver tolerance 1e-10), which measures the default's own solver error, and the old
   settings with the robot started 1 µm higher show how far a negligible change moves a gait.

gecko and babyA have no brain in their YAML; they get a CPG with spider's controller
parameters (one weight per hinge and per coupled hinge pair).

    python bench/step_profile.py
    python bench/step_profile.py --candidates   # also the options tried and rejected
    python bench/step_profile.py --timesteps    # also the cold start's speed-up by timestep
    python bench/step_profile.py --sets 5 --quick  # a short smoke run
"""

from __future__ import annotations

import argparse
import copy
import ctypes
import ctypes.util
import statistics
import time
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import mujoco
import numpy as np

from _common import machine_note
from pyrevolve.experiment.evaluation import ROBOT_MODEL, SimulationSettings, _body_world
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.revolve_bot.brain import BrainCPG
from pyrevolve.revolve_bot.cpg_topology import cpg_topology
from pyrevolve.revolve_bot.sdf_builder import plugin_with_brain
from pyrevolve.simulation.compiler import COLD_START_TIMESTEP
from pyrevolve.simulation.world import World
from pyrevolve.software import describe, software_versions

ROOT = Path(__file__).resolve().parents[1]
YAML = ROOT / "experiments" / "examples" / "yaml"
ROBOTS = ("spider", "gecko", "babyA")
SETTINGS = SimulationSettings(
    world=str(ROOT / "worlds" / "plane.world"), model_path=(str(ROOT / "models"),)
)
DSBL = mujoco.mjtDisableBit
Tweak = Callable[[mujoco.MjOption], None]


def before(opt: mujoco.MjOption) -> None:
    """The settings before this item: warm-started solver, constraint islands on."""
    opt.disableflags &= ~(DSBL.mjDSBL_WARMSTART | DSBL.mjDSBL_ISLAND)


def after(opt: mujoco.MjOption) -> None:
    """The defaults now (what `World` compiles)."""


def reference(opt: mujoco.MjOption) -> None:
    """A tightly converged solution: the old settings with solver tolerance 1e-10."""
    before(opt)
    opt.tolerance = 1e-10


def on_before(**changes: object) -> Tweak:
    def tweak(opt: mujoco.MjOption) -> None:
        before(opt)
        for key, value in changes.items():
            if key in ("on", "off"):
                continue
            setattr(opt, key, value)
        opt.disableflags |= int(changes.get("on", 0))  # type: ignore[call-overload]

    return tweak


# options tried on top of the old settings (--candidates); the last one is a bound, not an
# option: robot geoms collide with the ground only, which breaks self_collide
CANDIDATES: dict[str, Tweak] = {
    "cold start only": on_before(on=DSBL.mjDSBL_WARMSTART),
    "islands off only": on_before(on=DSBL.mjDSBL_ISLAND),
    "tolerance 1e-6": on_before(tolerance=1e-6),
    "pyramidal cones": on_before(cone=mujoco.mjtCone.mjCONE_PYRAMIDAL),
    "CG solver": on_before(solver=mujoco.mjtSolver.mjSOL_CG),
    "PGS solver": on_before(solver=mujoco.mjtSolver.mjSOL_PGS),
    "sparse Jacobian": on_before(jacobian=mujoco.mjtJacobian.mjJAC_SPARSE),
    "no mid-phase": on_before(on=DSBL.mjDSBL_MIDPHASE),
}
GROUND_ONLY = "robot collides with ground only (bound)"


def robot(name: str) -> RevolveBot:
    bot = RevolveBot()
    bot.load_file(YAML / f"{name}.yaml")
    if not isinstance(bot.brain, BrainCPG):
        spider = RevolveBot()
        spider.load_file(YAML / "spider.yaml")
        hinges, pairs = cpg_topology(bot)
        assert isinstance(spider.brain, BrainCPG)
        bot._brain = BrainCPG(
            controller=dict(spider.brain.controller), weights=[0.5] * (len(hinges) + len(pairs))
        )
    return bot


def weight_sets(bot: RevolveBot, n: int, seed: int = 2026) -> list[list[float]]:
    assert isinstance(bot.brain, BrainCPG)
    rng = np.random.default_rng(seed)
    return [rng.uniform(0, 1, len(bot.brain.weights)).tolist() for _ in range(n)]


def evaluation_world(
    bot: RevolveBot, tweak: Tweak, settings: SimulationSettings = SETTINGS
) -> World:
    """The world `evaluate` steps for this robot (a fork of its body's world), ``tweak``ed."""
    body = _body_world(bot, settings)
    assert body.world is not None and body.plugin is not None
    world = body.world.fork(plugins={ROBOT_MODEL: [plugin_with_brain(body.plugin, bot)]})
    tweak(world.model.opt)  # the fork's own copy of the model
    return world


def ground_only(spec: mujoco.MjSpec) -> mujoco.MjSpec:
    """``spec`` with the robot's geoms colliding with the ground only (robot 2 -> 1 -> 2)."""
    for geom in spec.geoms:
        if geom.contype or geom.conaffinity:
            mine = geom.name.startswith(f"{ROBOT_MODEL}::")
            geom.contype, geom.conaffinity = (2, 1) if mine else (1, 2)
    return spec


def displacement(
    bot: RevolveBot,
    weights: list[float],
    tweak: Tweak,
    seconds: float,
    settings: SimulationSettings = SETTINGS,
) -> float:
    assert isinstance(bot.brain, BrainCPG)
    bot.brain.weights = list(weights)
    world = evaluation_world(bot, tweak, settings)
    world.run_for(1.0)
    start = world.model_pose(ROBOT_MODEL).position
    world.run_for(seconds)
    return (world.model_pose(ROBOT_MODEL).position - start).norm()


# --- 1. profile -----------------------------------------------------------------------------------


def _timer() -> tuple[object, float, str]:
    """A ``mjcb_time`` callback, its unit in µs, and what it is."""
    path = ctypes.util.find_library("gomp")
    if path:
        try:
            wtime = ctypes.CDLL(path).omp_get_wtime
            wtime.restype = ctypes.c_double
            return wtime, 1e6, "omp_get_wtime (C, wall clock)"
        except (OSError, AttributeError):
            pass
    return time.perf_counter, 1e6, "time.perf_counter (a Python call per timer: inflates phases)"


class Recording:
    """A robot's evaluation world after a 1 s settle, and the controls its CPG then set for
    ``seconds`` (the CPG is open loop: the same controls drive any variant of the physics)."""

    def __init__(
        self,
        name: str,
        seconds: float,
        seed: int = 2026,
        settings: SimulationSettings = SETTINGS,
    ):
        bot = robot(name)
        bot.brain.weights = weight_sets(bot, 1, seed)[0]  # type: ignore[union-attr]
        self.name = name
        self.world = evaluation_world(bot, after, settings)
        self.world.run_for(1.0)
        self.start = mujoco.MjData(self.world.model)
        mujoco.mj_copyData(self.start, self.world.model, self.world.data)
        self.steps_per_tick = round(0.125 / self.world.model.opt.timestep)
        self.controls: list[np.ndarray] = []
        remove = self.world.add_callback(lambda w: self.controls.append(w.data.ctrl.copy()), 0.125)
        self.world.run_for(seconds)
        remove()

    def model(self, tweak: Tweak) -> mujoco.MjModel:
        model = copy.copy(self.world.model)
        tweak(model.opt)
        return model

    def data(self, model: mujoco.MjModel) -> mujoco.MjData:
        data = mujoco.MjData(model)
        data.qpos[:], data.qvel[:], data.act[:] = self.start.qpos, self.start.qvel, self.start.act
        data.ctrl[:], data.qacc_warmstart[:] = self.start.ctrl, self.start.qacc_warmstart
        data.time = self.start.time
        return data

    @property
    def steps(self) -> int:
        return len(self.controls) * self.steps_per_tick

    def replay(self, model: mujoco.MjModel) -> float:
        """CPU seconds of bare ``mj_step`` over the recorded controls."""
        data = self.data(model)
        start = time.process_time()
        for ctrl in self.controls:
            mujoco.mj_step(model, data, nstep=self.steps_per_tick)
            data.ctrl[:] = ctrl
        return time.process_time() - start


def phase_profiles(rec: Recording, tweaks: list[Tweak], rounds: int) -> list[np.ndarray]:
    """µs per step of every MuJoCo timer, for each of ``tweaks``. The timers read the wall
    clock, so each 250 ms of the replay is run ``rounds`` times from the same state, the
    tweaks interleaved, and the least time of each timer is kept: a run the OS preempted does
    not count, and a machine shared with other jobs slows the tweaks alike."""
    callback, unit, _ = _timer()
    models = [rec.model(tweak) for tweak in tweaks]
    datas = [rec.data(model) for model in models]
    ticks = round(0.25 / (rec.steps_per_tick * models[0].opt.timestep))  # 250 ms of controls
    totals = [np.zeros(len(mujoco.mjTIMERSTRING)) for _ in tweaks]
    for first in range(0, len(rec.controls), ticks):
        controls = rec.controls[first : first + ticks]
        best = [np.full_like(total, np.inf) for total in totals]
        ends: list[mujoco.MjData] = list(datas)
        for _ in range(rounds):
            for k, (model, data) in enumerate(zip(models, datas, strict=True)):
                run = mujoco.MjData(model)
                mujoco.mj_copyData(run, model, data)
                for timer in run.timer:
                    timer.duration, timer.number = 0.0, 0
                mujoco.set_mjcb_time(callback)
                try:
                    for ctrl in controls:
                        mujoco.mj_step(model, run, nstep=rec.steps_per_tick)
                        run.ctrl[:] = ctrl
                finally:
                    mujoco.set_mjcb_time(None)
                best[k] = np.minimum(best[k], [t.duration * unit for t in run.timer])
                ends[k] = run  # every round of a tweak ends in the same state
        for total, least in zip(totals, best, strict=True):
            total += least
        datas = ends
    return [total / rec.steps for total in totals]


def step_counts(rec: Recording, tweak: Tweak) -> dict[str, float]:
    """Means per step: contacts, constraint rows, solver iterations, line-search evaluations,
    geom pairs reaching the narrow phase (robot-ground, robot-robot)."""
    model = rec.model(tweak)
    data = rec.data(model)
    mine = [name.startswith(f"{ROBOT_MODEL}::") for name in _geom_names(model)]
    pairs = {"robot-ground pairs": 0, "robot-robot pairs": 0}

    def bitmask(m: mujoco.MjModel, d: mujoco.MjData, g1: int, g2: int) -> int:
        # MuJoCo's own rule, so the simulation is unchanged
        pairs["robot-robot pairs" if mine[g1] and mine[g2] else "robot-ground pairs"] += 1
        ct1, ca1, ct2, ca2 = (
            m.geom_contype[g1],
            m.geom_conaffinity[g1],
            m.geom_contype[g2],
            m.geom_conaffinity[g2],
        )
        return int(not (ct1 & ca2) and not (ct2 & ca1))

    sums = dict.fromkeys(("ncon", "nefc", "iterations", "line search"), 0.0)
    mujoco.set_mjcb_contactfilter(bitmask)
    try:
        for ctrl in rec.controls:
            for _ in range(rec.steps_per_tick):
                mujoco.mj_step(model, data)
                niter = int(data.solver_niter[0])
                sums["ncon"] += data.ncon
                sums["nefc"] += data.nefc
                sums["iterations"] += niter
                sums["line search"] += sum(int(data.solver[i].neval) for i in range(niter))
            data.ctrl[:] = ctrl
    finally:
        mujoco.set_mjcb_contactfilter(None)
    sums.update(pairs)
    return {k: v / rec.steps for k, v in sums.items()}


def _geom_names(model: mujoco.MjModel) -> list[str]:
    return [model.geom(i).name for i in range(model.ngeom)]


def possible_self_pairs(model: mujoco.MjModel) -> int:
    """Robot geom pairs that bitmasks and MuJoCo's parent filter let collide."""
    names = _geom_names(model)
    robot = [g for g in range(model.ngeom) if names[g].startswith(f"{ROBOT_MODEL}::")]
    count = 0
    for i, g1 in enumerate(robot):
        for g2 in robot[i + 1 :]:
            b1, b2 = int(model.geom_bodyid[g1]), int(model.geom_bodyid[g2])
            related = b1 == b2 or model.body_parentid[b1] == b2 or model.body_parentid[b2] == b1
            masks = (model.geom_contype[g1] & model.geom_conaffinity[g2]) or (
                model.geom_contype[g2] & model.geom_conaffinity[g1]
            )
            count += bool(masks) and not related
    return count


def profile(rounds: int, seconds: float) -> None:
    rec = Recording("spider", seconds)
    model = rec.world.model
    print(
        f"spider walking ({model.nbody - 1} bodies, {model.ngeom} geoms, nv {model.nv}), "
        f"dt {model.opt.timestep * 1e3:g} ms, {rec.steps} steps after a 1 s settle; "
        f"timer: {_timer()[2]}"
    )
    columns = {"before": before, "after": after}
    timers = dict(zip(columns, phase_profiles(rec, list(columns.values()), rounds), strict=True))
    print(f"  MuJoCo timers, µs per step (each 250 ms: the least of {rounds} interleaved runs):")
    print(f"  {'':>18}{'before':>9}{'after':>9}{'share':>8}")
    total = timers["before"][mujoco.mjtTimer.mjTIMER_STEP]
    for i, label in enumerate(mujoco.mjTIMERSTRING):
        if i == mujoco.mjtTimer.mjTIMER_INVERSE:
            continue
        b, a = timers["before"][i], timers["after"][i]
        print(f"  {label.strip():>18}{b:9.2f}{a:9.2f}{100 * b / total:7.1f}%")
    counts = {k: step_counts(rec, t) for k, t in columns.items()}
    print("  per step (mean):")
    for key in counts["before"]:
        print(f"  {key:>18}{counts['before'][key]:9.2f}{counts['after'][key]:9.2f}")
    print(
        f"  robot geom pairs that may collide (bitmasks, parent filter): "
        f"{possible_self_pairs(model)}; of them reach the narrow phase per step: "
        f"{counts['before']['robot-robot pairs']:.2f}"
    )

    def no_contacts(opt: mujoco.MjOption) -> None:
        before(opt)
        opt.disableflags |= DSBL.mjDSBL_CONTACT

    variants = {"before": before, "after": after, "before, contacts off": no_contacts}
    models = {k: rec.model(t) for k, t in variants.items()}
    times: dict[str, list[float]] = {k: [] for k in variants}
    for _ in range(rounds):
        for k, m in models.items():
            times[k].append(rec.replay(m) / rec.steps * 1e6)
    print(
        "  CPU µs per step (bare mj_step, median of interleaved rounds): "
        + ", ".join(f"{k} {statistics.median(v):.2f}" for k, v in times.items())
    )


# --- 2. speed-up ----------------------------------------------------------------------------------


def replay_ratio(rec: Recording, base: Tweak, tweak: Tweak, rounds: int) -> tuple[float, float]:
    """(median of base/tweak CPU-time ratios over interleaved rounds, base µs per step)."""
    models = rec.model(base), rec.model(tweak)
    ratios, base_times = [], []
    for _ in range(rounds):
        t0 = rec.replay(models[0])
        t1 = rec.replay(models[1])
        ratios.append(t0 / t1)
        base_times.append(t0)
    return statistics.median(ratios), statistics.median(base_times) / rec.steps * 1e6


def speedups(recordings: list[Recording], rounds: int, seconds: float) -> None:
    print(f"speed-up, before / after, CPU time, median of {rounds} interleaved rounds:")
    for rec in recordings:
        ratio, base = replay_ratio(rec, before, after, rounds)
        print(
            f"  {rec.name:>7}: bare mj_step over {rec.steps} recorded steps: before "
            f"{base:.2f} µs per step, speed-up x{ratio:.3f}"
        )
    bot = robot("spider")
    bot.brain.weights = weight_sets(bot, 1)[0]  # type: ignore[union-attr]
    ratios = []
    for _ in range(rounds):
        times = []
        for tweak in (before, after):
            world = evaluation_world(bot, tweak)
            start = time.process_time()
            world.run_for(seconds)
            times.append(time.process_time() - start)
        ratios.append(times[0] / times[1])
    print(
        f"   spider: {seconds:g} s evaluation (World.run_for with its controller): "
        f"speed-up x{statistics.median(ratios):.3f}"
    )


# --- 3. gait check --------------------------------------------------------------------------------


def compare(values: list[float], base: list[float]) -> tuple[float, float, float]:
    """(Pearson r, median |relative change|, max |relative change|) of values against base."""
    a, b = np.array(values), np.array(base)
    rel = np.abs(a - b) / np.maximum(np.abs(b), 1e-9)
    return float(np.corrcoef(a, b)[0, 1]), float(np.median(rel)), float(rel.max())


def gait_line(label: str, values: list[float], base: list[float]) -> str:
    r, median, worst = compare(values, base)
    ok = "ok" if r >= 0.98 and median < 0.05 else "FAILS"
    return (
        f"    {label:>34}: r {r:.4f}, median |change| {100 * median:5.2f} %, max "
        f"{100 * worst:5.1f} %, median {np.median(values):.3f} m  {ok}"
    )


def gait_check(sets: int, seconds: float, candidates: bool, rounds: int) -> None:
    print(
        f"gait check: {sets} random CPG weight sets per robot (seed 2026), displacement in "
        f"{seconds:g} s after a 1 s settle; target r >= 0.98 and median |change| < 5 %"
    )
    for name in ROBOTS:
        bot = robot(name)
        weights = weight_sets(bot, sets)
        runs = {"before": before, "after": after, "reference (tolerance 1e-10)": reference}
        if candidates:
            runs.update(CANDIDATES)
        values = {k: [displacement(bot, w, t, seconds) for w in weights] for k, t in runs.items()}
        if candidates:
            values[GROUND_ONLY] = [ground_only_displacement(bot, w, seconds) for w in weights]
        b = values["before"]
        q = np.percentile(b, [25, 50, 75])
        print(f"  {name}: before median {q[1]:.3f} m, quartiles {q[0]:.3f}-{q[2]:.3f} m")
        print(gait_line("after against before", values["after"], b))
        ref = values["reference (tolerance 1e-10)"]
        print(gait_line("before against the reference", b, ref))
        print(gait_line("after against the reference", values["after"], ref))
        higher = replace(SETTINGS, z_start=SETTINGS.z_start + 1e-6)
        nudged = [displacement(bot, w, before, seconds, higher) for w in weights]
        print(gait_line("before, started 1 µm higher", nudged, b))
        if candidates:
            rec = Recording(name, 10.0)
            for label in [*CANDIDATES, GROUND_ONLY]:
                if label == GROUND_ONLY:
                    ratio = ground_only_ratio(rec, rounds)
                else:
                    ratio = replay_ratio(rec, before, CANDIDATES[label], rounds)[0]
                print(gait_line(label, values[label], b) + f", speed-up x{ratio:.3f}")


def ground_only_displacement(bot: RevolveBot, weights: list[float], seconds: float) -> float:
    assert isinstance(bot.brain, BrainCPG)
    bot.brain.weights = list(weights)
    world = evaluation_world(bot, after)
    ground_only(world.spec)  # the fork's own spec
    world._recompile()
    world._forward_after_recompile()
    before(world.model.opt)
    world.run_for(1.0)
    start = world.model_pose(ROBOT_MODEL).position
    world.run_for(seconds)
    return (world.model_pose(ROBOT_MODEL).position - start).norm()


def ground_only_ratio(rec: Recording, rounds: int) -> float:
    base = rec.model(before)
    other = ground_only(rec.world.spec.copy()).compile()
    before(other.opt)
    ratios = []
    for _ in range(rounds):
        t0 = rec.replay(base)
        t1 = rec.replay(other)
        ratios.append(t0 / t1)
    return statistics.median(ratios)


def warm(opt: mujoco.MjOption) -> None:
    opt.disableflags &= ~int(DSBL.mjDSBL_WARMSTART)


def cold(opt: mujoco.MjOption) -> None:
    opt.disableflags |= DSBL.mjDSBL_WARMSTART


def timestep_study(rounds: int, seconds: float) -> None:
    """Where the cold start pays: its speed-up over the warm start by timestep."""
    steps = (0.001, 0.002, 0.003, 0.004, 0.005, 0.008)
    print(
        f"cold start against warm start by timestep (bare mj_step over {seconds:g} s of "
        f"walking, CPU time, median of {rounds} interleaved rounds; {COLD_START_TIMESTEP * 1e3:g}"
        f" ms and longer start cold):"
    )
    for name in ROBOTS:
        cells = []
        for dt in steps:
            rec = Recording(name, seconds, settings=replace(SETTINGS, timestep=dt))
            cells.append(f"{dt * 1e3:g} ms x{replay_ratio(rec, warm, cold, rounds)[0]:.3f}")
        print(f"  {name:>7}: " + ", ".join(cells))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sets", type=int, default=20, help="weight sets per robot (20)")
    parser.add_argument("--rounds", type=int, default=7, help="interleaved timing rounds (7)")
    parser.add_argument("--candidates", action="store_true", help="also the rejected options")
    parser.add_argument("--quick", action="store_true", help="shorter runs (a smoke test)")
    parser.add_argument(
        "--timesteps", action="store_true", help="also the cold start's speed-up by timestep"
    )
    args = parser.parse_args()
    seconds = 3.0 if args.quick else 29.0
    print(f"machine: {machine_note()}")
    print(f"software: {describe(software_versions())}")
    profile(args.rounds, 3.0 if args.quick else 10.0)
    recordings = [Recording(name, 3.0 if args.quick else 10.0) for name in ROBOTS]
    speedups(recordings, args.rounds, 30.0 if not args.quick else 5.0)
    if args.timesteps:
        timestep_study(args.rounds, 3.0 if args.quick else 5.0)
    gait_check(args.sets, seconds, args.candidates, args.rounds)


if __name__ == "__main__":
    main()
