"""A new body's world, built with the body-world cache off (issue 23, item 3; target: at most
3 % of a 30 s evaluation).

The build is everything `evaluate` does before its first physics step: the robot YAML read
into a RevolveBot, the body analysed and laid out, its SDF object model, the spec, the
compiled model, the world, its fork with the robot's brain and controller, and the robot
manager. The reference is the stepping time (controller ticks and pose samples included) of
the standard 30 s spider evaluation at the default 5 ms step, measured in the same run. Each
round times one such evaluation, then

* spider, babyC (32 modules) and a random 30-module body (a seeded direct-tree genotype):
  the median of several builds of each with the cache emptied and nothing remembered from
  earlier bodies (link inertials and part poses; the worst case), and "new body": that less
  what an evaluation of a cached body does before its first step (what the cache saves);
* a population: 20 different random bodies of 10 to 30 modules, each built once with the
  cache off, remembering what earlier bodies left (as a worker meets them): the mean build.

Medians of the rounds' ratios to the stepping time are printed; CPU time (process time).

``--before SRC`` times another source tree (e.g. the previous commit's, from ``git worktree
add``) in a process of its own with SRC first on the import path, in rounds interleaved with
ours, and prints after/before; both trees must build the same compiled models (every array
compared) and give the same 30 s spider evaluation, which is checked and printed.
``--stages`` prints where the builds' time goes, ``--profile`` a cProfile of babyC's.

    python bench/body_build.py [--rounds 7] [--builds 9]
    git worktree add /tmp/before HEAD && python bench/body_build.py --before /tmp/before/src
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import random
import statistics
import subprocess
import sys
import time
import warnings
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from _common import cpu_name, machine_note
from pyrevolve.experiment import evaluation
from pyrevolve.experiment.evaluation import SimulationSettings, evaluate
from pyrevolve.genotype.direct_tree.direct_tree_config import DirectTreeGenotypeConfig
from pyrevolve.genotype.direct_tree.direct_tree_random_generator import random_tree
from pyrevolve.simulation.world import World
from pyrevolve.software import describe, software_versions

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "experiments" / "examples" / "yaml"
SETTINGS = SimulationSettings(
    world=str(ROOT / "worlds" / "plane.world"),
    model_path=(str(ROOT / "models"),),
    evaluation_time=30.0,
)
TARGET = 0.03


def bodies() -> dict[str, str]:
    """The benchmark's robots as YAML: spider, babyC and a random 30-module body."""
    conf = DirectTreeGenotypeConfig(min_parts=30, max_parts=30, init_n_parts_mu=30, seed=2026)
    random30 = random_tree(conf, "bench30", rng=random.Random(2026)).develop()
    return {
        "spider": (EXAMPLES / "spider.yaml").read_text(),
        "babyC": (EXAMPLES / "babyC.yaml").read_text(),
        f"random {random30.size()} modules": random30.to_yaml(),
    }


def population(n: int = 20) -> list[str]:
    """``n`` different random bodies of 10 to 30 modules (seeded direct-tree genotypes)."""
    conf = DirectTreeGenotypeConfig(min_parts=10, max_parts=30, init_n_parts_mu=20, seed=7)
    rng = random.Random(7)
    return [random_tree(conf, f"bench{i}", rng=rng).develop().to_yaml() for i in range(n)]


def _forget() -> None:
    """Empty the body-world cache and what the builder remembers of earlier bodies (the
    link inertials, part poses, balanced tensors and slot frames; a tree without them has
    nothing to forget)."""
    from pyrevolve.revolve_bot import sdf_builder
    from pyrevolve.simulation import inertia

    evaluation._body_worlds.clear()
    for owner, name in (
        (sdf_builder, "_framed_poses"),
        (sdf_builder, "_inertials"),
        (sdf_builder, "_slot_frames"),
        (inertia, "_remembered"),
    ):
        memo = getattr(owner, name, None)
        if memo is not None:
            memo.clear()
    cached = getattr(sdf_builder, "_slot_frame", None)
    if hasattr(cached, "cache_clear"):
        cached.cache_clear()  # type: ignore[union-attr]


