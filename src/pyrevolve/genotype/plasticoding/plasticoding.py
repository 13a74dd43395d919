"""`Plasticoding`: an L-system grammar that develops into a body and a neural-network brain
(Revolve's ``pyrevolve.genotype.plasticoding.plasticoding``, which also gives `Alphabet`,
`PlasticodingConfig` and the ``initialization`` module from here).

The genotype maps each module letter (C, AJ1, AJ2, B, ST) to a production rule, a list of
``(symbol, params)``. Development rewrites the axiom C ``i_iterations`` times and reads the
result turtle-style (`develop.develop_string`).

Text format (Revolve's ``export_genotype``), one line per letter in the grammar's order,
each symbol followed by a space::

    C C addf AJ1_0.5|2.0|3.0|4.0 movef ...
    AJ1 B moveb ...

A symbol with parameters is written ``{sym}_{p1}|{p2}|…``, one without as ``{sym}``. A
loaded parameter is written back as it was read (`Param`), so load → export gives the file.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from types import ModuleType
from typing import Any

from ...revolve_bot.revolve_bot import RevolveBot
from ..genotype import Genotype, GenotypeError
from .alphabet import Alphabet, Grammar, Param, Symbol, param_count
from .config import PlasticodingConfig

__all__ = [
    "Alphabet",
    "Plasticoding",
    "PlasticodingConfig",
    "check_grammar",
    "symbol_from_text",
    "symbol_to_text",
]


def __getattr__(name: str) -> ModuleType:
    # Revolve's test reaches ``plasticoding.plasticoding.initialization``; importing it here
    # at the top would be circular (it builds `Plasticoding` objects)
    if name == "initialization":
        from . import initialization

        return initialization
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def _param(value: Any, where: str) -> Param:
    try:
        param = Param(value)
    except (TypeError, ValueError):
        raise GenotypeError(f"{where}: expected a number, got {value!r}") from None
    if param != param or param in (float("inf"), float("-inf")):
        raise GenotypeError(f"{where}: expected a finite number, got {value!r}")
    return param


def check_grammar(grammar: Mapping[Any, Sequence[Any]]) -> Grammar:
    """A validated copy of ``grammar``, in its own letter order (letters and symbols may be
    given as strings, parameters as numbers or text).

    Every module letter needs a rule; C's rule starts with C and C appears nowhere else (the
    body has one core); each symbol carries exactly `param_count` finite numbers, and the
    brain-moving positions are not negative (Revolve draws them as ceil|N(0, 1)|; a negative
    one could point before the start of a list).
    """
    out: Grammar = {}
    for key, rule in grammar.items():
        letter = _symbol(key, "grammar key")
        if not letter.is_module:
            raise GenotypeError(f"grammar key {letter.value!r} is not a module letter")
        if letter in out:
            raise GenotypeError(f"a second rule for {letter.value}")
        symbols: list[Symbol] = []
        for i, entry in enumerate(rule):
            where = f"rule {letter.value}[{i}]"
            if not isinstance(entry, Sequence) or isinstance(entry, str) or len(entry) != 2:
                raise GenotypeError(f"{where}: expected (symbol, params), got {entry!r}")
            symbol = _symbol(entry[0], where)
            params = tuple(_param(p, where) for p in entry[1])
            if len(params) != param_count(symbol):
                raise GenotypeError(
                    f"{where}: {symbol.value} takes {param_count(symbol)} parameters, "
                    f"got {len(params)}"
                )
            if symbol in Alphabet.controller_moving_commands() and min(params) < 0:
                raise GenotypeError(f"{where}: {symbol.value} positions must not be negative")
            if symbol is Alphabet.CORE_COMPONENT and (letter is not symbol or i != 0):
                raise GenotypeError(f"{where}: C may only open the C rule")
            symbols.append((symbol, params))
        out[letter] = symbols
    for letter in Alphabet.modules():
        if letter not in out:
            raise GenotypeError(f"grammar has no rule for {letter.value}")
    core_rule = out[Alphabet.CORE_COMPONENT]
    if not core_rule or core_rule[0][0] is not Alphabet.CORE_COMPONENT:
        raise GenotypeError("the C rule must start with C")
    return out


def _symbol(value: Any, where: str) -> Alphabet:
    if isinstance(value, Alphabet):
        return value
    try:
        return Alphabet(value)
    except ValueError:
        raise GenotypeError(f"{where}: unknown symbol {value!r}") from None


def symbol_to_text(symbol: Symbol) -> str:
    """``sym`` or ``sym_p1|p2|…``, each parameter as its `Param` text."""
    name, params = symbol
    if not params:
        return name.value
    return name.value + "_" + "|".join(Param(p).text for p in params)


def symbol_from_text(token: str) -> Symbol:
    """One symbol of the text format; its parameters keep their text."""
    name, _, rest = token.partition("_")
    where = f"symbol {token!r}"
    params = tuple(_param(text, where) for text in rest.split("|")) if rest else ()
    return _symbol(name, where), params


class Plasticoding(Genotype):
    """``Plasticoding(conf, robot_id, grammar=None)`` (Revolve's argument order): a grammar,
    validated (None: a C rule of just C and empty other rules), and the config that drives
    its development."""

    def __init__(
        self,
        conf: PlasticodingConfig | None = None,
        robot_id: Any = None,
        grammar: Mapping[Any, Sequence[Any]] | None = None,
    ):
        if conf is not None and not isinstance(conf, PlasticodingConfig):
            raise TypeError(
                f"Plasticoding(conf, robot_id): conf must be a PlasticodingConfig, "
                f"got {type(conf).__name__} (the arguments are in Revolve's order)"
            )
        self.conf = conf if conf is not None else PlasticodingConfig()
        self.id = robot_id
        if grammar is None:
            grammar = {letter: [] for letter in Alphabet.modules()}
            grammar[Alphabet.CORE_COMPONENT] = [(Alphabet.CORE_COMPONENT, ())]
        self.grammar: Grammar = check_grammar(grammar)

    # --- development ---------------------------------------------------------------------
    def early_development(self) -> list[Symbol]:
        """The axiom rewritten ``i_iterations`` times (every module letter by its rule)."""
        string: list[Symbol] = [(Alphabet.CORE_COMPONENT, ())]
        for _ in range(self.conf.i_iterations):
            rewritten: list[Symbol] = []
            for symbol in string:
                if symbol[0].is_module:
                    rewritten.extend(self.grammar[symbol[0]])
                else:
                    rewritten.append(symbol)
            string = rewritten
        return string

    def develop(self) -> RevolveBot:
        """The robot ``robot_{id}`` (an id that is a string starting with ``robot`` is kept),
        with a neural-network brain; each call develops afresh."""
        from .develop import develop_string

        name = self.id if isinstance(self.id, str) and self.id.startswith("robot") else None
        return develop_string(self.early_development(), self.conf, name or f"robot_{self.id}")

    def clone(self, new_id: Any = None) -> Plasticoding:
        return Plasticoding(self.conf, self.id if new_id is None else new_id, self.grammar)

    # --- equality and text ------------------------------------------------------------------
    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Plasticoding):
            return NotImplemented
        return self.id == other.id and self.grammar == other.grammar

    def __hash__(self) -> int:
        return hash((type(self).__name__, str(self.id)))

    def same_genes(self, other: Plasticoding) -> bool:
        """Equal grammars, whatever the ids."""
        return self.grammar == other.grammar

    def __repr__(self) -> str:
        sizes = ", ".join(f"{k.value}={len(v)}" for k, v in self.grammar.items())
        return f"Plasticoding(id={self.id!r}, rules: {sizes})"

    def to_text(self) -> str:
        lines = []
        for letter, rule in self.grammar.items():
            lines.append(" ".join([letter.value, *(symbol_to_text(s) for s in rule)]) + " \n")
        return "".join(lines)

    @classmethod
    def from_text(
        cls, text: str, id: Any = None, conf: PlasticodingConfig | None = None
    ) -> Plasticoding:
        """Parse `to_text` output (Revolve's genotype file) into a genotype ``id``."""
        grammar: dict[Any, list[Symbol]] = {}
        for number, line in enumerate(text.splitlines(), 1):
            tokens = line.split()
            if not tokens:
                continue
            letter = _symbol(tokens[0], f"line {number}")
            if letter in grammar:
                raise GenotypeError(f"line {number}: a second rule for {letter.value}")
            grammar[letter] = [symbol_from_text(t) for t in tokens[1:]]
        return cls(conf, id, grammar)

    @classmethod
    def from_file(
        cls, path: str | os.PathLike[str], id: Any = None, conf: PlasticodingConfig | None = None
    ) -> Plasticoding:
        """The genotype in a file Revolve's ``export_genotype`` wrote; a malformed one raises
        `GenotypeError` naming the file and the rule."""
        try:
            return cls.from_text(Path(path).read_text(), id, conf)
        except GenotypeError as exc:
            raise GenotypeError(f"{path}: {exc}") from None

    def load_genotype(self, genotype_file: str | os.PathLike[str]) -> None:
        """Replace this grammar by the one in ``genotype_file`` (Revolve's in-place loader)."""
        self.grammar = self.from_file(genotype_file, self.id, self.conf).grammar
