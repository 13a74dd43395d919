"""The interface every genotype implements (Revolve's ``pyrevolve/genotype/genotype.py``)."""

from __future__ import annotations

import os
from abc import ABC, abstractmethod
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..errors import RevolveError

if TYPE_CHECKING:
    from ..revolve_bot import RevolveBot

__all__ = ["Genotype", "GenotypeError"]


class GenotypeError(RevolveError, ValueError):
    """A genotype or genotype configuration that is not valid (the message says why)."""


class Genotype(ABC):
    """A genotype: an ``id`` and a way to develop into a robot, to copy and to save itself."""

    id: Any

    @abstractmethod
    def develop(self, environment: Any = None) -> RevolveBot:
        """The robot (phenotype) this genotype encodes; ``environment`` (a name, as Revolve's
        tag ``paper/frontiers2020_plasticoding`` passes it) matters to a genotype whose robot
        depends on it (a plastic plasticoding) and may be left out by callers and
        implementations that need none."""

    @abstractmethod
    def clone(self, new_id: Any = None) -> Genotype:
        """An independent copy, with ``new_id`` if given (else the same id)."""

    @abstractmethod
    def to_text(self) -> str:
        """The genotype as text (what `export_genotype` writes)."""

    def export_genotype(self, filepath: str | os.PathLike[str]) -> None:
        """Write `to_text` to ``filepath`` (Revolve's ``genotypes/genotype_{id}.txt``)."""
        Path(filepath).write_text(self.to_text())
