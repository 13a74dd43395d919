"""What the dashboard shows, read from the experiment's database and cached until it changes.

Everything comes through `pyrevolve.experiment.reader.ExperimentReader` (read-only, one short
transaction per read), and is recomputed only when the reader's ``version()`` changes, so
polling browsers cost the running experiment one tiny query each. An online run's views are
`pyrevolve.dashboard.online.OnlineData`'s (``DashboardData.online``).
"""

from __future__ import annotations

import json
import threading
from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..experiment import aggregates
from ..experiment.aggregates import IndividualSummary
from ..experiment.plots import MEASURE_LABELS, fitness_figure, measures_figure, svg_bytes
from ..experiment.reader import ExperimentReader, GenerationStats
from ..experiment.storage import StoredIndividual
from .online import OnlineData, _thin
from .rows import number, table_row

__all__ = ["BOXES", "DEFAULT_MEASURES", "TERRAIN_POINTS", "DashboardData"]

DEFAULT_MEASURES = ("absolute_size", "limbs", "symmetry", "joints", "branching", "coverage")
BOXES = 20  # generations in the measures' box plots at most (each a box per measure)
TERRAIN_POINTS = 128  # the terrain's heights served at most this many points a side
_PICTURES_KEPT = 512  # body/brain PNGs kept in memory (about 30 kB each)


@dataclass(frozen=True)
class _Snapshot:
    version: str
    plots: str  # what the plots are drawn from (they change only when a generation is stored)
    summary: dict[str, Any]
    summary_json: bytes  # encoded once: polling browsers get it every 2 s
    generations: list[GenerationStats]  # oldest first
    environments: list[str]  # a run with environments: their names, in order


