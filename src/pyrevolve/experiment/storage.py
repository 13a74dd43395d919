"""Experiment storage (SQLAlchemy 2): every individual is committed as soon as it is evaluated
(an individual of a run with environments: its evaluation in each environment as soon as it is
evaluated there, its own row with its generation).

Tables: ``experiment`` (name, seed, configuration, status), ``individual`` (genotype, phenotype
YAML, parents, fitness, status, behavioural and morphological measures, timing), ``generation``
(the survivors of each generation and their fitness statistics), ``software`` (the versions each
session of the run used: the start and every resume), ``individual_environment`` (an
individual's evaluation in each environment of a run with ``simulation.environments``: its
fitness there, status, phenotype as developed there, measures; the ``individual`` row's fitness
is then the consolidated one), ``individual_scene`` (a run with ``simulation.scene``: one row
per robot and object of each individual's scene evaluation, in each environment: where it
came from, a robot's fitness and measures on its own samples, where it started and ended;
committed with the individual's row or environment result), for quality diversity
(`pyrevolve.quality_diversity`) ``qd_elite`` (each individual that entered the MAP-Elites
archive: its cell, fitness and measures, the generation it entered in), ``qd_generation`` (each
generation's QD-score, coverage, elites and best fitness, or the novelty archive) and
``qd_archive`` (a CVT archive's centroids) and, for an online run, ``online_life``,
``online_sample`` and ``online_summary`` (`pyrevolve.online.store`). SQLite by default; any
SQLAlchemy URL works (``postgresql+psycopg://...``). Each write is one transaction, so a process
killed at any moment leaves either the whole row or none of it.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, fields
from typing import Any, Concatenate, ParamSpec, TypeVar

from sqlalchemy import (
    JSON,
    ColumnElement,
    Engine,
    Float,
    ForeignKey,
    Index,
    Integer,
    Select,
    String,
    Text,
    UniqueConstraint,
    cast,
    create_engine,
    delete,
    event,
    func,
    insert,
    literal_column,
    select,
)
from sqlalchemy.orm import DeclarativeBase, Mapped, Session, mapped_column
from sqlalchemy.schema import CreateIndex

from ..errors import RevolveError
from ..software import SoftwareSession
from .evaluation import SceneResult

__all__ = [
    "JSON_SORT_KEYS",
    "MEASURE_COLUMNS",
    "CentroidsRow",
    "EliteRow",
    "EnvironmentResult",
    "ExperimentStore",
    "LifeRow",
    "QDGenerationRow",
    "SampleRow",
    "SceneResult",
    "SoftwareSession",
    "StoredIndividual",
    "SummaryRow",
    "ensure_indexes",
    "json_number",
    "json_sort_values",
    "online_log_columns",
]

_T = TypeVar("_T")
_Q = ParamSpec("_Q")


class _Base(DeclarativeBase):
    pass


class ExperimentRow(_Base):
    __tablename__ = "experiment"
    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    name: Mapped[str] = mapped_column(String(200), unique=True)
    seed: Mapped[int] = mapped_column(Integer)
    config: Mapped[dict[str, Any]] = mapped_column(JSON)
    status: Mapped[str] = mapped_column(String(20), default="running")
    created: Mapped[float] = mapped_column(Float)
    finished: Mapped[float | None] = mapped_column(Float, nullable=True)


class IndividualRow(_Base):
    __tablename__ = "individual"
    __table_args__ = (
        UniqueConstraint("experiment_id", "individual_id"),
        # the dashboard's table orders and the aggregates (`pyrevolve.experiment.aggregates`)
        # (ending with the id: an order's ties, and a deep page read from the index alone)
        Index("ix_individual_fitness", "experiment_id", "fitness", "individual_id"),
        Index("ix_individual_generation", "experiment_id", "generation", "individual_id"),
        Index("ix_individual_status", "experiment_id", "status", "individual_id"),
    )
    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    experiment_id: Mapped[int] = mapped_column(ForeignKey("experiment.id"))
    individual_id: Mapped[int] = mapped_column(Integer)
    generation: Mapped[int] = mapped_column(Integer)
    genotype: Mapped[str] = mapped_column(Text)
    phenotype: Mapped[str] = mapped_column(Text)
    parents: Mapped[list[int]] = mapped_column(JSON)
    fitness: Mapped[float | None] = mapped_column(Float, nullable=True)
    status: Mapped[str] = mapped_column(String(20))
    message: Mapped[str] = mapped_column(Text, default="")
    behaviour: Mapped[dict[str, Any]] = mapped_column(JSON)
    morphology: Mapped[dict[str, Any]] = mapped_column(JSON)
    seconds: Mapped[float] = mapped_column(Float, default=0.0)


class GenerationRow(_Base):
    __tablename__ = "generation"
    __table_args__ = (UniqueConstraint("experiment_id", "number"),)
    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    experiment_id: Mapped[int] = mapped_column(ForeignKey("experiment.id"))
    number: Mapped[int] = mapped_column(Integer)
    members: Mapped[list[int]] = mapped_column(JSON)
    best: Mapped[float | None] = mapped_column(Float, nullable=True)
    mean: Mapped[float | None] = mapped_column(Float, nullable=True)
    worst: Mapped[float | None] = mapped_column(Float, nullable=True)
    evaluations: Mapped[int] = mapped_column(Integer, default=0)
    seconds: Mapped[float] = mapped_column(Float, default=0.0)


class EnvironmentRow(_Base):
    """An individual's evaluation in one environment (``simulation.environments``). A table of
    its own, so every store creates it and older databases, which lack it, read as before."""

    __tablename__ = "individual_environment"
    __table_args__ = (
        UniqueConstraint("experiment_id", "individual_id", "environment"),
        Index(
            "ix_individual_environment_fitness",
            "experiment_id",
            "environment",
            "fitness",
            "individual_id",
        ),
    )
    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    experiment_id: Mapped[int] = mapped_column(ForeignKey("experiment.id"), index=True)
    individual_id: Mapped[int] = mapped_column(Integer)
    environment: Mapped[str] = mapped_column(String(100))
    fitness: Mapped[float | None] = mapped_column(Float, nullable=True)
    status: Mapped[str] = mapped_column(String(20))
    message: Mapped[str] = mapped_column(Text, default="")
    phenotype: Mapped[str] = mapped_column(Text)
    behaviour: Mapped[dict[str, Any]] = mapped_column(JSON)
    morphology: Mapped[dict[str, Any]] = mapped_column(JSON)
    seconds: Mapped[float] = mapped_column(Float, default=0.0)


class SceneRow(_Base):
    """One robot or object of an individual's scene evaluation (``simulation.scene``)."""

    __tablename__ = "individual_scene"
    __table_args__ = (UniqueConstraint("experiment_id", "individual_id", "environment", "slot"),)
    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    experiment_id: Mapped[int] = mapped_column(ForeignKey("experiment.id"), index=True)
    individual_id: Mapped[int] = mapped_column(Integer)
    environment: Mapped[str] = mapped_column(String(100), default="")  # "": one world
    slot: Mapped[int] = mapped_column(Integer)  # 0: the individual, then companions, objects
    name: Mapped[str] = mapped_column(String(200))
    kind: Mapped[str] = mapped_column(String(20))
    source: Mapped[str] = mapped_column(Text)
    companion_id: Mapped[int | None] = mapped_column(Integer, nullable=True)
    fitness: Mapped[float | None] = mapped_column(Float, nullable=True)
    behaviour: Mapped[dict[str, Any]] = mapped_column(JSON)
    start: Mapped[list[float]] = mapped_column(JSON)
    end: Mapped[list[float]] = mapped_column(JSON)


