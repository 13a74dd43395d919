"""Novelty search in the steady-state EA (``population.selection: novelty``).

An individual's novelty is its mean distance to its ``k`` nearest neighbours among the pool
being ranked and the novelty archive (fewer when there are fewer; 0 alone). Distances are
Euclidean over the chosen measures (each scaled to [0, 1] by its range, where one is given or
natural), or Revolve2's morphological distance (`revolve2_novelty`). After each ranking the
``archive_add`` most novel of the generation's new individuals join the novelty archive (ties:
the lower id), as in Lehman & Stanley's novelty search.

What selection compares (the parents' tournaments, the survivors' truncation) is the *score*:
the novelty, or (``combine``) how many others an individual dominates on (fitness, novelty)
(`pyrevolve.evolution.fronts`' ``slaves`` count), or ``weight``·novelty + (1 − weight)·fitness
with both min–max scaled over the pool. The pool is ranked when each generation is done:
generation 0's individuals among themselves, then each later generation's survivors and
offspring together, when the survivors are chosen. Everything is read from the stored
individuals, so a resumed run replays the rankings of the stored generations and continues
with the same scores and archive.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from ..evolution.fronts import consolidate
from .measures import descriptor
from .settings import NoveltySettings

__all__ = ["Novelty", "NoveltySelection"]

Row = Any  # a StoredIndividual, or None for an individual never stored


class Novelty:
    """The novelty archive and the scores of the individuals ranked so far."""

    def __init__(self, settings: NoveltySettings, load: Callable[[int], Row]) -> None:
        self.settings = settings
        self.load = load  # id -> the stored individual (None: not stored)
        self.archive: list[int] = []
        self.scores: dict[int, float | None] = {}
        self.novelty: dict[int, float | None] = {}
        self._fitness: dict[int, float | None] = {}
        self._features: dict[int, Any] = {}
        self._distances: dict[tuple[int, int], float] = {}

    def _feature(self, individual_id: int) -> Any:
        if individual_id not in self._features:
            row = self.load(individual_id)
            self._fitness[individual_id] = None if row is None else row.fitness
            self._features[individual_id] = None if row is None else self._describe(row)
        return self._features[individual_id]

    def _describe(self, row: Row) -> Any:
        s = self.settings
        if s.metric == "revolve2":
            from ..revolve_bot import RevolveBot
            from .revolve2_novelty import body_histogram

            robot = RevolveBot()
            robot.load_yaml(row.phenotype)
            return body_histogram(robot, s.bins)
        vector = descriptor(row, s.measures)
        if vector is None or not s.ranges:
            return vector
        low = np.array([r[0] for r in s.ranges])
        high = np.array([r[1] for r in s.ranges])
        return (vector - low) / (high - low)

    def distance(self, a: int, b: int) -> float:
        """The distance between individuals ``a`` and ``b`` (both with a feature)."""
        if self.settings.metric != "revolve2":
            return math.dist(self._features[a], self._features[b])
        key = (min(a, b), max(a, b))  # the lower id's histogram supplies
        if key not in self._distances:
            from .revolve2_novelty import transport_work

            self._distances[key] = transport_work(self._features[key[0]], self._features[key[1]])
        return self._distances[key]

    def rank(self, pool: Sequence[int], new: Sequence[int]) -> None:
        """Score the ``pool`` (ids) against itself and the archive, then add the most novel
        of ``new`` to the archive."""
        pool = sorted(set(pool))
        others = [i for i in sorted(set(pool) | set(self.archive)) if self._feature(i) is not None]
        novelty: dict[int, float | None] = {}
        for i in pool:
            if self._feature(i) is None:
                novelty[i] = None
                continue
            nearest = sorted(self.distance(i, j) for j in others if j != i)[: self.settings.k]
            novelty[i] = sum(nearest) / len(nearest) if nearest else 0.0
        self.novelty.update(novelty)
        self.scores.update(self._scores(pool, novelty))
        candidates = [i for i in sorted(set(new)) if novelty.get(i) is not None]
        candidates = [i for i in candidates if i not in self.archive]
        candidates.sort(key=lambda i: (-novelty[i], i))
        self.archive = sorted(self.archive + candidates[: self.settings.archive_add])

    def _scores(self, pool: list[int], novelty: dict[int, float | None]) -> dict[int, float | None]:
        s = self.settings
        scored = [i for i in pool if novelty[i] is not None]
        out: dict[int, float | None] = dict.fromkeys(pool)
        if s.combine == "novelty":
            out.update({i: novelty[i] for i in scored})
        elif s.combine == "pareto":
            table = [[self._fitness[i], novelty[i]] for i in scored]
            out.update(zip(scored, consolidate(table, "slaves") or [], strict=True))
        else:
            fitness = _scaled({i: self._fitness[i] for i in scored})
            spread = _scaled({i: novelty[i] for i in scored})
            for i in scored:
                if fitness[i] is not None:
                    out[i] = s.weight * spread[i] + (1.0 - s.weight) * fitness[i]
        return out

    def replay(self, generations: Sequence[Any], individuals: Sequence[Row]) -> None:
        """Rank the stored generations again, in order (a resumed run)."""
        made: dict[int, list[int]] = {}
        for row in individuals:
            made.setdefault(row.generation, []).append(row.id)
        previous: list[int] = []
        for generation in generations:
            new = made.get(generation.number, [])
            self.rank([*previous, *new], new)
            previous = list(generation.members)


def _scaled(values: dict[int, float | None]) -> dict[int, float | None]:
    """Min–max scaled to [0, 1] (all 0 when they are equal); None stays None."""
    known = [v for v in values.values() if v is not None]
    if not known:
        return dict(values)
    low, high = min(known), max(known)
    return {i: None if v is None else (v - low) / (high - low) if high > low else 0.0
            for i, v in values.items()}  # fmt: skip


class _Scored:
    """A population member as the selection rules see it: its id and its score as fitness."""

    __slots__ = ("fitness", "id", "member")

    def __init__(self, member: Any, score: float | None):
        self.member = member
        self.id = member.id
        self.fitness = score


class NoveltySelection:
    """The experiment's selection rules, comparing scores instead of fitness."""

    def __init__(self, settings: NoveltySettings, load: Callable[[int], Row]) -> None:
        self.state = Novelty(settings, load)

    def _scored(self, members: Sequence[Any]) -> list[_Scored]:
        return [_Scored(m, self.state.scores[m.id]) for m in members]

    def rules(self, selection: Any, parent_selection: Any, management: Any) -> tuple[Any, ...]:
        """``(selection, parent_selection, management)`` on scores; the survivor rule first
        ranks the survivors and offspring together."""

        def on_selection(members: list[Any], rng: Any = None) -> Any:
            return selection(self._scored(members), rng=rng).member

        def on_parent_selection(members: list[Any], rng: Any = None) -> list[Any]:
            return [s.member for s in parent_selection(self._scored(members), rng=rng)]

        def on_management(old: Any, new: Any, _conf: Any = None, rng: Any = None) -> list[Any]:
            self.state.rank([m.id for m in (*old, *new)], [m.id for m in new])
            chosen = management(self._scored(old), self._scored(new), None, rng=rng)
            return [s.member for s in chosen]

        return on_selection, on_parent_selection, on_management

    def resume(self, store: Any, generations: Sequence[Any]) -> None:
        """A resumed run: replay the stored generations' rankings; the novelty archive they
        give must be the stored one."""
        from sqlalchemy import select
        from sqlalchemy.orm import Session

        from ..errors import RevolveError
        from ..experiment.storage import QDGenerationRow

        self.state.replay(generations, store.individuals())
        with Session(store.engine) as session:
            stored = session.scalars(
                select(QDGenerationRow.novelty_archive).where(
                    QDGenerationRow.experiment_id == store.experiment_id,
                    QDGenerationRow.number == generations[-1].number,
                )
            ).first()
        if stored is not None and list(stored) != self.state.archive:
            raise RevolveError(
                f"experiment '{store.name}': the novelty archive rebuilt from its stored "
                f"evaluations is not the stored one; the novelty is computed differently by "
                f"this software, so the run cannot be resumed exactly"
            )

    def records(self, experiment_id: int, number: int, members: Sequence[Any]) -> list[Any]:
        """Generation ``number`` is done (generation 0: rank it first): its record, the
        novelty archive."""
        from ..experiment.storage import QDGenerationRow

        if number == 0:
            ids = [m.id for m in members]
            self.state.rank(ids, ids)
        return [
            QDGenerationRow(
                experiment_id=experiment_id, number=number, novelty_archive=self.state.archive
            )
        ]
