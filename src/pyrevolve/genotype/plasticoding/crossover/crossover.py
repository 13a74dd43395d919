"""Revolve's ``CrossoverConfig``."""

from __future__ import annotations

from dataclasses import dataclass

from ..config import _probability

__all__ = ["CrossoverConfig"]


@dataclass
class CrossoverConfig:
    """``crossover_prob``: the chance a child mixes its parents' rules (else it copies
    parent 0's grammar)."""

    crossover_prob: float

    def __post_init__(self) -> None:
        self.crossover_prob = _probability("crossover_prob", self.crossover_prob)
