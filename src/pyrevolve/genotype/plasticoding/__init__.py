"""The plasticoding genotype: an L-system grammar that develops into a body and a neural-network
brain (Revolve's pyrevolve/genotype/plasticoding/), by Revolve's rules and with Revolve's random
draws. Modules as in Revolve: `plasticoding` (`Plasticoding`, `Alphabet`, `PlasticodingConfig`),
`initialization` (``random_initialization(conf, robot_id)``), `mutation.mutation` /
`mutation.standard_mutation`, `crossover.crossover` / `crossover.standard_crossover`. The random
operators take an optional ``rng`` (see `pyrevolve.genotype.random_streams`)."""

from .alphabet import Alphabet, Grammar, Param, Symbol, build_symbol, param_count
from .config import PlasticodingConfig
from .crossover.crossover import CrossoverConfig
from .crossover.standard_crossover import standard_crossover
from .develop import COLORS, IMU_NEURONS, develop_string
from .initialization import generate_grammar, random_initialization, random_plasticoding
from .mutation.mutation import MutationConfig
from .mutation.standard_mutation import generate_symbol, standard_mutation
from .plasticoding import Plasticoding, check_grammar

__all__ = [
    "COLORS",
    "IMU_NEURONS",
    "Alphabet",
    "CrossoverConfig",
    "Grammar",
    "MutationConfig",
    "Param",
    "Plasticoding",
    "PlasticodingConfig",
    "Symbol",
    "build_symbol",
    "check_grammar",
    "develop_string",
    "generate_grammar",
    "generate_symbol",
    "param_count",
    "random_initialization",
    "random_plasticoding",
    "standard_crossover",
    "standard_mutation",
]
