"""The plasticoding alphabet (Revolve's ``Alphabet``), symbol parameters and `build_symbol`."""

from __future__ import annotations

import math
import random
from enum import Enum
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from .config import PlasticodingConfig

__all__ = ["Alphabet", "Grammar", "Param", "Symbol", "build_symbol", "param_count"]


class Param(float):
    """A symbol parameter: a float that keeps the text it is written as.

    Revolve keeps the parameters of a loaded genotype as the strings of the file and writes
    them back unchanged (genotype 176 has ``1.000000``), and writes a drawn one as
    ``str(value)``. A `Param` read from text keeps that text; one made from a number gets
    ``str(number)`` (``repr`` for a float, so parsing it gives the same float back).
    """

    __slots__ = ("text",)
    text: str

    def __new__(cls, value: float | int | str) -> Param:
        if isinstance(value, Param):
            return value
        if isinstance(value, bool):
            raise TypeError(f"a parameter is a number, not {value!r}")
        number = float(value)
        param = super().__new__(cls, number)
        param.text = value if isinstance(value, str) else str(value)
        return param

    def __str__(self) -> str:
        return self.text

    def __repr__(self) -> str:
        return f"Param({self.text!r})"

    def __reduce__(self) -> tuple[type[Param], tuple[str]]:
        return Param, (self.text,)

    def __copy__(self) -> Param:
        return self

    def __deepcopy__(self, memo: object) -> Param:
        return self


Symbol = tuple["Alphabet", tuple[Param, ...]]
Grammar = dict["Alphabet", list[Symbol]]


class Alphabet(Enum):
    """Every symbol of the grammar. The category lists keep Revolve's order, which its
    random draws index into (they hold the letters; Revolve's hold ``[letter, []]`` pairs)."""

    # modules
    CORE_COMPONENT = "C"
    JOINT_HORIZONTAL = "AJ1"
    JOINT_VERTICAL = "AJ2"
    BLOCK = "B"
    SENSOR = "ST"
    # morphology mounting commands
    ADD_RIGHT = "addr"
    ADD_FRONT = "addf"
    ADD_LEFT = "addl"
    # morphology moving commands
    MOVE_RIGHT = "mover"
    MOVE_FRONT = "movef"
    MOVE_LEFT = "movel"
    MOVE_BACK = "moveb"
    # controller changing commands
    ADD_EDGE = "brainedge"
    MUTATE_EDGE = "brainperturb"
    LOOP = "brainloop"
    MUTATE_AMP = "brainampperturb"
    MUTATE_PER = "brainperperturb"
    MUTATE_OFF = "brainoffperturb"
    # controller moving commands
    MOVE_REF_S = "brainmoveFTS"
    MOVE_REF_O = "brainmoveTTS"

    @staticmethod
    def modules() -> list[Alphabet]:
        """The module letters, the grammar's keys: C, AJ1, AJ2, B, ST."""
        return [
            Alphabet.CORE_COMPONENT,
            Alphabet.JOINT_HORIZONTAL,
            Alphabet.JOINT_VERTICAL,
            Alphabet.BLOCK,
            Alphabet.SENSOR,
        ]

    @staticmethod
    def morphology_mounting_commands() -> list[Alphabet]:
        return [Alphabet.ADD_RIGHT, Alphabet.ADD_FRONT, Alphabet.ADD_LEFT]

    @staticmethod
    def morphology_moving_commands() -> list[Alphabet]:
        return [Alphabet.MOVE_RIGHT, Alphabet.MOVE_FRONT, Alphabet.MOVE_LEFT, Alphabet.MOVE_BACK]

    @staticmethod
    def controller_changing_commands() -> list[Alphabet]:
        return [
            Alphabet.ADD_EDGE,
            Alphabet.MUTATE_EDGE,
            Alphabet.LOOP,
            Alphabet.MUTATE_AMP,
            Alphabet.MUTATE_PER,
            Alphabet.MUTATE_OFF,
        ]

    @staticmethod
    def controller_moving_commands() -> list[Alphabet]:
        return [Alphabet.MOVE_REF_S, Alphabet.MOVE_REF_O]

    @property
    def is_module(self) -> bool:
        return self in _MODULES

    @property
    def is_joint(self) -> bool:
        return self in (Alphabet.JOINT_HORIZONTAL, Alphabet.JOINT_VERTICAL)


_MODULES = frozenset(Alphabet.modules())
_WEIGHTED = frozenset({Alphabet.SENSOR, Alphabet.ADD_EDGE, Alphabet.LOOP})
_PERTURBS = frozenset(
    {Alphabet.MUTATE_EDGE, Alphabet.MUTATE_AMP, Alphabet.MUTATE_PER, Alphabet.MUTATE_OFF}
)
_BRAIN_MOVES = frozenset({Alphabet.MOVE_REF_S, Alphabet.MOVE_REF_O})


def param_count(symbol: Alphabet) -> int:
    """How many parameters a symbol carries: joints 4 (weight, period, phase offset,
    amplitude); ST, brainedge, brainloop 1 (a weight); the perturb commands 1 (the change);
    the brain-moving commands 2 (two positions); every other symbol 0."""
    if symbol.is_joint:
        return 4
    if symbol in _WEIGHTED or symbol in _PERTURBS:
        return 1
    if symbol in _BRAIN_MOVES:
        return 2
    return 0


def build_symbol(symbol: Alphabet, conf: PlasticodingConfig, rng: random.Random) -> Symbol:
    """``symbol`` with fresh parameters, drawn as Revolve's ``Plasticoding.build_symbol``
    draws them (same calls, same order, so a seeded ``rng`` gives Revolve's values): joints
    uniform(weight_min, weight_max) then three uniform(oscillator_param_min,
    oscillator_param_max); ST, brainedge, brainloop one weight; perturb commands N(0, 1);
    brain-moving commands two integers ceil(|N(0, 1)|)."""
    params: tuple[float | int, ...] = ()
    if symbol.is_joint:
        low, high = conf.oscillator_param_min, conf.oscillator_param_max
        weight = rng.uniform(conf.weight_min, conf.weight_max)
        params = (weight, *(rng.uniform(low, high) for _ in range(3)))
    elif symbol in _WEIGHTED:
        params = (rng.uniform(conf.weight_min, conf.weight_max),)
    elif symbol in _PERTURBS:
        params = (rng.normalvariate(0, 1),)
    elif symbol in _BRAIN_MOVES:
        first = rng.normalvariate(0, 1)
        second = rng.normalvariate(0, 1)
        params = (math.ceil(abs(first)), math.ceil(abs(second)))
    return symbol, tuple(Param(p) for p in params)
