"""An online run's figures draw a long run's lines from their envelope (`plots.envelope`):
every peak and dip kept, a fixed number of points held however long the run was."""

from __future__ import annotations

import itertools

import numpy as np

from pyrevolve.online.plots import (
    BINS,
    LogColumns,
    SummaryColumns,
    envelope,
    fitness_births_figure,
    population_figure,
)


def test_a_line_of_up_to_four_points_a_bin_is_drawn_whole() -> None:
    x, y = list(range(4 * BINS)), [float(v % 7) for v in range(4 * BINS)]
    assert envelope(x, y) == (x, y)  # the very columns: small runs draw as before


def test_a_long_line_keeps_each_bins_first_last_lowest_and_highest_point() -> None:
    rng = np.random.default_rng(4)
    n = 100_003
    x = np.arange(n) * 3
    y = np.cumsum(rng.normal(size=n))
    y[77_777] = 1e6  # a lone spike survives
    kx, ky = envelope(x, y)
    assert len(kx) <= 4 * BINS and np.all(np.diff(kx) > 0)
    assert kx[0] == x[0] and kx[-1] == x[-1] and 1e6 in ky
    edges = np.linspace(0, n, BINS + 1).astype(int)
    kept = dict(zip(kx.tolist(), ky.tolist(), strict=True))
    for first, end in itertools.pairwise(edges.tolist()):
        part = y[first:end]
        inside = [kept[v] for v in x[first:end].tolist() if v in kept]
        assert min(inside) == part.min() and max(inside) == part.max()
        assert inside[0] == part[0] and inside[-1] == part[-1]
    assert all(kept[v] == y[v // 3] for v in kept)  # points, not new values


def test_the_figures_of_a_100000_birth_run_hold_a_bounded_number_of_points() -> None:
    n = 100_000
    births = np.arange(1, n + 1)
    best = np.sin(births / 500.0)
    logs = {0: LogColumns(births, best, best / 2)}
    summary = {0: SummaryColumns(births * 5.0, births % 30, births, births - 30)}
    figure = fitness_births_figure("long", logs)
    for line, values in zip(figure.axes[0].get_lines(), (best, best / 2), strict=True):
        assert len(line.get_xdata()) <= 4 * BINS
        assert line.get_ydata().max() == values.max() and line.get_ydata().min() == values.min()
    figure = population_figure("long", summary)
    assert all(len(line.get_xdata()) <= 4 * BINS for ax in figure.axes for line in ax.lines)
    top = figure.axes[0].get_lines()[0].get_ydata()
    assert top.min() == 0 and top.max() == 29  # the population's range, as in the run