class DashboardData:
    """The dashboard's view of one experiment (thread-safe: the server reads from a pool).

    A snapshot holds the summary only (counts, statuses and the best computed in the database,
    and the generations); the table is read a page at a time in the order asked for, the
    plots from per-generation aggregates, an individual's page with its own queries
    (`pyrevolve.experiment.aggregates`), so a large experiment costs what a small one does."""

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
        self._drawing: dict[tuple[str, ...], threading.Lock] = {}  # a figure's, while drawn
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
        environments = reader.environments  # a run with environments: a fitness in each
        overview = reader.query(aggregates.overview)
        population = reader.config.get("population", {})
        best = overview.best
        summary = {
            "name": reader.name,
            "status": reader.status(),
            "database": reader.url,
            "seed": reader.seed,
            "version": version,
            "planned_generations": population.get("generations"),
            "population_size": population.get("size"),
            "individuals": overview.individuals,
            "statuses": overview.statuses,
            "best": None if best is None else {"id": best[0], "fitness": number(best[1])},
            "generations": [
                {
                    "number": g.number,
                    "best": number(g.best),
                    "mean": number(g.mean),
                    "worst": number(g.worst),
                    "evaluations": g.evaluations,
                    "seconds": number(g.seconds),
                    "members": list(g.members),
                }
                for g in generations
            ],
            "measures": {name: MEASURE_LABELS[name] for name in MEASURE_LABELS},
            "default_measures": list(DEFAULT_MEASURES),
            "environments": environments,
            "front": reader.config.get("front"),
            "table_keys": [*aggregates.TABLE_KEYS, *(f"env:{e}" for e in environments)],
            "algorithm": population.get("algorithm", "steady_state"),
            "selection": population.get("selection", "fitness"),
        }
        plots = f"{len(generations)}-{hash(tuple(generations)):x}"
        encoded = json.dumps(summary, allow_nan=False).encode()
        return _Snapshot(version, plots, summary, encoded, generations, environments)

    # --- what the pages ask for ------------------------------------------------------------
    def summary(self) -> dict[str, Any]:
        if self.online is not None:
            return self.online.summary()
        return self.snapshot().summary

    def summary_json(self) -> bytes:
        """`summary` as JSON (an object)."""
        if self.online is not None:
            return json.dumps(self.online.summary(), allow_nan=False).encode()
        return self.snapshot().summary_json

    def rows(self, limit: int | None = None) -> list[dict[str, Any]]:
        """The table's rows, by id: every individual, or the ``limit`` best (an online run:
        and every living robot; by default its `online.TABLE_ROWS` best)."""
        if self.online is not None:
            return self.online.rows(limit) if limit is not None else self.online.rows()
        summaries = self.reader.individual_table(limit)
        environments = self.reader.environments
        fitnesses = self.reader.environment_fitnesses() if environments else {}
        return [table_row(i, fitnesses.get(i.id)) for i in summaries]

    def page(
        self, key: str, descending: bool, offset: int, limit: int, survivors: bool
    ) -> dict[str, Any]:
        """Rows ``offset`` to ``offset + limit`` of the table ordered by ``key`` (see
        `aggregates.TABLE_KEYS`; missing values last, ties by id), of every individual or
        (``survivors``) of the last generation's survivors, with the total."""
        snapshot = self.snapshot()
        only = None
        if survivors:
            only = list(snapshot.generations[-1].members) if snapshot.generations else []
        page = self.reader.query(
            aggregates.table_page,
            key=key,
            descending=descending,
            offset=offset,
            limit=limit,
            only=only,
            environments=snapshot.environments,
        )
        environments = page.environments if snapshot.environments else None
        rows = [
            table_row(r, None if environments is None else environments.get(r.id, {}))
            for r in page.rows
        ]
        return {"total": page.total, "offset": page.offset, "rows": rows}

    def individual(self, individual_id: int) -> dict[str, Any] | None:
        """One individual with its measures, robot YAML and ancestry (back to generation 0;
        an online robot's back to the first robots, with its life)."""
        if self.online is not None:
            return self._online_individual(self.online, individual_id)
        individual = self.reader.individual(individual_id)
        if individual is None:
            return None
        survived = self.reader.query(aggregates.survived, individual_id, individual.generation)
        children = self.reader.query(aggregates.children_of, individual_id, survived)
        page = self._page(individual, survived, children)
        environments = self.reader.environments
        if environments:
            fitnesses = self.reader.query(
                aggregates.environment_fitnesses, [individual_id], environments
            )
            if individual_id in fitnesses:
                page["environments"] = {e: number(f) for e, f in fitnesses[individual_id].items()}
        return page

    def _page(
        self, individual: StoredIndividual, survived: list[int], children: list[int]
    ) -> dict[str, Any]:
        """An individual's page: its row, measures, robot YAML and ancestry."""
        ancestry = self.reader.query(aggregates.lineage, individual.id)
        return {
            **table_row(IndividualSummary.of(individual)),
            "message": individual.message,
            "morphology": individual.morphology,
            "behaviour": {
                k: number(v) if isinstance(v, int | float) else v
                for k, v in individual.behaviour.items()
            },
            "phenotype": individual.phenotype,
            "survived": survived,
            "children": children,
            "ancestry": [
                table_row(a) for a in sorted(ancestry, key=lambda a: (-a.generation, a.id))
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
            (snapshot.plots, "fitness"),
            lambda: fitness_figure(self.reader.name, snapshot.generations),
        )

    def environments_svg(self) -> bytes:
        """A run with environments: each environment's best and mean fitness of the survivors
        over the generations (an empty plot for a one-world run)."""
        from ..experiment.plots import environments_figure

        snapshot = self.snapshot()

        def draw() -> Any:
            environments = snapshot.environments
            numbers, series = self.reader.query(aggregates.environment_series, environments)
            return environments_figure(self.reader.name, numbers, environments, series)

        return self._figure((snapshot.plots, "environments"), draw)

    def measures_svg(self, measures: Sequence[str]) -> bytes:
        """Box plots of ``measures`` (known names only) over the survivors of each generation
        (of `BOXES` generations evenly spread, the first and last among them, in a longer
        run)."""
        chosen = [m for m in measures if m in MEASURE_LABELS] or list(DEFAULT_MEASURES)
        snapshot = self.snapshot()

        def draw() -> Any:
            numbers = _thin([g.number for g in snapshot.generations], lambda _: 0, BOXES)
            per_generation = self.reader.query(aggregates.survivors_morphology, numbers)
            return measures_figure(per_generation, chosen)

        return self._figure((snapshot.plots, "measures", *chosen), draw)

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
                    {"column": c, "row": r, "id": i, "fitness": number(f)}
                    for c, r, i, f in projection.cells
                ],
                "elites": stats.elites,
                "total_cells": stats.cells,
                "qd_score": number(stats.qd_score),
                "coverage": number(stats.coverage),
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
        """A figure drawn once per state of the generations (``key[0]``); older ones' are
        dropped. A request for a figure being drawn waits for that drawing."""
        with self._lock:
            cached = self._figures.get(key)
            drawing = self._drawing.setdefault(key, threading.Lock())
        if cached is not None:
            return cached
        with drawing:
            with self._lock:
                cached = self._figures.get(key)
            if cached is None:
                cached = svg_bytes(draw())
                with self._lock:
                    for old in [k for k in self._figures if k[0] != key[0]]:
                        del self._figures[old]
                    self._figures[key] = cached
                    for old in [k for k in self._drawing if k[0] != key[0]]:
                        del self._drawing[old]
        return cached

    def warm(self) -> None:
        """Read the summary and draw the first page's plots (the default measures), so that
        the first browser gets them at once (the server does this as it starts)."""
        if self.online is not None:
            self.online.summary()
            return
        self.summary_json()
        self.fitness_svg()
        self.measures_svg(DEFAULT_MEASURES)
        if self.snapshot().environments:
            self.environments_svg()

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
