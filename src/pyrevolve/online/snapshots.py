"""An arena's snapshot file: what a killed run needs to go on exactly where it was.

Revolve wrote ``snapshot.pickle`` (the manager's state) and ``snapshot.world`` (Gazebo's world)
every 100 s. Here one file, ``snapshot.pickle``, holds the arena's state (its counters, rule
timers, birth queue and every living robot's genotype, manager and insertion point), the
world's state (`pyrevolve.simulation.snapshot.WorldState`) and each record file's length.
It is written whole or not at all (a new file renamed over the old one after a flush to the
disk), so a kill at any moment leaves the last complete snapshot. Every snapshot is also
kept in ``history/`` (``t<time>.pickle``), so any stretch of a run can be replayed from the
snapshot before it (`pyrevolve.online.replay`).

``arena.json`` names the run a folder holds (its settings, seed and run number): a second
run with other settings is refused instead of mixing its records into the first's.
"""

from __future__ import annotations

import json
import os
import pickle
import shutil
from pathlib import Path
from typing import Any

from ..experiment.safe_io import atomic_path

__all__ = [
    "FORMAT",
    "HISTORY",
    "IDENTITY",
    "SNAPSHOT",
    "history",
    "history_path",
    "load_snapshot",
    "load_snapshot_file",
    "read_identity",
    "save_snapshot",
    "write_identity",
]

SNAPSHOT = "snapshot.pickle"
HISTORY = "history"  # every snapshot, by its simulated time: replays start from one
IDENTITY = "arena.json"
FORMAT = 1


def save_snapshot(folder: Path, state: dict[str, Any]) -> None:
    """Write ``state`` as the folder's snapshot, replacing the previous one in one rename,
    and keep it in ``history/`` under its simulated time (a hard link: no second copy)."""
    path = folder / SNAPSHOT
    with atomic_path(path) as partial, open(partial, "wb") as handle:
        pickle.dump({"format": FORMAT, **state}, handle, protocol=pickle.HIGHEST_PROTOCOL)
        handle.flush()
        os.fsync(handle.fileno())
    _sync_folder(folder)
    history = folder / HISTORY
    history.mkdir(exist_ok=True)
    kept = history_path(folder, float(state["time"]))
    with atomic_path(kept) as partial:
        try:
            os.link(path, partial)
        except OSError:  # a file system without hard links: a copy
            shutil.copyfile(path, partial)


def history_path(folder: Path, time: float) -> Path:
    """Where the snapshot taken at simulated ``time`` is kept."""
    return folder / HISTORY / f"t{time:012.3f}.pickle"


def history(folder: Path) -> list[tuple[float, Path]]:
    """The kept snapshots, (simulated time, file), oldest first."""
    kept = []
    for path in (folder / HISTORY).glob("t*.pickle"):
        try:
            kept.append((float(path.stem[1:]), path))
        except ValueError:
            continue
    return sorted(kept)


def load_snapshot_file(path: Path) -> dict[str, Any]:
    """One snapshot file (the folder's or a kept one)."""
    try:
        with open(path, "rb") as handle:
            state = pickle.load(handle)
    except (pickle.UnpicklingError, EOFError, AttributeError, ImportError) as exc:
        raise ValueError(f"{path}: not a readable arena snapshot ({exc})") from None
    if not isinstance(state, dict) or state.get("format") != FORMAT:
        raise ValueError(f"{path}: not an arena snapshot of this pyrevolve (format {FORMAT})")
    return state


def load_snapshot(folder: Path) -> dict[str, Any] | None:
    """The folder's snapshot, or None when there is none yet."""
    path = folder / SNAPSHOT
    if not path.exists():
        return None
    return load_snapshot_file(path)


def read_identity(folder: Path) -> dict[str, Any] | None:
    path = folder / IDENTITY
    if not path.exists():
        return None
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError) as exc:
        raise ValueError(f"{path}: unreadable ({exc})") from None


def write_identity(folder: Path, identity: dict[str, Any]) -> None:
    with atomic_path(folder / IDENTITY) as partial:
        partial.write_text(json.dumps(identity, indent=2, sort_keys=True) + "\n")
    _sync_folder(folder)


def _sync_folder(folder: Path) -> None:
    """Make the rename itself survive a power cut (POSIX: fsync the directory)."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)
