"""`Individual`: a genotype, the robot it develops into, and what its evaluation gave
(Revolve's ``pyrevolve/evolution/individual.py``)."""

from __future__ import annotations

import os
import pickle
from pathlib import Path
from typing import Any

__all__ = ["Individual"]


class Individual:
    """``Individual(genotype, phenotype=None)``.

    ``fitness`` (None until evaluated, or when the evaluation failed), ``parents`` (the ids of
    the parents, None for the initial population), ``failed_eval_attempt_count``,
    ``behavioural_measurements`` and, for multi-objective runs, ``objectives``.
    """

    def __init__(self, genotype: Any, phenotype: Any = None):
        self.genotype = genotype
        self.phenotype = phenotype
        self.fitness: float | None = None
        self.parents: list[Any] | None = None
        self.failed_eval_attempt_count = 0
        self.behavioural_measurements: Any = None
        self.objectives: list[float] | None = None

    def develop(self) -> Any:
        """Build the phenotype from the genotype (``genotype.develop()``) and return it."""
        self.phenotype = self.genotype.develop()
        return self.phenotype

    def develop_and_measure(self) -> Any:
        """`develop`, then the robot's substrate and its morphological measures, as a
        population does for every individual it makes or reloads."""
        phenotype = self.develop()
        if hasattr(phenotype, "update_substrate"):
            phenotype.update_substrate()
        if hasattr(phenotype, "measure_phenotype"):
            phenotype.measure_phenotype()
        return phenotype

    @property
    def id(self) -> Any:
        """The genotype's id, else the phenotype's. (Revolve asked the phenotype first; here a
        phenotype is named ``robot_{id}``, so the genotype's id is the stable one.)"""
        genotype_id = getattr(self.genotype, "id", None)
        if genotype_id is not None:
            return genotype_id
        return getattr(self.phenotype, "id", None)

    def __repr__(self) -> str:
        return f"Individual_{self.id}({self.fitness})"

    # --- Revolve's exports ---------------------------------------------------------------------
    def export_genotype(self, folder: str | os.PathLike[str]) -> None:
        """``{folder}/genotype_{id}.txt``."""
        self.genotype.export_genotype(Path(folder) / f"genotype_{self.id}.txt")

    def export_phenotype(self, folder: str | os.PathLike[str]) -> None:
        """``{folder}/{id}.yaml`` (the phenotype is developed first if needed)."""
        if self.phenotype is None:
            self.develop()
        self.phenotype.save_file(Path(folder) / f"{self.id}.yaml", conf_type="yaml")

    def export_fitness(self, folder: str | os.PathLike[str]) -> None:
        """``{folder}/fitness_{id}.txt`` holding ``str(fitness)``."""
        (Path(folder) / f"fitness_{self.id}.txt").write_text(str(self.fitness))

    def export(self, folder: str | os.PathLike[str]) -> None:
        """Genotype, phenotype and fitness files and ``individuals/individual_{id}.pkl``."""
        root = Path(folder)
        for sub in ("genotypes", "phenotypes", "individuals"):
            (root / sub).mkdir(parents=True, exist_ok=True)
        self.export_genotype(root / "genotypes")
        self.export_phenotype(root / "phenotypes")
        self.export_fitness(root)
        with open(root / "individuals" / f"individual_{self.id}.pkl", "wb") as f:
            pickle.dump(self, f)
