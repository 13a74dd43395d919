"""What the dashboard shows of an online run (`pyrevolve.online`): its population over time,
births and deaths, fitness against births, and a top-down map of each run's arena at any
logged moment, every living robot with its recent trail.

Everything is read through `pyrevolve.experiment.reader.ExperimentReader` (read-only, one
short transaction per read) and kept until the database changes (the reader's ``version``
and ``online_version``). A long run stays cheap to watch: the logs are aggregated in the
database and only the rows written since the last poll are read (`ExperimentReader.
online_logs`); the map reads the rows of its stretch of logs only, as a range of row ids;
the individuals' table holds the best robots and the living ones, not every robot; and the
plots draw at most `_PLOTTED` points a run.
"""

from __future__ import annotations

import bisect
import threading
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

from ..experiment.plots import svg_bytes
from ..experiment.reader import (
    ExperimentReader,
    OnlineLife,
    OnlineLog,
    OnlineLogs,
)
from .rows import number, table_row

__all__ = ["DEFAULT_TRAIL", "MAX_TRAIL", "TABLE_ROWS", "OnlineData"]

DEFAULT_TRAIL = 60.0  # s of positions behind each robot on the map
MAX_TRAIL = 3600.0
TABLE_ROWS = 500  # the table's best robots (every living one is added)
_PLOTTED = 1000  # points a run in the plots (a plot is about 700 px wide)
_EPS = 1e-6
_T = TypeVar("_T")


def _thin(rows: Sequence[_T], run: Callable[[_T], int], most: int = _PLOTTED) -> list[_T]:
    """At most ``most`` rows of each run, evenly spread, its first and last kept."""
    by_run: dict[int, list[_T]] = {}
    for row in rows:
        by_run.setdefault(run(row), []).append(row)
    kept: list[_T] = []
    for mine in by_run.values():
        if len(mine) <= most:
            kept.extend(mine)
            continue
        step = (len(mine) - 1) / (most - 1)
        kept.extend(mine[round(i * step)] for i in range(most))
    return kept


@dataclass(frozen=True)
class _State:
    version: str
    lives: list[OnlineLife]
    logs: OnlineLogs
    summary: dict[str, Any]


