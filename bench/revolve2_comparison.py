"""The standard 30 s spider evaluation, ours against Revolve2 1.2.4's (issue 23, item 4;
target: ours ≥ 20× faster on the same machine).

Each side runs its own standard evaluation with its own defaults:

* **Revolve2 1.2.4** (installed by this script into a scratch venv with mujoco 2.3.7, the
  version its ``mujoco ^2.2.0`` pin resolves to): the ``spider_v1`` body of
  ``revolve2.standards.modular_robots_v1``, the CPG brain its examples use
  (``BrainCpgNetworkNeighborRandom``, weights drawn from a seeded PCG64 generator as
  ``make_rng(seed)`` makes it), on ``terrains.flat()``, ``simulate_scenes`` with
  ``LocalSimulator(headless=True)`` (one simulator, in-process) and
  ``make_standard_batch_parameters()`` (30 s), scored with ``fitness_functions.xy_displacement``.
* **Ours**: ``shared/robots/revolve/spider.yaml`` beside the checkout (Revolve's spider with
  its CPG weights) through `pyrevolve.experiment.evaluation.evaluate` with
  `SimulationSettings`' defaults (``worlds/plane.world``, 30 s, no grace time, its fitness and
  behavioural measures).

What a timed evaluation counts, on both sides: building the robot from its description
(Revolve2: body, brain and scene objects; ours: parsing the YAML), the model build (Revolve2
builds the scene's MJCF and compiles it on every evaluation, it has no cache; ours forks the
body's compiled world from the process's cache, the default, or builds it when the cache is
emptied first, the "cache off" row), the 30 s simulation with its controller ticks and pose
samples, and the fitness (ours also the behavioural measures). Process start and imports are
not in these rows; the "fresh process" rows count them: a new interpreter that imports its
framework, runs one evaluation and exits, timed from outside (wall, and the child's CPU time).

The rounds are interleaved: each round runs one Revolve2 evaluation in a long-lived worker
process of the scratch venv (warmed up by untimed evaluations), with 3 of each of ours (in
this process) before it and 3 after; and the same for the parts below. Every figure is the
CPU time of the process that ran it (``time.process_time``, all its threads), with the wall
time beside it; each ratio is the median of the per-round ratios.

Where the time goes: per round, each side's engine alone (its compiled model stepped by
MuJoCo replaying the very controls its brain produced, checked to end bitwise where the
evaluation ended; Revolve2: ``mj_step(nstep)`` between control changes, ours:
``mujoco.rollout``) and Revolve2's scene → MjModel build alone; after the rounds, timers
around each side's parts (Revolve2's step loop, brain ticks, state copies and build;
`evolution.breakdown` for ours). ``--profile`` adds a cProfile of one Revolve2 evaluation and
Revolve2's model stepped on our mujoco (its MJCF and recorded controls), against its own.

    python bench/revolve2_comparison.py [--rounds 7] [--venv PATH] [--profile]

``--venv PATH`` keeps the venv (created there if missing, completed with pip if a pinned
package is missing or of another version); without it the venv is made in a temporary folder
and removed afterwards. ``--python`` names the interpreter a new venv is made from (mujoco
2.3.7 has wheels up to Python 3.11).
"""

from __future__ import annotations

import argparse
import collections
import contextlib
import json
import os
import resource
import statistics
import subprocess
import sys
import sysconfig
import tempfile
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
SPIDER = ROOT.parent / "shared" / "robots" / "revolve" / "spider.yaml"
PINS = {
    "revolve2-modular-robot-simulation": "1.2.4",
    "revolve2-mujoco-simulator": "1.2.4",
    "revolve2-standards": "1.2.4",
    "mujoco": "2.3.7",
}
ROWS = (
    "Revolve2",
    "ours",
    "ours, cache off",
    "Revolve2, engine alone",
    "ours, engine alone",
    "Revolve2, model build alone",
    "Revolve2, fresh process",
    "ours, fresh process",
)
SEED = 42  # of Revolve2's CPG weights (as in shared/reference/revolve2.md's runs)
ROUNDS = 7


