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

The tag ``paper/frontiers2020_plasticoding`` (a config with ``frontiers2020``) exports
``str(grammar)`` instead, Python's text of the grammar dictionary, one line without a
newline; for a plastic genotype (`plastic`) each letter's value is its flavours,
``[[clause, rule], ...]``::

    {<Alphabet.CORE_COMPONENT: 'C'>: [[[['hill', '==', True]], [[<Alphabet.CORE_COMPONENT:
    'C'>, []], [<Alphabet.MOVE_REF_O: 'brainmoveTTS'>, [2, 1]], ...]], ...], ...}

The tag has no loader for it (its runs resumed from pickles); `from_text` reads both forms.
A parameter is written as Python writes the number (a loaded one as its text, quoted when
that is not how Python writes it).
"""

from __future__ import annotations

import ast
import os
import re
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from types import ModuleType
from typing import Any, TypeVar

from ...revolve_bot.revolve_bot import RevolveBot
from ..genotype import Genotype, GenotypeError
from .alphabet import Alphabet, Grammar, Param, Symbol, param_count
from .config import PlasticodingConfig
from .plastic import Flavour, PlasticGrammar, check_clause, express

__all__ = [
    "Alphabet",
    "Plasticoding",
    "PlasticodingConfig",
    "check_grammar",
    "check_plastic_grammar",
    "symbol_from_text",
    "symbol_to_text",
]

T = TypeVar("T")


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


def _check_rule(letter: Alphabet, rule: Any, where: str) -> list[Symbol]:
    if isinstance(rule, str) or not isinstance(rule, Sequence):
        raise GenotypeError(f"{where}: a rule is a list of (symbol, params), got {rule!r}")
    symbols: list[Symbol] = []
    for i, entry in enumerate(rule):
        at = f"{where}[{i}]"
        if not isinstance(entry, Sequence) or isinstance(entry, str) or len(entry) != 2:
            raise GenotypeError(f"{at}: expected (symbol, params), got {entry!r}")
        symbol = _symbol(entry[0], at)
        params = tuple(_param(p, at) for p in entry[1])
        if len(params) != param_count(symbol):
            raise GenotypeError(
                f"{at}: {symbol.value} takes {param_count(symbol)} parameters, got {len(params)}"
            )
        if symbol in Alphabet.controller_moving_commands() and min(params) < 0:
            raise GenotypeError(f"{at}: {symbol.value} positions must not be negative")
        if symbol is Alphabet.CORE_COMPONENT and (letter is not symbol or i != 0):
            raise GenotypeError(f"{at}: C may only open the C rule")
        symbols.append((symbol, params))
    if letter is Alphabet.CORE_COMPONENT and (
        not symbols or symbols[0][0] is not Alphabet.CORE_COMPONENT
    ):
        raise GenotypeError(f"{where}: the C rule must start with C")
    return symbols


def _check_letters(
    grammar: Mapping[Any, Any], check: Callable[[Alphabet, Any], T]
) -> dict[Alphabet, T]:
    out: dict[Alphabet, T] = {}
    for key, value in grammar.items():
        letter = _symbol(key, "grammar key")
        if not letter.is_module:
            raise GenotypeError(f"grammar key {letter.value!r} is not a module letter")
        if letter in out:
            raise GenotypeError(f"a second rule for {letter.value}")
        out[letter] = check(letter, value)
    for letter in Alphabet.modules():
        if letter not in out:
            raise GenotypeError(f"grammar has no rule for {letter.value}")
    return out


def check_grammar(grammar: Mapping[Any, Sequence[Any]]) -> Grammar:
    """A validated copy of ``grammar``, in its own letter order (letters and symbols may be
    given as strings, parameters as numbers or text).

    Every module letter needs a rule; C's rule starts with C and C appears nowhere else (the
    body has one core); each symbol carries exactly `param_count` finite numbers, and the
    brain-moving positions are not negative (Revolve draws them as ceil|N(0, 1)|; a negative
    one could point before the start of a list).
    """
    return _check_letters(
        grammar, lambda letter, rule: _check_rule(letter, rule, f"rule {letter.value}")
    )


def _check_flavours(letter: Alphabet, flavours: Any) -> list[Flavour]:
    if isinstance(flavours, str) or not isinstance(flavours, Sequence):
        raise GenotypeError(f"rule {letter.value}: expected a list of flavours")
    checked: list[Flavour] = []
    for k, flavour in enumerate(flavours):
        where = f"rule {letter.value} flavour {k}"
        if isinstance(flavour, Flavour):
            clause, rule = flavour.clause, flavour.rule
        elif isinstance(flavour, Sequence) and not isinstance(flavour, str) and len(flavour) == 2:
            clause, rule = flavour
        else:
            raise GenotypeError(f"{where}: expected [clause, rule], got {flavour!r}")
        checked.append(Flavour(check_clause(clause, where), _check_rule(letter, rule, where)))
    return checked


def check_plastic_grammar(grammar: Mapping[Any, Sequence[Any]]) -> PlasticGrammar:
    """A validated copy of a plastic grammar: every module letter maps to a list of flavours,
    each a `Flavour` or Revolve's ``[clause, rule]`` (`plastic.check_clause`; rules as in
    `check_grammar`, every C rule starting with C). A letter may have no flavour (it is never
    expressed)."""
    return _check_letters(grammar, _check_flavours)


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


_ENUM_TEXT = re.compile(r"<Alphabet\.[A-Z_]+: '([^'\\]*)'>")


def _letter_repr(letter: Alphabet) -> str:
    return f"<Alphabet.{letter.name}: {letter.value!r}>"


def _param_repr(param: Param) -> str:
    """How Python wrote the parameter: a number as itself (its text, when that is how Python
    writes the float or the integer), other text quoted."""
    text = Param(param).text
    number = float(param)
    if text == repr(number) or (number.is_integer() and text == str(int(number))):
        return text
    return repr(text)


def _rule_repr(rule: Sequence[Symbol]) -> str:
    symbols = (
        f"[{_letter_repr(name)}, [{', '.join(_param_repr(p) for p in params)}]]"
        for name, params in rule
    )
    return "[" + ", ".join(symbols) + "]"


def _flavour_repr(flavour: Flavour) -> str:
    items = (
        f"[{item!r}]" if isinstance(item, str) else f"[{item[0]!r}, '==', {item[1]!r}]"
        for item in flavour.clause
    )
    return f"[[{', '.join(items)}], {_rule_repr(flavour.rule)}]"


def grammar_repr(grammar: Grammar | PlasticGrammar, plastic: bool) -> str:
    """``str(grammar)`` of Revolve's grammar at the tag (see the module docstring)."""
    values = (
        ("[" + ", ".join(_flavour_repr(f) for f in value) + "]" if plastic else _rule_repr(value))
        for value in grammar.values()
    )
    return (
        "{"
        + ", ".join(f"{_letter_repr(k)}: {v}" for k, v in zip(grammar, values, strict=True))
        + "}"
    )


