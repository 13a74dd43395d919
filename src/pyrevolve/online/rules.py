"""The rules of Revolve's online evolution, as small functions of plain values.

Online, a population lives in one running world: robots are born into it, evaluated while
they live, chosen as parents and culled, all on simulated time. These are the decisions that
loop makes, each testable with hand-placed robots. Their defaults are the ones of the
experiment in Hupkes' thesis and the Revolve paper (scheme C of
``shared/reference/online_evolution.md``, ``ElteHupkes/tol-revolve`` at ``3ee67aba``,
``scripts/online-evolve/online_evolve.py``), and of its earlier mate-on-meet scheme B (the
same file at ``a449d133``, and ``tol/manage/robot.py``).

Where Revolve's code did something its text did not mean, the default does what the code did
and a keyword gives the corrected rule:

* the cull's cap cuts the list of robots to kill in the world's order, not by fitness
  (``cap="least_fit_first"`` cuts the fittest instead);
* the birth clinic's radius is drawn as R·U(0, 1), denser near the centre
  (``area_uniform=True`` draws R·√U);
* scheme B's "optimal" mate is the *least* fit acceptable partner (``best=True`` takes the
  fittest);
* a pair may have one child more than ``max_pair_children`` (``strict_pair_limit=True``).

Randomness comes from a `random.Random`, drawn in Revolve's order (Revolve used Python's
``random`` module), so a seed gives one run.
"""

from __future__ import annotations

import itertools
import math
import random
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TypeVar

import numpy as np

__all__ = [
    "BirthSpot",
    "Mate",
    "Timer",
    "WorldBattery",
    "birth_position",
    "choose_partner",
    "clinic_spot",
    "cull",
    "initial_charge",
    "mating_candidates",
    "near_point",
    "select_parents",
    "tournament",
    "will_mate_with",
]

T = TypeVar("T")


class Timer:
    """Revolve's loop timer on simulated time: `due` arms it on its first call (False), then
    is True when more than ``period`` seconds have passed since it last fired, and re-arms at
    that moment. Ticks that come late are not made up for: the next one counts from then."""

    def __init__(self, period: float, start: float | None = None):
        """``start``: the time it last fired, as if (scheme B's timers start at 0); none: it
        arms on its first call (scheme C's)."""
        if not period > 0:
            raise ValueError(f"a timer's period must be positive, got {period}")
        self.period = float(period)
        self.last: float | None = start

    def due(self, now: float) -> bool:
        if self.last is None:
            self.last = now
            return False
        if now - self.last > self.period:
            self.last = now
            return True
        return False


def tournament(
    candidates: Sequence[T], size: int, fitness: Callable[[T], float], rng: random.Random
) -> T:
    """The fittest of ``size`` candidates drawn without replacement (ties: the one drawn
    last). Needs at least ``size`` candidates (Revolve's ``random.sample`` raised otherwise)."""
    if size < 1:
        raise ValueError(f"a tournament needs a size of at least 1, got {size}")
    if len(candidates) < size:
        raise ValueError(f"a tournament of {size} needs {size} candidates, got {len(candidates)}")
    return sorted(rng.sample(list(candidates), size), key=fitness)[-1]


def select_parents(
    evaluated: Sequence[T], size: int, fitness: Callable[[T], float], rng: random.Random
) -> tuple[T, T] | None:
    """Two parents: each the winner of a tournament among the evaluated robots, the second
    one's without the first. None when there are fewer than ``size + 1`` evaluated robots
    (no birth this round; Revolve's run crashed there)."""
    if len(evaluated) < size + 1:
        return None
    first = tournament(evaluated, size, fitness, rng)
    second = tournament([r for r in evaluated if r is not first], size, fitness, rng)
    return first, second


def _round_half_away(x: float) -> int:
    """Python 2's ``round`` (Revolve's), not Python 3's round-half-to-even."""
    return math.floor(abs(x) + 0.5) * (1 if x >= 0 else -1)