class _Stepping(Exception):
    """Raised at an evaluation's first step, to time what comes before it."""


def _time_to_first_step(robot_yaml: str) -> float:
    """CPU seconds `evaluate` takes until it starts stepping."""
    original = World.run_for

    def stop(world: World, seconds: float, **kwargs: Any) -> int:
        raise _Stepping

    World.run_for = stop  # type: ignore[method-assign]
    start = time.process_time()
    try:
        evaluate(robot_yaml, SETTINGS)
    except _Stepping:
        return time.process_time() - start
    finally:
        World.run_for = original  # type: ignore[method-assign]
    raise RuntimeError("the evaluation never stepped (rejected body?)")


def _stepping_time(robot_yaml: str) -> tuple[float, float | None]:
    """CPU seconds of a cached-body evaluation spent stepping (`World.run_for`), and its
    fitness."""
    spent = [0.0]
    original = World.run_for

    def timed(world: World, seconds: float, **kwargs: Any) -> int:
        start = time.process_time()
        try:
            return original(world, seconds, **kwargs)
        finally:
            spent[0] += time.process_time() - start

    World.run_for = timed  # type: ignore[method-assign]
    try:
        result = evaluate(robot_yaml, SETTINGS)
    finally:
        World.run_for = original  # type: ignore[method-assign]
    return spent[0], result.fitness


def measure_round(jobs: dict[str, str], builds: int, crowd: list[str]) -> dict[str, Any]:
    """One round: the spider evaluation's stepping time, then per body the median of
    ``builds`` builds with the cache off (nothing remembered) and of ``builds`` with it on,
    then the mean build of the ``crowd``'s bodies, one after another."""
    spider = jobs["spider"]
    evaluate(spider, SETTINGS)  # cached and warm
    stepping, fitness = _stepping_time(spider)
    out: dict[str, Any] = {"stepping": stepping, "fitness": fitness, "cold": {}, "warm": {}}
    for name, text in jobs.items():
        cold, warm = [], []
        for _ in range(builds):
            _forget()
            cold.append(_time_to_first_step(text))
            warm.append(_time_to_first_step(text))  # the same body again: from the cache
        out["cold"][name] = statistics.median(cold)
        out["warm"][name] = statistics.median(warm)
    crowd_times = []
    for text in crowd:
        evaluation._body_worlds.clear()
        crowd_times.append(_time_to_first_step(text))
    out["population"] = statistics.mean(crowd_times)
    evaluation._body_worlds.clear()
    return out


def model_digest(robot_yaml: str) -> str:
    """A digest of every array, size and option of the body world's compiled model."""
    from pyrevolve.revolve_bot import RevolveBot

    robot = RevolveBot()
    robot.load_yaml(robot_yaml)
    evaluation._body_worlds.clear()
    world = evaluation._body_world(robot, SETTINGS).world
    assert world is not None
    digest = hashlib.sha256()
    _digest(world.model, "", digest)
    return digest.hexdigest()


def _digest(value: Any, prefix: str, digest: Any) -> None:
    """Every array (its bytes) and number of a MuJoCo struct and its sub-structs, by name."""
    for name in sorted(dir(value)):
        if name.startswith("_"):
            continue
        item = getattr(value, name, None)
        if isinstance(item, np.ndarray):
            digest.update(f"{prefix}{name}{item.dtype.str}{item.shape}".encode() + item.tobytes())
        elif isinstance(item, float):
            digest.update(f"{prefix}{name}={item.hex()}".encode())
        elif isinstance(item, int | bytes | str):
            digest.update(f"{prefix}{name}={item!r}".encode())
        elif type(item).__module__.startswith("mujoco") and not callable(item):
            _digest(item, f"{prefix}{name}.", digest)


def crowd_items(crowd: list[str]) -> list[tuple[str, str]]:
    return [(f"population {i}", text) for i, text in enumerate(crowd)]


