"""The direct-tree genotype: the module tree itself, with its CPG weights (later Revolve's
pyrevolve/genotype/direct_tree). Construction `random_tree`, mutation `direct_tree_mutation`,
crossover `direct_tree_crossover`; all take an optional ``rng`` (see
`pyrevolve.genotype.random_streams`)."""

from .direct_tree_config import DirectTreeCrossoverConfig, DirectTreeGenotypeConfig
from .direct_tree_crossover import direct_tree_crossover
from .direct_tree_genotype import SPIDER_CPG_CONTROLLER, DirectTreeGenotype, pair_key
from .direct_tree_mutation import direct_tree_mutation
from .direct_tree_random_generator import random_tree
from .tree import TreeNode, structural_problem

__all__ = [
    "SPIDER_CPG_CONTROLLER",
    "DirectTreeCrossoverConfig",
    "DirectTreeGenotype",
    "DirectTreeGenotypeConfig",
    "TreeNode",
    "direct_tree_crossover",
    "direct_tree_mutation",
    "pair_key",
    "random_tree",
    "structural_problem",
]
