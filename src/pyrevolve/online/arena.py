"""Scheme C, the thesis and paper experiment: a managed population living in one world.

Robots are born into one running simulation, scored continuously on a sliding window of their
recent motion, chosen as parents by tournament among the evaluated ones and culled when they
fall behind the population, all on simulated time, as ``OnlineEvoManager.run_single`` did
(``ElteHupkes/tol-revolve`` at ``3ee67aba``, ``scripts/online-evolve/online_evolve.py``):

1. ``population_size`` valid random robots are queued and inserted one per
   ``insert_interval`` s (the queue is a stack: the last generated goes first, as Revolve's
   ``list.pop()``). While robots wait, no other rule runs.
2. A robot is dropped in the birth clinic (`rules.birth_position`), its lowest point
   ``drop_height`` above the ground. Every insertion counts as a birth, the first 15 too.
3. Each robot's pose is sampled every 1/``pose_update_frequency`` s into its `RobotManager`
   (the ``revolve_2016`` window by default); its fitness is ``online_old_revolve`` on it.
   A robot is *evaluated* once ``warmup_time + evaluation_time`` old.
4. Every ``birth_interval`` s, below ``population_limit`` robots: the run stops once
   ``birth_limit`` births happened; else two tournament winners among the evaluated robots mate,
   up to ``max_mating_attempts`` times, and the first child with a motor and no intersecting
   parts is queued.
5. Every ``death_interval`` s the evaluated robots that `rules.cull` picks are deleted.
6. Every ``log_interval`` s a fitness row per robot and a summary row are written.

The loop runs once per pose sample: its rule timers (`rules.Timer`) read the time of the
latest sample, as Revolve's read the latest pose update. Revolve polled the simulation every
0.1 s of *real* time, so its rules fired at times that depended on the machine; here they
fire at the first sample past their period, and a seed gives one run.

Records, as Revolve wrote them (column for column): ``robots.csv`` at each birth,
``poses.csv`` at each sample, ``fitness.csv`` and ``summary.csv`` every ``log_interval`` s,
``deaths.csv`` at each death.
"""

from __future__ import annotations

import csv
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from types import SimpleNamespace
from typing import IO, Any

from ..evolution import fitness as fitness_functions
from ..evolution import measures
from ..evolution.population.population import as_child
from ..evolution.robot_manager import WINDOWS, RobotManager
from ..genotype.random_streams import accepts_keyword, call_with_rng, rng_for
from ..revolve_bot.analyzer import analyze
from ..revolve_bot.brain.cpg import BrainCPG
from ..revolve_bot.brain.neural_network import BrainNN
from ..revolve_bot.sdf_builder import BodyLayout
from ..SDF.math import Vector3
from .rules import Timer, birth_position, cull, select_parents

__all__ = ["Arena", "ArenaResult", "ArenaSettings"]

ROBOTS_HEADER = [
    "run", "id", "t_birth", "parent1", "parent2", "nparts", "x", "y", "z",
    "extremity_count", "joint_count", "motor_count", "inputs", "outputs", "hidden", "conn",
]  # fmt: skip
POSES_HEADER = ["id", "sec", "nsec", "x", "y", "z", "battery_level"]
FITNESS_HEADER = [
    "run", "t_sim", "births", "robot_id", "age", "displacement", "vel", "dvel", "fitness",
]  # fmt: skip
SUMMARY_HEADER = ["run", "world_age", "robot_count", "part_count", "births", "deaths"]
DEATHS_HEADER = ["run", "world_age", "robot_id", "x", "y", "z"]
RECORDS = ("robots.csv", "poses.csv", "fitness.csv", "summary.csv", "deaths.csv")