class SoftwareRow(_Base):
    """One session of an experiment (its start or a resume) and the software it ran on."""

    __tablename__ = "software"
    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    experiment_id: Mapped[int] = mapped_column(ForeignKey("experiment.id"))
    started: Mapped[float] = mapped_column(Float)
    from_generation: Mapped[int] = mapped_column(Integer)
    versions: Mapped[dict[str, str]] = mapped_column(JSON)


# quality diversity (`pyrevolve.quality_diversity` writes them; empty for other runs)


class EliteRow(_Base):
    """An individual entering the MAP-Elites archive as its cell's elite; a cell's elite is
    the cell's latest row (by ``id``)."""

    __tablename__ = "qd_elite"
    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    experiment_id: Mapped[int] = mapped_column(ForeignKey("experiment.id"), index=True)
    generation: Mapped[int] = mapped_column(Integer)
    cell: Mapped[int] = mapped_column(Integer)
    individual_id: Mapped[int] = mapped_column(Integer)
    fitness: Mapped[float] = mapped_column(Float)
    measures: Mapped[list[float]] = mapped_column(JSON)


class QDGenerationRow(_Base):
    """A generation of a quality-diversity run: the archive's QD-score, coverage, elites,
    cells and best fitness (MAP-Elites), or the novelty archive's ids (novelty search)."""

    __tablename__ = "qd_generation"
    __table_args__ = (UniqueConstraint("experiment_id", "number"),)
    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    experiment_id: Mapped[int] = mapped_column(ForeignKey("experiment.id"), index=True)
    number: Mapped[int] = mapped_column(Integer)
    qd_score: Mapped[float | None] = mapped_column(Float, nullable=True)
    coverage: Mapped[float | None] = mapped_column(Float, nullable=True)
    elites: Mapped[int | None] = mapped_column(Integer, nullable=True)
    cells: Mapped[int | None] = mapped_column(Integer, nullable=True)
    best: Mapped[float | None] = mapped_column(Float, nullable=True)
    novelty_archive: Mapped[list[int] | None] = mapped_column(JSON, nullable=True)


