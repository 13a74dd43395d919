"""Environment-conditioned production rules: the ``plastic`` option of Revolve's tag
``paper/frontiers2020_plasticoding`` (ae99a098; Miras, Ferrante and Eiben, Frontiers 2020).

A plastic grammar gives every module letter a list of *flavours*, each a clause and a rule
(Revolve's ``grammar[letter] = [[clause, rule], ...]``). A clause is a list of terms
``condition == True/False`` joined by ``and``/``or`` (Revolve's ``[['hill', '==', True],
['or'], ['hill', '==', False]]``; here ``[("hill", True), "or", ("hill", False)]``), read
with Python's precedence (``and`` before ``or``), as Revolve's ``eval`` of the joined text
read it.

Development in an environment (``Plasticoding.early_development`` at the tag): the
environment's conditions come from its name alone, `ENVIRONMENTS` (Revolve: "simulates
sensing of environmental conditions"); a name outside it, or no environment, is an error, as
in Revolve (a NameError there). Each letter's rule is then the rule of its first flavour
whose clause holds, followed by those of the other flavours whose clauses hold, in order (C
rules without their leading C); a letter none of whose clauses holds has an empty rule and
is left as it is by the rewriting.

Revolve joins the rules onto the first true flavour's own rule list, so the genotype keeps
them: developing it again, or exporting, crossing or mutating it afterwards, sees the longer
rule. `express` does the same, on purpose. Revolve's population develops each environment's
robot from its own deep copy of the individual (and exports the first environment's copy, and
its crossover reads the last environment's); develop each environment from its own
``clone()`` to do as it did.
"""

from __future__ import annotations

import random
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

from ..genotype import GenotypeError
from .alphabet import Alphabet, Symbol
from .config import CONDITIONS, LOGIC_OPERATORS

__all__ = [
    "ENVIRONMENTS",
    "Clause",
    "Flavour",
    "PlasticGrammar",
    "Term",
    "build_clause",
    "check_clause",
    "clause_holds",
    "conditions_of",
    "express",
]

# Revolve's early_development at the tag: plane, tilted5, lava, lavatilted5, nothing else
ENVIRONMENTS: Mapping[str, Mapping[str, bool]] = MappingProxyType(
    {
        "plane": MappingProxyType({"hill": False, "hot": False}),
        "tilted5": MappingProxyType({"hill": True, "hot": False}),
        "lava": MappingProxyType({"hill": False, "hot": True}),
        "lavatilted5": MappingProxyType({"hill": True, "hot": True}),
    }
)

Term = tuple[str, bool]  # Revolve's [condition, '==', state]
Clause = list[Term | str]  # terms at even positions, 'and' / 'or' between them


@dataclass
class Flavour:
    """One of a letter's alternatives: the rule is expressed where the clause holds."""

    clause: Clause
    rule: list[Symbol] = field(default_factory=list)

    def copy(self) -> Flavour:
        return Flavour(list(self.clause), list(self.rule))


PlasticGrammar = dict[Alphabet, list[Flavour]]


def conditions_of(environment: Any) -> Mapping[str, bool]:
    """The conditions the tag's development senses in ``environment`` (a name)."""
    try:
        return ENVIRONMENTS[environment]
    except (KeyError, TypeError):
        raise GenotypeError(
            f"a plastic genotype develops in an environment Revolve's tag knows "
            f"({', '.join(ENVIRONMENTS)}), got {environment!r}"
        ) from None


def clause_holds(clause: Sequence[Term | str], conditions: Mapping[str, bool]) -> bool:
    """Whether ``clause`` holds: its terms by ``conditions``, ``and`` before ``or``."""
    any_group, group = False, True
    for i, item in enumerate(clause):
        if i % 2:
            if item == "or":
                any_group, group = any_group or group, True
        else:
            name, state = item
            group = group and conditions[name] == state
    return any_group or group


def check_clause(value: Any, where: str) -> Clause:
    """A validated copy of a clause, given as here or as Revolve wrote it (terms
    ``[condition, '==', state]``, operators ``[op]``)."""
    if isinstance(value, str) or not isinstance(value, Sequence) or len(value) % 2 == 0:
        raise GenotypeError(f"{where}: a clause is terms joined by operators, got {value!r}")
    clause: Clause = []
    for i, item in enumerate(value):
        if i % 2:
            op = item[0] if isinstance(item, Sequence) and len(item) == 1 else item
            if op not in LOGIC_OPERATORS:
                raise GenotypeError(f"{where}: expected 'and' or 'or', got {item!r}")
            clause.append(str(op))
            continue
        if isinstance(item, Sequence) and len(item) == 3 and item[1] == "==":
            item = (item[0], item[2])
        if not (isinstance(item, Sequence) and len(item) == 2 and isinstance(item[1], bool)):
            raise GenotypeError(f"{where}: expected a term (condition, True/False), got {item!r}")
        if item[0] not in CONDITIONS:
            raise GenotypeError(f"{where}: unknown condition {item[0]!r} ({', '.join(CONDITIONS)})")
        clause.append((str(item[0]), item[1]))
    return clause


def build_clause(
    environmental_conditions: Sequence[str],
    logic_operators: Sequence[str],
    max_terms_clause: int,
    rng: random.Random,
) -> Clause:
    """Revolve's ``build_clause``: choice(1..max_terms_clause) terms, each a choice of
    condition then of True/False, an operator choice between consecutive terms."""
    clause: Clause = []
    count = rng.choice(range(1, max_terms_clause + 1))
    for number in range(1, count + 1):
        name = rng.choice(environmental_conditions)
        clause.append((name, rng.choice([True, False])))
        if number < count:
            clause.append(rng.choice(logic_operators))
    return clause


def express(grammar: PlasticGrammar, environment: Any) -> dict[Alphabet, list[Symbol]]:
    """The rules ``grammar`` expresses in ``environment`` (see the module docstring; the first
    true flavour's rule is extended in place, as in Revolve)."""
    conditions = conditions_of(environment)
    rules: dict[Alphabet, list[Symbol]] = {}
    for letter, flavours in grammar.items():
        true = [f for f in flavours if clause_holds(f.clause, conditions)]
        if not true:
            rules[letter] = []
            continue
        first = true[0].rule
        tails = [f.rule[1:] if letter is Alphabet.CORE_COMPONENT else f.rule for f in true[1:]]
        for tail in tails:
            first.extend(tail)
        rules[letter] = first
    return rules
