"""The online rules on hand-placed robots: timers, tournaments, culls, birth spots, mate choice
(scheme C of Revolve's thesis experiment, and scheme B's mate-on-meet)."""

from __future__ import annotations

import math
import random
from dataclasses import dataclass, replace

import pytest

from pyrevolve.online.rules import (
    Mate,
    Timer,
    WorldBattery,
    birth_position,
    choose_partner,
    cull,
    initial_charge,
    mating_candidates,
    near_point,
    select_parents,
    tournament,
    will_mate_with,
)


@dataclass(frozen=True)
class Bot:
    name: str
    fitness: float


def bots(*values: float) -> list[Bot]:
    return [Bot(f"r{i}", v) for i, v in enumerate(values)]


def fit(bot: Bot) -> float:
    return bot.fitness


# --- timers ---------------------------------------------------------------------------------


def test_a_timer_arms_then_fires_once_more_than_its_period_has_passed() -> None:
    timer = Timer(15.0)
    assert not timer.due(3.0)  # arms at 3
    assert not timer.due(18.0)  # exactly 15 s later: not yet (Revolve's test is >)
    assert timer.due(18.003)
    assert not timer.due(33.0)
    assert timer.due(40.0)  # late: fires, and counts from 40
    assert not timer.due(55.0) and timer.due(55.1)
    with pytest.raises(ValueError, match="positive"):
        Timer(0)


# --- parents --------------------------------------------------------------------------------


def test_a_tournament_of_everyone_is_won_by_the_fittest() -> None:
    robots = bots(0.3, 0.9, 0.1, 0.5)
    assert tournament(robots, 4, fit, random.Random(1)).name == "r1"


def test_tournament_winners_are_fitter_than_average_and_ties_go_to_the_last_drawn() -> None:
    robots = bots(*[i / 10 for i in range(10)])
    rng = random.Random(5)
    wins = [tournament(robots, 4, fit, rng).fitness for _ in range(2000)]
    # the best of 4 of 10 without replacement: P(winner = k-th lowest) = C(k-1, 3) / C(10, 4)
    expected = sum(k / 10 * math.comb(k, 3) / math.comb(10, 4) for k in range(10))
    assert sum(wins) / len(wins) == pytest.approx(expected, abs=0.01)
    assert min(wins) >= 0.3  # the 3 least fit can never win a tournament of 4
    tied = [Bot("a", 1.0), Bot("b", 1.0)]
    rng = random.Random(2)
    drawn = random.Random(2).sample(tied, 2)
    assert tournament(tied, 2, fit, rng) is drawn[-1]


def test_a_tournament_needs_its_size_in_candidates() -> None:
    with pytest.raises(ValueError, match="needs 4 candidates, got 3"):
        tournament(bots(1, 2, 3), 4, fit, random.Random(0))
    with pytest.raises(ValueError, match="at least 1"):
        tournament(bots(1), 0, fit, random.Random(0))


def test_parents_are_two_tournament_winners_and_never_the_same_robot() -> None:
    robots = bots(0.1, 0.2, 0.3, 0.4, 0.5)
    rng = random.Random(3)
    for _ in range(200):
        pair = select_parents(robots, 4, fit, rng)
        assert pair is not None
        first, second = pair
        assert first is not second
        assert first.fitness >= 0.4  # best of 4 of these 5
    # with 5 robots the second tournament is the 4 others: the fittest of them wins
    assert select_parents(bots(0.1, 0.2, 0.3, 0.4), 4, fit, rng) is None  # no birth this round


# --- culls ----------------------------------------------------------------------------------


def test_robots_below_the_fraction_of_the_mean_die() -> None:
    robots = bots(*[1.0] * 9, 0.1)  # mean 0.91, cut-off 0.637
    assert cull(robots, fit) == [robots[9]]
    assert cull(bots(1.0, 1.0), fit) == []  # and never the last 2·4 evaluated robots
    assert cull([], fit) == []


def test_at_least_two_tournaments_worth_of_robots_survive_cut_in_the_worlds_order() -> None:
    robots = bots(0.9, 0.01, 0.9, 0.3, 0.9, 0.02, 0.9, 0.2, 0.9, 0.03)  # mean 0.506, cut 0.354
    below = [robots[i] for i in (1, 3, 5, 7, 9)]
    assert cull(robots, fit) == below[:2]  # 10 − 8 = 2, the first two in the list: Revolve's
    least_fit = cull(robots, fit, cap="least_fit_first")
    assert [r.fitness for r in least_fit] == [0.01, 0.02]
    with pytest.raises(ValueError, match="cap must be"):
        cull(robots, fit, cap="random")


