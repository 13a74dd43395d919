"""The settings of an online run: every number of scheme C (`ArenaSettings`), and what an
experiment file's ``online:`` section adds to them (`OnlineSection`)."""

from __future__ import annotations

from dataclasses import dataclass, fields

from ..evolution.robot_manager import WINDOWS

__all__ = ["ArenaSettings", "OnlineSection"]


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
    snapshot_interval: float = 100.0
    max_time: float | None = None  # simulated seconds; none: until the birth limit

    def __post_init__(self) -> None:
        positive = (
            "evaluation_time", "pose_update_frequency", "insert_interval", "log_interval",
            "birth_clinic_diameter", "timestep", "controller_update_rate", "snapshot_interval",
        )  # fmt: skip
        for name in positive:
            if not getattr(self, name) > 0:
                raise ValueError(f"online.{name}: must be positive, got {getattr(self, name)}")
        for name in ("birth_interval", "death_interval", "max_time"):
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


@dataclass(frozen=True)
class OnlineSection(ArenaSettings):
    """An experiment file's ``online:`` section: the arena's settings, and how many
    independent arenas (repetitions, each with its own seed) the experiment runs."""

    repetitions: int = 1

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.repetitions < 1:
            raise ValueError(f"online.repetitions: must be at least 1, got {self.repetitions}")

    def arena(self) -> ArenaSettings:
        """The settings each repetition's arena runs with."""
        names = {f.name for f in fields(ArenaSettings)}
        return ArenaSettings(**{n: getattr(self, n) for n in names})
