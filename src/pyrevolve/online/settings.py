"""The settings of an online run, with the defaults of Revolve's own code.

* `ArenaSettings`: scheme C, the managed population of Hupkes' thesis and the Revolve paper
  (``ElteHupkes/tol-revolve`` at ``3ee67aba``, ``scripts/online-evolve/online_evolve.py``);
  ``scheme: managed``, the default.
* `MeetSettings`: scheme B, mate-on-meet with batteries (the same file at ``a449d133``),
  with the options of ci-group's 2019 "unmanaged" scheme D (drawn lifespans, children near
  their parents, immigrants, a population cap); ``scheme: meet``.
* `OnlineSection`: an experiment file's ``online:`` section, one of them plus the number of
  repetitions.

Every check is a `ValueError` of one line naming the key (``online.KEY: ...``).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields
from typing import Any

from ..evolution.robot_manager import WINDOWS

__all__ = ["SCHEMES", "ArenaSettings", "MeetSettings", "OnlineSection"]


def _fail(name: str, problem: str) -> None:
    raise ValueError(f"online.{name}: {problem}")


@dataclass(frozen=True)
class _Shared:
    """What every scheme has: the world, the clinic, the windows, the bookkeeping."""

    population_size: int = 15
    evaluation_time: float = 12.0
    warmup_time: float = 3.0
    pose_update_frequency: float = 5.0
    insert_interval: float = 1.0
    log_interval: float = 5.0
    birth_clinic_diameter: float = 4.0
    drop_height: float = 0.25
    min_drop_distance: float = 0.25
    generation_attempts: int = 100
    timestep: float = 0.003
    controller_update_rate: float = 8.0
    window: str = "revolve_2016"
    area_uniform_clinic: bool = False
    snapshot_interval: float = 100.0
    max_time: float | None = None  # simulated seconds; none: until the scheme's own stop

    def __post_init__(self) -> None:
        positive = (
            "evaluation_time", "pose_update_frequency", "insert_interval", "log_interval",
            "birth_clinic_diameter", "timestep", "controller_update_rate", "snapshot_interval",
        )  # fmt: skip
        for name in positive:
            if not getattr(self, name) > 0:
                _fail(name, f"must be positive, got {getattr(self, name)}")
        if self.max_time is not None and not self.max_time > 0:
            _fail("max_time", f"must be positive, got {self.max_time}")
        for name in ("warmup_time", "drop_height", "min_drop_distance"):
            if getattr(self, name) < 0:
                _fail(name, f"must not be negative, got {getattr(self, name)}")
        for name in ("population_size", "generation_attempts"):
            if getattr(self, name) < 1:
                _fail(name, f"must be at least 1, got {getattr(self, name)}")
        if self.window not in WINDOWS:
            _fail("window", f"must be one of {', '.join(WINDOWS)}")


@dataclass(frozen=True)
class ArenaSettings(_Shared):
    """Every number of scheme C, with the defaults of the thesis runs (``birth_interval``
    defaults to warm-up + evaluation time, ``death_interval`` to twice that)."""

    population_limit: int = 30
    birth_limit: int = 3000
    tournament_size: int = 4
    max_mating_attempts: int = 5
    kill_fraction: float = 0.7
    birth_interval: float | None = None
    death_interval: float | None = None
    cull_cap: str = "world_order"

    def __post_init__(self) -> None:
        super().__post_init__()
        for name in ("birth_interval", "death_interval"):
            value = getattr(self, name)
            if value is not None and not value > 0:
                _fail(name, f"must be positive, got {value}")
        for name in ("tournament_size", "max_mating_attempts"):
            if getattr(self, name) < 1:
                _fail(name, f"must be at least 1, got {getattr(self, name)}")
        if self.population_limit < self.population_size:
            _fail(
                "population_limit",
                f"{self.population_limit} is below the population size {self.population_size}",
            )
        if self.birth_limit < self.population_size:
            _fail(
                "birth_limit",
                f"{self.birth_limit} is below the population size {self.population_size} "
                "(the first robots are births too)",
            )
        if self.population_limit < 2 * self.tournament_size + 1:
            _fail(
                "population_limit",
                f"{self.population_limit} leaves no room for two tournaments of "
                f"{self.tournament_size} and a child",
            )
        if not 0 < self.kill_fraction <= 1:
            _fail("kill_fraction", f"must be in (0, 1], got {self.kill_fraction}")
        if self.cull_cap not in ("world_order", "least_fit_first"):
            _fail("cull_cap", "must be world_order or least_fit_first")

    @property
    def births_every(self) -> float:
        return self.birth_interval or self.warmup_time + self.evaluation_time

    @property
    def deaths_every(self) -> float:
        return self.death_interval or 2 * self.births_every


@dataclass(frozen=True)
class MeetSettings(_Shared):
    """Scheme B's numbers (its last version, 2016-03-17), and scheme D's options.

    Energy is in part-seconds: one unit runs one body part for one simulated second. A
    robot's charge is its initial charge − age × parts; it dies when that is ≤ 0. The world
    battery starts at ``initial_world_charge`` and gains ``charge_rate`` a second; each
    robot's initial charge is taken from it.
    """

    population_size: int = 12
    pose_update_frequency: float = 8.0
    warmup_time: float = 1.0
    log_interval: float = 2.0
    birth_clinic_diameter: float = 3.0
    # mating: both robots must accept (`rules.will_mate_with`); one attempt per check
    mating_interval: float = 3.0
    max_pair_children: int = 4
    gestation_period: float = 360.0
    mating_distance: float = 50.0  # 1 m until 2016-02-15: robots that meet
    mating_fitness_threshold: float | None = 0.5  # none: fitness plays no part (scheme D)
    mature_age: float | None = None  # none: the warm-up time (scheme D: 5 s)
    best_partner: bool = False  # Revolve's sort takes the least fit acceptable partner
    strict_pair_limit: bool = False  # Revolve allows one child more than max_pair_children
    fitness_limit: float | None = None  # a fitness above it scores 0 (scheme C: 1.0)
    # deaths: "battery" (scheme B) or a "lifespan" ~ N(mean, sigma) drawn at birth (scheme D)
    death: str = "battery"
    death_interval: float = 3.0
    initial_world_charge: float = 100000.0
    charge_rate: float = 200.0
    max_charge: float = 270000.0
    initial_charge_mean: float = 45000.0
    initial_charge_sigma: float = 22500.0
    discharge_fraction: float = 0.5
    lifespan_mean: float = 120.0
    lifespan_sigma: float = 1.0
    # limits: a birth is refused above the part pool; no mating at the population limit
    part_limit: int | None = 300
    population_limit: int | None = None  # scheme D: 50
    immigrants_below: int | None = None  # scheme D: 20 (random robots join below it)
    # where a child is born: "clinic" (scheme B) or "midpoint" of its parents (scheme D)
    child_placement: str = "clinic"
    midpoint_radius: float = 2.0
    midpoint_clearance: float = 0.7
    # the run's end: "extinction" at or below this many robots, "stable" past this age
    extinction_at: int = 3
    stable_time: float = 36000.0

    def __post_init__(self) -> None:
        super().__post_init__()
        positive = ("mating_interval", "death_interval", "lifespan_mean", "midpoint_radius",
                    "stable_time")  # fmt: skip
        for name in positive:
            if not getattr(self, name) > 0:
                _fail(name, f"must be positive, got {getattr(self, name)}")
        not_negative = (
            "max_pair_children", "gestation_period", "mating_distance", "initial_world_charge",
            "charge_rate", "max_charge", "initial_charge_mean", "initial_charge_sigma",
            "discharge_fraction", "lifespan_sigma", "midpoint_clearance", "extinction_at",
        )  # fmt: skip
        for name in not_negative:
            if getattr(self, name) < 0:
                _fail(name, f"must not be negative, got {getattr(self, name)}")
        for name in ("mating_fitness_threshold", "mature_age", "fitness_limit"):
            value = getattr(self, name)
            if value is not None and value < 0:
                _fail(name, f"must not be negative, got {value}")
        if self.death not in ("battery", "lifespan"):
            _fail("death", f"must be battery or lifespan, got {self.death!r}")
        if self.child_placement not in ("clinic", "midpoint"):
            _fail("child_placement", f"must be clinic or midpoint, got {self.child_placement!r}")
        for name in ("part_limit", "population_limit", "immigrants_below"):
            value = getattr(self, name)
            if value is not None and value < 1:
                _fail(name, f"must be at least 1, got {value}")
        if self.population_size <= self.extinction_at:
            _fail(
                "extinction_at",
                f"{self.extinction_at} robots would end the run at its start (population size "
                f"{self.population_size})",
            )
        if self.population_limit is not None and self.population_limit < self.population_size:
            _fail(
                "population_limit",
                f"{self.population_limit} is below the population size {self.population_size}",
            )

    @property
    def maturity(self) -> float:
        return self.warmup_time if self.mature_age is None else self.mature_age


SCHEMES: dict[str, type[_Shared]] = {"managed": ArenaSettings, "meet": MeetSettings}


@dataclass(frozen=True)
class OnlineSection:
    """An experiment file's ``online:`` section: its scheme, the arena's settings for it,
    and how many independent arenas (repetitions, each with its own seed) to run."""

    scheme: str = "managed"
    repetitions: int = 1
    settings: Any = None  # ArenaSettings or MeetSettings (default: the scheme's)

    def __post_init__(self) -> None:
        if self.scheme not in SCHEMES:
            _fail("scheme", f"unknown {self.scheme!r} (one of {', '.join(SCHEMES)})")
        if self.repetitions < 1:
            _fail("repetitions", f"must be at least 1, got {self.repetitions}")
        if self.settings is None:
            object.__setattr__(self, "settings", SCHEMES[self.scheme]())

    def to_dict(self) -> dict[str, Any]:
        """Flat, as written in the file (stored with the experiment)."""
        values = {f.name: getattr(self.settings, f.name) for f in fields(self.settings)}
        return {"scheme": self.scheme, "repetitions": self.repetitions, **values}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> OnlineSection:
        """From `to_dict`'s form (values already typed)."""
        values = dict(data)
        scheme = values.pop("scheme", "managed")
        repetitions = values.pop("repetitions", 1)
        return cls(scheme, repetitions, SCHEMES[scheme](**values))
