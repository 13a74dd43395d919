"""What the dashboard shows, read from the experiment's database and cached until it changes.

Everything comes through `pyrevolve.experiment.reader.ExperimentReader` (read-only, one short
transaction per read), and is recomputed only when the reader's ``version()`` changes, so
polling browsers cost the running experiment one tiny query each. An online run's views are
`pyrevolve.dashboard.online.OnlineData`'s (``DashboardData.online``).
"""

from __future__ import annotations

import math
import threading
from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..experiment.plots import MEASURE_LABELS, fitness_figure, measures_figure, svg_bytes
from ..experiment.reader import ExperimentReader
from ..experiment.storage import StoredIndividual
from .online import OnlineData

__all__ = ["DEFAULT_MEASURES", "TERRAIN_POINTS", "DashboardData"]

DEFAULT_MEASURES = ("absolute_size", "limbs", "symmetry", "joints", "branching", "coverage")
TERRAIN_POINTS = 128  # the terrain's heights served at most this many points a side
_PICTURES_KEPT = 512  # body/brain PNGs kept in memory (about 30 kB each)


def _number(value: Any) -> float | None:
    """JSON-safe number (NaN and infinities become null)."""
    if value is None:
        return None
    value = float(value)
    return value if math.isfinite(value) else None


@dataclass(frozen=True)
class _Snapshot:
    version: str
    summary: dict[str, Any]
    rows: list[dict[str, Any]]
    individuals: dict[int, StoredIndividual]
    members: dict[int, list[int]]
    generations: list[Any]  # the reader's GenerationStats, oldest first
    environments: list[str]  # a run with environments: their names, in order
    fitnesses: dict[int, dict[str, float | None]]  # and each individual's fitness in each


