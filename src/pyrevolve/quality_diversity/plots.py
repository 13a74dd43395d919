"""The figures of a MAP-Elites run: the archive as a heatmap (each cell coloured by its elite's
fitness, empty cells blank) and the QD-score and coverage over the generations. Matplotlib's
object API on an Agg canvas, as `pyrevolve.experiment.plots` (pyribs' own heatmaps,
``ribs.visualize``, need seaborn, which the project does not install)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator

from ..experiment.plots import MEASURE_LABELS
from .archive import EliteArchive
from .records import QDGeneration

__all__ = ["archive_figure", "qd_figure"]


def _label(measure: str) -> str:
    return MEASURE_LABELS.get(measure, measure.replace("_", " "))


def archive_figure(name: str, archive: EliteArchive) -> Figure:
    """The archive over its first two measures (a 1-D archive: one row of cells)."""
    projection = archive.projection()
    columns = projection.edges[0]
    rows = projection.edges[1] if len(projection.edges) > 1 else (0.0, 1.0)
    fitness = np.full((len(rows) - 1, len(columns) - 1), np.nan)
    for column, row, _id, value in projection.cells:
        fitness[row, column] = value
    figure = Figure(figsize=(7, 5.6 if len(projection.measures) > 1 else 2.6), dpi=120)
    FigureCanvasAgg(figure)
    ax = figure.add_subplot()
    mesh = ax.pcolormesh(columns, rows, np.ma.masked_invalid(fitness), cmap="viridis")
    figure.colorbar(mesh, ax=ax, label="fitness of the cell's elite")
    if len(projection.edges) == 1:
        ax.set_yticks([])
    ax.set_xlabel(_label(projection.measures[0]))
    if len(projection.measures) > 1:
        ax.set_ylabel(_label(projection.measures[1]))
    stats = archive.stats()
    shown = "" if projection.exact else " (best over the other measures)"
    ax.set_title(
        f"{name}: archive{shown}, {stats.elites}/{stats.cells} cells, "
        f"QD-score {stats.qd_score:.4g}",
        fontsize=10,
    )
    figure.tight_layout()
    return figure


def qd_figure(name: str, generations: Sequence[QDGeneration]) -> Figure:
    """QD-score (left axis) and coverage (right axis) of the archive after each generation."""
    numbers = [g.number for g in generations]
    figure = Figure(figsize=(7, 4.2), dpi=120)
    FigureCanvasAgg(figure)
    ax = figure.add_subplot()
    ax.plot(numbers, [g.qd_score for g in generations], "o-", color="tab:blue")
    ax.set_xlabel("generation")
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_ylabel("QD-score", color="tab:blue")
    ax.grid(alpha=0.3)
    right = ax.twinx()
    right.plot(numbers, [100 * (g.coverage or 0.0) for g in generations], "s--", color="tab:orange")
    right.set_ylabel("coverage (% of cells)", color="tab:orange")
    right.set_ylim(bottom=0)
    ax.set_title(f"{name}: QD-score and coverage of the archive")
    figure.tight_layout()
    return figure
