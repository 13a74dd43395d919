"""Revolve2's morphological novelty metric on Revolve's bodies: every histogram and every
population novelty equal revolve2-standards 1.2.4's for its 22 standard bodies
(tests/data/revolve2_golden/novelty), and the greedy transport's work is derivable by hand."""

from __future__ import annotations

import json
import math
from functools import cache
from pathlib import Path

import numpy as np
import pytest

from pyrevolve.quality_diversity.revolve2_novelty import (
    UNITS,
    body_cells,
    body_histogram,
    population_novelty,
    transport_work,
)
from pyrevolve.revolve_bot import RevolveBot

ROOT = Path(__file__).resolve().parents[2]
GOLDEN = json.loads((ROOT / "tests/data/revolve2_golden/novelty/cases.json").read_text())
CASES = GOLDEN["cases"]


@cache
def robot(name: str) -> RevolveBot:
    bot = RevolveBot()
    bot.load_file(ROOT / "robots" / "revolve2" / f"{name}.yaml")
    return bot


def test_a_body_is_its_cells_relative_to_the_core_in_revolve2s_frame() -> None:
    cells = body_cells(robot("gecko"))  # Revolve2's grid of gecko_v1 (robots/revolve2/bodies.json)
    grid = json.loads((ROOT / "robots/revolve2/bodies.json").read_text())["bodies"]["gecko"]
    assert cells.tolist() == sorted(map(list, grid["revolve2_grid"].values()))


@pytest.mark.parametrize(
    "case", [c for c in CASES if "histograms" in c], ids=lambda c: str(c["bins"])
)
def test_histograms_are_revolve2s(case: dict) -> None:
    for name in case["bodies"]:
        histogram = body_histogram(robot(name), case["bins"])
        assert histogram.sum() == UNITS
        rows, columns = np.nonzero(histogram)
        cells = [[int(i), int(j), int(histogram[i, j])] for i, j in zip(rows, columns, strict=True)]
        assert sorted(cells) == sorted(case["histograms"][name]), name


@pytest.mark.parametrize("case", CASES, ids=lambda c: f"{c['bins']}-{len(c['bodies'])}")
def test_population_novelty_is_revolve2s(case: dict) -> None:
    histograms = [body_histogram(robot(name), case["bins"]) for name in case["bodies"]]
    assert population_novelty(histograms) == case["novelty"]


def test_the_transport_moves_units_greedily_over_cell_distances() -> None:
    supply = np.zeros((5, 5), dtype=np.int64)
    capacity = np.zeros((5, 5), dtype=np.int64)
    supply[0, 0] = 10
    capacity[3, 4] = 6  # 6 units 5 cells away,
    capacity[4, 4] = 4  # 4 units √32 away
    assert transport_work(supply, capacity) == 6 * 5.0 + 4 * math.sqrt(32)
    assert transport_work(capacity, capacity) == 0.0  # nothing moves far


def test_a_body_alone_has_no_novelty() -> None:
    assert population_novelty([body_histogram(robot("spider"))]) == [0.0]