class CentroidsRow(_Base):
    """A CVT archive's centroids, stored with generation 0 (a resume uses these)."""

    __tablename__ = "qd_archive"
    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    experiment_id: Mapped[int] = mapped_column(ForeignKey("experiment.id"), unique=True)
    centroids: Mapped[list[list[float]]] = mapped_column(JSON)


# an online run (`pyrevolve.online.store` writes them; empty for an offline run)


class LifeRow(_Base):
    __tablename__ = "online_life"
    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    experiment_id: Mapped[int] = mapped_column(ForeignKey("experiment.id"), index=True)
    run: Mapped[int] = mapped_column(Integer)
    individual_id: Mapped[int] = mapped_column(Integer)
    robot_id: Mapped[int] = mapped_column(Integer)
    birth: Mapped[int] = mapped_column(Integer)
    birth_time: Mapped[float] = mapped_column(Float)
    death_time: Mapped[float | None] = mapped_column(Float, nullable=True)
    cause: Mapped[str | None] = mapped_column(String(20), nullable=True)
    parents: Mapped[list[int]] = mapped_column(JSON)


class SampleRow(_Base):
    __tablename__ = "online_sample"
    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    experiment_id: Mapped[int] = mapped_column(ForeignKey("experiment.id"), index=True)
    run: Mapped[int] = mapped_column(Integer)
    time: Mapped[float] = mapped_column(Float)
    births: Mapped[int] = mapped_column(Integer)
    individual_id: Mapped[int] = mapped_column(Integer)
    age: Mapped[float] = mapped_column(Float)
    fitness: Mapped[float] = mapped_column(Float)
    displacement: Mapped[float] = mapped_column(Float)
    vel: Mapped[float] = mapped_column(Float)
    dvel: Mapped[float] = mapped_column(Float)
    x: Mapped[float] = mapped_column(Float)  # its core's last sampled position
    y: Mapped[float] = mapped_column(Float)


class SummaryRow(_Base):
    __tablename__ = "online_summary"
    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    experiment_id: Mapped[int] = mapped_column(ForeignKey("experiment.id"), index=True)
    run: Mapped[int] = mapped_column(Integer)
    time: Mapped[float] = mapped_column(Float)
    robots: Mapped[int] = mapped_column(Integer)
    parts: Mapped[int] = mapped_column(Integer)
    births: Mapped[int] = mapped_column(Integer)
    deaths: Mapped[int] = mapped_column(Integer)


def online_log_columns() -> tuple[Any, ...]:
    """An online run's logs, one per run and log time (group by run and time): run, time,
    births, the best and mean fitness of the living robots, and how many lived."""
    return (
        SampleRow.run,
        SampleRow.time,
        func.max(SampleRow.births),
        func.max(SampleRow.fitness),
        func.avg(SampleRow.fitness),
        func.count(),
    )


@dataclass(frozen=True)
class StoredIndividual:
    id: int
    generation: int
    genotype: str
    phenotype: str
    parents: tuple[int, ...]
    fitness: float | None
    status: str
    message: str
    behaviour: dict[str, Any]
    morphology: dict[str, Any]
    seconds: float


