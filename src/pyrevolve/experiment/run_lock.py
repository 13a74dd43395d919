"""One run per experiment: a lock a live run holds and a dead run's does not.

* SQLite: an exclusive ``flock`` on ``<database>.lock`` beside the database file
  (``output/experiment.sqlite.lock``). The holder writes its host, PID, start time and command
  into the file, so a second run can name it.
* PostgreSQL: a session-level advisory lock, ``pg_try_advisory_lock(key)``, with ``key`` from
  the experiment's name, on a connection kept open for the run; the holder is named by that
  connection's ``application_name`` (``revolve evolve HOST PID``, read from
  ``pg_stat_activity``).
* Any other database: a lock file in the output folder, as for SQLite.

Both are released by the operating system or the server when the holder's process ends, however
it ends (Ctrl-C, SIGKILL, a crash, the machine going down), so a lock left by a dead run is
simply taken: no PID checks (which PID reuse fools), no heartbeats to write (which a full disk
stops), no clocks to compare between hosts. The lock file itself stays (emptied): deleting it
would let two runs lock two different files of the same name.
"""

from __future__ import annotations

import contextlib
import datetime
import hashlib
import json
import os
import socket
import sys
import time
import warnings
from pathlib import Path
from typing import Any

from ..errors import RevolveError

__all__ = ["ExperimentLocked", "RunLock", "lock_file_for"]

try:
    import fcntl
except ImportError:  # pragma: no cover (Windows)
    fcntl = None  # type: ignore[assignment]


class ExperimentLocked(RevolveError):
    """Another live run holds the experiment; the message names its host and PID."""


def _holder_text(holder: dict[str, Any]) -> str:
    started = holder.get("started")
    since = ""
    if isinstance(started, int | float):
        since = f" since {datetime.datetime.fromtimestamp(started):%Y-%m-%d %H:%M:%S}"
    return f"PID {holder.get('pid', '?')} on host {holder.get('host', '?')}{since}"


def lock_file_for(url: str, output_dir: Path) -> Path | None:
    """The lock file of a run on ``url`` (None: PostgreSQL's own lock, or an in-memory SQLite
    database, which no other process can open)."""
    from sqlalchemy.engine import make_url

    parsed = make_url(url)
    if parsed.get_backend_name() == "sqlite":
        database = parsed.database or ""
        if database in ("", ":memory:") or database.startswith("file::memory:"):
            return None
        return Path(database).with_name(Path(database).name + ".lock")
    if parsed.get_backend_name() == "postgresql":
        return None
    return Path(output_dir) / "experiment.lock"


def _advisory_key(name: str) -> int:
    """A signed 64-bit advisory-lock key for experiment ``name``."""
    digest = hashlib.sha256(f"revolve experiment\0{name}".encode()).digest()
    return int.from_bytes(digest[:8], "big", signed=True)


