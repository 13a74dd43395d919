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
from typing import Any, TypeVar
from urllib.parse import quote

from sqlalchemy import Engine, create_engine, event, func, inspect, select
from sqlalchemy.engine import URL, make_url
from sqlalchemy.exc import ArgumentError, DBAPIError
from sqlalchemy.orm import Session
from sqlalchemy.pool import NullPool

from ..errors import RevolveError
from .storage import (
    ExperimentRow,
    GenerationRow,
    IndividualRow,
    SoftwareRow,
    StoredIndividual,
    _generations_of,
    _individual_of,
    _individuals_of,
    _stored,
)

__all__ = ["ExperimentReader", "GenerationStats"]

_T = TypeVar("_T")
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

    def close(self) -> None:
        """Release the database connections. Calling it again does nothing."""
        self.engine.dispose()

    def __enter__(self) -> ExperimentReader:
        return self

    def __exit__(self, *_exc: object) -> None:
        self.close()