# --- the Revolve2 side (runs in the scratch venv's interpreter: stdlib, numpy, revolve2) ---


def _revolve2_scene(seed: int) -> tuple[Any, Any]:
    """Revolve2's standard spider with its random CPG brain, alone on flat ground."""
    import numpy as np
    from revolve2.modular_robot import ModularRobot
    from revolve2.modular_robot.brain.cpg import BrainCpgNetworkNeighborRandom
    from revolve2.modular_robot_simulation import ModularRobotScene
    from revolve2.standards import modular_robots_v1, terrains

    body = modular_robots_v1.spider_v1()
    rng = np.random.Generator(np.random.PCG64(seed))  # = revolve2.experimentation make_rng
    robot = ModularRobot(body, BrainCpgNetworkNeighborRandom(body=body, rng=rng))
    scene = ModularRobotScene(terrain=terrains.flat())
    scene.add_robot(robot)
    return robot, scene


def revolve2_evaluation(seed: int = SEED) -> tuple[float, int]:
    """One standard Revolve2 evaluation: (xy displacement, number of samples)."""
    from revolve2.modular_robot_simulation import simulate_scenes
    from revolve2.simulators.mujoco_simulator import LocalSimulator
    from revolve2.standards import fitness_functions
    from revolve2.standards.simulation_parameters import make_standard_batch_parameters

    robot, scene = _revolve2_scene(seed)
    states = simulate_scenes(
        simulator=LocalSimulator(headless=True),
        batch_parameters=make_standard_batch_parameters(),
        scenes=scene,
    )
    first = states[0].get_modular_robot_simulation_state(robot)
    last = states[-1].get_modular_robot_simulation_state(robot)
    return fitness_functions.xy_displacement(first, last), len(states)


def _revolve2_model(scene: Any) -> Any:
    """Revolve2's scene → MjModel (robot → multi-body system → URDF → MuJoCo → dm_control
    MJCF → XML → MjModel), as `simulate_scene` builds it."""
    from revolve2.simulators.mujoco_simulator._scene_to_model import scene_to_model
    from revolve2.standards.simulation_parameters import STANDARD_SIMULATION_TIMESTEP

    simulation_scene, _ = scene.to_simulation_scene()
    model, _ = scene_to_model(
        simulation_scene, STANDARD_SIMULATION_TIMESTEP, cast_shadows=False, fast_sim=False
    )
    return model


def timed(function: Callable[[], object]) -> dict[str, float]:
    """CPU and wall seconds of one call."""
    cpu, wall = time.process_time(), time.perf_counter()
    function()
    return {"cpu": time.process_time() - cpu, "wall": time.perf_counter() - wall}


class _Module:
    """A module with some of its functions replaced (for Revolve2's step loop, which calls
    ``mujoco.mj_step`` through its module global)."""

    def __init__(self, module: Any, **replaced: Any) -> None:
        self._module = module
        self.__dict__.update(replaced)

    def __getattr__(self, name: str) -> Any:
        return getattr(self._module, name)


@contextlib.contextmanager
def _patched(*replacements: tuple[Any, str, Any]) -> Iterator[None]:
    """``setattr(owner, name, value)`` for each, undone on leaving."""
    saved = [(owner, name, getattr(owner, name)) for owner, name, _ in replacements]
    for owner, name, value in replacements:
        setattr(owner, name, value)
    try:
        yield
    finally:
        for owner, name, value in saved:
            setattr(owner, name, value)


def _revolve2_parts() -> tuple[Any, Any, Any]:
    """Revolve2's step loop module, the simulator module that calls it, and the handler
    class that runs the brains."""
    from revolve2.modular_robot_simulation._modular_robot_simulation_handler import (
        ModularRobotSimulationHandler,
    )
    from revolve2.simulators.mujoco_simulator import _local_simulator
    from revolve2.simulators.mujoco_simulator import _simulate_scene as loop

    return loop, _local_simulator, ModularRobotSimulationHandler


