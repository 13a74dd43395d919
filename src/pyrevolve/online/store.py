"""An online run in the experiment database: every robot that lived, and the population over time.

Each robot is an ``individual`` row, as offline (genotype, phenotype YAML, parents, morphology),
with ``generation`` holding its birth's number (online evolution has no generations: its clock
is the birth count), ``fitness`` the best fitness logged in its life, and ``status`` ``alive``
or ``dead`` with the cause in ``message``. Its id is ``run · ID_STRIDE + its robot id``, so
repetitions never collide. Beside it:

* ``online_life``: run, birth number and time, death time and cause (``culled``,
  ``diverged``; none while alive);
* ``online_sample``: every log interval, each living robot's age, fitness and speeds (the
  rows of ``fitness.csv``) and its core's planar position: its fitness over time, and the
  arena's map;
* ``online_summary``: every log interval, the population's size, parts, births and deaths.

`ArenaRecorder.rewind` deletes what a killed run wrote after its last snapshot, so the
database of a resumed run equals that of one never stopped.
"""

from __future__ import annotations

from array import array
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np
from sqlalchemy import delete, func, select, update
from sqlalchemy.orm import Session

from ..evolution import measures
from ..experiment.reader import OnlineSummary
from ..experiment.storage import (
    ExperimentStore,
    IndividualRow,
    LifeRow,
    SampleRow,
    SummaryRow,
    online_log_columns,
)

if TYPE_CHECKING:
    from collections.abc import Callable

    from .arena import Arena, Resident

__all__ = [
    "ID_STRIDE",
    "LifeCounts",
    "LifeRow",
    "LogColumns",
    "OnlineRecorder",
    "SampleRow",
    "SummaryColumns",
    "SummaryRow",
    "best_dots",
    "database_id",
    "fitness_by_log",
    "life_counts",
    "lives",
    "lives_of",
    "log_columns",
    "summaries",
    "summary_columns",
]

ID_STRIDE = 1_000_000


def database_id(run: int, robot_id: int) -> int:
    return run * ID_STRIDE + robot_id


