"""Scheme C in one world: births, culls and records of a small arena, and its determinism."""

from __future__ import annotations

import itertools
from pathlib import Path

import pytest
from arena_support import GENOTYPE, SETTINGS, run_arena

from pyrevolve.experiment.genotypes import genotype_operators
from pyrevolve.online.arena import (
    DEATHS_HEADER,
    FITNESS_HEADER,
    POSES_HEADER,
    ROBOTS_HEADER,
    SUMMARY_HEADER,
    Arena,
    ArenaSettings,
)


@pytest.fixture(scope="module")
def arena(tmp_path_factory: pytest.TempPathFactory) -> dict:
    return run_arena(tmp_path_factory.mktemp("arena"))


def test_the_records_have_revolves_columns(arena: dict) -> None:
    headers = [ROBOTS_HEADER, POSES_HEADER, FITNESS_HEADER, SUMMARY_HEADER, DEATHS_HEADER]
    for name, header in zip(
        ("robots", "poses", "fitness", "summary", "deaths"), headers, strict=True
    ):
        assert arena[name][0] == header, name
    assert ROBOTS_HEADER[:5] == ["run", "id", "t_birth", "parent1", "parent2"]
    assert FITNESS_HEADER == [
        "run", "t_sim", "births", "robot_id", "age", "displacement", "vel", "dvel", "fitness"
    ]  # fmt: skip


def test_the_run_stops_at_the_birth_limit_with_births_and_deaths(arena: dict) -> None:
    result = arena["result"]
    assert result.reason == "birth limit"
    robots = arena["robots"][1:]
    assert result.births == len(robots) == SETTINGS.birth_limit
    assert result.deaths == len(arena["deaths"]) - 1 > 0
    first = robots[: SETTINGS.population_size]
    assert all(r[3] == r[4] == "" for r in first)  # the random robots have no parents
    # one per simulated second: the insert timer, armed at the second pose sample (0.2 s),
    # fires at the first sample more than 1 s after it last fired (samples every 0.2 s)
    births = [float(r[2]) for r in first]
    gaps = [b - a for a, b in itertools.pairwise(births)]
    assert births[0] == 0.0 and gaps[0] == pytest.approx(1.4)
    assert gaps[1:] == pytest.approx([1.2] * (SETTINGS.population_size - 2))


def test_children_have_two_distinct_evaluated_parents_alive_at_their_birth(arena: dict) -> None:
    born = {int(r[1]): float(r[2]) for r in arena["robots"][1:]}
    died = {int(r[2]): float(r[1]) for r in arena["deaths"][1:]}
    evaluated_after = SETTINGS.warmup_time + SETTINGS.evaluation_time
    children = [r for r in arena["robots"][1:] if r[3]]
    assert len(children) == SETTINGS.birth_limit - SETTINGS.population_size
    for row in children:
        child, t = int(row[1]), float(row[2])
        parents = {int(row[3]), int(row[4])}
        assert len(parents) == 2 and child not in parents
        for parent in parents:
            assert born[parent] + evaluated_after <= t  # chosen among evaluated robots
            assert died.get(parent, float("inf")) >= t - SETTINGS.insert_interval - 0.2


def test_culls_take_only_evaluated_robots_and_keep_two_tournaments(arena: dict) -> None:
    born = {int(r[1]): float(r[2]) for r in arena["robots"][1:]}
    evaluated_after = SETTINGS.warmup_time + SETTINGS.evaluation_time
    for row in arena["deaths"][1:]:
        assert float(row[1]) - born[int(row[2])] >= evaluated_after - 1e-9
    counts = [int(r[2]) for r in arena["summary"][1:]]
    assert max(counts) <= SETTINGS.population_limit
    assert min(counts) >= 2 * SETTINGS.tournament_size


def test_logged_fitness_is_revolves_formula_on_the_logged_speeds(arena: dict) -> None:
    """5·(straight-line speed) + (path speed), 0 while younger than the warm-up and a quarter
    evaluation, and 0 above 1 m/s (a physics glitch)."""
    rows = arena["fitness"][1:]
    young_until = max(SETTINGS.warmup_time, SETTINGS.evaluation_time / 4)
    scored = 0
    for row in rows:
        age, vel, dvel, value = (float(row[i]) for i in (4, 6, 7, 8))
        formula = 5.0 * dvel + vel
        if age < young_until or formula > 1.0:
            assert value == 0.0, row
        else:
            assert value == pytest.approx(formula, rel=1e-12), row
            scored += value > 0
    assert scored > 10


def test_a_seed_gives_one_run(tmp_path: Path, arena: dict) -> None:
    again = run_arena(tmp_path / "again")
    assert again == arena
    other = run_arena(tmp_path / "other", seed=4)
    assert other["robots"] != arena["robots"]


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"population_limit": 4}, "online.population_limit: 4 is below the population size 15"),
        ({"birth_limit": 10}, "online.birth_limit: 10 is below the population size 15"),
        ({"evaluation_time": 0}, "online.evaluation_time: must be positive"),
        ({"kill_fraction": 1.5}, r"online.kill_fraction: must be in \(0, 1\]"),
        ({"window": "newest"}, "online.window: must be one of exact, revolve_2016"),
        (
            {"population_size": 3, "population_limit": 8},
            "online.population_limit: 8 leaves no room for two tournaments of 4",
        ),
    ],
)
def test_impossible_settings_are_one_line_errors(change: dict, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        ArenaSettings(**change)


def test_an_arena_never_overwrites_records(tmp_path: Path) -> None:
    (tmp_path / "fitness.csv").write_text("run,t_sim\n0,5.0\n")
    operators = genotype_operators(
        "direct_tree", GENOTYPE, seed=1, crossover_probability=0.5, mutation_probability=0.8
    )
    with pytest.raises(
        FileExistsError, match=r"fitness\.csv: an arena's records are already there"
    ):
        Arena(SETTINGS, operators, tmp_path, seed=1)
    assert (tmp_path / "fitness.csv").read_text() == "run,t_sim\n0,5.0\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fitness.csv"]
