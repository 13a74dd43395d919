"""Revolve's plasticoding ``standard_crossover``: each rule from a random parent."""

from __future__ import annotations

import random
from collections.abc import Sequence
from typing import Any

from ..random_streams import resolve_rng
from .config import CrossoverConfig, PlasticodingConfig
from .plasticoding import Plasticoding

__all__ = ["standard_crossover"]


def standard_crossover(
    parents: Sequence[Any],
    genotype_conf: PlasticodingConfig,
    crossover_conf: CrossoverConfig,
    rng: random.Random | None = None,
    child_id: Any = None,
) -> Plasticoding:
    """A child of ``parents`` (individuals or genotypes) with id ``child_id`` (default:
    parent 0's). With chance ``crossover_prob`` each letter's rule is copied from a parent
    chosen uniformly per letter; otherwise the child copies parent 0's grammar.

    Without ``rng`` it draws from the ambient stream or ``rng_for(genotype_conf.seed,
    "crossover", child_id)`` (the parents' ids when there is no ``child_id``).
    """
    genotypes = [getattr(p, "genotype", p) for p in parents]
    if not genotypes:
        raise ValueError("crossover needs at least one parent")
    for g in genotypes:
        if not isinstance(g, Plasticoding):
            raise TypeError(f"plasticoding crossover got a {type(g).__name__} parent")
    new_id = genotypes[0].id if child_id is None else child_id
    keys = (
        ("crossover", child_id)
        if child_id is not None
        else ("crossover", *(g.id for g in genotypes))
    )
    rng = resolve_rng(rng, genotype_conf.seed, *keys)
    if rng.random() < crossover_conf.crossover_prob:
        grammar = {
            letter: list(rng.choice(genotypes).grammar[letter]) for letter in genotypes[0].grammar
        }
    else:
        grammar = {letter: list(rule) for letter, rule in genotypes[0].grammar.items()}
    return Plasticoding(new_id, genotype_conf, grammar)