class Revolve2Worker:
    """The Revolve2 side in its worker process. It starts with one untimed evaluation whose
    model, start and control changes (step, ctrl) it records, for the engine-alone replay."""

    def __init__(self, seed: int) -> None:
        import mujoco

        loop, _, handler = _revolve2_parts()
        self.seed = seed
        self.changes: list[tuple[int, Any]] = []
        self.steps = self.ticks = 0
        seen: dict[str, Any] = {}

        def forward(model: Any, data: Any) -> None:
            seen.update(model=model, data=data)
            mujoco.mj_forward(model, data)

        def step(model: Any, data: Any) -> None:
            if not self.changes or (self.changes[-1][1] != data.ctrl).any():
                self.changes.append((self.steps, data.ctrl.copy()))
            mujoco.mj_step(model, data)
            self.steps += 1

        handle = handler.handle

        def tick(*args: Any, **kwargs: Any) -> None:
            self.ticks += 1
            handle(*args, **kwargs)

        recorder = _Module(mujoco, mj_forward=forward, mj_step=step)
        with _patched((loop, "mujoco", recorder), (handler, "handle", tick)):
            self.fitness, self.samples = revolve2_evaluation(seed)
        self.model, self.final = seen["model"], seen["data"].qpos.copy()

    def evaluate(self) -> dict[str, Any]:
        """One timed standard evaluation (and whether it scored as the recorded one)."""
        fitness: list[float] = []
        times = timed(lambda: fitness.append(revolve2_evaluation(self.seed)[0]))
        return times | {"same": fitness == [self.fitness]}

    def build(self) -> dict[str, Any]:
        """Revolve2's scene → MjModel alone, as every evaluation does it."""
        _, scene = _revolve2_scene(self.seed)
        return timed(lambda: _revolve2_model(scene))

    def replay(self) -> dict[str, Any]:
        """The engine alone: the recorded run's model stepped in C from the same start,
        with the same control changes at the same steps."""
        times, data = replay(self.model, self.changes, self.steps)
        return times | {"exact": bool((data.qpos == self.final).all())}

    def export(self) -> dict[str, Any]:
        """The MJCF that Revolve2 compiles for this scene, and the recorded control changes
        (for stepping its model on another mujoco)."""
        import mujoco

        model = _revolve2_model(_revolve2_scene(self.seed)[1])
        with tempfile.TemporaryDirectory() as folder:
            path = Path(folder) / "scene.xml"
            mujoco.mj_saveLastXML(str(path), model)  # the last XML compiled: this scene's
            xml = path.read_text()
        changes = [(step, ctrl.tolist()) for step, ctrl in self.changes]
        return {"xml": xml, "changes": changes, "steps": self.steps}

    def info(self) -> dict[str, Any]:
        """The versions, Revolve2's defaults as its compiled model has them, and what the
        recorded run did."""
        import importlib.metadata

        import mujoco
        from revolve2.standards.simulation_parameters import make_standard_batch_parameters

        model, parameters = self.model, make_standard_batch_parameters()
        return {
            "versions": {name: importlib.metadata.version(name) for name in PINS}
            | {"numpy": importlib.metadata.version("numpy")},
            "python": sys.version.split()[0],
            "timestep": model.opt.timestep,
            "integrator": mujoco.mjtIntegrator(model.opt.integrator).name,
            "cone": mujoco.mjtCone(model.opt.cone).name,
            "solver": mujoco.mjtSolver(model.opt.solver).name,
            "control_frequency": parameters.control_frequency,
            "sampling_frequency": parameters.sampling_frequency,
            "simulation_time": parameters.simulation_time,
            "sizes": _sizes(model),
            "steps": self.steps,
            "ticks": self.ticks,
            "samples": self.samples,
            "fitness": self.fitness,
            "seed": self.seed,
        }

    def breakdown(self, repeat: int = 3) -> dict[str, float]:
        """Where an evaluation's time goes: mean seconds in each part over ``repeat``
        evaluations, by ``perf_counter`` around Revolve2's functions (each timer adds about
        1 µs a call: some 30 ms to an evaluation, mostly to its 30,000 ``mj_step`` calls)."""
        import mujoco

        loop, simulator, handler = _revolve2_parts()
        spent: collections.Counter[str] = collections.Counter()

        def timer(function: Any, label: str) -> Any:
            def wrapped(*args: Any, **kwargs: Any) -> Any:
                start = time.perf_counter()
                try:
                    return function(*args, **kwargs)
                finally:
                    spent[label] += time.perf_counter() - start

            return wrapped

        engine = _Module(mujoco, mj_step=timer(mujoco.mj_step, "mj_step"))
        with _patched(
            (loop, "mujoco", engine),
            (loop, "scene_to_model", timer(loop.scene_to_model, "scene_to_model")),
            (loop, "SimulationStateImpl", timer(loop.SimulationStateImpl, "state copies")),
            (handler, "handle", timer(handler.handle, "brains")),
            (simulator, "simulate_scene", timer(simulator.simulate_scene, "simulate_scene")),
        ):
            for _ in range(repeat):
                timer(revolve2_evaluation, "evaluation")(self.seed)
        return {label: seconds / repeat for label, seconds in spent.items()}

    def profile(self, lines: int = 15) -> dict[str, Any]:
        """cProfile of one evaluation: the functions by own time, and the cumulative time of
        the parts that explain it."""
        import cProfile
        import io
        import pstats

        profiler = cProfile.Profile()
        profiler.runcall(revolve2_evaluation, self.seed)
        text = io.StringIO()
        stats = pstats.Stats(profiler, stream=text)
        stats.sort_stats("tottime").print_stats(lines)
        table = text.getvalue()
        for folder in {sysconfig.get_path("purelib"), sysconfig.get_path("stdlib")}:
            table = table.replace(folder + os.sep, "")  # paths relative to site-packages
        parts = {
            "simulate_scene": ("_simulate_scene.py", "simulate_scene"),
            "scene_to_model": ("_scene_to_model.py", "scene_to_model"),
            "brains (handler.handle)": ("_modular_robot_simulation_handler.py", "handle"),
            "SimulationStateImpl copies": ("_simulation_state_impl.py", "__init__"),
        }
        cumulative = {"total": stats.total_tt}  # type: ignore[attr-defined]
        for (path, _, name), row in stats.stats.items():  # type: ignore[attr-defined]
            calls, total = row[1], row[3]
            for label, (file, function) in parts.items():
                if path.endswith(file) and name == function:
                    cumulative[label] = total
            if name == "<built-in method mujoco._functions.mj_step>":
                cumulative[f"mj_step ({calls} calls, own time)"] = row[2]
        return {"table": table.strip("\n"), "cumulative": cumulative}