class OnlineData:
    """The dashboard's view of an online experiment (thread-safe: the server reads from a
    pool). ``output_dir`` holds the runs' folders (``run_<r>/``, their kept snapshots)."""

    def __init__(self, reader: ExperimentReader, output_dir: Path | None) -> None:
        from ..errors import RevolveError
        from ..online.settings import OnlineSection

        self.reader = reader
        self.output_dir = None if output_dir is None else Path(output_dir)
        try:
            self.section = OnlineSection.from_dict(reader.config["online"])
        except (ValueError, TypeError) as exc:
            raise RevolveError(f"{reader.url}: the stored online settings: {exc}") from None
        self.settings = self.section.settings
        self._lock = threading.Lock()
        self._state: _State | None = None
        self._figures: dict[tuple[str, str], bytes] = {}

    @property
    def runs(self) -> range:
        """The experiment's runs (repetitions), started or not."""
        return range(self.section.repetitions)

    # --- the cached state ------------------------------------------------------------------
    def version(self) -> str:
        return ":".join(map(str, (*self.reader.version(), *self.reader.online_version())))

    def state(self) -> _State:
        """The state at the database's current version (read again only when it changed;
        the logs then only from the rows written since)."""
        version = self.version()
        with self._lock:
            previous = self._state
        if previous is not None and previous.version == version:
            return previous
        logs = self.reader.online_logs(previous.logs if previous is not None else None)
        lives = self.reader.online_lives()
        state = _State(version, lives, logs, self._summary(version, lives, logs))
        with self._lock:
            if self._state is None or self._state.version != version:
                self._state = state
            return self._state

    def snapshot_times(self, run: int) -> list[float]:
        """The simulated times of run ``run``'s kept snapshots (a 3D replay starts from one)."""
        from ..online.snapshots import history

        if self.output_dir is None:
            return []
        return [t for t, _ in history(self.output_dir / f"run_{run}")]

    def _summary(self, version: str, lives: list[OnlineLife], logs: OnlineLogs) -> dict[str, Any]:
        reader = self.reader
        s = self.settings
        scored = [life for life in lives if life.fitness is not None]
        best = max(scored, key=lambda life: (life.fitness, -life.individual_id), default=None)
        deaths = sum(life.death_time is not None for life in lives)
        runs = []
        for run in self.runs:
            mine = [life for life in lives if life.run == run]
            mine_scored = [life for life in mine if life.fitness is not None]
            top = max(
                mine_scored, key=lambda life: (life.fitness, -life.individual_id), default=None
            )
            dead = sum(life.death_time is not None for life in mine)
            run_logs = logs.of_run(run)
            kept = self.snapshot_times(run)
            runs.append(
                {
                    "run": run,
                    "births": len(mine),
                    "deaths": dead,
                    "living": len(mine) - dead,
                    "best": None
                    if top is None
                    else {"id": top.individual_id, "fitness": number(top.fitness)},
                    "logs": len(run_logs),
                    "first_log": run_logs[0].time if run_logs else None,
                    "last_log": run_logs[-1].time if run_logs else None,
                    # a 3D replay starts from a kept snapshot: from the first on
                    "snapshots": {
                        "count": len(kept),
                        "first": kept[0] if kept else None,
                        "last": kept[-1] if kept else None,
                    },
                }
            )
        return {
            "name": reader.name,
            "status": reader.status(),
            "database": reader.url,
            "seed": reader.seed,
            "version": version,
            "planned_generations": None,
            "population_size": s.population_size,
            "individuals": len(lives),
            "statuses": {"alive": len(lives) - deaths, "dead": deaths},
            "best": None
            if best is None
            else {"id": best.individual_id, "fitness": number(best.fitness)},
            "generations": [],
            "online": {
                "scheme": self.section.scheme,
                "repetitions": self.section.repetitions,
                "births": len(lives),
                "deaths": deaths,
                "living": len(lives) - deaths,
                "birth_limit": getattr(s, "birth_limit", None),
                "population_size": s.population_size,
                "log_interval": s.log_interval,
                "snapshot_interval": s.snapshot_interval,
                "birth_clinic_diameter": s.birth_clinic_diameter,
                "trail": DEFAULT_TRAIL,
                "table_rows": TABLE_ROWS,
                "runs": runs,
            },
        }

    # --- what the pages ask for ------------------------------------------------------------
    def summary(self) -> dict[str, Any]:
        return self.state().summary

    def rows(self, limit: int | None = TABLE_ROWS) -> list[dict[str, Any]]:
        """The table: the ``limit`` best robots and every living one (None: every robot)."""
        return [table_row(i) for i in self.reader.individual_table(limit, keep_status="alive")]

    def life(self, individual_id: int) -> OnlineLife | None:
        return next((x for x in self.state().lives if x.individual_id == individual_id), None)

    def children(self, individual_id: int) -> list[int]:
        return sorted(x.individual_id for x in self.state().lives if individual_id in x.parents)

    def map(
        self, run: int, time: float | None = None, trail: float = DEFAULT_TRAIL
    ) -> dict[str, Any]:
        """Run ``run``'s arena at the last log at or before ``time`` (the first log if it is
        earlier; None: the latest log): each living robot's position, fitness and age then,
        and its positions at the logs of the ``trail`` seconds before (oldest first)."""
        logs = self.state().logs.of_run(run)
        shown: OnlineLog | None = None
        if logs:
            if time is None:
                shown = logs[-1]
            else:
                at = bisect.bisect_right([log.time for log in logs], time + _EPS)
                shown = logs[max(at - 1, 0)]
        robots: list[dict[str, Any]] = []
        if shown is not None:
            stretch = [log for log in logs if shown.time - trail - _EPS <= log.time <= shown.time]
            ids = (min(log.first_id for log in stretch), max(log.last_id for log in stretch))
            samples = self.reader.online_samples(run, stretch[0].time, shown.time, ids=ids)
            trails: dict[int, list[list[float]]] = {}
            for sample in samples:
                trails.setdefault(sample.individual_id, []).append([sample.x, sample.y])
            for sample in samples:
                if sample.time == shown.time:
                    robots.append(
                        {
                            "id": sample.individual_id,
                            "x": sample.x,
                            "y": sample.y,
                            "fitness": number(sample.fitness),
                            "age": sample.age,
                            "trail": trails[sample.individual_id],
                        }
                    )
            robots.sort(key=lambda robot: robot["id"])
        return {
            "run": run,
            "time": None if shown is None else shown.time,
            "births": None if shown is None else shown.births,
            "latest": shown is not None and shown is logs[-1],
            "first_log": logs[0].time if logs else None,
            "last_log": logs[-1].time if logs else None,
            "logs": len(logs),
            "trail": trail,
            "clinic_diameter": self.settings.birth_clinic_diameter,
            "robots": robots,
        }

    def fitness_births_svg(self) -> bytes:
        from ..online.plots import fitness_births_figure

        state = self.state()

        def draw() -> Any:
            logs = [
                (log.run, log.time, log.births, log.best, log.mean, log.robots)
                for log in _thin(state.logs.logs, lambda log: log.run)
            ]
            best_of_life = {life.individual_id: life.fitness for life in state.lives}
            return fitness_births_figure(self.reader.name, logs, state.lives, best_of_life)

        return self._figure(state.version, "fitness_births", draw)

    def population_svg(self) -> bytes:
        from ..online.plots import population_figure

        state = self.state()

        def draw() -> Any:
            rows = _thin(self.reader.online_summaries(), lambda row: row.run)
            return population_figure(self.reader.name, rows)

        return self._figure(state.version, "population", draw)

    def _figure(self, version: str, name: str, draw: Callable[[], Any]) -> bytes:
        """A figure drawn once per database version; older versions' are dropped."""
        with self._lock:
            cached = self._figures.get((version, name))
        if cached is None:
            cached = svg_bytes(draw())
            with self._lock:
                for old in [k for k in self._figures if k[0] != version]:
                    del self._figures[old]
                self._figures[(version, name)] = cached
        return cached
