"""k-nearest-neighbour novelty with a novelty archive, and the scores selection compares:
novelty alone, the Pareto dominance count on (fitness, novelty), or a weighted sum of both
min–max scaled; hand-derivable numbers throughout."""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace
from typing import Any

import pytest

from pyrevolve.experiment.storage import StoredIndividual
from pyrevolve.quality_diversity.novelty import Novelty
from pyrevolve.quality_diversity.revolve2_novelty import body_histogram, transport_work
from pyrevolve.quality_diversity.settings import parse_novelty
from pyrevolve.revolve_bot import RevolveBot

ROOT = Path(__file__).resolve().parents[2]
LIMBS = {1: 0.0, 2: 0.1, 3: 0.5, 4: 1.0, 5: 0.45}
FITNESS = {1: 1.0, 2: 0.0, 3: 0.5, 4: 0.0, 5: 0.2}


def row(i: int, generation: int = 0) -> Any:
    return StoredIndividual(
        i, generation, "", "", (), FITNESS[i], "ok", "", {}, {"limbs": LIMBS[i]}, 0.0
    )


def novelty(**settings: Any) -> Novelty:
    return Novelty(parse_novelty({"measures": ["limbs"], **settings}), row)


def test_novelty_is_the_mean_distance_to_the_k_nearest_and_the_most_novel_join_the_archive() -> (
    None
):
    state = novelty(k=1, archive_add=2)
    state.rank([1, 2, 3, 4], [1, 2, 3, 4])
    assert state.novelty == pytest.approx({1: 0.1, 2: 0.1, 3: 0.4, 4: 0.5})
    assert state.archive == [3, 4]
    state.rank([1, 2, 5], [5])  # 5 (0.45) is near 3, which the archive keeps
    assert state.novelty[5] == pytest.approx(0.05)
    assert state.archive == [3, 4, 5]
    wide = novelty(k=2)
    wide.rank([1, 2, 3, 4], [])
    assert wide.novelty == pytest.approx({1: 0.3, 2: 0.25, 3: 0.45, 4: 0.7})
    assert wide.archive == []


def test_pareto_counts_whom_each_dominates_on_fitness_and_novelty() -> None:
    state = novelty(k=1, combine="pareto")
    state.rank([1, 2, 3, 4], [])
    # 1 (f 1, n .1) dominates 2 (0, .1); 3 (.5, .4) dominates 2; 4 (0, .5) dominates 2
    assert state.scores == {1: 1, 2: 0, 3: 1, 4: 1}


def test_the_weighted_sum_scales_both_over_the_pool() -> None:
    state = novelty(k=1, combine="weighted", weight=0.25)
    state.rank([1, 2, 3, 4], [])
    # fitness scaled 1, 0, .5, 0; novelty (.1, .1, .4, .5) scaled 0, 0, .75, 1
    assert state.scores == pytest.approx({1: 0.75, 2: 0.0, 3: 0.25 * 0.75 + 0.375, 4: 0.25})


def test_a_replay_of_the_stored_generations_gives_the_same_archive_and_scores() -> None:
    live = novelty(k=1, archive_add=1)
    live.rank([1, 2, 3, 4], [1, 2, 3, 4])
    live.rank([3, 4, 5], [5])
    generations = [
        SimpleNamespace(number=0, members=[3, 4]),
        SimpleNamespace(number=1, members=[4, 5]),
    ]
    replayed = novelty(k=1, archive_add=1)
    replayed.replay(generations, [row(1), row(2), row(3), row(4), row(5, 1)])
    assert (replayed.archive, replayed.scores) == (live.archive, live.scores)


def bot_of(phenotype: str) -> RevolveBot:
    bot = RevolveBot()
    bot.load_yaml(phenotype)
    return bot


def test_revolve2s_distance_lets_the_lower_id_supply() -> None:
    bodies = {}
    for i, name in ((7, "spider"), (3, "snake")):
        bot = RevolveBot()
        bot.load_file(ROOT / "robots" / "revolve2" / f"{name}.yaml")
        bodies[i] = SimpleNamespace(id=i, fitness=0.0, phenotype=bot.to_yaml())
    state = Novelty(parse_novelty({"metric": "revolve2", "bins": 8}), bodies.get)
    state.rank([3, 7], [])
    hist = {i: body_histogram(bot_of(b.phenotype), 8) for i, b in bodies.items()}
    assert state.novelty[7] == state.novelty[3] == transport_work(hist[3], hist[7]) > 0