def test_a_full_population_of_equals_loses_the_fraction_of_the_limit() -> None:
    robots = bots(*[0.5] * 30)  # no one below 0.7 × the mean
    killed = cull(robots, fit)
    assert killed == robots[:21]  # round(0.7·30) = 21 (sorted is stable: the first 21)
    assert cull(robots[:29], fit) == []  # below the limit: nothing
    # Revolve's Python 2 round: 0.5·5 = 2.5 gives 3 (Python 3's round would give 2)
    assert (
        len(cull(bots(*[0.5] * 5), fit, kill_fraction=0.5, population_limit=5, tournament_size=1))
        == 3
    )


# --- birth spots ----------------------------------------------------------------------------


def test_birth_spots_lie_in_the_clinic_denser_at_its_centre_unless_area_uniform() -> None:
    rng = random.Random(11)
    spots = [birth_position([], rng) for _ in range(20_000)]
    radii = [math.hypot(s.x, s.y) for s in spots]
    assert all(s.clear for s in spots) and max(radii) <= 2.0
    inner = sum(r < 1.0 for r in radii) / len(radii)
    assert inner == pytest.approx(0.5, abs=0.02)  # r = 2·U: half of them in the inner disc
    uniform = [birth_position([], rng, area_uniform=True) for _ in range(20_000)]
    inner = sum(math.hypot(s.x, s.y) < 1.0 for s in uniform) / len(uniform)
    assert inner == pytest.approx(0.25, abs=0.02)  # a quarter of the area


def test_a_spot_keeps_its_distance_from_every_robot_or_is_used_after_five_tries() -> None:
    occupied = [(0.3, 0.3), (-0.5, 0.1), (1.0, -1.0)]
    for seed in range(100):
        spot = birth_position(occupied, random.Random(seed))
        nearest = min(math.hypot(spot.x - x, spot.y - y) for x, y in occupied)
        assert spot.clear == (nearest >= 0.25)
    crowd = [(i * 0.1, j * 0.1) for i in range(-21, 22) for j in range(-21, 22)]  # the disc
    rng = random.Random(4)
    spot = birth_position(crowd, rng)
    assert not spot.clear
    replay = random.Random(4)
    draws = [replay.random() for _ in range(10)]  # 5 tries of (angle, radius)
    angle, u = draws[8], draws[9]
    assert (spot.x, spot.y) == (
        2.0 * u * math.cos(2 * math.pi * angle),
        2.0 * u * math.sin(2 * math.pi * angle),
    )
    assert rng.random() == replay.random()  # nothing more was drawn
    with pytest.raises(ValueError, match="positive diameter"):
        birth_position([], random.Random(0), clinic_diameter=0)


# --- mate-on-meet (scheme B) ----------------------------------------------------------------

ADULT = Mate(
    "a", age=100.0, last_update=500.0, last_mate=None, children_with={}, x=0.0, y=0.0, fitness=0.2
)
OTHER = Mate(
    "b", age=100.0, last_update=500.0, last_mate=None, children_with={}, x=3.0, y=4.0, fitness=0.15
)


def test_mating_needs_age_gestation_distance_and_a_fit_enough_partner() -> None:
    assert will_mate_with(ADULT, OTHER)  # 0.15 / 0.2 = 0.75 ≥ 0.5, 5 m ≤ 50 m
    assert not will_mate_with(replace(ADULT, age=10.0), OTHER, warmup_time=15.0)
    assert not will_mate_with(replace(ADULT, last_mate=200.0), OTHER)  # 300 s < 360 s
    assert will_mate_with(replace(ADULT, last_mate=140.0), OTHER)  # 360 s: gestation done
    assert not will_mate_with(ADULT, OTHER, mating_distance_threshold=4.9)
    assert not will_mate_with(ADULT, replace(OTHER, fitness=0.09))  # 0.45 < 0.5
    assert not will_mate_with(ADULT, replace(OTHER, fitness=0.0))
    assert will_mate_with(replace(ADULT, fitness=0.0), replace(OTHER, fitness=0.01))


def test_a_pair_may_have_one_child_more_than_the_limit_unless_strict() -> None:
    four = replace(ADULT, children_with={"b": 4})
    assert will_mate_with(four, OTHER)  # Revolve tests count > 4: a fifth child is allowed
    assert not will_mate_with(replace(ADULT, children_with={"b": 5}), OTHER)
    assert not will_mate_with(four, OTHER, strict_pair_limit=True)
    assert will_mate_with(replace(ADULT, children_with={"c": 9}), OTHER)  # other partners