def replay(model: Any, changes: list[tuple[int, Any]], steps: int) -> tuple[dict[str, float], Any]:
    """Step ``model`` from its start for ``steps`` steps, ``mj_step(nstep)`` between the
    control changes (step, ctrl); returns the CPU and wall seconds, and the data."""
    import mujoco

    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    ends = [step for step, _ in changes[1:]] + [steps]
    cpu, wall = time.process_time(), time.perf_counter()
    for (start, ctrl), end in zip(changes, ends, strict=True):
        data.ctrl[:] = ctrl
        mujoco.mj_step(model, data, end - start)
    return {"cpu": time.process_time() - cpu, "wall": time.perf_counter() - wall}, data


def _sizes(model: Any) -> str:
    return (
        f"{model.nbody} bodies, {model.njnt} joints, {model.ngeom} geoms, {model.nu} actuators, "
        f"nv {model.nv}"
    )


def serve_revolve2(seed: int) -> None:
    """``--revolve2-worker``: answer one JSON line per command line on stdin."""
    worker = Revolve2Worker(seed)
    commands = {
        "evaluate": worker.evaluate,
        "build": worker.build,
        "replay": worker.replay,
        "breakdown": worker.breakdown,
        "export": worker.export,
        "info": worker.info,
        "profile": worker.profile,
    }
    print("ready", flush=True)
    for line in sys.stdin:
        print(json.dumps(commands[line.strip()]()), flush=True)


