"""Figures of an online run, for the report (PNG) and the dashboard (SVG): fitness against
births, the way Revolve's thesis plotted it ("# of born individuals" on the x-axis), and the
population's size, births and deaths over simulated time. Matplotlib's object API on an Agg
canvas, as `pyrevolve.experiment.plots`."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from .store import LogColumns, SummaryColumns

__all__ = ["LogColumns", "SummaryColumns", "fitness_births_figure", "population_figure"]

_VECTOR_DOTS = 500  # more robots' dots than this are drawn as an image in an SVG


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
        ax.plot(series.births, series.best, "-", color=colour, label=f"run {run}: best living")
        ax.plot(series.births, series.mean, ":", color=colour, label=f"run {run}: mean living")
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
        size.plot(times, series.robots, "-", drawstyle="steps-post", label=f"run {run}")
        line = events.plot(
            times, series.births, "-", drawstyle="steps-post", label=f"run {run}: births"
        )[0]
        events.plot(
            times, series.deaths, "--", drawstyle="steps-post",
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
