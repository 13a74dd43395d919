"""Revolve's plasticoding ``standard_mutation``: delete, swap or add one symbol; for a
plastic genotype (the tag ``paper/frontiers2020_plasticoding``) also change one clause.

Every draw is Revolve's, call for call (``random.uniform``, ``randint``, ``choice`` and
``choices`` on the given stream), so a stream seeded as Revolve seeded the global
``random`` mutates a genotype as Revolve did. Each function takes Revolve's arguments and an
optional ``rng``; without it, it draws from the ambient stream or ``rng_for(seed,
"mutation", genotype.id)`` (``rng_for(seed, "mutation")`` for `generate_symbol`), with the
seed of the genotype's config.

On a plastic genotype the symbol operators pick a letter, then one of its flavours by
``choice(range(n))``, and work on that flavour's rule (the tag's ``handle_*_plastic``, the
same functions here); a letter with no flavour, where the tag's choice raised, is left as it
is.
"""

from __future__ import annotations

import random

from ...genotype import GenotypeError
from ...random_streams import resolve_rng
from ..alphabet import Alphabet, Symbol, build_symbol
from ..config import PlasticodingConfig
from ..plasticoding import Plasticoding
from .mutation import MutationConfig

__all__ = [
    "generate_symbol",
    "handle_addition",
    "handle_addition_plastic",
    "handle_clause",
    "handle_deletion",
    "handle_deletion_plastic",
    "handle_swap",
    "handle_swap_plastic",
    "standard_mutation",
]

_CORE = Alphabet.CORE_COMPONENT


def _stream(rng: random.Random | None, genotype: Plasticoding) -> random.Random:
    return resolve_rng(rng, genotype.conf.seed, "mutation", genotype.id)


def _pick_rule(genotype: Plasticoding, rng: random.Random) -> tuple[Alphabet, list[Symbol] | None]:
    """A random letter and its rule (a plastic genotype's: a random flavour's; None if it
    has no flavour)."""
    letter = rng.choice(list(genotype.grammar))
    if not genotype.plastic:
        return letter, genotype.grammar[letter]
    flavours = genotype.grammar[letter]
    if not flavours:
        return letter, None
    return letter, flavours[rng.choice(range(len(flavours)))].rule


def handle_deletion(genotype: Plasticoding, rng: random.Random | None = None) -> Plasticoding:
    """In a random rule of more than one symbol, delete a random symbol other than C (in
    place). As in Revolve (``list.remove``), the first symbol equal to the chosen one goes."""
    rng = _stream(rng, genotype)
    _, rule = _pick_rule(genotype, rng)
    if rule is not None and len(rule) > 1:
        chosen = rng.choice(rule)
        if chosen[0] is not _CORE:
            rule.remove(chosen)
    return genotype


def handle_swap(genotype: Plasticoding, rng: random.Random | None = None) -> Plasticoding:
    """In a random rule of more than one symbol, swap two symbols drawn with replacement
    (in place; nothing if either is C). As in Revolve (``list.index``), each stands for the
    first symbol equal to it."""
    rng = _stream(rng, genotype)
    _, rule = _pick_rule(genotype, rng)
    if rule is not None and len(rule) > 1:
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
    letter, rule = _pick_rule(genotype, rng)
    if rule is None:
        return genotype
    low, high = (1 if letter is _CORE else 0), len(rule) - 1
    index = rng.randint(low, high) if high >= low else len(rule)
    rule.insert(index, generate_symbol(genotype_conf, rng))
    return genotype


handle_deletion_plastic = handle_deletion  # the tag's names for them on plastic genotypes
handle_swap_plastic = handle_swap
handle_addition_plastic = handle_addition


def handle_clause(
    genotype: Plasticoding, mutation_conf: MutationConfig, rng: random.Random | None = None
) -> Plasticoding:
    """The tag's ``handle_clause`` (in place): in a random flavour of a random letter, one of
    the clause changes allowed, by choice from [flip a value, (if more than one item) delete a
    term, flip an operator, (if it has fewer than ``max_terms_clause`` items, operators
    counted, as the tag counted) add a term]:

    * flip a value: a term by choice of its even position; True ↔ False;
    * delete: a term by choice of even positions 0..len, with the operator before it (after
      it, for the first);
    * flip an operator: one by choice of odd positions; and → or, anything else → and;
    * add: a condition choice, a True/False choice, then an operator choice; operator and
      term are appended.
    """
    conf = mutation_conf.genotype_conf
    rng = _stream(rng, genotype)
    letter = rng.choice(list(genotype.grammar))
    flavours = genotype.grammar[letter]
    if not flavours:
        return genotype
    clause = flavours[rng.choice(range(len(flavours)))].clause
    possible = ["flipping_value"]
    if len(clause) > 1:
        possible += ["deletion", "flipping_operator"]
    if len(clause) < conf.max_terms_clause:
        possible.append("addition")
    kind = rng.choice(possible)
    if kind == "deletion":
        position = rng.choice(range(0, len(clause) + 1, 2))
        clause.pop(position)
        clause.pop(0 if position == 0 else position - 1)
    elif kind == "addition":
        name = rng.choice(conf.environmental_conditions)
        state = rng.choice([True, False])
        clause += [rng.choice(conf.logic_operators), (name, state)]
    elif kind == "flipping_value":
        position = rng.choice(range(0, len(clause) + 1, 2))
        name, state = clause[position]
        clause[position] = (name, not state)
    else:
        position = rng.choice(range(1, len(clause), 2))
        clause[position] = "or" if clause[position] == "and" else "and"
    return genotype


def standard_mutation(
    genotype: Plasticoding, mutation_conf: MutationConfig, rng: random.Random | None = None
) -> Plasticoding:
    """A mutated clone of ``genotype`` (same id and config): if uniform(0, 1) is at most
    ``mutation_prob``, one of deletion, swap, addition chosen by randint(1, 3) (for a plastic
    genotype, by randint(1, 4), 4 being `handle_clause`); new symbols are drawn with
    ``mutation_conf.genotype_conf``, which is plastic when the genotype is.

    Without ``rng`` it draws from the ambient stream or ``rng_for(genotype_conf.seed,
    "mutation", genotype.id)``.
    """
    conf = mutation_conf.genotype_conf
    if conf.plastic != genotype.plastic:
        raise GenotypeError(
            f"mutation config plastic={conf.plastic} for a genotype with plastic={genotype.plastic}"
        )
    rng = resolve_rng(rng, conf.seed, "mutation", genotype.id)
    child = genotype.clone()
    if rng.uniform(0.0, 1.0) > mutation_conf.mutation_prob:
        return child
    kind = rng.randint(1, 4 if child.plastic else 3)
    if kind == 1:
        return handle_deletion(child, rng)
    if kind == 2:
        return handle_swap(child, rng)
    if kind == 3:
        return handle_addition(child, conf, rng)
    return handle_clause(child, mutation_conf, rng)