def _parse_grammar_repr(text: str) -> tuple[dict[Any, Any], bool]:
    """The grammar in `grammar_repr` text, and whether it is plastic (by its shape)."""
    try:
        value = ast.literal_eval(_ENUM_TEXT.sub(r"'\1'", text.strip()))
    except (SyntaxError, ValueError, MemoryError, RecursionError):
        raise GenotypeError("not a grammar as Revolve's tag writes it (str of a dict)") from None
    if not isinstance(value, dict):
        raise GenotypeError("not a grammar as Revolve's tag writes it (str of a dict)")
    core = value.get(Alphabet.CORE_COMPONENT.value)
    first = core[0] if isinstance(core, list) and core else None
    plastic = first is None or (
        isinstance(first, list) and bool(first) and isinstance(first[0], list)
    )
    return value, plastic


class Plasticoding(Genotype):
    """``Plasticoding(conf, robot_id, grammar=None)`` (Revolve's argument order): a grammar,
    validated (None: a C rule of just C and empty other rules; for a plastic config, no
    flavours), and the config that drives its development.

    A plastic config (``conf.plastic``, Revolve's tag ``paper/frontiers2020_plasticoding``)
    makes the grammar a plastic one (`check_plastic_grammar`, `plastic`): each letter's
    flavours, expressed by the environment the genotype develops in."""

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
        self.grammar: Any
        if self.conf.plastic:
            if grammar is None:
                grammar = {letter: [] for letter in Alphabet.modules()}
            self.grammar = check_plastic_grammar(grammar)
            return
        if grammar is None:
            grammar = {letter: [] for letter in Alphabet.modules()}
            grammar[Alphabet.CORE_COMPONENT] = [(Alphabet.CORE_COMPONENT, ())]
        self.grammar = check_grammar(grammar)

    @property
    def plastic(self) -> bool:
        """Whether the grammar is a plastic one (``conf.plastic``)."""
        return self.conf.plastic

    # --- development ---------------------------------------------------------------------
    def rules(self, environment: Any = None) -> Grammar:
        """The rule of each letter: the grammar's own, or for a plastic genotype the rules it
        expresses in ``environment`` (`plastic.express`, which extends the first true
        flavour's rule in place, as Revolve's tag did)."""
        return express(self.grammar, environment) if self.plastic else self.grammar

    def early_development(self, environment: Any = None) -> list[Symbol]:
        """The axiom rewritten ``i_iterations`` times (every module letter by its rule, see
        `rules`). A letter whose rule is empty vanishes; with a ``frontiers2020`` config it
        stays, as the tag rewrote."""
        rules = self.rules(environment)
        keep = self.conf.frontiers2020
        string: list[Symbol] = [(Alphabet.CORE_COMPONENT, ())]
        for _ in range(self.conf.i_iterations):
            rewritten: list[Symbol] = []
            for symbol in string:
                rule = rules[symbol[0]] if symbol[0].is_module else None
                if rule is None or (keep and not rule):
                    rewritten.append(symbol)
                else:
                    rewritten.extend(rule)
            string = rewritten
        return string

    def develop(self, environment: Any = None) -> RevolveBot:
        """The robot ``robot_{id}`` (an id that is a string starting with ``robot`` is kept),
        with a neural-network brain; each call develops afresh. ``environment`` (a name, e.g.
        ``'plane'``, ``'tilted5'``; Revolve's tag's ``develop(environment)``) is what a plastic
        genotype develops in (`plastic.ENVIRONMENTS`); others ignore it."""
        from .develop import develop_string

        string = self.early_development(environment)
        name = self.id if isinstance(self.id, str) and self.id.startswith("robot") else None
        return develop_string(string, self.conf, name or f"robot_{self.id}")

    def clone(self, new_id: Any = None) -> Plasticoding:
        twin = Plasticoding.__new__(Plasticoding)  # the grammar is valid: copy, no checks
        twin.conf, twin.id = self.conf, self.id if new_id is None else new_id
        if self.plastic:
            twin.grammar = {k: [f.copy() for f in v] for k, v in self.grammar.items()}
        else:
            twin.grammar = {k: list(v) for k, v in self.grammar.items()}
        return twin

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
        if self.plastic:
            sizes = ", ".join(
                f"{k.value}={'+'.join(str(len(f.rule)) for f in v)}"
                for k, v in self.grammar.items()
            )
            return f"Plasticoding(id={self.id!r}, plastic rules: {sizes})"
        sizes = ", ".join(f"{k.value}={len(v)}" for k, v in self.grammar.items())
        return f"Plasticoding(id={self.id!r}, rules: {sizes})"

    def to_text(self) -> str:
        """The genotype file's text: master's lines, or for a ``frontiers2020`` config the
        tag's ``str(grammar)`` (see the module docstring)."""
        if self.conf.frontiers2020:
            return grammar_repr(self.grammar, self.plastic)
        lines = []
        for letter, rule in self.grammar.items():
            lines.append(" ".join([letter.value, *(symbol_to_text(s) for s in rule)]) + " \n")
        return "".join(lines)

    @classmethod
    def from_text(
        cls, text: str, id: Any = None, conf: PlasticodingConfig | None = None
    ) -> Plasticoding:
        """Parse `to_text` output (Revolve's genotype file, either form) into a genotype
        ``id``. Without ``conf``, text in the tag's form gets a ``frontiers2020`` config,
        plastic if the grammar is."""
        if text.lstrip().startswith("{"):
            grammar, plastic = _parse_grammar_repr(text)
            if conf is None:
                conf = PlasticodingConfig(plastic=plastic, frontiers2020=True)
            return cls(conf, id, grammar)
        if conf is not None and conf.plastic:
            raise GenotypeError("a plastic genotype needs the tag's text (its rules' clauses)")
        lines: dict[Any, list[Symbol]] = {}
        for number, line in enumerate(text.splitlines(), 1):
            tokens = line.split()
            if not tokens:
                continue
            letter = _symbol(tokens[0], f"line {number}")
            if letter in lines:
                raise GenotypeError(f"line {number}: a second rule for {letter.value}")
            lines[letter] = [symbol_from_text(t) for t in tokens[1:]]
        return cls(conf, id, lines)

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
