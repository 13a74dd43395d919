"""Configuration of the direct-tree genotype (Revolve's ``direct_tree_config.py`` fields and
defaults, flattened as in the tutorial-era file, plus ``seed``)."""

from __future__ import annotations

import math
import operator
from dataclasses import dataclass, fields
from typing import Any

from ..genotype import GenotypeError

__all__ = ["DirectTreeCrossoverConfig", "DirectTreeGenotypeConfig"]

_PROBABILITIES = (
    "init_prob_no_child",
    "init_prob_child_active_joint",
    "init_prob_child_block",
    "mutation_p_duplicate_subtree",
    "mutation_p_delete_subtree",
    "mutation_p_swap_subtree",
    "mutation_p_mutate_oscillators",
    "mutation_p_mutate_oscillator",
)
_MUTATION_SIGMAS = (
    "mutate_oscillator_amplitude_sigma",
    "mutate_oscillator_period_sigma",
    "mutate_oscillator_phase_sigma",
)


def _number(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise GenotypeError(f"{name} must be a finite number, got {value!r}")
    return float(value)


def _integer(name: str, value: Any) -> int:
    if isinstance(value, bool):
        raise GenotypeError(f"{name} must be an integer, got {value!r}")
    try:
        return operator.index(value)
    except TypeError:
        raise GenotypeError(f"{name} must be an integer, got {value!r}") from None


@dataclass
class DirectTreeGenotypeConfig:
    """Bounds, initialisation and mutation settings of the direct-tree genotype.

    ``init_prob_*`` are the chances that a free slot of a new tree stays empty, gets an active
    hinge or gets a brick: each in [0, 1], summing to 1. The ``mutation_p_*`` chances are
    independent. The "oscillator" settings act on the CPG weights this genotype carries: each
    hinge weight moves by N(0, ``mutate_oscillator_period_sigma``) (a hinge's weight sets its
    oscillator's frequency), each coupled pair's weight by N(0,
    ``mutate_oscillator_phase_sigma``) (the coupling sets the phase relation); the CPG has no
    per-hinge amplitude, so ``mutate_oscillator_amplitude_sigma`` and ``max_oscillation`` are
    kept for compatibility only. ``seed`` names the experiment's random streams
    (`pyrevolve.genotype.random_streams`). Invalid values raise `GenotypeError` at once.
    """

    max_parts: int = 50
    min_parts: int = 10
    max_oscillation: float = 5
    init_n_parts_mu: float = 10
    init_n_parts_sigma: float = 4
    init_prob_no_child: float = 0.1
    init_prob_child_active_joint: float = 0.4
    init_prob_child_block: float = 0.5
    mutation_p_duplicate_subtree: float = 0.05
    mutation_p_delete_subtree: float = 0.05
    mutation_p_swap_subtree: float = 0.05
    mutation_p_mutate_oscillators: float = 0.05
    mutation_p_mutate_oscillator: float = 0.05
    mutate_oscillator_amplitude_sigma: float = 0.1
    mutate_oscillator_period_sigma: float = 0.1
    mutate_oscillator_phase_sigma: float = 0.1
    seed: int = 0

    def __post_init__(self) -> None:
        self.max_parts = _integer("max_parts", self.max_parts)
        self.min_parts = _integer("min_parts", self.min_parts)
        self.seed = _integer("seed", self.seed)
        if self.min_parts < 1:
            raise GenotypeError(f"min_parts must be at least 1 (the core), got {self.min_parts}")
        if self.max_parts < 2:
            raise GenotypeError(
                f"max_parts must be at least 2 (a core and one hinge), got {self.max_parts}"
            )
        if self.min_parts > self.max_parts:
            raise GenotypeError(
                f"min_parts ({self.min_parts}) must not exceed max_parts ({self.max_parts})"
            )
        for name in ("max_oscillation", "init_n_parts_mu", "init_n_parts_sigma"):
            setattr(self, name, _number(name, getattr(self, name)))
        if self.max_oscillation <= 0:
            raise GenotypeError(f"max_oscillation must be positive, got {self.max_oscillation}")
        if self.init_n_parts_sigma < 0:
            raise GenotypeError(
                f"init_n_parts_sigma must not be negative, got {self.init_n_parts_sigma}"
            )
        for name in _PROBABILITIES:
            value = _number(name, getattr(self, name))
            if not 0.0 <= value <= 1.0:
                raise GenotypeError(f"{name} is a probability in [0, 1], got {value}")
            setattr(self, name, value)
        total = self.init_prob_no_child + self.init_prob_child_active_joint
        total += self.init_prob_child_block
        if not math.isclose(total, 1.0, abs_tol=1e-9):
            raise GenotypeError(
                "init_prob_no_child + init_prob_child_active_joint + init_prob_child_block "
                f"must sum to 1, got {self.init_prob_no_child} + "
                f"{self.init_prob_child_active_joint} + {self.init_prob_child_block} = {total:g}"
            )
        for name in _MUTATION_SIGMAS:
            value = _number(name, getattr(self, name))
            if value <= 0:
                raise GenotypeError(f"{name} must be positive, got {value}")
            setattr(self, name, value)

    def as_dict(self) -> dict[str, Any]:
        return {f.name: getattr(self, f.name) for f in fields(self)}


@dataclass
class DirectTreeCrossoverConfig:
    """``crossover_prob``: the chance a child is a subtree crossover of its first two parents
    (otherwise it is a copy of the first), as Revolve's ``CrossoverConfig``."""

    crossover_prob: float = 1.0

    def __post_init__(self) -> None:
        self.crossover_prob = _number("crossover_prob", self.crossover_prob)
        if not 0.0 <= self.crossover_prob <= 1.0:
            raise GenotypeError(
                f"crossover_prob is a probability in [0, 1], got {self.crossover_prob}"
            )
