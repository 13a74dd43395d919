"""Consolidated fitness over several environments (the plasticoding paper's fronts, Revolve tag
``paper/frontiers2020_plasticoding``, ``Population.consolidate_fitness``).

Each individual has one fitness per environment (None: no fitness). Every individual is
compared with every individual, itself included, environment by environment, with Revolve's
two counters: ``better`` (+1 where it is fitter, or has a fitness where the other has none)
and ``equal`` (+1 where both are equal or both None, −1 where it is less fit or has no fitness
where the other has one). Then, over the comparisons:

* ``slaves``: how many it dominates (``equal >= 0 and better > 0``);
* ``total_slaves``: how many it beats in every environment (``better == environments``);
* ``masters``: 1 / how many are at least as good everywhere (``equal <= 0 and better == 0``),
  0 when none is;
* ``total_masters``: 1 / how many beat it somewhere and it beats nowhere (``equal < 0 and
  better == 0``), 0 when none does.

Bigger is better for all four. With one environment the consolidated fitness is the fitness,
whatever the front. The counters are Revolve's own (its comment: "works only for two
seasons"); they are kept as they are, so a run gives the numbers Revolve's gave.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal

__all__ = ["FRONTS", "Front", "check_front", "consolidate", "counters"]

Front = Literal["slaves", "total_slaves", "masters", "total_masters"]
FRONTS: tuple[str, ...] = ("slaves", "total_slaves", "masters", "total_masters")

Fitnesses = Sequence[float | None]  # one individual's fitness in each environment, in order


def check_front(front: str | None) -> str | None:
    """``front`` if it is one of `FRONTS` or None (no front), else ValueError."""
    if front is not None and front not in FRONTS:
        raise ValueError(f"front must be one of {', '.join(FRONTS)} or None, got {front!r}")
    return front


def counters(reference: Fitnesses, other: Fitnesses) -> tuple[int, int]:
    """Revolve's ``(equal, better)`` of ``reference`` against ``other``."""
    equal = better = 0
    for mine, theirs in zip(reference, other, strict=True):
        if mine is None:
            equal += 1 if theirs is None else -1
        elif theirs is None:
            better += 1
        else:
            if mine > theirs:
                better += 1
            if mine < theirs:
                equal -= 1
            if mine == theirs:
                equal += 1
    return equal, better


def consolidate(fitnesses: Sequence[Fitnesses], front: str | None) -> list[float | None] | None:
    """The consolidated fitness of each individual (rows: individuals, columns:
    environments), or None where Revolve sets none (several environments and no front: the
    individuals keep what they had)."""
    check_front(front)
    rows = [list(row) for row in fitnesses]
    widths = {len(row) for row in rows}
    if len(widths) > 1:
        raise ValueError(f"every individual needs one fitness per environment, got {widths}")
    if not rows:
        return []
    environments = widths.pop()
    if environments == 1:
        return [row[0] for row in rows]
    if front is None:
        return None
    out: list[float | None] = []
    for reference in rows:
        slaves = total_slaves = masters = total_masters = 0
        for other in rows:
            equal, better = counters(reference, other)
            slaves += equal >= 0 and better > 0
            total_slaves += better == environments
            total_masters += equal < 0 and better == 0
            masters += equal <= 0 and better == 0
        if front == "slaves":
            out.append(slaves)
        elif front == "total_slaves":
            out.append(total_slaves)
        elif front == "masters":
            out.append(1 / masters if masters else 0)
        else:
            out.append(1 / total_masters if total_masters else 0)
    return out