class OnlineRecorder:
    """Writes one arena's events into the experiment database (each event one transaction).

    ``guard`` wraps every write (the run's `Interrupts.deferred`: Ctrl-C never cuts one)."""

    def __init__(self, store: ExperimentStore, run: int, guard: Callable[[], Any]):
        self.store = store
        self.run = run
        self.guard = guard
        self.experiment = store.experiment_id

    def _id(self, robot_id: int) -> int:
        return database_id(self.run, robot_id)

    def _mine(self, table: Any) -> list[Any]:
        return [table.experiment_id == self.experiment, table.run == self.run]

    def _individuals(self) -> list[Any]:
        low = database_id(self.run, 0)
        return [
            IndividualRow.experiment_id == self.experiment,
            IndividualRow.individual_id >= low,
            IndividualRow.individual_id < low + ID_STRIDE,
        ]

    def _individual(self, robot_id: int) -> list[Any]:
        """The conditions picking robot ``robot_id``'s individual row."""
        return [
            IndividualRow.experiment_id == self.experiment,
            IndividualRow.individual_id == self._id(robot_id),
        ]

    def rewind(self, arena: Arena) -> None:
        """Forget what was written after the arena's state (a snapshot's, or a fresh start's)."""
        t = arena.world.time if arena.resumed_from is not None else -1.0
        births = arena.births
        with self.guard(), Session(self.store.engine) as session:
            for table in (SampleRow, SummaryRow):
                session.execute(delete(table).where(*self._mine(table), table.time > t))
            session.execute(delete(LifeRow).where(*self._mine(LifeRow), LifeRow.birth > births))
            session.execute(
                delete(IndividualRow).where(*self._individuals(), IndividualRow.generation > births)
            )
            revived = session.scalars(
                select(LifeRow.individual_id).where(*self._mine(LifeRow), LifeRow.death_time > t)
            ).all()
            session.execute(
                update(LifeRow)
                .where(*self._mine(LifeRow), LifeRow.death_time > t)
                .values(death_time=None, cause=None)
            )
            if revived:
                session.execute(
                    update(IndividualRow)
                    .where(*self._individuals(), IndividualRow.individual_id.in_(revived))
                    .values(status="alive", message="")
                )
            for resident in arena.residents.values():
                session.execute(
                    update(IndividualRow)
                    .where(*self._individual(resident.id))
                    .values(fitness=resident.best_fitness)
                )
            session.commit()

    def born(self, arena: Arena, resident: Resident) -> None:
        robot = resident.robot
        morphology = robot.measure_body().to_dict()
        parents = [self._id(p) for p in resident.parents or ()]
        with self.guard(), Session(self.store.engine) as session:
            session.add(
                IndividualRow(
                    experiment_id=self.experiment,
                    individual_id=self._id(resident.id),
                    generation=resident.birth,
                    genotype=resident.genotype.to_text(),
                    phenotype=robot.to_yaml(),
                    parents=parents,
                    fitness=None,
                    status="alive",
                    message="",
                    behaviour={},
                    morphology=morphology,
                    seconds=0.0,
                )
            )
            session.add(
                LifeRow(
                    experiment_id=self.experiment,
                    run=self.run,
                    individual_id=self._id(resident.id),
                    robot_id=resident.id,
                    birth=resident.birth,
                    birth_time=arena.world.time,
                    parents=parents,
                )
            )
            session.commit()

    def died(self, arena: Arena, resident: Resident, cause: str) -> None:
        me = self._id(resident.id)
        with self.guard(), Session(self.store.engine) as session:
            session.execute(
                update(LifeRow)
                .where(*self._mine(LifeRow), LifeRow.individual_id == me)
                .values(death_time=arena.world.time, cause=cause)
            )
            session.execute(
                update(IndividualRow)
                .where(*self._individual(resident.id))
                .values(status="dead", message=cause, fitness=resident.best_fitness)
            )
            session.commit()

    def logged(self, arena: Arena, rows: list[tuple[Resident, float]]) -> None:
        t = arena.world.time
        with self.guard(), Session(self.store.engine) as session:
            for resident, value in rows:
                manager = resident.manager
                shift, _ = measures.displacement(manager)
                session.add(
                    SampleRow(
                        experiment_id=self.experiment, run=self.run, time=t,
                        births=arena.births, individual_id=self._id(resident.id),
                        age=manager.age(), fitness=value, displacement=shift.norm(),
                        vel=measures.velocity(manager),
                        dvel=measures.displacement_velocity(manager),
                        x=manager.last_position.x, y=manager.last_position.y,
                    )
                )  # fmt: skip
                session.execute(
                    update(IndividualRow)
                    .where(*self._individual(resident.id))
                    .values(fitness=resident.best_fitness)
                )
            session.add(
                SummaryRow(
                    experiment_id=self.experiment, run=self.run, time=t,
                    robots=len(arena.residents),
                    parts=sum(r.manager.size for r in arena.residents.values()),
                    births=arena.births, deaths=arena.deaths,
                )
            )  # fmt: skip
            session.commit()


def fitness_by_log(store: ExperimentStore) -> list[tuple[int, float, int, float, float, int]]:
    """Per run and log time: (run, time, births, best, mean fitness of the living, robots)."""
    with Session(store.engine) as session:
        rows = session.execute(
            select(*online_log_columns())
            .where(SampleRow.experiment_id == store.experiment_id)
            .group_by(SampleRow.run, SampleRow.time)
            .order_by(SampleRow.run, SampleRow.time)
        ).all()
    return [tuple(r) for r in rows]


def summaries(session: Session, experiment_id: int) -> list[OnlineSummary]:
    """The population at every log, by run and time (an `ExperimentStore.query`): a tuple
    per log, read a page at a time."""
    query = (
        select(
            SummaryRow.run, SummaryRow.time, SummaryRow.robots, SummaryRow.parts,
            SummaryRow.births, SummaryRow.deaths,
        )
        .where(SummaryRow.experiment_id == experiment_id)
        .order_by(SummaryRow.run, SummaryRow.time, SummaryRow.id)
    )  # fmt: skip
    return [
        OnlineSummary._make(row)
        for row in session.execute(query, execution_options={"yield_per": _PAGE})
    ]


def lives(store: ExperimentStore) -> list[LifeRow]:
    """Every robot's life, by run and birth (all in memory: the report reads `life_counts`,
    `lives_of` and `best_dots` instead)."""
    with Session(store.engine) as session:
        return list(
            session.scalars(
                select(LifeRow)
                .where(LifeRow.experiment_id == store.experiment_id)
                .order_by(LifeRow.run, LifeRow.birth)
            )
        )


