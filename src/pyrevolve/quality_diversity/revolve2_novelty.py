"""Revolve2's morphological novelty metric (revolve2-standards 1.2.4,
``morphological_novelty_metric``; Weissl & Eiben, "Morphological-Novelty in Modular Robot
Evolution", IEEE SSCI 2023), on Revolve's bodies.

A body is its modules' grid cells relative to the core (Revolve2's frame: x front, y left; our
substrate's y is negated; touch sensors, which Revolve2 lacks, left out), turned onto the
directions of its greatest variance (Revolve2's change of basis, Rodrigues turns included).
Each cell's orientation (its polar angle from x, its elevation) picks a bin of a
``bins`` × ``bins`` histogram, which adds the cell's distance from the core. Histograms are
scaled to 10 000 units and rounded down, the missing units spread over the cells by a
shuffle seeded 42, as Revolve2 does. The distance between two bodies is the work Revolve2's
greedy transport does to move one histogram onto the other (units × cell distance, at most
``bins`` rows of moves), the first body's histogram supplying. A population's novelty is each
body's summed distance to all others (`population_novelty`, Revolve2's
``get_novelty_from_population``); novelty search uses the distance with k nearest neighbours.

One departure: Revolve2 1.2.4's ``Body.to_grid`` keeps the modules of every body gridded
before in the process (class-level lists in ``_GridMaker``), so there each body is measured
merged with all earlier ones; here each body is measured on its own (the golden data was
made with Revolve2's lists emptied before each body).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

__all__ = ["body_cells", "body_histogram", "population_novelty", "transport_work"]

UNITS = 10_000  # Revolve2's _INT_CASTER
SHUFFLE_SEED = 42


def body_cells(robot: Any) -> np.ndarray:
    """The body's cells, (x front, y left, z) relative to the core, one per occupied cell, in
    Revolve2's grid order (sorted)."""
    from ..revolve_bot.measure import body_grid

    cells = {(0, 0)} | {(x, -y) for x, y in body_grid(robot)}
    return np.array([(x, y, 0) for x, y in sorted(cells)], dtype=np.float64)


def _principal_axes(cells: np.ndarray) -> np.ndarray:
    """Revolve2's change of basis: the cells in the basis of their covariance's eigenvectors,
    sorted by variance (each swap of two axes first turns the cells by Rodrigues' formula about
    the eigenvector's row, as Revolve2 does)."""
    if len(cells) <= 1:
        return cells
    values, vectors = np.linalg.eig(np.cov(cells.T))
    order = np.argsort(values)[::-1]
    for axis in range(len(order)):
        other = order[axis]
        if other == axis:
            continue
        rx, ry, rz = vectors[other] / np.linalg.norm(vectors[other])
        cross = np.array([[0, -rz, ry], [rz, 0, -rx], [-ry, rx, 0]])
        cells = np.dot(cells, (np.identity(3) + 2 * np.dot(cross, cross)).T)
        vectors[[axis, other]] = vectors[[other, axis]]
        order[[axis, other]] = order[[other, axis]]
    return np.linalg.inv(vectors).dot(cells.T).T


def body_histogram(robot: Any, bins: int = 20) -> np.ndarray:
    """The body's integer histogram (``bins`` × ``bins``, summing to 10 000)."""
    cells = _principal_axes(body_cells(robot))
    width = 360 / bins
    histogram = np.zeros((bins, bins), dtype=np.float64)
    for cell in cells:
        x, y, z = cell
        polar = math.atan2(math.sqrt(y**2 + z**2), x) * 180 / math.pi
        elevation = math.atan2(z, math.sqrt(y**2 + x**2)) * 180 / math.pi
        histogram[int(polar / width), int(elevation / width)] += math.sqrt(cell.dot(cell))
    total = histogram.sum()
    histogram = histogram / total if total > 0.0 else histogram + 1 / histogram.size
    counts = (histogram * UNITS).astype(np.int64)
    spread = np.zeros(counts.size, dtype=np.int64)
    spread[: UNITS - int(counts.sum())] += 1
    np.random.RandomState(SHUFFLE_SEED).shuffle(spread)
    return counts + spread.reshape(-1, bins)


def _first_positive(grid: list[list[int]], start: tuple[int, int]) -> tuple[int, int]:
    """The first cell > 0 at or after ``start``, scanning the rows from ``start``'s and, in
    each, the columns from ``start``'s (Revolve2's search); (-1, -1) when there is none."""
    size = len(grid)
    for row in range(start[0], size):
        line = grid[row]
        for column in range(start[1], size):
            if line[column] > 0:
                return row, column
    return -1, -1


def transport_work(supply: np.ndarray, capacity: np.ndarray) -> float:
    """The work of Revolve2's greedy transport of ``supply`` onto ``capacity`` (two integer
    histograms of the same size): units moved × the distance between their cells."""
    have = supply.tolist()
    room = capacity.tolist()
    size = len(have)
    work = 0.0
    source = target = (0, 0)
    for _ in range(size):
        source = _first_positive(have, source)
        for _ in range(size):
            target = _first_positive(room, target)
            if source[0] < 0 or target[0] < 0:
                return work
            units = have[source[0]][source[1]]
            if units == 0:  # the source is empty: the row's remaining moves move nothing
                break
            free = room[target[0]][target[1]]
            flow = min(units, free)
            have[source[0]][source[1]] = units - flow
            room[target[0]][target[1]] = free - flow
            distance = math.sqrt((source[0] - target[0]) ** 2 + (source[1] - target[1]) ** 2)
            work += flow * distance
    return work


def population_novelty(histograms: Sequence[np.ndarray]) -> list[float]:
    """Each body's summed distance to all the others (the earlier body of a pair supplies):
    Revolve2's ``get_novelty_from_population``."""
    scores = [0.0] * len(histograms)
    for i in range(len(histograms) - 1):
        for j in range(i + 1, len(histograms)):
            distance = transport_work(histograms[i], histograms[j])
            scores[i] += distance
            scores[j] += distance
    return scores
