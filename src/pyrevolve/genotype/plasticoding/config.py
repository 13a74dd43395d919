"""Revolve's ``PlasticodingConfig``, validated eagerly (the operators' configurations are in
`mutation.mutation` and `crossover.crossover`, as in Revolve).

Two Revolves define it: master 71d7dc12 and the tag ``paper/frontiers2020_plasticoding``
(ae99a098, Miras, Ferrante and Eiben's Frontiers 2020 paper), which adds ``move_to_new``,
``max_clauses``, ``max_terms_clause``, ``plastic``, ``environmental_conditions`` and
``logic_operators`` and changes two things master did: ``e_max_groups`` defaults to 4 (master 3)
and the turtle stays on the module it mounts from (``move_to_new=False``; master always moved
to the new module). A config built with any of those six options (the tag's scripts pass
``plastic``) is the tag's, ``frontiers2020=True``, and takes the tag's defaults; one built
without them is master's. ``frontiers2020`` may also be given outright.
"""

from __future__ import annotations

import math
import operator
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from ..genotype import GenotypeError
from .alphabet import Alphabet

__all__ = ["CONDITIONS", "LOGIC_OPERATORS", "PlasticodingConfig"]

CONDITIONS = ("hill", "hot")  # what the tag's development senses (`plastic.ENVIRONMENTS`)
LOGIC_OPERATORS = ("and", "or")
# a dataclass default standing for "not given": resolved by the flavour in __post_init__
_UNSET: Any = None
_TAG_OPTIONS = (
    "move_to_new",
    "max_clauses",
    "max_terms_clause",
    "plastic",
    "environmental_conditions",
    "logic_operators",
)


def _number(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise GenotypeError(f"{name} must be a finite number, got {value!r}")
    return float(value)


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
    p = _number(name, value)
    if not 0.0 <= p <= 1.0:
        raise GenotypeError(f"{name} is a probability in [0, 1], got {p}")
    return p


def _flag(name: str, value: Any) -> bool:
    if not isinstance(value, bool):
        raise GenotypeError(f"{name} must be True or False, got {value!r}")
    return value


def _names(name: str, value: Any, allowed: tuple[str, ...]) -> tuple[str, ...]:
    if isinstance(value, str) or not isinstance(value, Sequence) or not value:
        raise GenotypeError(f"{name} must be a non-empty list of names, got {value!r}")
    for item in value:
        if item not in allowed:
            raise GenotypeError(f"{name}: {item!r} is not one of {', '.join(allowed)}")
    return tuple(value)


@dataclass
class PlasticodingConfig:
    """Revolve's plasticoding settings plus ``seed`` (names the random streams).

    ``initialization_genome``: ``"random"`` or a callable ``(conf, robot_id, rng) ->
    Plasticoding`` that `initialization.random_initialization` hands the work to. Joint
    parameters are drawn in [oscillator_param_min, oscillator_param_max] and the perturb
    commands clamp them to it; weights are drawn in [weight_min, weight_max] and brainperturb
    clamps a connection's weight to [weight_param_min, weight_param_max].
    ``max_structural_modules`` bounds the modules, core included and touch sensors not (no
    module at all is mounted once it is reached). ``i_iterations``: the rewriting rounds.
    ``e_max_groups``: a random rule has randint(1, e_max_groups) groups of five symbols
    (default 3; 4 for the tag's configs).

    The tag's options (see the module docstring): ``move_to_new`` (the turtle moves onto each
    module it mounts; default True for master's configs, which always did, False for the
    tag's); ``plastic`` (False): every letter has ``max_clauses`` (2) *flavours*, a clause and a
    rule each, and development expresses the rules whose clause holds in the environment
    (`plastic`); a random clause has 1..``max_terms_clause`` (2) terms ``condition ==
    True/False`` over ``environmental_conditions`` (``['hill']``; 'hill' and 'hot' are what
    the tag's development senses) joined by ``logic_operators`` (``['and', 'or']``). A plastic
    config is always the tag's.
    """

    initialization_genome: str | Callable[..., Any] = "random"
    e_max_groups: int = _UNSET
    oscillator_param_min: float = 1
    oscillator_param_max: float = 10
    weight_param_min: float = -1
    weight_param_max: float = 1
    weight_min: float = -1
    weight_max: float = 1
    axiom_w: Alphabet | str = Alphabet.CORE_COMPONENT
    i_iterations: int = 3
    max_structural_modules: int = 100
    seed: int = 0
    move_to_new: bool = _UNSET
    max_clauses: int = _UNSET
    max_terms_clause: int = _UNSET
    plastic: bool = _UNSET
    environmental_conditions: tuple[str, ...] = _UNSET
    logic_operators: tuple[str, ...] = _UNSET
    frontiers2020: bool = _UNSET

    def __post_init__(self) -> None:
        self._resolve_flavour()
        init = self.initialization_genome
        if init in ("random", "random_initialization"):
            self.initialization_genome = "random"
        elif not callable(init):
            raise GenotypeError(
                f"initialization_genome must be 'random' or a callable, got {init!r}"
            )
        self.e_max_groups = _integer("e_max_groups", self.e_max_groups, 1)
        self.move_to_new = _flag("move_to_new", self.move_to_new)
        self.plastic = _flag("plastic", self.plastic)
        self.max_clauses = _integer("max_clauses", self.max_clauses, 1)
        self.max_terms_clause = _integer("max_terms_clause", self.max_terms_clause, 1)
        self.environmental_conditions = _names(
            "environmental_conditions", self.environmental_conditions, CONDITIONS
        )
        self.logic_operators = _names("logic_operators", self.logic_operators, LOGIC_OPERATORS)
        if self.plastic and not self.frontiers2020:
            raise GenotypeError("plastic=True is the frontiers2020 tag's; frontiers2020 is False")
        self.i_iterations = _integer("i_iterations", self.i_iterations, 0)
        self.max_structural_modules = _integer(
            "max_structural_modules", self.max_structural_modules, 1
        )
        self.seed = _integer("seed", self.seed, -(2**63))
        for low, high in (
            ("oscillator_param_min", "oscillator_param_max"),
            ("weight_param_min", "weight_param_max"),
            ("weight_min", "weight_max"),
        ):
            lo, hi = _number(low, getattr(self, low)), _number(high, getattr(self, high))
            if lo > hi:
                raise GenotypeError(f"{low} ({lo}) must not exceed {high} ({hi})")
            setattr(self, low, lo)
            setattr(self, high, hi)
        axiom = self.axiom_w
        if isinstance(axiom, str) and not isinstance(axiom, Alphabet):
            try:
                axiom = Alphabet(axiom)
            except ValueError:
                raise GenotypeError(f"axiom_w must be 'C', got {self.axiom_w!r}") from None
        if axiom is not Alphabet.CORE_COMPONENT:
            raise GenotypeError(f"axiom_w must be 'C' (the core), got {self.axiom_w!r}")
        self.axiom_w = axiom

    def _resolve_flavour(self) -> None:
        given = [name for name in _TAG_OPTIONS if getattr(self, name) is not None]
        if self.frontiers2020 is None:
            self.frontiers2020 = bool(given)
        tag = self.frontiers2020 = _flag("frontiers2020", self.frontiers2020)
        defaults = {
            "e_max_groups": 4 if tag else 3,
            "move_to_new": not tag,
            "max_clauses": 2,
            "max_terms_clause": 2,
            "plastic": False,
            "environmental_conditions": ("hill",),
            "logic_operators": LOGIC_OPERATORS,
        }
        for name, value in defaults.items():
            if getattr(self, name) is None:
                setattr(self, name, value)
