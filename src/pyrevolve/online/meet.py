"""Scheme B, mate-on-meet with batteries, with scheme D's options (``online: {scheme: meet}``).

Revolve's "ecosystem" of February–March 2016 (``ElteHupkes/tol-revolve`` at ``a449d133``,
``scripts/online-evolve/online_evolve.py``): robots mate when both accept each other and die
when their battery runs out. Its loop, on the same machinery as scheme C (`Arena`):

1. ``population_size`` random robots are queued and inserted one per ``insert_interval`` s;
   while robots wait no other rule runs. A birth is refused when its parts and those in the
   world exceed ``part_limit`` (its parents' mating is then not counted).
2. A robot's charge is taken from the world battery at its birth (`rules.initial_charge`):
   N(45 000, 22 500) part-seconds for a first robot, for a child a share of the battery
   proportional to its parents' fitness. The battery gains ``charge_rate`` a second.
3. Every ``death_interval`` s robots whose charge (initial − age × parts) is ≤ 0 die
   (cause ``battery``). With ``death: lifespan`` (scheme D) a robot dies instead once older
   than a lifespan drawn at its birth from N(``lifespan_mean``, ``lifespan_sigma``)
   (cause ``lifespan``), checked at every pose sample.
4. Every ``mating_interval`` s: the pairs that accept each other (`rules.will_mate_with`:
   age, pair children, gestation, distance, fitness ratio) are listed; a robot is drawn from
   their first members (`rules.mating_candidates`) and mates once with its partner
   (`rules.choose_partner`: Revolve's sort gives the least fit, ``best_partner`` the
   fittest); a viable child is queued. Both parents' mating is recorded when it is born.
5. Every ``log_interval`` s a fitness row (with charge and size) per robot and a summary
   row (with the world's charge) are written.
6. The run ends with ``extinction`` at ``extinction_at`` robots or fewer, or ``stable``
   once the world is older than ``stable_time`` s (or at ``max_time``: ``time limit``);
   ``results.csv`` says which.

Scheme D's other options: ``child_placement: midpoint`` (a child within ``midpoint_radius``
of its parents' midpoint, ``midpoint_clearance`` from every robot, else not born),
``population_limit`` (no mating at that many robots), ``immigrants_below`` (random robots
join while fewer live), ``mature_age`` and ``mating_fitness_threshold: null``.

The fitness is 5·(straight-line speed) + (path speed) over the window, 0 while younger than
the warm-up or a quarter of the evaluation time; scheme B had no upper limit (scheme C
zeroes values above 1.0: ``fitness_limit``).
"""

from __future__ import annotations

from typing import Any

from ..evolution import measures
from ..genotype.random_streams import rng_for
from .arena import Arena, Parents, Resident
from .records import MEET_HEADERS
from .rules import (
    Mate,
    Timer,
    WorldBattery,
    choose_partner,
    initial_charge,
    mating_candidates,
    near_point,
    will_mate_with,
)

__all__ = ["MeetArena", "meet_fitness"]


def meet_fitness(manager: Any, limit: float | None = None) -> float:
    """Scheme B's fitness of a robot's window: 5·dS + S, 0 before it is a quarter of the
    evaluation time or its warm-up old (or with fewer than two samples), and 0 above
    ``limit`` when one is given."""
    age = manager.age()
    if age < 0.25 * manager.evaluation_time or age < manager.warmup_time:
        return 0.0
    if len(manager._positions) < 2:
        return 0.0
    value = 5.0 * measures.displacement_velocity(manager) + measures.velocity(manager)
    return 0.0 if limit is not None and value > limit else value


