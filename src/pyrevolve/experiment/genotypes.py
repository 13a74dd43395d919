"""The genotypes an experiment file can name, and how each one is wired into a population."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, fields
from typing import Any

from .config import ExperimentError

__all__ = ["GenotypeOperators", "genotype_operators"]


@dataclass(frozen=True)
class GenotypeOperators:
    """Revolve's call signatures: ``constructor(conf, id)``, ``mutation(genotype, mutation_conf)``,
    ``crossover(parents, conf, crossover_conf)``, plus ``from_text(text, id)`` for resuming."""

    conf: Any
    constructor: Callable[..., Any]
    mutation: Callable[..., Any]
    mutation_conf: Any
    crossover: Callable[..., Any]
    crossover_conf: Any
    from_text: Callable[[str, int], Any]


def _config(cls: type, values: Mapping[str, Any], seed: int) -> Any:
    known = {f.name for f in fields(cls)} - {"seed"}
    for key in values:
        if key not in known:
            raise ExperimentError(
                f"genotype_config.{key}: unknown key (known: {', '.join(sorted(known))})"
            )
    try:
        return cls(**{**values, "seed": seed})
    except (ValueError, TypeError) as exc:
        raise ExperimentError(f"genotype_config: {exc}") from None


def genotype_operators(
    kind: str,
    values: Mapping[str, Any],
    *,
    seed: int,
    crossover_probability: float,
    mutation_probability: float,
) -> GenotypeOperators:
    """The operators of genotype ``kind`` (``direct_tree``, ``plasticoding`` or ``cppnwin``)."""
    if kind == "direct_tree":
        from ..genotype import direct_tree as dt

        conf = _config(dt.DirectTreeGenotypeConfig, values, seed)
        return GenotypeOperators(
            conf,
            dt.random_tree,
            dt.direct_tree_mutation,
            conf,
            dt.direct_tree_crossover,
            dt.DirectTreeCrossoverConfig(crossover_probability),
            lambda text, i: dt.DirectTreeGenotype.from_text(text, i),
        )
    if kind == "plasticoding":
        from ..genotype import plasticoding as pc

        conf = _config(pc.PlasticodingConfig, values, seed)
        return GenotypeOperators(
            conf,
            pc.random_plasticoding,
            pc.standard_mutation,
            pc.MutationConfig(mutation_probability, conf),
            pc.standard_crossover,
            pc.CrossoverConfig(crossover_probability),
            lambda text, i: pc.Plasticoding.from_text(text, i, conf),
        )
    if kind == "cppnwin":
        from ..genotype import cppnwin as cw

        conf = _config(cw.CppnwinConfig, values, seed)
        return GenotypeOperators(
            conf,
            cw.random_cppnwin,
            cw.cppnwin_mutation,
            cw.CppnwinMutationConfig(mutation_probability, conf),
            cw.cppnwin_crossover,
            cw.CppnwinCrossoverConfig(crossover_probability),
            lambda text, i: cw.CppnwinGenotype.from_text(text, i, conf),
        )
    raise ExperimentError(f"genotype: unknown type {kind!r} (direct_tree, plasticoding, cppnwin)")
