"""An arena's CSV records, with Revolve's columns, that a resumed run cuts back and goes on.

``robots.csv`` gets a row at each birth, ``poses.csv`` at each pose sample, ``fitness.csv`` and
``summary.csv`` every log interval, ``deaths.csv`` at each death: the columns of
``ElteHupkes/tol-revolve`` at ``3ee67aba`` for scheme C (`HEADERS`), at ``a449d133`` for
scheme B (`MEET_HEADERS`: the robots' and the world's charge, and ``results.csv``, how each
run ended). A snapshot notes each file's length after a
flush to the disk; resuming from it truncates every file to that length, so the rows a killed
run wrote after its last snapshot are written again, once, by the resumed run.
"""

from __future__ import annotations

import contextlib
import csv
import os
from collections.abc import Iterator
from pathlib import Path
from typing import IO, Any

__all__ = ["HEADERS", "MEET_HEADERS", "RECORDS", "CsvRecords", "NullRecords"]

HEADERS: dict[str, list[str]] = {
    "robots": [
        "run", "id", "t_birth", "parent1", "parent2", "nparts", "x", "y", "z",
        "extremity_count", "joint_count", "motor_count", "inputs", "outputs", "hidden", "conn",
    ],
    "poses": ["id", "sec", "nsec", "x", "y", "z", "battery_level"],
    "fitness": [
        "run", "t_sim", "births", "robot_id", "age", "displacement", "vel", "dvel", "fitness",
    ],
    "summary": ["run", "world_age", "robot_count", "part_count", "births", "deaths"],
    "deaths": ["run", "world_age", "robot_id", "x", "y", "z"],
}  # fmt: skip
MEET_HEADERS: dict[str, list[str]] = {
    "robots": ["run", "id", "t_birth", "parent1", "parent2", "charge", "nparts", "x", "y", "z"],
    "poses": HEADERS["poses"],
    "fitness": [*HEADERS["fitness"], "charge", "size"],
    "summary": ["run", "world_age", "charge", "robot_count", "part_count", "births", "deaths"],
    "deaths": HEADERS["deaths"],
    "results": ["run", "result"],
}
RECORDS = tuple(f"{name}.csv" for name in HEADERS)


@contextlib.contextmanager
def _naming(path: Path) -> Iterator[None]:
    """An OSError without a file name (a buffered write on a full disk) gets ``path``'s."""
    try:
        yield
    except OSError as exc:
        if exc.filename is None:
            raise OSError(exc.errno, exc.strerror or str(exc), str(path)) from None
        raise


class _Named:
    """A record file's ``write`` whose errors name the file."""

    __slots__ = ("handle", "path")

    def __init__(self, handle: IO[str], path: Path):
        self.handle, self.path = handle, path

    def write(self, text: str) -> int:
        try:
            return self.handle.write(text)
        except OSError as exc:
            if exc.filename is None:
                raise OSError(exc.errno, exc.strerror or str(exc), str(self.path)) from None
            raise


class CsvRecords:
    """The record files of one arena in ``folder``; ``writer(name).writerow(...)``."""

    def __init__(
        self,
        folder: Path,
        sizes: dict[str, int] | None = None,
        headers: dict[str, list[str]] = HEADERS,
    ):
        """New files with their ``headers``, or (``sizes`` from a snapshot) the existing files
        cut back to those lengths and appended to."""
        self.folder = folder
        self._files: dict[str, IO[str]] = {}
        self._writers: dict[str, Any] = {}
        for name, header in headers.items():
            path = folder / f"{name}.csv"
            if sizes is None:
                handle = open(path, "w", newline="")  # noqa: SIM115 - closed in close()
                csv.writer(handle).writerow(header)
            else:
                if path.stat().st_size < sizes[name]:
                    raise OSError(f"{path}: shorter than at the last snapshot; it was changed")
                handle = open(path, "r+", newline="")  # noqa: SIM115 - closed in close()
                handle.truncate(sizes[name])
                handle.seek(0, os.SEEK_END)
            self._files[name] = handle
            self._writers[name] = csv.writer(_Named(handle, path))

    def writer(self, name: str) -> Any:
        return self._writers[name]

    def sync(self) -> dict[str, int]:
        """Flush every file to the disk; returns their lengths (what a snapshot keeps)."""
        sizes = {}
        for name, handle in self._files.items():
            with _naming(self.folder / f"{name}.csv"):
                handle.flush()
                os.fsync(handle.fileno())
            sizes[name] = handle.tell()
        return sizes

    def flush(self) -> None:
        for name, handle in self._files.items():
            with _naming(self.folder / f"{name}.csv"):
                handle.flush()

    def close(self) -> None:
        """Close every file; one that cannot be flushed (a full disk) is closed all the same
        (what it lost is after the last snapshot, which a resumed run writes again)."""
        files, self._files = self._files, {}
        for handle in files.values():
            with contextlib.suppress(OSError):
                handle.close()

    @staticmethod
    def present(folder: Path) -> list[str]:
        """The record files already in ``folder``."""
        names = dict.fromkeys([*HEADERS, *MEET_HEADERS])
        return [f"{name}.csv" for name in names if (folder / f"{name}.csv").exists()]


class NullRecords:
    """Records that go nowhere (a replay of a stretch of a run writes nothing)."""

    class _Nowhere:
        def writerow(self, row: list[Any]) -> None:
            pass

    def __init__(self) -> None:
        self._nowhere = self._Nowhere()

    def writer(self, name: str) -> Any:
        return self._nowhere

    def sync(self) -> dict[str, int]:
        return {}

    def flush(self) -> None:
        pass

    def close(self) -> None:
        pass
