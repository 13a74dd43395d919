"""Genotypes: what evolution varies and how a robot develops from it (Revolve's
pyrevolve/genotype/). Every random choice draws from a named stream (`random_streams.rng_for`)."""

from .genotype import Genotype, GenotypeError
from .random_streams import call_with_rng, current_rng, numpy_rng_for, rng_for, using_rng

__all__ = [
    "Genotype",
    "GenotypeError",
    "call_with_rng",
    "current_rng",
    "numpy_rng_for",
    "rng_for",
    "using_rng",
]
