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

Records, as Revolve wrote them (column for column, `pyrevolve.online.records`): ``robots.csv``
at each birth, ``poses.csv`` at each sample, ``fitness.csv`` and ``summary.csv`` every
``log_interval`` s, ``deaths.csv`` at each death. A recorder (`ArenaRecorder`, e.g. the
experiment database) is told the same events.

Every ``snapshot_interval`` simulated seconds the arena writes a snapshot
(`pyrevolve.online.snapshots`); an `Arena` opened on a folder holding one goes on from it,
and the records of the finished run equal, byte for byte, those of a run never stopped.
A robot whose physics diverges (NaN or exploding state) is removed with cause ``diverged``
and the world goes on.

`Arena` is the machinery every scheme shares (births, deaths, samples, records, snapshots)
with scheme C's rules; `pyrevolve.online.meet.MeetArena` replaces the rules with scheme B's.
`arena_for` gives the class of a settings object.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path
from types import SimpleNamespace
from typing import Any, Protocol

from ..evolution import fitness as fitness_functions
from ..evolution import measures
from ..evolution.robot_manager import RobotManager
from ..genotype.random_streams import rng_for
from ..revolve_bot.brain.cpg import BrainCPG
from ..revolve_bot.brain.neural_network import BrainNN
from ..revolve_bot.sdf_builder import BodyLayout
from ..SDF.math import Pose, Vector3
from ..simulation.snapshot import capture_state, restore_state
from . import reproduction
from .records import HEADERS, CsvRecords, NullRecords
from .reproduction import Development
from .rules import Timer, birth_position, cull, select_parents
from .settings import ArenaSettings
from .snapshots import load_snapshot, read_identity, save_snapshot, write_identity

__all__ = [
    "Arena",
    "ArenaRecorder",
    "ArenaResult",
    "ArenaSettings",
    "Resident",
    "arena_for",
    "insert_robot",
    "rebuild_world",
]

LOCK = "arena.lock"  # held by the run writing the folder (its host and PID in it)
ROBOTS_HEADER = HEADERS["robots"]
POSES_HEADER = HEADERS["poses"]
FITNESS_HEADER = HEADERS["fitness"]
SUMMARY_HEADER = HEADERS["summary"]
DEATHS_HEADER = HEADERS["deaths"]


@dataclass(eq=False)
class Resident:
    """A robot living in the arena (or queued to be born, or dead but a queued child's
    parent)."""

    id: int  # the genotype's id, Revolve's robot id
    robot: Any  # RevolveBot; its own id names its model in the world
    genotype: Any
    manager: RobotManager
    parents: tuple[int, int] | None
    insert_at: Vector3  # where its model was inserted (to rebuild the world on resume)
    birth: int = 0  # its birth's number (1 for the first robot)
    best_fitness: float | None = None  # the best fitness logged so far
    lifespan: float | None = None  # scheme D: the age at which it dies

    @property
    def name(self) -> str:
        return str(self.robot.id)


Parents = tuple[Resident, Resident] | None


class ArenaRecorder(Protocol):
    """What else an arena tells its events to (the experiment database)."""

    def rewind(self, arena: Arena) -> None:
        """The arena starts (or resumes): forget what was recorded after its births and time."""

    def born(self, arena: Arena, resident: Resident) -> None: ...

    def died(self, arena: Arena, resident: Resident, cause: str) -> None: ...

    def logged(self, arena: Arena, rows: list[tuple[Resident, float]]) -> None:
        """A log interval: each living robot with its fitness now."""


@dataclass(frozen=True)
class ArenaResult:
    """How a run ended: births, deaths, the simulated time, and why it stopped."""

    births: int
    deaths: int
    time: float
    reason: str


class _NumberedRows:
    """A CSV writer that puts a robot's number (Revolve's robot id) in the first column,
    where `RobotManager` writes its model's name."""

    __slots__ = ("number", "writer")

    def __init__(self, writer: Any, number: int):
        self.writer, self.number = writer, number

    def writerow(self, row: list[Any]) -> Any:
        return self.writer.writerow([self.number, *row[1:]])


def insert_robot(world: Any, robot: Any, layout: Any, at: Vector3, update_rate: float) -> str:
    """Insert ``robot`` (laid out as ``layout``) into ``world`` at ``at``; its model's name."""
    name = str(robot.id)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # e.g. brains without a controller
        model = robot.to_sdf_model(at, update_rate=update_rate, layout=layout)
        world.insert_model(model, name=name)
    return name


