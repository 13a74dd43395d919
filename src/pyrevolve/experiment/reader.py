"""A read-only view of a stored experiment, safe to poll while ``revolve evolve`` writes it.

The dashboard polls an experiment every few seconds during a run and ``revolve replay`` reads
one robot from it; neither may change the database or make the run wait. So the reader never
creates tables or rows, and every read is one short transaction on a connection of its own:

* SQLite: opened ``mode=ro`` (no connection pool: nothing stays open between reads). While a
  run writes, its write-ahead log (``-wal``, ``-shm``) is beside the file and the reader takes
  SQLite's shared locks in it. A closed WAL database has no log, and opening it ``mode=ro``
  would create one (new files in the output folder, and an error where the folder is
  read-only), so it is read ``immutable=1``, without locks or log; a run starting meanwhile
  shows as a log appearing or the file changing, and the read is then repeated with locks.
* PostgreSQL: every session is ``READ ONLY``, so the server refuses any write.

Errors (no database, no experiment, a server that cannot be reached) are one line naming the
file or the URL, with any password masked.
"""

from __future__ import annotations

import sqlite3
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Concatenate, NamedTuple, ParamSpec, TypeVar
from urllib.parse import quote

from sqlalchemy import Engine, create_engine, event, func, inspect, select
from sqlalchemy.engine import URL, make_url
from sqlalchemy.exc import ArgumentError, DBAPIError
from sqlalchemy.orm import Session
from sqlalchemy.pool import NullPool

from ..errors import RevolveError
from . import aggregates
from .aggregates import IndividualSummary
from .storage import (
    EnvironmentRow,
    ExperimentRow,
    GenerationRow,
    IndividualRow,
    LifeRow,
    SampleRow,
    SceneResult,
    SceneRow,
    SoftwareRow,
    StoredIndividual,
    SummaryRow,
    _generations_of,
    _individual_of,
    _individuals_of,
    _stored,
    online_log_columns,
    scene_results_of,
)

__all__ = [
    "ExperimentReader",
    "GenerationStats",
    "IndividualSummary",
    "OnlineLife",
    "OnlineLog",
    "OnlineLogs",
    "OnlineSample",
    "OnlineSummary",
]

_T = TypeVar("_T")
_Q = ParamSpec("_Q")
_RETRIES = 20  # immutable reads repeated because a run started during them


@dataclass(frozen=True)
class GenerationStats:
    """One stored generation: its survivors and their fitness statistics."""

    number: int
    members: tuple[int, ...]
    best: float | None
    mean: float | None
    worst: float | None
    evaluations: int
    seconds: float


class OnlineLife(NamedTuple):
    """One robot's life in an online run (`pyrevolve.online.store`), with its individual's
    fitness (the best of its life so far)."""

    run: int
    individual_id: int
    robot_id: int
    birth: int
    birth_time: float
    death_time: float | None
    cause: str | None
    parents: tuple[int, ...]
    fitness: float | None


class OnlineSample(NamedTuple):
    """A living robot at one log of an online run: its age, fitness, speeds and position."""

    run: int
    time: float
    births: int
    individual_id: int
    age: float
    fitness: float
    displacement: float
    vel: float
    dvel: float
    x: float
    y: float


class OnlineSummary(NamedTuple):
    """The population of an online run at one log."""

    run: int
    time: float
    robots: int
    parts: int
    births: int
    deaths: int


class OnlineLog(NamedTuple):
    """One log of an online run, aggregated over its sample rows: the births so far, the best
    and mean fitness of the living robots and how many there were; ``first_id`` and
    ``last_id`` bound its rows' ids (a run writes a log's rows at once, after its earlier
    ones, so a stretch of logs is a range of ids)."""

    run: int
    time: float
    births: int
    best: float
    mean: float
    robots: int
    first_id: int
    last_id: int


@dataclass(frozen=True)
class OnlineLogs:
    """Every log of an online run (`ExperimentReader.online_logs`), by run and time, and how
    far the sample rows were read (to read only the new ones next time)."""

    logs: tuple[OnlineLog, ...] = ()
    last_id: int = 0  # the last sample row read
    rows: int = 0  # the sample rows up to it

    def of_run(self, run: int) -> list[OnlineLog]:
        return [log for log in self.logs if log.run == run]


def _generation_stats(row: GenerationRow) -> GenerationStats:
    return GenerationStats(
        row.number,
        tuple(row.members),
        row.best,
        row.mean,
        row.worst,
        row.evaluations,
        row.seconds,
    )


