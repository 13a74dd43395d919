"""Random plasticoding genotypes (Revolve's ``initialization.py``: ``generate_grammar`` and
``build_symbol``)."""

from __future__ import annotations

import math
import random
from typing import Any

from ..random_streams import resolve_rng
from .alphabet import Alphabet, Grammar, Param, Symbol
from .config import PlasticodingConfig
from .plasticoding import Plasticoding

__all__ = ["build_symbol", "generate_grammar", "random_plasticoding", "random_symbol"]

_PERTURB = (Alphabet.MUTATE_EDGE, Alphabet.MUTATE_AMP, Alphabet.MUTATE_PER, Alphabet.MUTATE_OFF)


def build_symbol(symbol: Alphabet, conf: PlasticodingConfig, rng: random.Random) -> Symbol:
    """``symbol`` with fresh parameters: joints [weight, period, phase, amplitude], ST,
    brainedge and brainloop [weight], perturb commands [N(0, 1)], brain-moving commands
    [ceil|N(0, 1)|, ceil|N(0, 1)|]."""
    params: tuple[Param, ...] = ()
    if symbol.is_joint:
        params = (
            rng.uniform(conf.weight_min, conf.weight_max),
            *(rng.uniform(conf.oscillator_param_min, conf.oscillator_param_max) for _ in "ppa"),
        )
    elif symbol in (Alphabet.SENSOR, Alphabet.ADD_EDGE, Alphabet.LOOP):
        params = (rng.uniform(conf.weight_min, conf.weight_max),)
    elif symbol in _PERTURB:
        params = (rng.gauss(0.0, 1.0),)
    elif symbol in (Alphabet.MOVE_REF_S, Alphabet.MOVE_REF_O):
        params = (math.ceil(abs(rng.gauss(0.0, 1.0))), math.ceil(abs(rng.gauss(0.0, 1.0))))
    return symbol, params


def random_symbol(conf: PlasticodingConfig, rng: random.Random) -> Symbol:
    """A random symbol of a uniformly chosen category (modules without C, mounting, moving,
    controller changing, controller moving), as Revolve's ``generate_symbol``."""
    categories = (
        Alphabet.modules(include_core=False),
        Alphabet.mounting_commands(),
        Alphabet.moving_commands(),
        Alphabet.controller_changing_commands(),
        Alphabet.controller_moving_commands(),
    )
    category = categories[rng.randint(1, 5) - 1]
    return build_symbol(rng.choice(category), conf, rng)


def generate_grammar(conf: PlasticodingConfig, rng: random.Random) -> Grammar:
    """Each letter's rule (C's starts with C) gets s = randint(1, e_max_groups) groups of
    [controller moving, controller changing, mounting, module (not C), morphology moving]."""
    groups = rng.randint(1, conf.e_max_groups)
    grammar: Grammar = {}
    for letter in Alphabet.modules():
        rule: list[Symbol] = [(letter, ())] if letter is Alphabet.CORE_COMPONENT else []
        for _ in range(groups):
            rule += [
                build_symbol(rng.choice(Alphabet.controller_moving_commands()), conf, rng),
                build_symbol(rng.choice(Alphabet.controller_changing_commands()), conf, rng),
                build_symbol(rng.choice(Alphabet.mounting_commands()), conf, rng),
                build_symbol(rng.choice(Alphabet.modules(include_core=False)), conf, rng),
                build_symbol(rng.choice(Alphabet.moving_commands()), conf, rng),
            ]
        grammar[letter] = rule
    return grammar


def random_plasticoding(
    conf: PlasticodingConfig, robot_id: Any, rng: random.Random | None = None
) -> Plasticoding:
    """A random genotype ``robot_id`` (the population's ``genotype_constructor``).

    Without ``rng`` it draws from the ambient stream or ``rng_for(conf.seed, "genotype",
    robot_id)``. A callable ``conf.initialization_genome`` replaces the random grammar.
    """
    rng = resolve_rng(rng, conf.seed, "genotype", robot_id)
    if callable(conf.initialization_genome):
        return conf.initialization_genome(conf, robot_id, rng)
    return Plasticoding(robot_id, conf, generate_grammar(conf, rng))