@dataclass(frozen=True)
class EnvironmentResult:
    """Individual ``id``'s evaluation in ``environment``."""

    id: int
    environment: str
    fitness: float | None
    status: str
    message: str
    phenotype: str
    behaviour: dict[str, Any]
    morphology: dict[str, Any]
    seconds: float


def _column(name: str) -> str:
    """The `EnvironmentRow` column of an `EnvironmentResult` field."""
    return "individual_id" if name == "id" else name


def _environment_result(row: EnvironmentRow) -> EnvironmentResult:
    return EnvironmentResult(
        **{f.name: getattr(row, _column(f.name)) for f in fields(EnvironmentResult)}
    )


def _environment_values(experiment_id: int, result: EnvironmentResult) -> dict[str, Any]:
    columns = {_column(f.name): getattr(result, f.name) for f in fields(EnvironmentResult)}
    return {"experiment_id": experiment_id, **columns}


def _insert_all(session: Session, table: type[_Base], rows: list[dict[str, Any]]) -> None:
    """``rows`` (column values) inserted in ``session``'s transaction, as one executemany."""
    if rows:
        session.execute(insert(table), rows)


def _scene_row(
    experiment_id: int, individual_id: int, environment: str, result: SceneResult
) -> SceneRow:
    return SceneRow(
        experiment_id=experiment_id,
        individual_id=individual_id,
        environment=environment,
        slot=result.slot,
        name=result.name,
        kind=result.kind,
        source=result.source,
        companion_id=result.individual,
        fitness=result.fitness,
        behaviour=result.behaviour,
        start=list(result.start),
        end=list(result.end),
    )


def _scene_result(row: SceneRow) -> SceneResult:
    return SceneResult(
        row.slot,
        row.name,
        row.kind,
        row.source,
        tuple(row.start),  # type: ignore[arg-type]
        tuple(row.end),  # type: ignore[arg-type]
        row.fitness,
        dict(row.behaviour),
        row.companion_id,
    )


def scene_results_of(
    session: Session, experiment_id: int, individual_id: int | None = None
) -> dict[tuple[int, str], list[SceneResult]]:
    """Each scene evaluation's results in slot order, by (individual id, environment; "" in
    a one-world run); only ``individual_id``'s when given."""
    query = select(SceneRow).where(SceneRow.experiment_id == experiment_id)
    if individual_id is not None:
        query = query.where(SceneRow.individual_id == individual_id)
    out: dict[tuple[int, str], list[SceneResult]] = {}
    order = (SceneRow.individual_id, SceneRow.environment, SceneRow.slot)
    for row in session.scalars(query.order_by(*order)):
        out.setdefault((row.individual_id, row.environment), []).append(_scene_result(row))
    return out


def environment_results_of(session: Session, experiment_id: int) -> dict[int, dict[str, Any]]:
    """Each individual's `EnvironmentResult` by environment, by id (the query the store and its
    reader share)."""
    out: dict[int, dict[str, Any]] = {}
    rows = session.scalars(
        select(EnvironmentRow)
        .where(EnvironmentRow.experiment_id == experiment_id)
        .order_by(EnvironmentRow.individual_id, EnvironmentRow.id)
    )
    for row in rows:
        out.setdefault(row.individual_id, {})[row.environment] = _environment_result(row)
    return out


def _stored(row: IndividualRow) -> StoredIndividual:
    return StoredIndividual(
        row.individual_id,
        row.generation,
        row.genotype,
        row.phenotype,
        tuple(row.parents),
        row.fitness,
        row.status,
        row.message,
        dict(row.behaviour),
        dict(row.morphology),
        row.seconds,
    )


def _individuals_of(experiment_id: int) -> Select[tuple[IndividualRow]]:
    """The individuals of an experiment, by id (the query the store and its reader share)."""
    return (
        select(IndividualRow)
        .where(IndividualRow.experiment_id == experiment_id)
        .order_by(IndividualRow.individual_id)
    )


def _individual_of(experiment_id: int, individual_id: int) -> Select[tuple[IndividualRow]]:
    """Individual ``individual_id`` of an experiment (no row if it was not stored)."""
    return select(IndividualRow).where(
        IndividualRow.experiment_id == experiment_id,
        IndividualRow.individual_id == individual_id,
    )