@dataclass(frozen=True)
class ArenaSettings:
    """Every number of scheme C, with the defaults of the thesis runs (``birth_interval``
    defaults to warm-up + evaluation time, ``death_interval`` to twice that)."""

    population_size: int = 15
    population_limit: int = 30
    birth_limit: int = 3000
    tournament_size: int = 4
    max_mating_attempts: int = 5
    kill_fraction: float = 0.7
    evaluation_time: float = 12.0
    warmup_time: float = 3.0
    pose_update_frequency: float = 5.0
    insert_interval: float = 1.0
    birth_interval: float | None = None
    death_interval: float | None = None
    log_interval: float = 5.0
    birth_clinic_diameter: float = 4.0
    drop_height: float = 0.25
    min_drop_distance: float = 0.25
    generation_attempts: int = 100
    timestep: float = 0.003
    controller_update_rate: float = 8.0
    window: str = "revolve_2016"
    cull_cap: str = "world_order"
    area_uniform_clinic: bool = False

    def __post_init__(self) -> None:
        positive = (
            "evaluation_time", "pose_update_frequency", "insert_interval", "log_interval",
            "birth_clinic_diameter", "timestep", "controller_update_rate",
        )  # fmt: skip
        for name in positive:
            if not getattr(self, name) > 0:
                raise ValueError(f"online.{name}: must be positive, got {getattr(self, name)}")
        for name in ("birth_interval", "death_interval"):
            value = getattr(self, name)
            if value is not None and not value > 0:
                raise ValueError(f"online.{name}: must be positive, got {value}")
        for name in ("warmup_time", "drop_height", "min_drop_distance"):
            if getattr(self, name) < 0:
                raise ValueError(f"online.{name}: must not be negative, got {getattr(self, name)}")
        counts = ("population_size", "tournament_size", "max_mating_attempts",
                  "generation_attempts")  # fmt: skip
        for name in counts:
            if getattr(self, name) < 1:
                raise ValueError(f"online.{name}: must be at least 1, got {getattr(self, name)}")
        if self.population_limit < self.population_size:
            raise ValueError(
                f"online.population_limit: {self.population_limit} is below the population "
                f"size {self.population_size}"
            )
        if self.birth_limit < self.population_size:
            raise ValueError(
                f"online.birth_limit: {self.birth_limit} is below the population size "
                f"{self.population_size} (the first robots are births too)"
            )
        if self.population_limit < 2 * self.tournament_size + 1:
            raise ValueError(
                f"online.population_limit: {self.population_limit} leaves no room for two "
                f"tournaments of {self.tournament_size} and a child"
            )
        if not 0 < self.kill_fraction <= 1:
            raise ValueError(f"online.kill_fraction: must be in (0, 1], got {self.kill_fraction}")
        if self.window not in WINDOWS:
            raise ValueError(f"online.window: must be one of {', '.join(WINDOWS)}")
        if self.cull_cap not in ("world_order", "least_fit_first"):
            raise ValueError("online.cull_cap: must be world_order or least_fit_first")

    @property
    def births_every(self) -> float:
        return self.birth_interval or self.warmup_time + self.evaluation_time

    @property
    def deaths_every(self) -> float:
        return self.death_interval or 2 * self.births_every


@dataclass
class _Resident:
    """A robot living in the arena."""

    id: int  # the genotype's id, Revolve's robot id
    robot: Any  # RevolveBot; its own id names its model in the world
    genotype: Any
    manager: RobotManager
    parents: tuple[int, int] | None

    def fitness(self) -> float:
        return fitness_functions.online_old_revolve(self.manager)


@dataclass(frozen=True)
class ArenaResult:
    """How a run ended: births, deaths, the simulated time, and why it stopped."""

    births: int
    deaths: int
    time: float
    reason: str


