"""The CPPNWIN genotype (``genotype: cppnwin``): Revolve2 1.2.4's CPPNWIN body genotype (V1
modules grown on a grid, each asked of a CPPN) and its CPG-brain genotype (CPG weights asked
of a second CPPN at the hinges' grid positions), on multineat, with Revolve2's random
genomes, mutation and crossover. Genomes serialise as Revolve2 stores them, so a genome from
a Revolve2 database loads here (`CppnwinGenotype.from_revolve2`, `read_revolve2_database`)
and develops into the same body. Modules: `config`, `neat` (the multineat calls),
`develop` (Revolve2's body and brain rules and how they map onto Revolve's modules and CPG),
`genotype` (the genotype and its operators)."""

from .config import (
    REVOLVE2_MAX_PARTS,
    REVOLVE2_MULTINEAT_PARAMS,
    REVOLVE2_NUM_INITIAL_MUTATIONS,
    CppnwinConfig,
    CppnwinCrossoverConfig,
    CppnwinMutationConfig,
)
from .develop import (
    CPG_CONTROLLER,
    CpgMapping,
    Revolve2Cpg,
    Revolve2Module,
    develop_revolve2_body,
    develop_revolve2_cpg,
    map_cpg,
    to_revolve_body,
)
from .genotype import (
    CppnwinGenotype,
    cppnwin_crossover,
    cppnwin_mutation,
    numpy_generator,
    random_cppnwin,
    read_revolve2_database,
    revolve2_crossover,
    revolve2_mutate,
    revolve2_random,
)

__all__ = [
    "CPG_CONTROLLER",
    "REVOLVE2_MAX_PARTS",
    "REVOLVE2_MULTINEAT_PARAMS",
    "REVOLVE2_NUM_INITIAL_MUTATIONS",
    "CpgMapping",
    "CppnwinConfig",
    "CppnwinCrossoverConfig",
    "CppnwinGenotype",
    "CppnwinMutationConfig",
    "Revolve2Cpg",
    "Revolve2Module",
    "cppnwin_crossover",
    "cppnwin_mutation",
    "develop_revolve2_body",
    "develop_revolve2_cpg",
    "map_cpg",
    "numpy_generator",
    "random_cppnwin",
    "read_revolve2_database",
    "revolve2_crossover",
    "revolve2_mutate",
    "revolve2_random",
    "to_revolve_body",
]
