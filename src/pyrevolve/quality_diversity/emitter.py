"""Our MAP-Elites emitter: Revolve's genotypes are trees and grammars, not vectors, so new
candidates are children of elites made by the genotype's own crossover and mutation.

It has pyribs' ask/tell shape: `ArchiveEmitter.ask` gives a batch of new individuals (their
parents drawn from the archive), `ArchiveEmitter.tell` is told which of them entered it.
Parents are drawn ``uniform``\\ ly from the elites or by ``curiosity`` (Cully & Demiris 2018):
an elite's curiosity rises by 1 for each child that entered the archive and falls by 0.5 for
each that did not, and elites are drawn with weight ``curiosity − lowest curiosity + 1``.

Every draw for child ``id`` comes from the population's streams for that child (``parents``
or ``selection``, then ``crossover`` and ``mutation``: `pyrevolve.genotype.random_streams`)
over the elites sorted by id, so the same archive gives the same children, in a resumed run
too.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from dataclasses import replace
from typing import Any

from .archive import Elite, EliteArchive

__all__ = ["ArchiveEmitter"]

CURIOSITY_REWARD = 1.0  # a child entered the archive
CURIOSITY_PENALTY = 0.5  # a child did not


class ArchiveEmitter:
    """Children of ``archive``'s elites; ``load(id)`` gives an elite as an `Individual`
    (genotype and fitness), ``selection`` is ``uniform`` or ``curiosity``."""

    def __init__(self, archive: EliteArchive, selection: str, load: Callable[[int], Any]) -> None:
        self.archive = archive
        self.selection = selection
        self.load = load
        self.curiosity: dict[int, float] = {}
        self._loaded: dict[int, Any] = {}

    def ask(self, population: Any, count: int) -> list[Any]:
        """``count`` new individuals with the population's next ids: children of elites, or
        (an empty archive: nothing could be placed yet) new random individuals."""
        elites = self.archive.elites()
        if not elites:
            return [
                population._new_individual(population._new_genotype(population._take_id()))
                for _ in range(count)
            ]
        pool = [self._individual(e) for e in elites]
        weights = self._weights(elites)
        original = population.conf
        population.conf = replace(
            original,
            selection=lambda members, rng: self._draw(members, weights, rng),
            parent_selection=lambda members, rng: self._two(members, weights, rng),
        )
        try:
            return [population._offspring(pool, population._take_id()) for _ in range(count)]
        finally:
            population.conf = original

    def tell(self, children: Sequence[Any], entered: Sequence[Elite]) -> None:
        """``children`` (stored individuals, with their parents) were added to the archive;
        ``entered``: those now elites. Updates the parents' curiosity."""
        if self.selection != "curiosity":
            return
        ids = {e.id for e in entered}
        for child in sorted(children, key=lambda c: c.id):
            change = CURIOSITY_REWARD if child.id in ids else -CURIOSITY_PENALTY
            for parent in dict.fromkeys(child.parents):  # a parent twice counts once
                self.curiosity[parent] = self.curiosity.get(parent, 0.0) + change

    def _individual(self, elite: Elite) -> Any:
        individual = self._loaded.get(elite.id)
        if individual is None:
            individual = self._loaded[elite.id] = self.load(elite.id)
        return individual

    def _weights(self, elites: Sequence[Elite]) -> list[float] | None:
        if self.selection != "curiosity":
            return None
        scores = [self.curiosity.get(e.id, 0.0) for e in elites]
        lowest = min(scores)
        return [s - lowest + 1.0 for s in scores]

    @staticmethod
    def _draw(members: Sequence[Any], weights: Sequence[float] | None, rng: random.Random) -> Any:
        if weights is None:
            return members[rng.randrange(len(members))]
        return rng.choices(members, weights=weights)[0]

    def _two(
        self, members: Sequence[Any], weights: Sequence[float] | None, rng: random.Random
    ) -> list[Any]:
        """Two parents: the second drawn among the other elites (the same one twice when the
        archive holds only one)."""
        first = self._draw(members, weights, rng)
        others = [i for i, m in enumerate(members) if m is not first]
        if not others:
            return [first, first]
        rest = None if weights is None else [weights[i] for i in others]
        return [first, self._draw([members[i] for i in others], rest, rng)]
