"""Scheme B in one world (``online: {scheme: meet}``): battery deaths, matings both robots
accept, the part pool, its stop rules and records, scheme D's lifespans and midpoint births,
and exact resume."""

from __future__ import annotations

import csv
import dataclasses
import itertools
import math
from pathlib import Path

import pytest
from arena_support import GENOTYPE, ROOT, CauseRecorder

from pyrevolve.experiment.genotypes import genotype_operators
from pyrevolve.online.meet import MeetArena, meet_fitness
from pyrevolve.online.records import MEET_HEADERS
from pyrevolve.online.settings import MeetSettings

# a small ecosystem: 8 robots on 8000 part-seconds of world charge (80 more a second),
# children every 10 s of gestation, a pool of 70 parts; "stable" after 120 s
SETTINGS = MeetSettings(
    population_size=8,
    evaluation_time=4.0,
    warmup_time=1.0,
    timestep=0.005,
    initial_world_charge=8000,
    charge_rate=80,
    initial_charge_mean=500,
    initial_charge_sigma=150,
    max_charge=1500,
    discharge_fraction=1.0,
    gestation_period=10,
    part_limit=70,
    stable_time=120,
    snapshot_interval=20,
)


def run_meet(output: Path, settings: MeetSettings = SETTINGS, seed: int = 3) -> dict:
    operators = genotype_operators(
        "direct_tree", GENOTYPE, seed=seed, crossover_probability=0.5, mutation_probability=0.8
    )
    causes = CauseRecorder()
    with MeetArena(
        settings,
        operators,
        output,
        seed=seed,
        world=ROOT / "worlds" / "plane.world",
        model_path=(str(ROOT / "models"),),
        recorder=causes,
    ) as arena:
        result = arena.run()
    tables = {}
    for name in MEET_HEADERS:
        with open(output / f"{name}.csv", newline="") as handle:
            tables[name] = list(csv.DictReader(handle))
    return {"result": result, "causes": causes.deaths, **tables}


@pytest.fixture(scope="module")
def meet(tmp_path_factory: pytest.TempPathFactory) -> dict:
    return run_meet(tmp_path_factory.mktemp("meet"))


def test_the_run_ends_stable_with_scheme_bs_records(meet: dict, tmp_path: Path) -> None:
    assert meet["result"].reason == "stable"
    assert meet["result"].time > SETTINGS.stable_time
    assert meet["results"] == [{"run": "0", "result": "stable"}]
    with open(tmp_path.parent / "meet0" / "robots.csv") as handle:
        assert handle.readline().strip().split(",") == MEET_HEADERS["robots"]
    assert list(meet["fitness"][0])[-2:] == ["charge", "size"]
    assert list(meet["summary"][0])[:3] == ["run", "world_age", "charge"]
    children = [r for r in meet["robots"] if r["parent1"]]
    assert len(children) >= 5 and meet["result"].deaths >= 5


def test_robots_die_when_their_battery_is_empty(meet: dict) -> None:
    """Charge = initial − age × parts, checked every 3 s: each death has an empty battery,
    which was not yet empty one check (plus a sample) before."""
    born = {int(r["id"]): r for r in meet["robots"]}
    assert meet["causes"] and all(cause == "battery" for _, cause, _, _ in meet["causes"])
    for robot_id, _, age, _ in meet["causes"]:
        row = born[robot_id]
        charge, parts = float(row["charge"]), int(row["nparts"])
        assert charge - age * parts <= 0
        late = SETTINGS.death_interval + 1 / SETTINGS.pose_update_frequency + 1e-6
        assert charge - (age - late) * parts > 0


def test_charges_come_from_the_world_battery(meet: dict) -> None:
    """Every initial charge is within the cap; the world battery never goes below 0, and
    between logs it changes by the charge rate less what births took."""
    charges = [float(r["charge"]) for r in meet["robots"]]
    assert all(0 <= c <= SETTINGS.max_charge for c in charges)
    first = charges[: SETTINGS.population_size]
    assert len(set(first)) == len(first)  # drawn, not a constant
    births = {float(r["t_birth"]): float(r["charge"]) for r in meet["robots"]}
    rows = meet["summary"]
    for before, after in itertools.pairwise(rows):
        t0, t1 = float(before["world_age"]), float(after["world_age"])
        taken = sum(c for t, c in births.items() if t0 < t <= t1)
        expected = float(before["charge"]) + SETTINGS.charge_rate * (t1 - t0) - taken
        assert float(after["charge"]) >= 0
        assert float(after["charge"]) == pytest.approx(expected, rel=1e-9, abs=1e-6)


def test_the_part_pool_is_never_exceeded(meet: dict) -> None:
    assert max(int(r["part_count"]) for r in meet["summary"]) <= SETTINGS.part_limit


def test_children_have_two_living_parents_that_accept_each_other(meet: dict) -> None:
    """At a child's birth its parents are alive (born before, not dead yet) and past their
    warm-up; a pair has at most max_pair_children + 1 children (Revolve's off-by-one)."""
    born = {int(r["id"]): float(r["t_birth"]) for r in meet["robots"]}
    died = {int(r["robot_id"]): float(r["world_age"]) for r in meet["deaths"]}
    pairs: dict[frozenset, int] = {}
    for row in (r for r in meet["robots"] if r["parent1"]):
        t = float(row["t_birth"])
        parents = (int(row["parent1"]), int(row["parent2"]))
        assert parents[0] != parents[1]
        for parent in parents:
            # mated at a check at most one insert interval before this birth
            assert born[parent] + SETTINGS.warmup_time <= t
            assert died.get(parent, math.inf) >= t - SETTINGS.insert_interval - 0.25
        key = frozenset(parents)
        pairs[key] = pairs.get(key, 0) + 1
    assert max(pairs.values()) <= SETTINGS.max_pair_children + 1