def cull(
    evaluated: Sequence[T],
    fitness: Callable[[T], float],
    *,
    kill_fraction: float = 0.7,
    population_limit: int = 30,
    tournament_size: int = 4,
    cap: str = "world_order",
) -> list[T]:
    """The evaluated robots to kill: those below ``kill_fraction`` × the mean fitness; if
    none is and the evaluated robots fill the population limit, the round(fraction·limit)
    least fit. At most len(evaluated) − 2·tournament_size die, so two disjoint tournaments
    stay possible. The cap cuts the list in the order of ``evaluated`` (``cap="world_order"``,
    Revolve's, whose list was in its robot dict's order) or drops the fittest first
    (``cap="least_fit_first"``)."""
    if cap not in ("world_order", "least_fit_first"):
        raise ValueError(f"cap must be 'world_order' or 'least_fit_first', got {cap!r}")
    if not evaluated:
        return []
    values = [fitness(r) for r in evaluated]
    cutoff = kill_fraction * float(np.mean(values))
    doomed = [r for r, v in zip(evaluated, values, strict=True) if v < cutoff]
    if not doomed and len(evaluated) == population_limit:
        n_kill = _round_half_away(kill_fraction * population_limit)
        doomed = sorted(evaluated, key=fitness)[:n_kill]
    if cap == "least_fit_first":
        doomed = sorted(doomed, key=fitness)
    return doomed[: max(0, len(evaluated) - 2 * tournament_size)]


@dataclass(frozen=True)
class BirthSpot:
    """Where a child is dropped: planar x, y, and whether it is ``min_drop_distance`` from
    every robot (after the last try the spot is used anyway)."""

    x: float
    y: float
    clear: bool


def birth_position(
    occupied: Sequence[tuple[float, float]],
    rng: random.Random,
    *,
    clinic_diameter: float = 4.0,
    min_drop_distance: float = 0.25,
    tries: int = 5,
    area_uniform: bool = False,
) -> BirthSpot:
    """A spot in the birth clinic, a disc at the origin: angle U(0, 2π), radius R·U(0, 1)
    (R·√U with ``area_uniform``), tried up to ``tries`` times until it is at least
    ``min_drop_distance`` (planar) from every point of ``occupied`` (the robots' cores)."""
    if not clinic_diameter > 0 or min_drop_distance < 0 or tries < 1:
        raise ValueError(
            "the birth clinic needs a positive diameter, a minimum drop distance of at "
            f"least 0 and a try, got {clinic_diameter}, {min_drop_distance}, {tries}"
        )

    def clear(x: float, y: float) -> bool:
        return all(
            math.sqrt((px - x) ** 2 + (py - y) ** 2) >= min_drop_distance for px, py in occupied
        )

    return clinic_spot(
        rng, clear, clinic_diameter=clinic_diameter, tries=tries, area_uniform=area_uniform
    )


def clinic_spot(
    rng: random.Random,
    clear: Callable[[float, float], bool],
    *,
    clinic_diameter: float = 4.0,
    tries: int = 5,
    area_uniform: bool = False,
) -> BirthSpot:
    """The birth clinic's rejection rule with any test of a spot: draw a spot in the disc of
    ``clinic_diameter`` at the origin (angle U(0, 2π), radius R·U(0, 1), or R·√U with
    ``area_uniform``) until ``clear(x, y)``, up to ``tries`` times; after the last try the
    spot is returned anyway, marked not clear. `birth_position` tests the distance to the
    robots' cores; a scene (`pyrevolve.scenes`) tests the robots' and objects' footprints."""
    if not clinic_diameter > 0 or tries < 1:
        raise ValueError(
            f"a clinic spot needs a positive diameter and a try, got {clinic_diameter}, {tries}"
        )
    x = y = 0.0
    ok = False
    for _ in range(tries):
        angle = rng.random() * 2 * math.pi
        u = rng.random()
        radius = clinic_diameter * 0.5 * (math.sqrt(u) if area_uniform else u)
        x, y = radius * math.cos(angle), radius * math.sin(angle)
        ok = clear(x, y)
        if ok:
            break
    return BirthSpot(x, y, ok)


@dataclass(frozen=True)
class Mate:
    """What scheme B's mate choice reads of a robot: its name, age and last pose update
    time (s), when it last mated (None: never), its children by partner name, its core's
    planar position and its fitness."""

    name: str
    age: float
    last_update: float
    last_mate: float | None
    children_with: dict[str, int]
    x: float
    y: float
    fitness: float


