"""Configuration of the CPPNWIN genotype (``genotype: cppnwin``): the experiment file's
``genotype_config`` keys, and the operators' configurations."""

from __future__ import annotations

import math
import operator
from collections.abc import Mapping
from dataclasses import dataclass, field, fields
from typing import Any

from ..genotype import GenotypeError

__all__ = [
    "REVOLVE2_MAX_PARTS",
    "REVOLVE2_MULTINEAT_PARAMS",
    "REVOLVE2_NUM_INITIAL_MUTATIONS",
    "CppnwinConfig",
    "CppnwinCrossoverConfig",
    "CppnwinMutationConfig",
    "multineat_parameter_names",
]

REVOLVE2_MAX_PARTS = 10  # the body develop's part limit (the core included)
REVOLVE2_NUM_INITIAL_MUTATIONS = 5  # mutations that make a random CPPN from the seed genome

# The multineat parameters Revolve2 sets for both the body and the brain CPPN (all others
# keep multineat's defaults).
REVOLVE2_MULTINEAT_PARAMS: dict[str, float | bool] = {
    "MutateRemLinkProb": 0.02,
    "RecurrentProb": 0.0,
    "OverallMutationRate": 0.15,
    "MutateAddLinkProb": 0.08,
    "MutateAddNeuronProb": 0.01,
    "MutateWeightsProb": 0.90,
    "MaxWeight": 8.0,
    "WeightMutationMaxPower": 0.2,
    "WeightReplacementMaxPower": 1.0,
    "MutateActivationAProb": 0.0,
    "ActivationAMutationMaxPower": 0.5,
    "MinActivationA": 0.05,
    "MaxActivationA": 6.0,
    "MutateNeuronActivationTypeProb": 0.03,
    "MutateOutputActivationFunction": False,
    "ActivationFunction_SignedSigmoid_Prob": 0.0,
    "ActivationFunction_UnsignedSigmoid_Prob": 0.0,
    "ActivationFunction_Tanh_Prob": 1.0,
    "ActivationFunction_TanhCubic_Prob": 0.0,
    "ActivationFunction_SignedStep_Prob": 1.0,
    "ActivationFunction_UnsignedStep_Prob": 0.0,
    "ActivationFunction_SignedGauss_Prob": 1.0,
    "ActivationFunction_UnsignedGauss_Prob": 0.0,
    "ActivationFunction_Abs_Prob": 0.0,
    "ActivationFunction_SignedSine_Prob": 1.0,
    "ActivationFunction_UnsignedSine_Prob": 0.0,
    "ActivationFunction_Linear_Prob": 1.0,
    "MutateNeuronTraitsProb": 0.0,
    "MutateLinkTraitsProb": 0.0,
    "AllowLoops": False,
}


def multineat_parameter_names() -> dict[str, type]:
    """The settable plain fields of ``multineat.Parameters`` and their types."""
    import multineat

    params = multineat.Parameters()
    names: dict[str, type] = {}
    for name in dir(params):
        if name.startswith("_"):
            continue
        try:
            value = getattr(params, name)
        except TypeError:  # CustomConstraints: a callable slot, not a number
            continue
        if isinstance(value, bool | int | float) and not callable(value):
            names[name] = type(value)
    return names


def _integer(name: str, value: Any, minimum: int) -> int:
    if isinstance(value, bool):
        raise GenotypeError(f"{name} must be an integer, got {value!r}")
    try:
        number = operator.index(value)
    except TypeError:
        raise GenotypeError(f"{name} must be an integer, got {value!r}") from None
    if number < minimum:
        raise GenotypeError(f"{name} must be at least {minimum}, got {number}")
    return number


def _probability(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise GenotypeError(f"{name} must be a number, got {value!r}")
    if not 0.0 <= value <= 1.0:
        raise GenotypeError(f"{name} is a probability in [0, 1], got {value}")
    return float(value)


@dataclass
class CppnwinConfig:
    """The CPPNWIN genotype's settings; the defaults are Revolve2 1.2.4's.

    ``max_parts``: the most modules a body develops into, the core included (Revolve2: 10;
    it also sets where the core sits on the CPPN's input grid, at ``max_parts + 1`` on every
    axis, as in Revolve2). ``num_initial_mutations``: the mutations that turn multineat's
    seed genome into a random CPPN. ``multineat_params``: multineat ``Parameters`` fields
    that override Revolve2's values (`REVOLVE2_MULTINEAT_PARAMS`) for the body and brain
    CPPNs alike, e.g. ``{MutateAddNeuronProb: 0.05}``; they drive random genomes, mutation
    and crossover. ``seed`` names the experiment's random streams.
    """

    max_parts: int = REVOLVE2_MAX_PARTS
    num_initial_mutations: int = REVOLVE2_NUM_INITIAL_MUTATIONS
    multineat_params: Mapping[str, Any] = field(default_factory=dict)
    seed: int = 0

    def __post_init__(self) -> None:
        self.max_parts = _integer("max_parts", self.max_parts, 1)
        self.num_initial_mutations = _integer(
            "num_initial_mutations", self.num_initial_mutations, 0
        )
        self.seed = _integer("seed", self.seed, -(2**63))
        if not isinstance(self.multineat_params, Mapping):
            raise GenotypeError(
                f"multineat_params must be a mapping of multineat Parameters fields, "
                f"got {self.multineat_params!r}"
            )
        known = multineat_parameter_names()
        checked: dict[str, Any] = {}
        for key, value in self.multineat_params.items():
            kind = known.get(str(key))
            if kind is None:
                raise GenotypeError(f"multineat_params.{key}: not a multineat Parameters field")
            where = f"multineat_params.{key}"
            if kind is bool:
                if not isinstance(value, bool):
                    raise GenotypeError(f"{where} must be true or false, got {value!r}")
            elif kind is int:
                value = _integer(where, value, -(2**31))
            elif (
                isinstance(value, bool)
                or not isinstance(value, int | float)
                or not math.isfinite(value)
            ):
                raise GenotypeError(f"{where} must be a finite number, got {value!r}")
            else:
                value = float(value)
            checked[str(key)] = value
        self.multineat_params = checked

    def parameter_values(self) -> dict[str, Any]:
        """Revolve2's multineat settings with this config's overrides."""
        return {**REVOLVE2_MULTINEAT_PARAMS, **self.multineat_params}

    def as_dict(self) -> dict[str, Any]:
        return {f.name: getattr(self, f.name) for f in fields(self)}


@dataclass
class CppnwinMutationConfig:
    """``mutation_prob``: the chance an offspring's body and brain CPPNs are mutated
    (Revolve2 always mutates: 1.0); ``genotype_conf``: the genotype's settings."""

    mutation_prob: float
    genotype_conf: CppnwinConfig

    def __post_init__(self) -> None:
        self.mutation_prob = _probability("mutation_prob", self.mutation_prob)
        if not isinstance(self.genotype_conf, CppnwinConfig):
            raise GenotypeError(
                f"genotype_conf must be a CppnwinConfig, got {type(self.genotype_conf).__name__}"
            )


@dataclass
class CppnwinCrossoverConfig:
    """``crossover_prob``: the chance a child is the multineat mating of its first two
    parents (otherwise a copy of the first); Revolve2 always mates: 1.0."""

    crossover_prob: float = 1.0

    def __post_init__(self) -> None:
        self.crossover_prob = _probability("crossover_prob", self.crossover_prob)