def test_mate_choice_takes_pairs_first_robots_and_revolves_least_fit_partner() -> None:
    robots = bots(0.5, 0.2, 0.8, 0.0)

    def accept(a: Bot, b: Bot) -> bool:  # everyone fit accepts everyone fit
        return a.fitness > 0 and b.fitness > 0

    assert mating_candidates(robots, accept) == [robots[0], robots[0], robots[1]]
    assert choose_partner(robots[0], robots, accept, fit) is robots[1]  # the least fit
    assert choose_partner(robots[0], robots, accept, fit, best=True) is robots[2]
    assert choose_partner(robots[3], robots, accept, fit) is None


def test_without_a_fitness_threshold_fitness_plays_no_part() -> None:
    """Scheme D: mature, close, past the cooldown, not too many children: that is all."""
    unfit = replace(OTHER, fitness=0.0)
    assert not will_mate_with(ADULT, unfit)
    assert will_mate_with(ADULT, unfit, mating_fitness_threshold=None)
    assert not will_mate_with(ADULT, unfit, mating_fitness_threshold=None, warmup_time=101.0)


def test_a_timer_that_starts_at_zero_fires_once_past_its_first_period() -> None:
    """Scheme B's timers: ``last_time − 0 > period`` fires; no arming call."""
    timer = Timer(3.0, start=0.0)
    assert [timer.due(t) for t in (0.0, 2.9, 3.0, 3.1, 6.0, 6.2)] == [
        False, False, False, True, False, True,
    ]  # fmt: skip


# --- batteries and births near the parents (schemes B and D) --------------------------------


def test_the_world_battery_charges_with_time_and_gives_what_it_has() -> None:
    battery = WorldBattery(100.0, 10.0)
    assert battery.level(2.5) == 125.0
    assert battery.level(2.5) == 125.0  # no time passed: nothing added
    assert battery.take(25.0, 4.0) == 25.0 and battery.charge == 115.0
    assert battery.take(500.0, 4.0) == 115.0 and battery.charge == 0.0
    assert battery.level(5.0) == 10.0


def test_a_first_robots_charge_is_drawn_and_capped_by_max_and_battery() -> None:
    rng, replay = random.Random(4), random.Random(4)
    battery = WorldBattery(100000.0, 0.0)
    charge = initial_charge(battery, 0.0, rng, parents_fitness=None, total_fitness=0.0, robots=0)
    assert charge == max(0.0, replay.gauss(45000.0, 22500.0))
    assert battery.charge == 100000.0 - charge
    first = {"parents_fitness": None, "total_fitness": 0.0, "robots": 0}
    small = WorldBattery(300.0, 0.0)
    assert initial_charge(small, 0.0, random.Random(4), **first) == 300.0  # all it has
    huge = WorldBattery(1e9, 0.0)
    assert initial_charge(huge, 0.0, random.Random(4), **first, max_charge=10.0) == 10.0
    assert initial_charge(huge, 0.0, random.Random(4), **first, mean=-1e6, sigma=1.0) == 0.0


def test_a_childs_charge_is_its_parents_share_of_the_populations_fitness() -> None:
    """discharge_fraction × (mean parents' fitness / total fitness) × the battery."""
    battery = WorldBattery(10000.0, 0.0)
    charge = initial_charge(
        battery, 0.0, random.Random(0), parents_fitness=(0.3, 0.1), total_fitness=0.8, robots=6
    )
    assert charge == pytest.approx(0.5 * (0.2 / 0.8) * 10000.0)
    assert battery.charge == pytest.approx(10000.0 - charge)
    nobody_fit = initial_charge(
        WorldBattery(6000.0, 0.0), 0.0, random.Random(0), parents_fitness=(0.0, 0.0),
        total_fitness=0.0, robots=6,
    )  # fmt: skip
    assert nobody_fit == pytest.approx(0.5 * (1 / 6) * 6000.0)


def test_a_child_near_its_parents_keeps_its_clearance_or_is_not_born() -> None:
    occupied = [(0.0, 0.0), (1.0, 0.0)]
    for seed in range(50):
        spot = near_point(0.5, 0.0, occupied, random.Random(seed), radius=2.0, clearance=0.7)
        assert spot is not None and spot.clear
        assert math.hypot(spot.x - 0.5, spot.y) <= 2.0
        assert min(math.hypot(spot.x - x, spot.y - y) for x, y in occupied) >= 0.7
    crowded = [(x * 0.3, y * 0.3) for x in range(-10, 11) for y in range(-10, 11)]
    assert near_point(0.0, 0.0, crowded, random.Random(1), radius=2.0, clearance=0.7) is None
