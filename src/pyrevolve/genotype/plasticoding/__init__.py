"""The plasticoding genotype: an L-system grammar that develops into a body and a neural-network
brain (Revolve's pyrevolve/genotype/plasticoding/), by Revolve's rules and with Revolve's random
draws. Modules as in Revolve: `plasticoding` (`Plasticoding`, `Alphabet`, `PlasticodingConfig`),
`initialization` (``random_initialization(conf, robot_id)``), `mutation.mutation` /
`mutation.standard_mutation`, `crossover.crossover` / `crossover.standard_crossover`. The random
operators take an optional ``rng`` (see `pyrevolve.genotype.random_streams`). `plastic`: the
environment-conditioned rules of Revolve's tag ``paper/frontiers2020_plasticoding``
(``PlasticodingConfig(plastic=True)``, ``develop(environment)``)."""

from .alphabet import Alphabet, Grammar, Param, Symbol, build_symbol, param_count
from .config import PlasticodingConfig
from .crossover.crossover import CrossoverConfig
from .crossover.standard_crossover import standard_crossover
from .develop import COLORS, IMU_NEURONS, develop_string
from .initialization import (
    generate_grammar,
    generate_plastic_grammar,
    random_initialization,
    random_plasticoding,
)
from .mutation.mutation import MutationConfig
from .mutation.standard_mutation import generate_symbol, handle_clause, standard_mutation
from .plastic import ENVIRONMENTS, Flavour, PlasticGrammar, build_clause, express
from .plasticoding import Plasticoding, check_grammar, check_plastic_grammar

__all__ = [
    "COLORS",
    "ENVIRONMENTS",
    "IMU_NEURONS",
    "Alphabet",
    "CrossoverConfig",
    "Flavour",
    "Grammar",
    "MutationConfig",
    "Param",
    "PlasticGrammar",
    "Plasticoding",
    "PlasticodingConfig",
    "Symbol",
    "build_clause",
    "build_symbol",
    "check_grammar",
    "check_plastic_grammar",
    "develop_string",
    "express",
    "generate_grammar",
    "generate_plastic_grammar",
    "generate_symbol",
    "handle_clause",
    "param_count",
    "random_initialization",
    "random_plasticoding",
    "standard_crossover",
    "standard_mutation",
]