def serve() -> None:
    """The other tree's side of ``--before``: a line ``round BUILDS`` is answered with one
    round's figures, ``digests`` with the bodies' model digests (one line of JSON each)."""
    warnings.simplefilter("ignore")
    jobs, crowd = bodies(), population()
    print("ready", flush=True)
    for line in sys.stdin:
        command, *rest = line.split()
        if command == "digests":
            answer: Any = {
                name: model_digest(text) for name, text in [*jobs.items(), *crowd_items(crowd)]
            }
        else:
            answer = measure_round(jobs, int(rest[0]), crowd)
        print(json.dumps(answer), flush=True)


class OtherTree:
    def __init__(self, source: Path):
        env = {**os.environ, "PYTHONPATH": str(source.resolve())}
        self.process = subprocess.Popen(
            [sys.executable, __file__, "--serve"],
            env=env,
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            text=True,
            cwd=Path(__file__).parent,
        )
        if self.ask_line() != "ready":
            raise RuntimeError("the --before tree did not start")

    def ask_line(self, line: str | None = None) -> str:
        assert self.process.stdin is not None and self.process.stdout is not None
        if line is not None:
            self.process.stdin.write(line + "\n")
            self.process.stdin.flush()
        return self.process.stdout.readline().strip()

    def ask(self, line: str) -> Any:
        return json.loads(self.ask_line(line))

    def close(self) -> None:
        assert self.process.stdin is not None
        self.process.stdin.close()
        self.process.wait(timeout=60)


def report(label: str, rounds: list[dict[str, Any]], names: list[str]) -> dict[str, float]:
    stepping = statistics.median(r["stepping"] for r in rounds)
    print(
        f"{label}: 30 s spider evaluation, stepping: median {1e3 * stepping:.1f} ms CPU "
        f"over {len(rounds)} rounds (3 % of it: {30 * stepping:.2f} ms)"
    )
    medians = {}
    for name in names:
        cold = statistics.median(r["cold"][name] for r in rounds)
        new = statistics.median(r["cold"][name] - r["warm"][name] for r in rounds)
        share = statistics.median(r["cold"][name] / r["stepping"] for r in rounds)
        new_share = statistics.median(
            (r["cold"][name] - r["warm"][name]) / r["stepping"] for r in rounds
        )
        medians[name] = cold
        print(
            f"  {name:22s} build {1e3 * cold:6.2f} ms = {100 * share:5.2f} % "
            f"({'met' if share <= TARGET else 'not met'}); new body (cache off less on) "
            f"{1e3 * new:6.2f} ms = {100 * new_share:5.2f} %"
        )
    crowd = statistics.median(r["population"] for r in rounds)
    share = statistics.median(r["population"] / r["stepping"] for r in rounds)
    medians["population"] = crowd
    print(
        f"  {'20 random, 10-30 mod.':22s} build {1e3 * crowd:6.2f} ms = {100 * share:5.2f} % "
        f"({'met' if share <= TARGET else 'not met'}), mean per body"
    )
    return medians


def stages(jobs: dict[str, str], builds: int = 30) -> None:
    """Mean CPU µs of each stage of a build with nothing remembered (indented stages are
    inside the one above)."""
    import collections

    from pyrevolve.evolution.robot_manager import RobotManager
    from pyrevolve.revolve_bot import RevolveBot, analyzer, sdf_builder
    from pyrevolve.revolve_bot.controllers.robot_controller import RobotController
    from pyrevolve.simulation import world as world_module

    spent: collections.defaultdict[str, float] = collections.defaultdict(float)
    parts = [
        (RevolveBot, "load_yaml", "load_yaml"),
        (evaluation, "_body_world", "body world (cache off)"),
        (sdf_builder.BodyLayout, "__init__", "  layout"),
        (analyzer, "analyze", "  analyze"),
        (sdf_builder, "robot_to_model", "  SDF object model"),
        (World, "__init__", "  World()"),  # (the trees before World.extended)
        (World, "extended", "  World.extended"),
        (world_module, "add_model", "    SDF model to spec"),
        (world_module, "add_model_fast", "    SDF model to spec"),
        (mujoco.MjSpec, "compile", "    compile"),
        (World, "fork", "fork"),
        (RobotController, "__init__", "  RobotController()"),
        (sdf_builder, "plugin_with_brain", "plugin with the brain"),
        (RobotManager, "__init__", "RobotManager()"),
    ]
    parts = [(owner, name, label) for owner, name, label in parts if hasattr(owner, name)]
    originals = []
    for owner, name, label in parts:
        function = getattr(owner, name)
        originals.append((owner, name, function))

        def wrapper(*args: Any, _f: Any = function, _label: str = label, **kwargs: Any) -> Any:
            start = time.process_time()
            try:
                return _f(*args, **kwargs)
            finally:
                spent[_label] += time.process_time() - start

        setattr(owner, name, wrapper)
    try:
        for name, text in jobs.items():
            for _ in range(3):
                _forget()
                _time_to_first_step(text)
            spent.clear()
            total = 0.0
            for _ in range(builds):
                _forget()
                total += _time_to_first_step(text)
            print(f"{name}: build {1e6 * total / builds:.0f} µs CPU (timers included), of which")
            for label in dict.fromkeys(label for _owner, _name, label in parts):
                print(f"  {label:30s} {1e6 * spent[label] / builds:7.0f} µs")
    finally:
        for owner, name, function in originals:
            setattr(owner, name, function)