def once(side: str, seed: int) -> None:
    """``--once SIDE``: import the framework, run one evaluation, print its times (a fresh
    process's row)."""
    start = time.perf_counter()
    if side == "revolve2":
        import revolve2.modular_robot_simulation
        import revolve2.simulators.mujoco_simulator
        import revolve2.standards  # noqa: F401

        imported = time.perf_counter()
        revolve2_evaluation(seed)
    else:
        from pyrevolve.experiment.evaluation import evaluate

        imported = time.perf_counter()
        evaluate(SPIDER.read_text(), _our_settings())
    print(json.dumps({"imports": imported - start, "evaluation": time.perf_counter() - imported}))


# --- our side, and the benchmark ---


def _our_settings() -> Any:
    """`SimulationSettings`' defaults, with the repository's world and models paths."""
    from pyrevolve.experiment.evaluation import SimulationSettings

    return SimulationSettings(
        world=str(ROOT / "worlds" / "plane.world"), model_path=(str(ROOT / "models"),)
    )


def ensure_venv(path: Path, python: str) -> Path:
    """The venv at ``path`` with the pinned packages (created or completed with pip)."""
    interpreter = path / "bin" / "python"
    if not interpreter.exists():
        made = subprocess.run([python, "-m", "venv", str(path)], capture_output=True, text=True)
        if made.returncode != 0:
            tail = made.stderr.strip().splitlines()[-1:] or ["(no output)"]
            raise SystemExit(f"{path}: {python} -m venv failed: {tail[0]}")
    probe = (
        "import importlib.metadata as m, json, sys\n"
        "def v(n):\n"
        "    try: return m.version(n)\n"
        "    except m.PackageNotFoundError: return None\n"
        "print(json.dumps({n: v(n) for n in sys.argv[1:]}))"
    )
    found = json.loads(
        subprocess.run(
            [str(interpreter), "-c", probe, *PINS], check=True, capture_output=True, text=True
        ).stdout
    )
    print(f"Revolve2 venv: {path}", end="", flush=True)
    if found != PINS:
        start = time.perf_counter()
        pins = [f"{name}=={version}" for name, version in PINS.items()]
        done = subprocess.run(
            [str(interpreter), "-m", "pip", "install", "-q", *pins],
            capture_output=True,
            text=True,
        )
        if done.returncode != 0:
            tail = done.stderr.strip().splitlines()[-1:] or ["(no output)"]
            raise SystemExit(f"{path}: pip could not install {' '.join(pins)}: {tail[0]}")
        print(f" (pip installed {' '.join(pins)} in {time.perf_counter() - start:.0f} s)", end="")
    print()
    return interpreter


def _child_env() -> dict[str, str]:
    """The environment of a Revolve2 process: without our sources on its path."""
    return {key: value for key, value in os.environ.items() if key != "PYTHONPATH"}


class Revolve2Process:
    """`serve_revolve2` in the venv's interpreter, for rounds interleaved with ours."""

    def __init__(self, interpreter: Path, errors: Any, seed: int):
        self.process = subprocess.Popen(
            [str(interpreter), __file__, "--revolve2-worker", "--seed", str(seed)],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=errors,
            text=True,
            env=_child_env(),
        )
        self.errors = errors
        if self._line() != "ready":
            raise SystemExit(f"the Revolve2 worker did not start: {self._stderr_tail()}")

    def _line(self) -> str:
        assert self.process.stdout is not None
        return self.process.stdout.readline().strip()

    def _stderr_tail(self) -> str:
        self.errors.flush()
        lines = Path(self.errors.name).read_text().strip().splitlines()
        return lines[-1] if lines else f"exit status {self.process.poll()}"

    def ask(self, command: str) -> dict[str, Any]:
        assert self.process.stdin is not None
        self.process.stdin.write(command + "\n")
        self.process.stdin.flush()
        answer = self._line()
        if not answer:
            raise SystemExit(f"the Revolve2 worker stopped at {command!r}: {self._stderr_tail()}")
        return json.loads(answer)

    def close(self) -> None:
        if self.process.stdin is not None:
            self.process.stdin.close()
        self.process.wait(timeout=60)


