"""`Individual`: a genotype, the robot it develops into, and what its evaluation gave
(Revolve's ``pyrevolve/evolution/individual.py``)."""

from __future__ import annotations

import inspect
import os
import pickle
from pathlib import Path
from typing import Any

from ..experiment.safe_io import atomic_path, write_text_atomically

__all__ = ["Individual"]


def _takes_argument(function: Any) -> bool:
    try:
        parameters = inspect.signature(function).parameters.values()
    except (TypeError, ValueError):
        return False
    return any(
        p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD, p.VAR_POSITIONAL) for p in parameters
    )


class Individual:
    """``Individual(genotype, phenotype=None)``.

    ``fitness`` (None until evaluated, or when the evaluation failed), ``parents`` (the ids of
    the parents, None for the initial population), ``failed_eval_attempt_count``,
    ``behavioural_measurements`` and, for multi-objective runs, ``objectives``. For the
    plasticoding paper's multi-environment runs (one Individual per environment):
    ``consolidated_fitness`` (`pyrevolve.evolution.fronts`) and ``evaluated`` (whether its
    evaluation in its environment was started; a resumed run skips those).
    """

    def __init__(self, genotype: Any, phenotype: Any = None):
        self.genotype = genotype
        self.phenotype = phenotype
        self.fitness: float | None = None
        self.consolidated_fitness: float | None = None
        self.evaluated = False
        self.parents: list[Any] | None = None
        self.failed_eval_attempt_count = 0
        self.behavioural_measurements: Any = None
        self.objectives: list[float] | None = None

    def __setstate__(self, state: dict[str, Any]) -> None:
        # pickles written before these attributes existed load with their defaults
        self.__dict__.update({"consolidated_fitness": None, "evaluated": False, **state})

    def develop(self, environment: str | None = None) -> Any:
        """Build the phenotype from the genotype and return it: ``genotype.develop()``, or
        ``genotype.develop(environment)`` when an environment is given and the genotype's
        ``develop`` takes one (a plastic genotype develops differently per environment)."""
        if environment is not None and _takes_argument(self.genotype.develop):
            self.phenotype = self.genotype.develop(environment)
        else:
            self.phenotype = self.genotype.develop()
        return self.phenotype

    def develop_and_measure(self, environment: str | None = None) -> Any:
        """`develop`, then the robot's substrate and its morphological measures, as a
        population does for every individual it makes or reloads."""
        phenotype = self.develop(environment)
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

    @property
    def phenotype_id(self) -> Any:
        """The robot's id (``robot_7``), else `id`: Revolve's ``Individual.id``, which named
        the files of tag frontiers2020's layout."""
        robot_id = getattr(self.phenotype, "id", None)
        return self.id if robot_id is None else robot_id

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

    def export_consolidated_fitness(self, folder: str | os.PathLike[str]) -> None:
        """``{folder}/consolidated_fitness_{phenotype_id}.txt`` holding
        ``str(consolidated_fitness)`` (tag frontiers2020)."""
        path = Path(folder) / f"consolidated_fitness_{self.phenotype_id}.txt"
        write_text_atomically(path, str(self.consolidated_fitness))

    def export_individual(self, folder: str | os.PathLike[str]) -> None:
        """This individual pickled to ``{folder}/individuals/individual_{phenotype_id}.pkl``
        (tag frontiers2020, whose resume loads these), written whole or not at all."""
        self._pickle(Path(folder) / "individuals" / f"individual_{self.phenotype_id}.pkl")

    def _pickle(self, path: Path) -> None:
        with atomic_path(path) as partial:
            partial.write_bytes(pickle.dumps(self))

    def export(self, folder: str | os.PathLike[str]) -> None:
        """Genotype, phenotype and fitness files and ``individuals/individual_{id}.pkl``."""
        root = Path(folder)
        for sub in ("genotypes", "phenotypes", "individuals"):
            (root / sub).mkdir(parents=True, exist_ok=True)
        self.export_genotype(root / "genotypes")
        self.export_phenotype(root / "phenotypes")
        self.export_fitness(root)
        self._pickle(root / "individuals" / f"individual_{self.id}.pkl")