def _build(round_: dict[str, Any], name: str) -> float:
    return float(round_["population"] if name == "population" else round_["cold"][name])


def profile(jobs: dict[str, str], name: str = "babyC", order: str = "tottime") -> None:
    import cProfile
    import pstats

    for _ in range(3):
        evaluation._body_worlds.clear()
        _time_to_first_step(jobs[name])
    profiler = cProfile.Profile()
    profiler.enable()
    for _ in range(50):
        evaluation._body_worlds.clear()
        _time_to_first_step(jobs[name])
    profiler.disable()
    pstats.Stats(profiler).sort_stats(order).print_stats(45)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--before", type=Path, help="another source tree (its src/) to time too")
    parser.add_argument("--rounds", type=int, default=7, help="interleaved rounds")
    parser.add_argument("--builds", type=int, default=9, help="builds of each body per round")
    parser.add_argument("--profile", action="store_true", help="profile a babyC build")
    parser.add_argument("--stages", action="store_true", help="time each stage of the builds")
    parser.add_argument("--serve", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.serve:
        serve()
        return
    warnings.simplefilter("ignore")  # babyC has no brain: its motors hold still
    jobs, crowd = bodies(), population()
    if args.profile:
        profile(jobs)
        return
    if args.stages:
        stages(jobs)
        return
    print(f"machine: {machine_note()}; {cpu_name()}")
    print(f"software: {describe(software_versions())}")
    other = OtherTree(args.before) if args.before is not None else None
    ours: list[dict[str, Any]] = []
    theirs: list[dict[str, Any]] = []
    try:
        for k in range(args.rounds + 1):  # the first round warms up and is not counted
            pair = [lambda: ours.append(measure_round(jobs, args.builds, crowd))]
            if other is not None:
                pair.append(lambda: theirs.append(other.ask(f"round {args.builds}")))
            for run in pair if k % 2 else pair[::-1]:
                run()
        same = None
        if other is not None:
            items = [*jobs.items(), *crowd_items(crowd)]
            same = {name: model_digest(text) for name, text in items} == other.ask("digests")
    finally:
        if other is not None:
            other.close()
    names = list(jobs)
    after = report("after" if other else "ours", ours[1:], names)
    if other is not None:
        before = report("before", theirs[1:], names)
        for name in [*names, "population"]:
            ratios = [
                _build(a, name) / _build(b, name) for a, b in zip(ours[1:], theirs[1:], strict=True)
            ]
            print(
                f"  {name:22s} after/before: median {statistics.median(ratios):.3f} "
                f"({1e3 * after[name]:.2f} against {1e3 * before[name]:.2f} ms)"
            )
        fitness = {r["fitness"] for r in ours + theirs}
        print(f"  compiled models identical in both trees (every array, 23 bodies): {same}")
        print(f"  the same spider fitness from both trees in every round: {len(fitness) == 1}")


if __name__ == "__main__":
    main()
