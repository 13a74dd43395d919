"""Revolve's plasticoding ``standard_crossover``: each rule from one of two parents.

The draws are Revolve's (``random.uniform`` then one ``randint(0, 1)`` per letter), so a
stream seeded as Revolve seeded the global ``random`` gives Revolve's child. A plastic
genotype's letter brings all its flavours.

Two call forms: master's ``standard_crossover(parents, genotype_conf, crossover_conf)`` and
the tag ``paper/frontiers2020_plasticoding``'s ``standard_crossover(environments, parents,
genotype_conf, crossover_conf)``, told apart by the first argument (a mapping of environment
names is the tag's).
"""

from __future__ import annotations

import random
from collections.abc import Mapping, Sequence
from typing import Any

from ...genotype import GenotypeError
from ...random_streams import resolve_rng
from ..alphabet import Alphabet
from ..config import PlasticodingConfig
from ..plasticoding import Plasticoding
from .crossover import CrossoverConfig

__all__ = ["generate_child_genotype", "standard_crossover"]


def generate_child_genotype(
    parent_genotypes: Sequence[Plasticoding],
    genotype_conf: PlasticodingConfig,
    crossover_conf: CrossoverConfig,
    rng: random.Random | None = None,
    child_id: Any = "tmp",
) -> Plasticoding:
    """A child ``child_id`` (Revolve's is ``'tmp'``): if uniform(0, 1) is at most
    ``crossover_prob``, each letter's rule, in C, AJ1, AJ2, B, ST order, from parent
    randint(0, 1) (only the first two parents take part); otherwise a copy of parent 0's
    grammar. A single parent gives every rule, without draws for the letters. Without
    ``rng``: the ambient stream or ``rng_for(seed, "crossover", *parent ids)``."""
    if not parent_genotypes:
        raise ValueError("crossover needs at least one parent")
    for g in parent_genotypes:
        if g.plastic != genotype_conf.plastic:
            raise GenotypeError(
                f"crossover config plastic={genotype_conf.plastic}, parent {g.id!r} "
                f"plastic={g.plastic}"
            )
    rng = resolve_rng(rng, genotype_conf.seed, "crossover", *(g.id for g in parent_genotypes))
    grammar: dict[Alphabet, Any]
    if rng.uniform(0.0, 1.0) > crossover_conf.crossover_prob:
        grammar = parent_genotypes[0].grammar
    else:
        pair = list(parent_genotypes[:2])
        grammar = {}
        for letter in Alphabet.modules():
            parent = pair[rng.randint(0, 1)] if len(pair) == 2 else pair[0]
            grammar[letter] = parent.grammar[letter]
    return Plasticoding(genotype_conf, child_id, grammar)


def standard_crossover(
    *args: Any, rng: random.Random | None = None, child_id: Any = None
) -> Plasticoding:
    """The child of two parents, with id ``child_id`` (None: Revolve's ``'tmp'``); see
    `generate_child_genotype`.

    ``standard_crossover(parent_individuals, genotype_conf, crossover_conf)`` (master's):
    the parents are individuals or their genotypes.
    ``standard_crossover(environments, parent_individuals, genotype_conf, crossover_conf)``
    (the tag's): ``environments`` maps names to z-starts (``{'plane': 0.03, 'tilted5': 0.1}``)
    and a parent given as a mapping of environment to individual (the tag's population's
    individuals) gives its genotype in the *last* environment (the tag's
    ``list(environments.keys())[-1]``; that copy's grammar has been through
    ``develop(environment)``, see `plastic`); any other parent is used as it is.

    Without ``rng`` it draws from the ambient stream or ``rng_for(genotype_conf.seed,
    "crossover", child_id)`` (the parents' ids when there is no ``child_id``).
    """
    if args and isinstance(args[0], Mapping):
        if len(args) != 4:
            raise TypeError(
                "standard_crossover(environments, parents, genotype_conf, crossover_conf)"
            )
        environments, parent_individuals, genotype_conf, crossover_conf = args
        if not environments:
            raise ValueError("crossover: no environments")
        last = list(environments)[-1]
        parent_individuals = [p[last] if isinstance(p, Mapping) else p for p in parent_individuals]
    elif len(args) == 3:
        parent_individuals, genotype_conf, crossover_conf = args
    else:
        raise TypeError("standard_crossover(parents, genotype_conf, crossover_conf)")
    genotypes = [getattr(p, "genotype", p) for p in parent_individuals]
    for g in genotypes:
        if not isinstance(g, Plasticoding):
            raise TypeError(f"plasticoding crossover got a {type(g).__name__} parent")
    keys = (child_id,) if child_id is not None else tuple(g.id for g in genotypes)
    rng = resolve_rng(rng, genotype_conf.seed, "crossover", *keys)
    new_id = "tmp" if child_id is None else child_id
    return generate_child_genotype(genotypes, genotype_conf, crossover_conf, rng, new_id)
