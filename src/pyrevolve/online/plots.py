"""Figures of an online run, for the report (PNG) and the dashboard (SVG): fitness against
births, the way Revolve's thesis plotted it ("# of born individuals" on the x-axis), and the
population's size, births and deaths over simulated time. Matplotlib's object API on an Agg
canvas, as `pyrevolve.experiment.plots`."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from .store import LogColumns, SummaryColumns

__all__ = [
    "BINS",
    "LogColumns",
    "SummaryColumns",
    "envelope",
    "fitness_births_figure",
    "population_figure",
]

_VECTOR_DOTS = 500  # more robots' dots than this are drawn as an image in an SVG
BINS = 1500  # a line of more than 4 × BINS points is drawn from its envelope (`envelope`)


def envelope(x: Sequence[float], y: Sequence[float], bins: int = BINS) -> tuple[Any, Any]:
    """The points of a line that a figure draws: all of them up to ``4 · bins``; beyond, in
    each of ``bins`` equal runs of points, the first, the last, the lowest and the highest,
    in order. A figure is about 900 pixels wide, so the line looks the same, every peak and
    dip kept, while matplotlib holds a fixed number of points however long the run was."""
    n = len(y)
    if n <= 4 * bins:
        return x, y
    xs, ys = np.asarray(x), np.asarray(y, dtype=float)
    edges = np.linspace(0, n, bins + 1).astype(int)
    keep = np.empty(4 * bins, dtype=np.int64)
    for k in range(bins):
        first, end = int(edges[k]), int(edges[k + 1])
        part = ys[first:end]
        keep[4 * k : 4 * k + 4] = (
            first, first + int(np.argmin(part)), first + int(np.argmax(part)), end - 1
        )  # fmt: skip
    keep = np.unique(keep)  # sorted: the line's order
    return xs[keep], ys[keep]


def _by_run(rows: Sequence[Any], run: Any) -> dict[int, list[Any]]:
    grouped: dict[int, list[Any]] = {}
    for row in rows:
        grouped.setdefault(run(row), []).append(row)
    return grouped


def _log_columns(logs: Sequence[tuple[int, float, int, float, float, int]]) -> dict[int, Any]:
    return {
        run: LogColumns([r[2] for r in rows], [r[3] for r in rows], [r[4] for r in rows])
        for run, rows in _by_run(logs, lambda r: r[0]).items()
    }


def _summary_columns(summaries: Sequence[Any]) -> dict[int, Any]:
    return {
        run: SummaryColumns(
            [r.time for r in rows],
            [r.robots for r in rows],
            [r.births for r in rows],
            [r.deaths for r in rows],
        )
        for run, rows in _by_run(summaries, lambda r: r.run).items()
    }


def fitness_births_figure(
    name: str,
    logs: Sequence[tuple[int, float, int, float, float, int]] | Mapping[int, LogColumns],
    lives: Sequence[Any] = (),
    best_of_life: dict[int, float | None] | None = None,
    *,
    dots: tuple[Sequence[int], Sequence[float]] | None = None,
) -> Figure:
    """Per run: the best and mean fitness of the living robots at each log against the births
    so far (``logs``: rows of `pyrevolve.online.store.fitness_by_log`, or columns per run, as
    `pyrevolve.online.store.log_columns` reads them), and every robot's best fitness at its
    birth number (dots): from ``lives`` and
    ``best_of_life`` (by individual id), or given as ``dots``, the births and the fitnesses
    (`pyrevolve.online.store.best_dots`)."""
    figure = Figure(figsize=(7.5, 4.4), dpi=120)
    FigureCanvasAgg(figure)
    ax = figure.add_subplot()
    colours = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown"]
    by_run = logs if isinstance(logs, Mapping) else _log_columns(logs)
    for run, series in sorted(by_run.items()):
        colour = colours[run % len(colours)]
        best, mean = envelope(series.births, series.best), envelope(series.births, series.mean)
        ax.plot(*best, "-", color=colour, label=f"run {run}: best living")
        ax.plot(*mean, ":", color=colour, label=f"run {run}: mean living")
    if dots is None:
        known = best_of_life or {}
        pairs = [
            (life.birth, known[life.individual_id])
            for life in lives
            if known.get(life.individual_id) is not None
        ]
        dots = ([b for b, _ in pairs], [f for _, f in pairs])
    count = len(dots[0])
    if count:
        # thousands of dots would make the dashboard's SVG megabytes: then they are one image
        ax.scatter(
            dots[0], dots[1], s=6, color="tab:gray", alpha=0.5,
            label="each robot's best", zorder=0, rasterized=count > _VECTOR_DOTS,
        )  # fmt: skip
    ax.set_xlabel("births")
    ax.set_ylabel("fitness (online_old_revolve)")
    ax.set_title(f"{name}: fitness against births")
    ax.grid(alpha=0.3)
    if by_run or count:
        ax.legend(fontsize=8)
    figure.tight_layout()
    return figure


def population_figure(name: str, summaries: Sequence[Any] | Mapping[int, SummaryColumns]) -> Figure:
    """Per run, over simulated time: living robots (top), and births and deaths so far
    (``summaries``: rows with run, time, robots, births and deaths, or columns per run, as
    `pyrevolve.online.store.summary_columns` reads them)."""
    figure = Figure(figsize=(7.5, 5.2), dpi=120)
    FigureCanvasAgg(figure)
    size, events = figure.subplots(2, 1, sharex=True)
    by_run = summaries if isinstance(summaries, Mapping) else _summary_columns(summaries)
    for run, series in sorted(by_run.items()):
        times = series.time
        robots = envelope(times, series.robots)
        size.plot(*robots, "-", drawstyle="steps-post", label=f"run {run}")
        births, deaths = envelope(times, series.births), envelope(times, series.deaths)
        line = events.plot(*births, "-", drawstyle="steps-post", label=f"run {run}: births")[0]
        events.plot(
            *deaths, "--", drawstyle="steps-post",
            color=line.get_color(), label=f"run {run}: deaths",
        )  # fmt: skip
    size.set_ylabel("living robots")
    size.set_title(f"{name}: population over time")
    events.set_ylabel("so far")
    events.set_xlabel("simulated time (s)")
    for ax in (size, events):
        ax.grid(alpha=0.3)
        if by_run:
            ax.legend(fontsize=8)
    figure.tight_layout()
    return figure