@dataclass(frozen=True)
class LifeCounts:
    """How many robots were born and died, and the runs they lived in."""

    births: int
    deaths: int
    runs: list[int]


def life_counts(session: Session, experiment_id: int) -> LifeCounts:
    mine = LifeRow.experiment_id == experiment_id
    births, deaths = session.execute(
        select(func.count(), func.count(LifeRow.death_time)).where(mine)
    ).one()
    runs = session.scalars(select(LifeRow.run).where(mine).distinct().order_by(LifeRow.run))
    return LifeCounts(births, deaths, list(runs))


def lives_of(session: Session, experiment_id: int, ids: Sequence[int]) -> dict[int, LifeRow]:
    """The lives of individuals ``ids``, by individual id."""
    rows = session.scalars(
        select(LifeRow).where(
            LifeRow.experiment_id == experiment_id, LifeRow.individual_id.in_(sorted(set(ids)))
        )
    )
    return {life.individual_id: life for life in rows}


def best_dots(session: Session, experiment_id: int) -> tuple[np.ndarray, np.ndarray]:
    """Each robot with a fitness, by run and birth: its birth number and the best fitness of
    its life, as two arrays filled from a stream (8 bytes a robot each, no row kept)."""
    query = (
        select(LifeRow.birth, IndividualRow.fitness)
        .join(
            IndividualRow,
            (IndividualRow.experiment_id == LifeRow.experiment_id)
            & (IndividualRow.individual_id == LifeRow.individual_id),
        )
        .where(LifeRow.experiment_id == experiment_id, IndividualRow.fitness.is_not(None))
        .order_by(LifeRow.run, LifeRow.birth, LifeRow.id)
    )
    rows = session.execute(query, execution_options={"yield_per": _PAGE})
    dots = _columns(((0, birth, fitness) for birth, fitness in rows), "qd")
    births, fitnesses = dots.get(0, [np.zeros(0, np.int64), np.zeros(0, np.float64)])
    return births, fitnesses


class LogColumns(NamedTuple):
    """One run's logs as columns: the births so far, the best and the mean fitness of the
    living robots at each."""

    births: Sequence[int]
    best: Sequence[float]
    mean: Sequence[float]


class SummaryColumns(NamedTuple):
    """One run's population at each log as columns."""

    time: Sequence[float]
    robots: Sequence[int]
    births: Sequence[int]
    deaths: Sequence[int]


def log_columns(session: Session, experiment_id: int) -> dict[int, LogColumns]:
    """`fitness_by_log` as columns per run (births, best, mean), filled from a stream."""
    query = (
        select(*online_log_columns())
        .where(SampleRow.experiment_id == experiment_id)
        .group_by(SampleRow.run, SampleRow.time)
        .order_by(SampleRow.run, SampleRow.time)
    )
    rows = session.execute(query, execution_options={"yield_per": _PAGE})
    columns = _columns(((r[0], r[2], r[3], r[4]) for r in rows), "qdd")
    return {run: LogColumns(*values) for run, values in columns.items()}


def summary_columns(session: Session, experiment_id: int) -> dict[int, SummaryColumns]:
    """`summaries` as columns per run (time, robots, births, deaths), filled from a stream."""
    query = (
        select(SummaryRow.run, SummaryRow.time, SummaryRow.robots, SummaryRow.births,
               SummaryRow.deaths)
        .where(SummaryRow.experiment_id == experiment_id)
        .order_by(SummaryRow.run, SummaryRow.time, SummaryRow.id)
    )  # fmt: skip
    rows = session.execute(query, execution_options={"yield_per": _PAGE})
    return {run: SummaryColumns(*values) for run, values in _columns(rows, "dqqq").items()}


_DTYPES = {"q": np.int64, "d": np.float64}


def _columns(rows: Iterable[Any], kinds: str) -> dict[int, list[np.ndarray]]:
    """Rows ``(run, value, ...)`` as one array per value (`array` type codes ``kinds``) per
    run, in their order: 8 bytes a value, no row kept."""
    out: dict[int, list[array[Any]]] = {}
    for run, *values in rows:
        columns = out.get(run)
        if columns is None:
            columns = out[run] = [array(kind) for kind in kinds]
        for column, value in zip(columns, values, strict=True):
            column.append(value)
    return {
        run: [np.frombuffer(c, dtype=_DTYPES[k]) for c, k in zip(columns, kinds, strict=True)]
        for run, columns in out.items()
    }


_PAGE = 1000  # rows fetched at a time