def fresh(command: list[str], env: dict[str, str]) -> dict[str, float]:
    """A fresh process's wall and CPU time (its user + system time, from ``getrusage``), and
    its own import and evaluation wall times."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True, env=env)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        tail = done.stderr.strip().splitlines()[-1:] or ["(no output)"]
        raise SystemExit(f"{' '.join(command)}: {tail[0]}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return {"wall": wall, "cpu": cpu, **json.loads(done.stdout.strip().splitlines()[-1])}


def around(
    theirs: Callable[[], dict[str, Any]],
    ours: dict[str, Callable[[], dict[str, float]]],
    rows: dict[str, list[dict[str, float]]],
    repeat: int = 3,
) -> dict[str, Any]:
    """Revolve2's measurement once, between two halves of ``2 * repeat`` runs of each of
    ours (a Revolve2 evaluation lasts 20 of ours, and the load on a shared machine drifts
    meanwhile): appends the mean of each of ours to ``rows``, returns Revolve2's answer."""
    runs: dict[str, list[dict[str, float]]] = {label: [] for label in ours}
    for label, function in ours.items():
        runs[label] += [function() for _ in range(repeat)]
    answer = theirs()
    for label, function in ours.items():
        runs[label] += [function() for _ in range(repeat)]
    for label, values in runs.items():
        rows[label].append({key: statistics.mean(v[key] for v in values) for key in values[0]})
    return answer


def median(values: list[float]) -> float:
    return statistics.median(values)


def engine_versions(revolve2: Revolve2Process, rounds: int = 3) -> tuple[float, float]:
    """Revolve2's model and controls stepped on its mujoco and on ours, interleaved: median
    µs of CPU per step on each."""
    import mujoco

    exported = revolve2.ask("export")
    model = mujoco.MjModel.from_xml_string(exported["xml"])
    changes, steps = exported["changes"], exported["steps"]
    theirs, ours = [], []
    for _ in range(rounds):
        theirs.append(revolve2.ask("replay")["cpu"])
        ours.append(replay(model, changes, steps)[0]["cpu"])
    return 1e6 * median(theirs) / steps, 1e6 * median(ours) / steps


def run(interpreter: Path, rounds: int, profile: bool, seed: int) -> None:
    import mujoco

    from _common import StealMeter, machine_note
    from evolution import SETTINGS, BareRollout, breakdown
    from pyrevolve.experiment import evaluation
    from pyrevolve.experiment.evaluation import evaluate

    settings = _our_settings()
    assert settings == SETTINGS  # what BareRollout and breakdown evaluate with
    if not SPIDER.is_file():
        raise SystemExit(f"{SPIDER}: not found (the shared folder beside the checkout)")
    job = SPIDER.read_text()
    print(f"machine: {machine_note()}")
    first = evaluate(job, settings)
    assert first.status == "ok", first.message
    bare = BareRollout([job], threads=1)

    def uncached() -> None:
        evaluation._body_worlds.clear()
        evaluate(job, settings)

    rows: collections.defaultdict[str, list[dict[str, float]]] = collections.defaultdict(list)
    checks = {"same fitness": True, "exact replays": True}
    r2_env, ours_once = _child_env(), [sys.executable, __file__, "--once", "ours"]
    r2_once = [str(interpreter), __file__, "--once", "revolve2", "--seed", str(seed)]
    with tempfile.NamedTemporaryFile("w+", suffix=".log") as errors:
        revolve2 = Revolve2Process(interpreter, errors, seed)
        try:
            info = revolve2.ask("info")
            for command in ("evaluate", "build", "replay"):
                revolve2.ask(command)  # warm, untimed
            with StealMeter() as steal:
                for _ in range(rounds):
                    answer = around(
                        lambda: revolve2.ask("evaluate"),
                        {
                            "ours": lambda: timed(lambda: evaluate(job, settings)),
                            "ours, cache off": lambda: timed(uncached),
                        },
                        rows,
                    )
                    rows["Revolve2"].append(answer)
                    checks["same fitness"] &= answer["same"]
                    answer = around(
                        lambda: revolve2.ask("replay"),
                        {"ours, engine alone": lambda: timed(bare.run)},
                        rows,
                    )
                    rows["Revolve2, engine alone"].append(answer)
                    checks["exact replays"] &= answer["exact"] and bare.replays_exactly()
                    rows["Revolve2, model build alone"].append(revolve2.ask("build"))
                    answer = around(
                        lambda: fresh(r2_once, r2_env),
                        {"ours, fresh process": lambda: fresh(ours_once, dict(os.environ))},
                        rows,
                        repeat=1,
                    )
                    rows["Revolve2, fresh process"].append(answer)
            parts = revolve2.ask("breakdown")
            profiled = revolve2.ask("profile") if profile else {}
            if profile:
                profiled["versions"] = engine_versions(revolve2)
        finally:
            revolve2.close()
    report(info, bare.models[0], rows, checks, first.fitness)
    print(f"  during the rounds: {steal}")
    report_revolve2_parts(parts)
    print("\nours, where one evaluation's time goes (evolution.breakdown, 5 × 3 evaluations):")
    breakdown(repeat=3, jobs=[job] * 5)
    if profiled:
        old, new = profiled["versions"]
        print(
            f"\nRevolve2's spider_v1 MJCF, its recorded controls replayed, 3 interleaved rounds: "
            f"mujoco {info['versions']['mujoco']} {old:.1f} µs CPU per step, mujoco "
            f"{mujoco.__version__} {new:.1f} µs"
        )
        print("\nRevolve2, cProfile of one evaluation (the profiler's own overhead included):")
        for label, seconds in profiled["cumulative"].items():
            print(f"  {label:40s} {seconds:7.3f} s")
        print(profiled["table"])


