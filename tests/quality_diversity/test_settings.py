"""Bad quality-diversity settings are one line naming the key and the problem, before anything
runs; good ones fill in what they leave out (a grid over each measure's own range)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
import yaml

from pyrevolve.experiment.config import ExperimentError, parse_experiment

ROOT = Path(__file__).resolve().parents[2]
WORLD = str(ROOT / "worlds" / "plane.world")


def config(population: dict[str, Any], genotype: str = "direct_tree") -> Any:
    return parse_experiment(
        {"genotype": genotype, "population": population, "simulation": {"world": WORLD}}
    )


def map_elites(**archive: Any) -> dict[str, Any]:
    return {"algorithm": "map_elites", "archive": archive}


def test_a_grid_over_two_fractions_takes_their_unit_ranges() -> None:
    archive = config(map_elites(measures=["limbs", "length_of_limbs"], bins=[20, 10])).population
    assert archive.archive.type == "grid"
    assert archive.archive.bins == (20, 10)
    assert archive.archive.ranges == ((0.0, 1.0), (0.0, 1.0))
    assert archive.archive.total_cells == 200


def test_more_than_three_measures_default_to_a_cvt_archive() -> None:
    measures = ["limbs", "symmetry", "joints", "coverage"]
    archive = config(map_elites(measures=measures, cells=50)).population.archive
    assert (archive.type, archive.cells, archive.samples) == ("cvt", 50, 10_000)


@pytest.mark.parametrize(
    ("population", "message"),
    [
        (map_elites(measures=["legs"]), "population.archive.measures: unknown measure 'legs'"),
        (
            map_elites(measures=["limbs"], bins=[0]),
            "population.archive.bins[0]: must be at least 1",
        ),
        (
            map_elites(measures=["limbs", "joints"], bins=[4]),
            "population.archive.bins: expected one number of bins per measure (2)",
        ),
        (
            map_elites(measures=["limbs"], ranges=[[2, 3]]),
            "population.archive.ranges[0]: [2, 3] can never be hit: limbs lies in [0, 1]",
        ),
        (
            map_elites(measures=["hinge_count"], ranges=[[-5, 0]]),
            "population.archive.ranges[0]: [-5, 0] can never be hit: hinge_count lies in [0, inf]",
        ),
        (
            map_elites(measures=["limbs"], ranges=[[0.5, 0.5]]),
            "population.archive.ranges[0]: [0.5, 0.5] is empty",
        ),
        (
            map_elites(measures=["absolute_size"]),
            "population.archive.ranges: required for 'absolute_size'",
        ),
        (
            map_elites(measures=["limbs", "joints", "symmetry", "coverage"], type="grid"),
            "population.archive.measures: a grid archive spans 1 to 3 measures, got 4",
        ),
        (
            map_elites(measures=["limbs", "limbs"]),
            "population.archive.measures: measure 'limbs' is given twice",
        ),
        (map_elites(measures=["limbs"], cells=9), "population.archive.cells: only for a cvt"),
        (
            map_elites(measures=["limbs"], type="cvt", cells=0),
            "population.archive.cells: must be at least 1",
        ),
        (map_elites(measures=["limbs"], selection="best"), "population.archive.selection: unknown"),
        ({"algorithm": "map_elites"}, "population.archive: required by map_elites"),
        (
            {"archive": {"measures": ["limbs"]}},
            "population.archive: only for algorithm: map_elites",
        ),
        (
            {**map_elites(measures=["limbs"]), "management": "generational"},
            "population.management: not used by map_elites",
        ),
        (
            map_elites(measures=["avg_period"], ranges=[[0, 1]]),
            "population.archive.measures: 'avg_period' is a brain measure",
        ),
        ({"algorithm": "nsga"}, "population.algorithm: unknown 'nsga'"),
        ({"selection": "novelty"}, "population.novelty: required by selection: novelty"),
        ({"novelty": {"metric": "revolve2"}}, "population.novelty: only with selection: novelty"),
        (
            {"selection": "novelty", "novelty": {"k": 3}},
            "population.novelty.measures: required with metric 'measures'",
        ),
        (
            {"selection": "novelty", "novelty": {"metric": "revolve2", "measures": ["limbs"]}},
            "population.novelty.measures: not used by metric 'revolve2'",
        ),
        (
            {"selection": "novelty", "novelty": {"measures": ["limbs"], "k": 0}},
            "population.novelty.k: must be at least 1",
        ),
        (
            {"selection": "novelty", "novelty": {"measures": ["limbs"], "combine": "sum"}},
            "population.novelty.combine: unknown 'sum'",
        ),
        (
            {"selection": "novelty", "novelty": {"measures": ["limbs"], "weight": 2}},
            "population.novelty.weight: must be in [0, 1]",
        ),
    ],
)
def test_bad_settings_are_one_line_naming_the_key(population: dict, message: str) -> None:
    with pytest.raises(ExperimentError) as caught:
        config(population)
    assert str(caught.value).startswith(message), str(caught.value)
    assert "\n" not in str(caught.value)


def test_brain_measures_are_accepted_where_the_brains_are_neural_networks() -> None:
    archive = config(
        map_elites(measures=["avg_period", "recurrence"], ranges=[[0, 1], [0, 1]]), "plasticoding"
    ).population.archive
    assert archive.measures == ("avg_period", "recurrence")


def test_the_cli_refuses_a_bad_archive_with_one_line_and_status_2(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    data = {"population": map_elites(measures=["limbs"], bins=[0]), "simulation": {"world": WORLD}}
    path.write_text(yaml.safe_dump(data))
    result = subprocess.run(
        [sys.executable, "-m", "pyrevolve.cli", "evolve", str(path)],
        capture_output=True, text=True, timeout=60,
    )  # fmt: skip
    assert result.returncode == 2
    assert result.stderr.strip().splitlines() == [
        f"error: {path}: population.archive.bins[0]: must be at least 1, got 0"
    ]