def _is_wal(path: Path) -> bool:
    """Whether the SQLite file's header says write-ahead logging (read/write versions 2)."""
    try:
        with path.open("rb") as handle:
            header = handle.read(20)
    except OSError:
        return False
    return len(header) == 20 and header[18] == 2


def _read_only_session(dbapi_connection: Any, _record: Any) -> None:
    """Make a new PostgreSQL connection's transactions READ ONLY (the server refuses writes)."""
    autocommit = dbapi_connection.autocommit
    dbapi_connection.autocommit = True
    cursor = dbapi_connection.cursor()
    try:
        cursor.execute("SET SESSION CHARACTERISTICS AS TRANSACTION READ ONLY")
    finally:
        cursor.close()
        dbapi_connection.autocommit = autocommit


class ExperimentReader:
    """The experiment stored in ``output_dir`` (``experiment.sqlite``) or at ``database``
    (any SQLite or PostgreSQL URL), read-only. ``name`` picks one of several experiments in
    a database (default: the first stored)."""

    def __init__(
        self,
        output_dir: str | Path | None = None,
        *,
        database: str | None = None,
        name: str | None = None,
    ) -> None:
        if database is None:
            if output_dir is None:
                raise RevolveError("an experiment's output folder or database URL is needed")
            database = f"sqlite:///{Path(output_dir) / 'experiment.sqlite'}"
        try:
            parsed = make_url(database)
        except ArgumentError:
            shown = database if "@" not in database else "***@" + database.rsplit("@", 1)[1]
            raise RevolveError(f"{shown!r} is not a database URL") from None
        self.url: str = parsed.render_as_string(hide_password=True)
        self._path: Path | None = None
        self._immutable = False  # the SQLite mode of the read in progress (see `_read`)
        self._lock = threading.Lock()
        self.engine: Engine = self._engine(parsed)
        try:
            row = self._open(name)
        except BaseException:
            self.engine.dispose()
            raise
        self._id: int = row[0]
        self.name: str = row[1]
        self.seed: int = row[2]
        self.config: dict[str, Any] = row[3]

    # --- connecting ---------------------------------------------------------------------------

    def _engine(self, parsed: URL) -> Engine:
        backend = parsed.get_backend_name()
        if backend == "sqlite":
            if not parsed.database or parsed.database == ":memory:":
                raise RevolveError(f"{self.url}: not an SQLite file another process can read")
            path = Path(parsed.database)
            if not path.is_file():
                raise RevolveError(f"{path}: no experiment database (no such file)")
            self._path = path.resolve()
            engine = create_engine("sqlite://", creator=self._connect_sqlite, poolclass=NullPool)
            # one snapshot per read: the driver would otherwise run each SELECT on its own
            event.listen(engine, "begin", lambda connection: connection.exec_driver_sql("BEGIN"))
            return engine
        if backend == "postgresql":
            engine = create_engine(parsed, pool_pre_ping=True)
            event.listen(engine, "connect", _read_only_session)
            return engine
        raise RevolveError(
            f"{self.url}: reading {backend} databases read-only is not supported "
            f"(SQLite and PostgreSQL are)"
        )

    def _connect_sqlite(self) -> sqlite3.Connection:
        assert self._path is not None
        query = "mode=ro&immutable=1" if self._immutable else "mode=ro"
        return sqlite3.connect(
            f"file:{quote(str(self._path))}?{query}",
            uri=True,
            isolation_level=None,  # transactions are begun by the engine (`_engine`)
            check_same_thread=False,
        )

    def _log_free_state(self) -> tuple[int, int] | None:
        """The database file's (mtime, size) when it has no write-ahead log beside it, i.e. no
        connection has it open; None while a log is there (or for a rollback-journal file),
        when reads must take SQLite's locks."""
        assert self._path is not None
        if Path(f"{self._path}-wal").exists() or not _is_wal(self._path):
            return None
        try:
            stat = self._path.stat()
        except OSError:
            return None  # gone: the locked read reports it
        return stat.st_mtime_ns, stat.st_size

    def _read(self, read: Callable[[Session], _T]) -> _T:
        """``read(session)`` in one short read-only transaction."""
        try:
            if self._path is None:
                with Session(self.engine) as session:
                    return read(session)
            with self._lock:
                for _ in range(_RETRIES):
                    before = self._log_free_state()
                    self._immutable = before is not None
                    with Session(self.engine) as session:
                        result = read(session)
                    if before is None or self._log_free_state() == before:
                        return result
                    time.sleep(0.01)  # a run opened the file during the read: read it again
                raise RevolveError(f"{self._path}: the database kept changing while read")
        except DBAPIError as exc:
            problem = " ".join(str(exc.orig or exc).split())
            raise RevolveError(f"{self._where()}: {problem}") from None

    def _where(self) -> str:
        return str(self._path) if self._path is not None else self.url

    def _open(self, name: str | None) -> tuple[int, str, int, dict[str, Any]]:
        def find(session: Session) -> tuple[int, str, int, dict[str, Any]]:
            if not inspect(session.connection()).has_table(ExperimentRow.__tablename__):
                raise RevolveError(f"{self._where()}: the database holds no experiment")
            rows = session.execute(
                select(ExperimentRow.id, ExperimentRow.name, ExperimentRow.seed).order_by(
                    ExperimentRow.id
                )
            ).all()
            if not rows:
                raise RevolveError(f"{self._where()}: the database holds no experiment")
            chosen = rows[0] if name is None else next((r for r in rows if r.name == name), None)
            if chosen is None:
                names = ", ".join(f"'{r.name}'" for r in rows)
                raise RevolveError(
                    f"{self._where()}: no experiment named '{name}' (it holds {names})"
                )
            config = session.scalar(
                select(ExperimentRow.config).where(ExperimentRow.id == chosen.id)
            )
            return chosen.id, chosen.name, chosen.seed, dict(config or {})

        return self._read(find)

    # --- reading ------------------------------------------------------------------------------

    def _gone(self) -> RevolveError:
        return RevolveError(f"{self._where()}: experiment '{self.name}' is no longer stored")

    def _experiment(self, session: Session) -> ExperimentRow:
        row = session.get(ExperimentRow, self._id)
        if row is None:
            raise self._gone()
        return row

    def status(self) -> str:
        """``running``, ``interrupted`` (stopped by Ctrl-C) or ``finished``; a run that was
        killed stays ``running``."""
        return self._read(lambda session: self._experiment(session).status)

    def version(self) -> tuple[Any, ...]:
        """A cheap fingerprint of what is stored: it changes whenever a run stores anything
        (an individual, a generation, a session, a status), so a poller reads the rest only
        then. Counts and ids only grow while a run adds to the experiment."""

        def read(session: Session) -> tuple[Any, ...]:
            def count_and_last(table: Any) -> tuple[Any, Any]:
                mine = table.experiment_id == self._id
                return (
                    select(func.count()).where(mine).scalar_subquery(),
                    select(func.coalesce(func.max(table.id), 0)).where(mine).scalar_subquery(),
                )

            row = session.execute(
                select(
                    ExperimentRow.status,
                    ExperimentRow.finished,
                    *count_and_last(IndividualRow),
                    *count_and_last(GenerationRow),
                    *count_and_last(SoftwareRow),
                ).where(ExperimentRow.id == self._id)
            ).first()
            if row is None:
                raise self._gone()
            return tuple(row)

        return self._read(read)

    def generations(self) -> list[GenerationStats]:
        """The stored generations, in order."""
        return self._read(
            lambda session: [
                _generation_stats(r) for r in session.scalars(_generations_of(self._id))
            ]
        )

    def individuals(self) -> list[StoredIndividual]:
        """Every stored individual, by id."""
        return self._read(
            lambda session: [_stored(r) for r in session.scalars(_individuals_of(self._id))]
        )

    def individual(self, individual_id: int) -> StoredIndividual | None:
        """Individual ``individual_id``, or None if it is not stored (yet)."""

        def read(session: Session) -> StoredIndividual | None:
            row = session.scalars(_individual_of(self._id, individual_id)).first()
            return None if row is None else _stored(row)

        return self._read(read)

    def ancestry(self, individual_id: int) -> dict[int, StoredIndividual]:
        """The individual and all its stored ancestors (parents, their parents... back to
        generation 0), by id; empty if the individual is not stored. One transaction, one
        query per generation of ancestors."""

        def read(session: Session) -> dict[int, StoredIndividual]:
            found: dict[int, StoredIndividual] = {}
            wanted = {individual_id}
            while wanted:
                rows = session.scalars(
                    select(IndividualRow).where(
                        IndividualRow.experiment_id == self._id,
                        IndividualRow.individual_id.in_(sorted(wanted)),
                    )
                )
                layer = [_stored(r) for r in rows]
                found.update((i.id, i) for i in layer)
                wanted = {p for i in layer for p in i.parents if p not in found}
            return dict(sorted(found.items()))

        return self._read(read)

    def individual_table(
        self, limit: int | None = None, *, keep_status: str | None = None
    ) -> list[IndividualSummary]:
        """The individuals as table rows, by id, without their genotypes and phenotypes: all,
        or the ``limit`` best by fitness and every one whose status is ``keep_status`` (an
        online run's living robots), so a large run's table stays small."""
        from sqlalchemy import or_

        def read(session: Session) -> list[IndividualSummary]:
            if limit is None:
                return aggregates.summaries(session, self._id)
            best = (
                select(IndividualRow.individual_id)
                .where(IndividualRow.experiment_id == self._id, IndividualRow.fitness.is_not(None))
                .order_by(IndividualRow.fitness.desc(), IndividualRow.individual_id)
                .limit(limit)
            )
            wanted = [IndividualRow.individual_id.in_(best)]
            if keep_status is not None:
                wanted.append(IndividualRow.status == keep_status)
            return aggregates.summaries(session, self._id, or_(*wanted))

        return self._read(read)

    def query(
        self,
        function: Callable[Concatenate[Session, int, _Q], _T],
        *args: _Q.args,
        **kwargs: _Q.kwargs,
    ) -> _T:
        """``function(session, experiment_id, *args, **kwargs)`` in one short read-only
        transaction: one of `pyrevolve.experiment.aggregates`' queries on this experiment."""
        return self._read(lambda session: function(session, self._id, *args, **kwargs))

    # --- runs with environments (``simulation.environments``) -------------------------------

    @property
    def environments(self) -> list[str]:
        """The environments of a run with ``simulation.environments``, in order; empty for a
        one-world run."""
        return [e["name"] for e in self.config.get("environments") or []]

    def environment_fitnesses(self) -> dict[int, dict[str, float | None]]:
        """Each individual's fitness in each environment, by id (empty for a one-world run and
        for a database older than the ``individual_environment`` table)."""

        def read(session: Session) -> dict[int, dict[str, float | None]]:
            if not inspect(session.connection()).has_table(EnvironmentRow.__tablename__):
                return {}
            return aggregates.environment_fitnesses(
                session, self._id, environments=self.environments
            )

        return self._read(read)

    # --- runs with a scene (``simulation.scene``) ---------------------------------------

    def scene_results(
        self, individual_id: int | None = None
    ) -> dict[tuple[int, str], list[SceneResult]]:
        """`ExperimentStore.scene_results`: the scene evaluations by (individual id,
        environment; "" in a one-world run), each robot and object in slot order (empty
        without a scene, and for a database older than the ``individual_scene`` table)."""

        def read(session: Session) -> dict[tuple[int, str], list[SceneResult]]:
            if not inspect(session.connection()).has_table(SceneRow.__tablename__):
                return {}
            return scene_results_of(session, self._id, individual_id)

        return self._read(read)

    # --- quality diversity (`pyrevolve.quality_diversity`) ---------------------------------

    def archive(self) -> Any:
        """A MAP-Elites run's stored archive (an `EliteArchive`); None for any other run."""
        from ..quality_diversity.records import read_archive

        return self._read(lambda session: read_archive(session, self._id, self.config, self.seed))

    def qd_generations(self) -> list[Any]:
        """A quality-diversity run's records per generation (`QDGeneration`), in order."""
        from ..quality_diversity.records import read_qd_generations

        return self._read(lambda session: read_qd_generations(session, self._id))

    # --- online runs (`pyrevolve.online.store`; none in an offline experiment) -------------

    @property
    def online(self) -> bool:
        """Whether the experiment is an online run (its configuration has ``online:``)."""
        return bool(self.config.get("online"))

    def _online_tables(self, session: Session) -> bool:
        """Whether the online tables are there (not in offline experiments, nor before an
        online run has started its first arena)."""

        return inspect(session.connection()).has_table(SampleRow.__tablename__)

    def online_version(self) -> tuple[int, ...]:
        """A cheap fingerprint of an online run's logs and deaths (which change no individual
        count): the last sample and summary row, and the deaths; () without online tables."""

        def read(session: Session) -> tuple[int, ...]:
            if not self._online_tables(session):
                return ()

            def last(table: Any) -> Any:
                return (
                    select(func.coalesce(func.max(table.id), 0))
                    .where(table.experiment_id == self._id)
                    .scalar_subquery()
                )

            deaths = (
                select(func.count())
                .where(LifeRow.experiment_id == self._id, LifeRow.death_time.is_not(None))
                .scalar_subquery()
            )
            return tuple(session.execute(select(last(SampleRow), last(SummaryRow), deaths)).one())

        return self._read(read)

    def online_lives(self) -> list[OnlineLife]:
        """Every robot's life, by run and birth, with its individual's fitness."""

        def read(session: Session) -> list[OnlineLife]:
            if not self._online_tables(session):
                return []
            rows = (
                session.connection()
                .execute(
                    select(
                        LifeRow.run,
                        LifeRow.individual_id,
                        LifeRow.robot_id,
                        LifeRow.birth,
                        LifeRow.birth_time,
                        LifeRow.death_time,
                        LifeRow.cause,
                        LifeRow.parents,
                        IndividualRow.fitness,
                    )
                    .outerjoin(
                        IndividualRow,
                        (IndividualRow.experiment_id == LifeRow.experiment_id)
                        & (IndividualRow.individual_id == LifeRow.individual_id),
                    )
                    .where(LifeRow.experiment_id == self._id)
                    .order_by(LifeRow.run, LifeRow.birth)
                )
                .all()
            )
            return [OnlineLife(*r[:7], tuple(r.parents or ()), r.fitness) for r in rows]

        return self._read(read)

    def online_summaries(self) -> list[OnlineSummary]:
        """The population at every log, by run and time."""

        def read(session: Session) -> list[OnlineSummary]:
            if not self._online_tables(session):
                return []
            rows = (
                session.connection()
                .execute(
                    select(
                        SummaryRow.run,
                        SummaryRow.time,
                        SummaryRow.robots,
                        SummaryRow.parts,
                        SummaryRow.births,
                        SummaryRow.deaths,
                    )
                    .where(SummaryRow.experiment_id == self._id)
                    .order_by(SummaryRow.run, SummaryRow.time)
                )
                .all()
            )
            return [OnlineSummary._make(r) for r in rows]

        return self._read(read)

    def online_logs(self, after: OnlineLogs | None = None) -> OnlineLogs:
        """Every log of the online run, aggregated in the database (`OnlineLog`). Given the
        result of an earlier call, only the sample rows written since are aggregated, unless
        the rows it read are no longer all there (a resumed run rewound them), when all are
        read again: polling a long run costs its new rows only."""

        def read(session: Session) -> OnlineLogs:
            if not self._online_tables(session):
                return OnlineLogs()
            mine = SampleRow.experiment_id == self._id
            start = after or OnlineLogs()
            if start.last_id:
                kept = session.scalar(
                    select(func.count()).where(mine, SampleRow.id <= start.last_id)
                )
                if kept != start.rows:
                    start = OnlineLogs()
            rows = (
                session.connection()
                .execute(
                    select(*online_log_columns(), func.min(SampleRow.id), func.max(SampleRow.id))
                    .where(mine, SampleRow.id > start.last_id)
                    .group_by(SampleRow.run, SampleRow.time)
                )
                .all()
            )
            if not rows:
                return start
            new = [OnlineLog(r[0], r[1], r[2], r[3], float(r[4]), r[5], r[6], r[7]) for r in rows]
            logs = sorted([*start.logs, *new], key=lambda log: (log.run, log.time))
            return OnlineLogs(
                tuple(logs),
                max(start.last_id, *(log.last_id for log in new)),
                start.rows + sum(log.robots for log in new),
            )

        return self._read(read)

    def online_samples(
        self, run: int, start: float, end: float, *, ids: tuple[int, int] | None = None
    ) -> list[OnlineSample]:
        """Run ``run``'s sample rows logged from ``start`` to ``end`` s (both included), by
        time and robot; ``ids`` (the first and last row id of that stretch, from
        `online_logs`) makes it a range of the primary key instead of a scan."""

        def read(session: Session) -> list[OnlineSample]:
            if not self._online_tables(session):
                return []
            where = [
                SampleRow.experiment_id == self._id,
                SampleRow.run == run,
                SampleRow.time >= start,
                SampleRow.time <= end,
            ]
            if ids is not None:
                where.append(SampleRow.id.between(*ids))
            rows = (
                session.connection()
                .execute(
                    select(
                        SampleRow.run,
                        SampleRow.time,
                        SampleRow.births,
                        SampleRow.individual_id,
                        SampleRow.age,
                        SampleRow.fitness,
                        SampleRow.displacement,
                        SampleRow.vel,
                        SampleRow.dvel,
                        SampleRow.x,
                        SampleRow.y,
                    )
                    .where(*where)
                    .order_by(SampleRow.time, SampleRow.id)
                )
                .all()
            )
            return [OnlineSample._make(r) for r in rows]

        return self._read(read)

    def close(self) -> None:
        """Release the database connections. Calling it again does nothing."""
        self.engine.dispose()

    def __enter__(self) -> ExperimentReader:
        return self

    def __exit__(self, *_exc: object) -> None:
        self.close()