def _generations_of(experiment_id: int) -> Select[tuple[GenerationRow]]:
    """The generations of an experiment, in order."""
    return (
        select(GenerationRow)
        .where(GenerationRow.experiment_id == experiment_id)
        .order_by(GenerationRow.number)
    )


# the table's columns read from an individual's morphology (the dashboard sorts by them)
MEASURE_COLUMNS = {"size": "absolute_size", "hinges": "hinge_count"}
JSON_SORT_KEYS = (*MEASURE_COLUMNS, "parents")  # the table's orders on values in JSON


def json_number(column: Any, key: str | int, dialect: str) -> ColumnElement[Any]:
    """``column``'s JSON member ``key`` (an object key or an array index) as a number, written
    with the key inline, so that a query matches the expression index made from it."""
    if dialect == "postgresql":
        path = literal_column(str(key) if isinstance(key, int) else f"'{key}'")
        return cast(column.op("->>")(path), Float)
    path = f"'$[{key}]'" if isinstance(key, int) else f"'$.{key}'"
    return func.json_extract(column, literal_column(path))


def json_sort_values(key: str, dialect: str) -> list[ColumnElement[Any]]:
    """The values ordering the table by ``key`` of `JSON_SORT_KEYS`: a morphological measure,
    or the parents (the first, then the second; none second: -1)."""
    if key == "parents":
        second = json_number(IndividualRow.parents, 1, dialect)
        return [json_number(IndividualRow.parents, 0, dialect), func.coalesce(second, -1)]
    return [json_number(IndividualRow.morphology, MEASURE_COLUMNS[key], dialect)]


def ensure_indexes(engine: Engine) -> None:
    """Create the indexes that the table's orders and the aggregates use where they are
    missing (a database an older pyrevolve made gets them when a run or a report opens it):
    the tables' own, and on SQLite and PostgreSQL those of `JSON_SORT_KEYS`."""
    own = [*IndividualRow.__table__.indexes, *EnvironmentRow.__table__.indexes]
    dialect = engine.dialect.name
    if dialect not in ("sqlite", "postgresql"):
        for index in own:  # ordering by a value in JSON scans the table there
            index.create(engine, checkfirst=True)
        return
    with engine.begin() as connection:
        for index in own:
            connection.execute(CreateIndex(index, if_not_exists=True))
        for key in JSON_SORT_KEYS:
            values = ", ".join(
                f"({v.compile(dialect=engine.dialect, compile_kwargs=_INLINE)})"
                for v in json_sort_values(key, dialect)
            )
            connection.exec_driver_sql(
                f"CREATE INDEX IF NOT EXISTS ix_individual_{key} ON {IndividualRow.__tablename__} "
                f"(experiment_id, {values}, individual_id)"
            )


_INLINE = {"literal_binds": True, "include_table": False}  # SQL of an index's expression


def _sqlite_pragmas(connection: Any, _record: Any) -> None:
    """Write-ahead logging with normal syncs: a commit survives the process being killed (the
    case resume handles) without waiting for the disk on every row."""
    cursor = connection.cursor()
    cursor.execute("PRAGMA journal_mode=WAL")
    cursor.execute("PRAGMA synchronous=NORMAL")
    cursor.close()


# settings of how evaluations run, not of what they give: a resumed run may change them (a
# Dask cluster started again has a new address; an older run's config lacks cluster_wait)
_HOW_IT_RUNS = {"evaluator": ("type", "workers", "address", "cluster_wait")}


def _defining(config: dict[str, Any]) -> dict[str, Any]:
    """``config`` without the settings in `_HOW_IT_RUNS` (what a resumed run must repeat)."""
    out = dict(config)
    for section, keys in _HOW_IT_RUNS.items():
        if isinstance(out.get(section), dict):
            out[section] = {k: v for k, v in out[section].items() if k not in keys}
    return out


