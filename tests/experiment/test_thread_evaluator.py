"""The thread evaluator: the serial and process evaluations bit for bit, results received in
the caller's thread, a batch left at once on Ctrl-C; and the helpers that make evaluations
safe to run on threads (the shared body-world cache, warnings silenced by several threads)."""

from __future__ import annotations

import threading
import warnings
from pathlib import Path

import pytest
from test_evaluators import FOLDED

from pyrevolve.experiment import evaluation
from pyrevolve.experiment.config import ExperimentError, parse_experiment
from pyrevolve.experiment.evaluation import Evaluation, SimulationSettings
from pyrevolve.experiment.evaluators import ProcessEvaluator, SerialEvaluator, make_evaluator
from pyrevolve.experiment.thread_evaluator import ThreadEvaluator
from pyrevolve.util.shared_state import warnings_ignored

ROOT = Path(__file__).resolve().parents[2]
SETTINGS = SimulationSettings(
    world=str(ROOT / "worlds" / "plane.world"),
    model_path=(str(ROOT / "models"),),
    evaluation_time=1.0,
    grace_time=0.25,
)


def batch() -> list[str]:
    """Different bodies, each twice (so two threads fork one body world at once), a robot
    whose parts intersect (rejected) and one that does not load (failed)."""
    folder = ROOT / "robots" / "revolve2"
    bodies = [(folder / f"{name}.yaml").read_text() for name in ("spider", "snake", "gecko")]
    return [*bodies, *bodies, FOLDED, "id: broken\nbody: {type: NoSuchModule}\n"]


def comparable(results: list[Evaluation]) -> list[dict]:
    return [r.to_dict() | {"seconds": 0.0} for r in results]


def test_threads_give_the_serial_and_process_evaluations_bit_for_bit() -> None:
    jobs = batch()
    evaluation._body_worlds.clear()
    serial = comparable(SerialEvaluator().evaluate_many(jobs, SETTINGS))
    assert [r["status"] for r in serial] == ["ok"] * 6 + ["rejected", "failed"]
    assert serial[:3] == serial[3:6]  # the second of each body forked the cached world
    assert len({r["fitness"] for r in serial[:3]}) == 3
    evaluation._body_worlds.clear()
    with ThreadEvaluator(3) as threads:  # every body built on the threads at once...
        assert comparable(threads.evaluate_many(jobs, SETTINGS)) == serial
        assert comparable(threads.evaluate_many(jobs, SETTINGS)) == serial  # ...then forked
    with ProcessEvaluator(2) as pool:
        assert comparable(pool.evaluate_many(jobs, SETTINGS)) == serial


def length(job: str, settings: SimulationSettings) -> Evaluation:
    """Fitness = the job's length."""
    if job == "raise":
        raise RuntimeError("broken robot")
    if job == "exit":
        raise SystemExit(3)
    return Evaluation(float(len(job)), "ok")


def test_results_come_to_the_callers_thread_in_any_order_and_return_in_job_order() -> None:
    jobs = ["a", "bbb", "raise", "cc", "dddd"]
    seen: list[tuple[int, int]] = []
    with make_evaluator("thread", workers=2, function=length, max_attempts=3) as threads:
        assert isinstance(threads, ThreadEvaluator) and threads.size == 2
        results = threads.evaluate_many(jobs, SETTINGS, lambda i, e: seen.append((i, _me())))
        assert [r.fitness for r in results] == [1.0, 3.0, None, 2.0, 4.0]
        assert results[2].status == "failed" and "broken robot" in results[2].message
        assert sorted(i for i, _ in seen) == list(range(5))
        assert {thread for _, thread in seen} == {_me()}  # progress: in the caller's thread
        with pytest.raises(SystemExit):  # not an individual's failure: the caller's to handle
            threads.evaluate_many(["exit"], SETTINGS)
        assert threads.evaluate_many([], SETTINGS) == []
    with pytest.raises(ValueError, match="workers"):
        ThreadEvaluator(0)


def _me() -> int:
    return threading.get_ident()