def will_mate_with(
    own: Mate,
    partner: Mate,
    *,
    warmup_time: float = 0.0,
    max_pair_children: int = 4,
    gestation_period: float = 360.0,
    mating_distance_threshold: float = 50.0,
    mating_fitness_threshold: float | None = 0.5,
    strict_pair_limit: bool = False,
) -> bool:
    """Whether ``own`` accepts ``partner`` (scheme B; both must accept): past its warm-up,
    not more than ``max_pair_children`` children with it already (so one more is allowed,
    as in Revolve; ``strict_pair_limit`` stops at the limit), past its gestation since its
    last mating, within the distance, and the partner fit (fitness > 0, and at least the
    threshold × own fitness unless own is 0; a threshold of None: fitness plays no part, as
    in scheme D)."""
    if own.age < warmup_time:
        return False
    had = own.children_with.get(partner.name, 0)
    if (had >= max_pair_children) if strict_pair_limit else (had > max_pair_children):
        return False
    if own.last_mate is not None and own.last_update - own.last_mate < gestation_period:
        return False
    if math.hypot(own.x - partner.x, own.y - partner.y) > mating_distance_threshold:
        return False
    if mating_fitness_threshold is None:
        return True
    return partner.fitness > 0 and (
        own.fitness == 0 or partner.fitness / own.fitness >= mating_fitness_threshold
    )


def mating_candidates(robots: Sequence[T], accept: Callable[[T, T], bool]) -> list[T]:
    """Scheme B's candidates: the first robot of every pair (in the order of ``robots``)
    whose two robots accept each other, once per pair, so robots with more partners are more
    likely to be drawn."""
    return [a for a, b in itertools.combinations(robots, 2) if accept(a, b) and accept(b, a)]


def choose_partner(
    robot: T,
    robots: Sequence[T],
    accept: Callable[[T, T], bool],
    fitness: Callable[[T], float],
    *,
    best: bool = False,
) -> T | None:
    """The partner of ``robot`` among those that accept it and that it accepts: Revolve's
    sort, which gives the *least* fit (ties: the last in ``robots``), or with ``best`` the
    fittest (ties: the first). None when there is none."""
    mutual = [r for r in robots if r is not robot and accept(robot, r) and accept(r, robot)]
    if not mutual:
        return None
    ranked = sorted(mutual, key=fitness, reverse=True)
    return ranked[0] if best else ranked[-1]


def near_point(
    x: float,
    y: float,
    occupied: Sequence[tuple[float, float]],
    rng: random.Random,
    *,
    radius: float = 2.0,
    clearance: float = 0.7,
    tries: int = 100,
) -> BirthSpot | None:
    """Scheme D's spot for a child: within ``radius`` of (x, y) (its parents' midpoint) in a
    random direction, at least ``clearance`` (planar) from every point of ``occupied``; up to
    ``tries`` draws, else None (D's ``NoPositionFound``: the child is not born)."""
    for _ in range(tries):
        angle = rng.random() * 2 * math.pi
        distance = rng.uniform(0.0, radius)
        px, py = x + distance * math.cos(angle), y + distance * math.sin(angle)
        if all(math.hypot(ox - px, oy - py) >= clearance for ox, oy in occupied):
            return BirthSpot(px, py, True)
    return None


class WorldBattery:
    """Scheme B's world battery: ``charge`` units at the start, ``rate`` more each simulated
    second (added when it is read, as Revolve's ``charge()`` did); robots' initial charges
    are taken from it."""

    def __init__(self, charge: float, rate: float, now: float = 0.0):
        self.charge = float(charge)
        self.rate = float(rate)
        self.last_update = float(now)

    def level(self, now: float) -> float:
        elapsed = now - self.last_update
        self.last_update = now
        if elapsed > 0:
            self.charge += self.rate * elapsed
        return self.charge

    def take(self, amount: float, now: float) -> float:
        """Take ``amount`` if there is that much, else all there is; what was taken."""
        level = self.level(now)
        if level < amount:
            self.charge = 0.0
            return level
        self.charge -= amount
        return amount


def initial_charge(
    battery: WorldBattery,
    now: float,
    rng: random.Random,
    *,
    parents_fitness: tuple[float, float] | None,
    total_fitness: float,
    robots: int,
    mean: float = 45000.0,
    sigma: float = 22500.0,
    discharge_fraction: float = 0.5,
    max_charge: float = 270000.0,
) -> float:
    """Scheme B's charge for a new robot, taken from the world battery: a first robot gets
    max(0, N(mean, sigma)); a child ``discharge_fraction`` × (its parents' mean fitness / the
    population's total fitness, or 1/robots when that is 0) × the battery's level. Either is
    capped by ``max_charge`` and by what the battery holds."""
    if parents_fitness is not None:
        share = 0.5 * (parents_fitness[0] + parents_fitness[1])
        fraction = share / total_fitness if total_fitness > 0 else 1.0 / max(1, robots)
        wanted = discharge_fraction * fraction * battery.level(now)
    else:
        wanted = max(0.0, rng.gauss(mean, sigma))
    wanted = min(max_charge, wanted, battery.level(now))
    return battery.take(wanted, now)
