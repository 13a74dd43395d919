"""The thread evaluator: a batch of evaluations on threads of this process.

MuJoCo's Python bindings release the GIL while ``mj_step`` runs, and so does the compiled
loop that steps a CPG's planned ticks (`simulation.compiled_ticks`); an evaluation spends most
of its time there (`World.step` leaves it only for pose samples and the like), so evaluations
on two threads run side by side while each one's Python takes its turn. Against worker
processes nothing is pickled or started (no imports per worker, no forkserver), the process
holds one copy of the imported modules and of each body's compiled world
(`evaluation._body_world`: the threads share the cache), and the results are those of the
other evaluators bit for bit, since an evaluation is a pure function of its inputs.

The interpreter's switch interval stays as it is (5 ms): measured at 0.2 ms, the thread
evaluator's throughput was the same within 1 % (`bench/RESULTS.md`).

What it cannot do is stop one evaluation: a thread cannot be killed, so there is no
per-evaluation ``timeout`` and no retry, and a robot that crashes MuJoCo takes the process
with it (as with ``serial``). ``process`` and ``dask`` are for that.
"""

from __future__ import annotations

import os
import queue
import threading
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from .evaluation import Evaluation, SimulationSettings, evaluate
from .evaluators import EvaluateFunction, Evaluator, safe_evaluate

__all__ = ["ThreadEvaluator"]


@dataclass
class _Batch:
    """One `ThreadEvaluator.evaluate_many` call: where its evaluations go, and whether its
    caller has gone (then the jobs not yet started are dropped)."""

    done: queue.SimpleQueue[tuple[int, Evaluation | BaseException]] = field(
        default_factory=queue.SimpleQueue
    )
    abandoned: bool = False


class ThreadEvaluator(Evaluator):
    """Evaluations on ``workers`` threads of this process (default: one per core).

    The threads are started with the first batch and kept until `close`. Each takes the next
    job of the batch when it finishes one; the caller's thread receives the evaluations as
    they finish and calls ``progress`` with them, so it is the only one that stores results.
    A Ctrl-C while a batch runs leaves `evaluate_many` at once; the evaluations in flight
    end in the background and are dropped (the threads are daemons: they never hold up the
    process's exit).
    """

    def __init__(self, workers: int | None = None, *, function: EvaluateFunction = evaluate):
        if workers is not None and workers < 1:
            raise ValueError(f"workers must be at least 1, got {workers}")
        self.size = workers or os.cpu_count() or 1
        self.function = function
        self._jobs: queue.SimpleQueue[tuple[_Batch, int, str, SimulationSettings] | None] = (
            queue.SimpleQueue()
        )
        self._threads: list[threading.Thread] = []
        self._busy = False  # a batch was left with evaluations in flight

    def _work(self) -> None:
        while True:
            item = self._jobs.get()
            if item is None:
                return
            batch, index, job, settings = item
            if batch.abandoned:
                continue
            result: Evaluation | BaseException
            try:
                result = safe_evaluate(self.function, job, settings)
            except BaseException as exc:  # e.g. SystemExit: re-raised in the caller's thread
                result = exc
            batch.done.put((index, result))

    def evaluate_many(
        self,
        jobs: Sequence[str],
        settings: SimulationSettings,
        progress: Callable[[int, Evaluation], None] | None = None,
    ) -> list[Evaluation]:
        results: list[Evaluation | None] = [None] * len(jobs)
        while len(self._threads) < min(self.size, len(jobs)):
            thread = threading.Thread(
                target=self._work, name=f"evaluation-{len(self._threads)}", daemon=True
            )
            thread.start()
            self._threads.append(thread)
        batch = _Batch()
        for index, job in enumerate(jobs):
            self._jobs.put((batch, index, job, settings))
        try:
            self._receive(batch, len(jobs), results, progress)
        except BaseException:
            batch.abandoned = True
            self._busy = True
            raise
        return [r for r in results if r is not None]

    @staticmethod
    def _receive(
        batch: _Batch,
        count: int,
        results: list[Evaluation | None],
        progress: Callable[[int, Evaluation], None] | None,
    ) -> None:
        """The batch's ``count`` evaluations into ``results``, ``progress`` called on each."""
        for _ in range(count):
            index, result = batch.done.get()
            if isinstance(result, BaseException):
                raise result
            results[index] = result
            if progress is not None:
                progress(index, result)

    def close(self) -> None:
        """Stop the threads: at once when idle; after a batch that was left (Ctrl-C), the
        ones still evaluating stop when their evaluation ends, unwaited for."""
        for _ in self._threads:
            self._jobs.put(None)
        if not self._busy:
            for thread in self._threads:
                thread.join()
        self._threads = []
        self._busy = False
