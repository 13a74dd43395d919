"""A worker process leaves what is alive after its first evaluation (its imports, its caches)
out of the garbage collector's later passes, and still frees what later evaluations leave."""

from __future__ import annotations

import gc
import weakref

from pyrevolve.experiment.evaluation import Evaluation, SimulationSettings
from pyrevolve.experiment.evaluators import ProcessEvaluator


class _Cycle:
    def __init__(self) -> None:
        self.me = self


def frozen_objects(job: str, settings: SimulationSettings) -> Evaluation:
    """Fitness: the objects the worker's collector leaves alone; message: whether the cycles
    this evaluation leaves are still collected (whichever collection, automatic or this one,
    finds them: how many an automatic one took first depends on the allocations before)."""
    cycles = [weakref.ref(_Cycle()) for _ in range(100)]
    gc.collect()
    return Evaluation(
        float(gc.get_freeze_count()), "ok", message=str(all(c() is None for c in cycles))
    )


def test_a_worker_freezes_what_its_first_evaluation_left_alive() -> None:
    with ProcessEvaluator(1, function=frozen_objects) as pool:
        first, second, third = pool.evaluate_many(["a", "b", "c"], SimulationSettings())
    assert first.fitness is not None and first.fitness < 1000  # before: nothing is frozen
    assert second.fitness is not None and second.fitness > 10_000  # the imported modules
    assert third.fitness == second.fitness  # frozen once, after the first evaluation only
    assert first.message == second.message == third.message == "True"
