"""Revolve's plasticoding ``standard_mutation``: delete, swap or add one symbol."""

from __future__ import annotations

import random

from ..random_streams import resolve_rng
from .alphabet import Alphabet
from .config import MutationConfig
from .initialization import random_symbol
from .plasticoding import Plasticoding

__all__ = ["standard_mutation"]


def standard_mutation(
    genotype: Plasticoding, mutation_conf: MutationConfig, rng: random.Random | None = None
) -> Plasticoding:
    """A new genotype (same id): with chance ``mutation_prob`` one uniformly chosen change to
    a random rule: delete a symbol (never C; only if the rule has more than one), swap two
    symbols (skipped if either is C), or add a `random_symbol` at a random index (index >= 1
    in the C rule; unlike Revolve, appending at the end is allowed).

    Without ``rng`` it draws from the ambient stream or ``rng_for(genotype_conf.seed,
    "mutation", genotype.id)``.
    """
    conf = mutation_conf.genotype_conf
    rng = resolve_rng(rng, conf.seed, "mutation", genotype.id)
    grammar = {letter: list(rule) for letter, rule in genotype.grammar.items()}
    if rng.random() < mutation_conf.mutation_prob:
        kind = rng.randint(1, 3)
        letter = rng.choice(list(grammar))
        rule = grammar[letter]
        core = Alphabet.CORE_COMPONENT
        if kind == 1:
            if len(rule) > 1:
                index = rng.randrange(len(rule))
                if rule[index][0] is not core:
                    del rule[index]
        elif kind == 2:
            if len(rule) > 1:
                a, b = rng.sample(range(len(rule)), 2)
                if rule[a][0] is not core and rule[b][0] is not core:
                    rule[a], rule[b] = rule[b], rule[a]
        else:
            low = 1 if letter is core else 0
            index = rng.randint(low, len(rule))
            rule.insert(index, random_symbol(conf, rng))
    return Plasticoding(genotype.id, conf, grammar)