class MeetArena(Arena):
    """One run of scheme B (with scheme D's options) in its own World; see the module
    docstring. Its settings are `pyrevolve.online.settings.MeetSettings`."""

    headers = MEET_HEADERS

    def __init__(self, settings: Any, *args: Any, **kwargs: Any):
        self.battery = WorldBattery(settings.initial_world_charge, settings.charge_rate)
        super().__init__(settings, *args, **kwargs)

    # -- the scheme's rules ----------------------------------------------------------------

    def _make_timers(self) -> dict[str, Timer]:
        s = self.settings  # scheme B's timers start at 0: each fires once past its period
        return {
            "insert": Timer(s.insert_interval, start=0.0),
            "death": Timer(s.death_interval, start=0.0),
            "mate": Timer(s.mating_interval, start=0.0),
            "log": Timer(s.log_interval, start=0.0),
        }

    def fitness(self, resident: Resident) -> float:
        return meet_fitness(resident.manager, self.settings.fitness_limit)

    def charge(self, resident: Resident) -> float:
        """A robot's battery now: its initial charge − age × parts (`RobotManager.charge`)."""
        return resident.manager.charge()

    def _quiet_passes(self, limit: float | None) -> int:
        """None: scheme B's rules may act at any pass (a lifespan is checked at each)."""
        return 0

    def _rules(self, now: float) -> str:
        s = self.settings
        if self._insert_due(now):
            return ""
        if s.death == "lifespan":
            for resident in list(self.residents.values()):
                if resident.manager.age() > resident.lifespan:
                    self._kill(resident, cause="lifespan")
        elif self._timers["death"].due(now):
            for resident in list(self.residents.values()):
                if self.charge(resident) <= 0:
                    self._kill(resident, cause="battery")
        if s.immigrants_below is not None:
            while len(self.residents) + len(self.queue) < s.immigrants_below:
                self.queue.append((*self._random_robot(), None))
        if self._timers["mate"].due(now):
            self._mate()
        if self._timers["log"].due(now):
            self._log()
        if len(self.residents) <= s.extinction_at:
            return "extinction"
        if now > s.stable_time:
            return "stable"
        return ""

    def _mate(self) -> None:
        """One mating attempt, if any pair accepts each other (below the population cap)."""
        s = self.settings
        if s.population_limit is not None and len(self.residents) >= s.population_limit:
            return
        robots = list(self.residents.values())
        views = {id(r): self._view(r) for r in robots}

        def accept(a: Resident, b: Resident) -> bool:
            return will_mate_with(
                views[id(a)],
                views[id(b)],
                warmup_time=s.maturity,
                max_pair_children=s.max_pair_children,
                gestation_period=s.gestation_period,
                mating_distance_threshold=s.mating_distance,
                mating_fitness_threshold=s.mating_fitness_threshold,
                strict_pair_limit=s.strict_pair_limit,
            )

        candidates = mating_candidates(robots, accept)
        if not candidates:
            return
        first = rng_for(self.seed, "partner", self.matings).choice(candidates)
        second = choose_partner(
            first, robots, accept, lambda r: views[id(r)].fitness, best=s.best_partner
        )
        if second is None:  # cannot happen: the first was drawn from accepting pairs
            return
        child = self._child(first, second, attempts=1)
        if child is not None:
            self.queue.append((*child, (first, second)))

    def _view(self, resident: Resident) -> Mate:
        manager = resident.manager
        position = manager.last_position
        return Mate(
            resident.name,
            manager.age(),
            manager.last_update,
            manager.last_mate,
            manager.mated_with,
            position.x,
            position.y,
            self.fitness(resident),
        )

    def _admit(self, robot: Any, parents: Parents) -> bool:
        s = self.settings
        if s.part_limit is None:
            return True
        parts = sum(r.manager.size for r in self.residents.values())
        if robot.size() + parts > s.part_limit:
            if self.progress is not None:
                self.progress(
                    f"t = {self.world.time:.1f} s: not enough parts in the pool for a robot "
                    f"of {robot.size()}"
                )
            return False
        return True

    def _spot(self, parents: Parents) -> tuple[float, float] | None:
        s = self.settings
        if parents is None or s.child_placement == "clinic":
            return super()._spot(parents)
        a, b = (p.manager.last_position for p in parents)
        spot = near_point(
            0.5 * (a.x + b.x),
            0.5 * (a.y + b.y),
            self._occupied(),
            rng_for(self.seed, "midpoint", self.births),
            radius=s.midpoint_radius,
            clearance=s.midpoint_clearance,
        )
        if spot is None:
            if self.progress is not None:
                self.progress(f"t = {self.world.time:.1f} s: no room near the parents; not born")
            return None
        return spot.x, spot.y

    def _welcome(self, resident: Resident, parents: Parents) -> None:
        s = self.settings
        now = self.world.time
        others = list(self.residents.values())
        charge = initial_charge(
            self.battery,
            now,
            rng_for(self.seed, "charge", resident.birth),
            parents_fitness=(self.fitness(parents[0]), self.fitness(parents[1]))
            if parents
            else None,
            total_fitness=sum(self.fitness(r) for r in others),
            robots=len(others),
            mean=s.initial_charge_mean,
            sigma=s.initial_charge_sigma,
            discharge_fraction=s.discharge_fraction,
            max_charge=s.max_charge,
        )
        manager = resident.manager
        manager.battery_level = manager.initial_charge = charge
        if s.death == "lifespan":
            draw = rng_for(self.seed, "lifespan", resident.birth)
            resident.lifespan = draw.gauss(s.lifespan_mean, s.lifespan_sigma)
        if parents:  # Revolve's did_mate_with, on both, only once the child is born
            for own, partner in (parents, parents[::-1]):
                own.manager.last_mate = own.manager.last_update
                own.manager.mated_with[partner.name] = (
                    own.manager.mated_with.get(partner.name, 0) + 1
                )

    # -- records ---------------------------------------------------------------------------

    def _robot_row(self, resident: Resident, position: Any) -> list:
        p1, p2 = resident.parents if resident.parents else ("", "")
        return [
            self.run_number, resident.id, self.world.time, p1, p2,
            resident.manager.initial_charge, resident.manager.size,
            position.x, position.y, position.z,
        ]  # fmt: skip

    def _fitness_row(self, resident: Resident, value: float) -> list:
        return [*super()._fitness_row(resident, value), self.charge(resident),
                resident.manager.size]  # fmt: skip

    def _summary_row(self) -> list:
        parts = sum(r.manager.size for r in self.residents.values())
        return [
            self.run_number, self.world.time, self.battery.level(self.world.time),
            len(self.residents), parts, self.births, self.deaths,
        ]  # fmt: skip

    def _ended(self, reason: str) -> None:
        self.records.writer("results").writerow([self.run_number, reason])

    # -- snapshots -------------------------------------------------------------------------

    def _scheme_state(self) -> dict[str, Any]:
        return {"battery": (self.battery.charge, self.battery.last_update)}

    def _restore_scheme_state(self, state: dict[str, Any]) -> None:
        self.battery.charge, self.battery.last_update = state["battery"]