def test_scheme_bs_fitness_has_no_upper_limit_unless_asked(meet: dict) -> None:
    for row in meet["fitness"]:
        age, vel, dvel, value = (float(row[k]) for k in ("age", "vel", "dvel", "fitness"))
        if age >= max(SETTINGS.warmup_time, SETTINGS.evaluation_time / 4) and value:
            assert value == pytest.approx(5 * dvel + vel, rel=1e-12)

    class Manager:
        evaluation_time, warmup_time, _positions = 4.0, 1.0, [0, 1]

        def age(self) -> float:
            return 3.0

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr("pyrevolve.evolution.measures.displacement_velocity", lambda m: 0.3)
        patch.setattr("pyrevolve.evolution.measures.velocity", lambda m: 0.4)
        assert meet_fitness(Manager()) == pytest.approx(1.9)
        assert meet_fitness(Manager(), limit=1.0) == 0.0


def test_extinction_ends_the_run_with_its_reason(tmp_path: Path) -> None:
    """No matings (robots must be within 0 m) and short batteries: the population dies out."""
    starving = dataclasses.replace(
        SETTINGS, mating_distance=0.0, initial_charge_mean=150, initial_charge_sigma=10
    )
    run = run_meet(tmp_path, starving)
    assert run["result"].reason == "extinction"
    assert run["results"] == [{"run": "0", "result": "extinction"}]
    assert len(run["robots"]) - len(run["deaths"]) <= SETTINGS.extinction_at
    assert all(not r["parent1"] for r in run["robots"])


def test_scheme_d_lifespans_and_births_near_the_parents(tmp_path: Path) -> None:
    d = dataclasses.replace(
        SETTINGS,
        death="lifespan",
        lifespan_mean=30.0,
        lifespan_sigma=1.0,
        child_placement="midpoint",
        mating_fitness_threshold=None,
        gestation_period=5.0,
        stable_time=80,
    )
    run = run_meet(tmp_path, d)
    assert run["causes"] and all(cause == "lifespan" for _, cause, _, _ in run["causes"])
    for _, _, age, lifespan in run["causes"]:
        assert lifespan < age <= lifespan + 1 / d.pose_update_frequency + 1e-9
        assert 25 < lifespan < 35
    poses: dict[int, list[tuple[float, float, float]]] = {}
    with open(tmp_path / "poses.csv", newline="") as handle:
        for row in csv.DictReader(handle):
            t = int(row["sec"]) + int(row["nsec"]) * 1e-9
            poses.setdefault(int(row["id"]), []).append((t, float(row["x"]), float(row["y"])))
    children = [r for r in run["robots"] if r["parent1"]]
    assert len(children) >= 3
    for row in children:
        t = float(row["t_birth"])
        spots = []
        for parent in (int(row["parent1"]), int(row["parent2"])):
            spots.append(max(p for p in poses[parent] if p[0] <= t + 1e-6)[1:])
        mx, my = (spots[0][0] + spots[1][0]) / 2, (spots[0][1] + spots[1][1]) / 2
        # the parents' last samples before the birth; they moved little in the meantime
        assert math.hypot(float(row["x"]) - mx, float(row["y"]) - my) <= d.midpoint_radius + 0.2


def test_a_stopped_meet_run_resumes_to_the_same_records(tmp_path: Path, meet: dict) -> None:
    operators = genotype_operators(
        "direct_tree", GENOTYPE, seed=3, crossover_probability=0.5, mutation_probability=0.8
    )
    kwargs = {
        "seed": 3,
        "world": ROOT / "worlds" / "plane.world",
        "model_path": (str(ROOT / "models"),),
    }
    with MeetArena(SETTINGS, operators, tmp_path, **kwargs) as arena:
        real = arena.snapshot

        def snapshot_then_crash(reason: str = "") -> None:
            real(reason)
            if arena.world.time > 55:
                raise KeyboardInterrupt

        arena.snapshot = snapshot_then_crash  # type: ignore[method-assign]
        with pytest.raises(KeyboardInterrupt):
            arena.run()
        arena.world.run_for(2.0)  # lost: after the snapshot
        arena._sample()
    with MeetArena(SETTINGS, operators, tmp_path, **kwargs) as arena:
        assert arena.resumed_from == pytest.approx(60.0, abs=0.2)
        assert arena.run() == meet["result"]
    reference = tmp_path.parent / "meet0"
    for name in MEET_HEADERS:
        assert (tmp_path / f"{name}.csv").read_bytes() == (reference / f"{name}.csv").read_bytes()


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"death": "age"}, "online.death: must be battery or lifespan"),
        ({"child_placement": "near"}, "online.child_placement: must be clinic or midpoint"),
        ({"extinction_at": 8}, "online.extinction_at: 8 robots would end the run at its start"),
        ({"charge_rate": -1.0}, "online.charge_rate: must not be negative"),
        ({"mating_interval": 0.0}, "online.mating_interval: must be positive"),
        ({"part_limit": 0}, "online.part_limit: must be at least 1"),
    ],
)
def test_impossible_meet_settings_are_one_line_errors(change: dict, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        dataclasses.replace(SETTINGS, **change)
