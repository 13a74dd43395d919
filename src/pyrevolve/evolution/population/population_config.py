"""`PopulationConfig`: how a population is made, varied, evaluated and managed (Revolve's
``pyrevolve/evolution/population/population_config.py``, tutorial-era and later fields)."""

from __future__ import annotations

import math
import numbers
import warnings
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from ..fronts import check_front
from ..pop_management.generational import generational_population_management

__all__ = ["PopulationConfig", "is_generational"]


def is_generational(function: Any) -> bool:
    """Whether ``function`` is `generational_population_management` (or a partial of it)."""
    while function is not None:
        if function is generational_population_management:
            return True
        function = getattr(function, "func", None)  # functools.partial
    return False


@dataclass
class PopulationConfig:
    """Revolve's population settings, checked when created (a bad value raises ValueError or
    TypeError naming the field).

    Call shapes: ``genotype_constructor(genotype_conf, robot_id)``,
    ``mutation_operator(genotype, mutation_conf)``,
    ``crossover_operator(parents, genotype_conf, crossover_conf)`` (None: no crossover; each
    child then copies ``selection(individuals)``), ``parent_selection(individuals) -> list``,
    ``population_management(old, new, selector)`` with ``population_management_selector``,
    ``fitness_function(robot_manager, robot)``. Each of them may also take a keyword ``rng``,
    which the population then passes (`pyrevolve.genotype.random_streams`). Exactly one of
    ``fitness_function`` and ``objective_functions`` (a list, for multi-objective runs) is set.
    ``offspring_size`` defaults to ``population_size``; generational management needs them
    equal. An evaluation lasts ``grace_time + evaluation_time`` seconds. ``seed`` drives every
    draw of the population; give the genotype config the same seed. ``measure_individuals``
    (later Revolve; ``--measure-individuals``) False skips the morphological measures of new
    individuals. ``random_offspring`` makes each generation's offspring new random genotypes
    instead of children (the thesis's random search baseline); survivors are still chosen by
    ``population_management``.

    ``environments`` (Revolve tag frontiers2020: a mapping of environment names to insertion
    heights) makes a multi-environment population (`EnvironmentsPopulation`); then
    ``fitness_function`` may be a mapping environment → function, and ``front`` (one of
    `pyrevolve.evolution.fronts.FRONTS`, or None) says how the environments' fitnesses are
    consolidated.
    """

    population_size: int
    genotype_constructor: Callable[..., Any]
    genotype_conf: Any
    fitness_function: Callable[..., Any] | Mapping[str, Callable[..., Any]] | None
    mutation_operator: Callable[..., Any]
    mutation_conf: Any
    crossover_operator: Callable[..., Any] | None
    crossover_conf: Any
    selection: Callable[..., Any] | None
    parent_selection: Callable[..., Any] | None
    population_management: Callable[..., Any]
    population_management_selector: Callable[..., Any] | None
    evaluation_time: float
    experiment_name: str
    experiment_management: Any = None
    offspring_size: int | None = None
    next_robot_id: int = 1
    grace_time: float = 0.0
    objective_functions: Sequence[Callable[..., Any]] | None = None
    seed: int = 0
    measure_individuals: bool = True
    random_offspring: bool = False  # tol-revolve's --disable-evolution: random search
    environments: Mapping[str, Any] | None = None
    front: str | None = None

    def __post_init__(self) -> None:
        self.population_size = _count("population_size", self.population_size)
        if self.offspring_size is None:
            self.offspring_size = self.population_size
        self.offspring_size = _count("offspring_size", self.offspring_size)
        if not isinstance(self.next_robot_id, numbers.Integral) or isinstance(
            self.next_robot_id, bool
        ):
            raise TypeError(f"next_robot_id must be an integer, got {self.next_robot_id!r}")
        if not isinstance(self.seed, numbers.Integral) or isinstance(self.seed, bool):
            raise TypeError(f"seed must be an integer, got {self.seed!r}")
        self.seed = int(self.seed)
        self.evaluation_time = _time("evaluation_time", self.evaluation_time, positive=True)
        self.grace_time = _time("grace_time", self.grace_time, positive=False)
        for name in ("genotype_constructor", "mutation_operator", "population_management"):
            _callable(name, getattr(self, name))
        if self.crossover_operator is not None:
            _callable("crossover_operator", self.crossover_operator)
            _callable("parent_selection (needed with a crossover_operator)", self.parent_selection)
        else:
            _callable("selection (needed without a crossover_operator)", self.selection)
        if self.population_management_selector is not None:
            _callable("population_management_selector", self.population_management_selector)
        has_objectives = self.objective_functions is not None
        if (self.fitness_function is None) == (not has_objectives):
            raise ValueError(
                "set exactly one of fitness_function and objective_functions "
                f"(fitness_function={self.fitness_function!r}, "
                f"objective_functions={self.objective_functions!r})"
            )
        check_front(self.front)
        if self.environments is not None:
            self._check_environments()
        elif self.fitness_function is not None:
            _callable("fitness_function", self.fitness_function)
        if self.objective_functions is not None:
            self.objective_functions = list(self.objective_functions)
            if not self.objective_functions:
                raise ValueError("objective_functions must not be empty")
            for i, function in enumerate(self.objective_functions):
                _callable(f"objective_functions[{i}]", function)
        if is_generational(self.population_management) and (
            self.offspring_size != self.population_size
        ):
            raise ValueError(
                "generational population management replaces the whole population: "
                f"offspring_size ({self.offspring_size}) must equal population_size "
                f"({self.population_size})"
            )
        genotype_seed = getattr(self.genotype_conf, "seed", None)
        if isinstance(genotype_seed, int) and genotype_seed != self.seed:
            warnings.warn(
                f"genotype_conf.seed ({genotype_seed}) differs from PopulationConfig.seed "
                f"({self.seed}): the genotypes' own random streams follow genotype_conf.seed",
                UserWarning,
                stacklevel=3,
            )

    def _check_environments(self) -> None:
        environments = self.environments
        if not isinstance(environments, Mapping) or not environments:
            raise TypeError(f"environments must be a non-empty mapping, got {environments!r}")
        if self.objective_functions is not None:
            raise ValueError("objective_functions and environments cannot be combined")
        function = self.fitness_function
        if isinstance(function, Mapping):
            missing = [e for e in environments if e not in function]
            if missing:
                raise ValueError(f"fitness_function has no function for {', '.join(missing)}")
            for environment in environments:
                _callable(f"fitness_function[{environment!r}]", function[environment])
        else:
            _callable("fitness_function", function)

    @property
    def total_evaluation_time(self) -> float:
        """``grace_time + evaluation_time``: how long a robot lives in the simulator."""
        return self.grace_time + self.evaluation_time


def _count(name: str, value: Any) -> int:
    if not isinstance(value, numbers.Integral) or isinstance(value, bool):
        raise TypeError(f"{name} must be an integer, got {value!r}")
    if value < 1:
        raise ValueError(f"{name} must be at least 1, got {value}")
    return int(value)


def _time(name: str, value: Any, *, positive: bool) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a number of seconds, got {value!r}")
    number = float(value)
    if not math.isfinite(number) or number < 0 or (positive and number == 0):
        bound = "positive" if positive else "non-negative"
        raise ValueError(f"{name} must be a finite, {bound} number of seconds, got {value!r}")
    return number


def _callable(name: str, value: Any) -> None:
    if not callable(value):
        raise TypeError(f"{name} must be callable, got {value!r}")