class DashboardData:
    """The dashboard's view of one experiment (thread-safe: the server reads from a pool)."""

    def __init__(
        self, reader: ExperimentReader, scratch: Path, output_dir: Path | None = None
    ) -> None:
        """``output_dir``: the experiment's folder (an online run's snapshots are there)."""
        self.reader = reader
        self.online: OnlineData | None = OnlineData(reader, output_dir) if reader.online else None
        self._scratch = Path(scratch)  # where pictures are drawn before they are read back
        self._lock = threading.Lock()
        self._snapshot: _Snapshot | None = None
        self._figures: dict[tuple[str, ...], bytes] = {}
        self._archives: dict[tuple[str, ...], dict[str, Any] | None] = {}
        self._pictures: OrderedDict[tuple[str, int], bytes] = OrderedDict()
        self._terrain: dict[str, Any] | None = None

    # --- the cached state ------------------------------------------------------------------
    def snapshot(self) -> _Snapshot:
        """The state at the database's current version (read again only when it changed)."""
        version = ":".join(map(str, self.reader.version()))
        with self._lock:
            if self._snapshot is not None and self._snapshot.version == version:
                return self._snapshot
        snapshot = self._read(version)
        with self._lock:
            if self._snapshot is None or self._snapshot.version != version:
                self._snapshot = snapshot
            return self._snapshot

    def _read(self, version: str) -> _Snapshot:
        reader = self.reader
        generations = reader.generations()
        individuals = {i.id: i for i in reader.individuals()}
        environments = reader.environments  # a run with environments: a fitness in each
        fitnesses = reader.environment_fitnesses() if environments else {}
        population = reader.config.get("population", {})
        counts: dict[str, int] = {}
        for individual in individuals.values():
            counts[individual.status] = counts.get(individual.status, 0) + 1
        evaluated = [i for i in individuals.values() if i.fitness is not None]
        best = max(evaluated, key=lambda i: (i.fitness, -i.id)) if evaluated else None
        summary = {
            "name": reader.name,
            "status": reader.status(),
            "database": reader.url,
            "seed": reader.seed,
            "version": version,
            "planned_generations": population.get("generations"),
            "population_size": population.get("size"),
            "individuals": len(individuals),
            "statuses": counts,
            "best": None if best is None else {"id": best.id, "fitness": _number(best.fitness)},
            "generations": [
                {
                    "number": g.number,
                    "best": _number(g.best),
                    "mean": _number(g.mean),
                    "worst": _number(g.worst),
                    "evaluations": g.evaluations,
                    "seconds": _number(g.seconds),
                    "members": list(g.members),
                }
                for g in generations
            ],
            "measures": {name: MEASURE_LABELS[name] for name in MEASURE_LABELS},
            "default_measures": list(DEFAULT_MEASURES),
            "environments": environments,
            "front": reader.config.get("front"),
            "algorithm": population.get("algorithm", "steady_state"),
            "selection": population.get("selection", "fitness"),
        }
        rows = [self._row(i, fitnesses.get(i.id)) for i in individuals.values()]
        members = {g.number: list(g.members) for g in generations}
        return _Snapshot(
            version, summary, rows, individuals, members, generations, environments, fitnesses
        )

    @staticmethod
    def _row(
        individual: StoredIndividual, environments: dict[str, float | None] | None = None
    ) -> dict[str, Any]:
        """A table row; a run with environments adds ``environments``: the fitness in each
        (the row's ``fitness`` is then the consolidated one)."""
        morphology = individual.morphology
        extra = {} if environments is None else {
            "environments": {e: _number(f) for e, f in environments.items()}
        }  # fmt: skip
        return {
            **extra,
            "id": individual.id,
            "generation": individual.generation,
            "fitness": _number(individual.fitness),
            "status": individual.status,
            "size": morphology.get("absolute_size"),
            "hinges": morphology.get("hinge_count"),
            "parents": list(individual.parents),
            "seconds": _number(individual.seconds),
        }

    # --- what the pages ask for ------------------------------------------------------------
    def summary(self) -> dict[str, Any]:
        if self.online is not None:
            return self.online.summary()
        return self.snapshot().summary

    def rows(self, limit: int | None = None) -> list[dict[str, Any]]:
        """The table's rows: every individual, or the ``limit`` best (an online run: and
        every living robot; by default its `online.TABLE_ROWS` best)."""
        if self.online is not None:
            return self.online.rows(limit) if limit is not None else self.online.rows()
        rows = self.snapshot().rows
        if limit is None:
            return rows
        scored = sorted(
            (r for r in rows if r["fitness"] is not None), key=lambda r: (-r["fitness"], r["id"])
        )
        return sorted(scored[:limit], key=lambda r: r["id"])

    def individual(self, individual_id: int) -> dict[str, Any] | None:
        """One individual with its measures, robot YAML and ancestry (back to generation 0;
        an online robot's back to the first robots, with its life)."""
        if self.online is not None:
            return self._online_individual(self.online, individual_id)
        snapshot = self.snapshot()
        individual = snapshot.individuals.get(individual_id)
        if individual is None:
            return None
        survived = [n for n, ids in sorted(snapshot.members.items()) if individual_id in ids]
        children = sorted(i.id for i in snapshot.individuals.values() if individual_id in i.parents)
        page = self._page(individual, survived, children)
        if individual_id in snapshot.fitnesses:
            page["environments"] = {
                e: _number(f) for e, f in snapshot.fitnesses[individual_id].items()
            }
        return page

    def _page(
        self, individual: StoredIndividual, survived: list[int], children: list[int]
    ) -> dict[str, Any]:
        """An individual's page: its row, measures, robot YAML and ancestry."""
        ancestry = self.reader.ancestry(individual.id)
        return {
            **self._row(individual),
            "message": individual.message,
            "morphology": individual.morphology,
            "behaviour": {
                k: _number(v) if isinstance(v, int | float) else v
                for k, v in individual.behaviour.items()
            },
            "phenotype": individual.phenotype,
            "survived": survived,
            "children": children,
            "ancestry": [
                self._row(a) for a in sorted(ancestry.values(), key=lambda a: (-a.generation, a.id))
            ],
        }

    def _online_individual(self, online: OnlineData, individual_id: int) -> dict[str, Any] | None:
        individual = self.reader.individual(individual_id)
        if individual is None:
            return None
        life = online.life(individual_id)
        return {
            **self._page(individual, [], online.children(individual_id)),
            "life": None
            if life is None
            else {
                "run": life.run,
                "robot": life.robot_id,
                "birth": life.birth,
                "born": life.birth_time,
                "died": life.death_time,
                "cause": life.cause,
            },
        }

    def fitness_svg(self) -> bytes:
        snapshot = self.snapshot()
        return self._figure(
            (snapshot.version, "fitness"),
            lambda: fitness_figure(self.reader.name, snapshot.generations),
        )

    def environments_svg(self) -> bytes:
        """A run with environments: each environment's best and mean fitness of the survivors
        over the generations (an empty plot for a one-world run)."""
        from ..experiment.plots import environments_figure

        snapshot = self.snapshot()
        return self._figure(
            (snapshot.version, "environments"),
            lambda: environments_figure(
                self.reader.name, snapshot.generations, snapshot.environments, snapshot.fitnesses
            ),
        )

    def measures_svg(self, measures: Sequence[str]) -> bytes:
        """Box plots of ``measures`` (known names only) over each generation's survivors."""
        chosen = [m for m in measures if m in MEASURE_LABELS] or list(DEFAULT_MEASURES)
        snapshot = self.snapshot()

        def draw() -> Any:
            per_generation = {
                number: [
                    snapshot.individuals[i].morphology for i in ids if i in snapshot.individuals
                ]
                for number, ids in snapshot.members.items()
            }
            return measures_figure(per_generation, chosen)

        return self._figure((snapshot.version, "measures", *chosen), draw)

    def archive(self) -> dict[str, Any] | None:
        """A MAP-Elites run's archive for the page's heatmap: its first two measures, the cell
        edges, each shown cell's elite (column, row, id, fitness) and the statistics of every
        generation; None for other runs."""
        snapshot = self.snapshot()
        key = (snapshot.version, "archive")
        with self._lock:
            if key in self._archives:
                return self._archives[key]
        archive = self.reader.archive()
        view = None
        if archive is not None:
            projection = archive.projection()
            stats = archive.stats()
            view = {
                "measures": list(projection.measures),
                "labels": [MEASURE_LABELS.get(m, m) for m in projection.measures],
                "edges": [list(e) for e in projection.edges],
                "exact": projection.exact,
                "cells": [
                    {"column": c, "row": r, "id": i, "fitness": _number(f)}
                    for c, r, i, f in projection.cells
                ],
                "elites": stats.elites,
                "total_cells": stats.cells,
                "qd_score": _number(stats.qd_score),
                "coverage": _number(stats.coverage),
            }
        with self._lock:
            self._archives = {key: view}
        return view

    def qd_svg(self) -> bytes:
        """A MAP-Elites run's QD-score and coverage over the generations."""
        from ..quality_diversity.plots import qd_figure

        snapshot = self.snapshot()
        return self._figure(
            (snapshot.version, "qd"),
            lambda: qd_figure(self.reader.name, self.reader.qd_generations()),
        )

    def _figure(self, key: tuple[str, ...], draw: Any) -> bytes:
        """A figure drawn once per database version (``key[0]``); older versions' are dropped."""
        with self._lock:
            cached = self._figures.get(key)
        if cached is None:
            cached = svg_bytes(draw())
            with self._lock:
                for old in [k for k in self._figures if k[0] != key[0]]:
                    del self._figures[old]
                self._figures[key] = cached
        return cached

    def terrain(self) -> dict[str, Any]:
        """The ground the experiment's robots were evaluated on, for ``/api/terrain``:
        ``terrain`` (its stored spec; null for the world's own ground), ``label`` and
        ``world``; for a terrain also its ``size`` (m), lowest and highest point (``low``,
        ``high``, m) and every k-th grid point's ``x``, ``y`` and ``heights`` (m, ``[i][j]``
        at (x[i], y[j])), at most `TERRAIN_POINTS` a side. Its heights are regenerated from
        the spec once (the terrain cache), then kept: the configuration never changes."""
        with self._lock:
            if self._terrain is not None:
                return self._terrain
        from dataclasses import asdict

        from ..experiment.replay import ground_label, simulation_settings
        from ..simulation.terrains import cached_heightfield

        settings = simulation_settings(self.reader.config)
        spec = settings.terrain
        answer: dict[str, Any] = {
            "terrain": None if spec is None else asdict(spec),
            "label": ground_label(settings),
            "world": settings.world,
        }
        field = cached_heightfield(spec)
        if field is not None:
            xs, ys, heights = field.sampled(TERRAIN_POINTS)
            answer.update(
                size=list(field.size[:2]),
                low=float(field.heights.min()),
                high=float(field.heights.max()),
                x=np.round(xs, 6).tolist(),
                y=np.round(ys, 6).tolist(),
                heights=np.round(heights, 6).tolist(),
            )
        with self._lock:
            self._terrain = answer
        return answer

    def trajectory_svg(self, individual_id: int, rows: np.ndarray) -> bytes:
        """The plot of individual ``individual_id``'s path (``rows``, from
        `pyrevolve.dashboard.replay.ReplayManager.trajectory`) over the experiment's
        terrain: the report's trajectory figure, for one robot."""
        from ..experiment.replay import simulation_settings, trajectory_plot

        settings = simulation_settings(self.reader.config)
        individual = self.reader.individual(individual_id)
        fitness = None if individual is None else individual.fitness
        label = f"#{individual_id}" + ("" if fitness is None else f" (fitness {fitness:.4g})")
        window = settings.grace_time + settings.evaluation_time
        title = f"individual {individual_id}: its path over {window:g} s"
        return svg_bytes(trajectory_plot(title, [(label, rows)], settings))

    def picture(self, kind: str, individual_id: int) -> bytes | None:
        """The PNG of an individual's ``body`` or ``brain`` (None: no such individual)."""
        key = (kind, individual_id)
        with self._lock:
            if key in self._pictures:
                self._pictures.move_to_end(key)
                return self._pictures[key]
        individual = None if self.online else self.snapshot().individuals.get(individual_id)
        if individual is None:
            individual = self.reader.individual(individual_id)
        if individual is None:
            return None
        from ..revolve_bot import RevolveBot

        robot = RevolveBot()
        robot.load_yaml(individual.phenotype)
        path = self._scratch / f"{kind}-{individual_id}-{threading.get_ident()}.png"
        (robot.render_body if kind == "body" else robot.render_brain)(path)
        picture = path.read_bytes()
        path.unlink()
        with self._lock:
            self._pictures[key] = picture
            while len(self._pictures) > _PICTURES_KEPT:
                self._pictures.popitem(last=False)
        return picture