class RunLock:
    """The lock on experiment ``name`` stored at ``url`` (`acquire`, `release`; a context
    manager)."""

    def __init__(self, url: str, name: str, output_dir: Path, *, command: str = ""):
        from sqlalchemy.engine import make_url

        self.url = url
        self.name = name
        self.command = command or " ".join(sys.argv)
        self.backend = make_url(url).get_backend_name()
        self.path = lock_file_for(url, output_dir)
        self._fd: int | None = None
        self._engine: Any = None
        self._connection: Any = None

    @classmethod
    def on_file(cls, path: Path, name: str) -> RunLock:
        """A lock held in the file ``path`` itself, for a run that is not an experiment in a
        database (an online arena's folder); ``name`` says what is run in refusals."""
        lock = cls("sqlite://", name, path.parent)
        lock.path = path
        return lock

    @property
    def held(self) -> bool:
        return self._fd is not None or self._connection is not None

    def __enter__(self) -> RunLock:
        self.acquire()
        return self

    def __exit__(self, *exc: object) -> None:
        self.release()

    def acquire(self) -> None:
        """Take the lock, or raise `ExperimentLocked` naming the live run that holds it."""
        if self.held:
            return
        if self.path is not None:
            self._lock_file(self.path)
        elif self.backend == "postgresql":
            self._lock_postgres()

    def release(self) -> None:
        if self._fd is not None:
            fd, self._fd = self._fd, None
            with contextlib.suppress(OSError):
                os.ftruncate(fd, 0)  # no holder named any more
            os.close(fd)  # releases the flock
        if self._connection is not None:
            connection, self._connection = self._connection, None
            with contextlib.suppress(Exception):
                connection.close()  # ends the session: the advisory lock goes with it
        if self._engine is not None:
            self._engine.dispose()
            self._engine = None

    # --- a lock file (SQLite) --------------------------------------------------------------
    def _lock_file(self, path: Path) -> None:
        try:
            fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
        except OSError as exc:
            problem = f"cannot create the run lock: {exc.strerror}"
            raise OSError(exc.errno, problem, str(path)) from None
        if fcntl is None:  # pragma: no cover (Windows: no flock)
            os.close(fd)
            warnings.warn(f"{path}: runs are not locked on this system", stacklevel=3)
            return
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = self._read_holder(fd)
            os.close(fd)
            raise ExperimentLocked(self._refusal(holder, f"lock {path}")) from None
        except OSError as exc:  # a file system without locks (some network mounts)
            os.close(fd)
            warnings.warn(
                f"{path}: cannot lock ({exc.strerror}); a second run of experiment "
                f"'{self.name}' would not be refused",
                stacklevel=3,
            )
            return
        self._fd = fd
        holder = json.dumps(self._holder()) + "\n"
        with contextlib.suppress(OSError):  # the lock holds even if the name cannot be written
            os.ftruncate(fd, 0)
            os.pwrite(fd, holder.encode(), 0)

    @staticmethod
    def _read_holder(fd: int) -> dict[str, Any] | None:
        with contextlib.suppress(OSError, ValueError):
            text = os.pread(fd, 4096, 0).decode(errors="replace")
            holder = json.loads(text)
            if isinstance(holder, dict):
                return holder
        return None

    def _holder(self) -> dict[str, Any]:
        return {
            "host": socket.gethostname(),
            "pid": os.getpid(),
            "started": time.time(),
            "command": self.command,
            "experiment": self.name,
        }

    def _refusal(self, holder: dict[str, Any] | None, where: str) -> str:
        who = _holder_text(holder) if holder else "another process (it has not named itself yet)"
        return (
            f"experiment '{self.name}' is already being run by {who} ({where}); "
            f"wait for that run to end or stop it first"
        )

    # --- PostgreSQL's advisory lock --------------------------------------------------------
    def _lock_postgres(self) -> None:
        from sqlalchemy import create_engine, text
        from sqlalchemy.pool import NullPool

        me = self._holder()
        label = f"revolve evolve {me['host']} {me['pid']}"[:63]  # NAMEDATALEN - 1
        key = _advisory_key(self.name)
        from sqlalchemy.engine import make_url

        connect_args: dict[str, Any] = {"application_name": label}
        if make_url(self.url).get_driver_name() in ("psycopg", "psycopg2"):
            # libpq keepalives: a connection a firewall dropped while the run was idle is
            # noticed (and a dead client's lock freed) in minutes, not hours
            connect_args.update(keepalives=1, keepalives_idle=60, keepalives_interval=10)
        engine = create_engine(self.url, poolclass=NullPool, connect_args=connect_args)
        connection = engine.connect()
        try:
            got = connection.execute(text("SELECT pg_try_advisory_lock(:key)"), {"key": key})
            locked = bool(got.scalar())
            connection.commit()  # the lock is the session's, not the transaction's
        except BaseException:
            connection.close()
            engine.dispose()
            raise
        if locked:
            self._engine, self._connection = engine, connection
            return
        holder = None
        unsigned = key & 0xFFFF_FFFF_FFFF_FFFF
        with contextlib.suppress(Exception):
            row = connection.execute(
                text(
                    "SELECT a.application_name, a.client_addr, "
                    "extract(epoch from a.backend_start) FROM pg_locks l "
                    "JOIN pg_stat_activity a ON a.pid = l.pid "
                    "WHERE l.locktype = 'advisory' AND l.granted AND l.objsubid = 1 "
                    "AND l.classid = CAST(:hi AS oid) AND l.objid = CAST(:lo AS oid) "
                    "AND l.database = (SELECT oid FROM pg_database "
                    "WHERE datname = current_database())"
                ),
                {"hi": unsigned >> 32, "lo": unsigned & 0xFFFF_FFFF},
            ).first()
            if row is not None:
                holder = _parse_label(row[0] or "", row[1], row[2])
        connection.close()
        engine.dispose()
        raise ExperimentLocked(self._refusal(holder, "advisory lock in the database"))


def _parse_label(label: str, address: Any, started: Any) -> dict[str, Any]:
    words = label.split()
    holder: dict[str, Any] = {"host": str(address) if address else "?", "pid": "?"}
    if len(words) == 4 and words[:2] == ["revolve", "evolve"]:
        holder.update(host=words[2], pid=words[3])
    elif label:
        holder["host"] = f"{holder['host']} ({label})"
    if started is not None:
        holder["started"] = float(started)
    return holder
