"""What the dashboard and the report show of an experiment, computed in the database: counts,
the best individuals, a page of the individuals' table in any order, and per-generation
statistics of the survivors. Each reads a page, a generation or an aggregate at a time,
never every row, so a run of 100,000 individuals costs about what one of 100 does.

The functions take a `Session` and the experiment's id: the store (the report) and the
read-only reader (the dashboard) share them. The table's orders run on indexes
(`ensure_indexes`): the columns' own, and on SQLite and PostgreSQL the morphology's size and
hinge count extracted from its JSON. Without them (a database an older pyrevolve wrote, read
read-only) the same queries give the same answers, scanning.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import Any

from sqlalchemy import (
    ColumnElement,
    Select,
    and_,
    exists,
    func,
    select,
)
from sqlalchemy.orm import Session

from .storage import (
    JSON_SORT_KEYS,
    EnvironmentRow,
    GenerationRow,
    IndividualRow,
    StoredIndividual,
    _stored,
    json_sort_values,
)

__all__ = [
    "TABLE_KEYS",
    "IndividualSummary",
    "Overview",
    "TablePage",
    "best_per_environment",
    "children_of",
    "count_individuals",
    "environment_fitnesses",
    "environment_series",
    "fitness_series",
    "lineage",
    "overview",
    "ranked",
    "status_counts",
    "summaries",
    "survived",
    "survivors_morphology",
    "table_page",
]

# the table's sort keys (its columns), and ``env:NAME`` for the fitness in environment NAME
TABLE_KEYS = ("id", "generation", "fitness", "status", "size", "hinges", "parents")


@dataclass(frozen=True)
class IndividualSummary:
    """An individual without its genotype, phenotype and behaviour: a row of a table."""

    id: int
    generation: int
    parents: tuple[int, ...]
    fitness: float | None
    status: str
    message: str
    size: int | None  # its morphology's ``absolute_size``
    hinges: int | None  # and ``hinge_count``
    seconds: float

    @classmethod
    def of(cls, individual: StoredIndividual) -> IndividualSummary:
        """The table row of a whole stored individual."""
        morphology = individual.morphology or {}
        return cls(
            individual.id,
            individual.generation,
            tuple(individual.parents),
            individual.fitness,
            individual.status,
            individual.message,
            morphology.get("absolute_size"),
            morphology.get("hinge_count"),
            individual.seconds,
        )


_SUMMARY_COLUMNS = (
    IndividualRow.individual_id,
    IndividualRow.generation,
    IndividualRow.parents,
    IndividualRow.fitness,
    IndividualRow.status,
    IndividualRow.message,
    IndividualRow.morphology,
    IndividualRow.seconds,
)


def _summary(row: Any) -> IndividualSummary:
    morphology = row.morphology or {}
    return IndividualSummary(
        row.individual_id,
        row.generation,
        tuple(row.parents or ()),
        row.fitness,
        row.status,
        row.message,
        morphology.get("absolute_size"),
        morphology.get("hinge_count"),
        row.seconds,
    )


def summaries(session: Session, experiment_id: int, query: Any = None) -> list[IndividualSummary]:
    """The table rows of the experiment's individuals that ``query`` (extra WHERE terms on
    `IndividualRow`; None: all) keeps, by id."""
    where = [IndividualRow.experiment_id == experiment_id]
    if query is not None:
        where.append(query)
    rows = session.execute(
        select(*_SUMMARY_COLUMNS).where(*where).order_by(IndividualRow.individual_id)
    )
    return [_summary(r) for r in rows]


# --- counts and the best -------------------------------------------------------------------


def count_individuals(session: Session, experiment_id: int) -> int:
    return session.scalar(
        select(func.count())
        .select_from(IndividualRow)
        .where(IndividualRow.experiment_id == experiment_id)
    )


def status_counts(session: Session, experiment_id: int) -> dict[str, int]:
    """How many individuals have each status (ok, failed, rejected...)."""
    rows = session.execute(
        select(IndividualRow.status, func.count())
        .where(IndividualRow.experiment_id == experiment_id)
        .group_by(IndividualRow.status)
        .order_by(IndividualRow.status)
    )
    return {status: count for status, count in rows}


def _best_first(query: Select[Any], fitness: Any, individual_id: Any) -> Select[Any]:
    """``query`` on the rows with a fitness, the fittest first, ties by the lower id."""
    return query.where(fitness.is_not(None)).order_by(fitness.desc(), individual_id)


@dataclass(frozen=True)
class Overview:
    """How many individuals are stored, how many have each status, and the fittest as (id,
    fitness; ties: the lower id), or None while none has a fitness."""

    individuals: int
    statuses: dict[str, int]
    best: tuple[int, float] | None


def overview(session: Session, experiment_id: int) -> Overview:
    query = select(IndividualRow.individual_id, IndividualRow.fitness).where(
        IndividualRow.experiment_id == experiment_id
    )
    best = session.execute(
        _best_first(query, IndividualRow.fitness, IndividualRow.individual_id).limit(1)
    ).first()
    return Overview(
        count_individuals(session, experiment_id),
        status_counts(session, experiment_id),
        None if best is None else (best[0], best[1]),
    )


def ranked(session: Session, experiment_id: int, limit: int) -> list[StoredIndividual]:
    """The ``limit`` fittest individuals, fittest first (ties: the lower id)."""
    query = _best_first(
        select(IndividualRow).where(IndividualRow.experiment_id == experiment_id),
        IndividualRow.fitness,
        IndividualRow.individual_id,
    )
    return [_stored(row) for row in session.scalars(query.limit(limit))]


def best_per_environment(
    session: Session, experiment_id: int, environments: Sequence[str]
) -> dict[str, tuple[int, float] | None]:
    """Each environment's fittest stored individual there, as (id, fitness); ties: the lower
    id; None where no individual has a fitness there."""
    best: dict[str, tuple[int, float] | None] = {}
    for environment in environments:
        query = select(EnvironmentRow.individual_id, EnvironmentRow.fitness).where(
            EnvironmentRow.experiment_id == experiment_id,
            EnvironmentRow.environment == environment,
        )
        row = session.execute(
            _best_first(query, EnvironmentRow.fitness, EnvironmentRow.individual_id).limit(1)
        ).first()
        best[environment] = None if row is None else (row[0], row[1])
    return best


def _evaluations_of(
    experiment_id: int, ids: Sequence[int], environments: int
) -> Select[tuple[int, str, float | None]]:
    """(id, environment, fitness) of the evaluations of individuals ``ids`` in (at most)
    ``environments`` environments, found by their ids: the LIMIT (an upper bound) keeps the
    lookup apart, where SQLite would rather scan the whole fitness index, which holds the
    same columns."""
    picked = (
        select(EnvironmentRow.id)
        .where(
            EnvironmentRow.experiment_id == experiment_id,
            EnvironmentRow.individual_id.in_(sorted(set(ids))),
        )
        .limit(len(ids) * environments)
        .subquery()
    )
    return select(
        EnvironmentRow.individual_id, EnvironmentRow.environment, EnvironmentRow.fitness
    ).join(picked, EnvironmentRow.id == picked.c.id)


def environment_fitnesses(
    session: Session,
    experiment_id: int,
    ids: Sequence[int] | None = None,
    environments: Sequence[str] = (),
) -> dict[int, dict[str, float | None]]:
    """The fitness in each environment of individuals ``ids`` (None: all), by id; only the
    environments named, in their order, when ``environments`` is given (it must be, with
    ``ids``: they bound the lookup)."""
    if ids is None:
        query = select(
            EnvironmentRow.individual_id, EnvironmentRow.environment, EnvironmentRow.fitness
        ).where(EnvironmentRow.experiment_id == experiment_id)
    elif not environments:
        raise ValueError("environment_fitnesses: ids given without their environments")
    else:
        query = _evaluations_of(experiment_id, ids, len(environments))
    out: dict[int, dict[str, float | None]] = {}
    for individual_id, environment, fitness in session.execute(
        query.order_by(EnvironmentRow.individual_id, EnvironmentRow.id)
    ):
        out.setdefault(individual_id, {})[environment] = fitness
    if environments:
        out = {i: {e: by[e] for e in environments if e in by} for i, by in out.items()}
    return out


# --- per-generation series -----------------------------------------------------------------


def fitness_series(session: Session, experiment_id: int) -> list[Any]:
    """Each generation's number and survivors' best, mean and worst fitness, in order (what
    the fitness plot draws: no member lists)."""
    return list(
        session.execute(
            select(
                GenerationRow.number, GenerationRow.best, GenerationRow.mean, GenerationRow.worst
            )
            .where(GenerationRow.experiment_id == experiment_id)
            .order_by(GenerationRow.number)
        )
    )


def _members(
    session: Session, experiment_id: int, numbers: Sequence[int] | None = None
) -> Iterator[tuple[int, list[int]]]:
    """(number, survivors) of the generations ``numbers`` (None: all), in order, streamed."""
    query = select(GenerationRow.number, GenerationRow.members).where(
        GenerationRow.experiment_id == experiment_id
    )
    if numbers is not None:
        query = query.where(GenerationRow.number.in_(list(numbers)))
    rows = session.execute(query.order_by(GenerationRow.number).execution_options(yield_per=64))
    for number, members in rows:
        yield number, list(members)


def environment_series(
    session: Session, experiment_id: int, environments: Sequence[str]
) -> tuple[list[int], dict[str, tuple[list[float | None], list[float | None]]]]:
    """The generations' numbers, and for each environment the best and mean fitness there of
    each generation's survivors (None where none has one). The survivors' evaluations are
    read by their ids, `_BATCH` generations a query (they share most survivors); the mean
    sums the fitnesses in the survivors' order, so the numbers are the same to the last bit
    whatever the database."""
    numbers: list[int] = []
    series: dict[str, tuple[list[float | None], list[float | None]]] = {
        e: ([], []) for e in environments
    }
    generations = _members(session, experiment_id)
    while batch := list(itertools.islice(generations, _BATCH)):
        ids = sorted({i for _, members in batch for i in members})
        rows = session.execute(_evaluations_of(experiment_id, ids, len(environments)))
        found = {(i, e): fitness for i, e, fitness in rows if fitness is not None}
        for number, members in batch:
            numbers.append(number)
            for environment, (best, mean) in series.items():
                values = [
                    float(found[i, environment]) for i in members if (i, environment) in found
                ]
                best.append(max(values) if values else None)
                mean.append(sum(values) / len(values) if values else None)
    return numbers, series


_BATCH = 16  # generations whose survivors' evaluations one query reads


def survivors_morphology(
    session: Session, experiment_id: int, numbers: Sequence[int]
) -> dict[int, list[dict[str, Any]]]:
    """The morphological measures of the survivors of generations ``numbers``, by number."""
    out: dict[int, list[dict[str, Any]]] = {}
    for number, members in _members(session, experiment_id, numbers):
        rows = session.execute(
            select(IndividualRow.individual_id, IndividualRow.morphology).where(
                IndividualRow.experiment_id == experiment_id,
                IndividualRow.individual_id.in_(members),
            )
        )
        by_id = {individual_id: morphology for individual_id, morphology in rows}
        out[number] = [dict(by_id[i] or {}) for i in members if i in by_id]
    return out


# --- the individuals' table ----------------------------------------------------------------


@dataclass(frozen=True)
class TablePage:
    """Rows ``offset`` to ``offset + len(rows)`` of the table in the order asked for, of
    ``total`` rows; ``environments``: each row's fitness in each environment (a run with
    environments)."""

    total: int
    offset: int
    rows: list[IndividualSummary]
    environments: dict[int, dict[str, float | None]]


def _sort_values(key: str, dialect: str) -> list[ColumnElement[Any]]:
    """The values ordering the table by ``key`` (its first one None: the row goes last)."""
    if key.startswith("env:"):
        return [EnvironmentRow.fitness]
    if key in JSON_SORT_KEYS:
        return json_sort_values(key, dialect)
    column = {
        "id": IndividualRow.individual_id,
        "generation": IndividualRow.generation,
        "fitness": IndividualRow.fitness,
        "status": IndividualRow.status,
    }
    if key not in column:
        raise ValueError(f"unknown sort key {key!r} (known: {', '.join(TABLE_KEYS)}, env:NAME)")
    return [column[key]]


def _count(session: Session, query: Select[Any]) -> int:
    return session.scalar(select(func.count()).select_from(query.subquery()))


def table_page(
    session: Session,
    experiment_id: int,
    *,
    key: str = "fitness",
    descending: bool = True,
    offset: int = 0,
    limit: int = 100,
    only: Sequence[int] | None = None,
    environments: Sequence[str] = (),
) -> TablePage:
    """A page of the individuals' table ordered by ``key`` (`TABLE_KEYS`, or ``env:NAME``),
    rows without a value last either way, ties by id; ``only``: just those ids (e.g. the
    last generation's survivors). The rows with a value come from an index in order, then
    those without; ``only``'s rows are picked first and sorted apart (else SQLite would walk
    the order's index through every row to find them)."""
    dialect = session.get_bind().dialect.name
    mine = IndividualRow.experiment_id == experiment_id
    ids = select(IndividualRow.individual_id)
    if only is None:
        ids = ids.where(mine)
    else:  # a LIMIT keeps the database from merging the pick into the ordered query
        wanted = sorted(set(only))
        chosen = (
            select(IndividualRow.id)
            .where(mine, IndividualRow.individual_id.in_(wanted))
            .limit(len(wanted))
            .subquery()
        )
        ids = ids.select_from(chosen).join(IndividualRow, IndividualRow.id == chosen.c.id)
    values = _sort_values(key, dialect)
    if key.startswith("env:"):  # its fitness there: the individual's row in that table
        there = and_(
            EnvironmentRow.experiment_id == experiment_id,
            EnvironmentRow.individual_id == IndividualRow.individual_id,
            EnvironmentRow.environment == key[4:],
        )
        known = ids.join(EnvironmentRow, there)
        unknown = ids.where(~exists().where(there, EnvironmentRow.fitness.is_not(None)))
    else:
        known, unknown = ids, ids.where(values[0].is_(None))
    known = known.where(values[0].is_not(None))
    order = [v.desc() if descending else v.asc() for v in values]
    query = known.order_by(*order, IndividualRow.individual_id).offset(offset).limit(limit)
    page = list(session.scalars(query))
    if len(page) < limit:  # past the rows with a value: then those without, by id
        with_value = offset + len(page) if page else _count(session, known)
        query = unknown.order_by(IndividualRow.individual_id).offset(max(0, offset - with_value))
        page += session.scalars(query.limit(limit - len(page)))
    rows = summaries(session, experiment_id, IndividualRow.individual_id.in_(page))
    by_id = {r.id: r for r in rows}
    fitnesses = {}
    if environments:
        fitnesses = environment_fitnesses(session, experiment_id, page, environments)
    return TablePage(_count(session, ids), offset, [by_id[i] for i in page], fitnesses)


def lineage(session: Session, experiment_id: int, individual_id: int) -> list[IndividualSummary]:
    """The individual and all its stored ancestors as table rows, by id (empty if it is not
    stored): one query per generation of ancestors, reading no genotype or phenotype."""
    found: dict[int, IndividualSummary] = {}
    wanted = {individual_id}
    while wanted:
        layer = summaries(session, experiment_id, IndividualRow.individual_id.in_(sorted(wanted)))
        found.update((i.id, i) for i in layer)
        wanted = {p for i in layer for p in i.parents if p not in found}
    return [found[i] for i in sorted(found)]


def children_of(
    session: Session, experiment_id: int, individual_id: int, survived: Sequence[int]
) -> list[int]:
    """The ids of the individual's children: offspring made in a generation after one it
    survived, whose parents name it."""
    if not survived:
        return []
    rows = session.execute(
        select(IndividualRow.individual_id, IndividualRow.parents).where(
            IndividualRow.experiment_id == experiment_id,
            IndividualRow.generation.in_(sorted({n + 1 for n in survived})),
        )
    )
    return sorted(i for i, parents in rows if individual_id in (parents or ()))


def survived(session: Session, experiment_id: int, individual_id: int, born: int) -> list[int]:
    """The generations whose survivors include the individual (born in generation ``born``)."""
    query = select(GenerationRow.number, GenerationRow.members).where(
        GenerationRow.experiment_id == experiment_id, GenerationRow.number >= born
    )
    rows = session.execute(query.order_by(GenerationRow.number).execution_options(yield_per=64))
    return [number for number, members in rows if individual_id in members]
