"""The plasticoding alphabet (Revolve's ``plasticoding/alphabet.py``) and symbol helpers."""

from __future__ import annotations

from enum import Enum

__all__ = ["Alphabet", "Grammar", "Param", "Symbol", "param_count"]

Param = float | int
Symbol = tuple["Alphabet", tuple[Param, ...]]
Grammar = dict["Alphabet", list[Symbol]]


class Alphabet(Enum):
    """Every symbol of the grammar, by category (`modules`, `mounting_commands`, ...)."""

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
    def modules(include_core: bool = True) -> list[Alphabet]:
        """The module letters (the grammar's keys); C only with ``include_core``."""
        letters = [
            Alphabet.CORE_COMPONENT,
            Alphabet.JOINT_HORIZONTAL,
            Alphabet.JOINT_VERTICAL,
            Alphabet.BLOCK,
            Alphabet.SENSOR,
        ]
        return letters if include_core else letters[1:]

    @staticmethod
    def mounting_commands() -> list[Alphabet]:
        return [Alphabet.ADD_RIGHT, Alphabet.ADD_FRONT, Alphabet.ADD_LEFT]

    @staticmethod
    def moving_commands() -> list[Alphabet]:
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
_ONE_PARAM = frozenset(
    {
        Alphabet.SENSOR,
        Alphabet.ADD_EDGE,
        Alphabet.LOOP,
        Alphabet.MUTATE_EDGE,
        Alphabet.MUTATE_AMP,
        Alphabet.MUTATE_PER,
        Alphabet.MUTATE_OFF,
    }
)


def param_count(symbol: Alphabet) -> int:
    """How many parameters a symbol carries: joints 4 (weight, period, phase, amplitude);
    ST, brainedge, brainloop 1 (weight); the perturb commands 1 (the change); the brain-moving
    commands 2 (two offsets); every other symbol 0."""
    if symbol.is_joint:
        return 4
    if symbol in _ONE_PARAM:
        return 1
    if symbol in (Alphabet.MOVE_REF_S, Alphabet.MOVE_REF_O):
        return 2
    return 0