def report(
    info: dict[str, Any],
    model: Any,
    rows: dict[str, list[dict[str, float]]],
    checks: dict[str, bool],
    our_fitness: float | None,
) -> None:
    """The defaults, the medians and the ratios."""
    import importlib.metadata

    import mujoco

    from evolution import SETTINGS

    versions = ", ".join(f"{name} {version}" for name, version in info["versions"].items())
    print(f"Revolve2 side: Python {info['python']}, {versions}")
    numpy = importlib.metadata.version("numpy")
    print(f"our side: Python {sys.version.split()[0]}, mujoco {mujoco.__version__}, numpy {numpy}")
    steps = round(SETTINGS.evaluation_time / model.opt.timestep)
    options = (
        f"{mujoco.mjtIntegrator(model.opt.integrator).name}, "
        f"{mujoco.mjtCone(model.opt.cone).name}, {mujoco.mjtSolver(model.opt.solver).name}"
    )
    print("defaults:")
    print(
        f"  Revolve2: timestep {info['timestep']:g} s ({info['integrator']}, {info['cone']}, "
        f"{info['solver']}), control {info['control_frequency']:g} Hz, sampling "
        f"{info['sampling_frequency']:g} Hz, {info['simulation_time']:g} s = {info['steps']} "
        f"steps, {info['ticks']} brain ticks, {info['samples']} samples; spider_v1: "
        f"{info['sizes']}"
    )
    print(
        f"  ours: timestep {model.opt.timestep:g} s ({options}), control "
        f"{SETTINGS.controller_update_rate:g} Hz, sampling {SETTINGS.pose_update_frequency:g} "
        f"Hz, {SETTINGS.evaluation_time:g} s = {steps} steps; spider.yaml: {_sizes(model)}"
    )
    print(
        f"  fitness: Revolve2 xy displacement {info['fitness']:.4f} m (CPG seed "
        f"{info['seed']}); ours {SETTINGS.fitness} {our_fitness:.5f}; the same in every "
        f"round: {checks['same fitness']}"
    )
    rounds = len(rows["ours"])
    print(
        f"{rounds} interleaved rounds, median CPU s (wall s) per 30 s evaluation (ours: each "
        "round's mean of 6 runs, 3 before and 3 after Revolve2's; fresh processes 1 + 1):"
    )
    for label in ROWS:
        values = rows[label]
        cpu = median([v["cpu"] for v in values])
        wall = median([v["wall"] for v in values])
        extra = ""
        if "imports" in values[0]:
            extra = (
                f"; inside: imports {median([v['imports'] for v in values]):.3f} s, the "
                f"evaluation {median([v['evaluation'] for v in values]):.3f} s wall"
            )
        elif "engine" in label:
            n = steps if label.startswith("ours") else info["steps"]
            extra = f"; {1e6 * cpu / n:.1f} µs per step"
        print(f"  {label:28s} {cpu:7.3f} ({wall:.3f}){extra}")
    exact = checks["exact replays"]
    print(f"  the engine-alone replays end bitwise where the evaluations end: {exact}")
    print("Revolve2 / ours, median of the per-round ratios, CPU (wall):")
    pairs = [
        ("standard evaluation (our default: body-world cache on)", "Revolve2", "ours", True),
        ("standard evaluation, our body-world cache off", "Revolve2", "ours, cache off", True),
        ("fresh process, one evaluation", "Revolve2, fresh process", "ours, fresh process", False),
        ("engine alone", "Revolve2, engine alone", "ours, engine alone", False),
        ("Revolve2's evaluation / our engine alone", "Revolve2", "ours, engine alone", False),
    ]
    for label, theirs, ours, target in pairs:
        cpu = [a["cpu"] / b["cpu"] for a, b in zip(rows[theirs], rows[ours], strict=True)]
        wall = [a["wall"] / b["wall"] for a, b in zip(rows[theirs], rows[ours], strict=True)]
        each = ", ".join(f"{r:.1f}" for r in cpu)
        print(
            f"  {label}: {median(cpu):.1f}× ({median(wall):.1f}×); rounds {each}"
            + ("; target ≥ 20×" if target else "")
        )
    print("  share of the evaluation's CPU time in the engine alone:")
    for label, engine in (
        ("Revolve2", "Revolve2, engine alone"),
        ("ours", "ours, engine alone"),
        ("ours, cache off", "ours, engine alone"),
    ):
        shares = [e["cpu"] / t["cpu"] for t, e in zip(rows[label], rows[engine], strict=True)]
        print(f"    {label}: {100 * median(shares):.1f} %")