class ExperimentStore:
    """One experiment in a database (created on first use, found again on resume)."""

    def __init__(self, url: str, name: str, *, seed: int, config: dict[str, Any]):
        self.url = url
        self.engine = create_engine(url)
        if self.engine.dialect.name == "sqlite":
            event.listen(self.engine, "connect", _sqlite_pragmas)
        _Base.metadata.create_all(self.engine)
        ensure_indexes(self.engine)
        self.name = name
        canonical = json.loads(json.dumps(config, sort_keys=True))
        self.config = canonical
        with Session(self.engine) as session:
            row = session.scalars(select(ExperimentRow).where(ExperimentRow.name == name)).first()
            if row is None:
                row = ExperimentRow(name=name, seed=seed, config=canonical, created=time.time())
                session.add(row)
                session.commit()
                self.is_new = True
            else:
                if row.seed != seed or _defining(row.config) != _defining(canonical):
                    raise RevolveError(
                        f"experiment '{name}' in {url} was started with a different configuration; "
                        f"use a new name or output folder to start another one"
                    )
                self.is_new = False
            self.experiment_id = row.id

    @property
    def finished(self) -> bool:
        with Session(self.engine) as session:
            return session.get(ExperimentRow, self.experiment_id).status == "finished"

    def mark_finished(self) -> None:
        with Session(self.engine) as session:
            row = session.get(ExperimentRow, self.experiment_id)
            row.status, row.finished = "finished", time.time()
            session.commit()

    @property
    def status(self) -> str:
        """``running``, ``interrupted`` (stopped by Ctrl-C: running it again resumes) or
        ``finished``."""
        with Session(self.engine) as session:
            return session.get(ExperimentRow, self.experiment_id).status

    def set_status(self, status: str) -> None:
        """Record ``running`` or ``interrupted`` (`mark_finished` records ``finished``)."""
        with Session(self.engine) as session:
            session.get(ExperimentRow, self.experiment_id).status = status
            session.commit()

    def software_sessions(self) -> list[SoftwareSession]:
        """The sessions of this experiment, oldest first (none for one an older pyrevolve
        started)."""
        with Session(self.engine) as session:
            rows = session.scalars(
                select(SoftwareRow)
                .where(SoftwareRow.experiment_id == self.experiment_id)
                .order_by(SoftwareRow.id)
            )
            return [SoftwareSession(r.started, r.from_generation, dict(r.versions)) for r in rows]

    def record_software(self, versions: dict[str, str]) -> None:
        """Record that a session starts now, from the next generation on, with ``versions``."""
        with Session(self.engine) as session:
            done = session.scalars(
                select(GenerationRow.number)
                .where(GenerationRow.experiment_id == self.experiment_id)
                .order_by(GenerationRow.number.desc())
            ).first()
            session.add(
                SoftwareRow(
                    experiment_id=self.experiment_id,
                    started=time.time(),
                    from_generation=0 if done is None else done + 1,
                    versions=dict(versions),
                )
            )
            session.commit()

    def save_individual(
        self, individual: StoredIndividual, scene: Sequence[SceneResult] = ()
    ) -> None:
        """An individual's row, with its scene evaluation's rows (one transaction)."""
        with Session(self.engine) as session:
            session.add(IndividualRow(**self._individual_values(individual)))
            self._add_scene(session, individual.id, "", scene)
            session.commit()

    def save_individuals(self, individuals: Sequence[StoredIndividual]) -> None:
        """Many individuals in one transaction and one multi-row INSERT (a generation of a
        large population, a generated database): far cheaper than a commit per row."""
        with Session(self.engine) as session:
            _insert_all(session, IndividualRow, [self._individual_values(i) for i in individuals])
            session.commit()

    def _add_scene(
        self, session: Session, individual_id: int, environment: str, scene: Sequence[SceneResult]
    ) -> None:
        session.add_all(
            _scene_row(self.experiment_id, individual_id, environment, r) for r in scene
        )

    def scene_results(
        self, individual_id: int | None = None
    ) -> dict[tuple[int, str], list[SceneResult]]:
        """The scene evaluations' results by (individual id, environment): every robot and
        object in slot order (empty for a run without a scene)."""
        with Session(self.engine) as session:
            return scene_results_of(session, self.experiment_id, individual_id)

    def _individual_values(self, individual: StoredIndividual) -> dict[str, Any]:
        return {
            "experiment_id": self.experiment_id,
            "individual_id": individual.id,
            "generation": individual.generation,
            "genotype": individual.genotype,
            "phenotype": individual.phenotype,
            "parents": list(individual.parents),
            "fitness": individual.fitness,
            "status": individual.status,
            "message": individual.message,
            "behaviour": individual.behaviour,
            "morphology": individual.morphology,
            "seconds": individual.seconds,
        }

    @property
    def environments(self) -> list[str]:
        """The environments of a run with ``simulation.environments``, in order (the last is
        the reference); empty for a one-world run."""
        given = self.config.get("environments") or []
        return [e["name"] for e in given]

    def save_environment_result(
        self, result: EnvironmentResult, scene: Sequence[SceneResult] = ()
    ) -> None:
        """One evaluation in one environment (with its scene's rows), committed at once (a
        resume reuses it)."""
        with Session(self.engine) as session:
            session.add(EnvironmentRow(**_environment_values(self.experiment_id, result)))
            self._add_scene(session, result.id, result.environment, scene)
            session.commit()

    def environment_result(self, individual_id: int, environment: str) -> EnvironmentResult | None:
        with Session(self.engine) as session:
            row = session.scalars(
                select(EnvironmentRow).where(
                    EnvironmentRow.experiment_id == self.experiment_id,
                    EnvironmentRow.individual_id == individual_id,
                    EnvironmentRow.environment == environment,
                )
            ).first()
            return None if row is None else _environment_result(row)

    def environment_results(self) -> dict[int, dict[str, EnvironmentResult]]:
        """Every individual's evaluations by environment, by id (empty for a one-world run)."""
        with Session(self.engine) as session:
            return environment_results_of(session, self.experiment_id)

    def individual(self, individual_id: int) -> StoredIndividual | None:
        with Session(self.engine) as session:
            row = session.scalars(_individual_of(self.experiment_id, individual_id)).first()
            return None if row is None else _stored(row)

    def individuals(self) -> list[StoredIndividual]:
        with Session(self.engine) as session:
            return [_stored(r) for r in session.scalars(_individuals_of(self.experiment_id))]

    def save_generation(
        self,
        number: int,
        members: list[int],
        fitnesses: list[float | None],
        evaluations: int,
        seconds: float,
        individuals: Sequence[StoredIndividual] = (),
        environment_results: Sequence[EnvironmentResult] = (),
        records: Sequence[_Base] = (),
    ) -> None:
        """The generation's survivors and statistics, with (a run with environments) the
        individuals it made and their evaluations not stored yet (rejected bodies) and (quality
        diversity) its ``records`` (rows of the ``qd_*`` tables), all in one transaction."""
        values = [f for f in fitnesses if f is not None]
        with Session(self.engine) as session:
            _insert_all(session, IndividualRow, [self._individual_values(i) for i in individuals])
            _insert_all(
                session,
                EnvironmentRow,
                [_environment_values(self.experiment_id, r) for r in environment_results],
            )
            session.add_all(records)
            session.add(
                GenerationRow(
                    experiment_id=self.experiment_id,
                    number=number,
                    members=list(members),
                    best=max(values) if values else None,
                    mean=sum(values) / len(values) if values else None,
                    worst=min(values) if values else None,
                    evaluations=evaluations,
                    seconds=seconds,
                )
            )
            session.commit()

    def generations(self) -> list[GenerationRow]:
        with Session(self.engine) as session:
            return list(session.scalars(_generations_of(self.experiment_id)))

    def query(
        self,
        function: Callable[Concatenate[Session, int, _Q], _T],
        *args: _Q.args,
        **kwargs: _Q.kwargs,
    ) -> _T:
        """``function(session, experiment_id, *args, **kwargs)`` in a session of its own: one
        of `pyrevolve.experiment.aggregates`' queries on this experiment."""
        with Session(self.engine) as session:
            return function(session, self.experiment_id, *args, **kwargs)

    def delete(self) -> None:
        """Remove this experiment and everything stored for it (one transaction), then close."""
        with Session(self.engine) as session:
            for table in (
                IndividualRow,
                EnvironmentRow,
                SceneRow,
                GenerationRow,
                EliteRow,
                QDGenerationRow,
                CentroidsRow,
                SoftwareRow,
                LifeRow,
                SampleRow,
                SummaryRow,
            ):
                session.execute(delete(table).where(table.experiment_id == self.experiment_id))
            session.execute(delete(ExperimentRow).where(ExperimentRow.id == self.experiment_id))
            session.commit()
        self.close()

    def close(self) -> None:
        self.engine.dispose()
