"""Revolve's ``MutationConfig``."""

from __future__ import annotations

from dataclasses import dataclass

from ...genotype import GenotypeError
from ..config import PlasticodingConfig, _probability

__all__ = ["MutationConfig"]


@dataclass
class MutationConfig:
    """``mutation_prob``: the chance of one change; ``genotype_conf``: the PlasticodingConfig
    new symbols are drawn with."""

    mutation_prob: float
    genotype_conf: PlasticodingConfig

    def __post_init__(self) -> None:
        self.mutation_prob = _probability("mutation_prob", self.mutation_prob)
        if not isinstance(self.genotype_conf, PlasticodingConfig):
            raise GenotypeError(
                "genotype_conf must be a PlasticodingConfig, "
                f"got {type(self.genotype_conf).__name__}"
            )