def report_revolve2_parts(parts: dict[str, float]) -> None:
    """Revolve2's breakdown: its parts, the step loop's own Python and the rest."""
    total, loop = parts["evaluation"], parts["simulate_scene"]
    inside = ("scene_to_model", "mj_step", "brains", "state copies")
    rows = {
        "evaluation": total,
        "mj_step (30,000 calls)": parts["mj_step"],
        "brain ticks (handler.handle, 599)": parts["brains"],
        "scene → MjModel (scene_to_model)": parts["scene_to_model"],
        "state copies (SimulationStateImpl, 750)": parts["state copies"],
        "step loop's own Python (simulate_scene less the above)": loop
        - sum(parts[k] for k in inside),
        "robot, scene, batch and fitness (outside simulate_scene)": total - loop,
    }
    print("\nRevolve2, where one evaluation's time goes (perf_counter around its parts, 3 runs):")
    for label, seconds in rows.items():
        print(f"  {label:56s} {1e3 * seconds:8.1f} ms {100 * seconds / total:6.1f} %")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rounds", type=int, default=ROUNDS)
    parser.add_argument("--venv", type=Path, help="keep the Revolve2 venv here (reused)")
    parser.add_argument("--python", default=sys.executable, help="interpreter for a new venv")
    parser.add_argument("--profile", action="store_true", help="profile both sides too")
    parser.add_argument("--seed", type=int, default=SEED, help="of Revolve2's CPG weights")
    parser.add_argument("--revolve2-worker", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--once", choices=("revolve2", "ours"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.rounds < 1:
        parser.error(f"--rounds {args.rounds}: at least 1")
    if args.revolve2_worker:
        serve_revolve2(args.seed)
    elif args.once:
        once(args.once, args.seed)
    else:
        with tempfile.TemporaryDirectory(prefix="revolve2-") as scratch:  # the venv if no --venv
            venv = args.venv.resolve() if args.venv is not None else Path(scratch)
            run(ensure_venv(venv, args.python), args.rounds, args.profile, args.seed)


if __name__ == "__main__":
    main()
