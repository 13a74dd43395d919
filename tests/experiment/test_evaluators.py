"""Evaluators: same results everywhere; crashed and hung workers are replaced and retried."""

from __future__ import annotations

import os
import time
from pathlib import Path

import pytest
from faulty import fake

from pyrevolve.experiment.evaluation import SimulationSettings, evaluate
from pyrevolve.experiment.evaluators import ProcessEvaluator, SerialEvaluator

ROOT = Path(__file__).resolve().parents[2]
SETTINGS = SimulationSettings(
    world=str(ROOT / "worlds" / "plane.world"),
    model_path=(str(ROOT / "models"),),
    evaluation_time=3.0,
)


def robots() -> list[str]:
    names = ("spider.yaml", "snake.yaml", "gecko.yaml", "Single_link.yaml")
    return [(ROOT / "experiments" / "examples" / "yaml" / n).read_text() for n in names]


FOLDED = """id: folded
body:
  id: core
  type: Core
  children:
    1:
      id: b1
      type: FixedBrick
      children:
        2:
          id: b2
          type: FixedBrick
          children:
            2:
              id: b3
              type: FixedBrick
              children:
                2: {id: b4, type: FixedBrick}
"""  # a robot whose parts intersect


def test_serial_and_process_evaluators_give_identical_results() -> None:
    jobs = robots()
    serial = SerialEvaluator().evaluate_many(jobs, SETTINGS)
    with ProcessEvaluator(2) as pool:
        parallel = pool.evaluate_many(jobs, SETTINGS)
    assert [e.fitness for e in serial] == [e.fitness for e in parallel]
    assert [e.final_position for e in serial] == [e.final_position for e in parallel]
    assert all(e.status == "ok" for e in serial)


def test_crashing_and_hanging_jobs_are_retried_then_failed(tmp_path: Path) -> None:
    jobs = ["a", "crash", "bbb", "hang", f"flaky:{tmp_path / 'mark'}", "raise", "cc"]
    seen = []
    start = time.monotonic()
    with ProcessEvaluator(2, timeout=1.0, function=fake) as pool:
        results = pool.evaluate_many(jobs, SETTINGS, progress=lambda i, e: seen.append(i))
        assert pool.replaced >= 3 + 3 + 1  # crash ×3, hang ×3, flaky ×1
    assert time.monotonic() - start < 30
    assert [r.status for r in results] == ["ok", "failed", "ok", "failed", "ok", "failed", "ok"]
    assert results[0].fitness == 1.0 and results[2].fitness == 3.0 and results[6].fitness == 2.0
    assert "died" in results[1].message and "3 attempts" in results[1].message
    assert "longer than 1 s" in results[3].message
    assert results[4].fitness == len(jobs[4])  # crashed once, then succeeded
    assert "broken robot" in results[5].message
    assert sorted(seen) == list(range(len(jobs)))


def test_an_evaluation_is_a_pure_function_of_its_inputs() -> None:
    job = robots()[0]
    first, second = evaluate(job, SETTINGS), evaluate(job, SETTINGS)
    assert first.fitness == second.fitness and first.behaviour == second.behaviour
    assert first.fitness is not None and first.fitness > 0


def test_intersecting_robots_are_rejected_before_simulation() -> None:
    result = evaluate(FOLDED, SETTINGS)
    assert result.status == "rejected" and result.fitness is None


def test_bad_evaluator_arguments() -> None:
    with pytest.raises(ValueError, match="workers"):
        ProcessEvaluator(0)
    with pytest.raises(ValueError, match="timeout"):
        ProcessEvaluator(1, timeout=0)


def test_dask_local_cluster_gives_the_same_results_as_the_process_pool() -> None:
    pytest.importorskip("dask.distributed")
    from pyrevolve.experiment.dask_evaluator import DaskEvaluator

    jobs = robots()[:3]
    with ProcessEvaluator(2) as pool:
        expected = pool.evaluate_many(jobs, SETTINGS)
    with DaskEvaluator(workers=2) as cluster:
        got = cluster.evaluate_many(jobs, SETTINGS)
    assert [e.fitness for e in got] == [e.fitness for e in expected]
    assert [e.final_position for e in got] == [e.final_position for e in expected]


def test_a_cached_body_gives_the_same_evaluation_as_a_fresh_build() -> None:
    from pyrevolve.experiment import evaluation
    from pyrevolve.revolve_bot import RevolveBot

    spider = robots()[0]
    other = RevolveBot()
    other.load_yaml(spider)
    other._id = "other"
    other.brain.weights = [0.25 + 0.5 * (i % 2) for i in range(len(other.brain.weights))]
    evaluation._body_worlds.clear()
    fresh = evaluate(other.to_yaml(), SETTINGS)  # builds the body's world from this robot
    assert len(evaluation._body_worlds) == 1
    evaluation._body_worlds.clear()
    evaluate(spider, SETTINGS)  # builds it from spider's brain...
    cached = evaluate(other.to_yaml(), SETTINGS)  # ...and other's evaluation forks it
    assert len(evaluation._body_worlds) == 1
    assert cached.to_dict() | {"seconds": 0} == fresh.to_dict() | {"seconds": 0}
    assert cached.fitness != evaluate(spider, SETTINGS).fitness


def test_evaluation_worlds_without_visuals_simulate_the_same(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    import functools

    from pyrevolve.experiment import evaluation

    def visual_geoms() -> list[str]:
        (world,) = {id(e.world): e.world for e in evaluation._body_worlds.values()}.values()
        assert world is not None
        return [g.name for g in world.spec.geoms if g.name.endswith("_visual")]

    job = robots()[2]  # gecko
    evaluation._body_worlds.clear()
    lean = evaluate(job, SETTINGS)
    assert not visual_geoms()
    evaluation._body_worlds.clear()
    with_visuals = functools.partial(evaluation._scene_world, visuals=True)
    monkeypatch.setattr(evaluation, "_scene_world", with_visuals)  # what a body's world is
    full = evaluate(job, SETTINGS)
    assert visual_geoms()
    evaluation._body_worlds.clear()
    assert full.to_dict() | {"seconds": 0} == lean.to_dict() | {"seconds": 0}


SPAWN = "spawn"  # a fresh interpreter with this test's environment (forkserver keeps its own)


def test_a_workers_start_does_not_count_against_the_timeout(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    from slow_start import quick

    monkeypatch.setenv("SLOW_START_PARENT", str(os.getpid()))
    monkeypatch.setenv("SLOW_START", "1.5")  # each worker takes 1.5 s to import its function
    with ProcessEvaluator(2, timeout=1.0, function=quick, start_method=SPAWN) as pool:
        results = pool.evaluate_many(["a", "bb", "ccc"], SETTINGS)
        assert pool.replaced == 0
    assert [(r.status, r.fitness) for r in results] == [("ok", 1.0), ("ok", 2.0), ("ok", 3.0)]


def test_workers_that_cannot_start_stop_the_evaluation_with_a_clear_error(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    from slow_start import quick

    monkeypatch.setenv("SLOW_START_PARENT", str(os.getpid()))
    monkeypatch.setenv("SLOW_START", "exit")
    with (
        ProcessEvaluator(2, timeout=1.0, function=quick, start_method=SPAWN) as pool,
        pytest.raises(RuntimeError, match=r"keep failing to start \(last exit code 3\)"),
    ):
        pool.evaluate_many(["a"], SETTINGS)
