"""The experiment's figures, drawn once for the report (PNG) and the dashboard (SVG): fitness
over the generations, the measures' distributions, and robots' paths seen from above over the
ground they walked on (a generated terrain as a shaded height map).

Matplotlib's object API on an Agg canvas (no pyplot, no global state), so figures can be drawn
from any thread of the dashboard's server.
"""

from __future__ import annotations

import io
import itertools
import math
import threading
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Protocol

import numpy as np
from matplotlib import colormaps, patheffects, rc_context
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.cm import ScalarMappable
from matplotlib.colors import LightSource, ListedColormap, Normalize
from matplotlib.figure import Figure

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from ..simulation.terrains import Heightfield

__all__ = [
    "MEASURE_LABELS",
    "environments_figure",
    "fitness_figure",
    "measures_figure",
    "svg_bytes",
    "trajectory_figure",
]

# the morphological measures the dashboard shows first (Revolve's names, as stored)
MEASURE_LABELS: dict[str, str] = {
    "absolute_size": "size (modules)",
    "limbs": "limbs",
    "symmetry": "symmetry",
    "joints": "joints",
    "branching": "branching",
    "coverage": "coverage",
    "hinge_count": "hinges",
    "extremities": "extremities",
    "length_of_limbs": "length of limbs",
    "extensiveness": "extensiveness",
    "proportion": "proportion",
    "brick_count": "bricks",
    "branching_modules_count": "branching modules",
    "active_hinges_count": "active hinges",
    "touch_sensor_count": "touch sensors",
    "brick_sensor_count": "brick sensors",
    "sensors": "sensors",
    "width": "width",
    "height": "height",
}


class GenerationLike(Protocol):
    """A generation's survivors' fitness statistics (a storage row or the reader's record)."""

    @property
    def number(self) -> int: ...
    @property
    def best(self) -> float | None: ...
    @property
    def mean(self) -> float | None: ...
    @property
    def worst(self) -> float | None: ...


def _nan(value: float | None) -> float:
    return math.nan if value is None else float(value)


def fitness_figure(name: str, generations: Sequence[GenerationLike]) -> Figure:
    """Best, mean and worst fitness of each generation's survivors, the range shaded."""
    numbers = [g.number for g in generations]
    best = [_nan(g.best) for g in generations]
    mean = [_nan(g.mean) for g in generations]
    worst = [_nan(g.worst) for g in generations]
    figure = Figure(figsize=(7, 4.2), dpi=120)
    FigureCanvasAgg(figure)
    ax = figure.add_subplot()
    ax.fill_between(numbers, worst, best, color="tab:blue", alpha=0.15, label="population range")
    ax.plot(numbers, best, "o-", color="tab:blue", label="best")
    ax.plot(numbers, mean, "s--", color="tab:orange", label="mean")
    ax.plot(numbers, worst, "v:", color="tab:gray", label="worst")
    ax.set_xlabel("generation")
    ax.set_ylabel("fitness")
    ax.set_title(f"{name}: fitness of the survivors")
    ax.grid(alpha=0.3)
    if numbers:
        ax.legend()
        ax.set_xticks(_ticks(numbers))
    figure.tight_layout()
    return figure


def environments_figure(
    name: str,
    numbers: Sequence[int],
    environments: Sequence[str],
    series: Mapping[str, tuple[Sequence[float | None], Sequence[float | None]]],
) -> Figure:
    """A run with environments: the best (solid) and mean (dashed) fitness in each environment
    of each generation's survivors (``series``: environment → its best and mean of each
    generation in ``numbers``, None where no survivor has a fitness there; computed in the
    database by `pyrevolve.experiment.aggregates.environment_series`)."""
    figure = Figure(figsize=(7, 4.2), dpi=120)
    FigureCanvasAgg(figure)
    ax = figure.add_subplot()
    for index, environment in enumerate(environments):
        color = f"C{index % 10}"
        best, mean = series[environment]
        ax.plot(numbers, [_nan(v) for v in best], "o-", color=color, label=f"{environment}: best")
        ax.plot(
            numbers,
            [_nan(v) for v in mean],
            "s--",
            color=color,
            alpha=0.7,
            label=f"{environment}: mean",
        )
    ax.set_xlabel("generation")
    ax.set_ylabel("fitness in the environment")
    ax.set_title(f"{name}: fitness of the survivors per environment")
    ax.grid(alpha=0.3)
    if numbers:
        ax.legend(fontsize=8)
        ax.set_xticks(_ticks(numbers))
    figure.tight_layout()
    return figure


def _ticks(numbers: Sequence[int]) -> list[int]:
    """At most ~12 integer generation ticks."""
    step = max(1, math.ceil(len(numbers) / 12))
    return list(numbers[::step])


