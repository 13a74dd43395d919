"""Revolve's ``PlasticodingConfig``, validated eagerly (the operators' configurations are in
`mutation.mutation` and `crossover.crossover`, as in Revolve)."""

from __future__ import annotations

import math
import operator
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from ..genotype import GenotypeError
from .alphabet import Alphabet

__all__ = ["PlasticodingConfig"]


def _number(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise GenotypeError(f"{name} must be a finite number, got {value!r}")
    return float(value)


def _integer(name: str, value: Any, minimum: int) -> int:
    if isinstance(value, bool):
        raise GenotypeError(f"{name} must be an integer, got {value!r}")
    try:
        number = operator.index(value)
    except TypeError:
        raise GenotypeError(f"{name} must be an integer, got {value!r}") from None
    if number < minimum:
        raise GenotypeError(f"{name} must be at least {minimum}, got {number}")
    return number


def _probability(name: str, value: Any) -> float:
    p = _number(name, value)
    if not 0.0 <= p <= 1.0:
        raise GenotypeError(f"{name} is a probability in [0, 1], got {p}")
    return p


@dataclass
class PlasticodingConfig:
    """Revolve's plasticoding settings plus ``seed`` (names the random streams).

    ``initialization_genome``: ``"random"`` or a callable ``(conf, robot_id, rng) ->
    Plasticoding`` that `initialization.random_initialization` hands the work to. Joint
    parameters are drawn in [oscillator_param_min, oscillator_param_max] and the perturb
    commands clamp them to it; weights are drawn in [weight_min, weight_max] and brainperturb
    clamps a connection's weight to [weight_param_min, weight_param_max].
    ``max_structural_modules`` bounds the modules, core included and touch sensors not (no
    module at all is mounted once it is reached). ``i_iterations``: the rewriting rounds.
    """

    initialization_genome: str | Callable[..., Any] = "random"
    e_max_groups: int = 3
    oscillator_param_min: float = 1
    oscillator_param_max: float = 10
    weight_param_min: float = -1
    weight_param_max: float = 1
    weight_min: float = -1
    weight_max: float = 1
    axiom_w: Alphabet | str = Alphabet.CORE_COMPONENT
    i_iterations: int = 3
    max_structural_modules: int = 100
    seed: int = 0

    def __post_init__(self) -> None:
        init = self.initialization_genome
        if init in ("random", "random_initialization"):
            self.initialization_genome = "random"
        elif not callable(init):
            raise GenotypeError(
                f"initialization_genome must be 'random' or a callable, got {init!r}"
            )
        self.e_max_groups = _integer("e_max_groups", self.e_max_groups, 1)
        self.i_iterations = _integer("i_iterations", self.i_iterations, 0)
        self.max_structural_modules = _integer(
            "max_structural_modules", self.max_structural_modules, 1
        )
        self.seed = _integer("seed", self.seed, -(2**63))
        for low, high in (
            ("oscillator_param_min", "oscillator_param_max"),
            ("weight_param_min", "weight_param_max"),
            ("weight_min", "weight_max"),
        ):
            lo, hi = _number(low, getattr(self, low)), _number(high, getattr(self, high))
            if lo > hi:
                raise GenotypeError(f"{low} ({lo}) must not exceed {high} ({hi})")
            setattr(self, low, lo)
            setattr(self, high, hi)
        axiom = self.axiom_w
        if isinstance(axiom, str) and not isinstance(axiom, Alphabet):
            try:
                axiom = Alphabet(axiom)
            except ValueError:
                raise GenotypeError(f"axiom_w must be 'C', got {self.axiom_w!r}") from None
        if axiom is not Alphabet.CORE_COMPONENT:
            raise GenotypeError(f"axiom_w must be 'C' (the core), got {self.axiom_w!r}")
        self.axiom_w = axiom