def rebuild_world(world: Any, snapshot: dict[str, Any], update_rate: float) -> None:
    """Put a snapshot's living robots into ``world`` (fresh from the arena's world file) and
    give it the snapshot's state: the arena's world as it was, ready to step on."""
    for resident in snapshot["residents"]:
        robot = resident.robot
        insert_robot(world, robot, BodyLayout(robot), resident.insert_at, update_rate)
    restore_state(world, snapshot["world"])


class Arena:
    """One run of scheme C in its own World; the records go to ``output``.

    ``operators`` are an experiment's genotype operators (`GenotypeOperators`); every random
    choice draws from a stream named by ``seed`` and what it is for (a birth, a mating, ...),
    so a seed gives one run. A folder holding this run's snapshot resumes it; one holding
    another run's records is refused (`FileExistsError`, nothing touched), and so is a folder
    another live process is writing (`ExperimentLocked`, naming its host and PID).
    """

    headers: dict[str, list[str]] = HEADERS
    settings: Any

    def __init__(
        self,
        settings: Any,
        operators: Any,
        output: str | Path,
        *,
        seed: int,
        world: str | Path | None = None,
        model_path: tuple[str, ...] = (),
        run: int = 0,
        progress: Callable[[str], None] | None = None,
        recorder: ArenaRecorder | None = None,
        replay: dict[str, Any] | None = None,
    ):
        """``replay``: a snapshot (`snapshots.load_snapshot_file`) to go on from without
        writing anything: no records, no snapshots, ``output`` untouched (`replay_from`)."""
        self.settings = settings
        self.operators = operators
        self.seed = seed
        self.run_number = run
        self.progress = progress
        self.recorder = recorder
        self.output = Path(output)
        self.writes = replay is None
        self._lock = None
        if self.writes:
            from ..experiment.run_lock import RunLock

            identity = self._identity(seed, run)
            if self.output.is_dir():
                self._check_output(identity)  # another run's folder: refused, untouched
            self.output.mkdir(parents=True, exist_ok=True)
            self._lock = RunLock.on_file(self.output / LOCK, f"arena {self.output}")
            self._lock.acquire()  # one run at a time writes a folder (ExperimentLocked)
        try:
            self._open(settings, seed, run, world, model_path, replay)
        except BaseException:
            if self._lock is not None:
                self._lock.release()
            raise

    def _open(
        self,
        settings: Any,
        seed: int,
        run: int,
        world: str | Path | None,
        model_path: tuple[str, ...],
        replay: dict[str, Any] | None,
    ) -> None:
        from ..simulation.world import World

        if self.writes:
            identity = self._identity(seed, run)
            if self._check_output(identity) is None:
                write_identity(self.output, identity)
        snapshot = load_snapshot(self.output) if self.writes else replay
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            self.world = World(world, model_path=model_path, timestep=settings.timestep)
        self.conf = SimpleNamespace(
            evaluation_time=settings.evaluation_time,
            pose_update_frequency=settings.pose_update_frequency,
            warmup_time=settings.warmup_time,
        )
        self.residents: dict[str, Resident] = {}
        self.queue: list[tuple[Any, Any, Parents]] = []
        self.births = 0
        self.deaths = 0
        self.matings = 0
        self.next_id = 1
        self.result: ArenaResult | None = None  # set once the run has ended
        self._timers = self._make_timers()
        self._next_snapshot = settings.snapshot_interval
        self._instabilities_seen = 0
        self.resumed_from: float | None = None  # the snapshot's time, when resumed
        try:
            if snapshot is None:
                self.records = CsvRecords(self.output, headers=self.headers)
            else:
                self._restore(snapshot)
        except BaseException:
            self.world.close()
            raise
        if self.recorder is not None and self.result is None:
            self.recorder.rewind(self)

    def _identity(self, seed: int, run: int) -> dict[str, Any]:
        return {
            "scheme": type(self).__name__,
            "seed": seed,
            "run": run,
            "settings": asdict(self.settings),
        }

    def _check_output(self, identity: dict[str, Any]) -> dict[str, Any] | None:
        """The identity ``output`` holds (None: a new folder); `FileExistsError` when it holds
        another run's records or settings (nothing is touched then)."""
        stored = read_identity(self.output)
        if stored is None:
            present = CsvRecords.present(self.output)
            if present:  # never overwrite records this run did not write
                raise FileExistsError(
                    f"{self.output / present[0]}: an arena's records are already there; "
                    "give the run another output folder"
                )
        elif stored != identity:
            raise FileExistsError(
                f"{self.output}: holds an arena run with other settings or seed; give the run "
                "another output folder"
            )
        return stored

    def close(self) -> None:
        self.records.close()
        self.world.close()
        if self._lock is not None:
            self._lock.release()

    def __enter__(self) -> Arena:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- scheme C's rules (a scheme overrides these) -----------------------------------------

    def _make_timers(self) -> dict[str, Timer]:
        s = self.settings
        return {
            "insert": Timer(s.insert_interval),
            "log": Timer(s.log_interval),
            "death": Timer(s.deaths_every),
            "birth": Timer(s.births_every),
        }

    def fitness(self, resident: Resident) -> float:
        """A robot's fitness now: ``online_old_revolve`` on its window."""
        return fitness_functions.online_old_revolve(resident.manager)

    def _rules(self, now: float) -> str:
        """One pass of scheme C's rules at simulated time ``now``; a reason to stop, or ""."""
        s = self.settings
        if self._insert_due(now):
            return ""
        timers = self._timers
        if timers["log"].due(now):
            self._log()
        if timers["death"].due(now):
            for resident in cull(
                self.evaluated(),
                self.fitness,
                kill_fraction=s.kill_fraction,
                population_limit=s.population_limit,
                tournament_size=s.tournament_size,
                cap=s.cull_cap,
            ):
                self._kill(resident)
        if timers["birth"].due(now) and len(self.residents) < s.population_limit:
            if self.births >= s.birth_limit:
                return "birth limit"
            pair = select_parents(
                self.evaluated(),
                s.tournament_size,
                self.fitness,
                rng_for(self.seed, "parents", self.matings),
            )
            if pair is not None:
                child = self._child(*pair)
                if child is not None:
                    self.queue.append((*child, pair))
        if not self.residents:
            return "extinction"
        return ""

    def _admit(self, robot: Any, parents: Parents) -> bool:
        """Whether a robot may be born now (scheme C: always)."""
        return True

    def _spot(self, parents: Parents) -> tuple[float, float] | None:
        """Where a robot is dropped: the birth clinic (`rules.birth_position`)."""
        s = self.settings
        spot = birth_position(
            self._occupied(),
            rng_for(self.seed, "clinic", self.births),
            clinic_diameter=s.birth_clinic_diameter,
            min_drop_distance=s.min_drop_distance,
            area_uniform=s.area_uniform_clinic,
        )
        return spot.x, spot.y

    def _welcome(self, resident: Resident, parents: Parents) -> None:
        """What a scheme does as a robot is born, before it is recorded (scheme C: nothing)."""

    def _robot_row(self, resident: Resident, position: Vector3) -> list:
        robot = resident.robot
        body = robot.measure_body()
        brain = robot.brain
        hidden = connections = 0
        if isinstance(brain, BrainCPG):
            connections = len(brain.weights)
        elif isinstance(brain, BrainNN):
            hidden = sum(1 for n in brain.neurons.values() if n.get("layer") == "hidden")
            connections = len(brain.connections)
        p1, p2 = resident.parents if resident.parents else ("", "")
        motors = len(robot.hinges())
        sensors = body.touch_sensor_count + body.brick_sensor_count
        return [
            self.run_number, resident.id, self.world.time, p1, p2, body.absolute_size,
            position.x, position.y, position.z, body.extremities, body.hinge_count,
            motors, sensors, motors, hidden, connections,
        ]  # fmt: skip

    def _fitness_row(self, resident: Resident, value: float) -> list:
        manager = resident.manager
        shift, _ = measures.displacement(manager)
        return [
            self.run_number, self.world.time, self.births, resident.id, manager.age(),
            shift.norm(), measures.velocity(manager), measures.displacement_velocity(manager),
            value,
        ]  # fmt: skip

    def _summary_row(self) -> list:
        parts = sum(r.manager.size for r in self.residents.values())
        return [
            self.run_number, self.world.time, len(self.residents), parts, self.births,
            self.deaths,
        ]  # fmt: skip

    def _scheme_state(self) -> dict[str, Any]:
        """A scheme's own state for the snapshot (scheme C: none)."""
        return {}

    def _restore_scheme_state(self, state: dict[str, Any]) -> None:
        """Take a scheme's own state back from a snapshot."""

    def _ended(self, reason: str) -> None:
        """The run ended for ``reason``, before its final snapshot (scheme C: nothing more)."""

    # -- snapshots -------------------------------------------------------------------------

    def snapshot(self, reason: str = "") -> None:
        """Write the arena's snapshot (``reason``: how the run ended, for a final one); a
        replay writes none."""
        if not self.writes:
            return
        sizes = self.records.sync()
        save_snapshot(
            self.output,
            {
                "time": self.world.time,
                "counters": (self.births, self.deaths, self.matings, self.next_id),
                # residents and queued children's parents: one pickle keeps them the same
                "residents": list(self.residents.values()),
                "queue": [(genotype, parents) for genotype, _viable, parents in self.queue],
                "timers": {k: t.last for k, t in self._timers.items()},
                "next_snapshot": self._next_snapshot,
                "scheme": self._scheme_state(),
                "world": capture_state(self.world),
                "records": sizes,
                "reason": reason,
            },
        )

    def _restore(self, snapshot: dict[str, Any]) -> None:
        self.births, self.deaths, self.matings, self.next_id = snapshot["counters"]
        rebuild_world(self.world, snapshot, self.settings.controller_update_rate)
        for resident in snapshot["residents"]:
            self.residents[resident.name] = resident
        for genotype, parents in snapshot["queue"]:
            viable = self._viable(genotype)
            if viable is None:  # it was viable when queued: the software changed
                raise ValueError(f"{self.output}: a queued robot no longer develops the same")
            self.queue.append((genotype, viable, parents))
        for key, timer in self._timers.items():
            timer.last = snapshot["timers"][key]
        self._next_snapshot = snapshot["next_snapshot"]
        self._restore_scheme_state(snapshot["scheme"])
        if self.writes:
            self.records = CsvRecords(self.output, snapshot["records"], headers=self.headers)
        else:
            self.records = NullRecords()
        self.resumed_from = snapshot["time"]
        if snapshot["reason"] and self.writes:  # a replay may go on past the run's end
            self.result = ArenaResult(self.births, self.deaths, self.world.time, snapshot["reason"])

    # -- robots ----------------------------------------------------------------------------

    def _take_id(self) -> int:
        robot_id, self.next_id = self.next_id, self.next_id + 1
        return robot_id

    def _viable(self, genotype: Any) -> Development | None:
        return reproduction.viable(genotype)

    def _random_robot(self) -> tuple[Any, Development]:
        for _ in range(self.settings.generation_attempts):
            robot_id = self._take_id()
            rng = rng_for(self.seed, "genotype", robot_id)
            genotype = reproduction.random_genotype(self.operators, robot_id, rng)
            development = self._viable(genotype)
            if development is not None:
                return genotype, development
        raise RuntimeError(f"no valid random robot in {self.settings.generation_attempts} attempts")

    def _child(
        self, first: Resident, second: Resident, attempts: int | None = None
    ) -> tuple[Any, Development] | None:
        """Revolve's attempt_mate, up to ``attempts`` times (default: the settings'
        ``max_mating_attempts``): crossover, then mutation; the first viable child, or None
        (that birth slot is lost)."""
        self.matings += 1
        tries = attempts if attempts is not None else self.settings.max_mating_attempts
        for attempt in range(tries):
            key = (self.matings, attempt)
            genotype = reproduction.child_genotype(
                self.operators,
                first.genotype,
                second.genotype,
                self.next_id,
                crossover_rng=rng_for(self.seed, "crossover", *key),
                mutation_rng=rng_for(self.seed, "mutation", *key),
            )
            development = self._viable(genotype)
            if development is not None:
                self._take_id()
                return genotype, development
        return None

    def _occupied(self) -> list[tuple[float, float]]:
        return [
            (r.manager.last_position.x, r.manager.last_position.y) for r in self.residents.values()
        ]

    def _birth(self, genotype: Any, development: Development, parents: Parents) -> bool:
        """Drop a queued robot into the world, unless the scheme refuses it now (False)."""
        robot, analysis, layout = development.robot, development.analysis, development.layout
        if not self._admit(robot, parents):
            return False
        spot = self._spot(parents)
        if spot is None:
            return False
        s = self.settings
        insert_at = Vector3(spot[0], spot[1], -float(analysis.bounding_box.min.z) + s.drop_height)
        name = insert_robot(self.world, robot, layout, insert_at, s.controller_update_rate)
        position = self.world.model_pose(name).position
        manager = RobotManager(self.conf, robot, position, self.world.time, window=s.window)
        self.births += 1
        ids = (parents[0].id, parents[1].id) if parents else None
        resident = Resident(int(genotype.id), robot, genotype, manager, ids, insert_at, self.births)
        self._welcome(resident, parents)
        self.residents[name] = resident
        self.records.writer("robots").writerow(self._robot_row(resident, position))
        if self.recorder is not None:
            self.recorder.born(self, resident)
        return True

    def _kill(self, resident: Resident, cause: str = "culled") -> None:
        name = resident.name
        last = resident.manager.last_position
        self.world.delete_model(name)
        del self.residents[name]
        self.deaths += 1
        self.records.writer("deaths").writerow(
            [self.run_number, self.world.time, resident.id, last.x, last.y, last.z]
        )
        if self.recorder is not None:
            self.recorder.died(self, resident, cause)

    # -- the loop --------------------------------------------------------------------------

    def _insert_due(self, now: float) -> bool:
        """Revolve's insert queue: one robot per insert interval; True while robots wait
        (then no other rule runs)."""
        if self.queue:
            if self._timers["insert"].due(now):
                self._birth(*self.queue.pop())
            if self.queue:
                return True
        return False

    def _sample(self) -> None:
        residents = list(self.residents.values())
        poses = self.world.model_poses(list(self.residents))
        self._record_samples(self.world.time, residents, poses)

    def _record_samples(self, now: float, residents: list[Resident], poses: list[Pose]) -> None:
        """Each robot's pose sample at ``now`` into its manager (window, ``poses.csv``)."""
        writer = self.records.writer("poses")
        for resident, pose in zip(residents, poses, strict=True):
            row = _NumberedRows(writer, resident.id)  # poses.csv names robots as robots.csv
            resident.manager.update(now, pose, row)

    def _quiet_passes(self, limit: float | None) -> int:
        """How many of the next passes end with nothing to do but their pose samples: no
        timer fires, no snapshot or time limit is due (a microsecond's margin: a pass that
        close to one is left to `step`). Scheme C's rules act only when a timer fires."""
        timers = self._timers
        rules = ("insert",) if self.queue else ("log", "death", "birth")
        active = [timers[rule] for rule in rules]
        if not self.residents or self.result is not None or any(t.last is None for t in active):
            return 0
        margin = 1e-6
        end = min(t.last + t.period for t in active)  # a timer fires past last + period
        end = min(end, self._next_snapshot - 1e-9, math.inf if limit is None else limit - 1e-9)
        length = self._pass_steps() * self.world.model.opt.timestep
        return max(0, math.floor((end - margin - self.world.time) / length))

    def _pass_steps(self) -> int:
        """The steps of one pass (`World.run_for`'s for one pose sample's time)."""
        return round((1.0 / self.settings.pose_update_frequency) / self.world.model.opt.timestep)

    def _quiet_stretch(self, limit: float | None) -> str | None:
        """The next quiet passes (`_quiet_passes`) in one stretch of the world, which takes
        their pose samples in its compiled loop (`World.add_sampler`): the same samples,
        rows and physics as pass after pass. A robot that diverges stops the stretch; its
        pass ends as `step` ends it. Why the run ended, "" or None (nothing was quiet:
        `step` runs the next pass)."""
        passes = self._quiet_passes(limit)
        if passes < 2:
            return None
        world, n = self.world, self._pass_steps()
        seen = len(world.instabilities)
        residents = list(self.residents.values())

        def diverged() -> bool:
            return len(world.instabilities) > seen

        def sample(now: float, found: list[Pose], contacts: object) -> None:
            if not diverged():  # else the pass where a robot diverged: `_pass_end` samples it
                self._record_samples(now, residents, found)

        remove = world.add_sampler(list(self.residents), n * world.model.opt.timestep, sample)
        try:
            taken = world.step(n * passes, until=diverged)
        finally:
            remove()
        if taken == n * passes:
            return ""
        world.step(-taken % n)  # the rest of the pass where it diverged
        return self._pass_end(limit)

    def _remove_diverged(self) -> None:
        """Robots whose physics diverged (the world has put them back at rest) leave the
        arena with cause ``diverged``; the others go on."""
        events = self.world.instabilities[self._instabilities_seen :]
        self._instabilities_seen = len(self.world.instabilities)
        for event in events:
            for name in event.models:
                if name in self.residents:
                    self._kill(self.residents[name], cause="diverged")
                    if self.progress is not None:
                        self.progress(f"t = {event.time:.1f} s: robot {name} removed ({event})")

    def _log(self) -> None:
        fitness = self.records.writer("fitness")
        rows = []
        for resident in self.residents.values():
            value = self.fitness(resident)
            if resident.best_fitness is None or value > resident.best_fitness:
                resident.best_fitness = value
            rows.append((resident, value))
            fitness.writerow(self._fitness_row(resident, value))
        self.records.writer("summary").writerow(self._summary_row())
        if self.recorder is not None:
            self.recorder.logged(self, rows)
        if self.progress is not None:
            self.progress(
                f"t = {self.world.time:.1f} s: {len(self.residents)} robots, {self.births} "
                f"births, {self.deaths} deaths"
            )

    def evaluated(self) -> list[Resident]:
        return [r for r in self.residents.values() if r.manager.is_evaluated()]

    def _start(self) -> None:
        """``population_size`` random robots queued; the first is born at once."""
        for _ in range(self.settings.population_size):
            genotype, viable = self._random_robot()
            self.queue.append((genotype, viable, None))
        self._birth(*self.queue.pop())

    def run(self, *, max_time: float | None = None) -> ArenaResult:
        """Run until the scheme stops (scheme C: a birth is due after ``birth_limit`` births,
        ``reason="birth limit"``), or for ``max_time`` simulated seconds (default: the
        settings'; ``"time limit"``), or until no robot is left (``"extinction"``). Resumes
        a run that was stopped; a run that ended returns how it ended. Scheme C's cull always
        leaves two tournaments' worth of evaluated robots, so its population does not die
        out."""
        if self.result is not None:
            return self.result
        s = self.settings
        limit = max_time if max_time is not None else s.max_time
        reason = ""
        while not reason:
            quiet = self._quiet_stretch(limit)
            reason = self.step(limit) if quiet is None else quiet
        return self.result  # type: ignore[return-value]

    def run_for(self, seconds: float) -> str:
        """`run`'s loop for ``seconds`` more simulated seconds, the run not ended there (a
        benchmark or a viewer goes on from where it stops): why the run ended, or ""."""
        end = self.world.time + seconds
        reason = ""
        while not reason and self.world.time < end - 1e-6:
            quiet = self._quiet_stretch(end)
            reason = self.step() if quiet is None else quiet
        return reason

    def step(self, limit: float | None = None) -> str:
        """One pass of the loop: one pose sample's worth of simulated time, the samples and
        the rules (and a snapshot when one is due). Returns why the run ended, or "" (a
        viewer drives a replay with this). ``limit``: a time limit in simulated seconds."""
        if self.result is not None:
            return self.result.reason
        if self.resumed_from is None and not self.residents and not self.births:
            self._start()
            self.snapshot()  # the start is kept too: a replay can begin at t = 0
        self.world.run_for(1.0 / self.settings.pose_update_frequency)
        return self._pass_end(limit)

    def _pass_end(self, limit: float | None) -> str:
        """What `step` does at the end of its pass: diverged robots out, the samples, the
        rules, a snapshot when due."""
        s = self.settings
        self._remove_diverged()
        self._sample()
        now = self.world.time
        timed_out = limit is not None and now >= limit - 1e-9
        reason = "time limit" if timed_out else self._rules(now)
        if not reason:
            if now >= self._next_snapshot - 1e-9:
                self.snapshot()
                self._next_snapshot += s.snapshot_interval
            return ""
        self.result = ArenaResult(self.births, self.deaths, self.world.time, reason)
        self._ended(reason)
        self.snapshot(reason)
        return reason


def arena_for(settings: Any) -> type[Arena]:
    """The arena class that runs ``settings`` (`ArenaSettings`: `Arena`; `MeetSettings`:
    `MeetArena`)."""
    from .meet import MeetArena
    from .settings import MeetSettings

    return MeetArena if isinstance(settings, MeetSettings) else Arena