def test_a_batch_left_by_its_caller_drops_its_jobs_and_close_does_not_wait() -> None:
    stuck, release = threading.Event(), threading.Event()
    started: list[str] = []

    def function(job: str, settings: SimulationSettings) -> Evaluation:
        started.append(job)
        if job == "stuck":
            stuck.wait()
        elif job != "first":
            release.wait()  # the jobs after the first wait until the caller has gone
        return Evaluation(1.0, "ok")

    def interrupt(index: int, result: Evaluation) -> None:
        raise KeyboardInterrupt  # what Ctrl-C raises in the caller's thread

    jobs = ["stuck", "first", *(f"job{i}" for i in range(10))]
    evaluator = ThreadEvaluator(2, function=function)
    with pytest.raises(KeyboardInterrupt):
        evaluator.evaluate_many(jobs, SETTINGS, interrupt)
    threads = list(evaluator._threads)
    release.set()
    closer = threading.Thread(target=evaluator.close)
    closer.start()
    closer.join(timeout=60)  # a guard against a hang, not a speed limit
    assert not closer.is_alive()  # it did not wait for the evaluation still in flight
    assert threads[0].is_alive() or threads[1].is_alive()
    stuck.set()
    for thread in threads:
        thread.join()
    # the one job the free thread may have taken before the caller left, and no other
    assert set(started) <= {"stuck", "first", "job0"} and {"stuck", "first"} <= set(started)


def test_warnings_silenced_by_overlapping_threads_come_back_as_they_were() -> None:
    a_in, b_in, a_out = threading.Event(), threading.Event(), threading.Event()
    caught: dict[str, list] = {}

    def first() -> None:
        with warnings_ignored():
            a_in.set()
            b_in.wait()
        a_out.set()

    def second() -> None:
        a_in.wait()
        with warnings_ignored():
            b_in.set()
            a_out.wait()  # A left before B: still silenced for B
            with warnings.catch_warnings(record=True) as inside:
                warnings.warn("inside", UserWarning, stacklevel=1)
            caught["inside"] = inside

    with warnings.catch_warnings():
        warnings.simplefilter("always")
        before = list(warnings.filters)
        threads = [threading.Thread(target=first), threading.Thread(target=second)]
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join()
        assert warnings.filters == before  # the overlap left no "ignore" behind
        with pytest.warns(UserWarning, match="after"):
            warnings.warn("after", UserWarning, stacklevel=1)
    assert caught["inside"] == []  # B was still silenced after A had left


def test_experiment_files_take_the_thread_evaluator_for_offline_runs_only() -> None:
    config = parse_experiment({"evaluator": {"type": "thread", "workers": 2}})
    assert config.evaluator.type == "thread" and config.evaluator.workers == 2
    with pytest.raises(ExperimentError, match=r"evaluator\.type: unknown 'threads'"):
        parse_experiment({"evaluator": {"type": "threads"}})
    with pytest.raises(ExperimentError, match=r"evaluator\.type: 'thread'.*online"):
        parse_experiment({"evaluator": {"type": "thread"}, "online": {}})
    with pytest.raises(ExperimentError, match=r"learning\.device: 'warp'.*'process'"):
        parse_experiment(
            {"evaluator": {"type": "thread"}, "learning": {"type": "cmaes", "device": "warp"}}
        )


def test_learners_start_their_body_world_one_thread_at_a_time(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    from pyrevolve.experiment.learning import _Setup
    from pyrevolve.simulation.world import World

    spider = (ROOT / "robots" / "revolve2" / "spider.yaml").read_text()
    evaluation._body_worlds.clear()
    held: list[bool] = []
    plugins = World.plugins

    def watched(world: World, name: str) -> list:
        # the body world starts its plugins when first asked (a template): under its lock
        bodies = [b for b in evaluation._body_worlds.values() if b.world is world]
        held.extend(b.forking.locked() for b in bodies)
        return plugins(world, name)

    monkeypatch.setattr(World, "plugins", watched)
    setups = [_Setup(spider, SETTINGS) for _ in range(2)]
    assert held == [True, True]
    assert setups[0].controller is setups[1].controller  # one controller: started once
