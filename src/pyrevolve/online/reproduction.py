"""Random robots and children for online evolution: Revolve's generate / mate / check steps.

Revolve's ``tol`` world made its robots with a tree generator, its children with
``Crossover`` then ``Mutator``, and kept only bodies with a motor whose parts do not
intersect (its "no motors" and body-analyzer checks). Here the genotype operators of an
experiment (`pyrevolve.experiment.genotypes.GenotypeOperators`: direct_tree, plasticoding or
cppnwin) make and mix the genotypes, and `viable` does the two checks, with the analyzer of
`pyrevolve.revolve_bot.analyzer`. Every random draw comes from the `random.Random` it is
given, so a seeded caller gets one result.

These are the steps the online arena (`pyrevolve.online.arena`) and Revolve's manager-script
`pyrevolve.tol.manage.World` (``generate_population``, ``attempt_mate``) both take.
"""

from __future__ import annotations

import random
import warnings
from collections.abc import Mapping
from typing import Any

from ..evolution.population.population import as_child
from ..genotype.random_streams import accepts_keyword, call_with_rng
from ..revolve_bot.analyzer import BodyAnalysis, analyze
from ..revolve_bot.sdf_builder import BodyLayout

__all__ = [
    "DEFAULT_CROSSOVER_PROBABILITY",
    "DEFAULT_GENOTYPE",
    "DEFAULT_MUTATION_PROBABILITY",
    "Development",
    "child_genotype",
    "default_operators",
    "random_genotype",
    "viable",
]

DEFAULT_GENOTYPE = "direct_tree"
DEFAULT_CROSSOVER_PROBABILITY = 0.8  # the offline experiments' defaults (PopulationConfig)
DEFAULT_MUTATION_PROBABILITY = 0.8


class Development:
    """A genotype's viable robot: the `RevolveBot`, its body ``analysis`` (``bounding_box`` is
    Revolve's bbox: drop a robot at ``z = −bounding_box.min.z`` to rest it on the ground)
    and the ``layout`` both were computed from."""

    __slots__ = ("analysis", "layout", "robot")

    def __init__(self, robot: Any, analysis: BodyAnalysis, layout: BodyLayout):
        self.robot, self.analysis, self.layout = robot, analysis, layout


def default_operators(conf: Any = None) -> Any:
    """The genotype operators a manager's ``conf`` names: ``conf.genotype_operators`` when
    it has them (a `GenotypeOperators`), else those of ``conf.genotype`` (default
    ``direct_tree``) with ``conf.genotype_config`` (a mapping, default ``{}``: the genotype's
    defaults), ``conf.crossover_probability`` and ``conf.mutation_probability`` (default 0.8
    each) and ``conf.seed`` (default 0). A bad value raises `ExperimentError` naming it."""
    from ..experiment.genotypes import genotype_operators

    given = getattr(conf, "genotype_operators", None)
    if given is not None:
        return given
    values = getattr(conf, "genotype_config", None) or {}
    if not isinstance(values, Mapping):
        from ..experiment.config import ExperimentError

        raise ExperimentError(
            f"genotype_config: must be a mapping of settings, got {type(values).__name__}"
        )
    return genotype_operators(
        str(getattr(conf, "genotype", None) or DEFAULT_GENOTYPE),
        values,
        seed=int(getattr(conf, "seed", 0) or 0),
        crossover_probability=float(
            _given(conf, "crossover_probability", DEFAULT_CROSSOVER_PROBABILITY)
        ),
        mutation_probability=float(
            _given(conf, "mutation_probability", DEFAULT_MUTATION_PROBABILITY)
        ),
    )


def _given(conf: Any, name: str, default: float) -> Any:
    value = getattr(conf, name, None)
    return default if value is None else value


def viable(genotype: Any) -> Development | None:
    """The robot ``genotype`` develops into, when it has a motor and no intersecting parts
    (Revolve's "no motors" and body-analyzer checks); None otherwise."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # e.g. brains without a controller
        robot = genotype.develop()
    if not robot.hinges():
        return None
    layout = BodyLayout(robot)  # laid out once, for the analyzer and the model
    analysis = analyze(robot, layout=layout)
    if analysis.has_intersections:
        return None
    return Development(robot, analysis, layout)


def random_genotype(operators: Any, robot_id: int, rng: random.Random) -> Any:
    """A new random genotype with id ``robot_id`` (the operators' constructor)."""
    return call_with_rng(operators.constructor, operators.conf, robot_id, rng=rng)


def child_genotype(
    operators: Any,
    first: Any,
    second: Any,
    child_id: int,
    *,
    crossover_rng: random.Random,
    mutation_rng: random.Random,
) -> Any:
    """The child of genotypes ``first`` and ``second``: crossover, then mutation, with id
    ``child_id``. The parents are never changed (Revolve mutated the child in place; a
    crossover that hands back a parent's own object gets a copy first)."""
    parents = [first, second]
    extra = {"child_id": child_id} if accepts_keyword(operators.crossover, "child_id") else {}
    genotype = call_with_rng(
        operators.crossover,
        parents,
        operators.conf,
        operators.crossover_conf,
        rng=crossover_rng,
        **extra,
    )
    genotype = as_child(genotype, child_id, parents)
    mutated = call_with_rng(operators.mutation, genotype, operators.mutation_conf, rng=mutation_rng)
    return as_child(mutated if mutated is not None else genotype, child_id, [])
