"""Revolve's plasticoding ``standard_mutation``: delete, swap or add one symbol.

Every draw is Revolve's, call for call (``random.uniform``, ``randint``, ``choice`` and
``choices`` on the given stream), so a stream seeded as Revolve seeded the global
``random`` mutates a genotype as Revolve did. Each function takes Revolve's arguments and an
optional ``rng``; without it, it draws from the ambient stream or ``rng_for(seed,
"mutation", genotype.id)`` (``rng_for(seed, "mutation")`` for `generate_symbol`), with the
seed of the genotype's config.
"""

from __future__ import annotations

import random

from ...random_streams import resolve_rng
from ..alphabet import Alphabet, Symbol, build_symbol
from ..config import PlasticodingConfig
from ..plasticoding import Plasticoding
from .mutation import MutationConfig

__all__ = [
    "generate_symbol",
    "handle_addition",
    "handle_deletion",
    "handle_swap",
    "standard_mutation",
]

_CORE = Alphabet.CORE_COMPONENT


def _stream(rng: random.Random | None, genotype: Plasticoding) -> random.Random:
    return resolve_rng(rng, genotype.conf.seed, "mutation", genotype.id)


def handle_deletion(genotype: Plasticoding, rng: random.Random | None = None) -> Plasticoding:
    """In a random rule of more than one symbol, delete a random symbol other than C (in
    place). As in Revolve (``list.remove``), the first symbol equal to the chosen one goes."""
    rng = _stream(rng, genotype)
    rule = genotype.grammar[rng.choice(list(genotype.grammar))]
    if len(rule) > 1:
        chosen = rng.choice(rule)
        if chosen[0] is not _CORE:
            rule.remove(chosen)
    return genotype


def handle_swap(genotype: Plasticoding, rng: random.Random | None = None) -> Plasticoding:
    """In a random rule of more than one symbol, swap two symbols drawn with replacement
    (in place; nothing if either is C). As in Revolve (``list.index``), each stands for the
    first symbol equal to it."""
    rng = _stream(rng, genotype)
    rule = genotype.grammar[rng.choice(list(genotype.grammar))]
    if len(rule) > 1:
        first, second = rng.choices(rule, k=2)
        if first[0] is _CORE or second[0] is _CORE:
            return genotype
        i, j = rule.index(first), rule.index(second)
        rule[i], rule[j] = rule[j], rule[i]
    return genotype


def generate_symbol(genotype_conf: PlasticodingConfig, rng: random.Random | None = None) -> Symbol:
    """A new symbol: a category by randint(1, 5) (modules but C, mounting commands,
    morphology moving commands, controller moving commands, controller changing commands),
    then a member of it by randint, with fresh parameters (`build_symbol`)."""
    rng = resolve_rng(rng, genotype_conf.seed, "mutation")
    category = rng.randint(1, 5)
    if category == 1:
        modules = Alphabet.modules()
        return build_symbol(modules[rng.randint(1, len(modules) - 1)], genotype_conf, rng)
    letters = (
        Alphabet.morphology_mounting_commands(),
        Alphabet.morphology_moving_commands(),
        Alphabet.controller_moving_commands(),
        Alphabet.controller_changing_commands(),
    )[category - 2]
    return build_symbol(letters[rng.randint(0, len(letters) - 1)], genotype_conf, rng)


def handle_addition(
    genotype: Plasticoding, genotype_conf: PlasticodingConfig, rng: random.Random | None = None
) -> Plasticoding:
    """Insert a `generate_symbol` into a random rule (in place) before position
    randint(0, n - 1) (randint(1, n - 1) in C's rule, so C stays first): as in Revolve, never
    at the end. A rule with no such position (C alone, or an empty rule), where Revolve's
    randint raised, gets the symbol at its end, drawing no position."""
    rng = _stream(rng, genotype)
    letter = rng.choice(list(genotype.grammar))
    rule = genotype.grammar[letter]
    low, high = (1 if letter is _CORE else 0), len(rule) - 1
    index = rng.randint(low, high) if high >= low else len(rule)
    rule.insert(index, generate_symbol(genotype_conf, rng))
    return genotype


def standard_mutation(
    genotype: Plasticoding, mutation_conf: MutationConfig, rng: random.Random | None = None
) -> Plasticoding:
    """A mutated clone of ``genotype`` (same id and config): if uniform(0, 1) is at most
    ``mutation_prob``, one of deletion, swap, addition chosen by randint(1, 3); new symbols
    are drawn with ``mutation_conf.genotype_conf``.

    Without ``rng`` it draws from the ambient stream or ``rng_for(genotype_conf.seed,
    "mutation", genotype.id)``.
    """
    conf = mutation_conf.genotype_conf
    rng = resolve_rng(rng, conf.seed, "mutation", genotype.id)
    child = genotype.clone()
    if rng.uniform(0.0, 1.0) > mutation_conf.mutation_prob:
        return child
    kind = rng.randint(1, 3)
    if kind == 1:
        return handle_deletion(child, rng)
    if kind == 2:
        return handle_swap(child, rng)
    return handle_addition(child, conf, rng)
