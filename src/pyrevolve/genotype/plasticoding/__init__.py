"""The plasticoding genotype: an L-system grammar that develops into a body and a
neural-network brain (`reference/revolve.md` §4.6). Construction `random_plasticoding`,
mutation `standard_mutation`, crossover `standard_crossover`; all take an optional ``rng``
(see `pyrevolve.genotype.random_streams`)."""

from .alphabet import Alphabet, Grammar, Symbol, param_count
from .config import CrossoverConfig, MutationConfig, PlasticodingConfig
from .crossover import standard_crossover
from .develop import COLORS, IMU_NEURONS, develop_string
from .initialization import build_symbol, generate_grammar, random_plasticoding, random_symbol
from .mutation import standard_mutation
from .plasticoding import Plasticoding, check_grammar

__all__ = [
    "COLORS",
    "IMU_NEURONS",
    "Alphabet",
    "CrossoverConfig",
    "Grammar",
    "MutationConfig",
    "Plasticoding",
    "PlasticodingConfig",
    "Symbol",
    "build_symbol",
    "check_grammar",
    "develop_string",
    "generate_grammar",
    "param_count",
    "random_plasticoding",
    "random_symbol",
    "standard_crossover",
    "standard_mutation",
]
