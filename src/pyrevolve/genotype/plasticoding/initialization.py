"""Random plasticoding genotypes (Revolve's ``plasticoding/initialization.py``).

The draws are Revolve's, call for call, so a `random.Random` seeded as Revolve seeded the
global ``random`` gives the genotype Revolve made.
"""

from __future__ import annotations

import random
from typing import Any

from ..random_streams import resolve_rng
from .alphabet import Alphabet, Grammar, Symbol, build_symbol
from .config import PlasticodingConfig
from .plastic import Flavour, PlasticGrammar, build_clause
from .plasticoding import Plasticoding

__all__ = [
    "build_clause",
    "build_symbol",
    "generate_grammar",
    "generate_plastic_grammar",
    "random_initialization",
    "random_plasticoding",
]


def _add_groups(
    rule: list[Symbol], groups: int, conf: PlasticodingConfig, rng: random.Random
) -> None:
    modules = Alphabet.modules()
    mounting = Alphabet.morphology_mounting_commands()
    moving = Alphabet.morphology_moving_commands()
    brain_moving = Alphabet.controller_moving_commands()
    changing = Alphabet.controller_changing_commands()
    for _ in range(groups):
        module = modules[rng.randint(1, len(modules) - 1)]
        mount = mounting[rng.randint(0, len(mounting) - 1)]
        move = moving[rng.randint(0, len(moving) - 1)]
        brain_move = brain_moving[rng.randint(0, len(brain_moving) - 1)]
        change = changing[rng.randint(0, len(changing) - 1)]
        for chosen in (brain_move, change, mount, module, move):
            rule.append(build_symbol(chosen, conf, rng))


def _start(letter: Alphabet) -> list[Symbol]:
    return [(letter, ())] if letter is Alphabet.CORE_COMPONENT else []


def generate_grammar(conf: PlasticodingConfig, rng: random.Random) -> Grammar:
    """Revolve's ``_generate_random_grammar``: s = randint(1, e_max_groups) groups for every
    letter (C's rule starts with C), each group [controller moving, controller changing,
    mounting, module (never C), morphology moving]; a group draws its five indices first,
    then the symbols' parameters in that order."""
    groups = rng.randint(1, conf.e_max_groups)
    grammar: Grammar = {}
    for letter in Alphabet.modules():
        grammar[letter] = rule = _start(letter)
        _add_groups(rule, groups, conf, rng)
    return grammar


def generate_plastic_grammar(conf: PlasticodingConfig, rng: random.Random) -> PlasticGrammar:
    """The tag's ``_generate_random_plastic_grammar``: s = randint(1, e_max_groups), then for
    every letter ``max_clauses`` flavours, each a `plastic.build_clause` followed by a rule
    of s groups drawn as in `generate_grammar` (C's rules start with C)."""
    groups = rng.randint(1, conf.e_max_groups)
    grammar: PlasticGrammar = {}
    for letter in Alphabet.modules():
        grammar[letter] = []
        for _ in range(conf.max_clauses):
            clause = build_clause(
                conf.environmental_conditions, conf.logic_operators, conf.max_terms_clause, rng
            )
            flavour = Flavour(clause, _start(letter))
            _add_groups(flavour.rule, groups, conf, rng)
            grammar[letter].append(flavour)
    return grammar


def random_initialization(
    conf: PlasticodingConfig, next_robot_id: Any, rng: random.Random | None = None
) -> Plasticoding:
    """A random genotype ``next_robot_id`` (the population's ``genotype_constructor``).

    Without ``rng`` it draws from the ambient stream or ``rng_for(conf.seed, "genotype",
    next_robot_id)``. A callable ``conf.initialization_genome`` (other than this function)
    makes the genotype instead, called as ``(conf, next_robot_id, rng)``. A plastic config
    draws a plastic grammar (`generate_plastic_grammar`), as the tag did.
    """
    rng = resolve_rng(rng, conf.seed, "genotype", next_robot_id)
    make = conf.initialization_genome
    if callable(make) and make is not random_initialization:
        return make(conf, next_robot_id, rng)
    generate = generate_plastic_grammar if conf.plastic else generate_grammar
    return Plasticoding(conf, next_robot_id, generate(conf, rng))


random_plasticoding = random_initialization  # the name this project's callers use
