"""The multineat side of the CPPNWIN genotype: random CPPNs, mutation and mating, as
Revolve2 1.2.4 calls multineat (``revolve2.standards.genotypes.cppnwin``).

Every operation takes a numpy ``Generator`` and, like Revolve2, seeds a fresh
``multineat.RNG`` with ``Generator.integers(0, 2**31)`` from it, once per CPPN (the body's
first, then the brain's). A random CPPN is multineat's seed genome (``seed_type`` 0: every
input linked to every output, no hidden layer; hidden neurons unsigned sigmoid) mutated
``num_initial_mutations`` times; mutation is one ``MutateWithConstraints(False, BLENDED,
...)``; mating is ``MateWithConstraints(other, False, False, ...)``.

Innovation databases: Revolve2 keeps one per CPPN kind for a whole run and starts it empty
(never initialised from a genome, so its first new neurons and links reuse ids the seed
genome already has: a hidden neuron 1 beside input neuron 1). Functions here take the
database to use; passing ``None`` uses a fresh database initialised from the genome at hand
(``InnovationDatabase.Init_with_genome``), so new neurons and links get ids above the
genome's own. A genome is the same either way until its first structural mutation; from
there the ids differ, and since multineat's later mutations and matings depend on them, so
does the lineage (on the golden chains: 32 of 42 genomes equal, the rest after a new neuron
or link).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import multineat
import numpy as np

__all__ = [
    "BODY_INPUTS",
    "BODY_OUTPUTS",
    "BRAIN_INPUTS",
    "BRAIN_OUTPUTS",
    "make_parameters",
    "mate",
    "multineat_rng",
    "mutate",
    "random_cppn",
]

BODY_INPUTS = 5  # bias (1.0), x, y, z, chain length
BODY_OUTPUTS = 5  # empty, brick, active hinge, rotation 0, rotation 90
BRAIN_INPUTS = 7  # bias (1.0), x1, y1, z1, x2, y2, z2
BRAIN_OUTPUTS = 1  # the weight
BODY_OUTPUT_ACTIVATION = multineat.ActivationFunction.TANH
BRAIN_OUTPUT_ACTIVATION = multineat.ActivationFunction.SIGNED_SINE


def make_parameters(values: Mapping[str, Any]) -> multineat.Parameters:
    """A ``multineat.Parameters`` with ``values`` set on multineat's defaults."""
    params = multineat.Parameters()
    for name, value in values.items():
        setattr(params, name, value)
    return params


def multineat_rng(rng: np.random.Generator) -> multineat.RNG:
    """A multineat RNG seeded from ``rng`` as Revolve2 seeds one."""
    result = multineat.RNG()
    result.Seed(int(rng.integers(0, 2**31)))
    return result


def _database(
    innov_db: multineat.InnovationDatabase | None, genome: multineat.Genome
) -> multineat.InnovationDatabase:
    if innov_db is not None:
        return innov_db
    database = multineat.InnovationDatabase()
    database.Init_with_genome(genome)
    return database


def random_cppn(
    params: multineat.Parameters,
    rng: np.random.Generator,
    *,
    num_inputs: int,
    num_outputs: int,
    output_activation: multineat.ActivationFunction,
    num_initial_mutations: int,
    innov_db: multineat.InnovationDatabase | None = None,
) -> multineat.Genome:
    """A random CPPN (draws one multineat seed from ``rng``)."""
    mrng = multineat_rng(rng)
    genome = multineat.Genome(
        0,  # id
        num_inputs,
        num_inputs,  # hidden units; unused with seed_type 0
        num_outputs,
        False,  # FS-NEAT
        output_activation,
        multineat.ActivationFunction.UNSIGNED_SIGMOID,  # hidden activation
        0,  # seed_type
        params,
        1,  # hidden layers
    )
    database = _database(innov_db, genome)
    for _ in range(num_initial_mutations):
        genome = genome.MutateWithConstraints(
            False, multineat.SearchMode.BLENDED, database, params, mrng
        )
    return genome


def mutate(
    genome: multineat.Genome,
    params: multineat.Parameters,
    rng: np.random.Generator,
    innov_db: multineat.InnovationDatabase | None = None,
) -> multineat.Genome:
    """A mutated copy of ``genome`` (draws one multineat seed from ``rng``)."""
    mrng = multineat_rng(rng)
    return genome.MutateWithConstraints(
        False, multineat.SearchMode.BLENDED, _database(innov_db, genome), params, mrng
    )


def mate(
    first: multineat.Genome,
    second: multineat.Genome,
    params: multineat.Parameters,
    rng: np.random.Generator,
) -> multineat.Genome:
    """The multineat child of two genomes (draws one multineat seed from ``rng``)."""
    mrng = multineat_rng(rng)
    return first.MateWithConstraints(second, False, False, mrng, params)