def measures_figure(
    per_generation: Mapping[int, Sequence[Mapping[str, float | int | None]]],
    measures: Sequence[str],
) -> Figure:
    """One box plot per measure: the distribution over each generation's survivors. The
    boxes are 0.6 of the gap between the generations given (some of a long run's)."""
    columns = min(3, max(1, len(measures)))
    rows = math.ceil(len(measures) / columns) or 1
    figure = Figure(figsize=(3.6 * columns, 2.7 * rows), dpi=110)
    FigureCanvasAgg(figure)
    numbers = sorted(per_generation)
    gap = min((b - a for a, b in itertools.pairwise(numbers)), default=1)
    for index, measure in enumerate(measures):
        ax = figure.add_subplot(rows, columns, index + 1)
        values = [
            [float(m[measure]) for m in per_generation[n] if m.get(measure) is not None]
            for n in numbers
        ]
        shown = [(n, v) for n, v in zip(numbers, values, strict=True) if v]
        if shown:
            ax.boxplot(
                [v for _, v in shown],
                positions=[n for n, _ in shown],
                widths=0.6 * gap,
                manage_ticks=False,
                medianprops={"color": "tab:orange"},
                flierprops={"markersize": 3},
            )
            ax.set_xticks(_ticks([n for n, _ in shown]))
        ax.set_title(MEASURE_LABELS.get(measure, measure), fontsize=10)
        ax.set_xlabel("generation", fontsize=8)
        ax.tick_params(labelsize=8)
        ax.grid(alpha=0.3)
    figure.tight_layout()
    return figure


# the ground's colours: gist_earth without its near-black low end and white top, so paths show
_GROUND = ListedColormap(colormaps["gist_earth"](np.linspace(0.25, 0.9, 256)), name="ground")
_GROUND_POINTS = 300  # terrain grid points drawn a side at most (the image embedded in an SVG)


def trajectory_figure(
    title: str,
    paths: Sequence[tuple[str, np.ndarray]],
    terrain: Heightfield | None = None,
    *,
    ground: str = "",
) -> Figure:
    """Robots' paths seen from above (x right, y up, metres, equal scales): each ``(label,
    rows)`` with rows (t, x, y, ...) as `pyrevolve.experiment.replay.walk_trajectory` gives
    them, a ring where it started and a dot where it ended. Under them, in the same
    coordinates, the ``terrain``'s heights as a hill-shaded colour map with a colour bar
    (none: flat ground). The view is the paths' bounding square with a margin, at least 1 m
    across; ``ground`` names the ground in the title."""
    figure = Figure(figsize=(6.4, 5.4), dpi=120)
    FigureCanvasAgg(figure)
    ax = figure.add_subplot()
    points = [rows[:, 1:3] for _, rows in paths if len(rows)]
    xy = np.concatenate(points) if points else np.zeros((1, 2))
    low, high = xy.min(axis=0), xy.max(axis=0)
    centre = (low + high) / 2
    half = max(0.5, 0.6 * float((high - low).max()) + 0.1)
    window = (centre[0] - half, centre[0] + half, centre[1] - half, centre[1] + half)
    if terrain is not None:
        _draw_ground(figure, ax, terrain, window)
    outline = [patheffects.withStroke(linewidth=3.5, foreground="white")]
    for index, (label, rows) in enumerate(paths):
        if not len(rows):
            continue
        colour = f"C{index % 10}"
        x, y = rows[:, 1], rows[:, 2]
        ax.plot(x, y, "-", color=colour, linewidth=1.8, label=label, path_effects=outline)
        ax.plot(x[:1], y[:1], "o", mfc="white", mec=colour, mew=1.8, markersize=7)
        ax.plot(x[-1:], y[-1:], "o", color=colour, mec="white", markersize=7)
    ax.set_xlim(window[0], window[1])
    ax.set_ylim(window[2], window[3])
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{title}\n{ground}" if ground else title, fontsize=10)
    ax.grid(alpha=0.3)
    if any(len(rows) for _, rows in paths):
        ax.legend(fontsize=8, loc="best", title="○ start  ● end", title_fontsize=8)
    figure.tight_layout()
    return figure


def _draw_ground(
    figure: Figure, ax: Axes, terrain: Heightfield, window: tuple[float, float, float, float]
) -> None:
    """The terrain's heights over ``window`` as a hill-shaded image in data coordinates, each
    grid point's colour centred on it, and a colour bar of the heights."""
    xs, ys, heights = terrain.sampled(_GROUND_POINTS, window)
    if min(heights.shape) < 2:
        return  # the paths are away from the terrain
    lowest, highest = float(heights.min()), float(heights.max())
    if highest - lowest < 1e-6:  # level there: one colour, of its height
        lowest, highest = lowest - 0.05, highest + 0.05
    norm = Normalize(lowest, highest)
    dx, dy = float(xs[1] - xs[0]), float(ys[1] - ys[0])
    image = np.flipud(heights.T)  # rows from +y down to −y, columns along +x: as drawn
    shaded = LightSource(azdeg=315, altdeg=45).shade(
        image, cmap=_GROUND, norm=norm, blend_mode="soft", dx=dx, dy=dy
    )
    extent = (xs[0] - dx / 2, xs[-1] + dx / 2, ys[0] - dy / 2, ys[-1] + dy / 2)
    ax.imshow(shaded, extent=extent, origin="upper", interpolation="nearest", zorder=0)
    bar = figure.colorbar(ScalarMappable(norm=norm, cmap=_GROUND), ax=ax, shrink=0.85)
    bar.set_label("ground height (m)")


_SVG_SAVE = threading.Lock()  # rc_context changes matplotlib's global settings while it saves


def svg_bytes(figure: Figure) -> bytes:
    """The figure as SVG, its labels kept as text (selectable and searchable in the page)."""
    buffer = io.BytesIO()
    with _SVG_SAVE, rc_context({"svg.fonttype": "none"}):
        figure.savefig(buffer, format="svg")
    return buffer.getvalue()
