"""The state window of a robot under evaluation (Revolve's ``tol.manage.RobotManager``).

The simulation feeds the manager one sample at a time (``update(time, pose, contacts=n)``, at
the configured ``pose_update_frequency``): the robot's pose and its ground contacts at that
instant. The behavioural measures and fitness functions read the last ``speed_window`` samples
it keeps. Times are simulated seconds (floats).
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Sized
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from pyrevolve.SDF.math import Pose, Quaternion, Vector3

if TYPE_CHECKING:
    from pyrevolve.online.rules import Mate

__all__ = ["RobotManager"]

#: Tolerance on time comparisons: simulated time is a sum of float timesteps, so 1.0 s may be
#: reached as 0.9999999999. Without it a sample could fall on the wrong side of the warm-up.
TIME_EPS = 1e-9

_X_AXIS = Vector3(1.0, 0.0, 0.0)

#: How the speed window is kept: see `RobotManager`.
WINDOWS = ("exact", "revolve_2016")

#: The ``conf`` attributes `RobotManager.will_mate_with` passes on to the rule (Revolve's names,
#: and the rule's ``strict_pair_limit``).
MATE_OPTIONS = (
    "max_pair_children",
    "gestation_period",
    "mating_distance_threshold",
    "mating_fitness_threshold",
    "strict_pair_limit",
)


class _Robot(Protocol):
    id: Any

    def size(self) -> int: ...


class _RowWriter(Protocol):
    def writerow(self, row: list[Any], /) -> Any: ...


class RobotManager:
    """Keeps the recent trajectory of one robot, and its age, for the fitness functions.

    ``conf`` is any object with ``evaluation_time`` (s, default 30), ``pose_update_frequency``
    (Hz, default 5) and ``warmup_time`` (s, default 0); missing attributes, or ``conf=None``,
    take the defaults. The window holds ``speed_window = evaluation_time·pose_update_frequency``
    samples (at least one), i.e. one evaluation's worth.

    Per sample the deques hold: ``_positions`` (Vector3), ``_orientations`` (numpy
    ``[roll, pitch, yaw]``), ``_orientation_vecs`` (world direction of the robot's local +x
    axis, a unit Vector3), ``_times``, ``_seconds`` (whole seconds of simulated time), ``_ds``
    (xy distance from the previous sample) and ``_dt`` (time since it). ``_contacts`` holds
    each recorded sample's contact count (see `update`; Revolve's `update_contacts` appends
    to it too). ``_dist``/``_time`` are the running sums of ``_ds``/``_dt``.

    ``window="exact"`` (the default) keeps the window as described here. ``window="revolve_2016"``
    keeps it as the thesis-era Revolve did (``revolve/angle/manage/robot.py`` at ``70e65320``,
    the window of its online-evolution experiment), quirks included: the first sample after
    the warm-up steps from the last warm-up pose; the running sums subtract the newest step
    once the window is full; the window's first position and time are the insertion's, until
    ``speed_window`` samples push them out (so the straight-line speed is measured from the
    drop point until then); the warm-up tests the previous update's age. Only ``_positions``
    and ``_times`` get that insertion entry; the orientation, contact and seconds windows
    start at the first recorded sample.

    Differences from Revolve in the exact window, both deliberate:

    * When the window is full Revolve subtracts the *newest* step (``_ds[-1]``) from the running
      sums although the deque drops the *oldest* one, so ``_dist``/``_time`` drift away from the
      window's contents. Here the step that falls out of the window is subtracted, so the sums
      always equal ``sum(_ds)``/``sum(_dt)`` (later Revolve branches made the same fix).
    * Warm-up: a sample is ignored while its own age is below ``warmup_time`` (Revolve tests
      the age of the *previous* update). The first sample at or after the warm-up is recorded
      with ``ds = dt = 0``: it anchors the window, so path length and displacement both cover
      exactly ``[warmup_time, now]`` and no warm-up motion leaks into ``_dist``. Without a
      warm-up, as in Revolve, the first step runs from ``starting_position``.
    * Contacts: see `update`. Revolve got them from Gazebo, not with the poses, and appended
      one entry per touching collision pair per physics step, so its window of
      ``speed_window`` entries covered only the last few milliseconds of the run. Here there
      is one entry per pose sample, so the contact window is the pose window.
    """

    def __init__(
        self,
        conf: Any,
        robot: _Robot,
        position: Vector3,
        time: float | None,
        battery_level: float = 0.0,
        *,
        window: str = "exact",
        genotype: Any = None,
    ) -> None:
        if window not in WINDOWS:
            raise ValueError(f"window must be one of {', '.join(WINDOWS)}, got {window!r}")
        self.window = window
        self.conf = conf
        self.evaluation_time: float = float(getattr(conf, "evaluation_time", 30.0))
        self.pose_update_frequency: float = float(getattr(conf, "pose_update_frequency", 5.0))
        self.warmup_time: float = float(getattr(conf, "warmup_time", 0.0))
        # tiny offset so that e.g. 2.3 s · 10 Hz = 22.999999999999996 still gives 23 samples
        samples = int(self.evaluation_time * self.pose_update_frequency + TIME_EPS)
        self.speed_window: int = max(1, samples)

        self.robot = robot
        #: what the robot developed from (Revolve's ``tree``), for `World.attempt_mate`; None
        #: for a robot inserted as a body only
        self.genotype: Any = genotype
        self.size: int = robot.size()
        self.starting_position: Vector3 = position
        self.starting_time: float | None = None if time is None else float(time)
        self.last_position: Vector3 = position
        self.last_update: float | None = self.starting_time
        self.battery_level: float = battery_level
        self.initial_charge: float = battery_level
        self.dead: bool = False
        # mate choice (Revolve's scheme B): children had with each partner, by name, and the
        # time of the last mating (see `will_mate_with`, `did_mate_with`)
        self.mated_with: dict[str, int] = {}
        self.last_mate: float | None = None

        n = self.speed_window
        self._ds: deque[float] = deque(maxlen=n)
        self._dt: deque[float] = deque(maxlen=n)
        self._positions: deque[Vector3] = deque(maxlen=n)
        # the samples' rotations; their [roll, pitch, yaw] and +x directions are worked out
        # when first read (most runs never read them), in order, as if appended with each
        self._rotations: deque[Quaternion] = deque(maxlen=n)
        self._rpy: deque[np.ndarray] = deque(maxlen=n)
        self._vecs: deque[Any] = deque(maxlen=n)
        self._unread_rpy = self._unread_vecs = 0
        self._contacts: deque[int] = deque(maxlen=n)
        self._seconds: deque[int] = deque(maxlen=n)
        self._times: deque[float] = deque(maxlen=n)
        self._dist: float = 0.0
        self._time: float = 0.0
        if self.window == "revolve_2016" and self.starting_time is not None:
            self._positions.append(position)
            self._times.append(self.starting_time)

    @property
    def name(self) -> str:
        """The robot's name in the world, ``str(robot.id)``."""
        return str(self.robot.id)

    def __repr__(self) -> str:
        return (
            f"RobotManager(name={self.name!r}, age={self.age():.3f}, "
            f"samples={len(self._positions)}/{self.speed_window})"
        )

    # -- feeding the window ------------------------------------------------------------------

    def update_state(
        self, world: Any, time: float, state: Any, poses_file: _RowWriter | None = None
    ) -> None:
        """Revolve's entry point: record ``state.pose`` (a math `Pose`) taken at ``time``.

        ``world`` is accepted for compatibility and not used. If ``poses_file`` (anything with
        ``writerow``, e.g. a ``csv.writer``) is given, every sample, warm-up included, is logged
        as ``[id, sec, nsec, x, y, z, battery_level]`` with ``sec``/``nsec`` the simulated time.
        A ``state.contacts`` count (the simulator server's states carry one) is recorded with
        the pose, as `update`'s ``contacts``.
        """
        self.update(time, state.pose, poses_file, contacts=getattr(state, "contacts", None))

    def update(
        self,
        time: float,
        pose: Pose,
        poses_file: _RowWriter | None = None,
        *,
        contacts: int | None = None,
    ) -> None:
        """Record the robot's (core) pose at simulated ``time`` seconds, with its contacts.

        ``contacts`` is the robot's contact report at that instant: the number of contact
        points between its collisions and any other model's (the ground, obstacles, other
        robots), its own links touching each other left out (`World.contact_count`). This is
        what Revolve counted: its world manager (``angle/manage/world.py``,
        ``_update_contacts``) read Gazebo's ``~/physics/contacts`` messages, took every
        touching collision pair whose first collision is the robot's, and
        ``update_contacts`` appended that pair's number of contact points (``position``
        entries). Here the count is taken for either order, and with each pose sample (one
        entry per sample, summed over the pairs) instead of every physics step. It is kept
        only when the sample is (not during the warm-up); ``None`` records no contacts.
        """
        time = float(time)
        position = pose.position
        if not (
            type(position) is Vector3
            and type(position.x) is type(position.y) is type(position.z) is float
        ):
            position = Vector3.of(position)  # (a World's poses are Vector3s of floats already)
        rotation: Quaternion = pose.rotation

        if self.starting_time is None:  # manager made before the robot's first state arrived
            self.starting_time = time
            self.last_update = time
            self.last_position = position
            if self.window == "revolve_2016":
                self._positions.append(position)
                self._times.append(time)

        if poses_file is not None:
            sec = math.floor(time)
            nsec = round((time - sec) * 1e9)
            if nsec >= 1_000_000_000:
                sec, nsec = sec + 1, nsec - 1_000_000_000
            row = [self.robot.id, sec, nsec, position.x, position.y, position.z]
            poses_file.writerow([*row, self.get_battery_level()])

        step = (
            self._step_revolve_2016(time, position)
            if self.window == "revolve_2016"
            else self._step(time, position)
        )
        if step is None:  # a warm-up sample
            self.last_position = position
            self.last_update = time
            return
        ds, dt = step

        self.last_position = position
        self.last_update = time

        self._ds.append(ds)
        self._dt.append(dt)
        self._positions.append(position)
        self._rotations.append(rotation)
        self._unread_rpy = min(self._unread_rpy + 1, self.speed_window)
        self._unread_vecs = min(self._unread_vecs + 1, self.speed_window)
        self._times.append(time)
        self._seconds.append(math.floor(time + TIME_EPS))
        if contacts is not None:
            self._contacts.append(int(contacts))

    def __setstate__(self, state: dict[str, Any]) -> None:
        """Unpickle, also a manager pickled when orientations were worked out at once."""
        if "_rotations" not in state:
            state["_rpy"] = state.pop("_orientations")
            state["_vecs"] = state.pop("_orientation_vecs")
            state["_rotations"] = deque(maxlen=state["_rpy"].maxlen)
            state["_unread_rpy"] = state["_unread_vecs"] = 0
        self.__dict__.update(state)

    @property
    def _orientations(self) -> deque[np.ndarray]:
        """Each sample's ``[roll, pitch, yaw]`` (numpy)."""
        if self._unread_rpy:
            for rotation in list(self._rotations)[-self._unread_rpy :]:
                self._rpy.append(np.array(rotation.get_rpy()))
            self._unread_rpy = 0
        return self._rpy

    @property
    def _orientation_vecs(self) -> deque[Any]:
        """Each sample's world direction of the robot's local +x axis (a unit Vector3)."""
        if self._unread_vecs:
            for rotation in list(self._rotations)[-self._unread_vecs :]:
                self._vecs.append(rotation.normalized().rotate(_X_AXIS))
            self._unread_vecs = 0
        return self._vecs

    def _step(self, time: float, position: Vector3) -> tuple[float, float] | None:
        """The exact window's step to ``position`` (None during the warm-up); updates the sums."""
        assert self.starting_time is not None and self.last_update is not None
        if time - self.starting_time < self.warmup_time - TIME_EPS:
            return None
        if self.last_update - self.starting_time < self.warmup_time - TIME_EPS:
            ds = dt = 0.0  # first sample after the warm-up: the window's anchor
        else:
            ds = math.hypot(position.x - self.last_position.x, position.y - self.last_position.y)
            dt = time - self.last_update
        if len(self._ds) == self.speed_window:  # the oldest step is about to fall out
            self._dist -= self._ds[0]
            self._time -= self._dt[0]
        self._dist += ds
        self._time += dt
        return ds, dt

    def _step_revolve_2016(self, time: float, position: Vector3) -> tuple[float, float] | None:
        """The 2016 window's step, as Revolve computed it (see the class text)."""
        assert self.last_update is not None
        if self.age() < self.warmup_time:  # the age at the previous update
            return None
        last = self.last_position
        ds = math.sqrt((position.x - last.x) ** 2 + (position.y - last.y) ** 2)
        dt = time - self.last_update
        self._dist += ds
        self._time += dt
        if len(self._dt) >= self.speed_window:
            self._dist -= self._ds[-1]  # Revolve's: the newest step, not the one falling out
            self._time -= self._dt[-1]
        return ds, dt

    def update_contacts(self, world: Any, module_contacts: Any) -> None:
        """Append the number of ground contacts of one contact report (Revolve's API).

        ``module_contacts`` is a count, a sized collection of contacts, or (as in Revolve's
        Gazebo message, one per touching collision pair) an object whose ``position`` field
        lists the contact points. It is appended whatever the robot's age; the simulations
        here report contacts with the poses instead (`update`'s ``contacts``).
        """
        if isinstance(module_contacts, int | np.integer):
            count = int(module_contacts)
        elif isinstance(module_contacts, Sized):
            count = len(module_contacts)
        elif hasattr(module_contacts, "position"):
            count = len(module_contacts.position)
        else:
            raise TypeError(
                f"cannot count contacts in {type(module_contacts).__name__!r}: expected an "
                "int, a sized collection, or an object with a 'position' list"
            )
        self._contacts.append(count)

    # -- life --------------------------------------------------------------------------------

    def age(self) -> float:
        """Seconds of simulated time between the robot's start and its latest sample."""
        if self.last_update is None or self.starting_time is None:
            return 0.0
        return self.last_update - self.starting_time

    def is_evaluated(self) -> bool:
        """True once the robot has lived through the warm-up plus one evaluation time."""
        return self.age() >= self.warmup_time + self.evaluation_time - TIME_EPS

    def get_battery_level(self) -> float:
        return self.battery_level

    def charge(self) -> float:
        """Remaining charge if a robot spends its size per second (Revolve's online evolution):
        ``initial_charge − age·size``; scheme B deleted a robot once it was ≤ 0."""
        return self.initial_charge - self.age() * self.size

    def inverse_charge(self) -> float:
        """Remaining charge if the cost per second is inversely proportional to size:
        ``initial_charge − age/size`` (ci-group Revolve's variant: large robots last longer)."""
        return self.initial_charge - self.age() / self.size

    # -- mate choice (Revolve's scheme B) ----------------------------------------------------

    def distance_to(self, vec: Vector3, planar: bool = True) -> float:
        """Euclidean distance from the robot's last position to ``vec``; in the xy plane only
        when ``planar`` (Revolve's default)."""
        d = self.last_position - Vector3.of(vec)
        return math.hypot(d.x, d.y) if planar else d.norm()

    def mate_view(self) -> Mate:
        """This robot as scheme B's mate choice reads it (`pyrevolve.online.rules.Mate`)."""
        from pyrevolve.online.rules import Mate  # lazily: pyrevolve.online imports this module

        return Mate(
            name=self.name,
            age=self.age(),
            last_update=self.last_update if self.last_update is not None else 0.0,
            last_mate=self.last_mate,
            children_with=dict(self.mated_with),
            x=self.last_position.x,
            y=self.last_position.y,
            fitness=self.old_revolve_fitness(),
        )

    def will_mate_with(self, other: RobotManager) -> bool:
        """Whether this robot accepts ``other`` as a mate (Revolve's rule; mating needs both
        to accept): `pyrevolve.online.rules.will_mate_with` on the two robots, with the
        fitness `old_revolve_fitness`, this robot's warm-up, and ``conf``'s
        ``max_pair_children``, ``gestation_period``, ``mating_distance_threshold`` and
        ``mating_fitness_threshold`` where it has them (the rule's defaults, Revolve's
        scheme B values 4, 360 s, 50 m and 0.5, where it does not)."""
        from pyrevolve.online.rules import will_mate_with

        options = {key: getattr(self.conf, key) for key in MATE_OPTIONS if hasattr(self.conf, key)}
        return will_mate_with(
            self.mate_view(), other.mate_view(), warmup_time=self.warmup_time, **options
        )

    def did_mate_with(self, other: RobotManager) -> None:
        """Record a successful mating with ``other`` (Revolve: when the child is born): the
        last mating is now (the latest sample's time) and one more child with ``other``."""
        self.last_mate = self.last_update
        self.mated_with[other.name] = self.mated_with.get(other.name, 0) + 1

    def old_revolve_fitness(self) -> float:
        """The online fitness of the original Revolve, `fitness.online_old_revolve`."""
        from pyrevolve.evolution import fitness  # fitness → measures; avoid an import cycle

        return fitness.online_old_revolve(self)