class Arena:
    """One run of scheme C in its own World; the records go to ``output``.

    ``operators`` are an experiment's genotype operators (`GenotypeOperators`); every random
    choice draws from a stream named by ``seed`` and what it is for (a birth, a mating, ...),
    so a seed gives one run.
    """

    def __init__(
        self,
        settings: ArenaSettings,
        operators: Any,
        output: str | Path,
        *,
        seed: int,
        world: str | Path | None = None,
        model_path: tuple[str, ...] = (),
        run: int = 0,
        progress: Callable[[str], None] | None = None,
    ):
        from ..simulation.world import World

        self.settings = settings
        self.operators = operators
        self.seed = seed
        self.run_number = run
        self.progress = progress
        self.output = Path(output)
        self.output.mkdir(parents=True, exist_ok=True)
        for name in RECORDS:
            if (self.output / name).exists():  # never overwrite a run's records
                raise FileExistsError(
                    f"{self.output / name}: an arena's records are already there; "
                    "give the run another output folder"
                )
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            self.world = World(world, model_path=model_path, timestep=settings.timestep)
        self.conf = SimpleNamespace(
            evaluation_time=settings.evaluation_time,
            pose_update_frequency=settings.pose_update_frequency,
            warmup_time=settings.warmup_time,
        )
        self.residents: dict[str, _Resident] = {}
        self.queue: list[tuple[Any, Any, tuple[int, int] | None]] = []
        self.births = 0
        self.deaths = 0
        self.matings = 0
        self.next_id = 1
        self._files: list[IO[str]] = []
        self._robots = self._writer("robots.csv", ROBOTS_HEADER)
        self._poses = self._writer("poses.csv", POSES_HEADER)
        self._fitness = self._writer("fitness.csv", FITNESS_HEADER)
        self._summary = self._writer("summary.csv", SUMMARY_HEADER)
        self._deaths = self._writer("deaths.csv", DEATHS_HEADER)

    def _writer(self, name: str, header: list[str]) -> Any:
        handle = open(self.output / name, "w", newline="")  # noqa: SIM115 - closed in close()
        self._files.append(handle)
        writer = csv.writer(handle)
        writer.writerow(header)
        return writer

    def close(self) -> None:
        for handle in self._files:
            handle.close()
        self._files = []
        self.world.close()

    def __enter__(self) -> Arena:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- robots ----------------------------------------------------------------------------

    def _take_id(self) -> int:
        robot_id, self.next_id = self.next_id, self.next_id + 1
        return robot_id

    def _viable(self, genotype: Any) -> tuple[Any, Any] | None:
        """(robot, (body analysis, body layout)) when the genotype develops into a robot with
        a motor and no intersecting parts (Revolve's "no motors" and analyzer checks)."""
        robot = genotype.develop()
        if not robot.hinges():
            return None
        layout = BodyLayout(robot)  # laid out once, for the analyzer and the model
        analysis = analyze(robot, layout=layout)
        if analysis.has_intersections:
            return None
        return robot, (analysis, layout)

    def _random_robot(self) -> tuple[Any, Any]:
        ops = self.operators
        for _ in range(self.settings.generation_attempts):
            robot_id = self._take_id()
            rng = rng_for(self.seed, "genotype", robot_id)
            genotype = call_with_rng(ops.constructor, ops.conf, robot_id, rng=rng)
            viable = self._viable(genotype)
            if viable is not None:
                return genotype, viable
        raise RuntimeError(f"no valid random robot in {self.settings.generation_attempts} attempts")

    def _child(self, first: _Resident, second: _Resident) -> tuple[Any, Any] | None:
        """Revolve's attempt_mate, up to ``max_mating_attempts`` times: crossover, then
        mutation; the first viable child, or None (that birth slot is lost)."""
        ops = self.operators
        self.matings += 1
        for attempt in range(self.settings.max_mating_attempts):
            child_id = self.next_id
            key = (self.matings, attempt)
            parents = [first.genotype, second.genotype]
            extra = {"child_id": child_id} if accepts_keyword(ops.crossover, "child_id") else {}
            genotype = call_with_rng(
                ops.crossover,
                parents,
                ops.conf,
                ops.crossover_conf,
                rng=rng_for(self.seed, "crossover", *key),
                **extra,
            )
            genotype = as_child(genotype, child_id, parents)
            mutated = call_with_rng(
                ops.mutation, genotype, ops.mutation_conf, rng=rng_for(self.seed, "mutation", *key)
            )
            genotype = as_child(mutated if mutated is not None else genotype, child_id, [])
            viable = self._viable(genotype)
            if viable is not None:
                self._take_id()
                return genotype, viable
        return None

    def _birth(self, genotype: Any, viable: tuple[Any, Any], parents: tuple[int, int] | None):
        robot, (analysis, layout) = viable
        s = self.settings
        occupied = [
            (r.manager.last_position.x, r.manager.last_position.y) for r in self.residents.values()
        ]
        spot = birth_position(
            occupied,
            rng_for(self.seed, "clinic", self.births),
            clinic_diameter=s.birth_clinic_diameter,
            min_drop_distance=s.min_drop_distance,
            area_uniform=s.area_uniform_clinic,
        )
        z = -float(analysis.bounding_box.min.z) + s.drop_height
        name = str(robot.id)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # e.g. brains without a controller
            model = robot.to_sdf_model(
                Vector3(spot.x, spot.y, z), update_rate=s.controller_update_rate, layout=layout
            )
            self.world.insert_model(model, name=name)
        position = self.world.model_pose(name).position
        manager = RobotManager(self.conf, robot, position, self.world.time, window=s.window)
        self.residents[name] = _Resident(int(genotype.id), robot, genotype, manager, parents)
        self.births += 1
        self._robots.writerow(self._robot_row(int(genotype.id), robot, parents, position))

    def _robot_row(
        self, number: int, robot: Any, parents: tuple[int, int] | None, position: Vector3
    ) -> list:
        body = robot.measure_body()
        brain = robot.brain
        hidden = connections = 0
        if isinstance(brain, BrainCPG):
            connections = len(brain.weights)
        elif isinstance(brain, BrainNN):
            hidden = sum(1 for n in brain.neurons.values() if n.get("layer") == "hidden")
            connections = len(brain.connections)
        p1, p2 = parents if parents else ("", "")
        motors = len(robot.hinges())
        sensors = body.touch_sensor_count + body.brick_sensor_count
        return [
            self.run_number, number, self.world.time, p1, p2, body.absolute_size,
            position.x, position.y, position.z, body.extremities, body.hinge_count,
            motors, sensors, motors, hidden, connections,
        ]  # fmt: skip

    def _kill(self, resident: _Resident) -> None:
        name = str(resident.robot.id)
        last = resident.manager.last_position
        self.world.delete_model(name)
        del self.residents[name]
        self.deaths += 1
        self._deaths.writerow(
            [self.run_number, self.world.time, resident.id, last.x, last.y, last.z]
        )

    # -- the loop --------------------------------------------------------------------------

    def _sample(self) -> None:
        now = self.world.time
        for name, resident in self.residents.items():
            resident.manager.update(now, self.world.model_pose(name), self._poses)

    def _log(self) -> None:
        t = self.world.time
        for resident in self.residents.values():
            manager = resident.manager
            shift, _ = measures.displacement(manager)
            self._fitness.writerow([
                self.run_number, t, self.births, resident.id, manager.age(),
                shift.norm(), measures.velocity(manager),
                measures.displacement_velocity(manager), resident.fitness(),
            ])  # fmt: skip
        parts = sum(r.manager.size for r in self.residents.values())
        self._summary.writerow(
            [self.run_number, t, len(self.residents), parts, self.births, self.deaths]
        )

    def evaluated(self) -> list[_Resident]:
        return [r for r in self.residents.values() if r.manager.is_evaluated()]

    def run(self, *, max_time: float | None = None) -> ArenaResult:
        """Run until a birth is due after ``birth_limit`` births (``reason="birth limit"``), or
        for ``max_time`` simulated seconds (``"time limit"``). The cull always leaves two
        tournaments' worth of evaluated robots, so the population cannot die out."""
        s = self.settings
        for _ in range(s.population_size):
            genotype, viable = self._random_robot()
            self.queue.append((genotype, viable, None))
        insert_timer = Timer(s.insert_interval)
        timers = {
            "log": Timer(s.log_interval),
            "death": Timer(s.deaths_every),
            "birth": Timer(s.births_every),
        }
        period = 1.0 / s.pose_update_frequency
        genotype, viable, parents = self.queue.pop()
        self._birth(genotype, viable, parents)
        reason = ""
        while not reason:
            self.world.run_for(period)
            self._sample()
            now = self.world.time
            if max_time is not None and now >= max_time - 1e-9:
                reason = "time limit"
                break
            if self.queue:
                if insert_timer.due(now):
                    self._birth(*self.queue.pop())
                if self.queue:
                    continue
            if timers["log"].due(now):
                self._log()
            if timers["death"].due(now):
                for resident in cull(
                    self.evaluated(),
                    _Resident.fitness,
                    kill_fraction=s.kill_fraction,
                    population_limit=s.population_limit,
                    tournament_size=s.tournament_size,
                    cap=s.cull_cap,
                ):
                    self._kill(resident)
            if timers["birth"].due(now) and len(self.residents) < s.population_limit:
                if self.births >= s.birth_limit:
                    reason = "birth limit"
                    break
                pair = select_parents(
                    self.evaluated(),
                    s.tournament_size,
                    _Resident.fitness,
                    rng_for(self.seed, "parents", self.matings),
                )
                if pair is not None:
                    child = self._child(*pair)
                    if child is not None:
                        self.queue.append((*child, (pair[0].id, pair[1].id)))
            if self.progress is not None and timers["log"].last == now:
                self.progress(
                    f"t = {now:.1f} s: {len(self.residents)} robots, {self.births} births, "
                    f"{self.deaths} deaths"
                )
        for handle in self._files:
            handle.flush()
        return ArenaResult(self.births, self.deaths, self.world.time, reason)
