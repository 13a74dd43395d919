"""Writing what an experiment keeps when the disk is full or a database is gone: files appear
whole or not at all (`atomic_path`), and database errors of the environment become one line
naming the file or server and the problem (`storage_errors` → `StorageError`)."""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator
from pathlib import Path

from ..errors import RevolveError

__all__ = ["StorageError", "atomic_path", "database_name", "remove_partials", "storage_errors"]

PARTIAL = ".partial"


class StorageError(RevolveError):
    """The experiment's database could not be written or read (a full disk, a lost server):
    one line naming the file (or server) and the problem. What was committed before is kept,
    so running the same command again once the problem is fixed resumes the experiment."""


def database_name(url: str) -> str:
    """The SQLite file of ``url``, else the URL without its password."""
    from sqlalchemy.engine import make_url

    parsed = make_url(url)
    if parsed.get_backend_name() == "sqlite" and parsed.database:
        return parsed.database
    return parsed.render_as_string(hide_password=True)


@contextlib.contextmanager
def storage_errors(url: str, *, resume: bool = True) -> Iterator[None]:
    """SQLAlchemy's `OperationalError` (disk full, I/O errors, a server gone, a database that
    cannot be opened) as a one-line `StorageError`."""
    from sqlalchemy.exc import OperationalError

    try:
        yield
    except OperationalError as exc:
        problem = " ".join(str(exc.orig or exc).split())
        advice = ""
        if resume:
            fix = "free some space" if "full" in problem or "No space" in problem else "fix that"
            advice = (
                f"; everything committed before is kept: {fix}, then run the same command "
                f"again to resume"
            )
        raise StorageError(f"{database_name(url)}: {problem}{advice}") from None


def partial_path(path: Path) -> Path:
    """Where ``path`` is written before it is renamed into place: a hidden file in the same
    folder with the same extension (writers that go by the extension still work)."""
    return path.with_name(f".{path.stem}{PARTIAL}{path.suffix}")


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike[str]) -> Iterator[Path]:
    """``with atomic_path(p) as tmp: write(tmp)``: ``p`` is replaced by what was written to
    ``tmp`` when the block ends, in one rename; if the block fails (a full disk), ``tmp`` is
    removed and ``p`` is left as it was. An OSError that names no file is given ``p``'s name."""
    final = Path(path)
    partial = partial_path(final)
    try:
        yield partial
        if not partial.exists():
            raise FileNotFoundError(2, "the writer wrote nothing", str(final))
        os.replace(partial, final)
    except OSError as exc:
        with contextlib.suppress(OSError):
            partial.unlink()
        if exc.filename is None or Path(exc.filename) == partial:
            raise OSError(exc.errno, exc.strerror or str(exc), str(final)) from None
        raise
    except BaseException:
        with contextlib.suppress(OSError):
            partial.unlink()
        raise


def write_text_atomically(path: str | os.PathLike[str], text: str) -> None:
    with atomic_path(path) as partial:
        partial.write_text(text)


def remove_partials(folder: Path) -> None:
    """Remove what a writer killed mid-write left (``.NAME.partial.EXT``)."""
    if folder.is_dir():
        for leftover in folder.glob(f".*{PARTIAL}*"):
            with contextlib.suppress(OSError):
                leftover.unlink()
