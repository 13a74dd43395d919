"""Evaluators: run many robot evaluations, serially, on threads or on worker processes.

Every evaluator takes a list of jobs (robot YAML texts) and returns their `Evaluation`s in
the same order. The process evaluator gives each worker one job at a time and watches it: a
worker that dies (a crash in native code, `os._exit`, SIGKILL) or that takes longer than the
per-evaluation wall-clock timeout is killed and replaced, and the job is retried; after
``max_attempts`` failed attempts the job's evaluation is ``status="failed"``. Because an
evaluation is a pure function of its inputs, the results do not depend on the evaluator or
the number of workers.

Failures of the evaluation machinery are not failures of the individual: when the workers
cannot run at all (a process pool whose workers never start, a Dask cluster that is gone),
`evaluate_many` raises `ClusterUnavailable` instead of returning failed evaluations, so
nothing is stored for the individuals it did not evaluate and a rerun evaluates them.
"""

from __future__ import annotations

import abc
import contextlib
import gc
import multiprocessing
import os
import signal
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from multiprocessing.connection import Connection, wait
from typing import Any

from ..errors import RevolveError
from ..simulation import compiled_ticks
from .evaluation import Evaluation, SimulationSettings, evaluate

__all__ = [
    "ClusterUnavailable",
    "Evaluator",
    "ProcessEvaluator",
    "SerialEvaluator",
    "make_evaluator",
]

EvaluateFunction = Callable[[str, SimulationSettings], Evaluation]


class ClusterUnavailable(RevolveError, RuntimeError):
    """The workers cannot evaluate anything (a pool that cannot start, a Dask cluster with no
    scheduler or no workers for longer than the evaluator's ``cluster_wait``): an
    infrastructure failure, never recorded as an individual's failure. The evaluations that
    finished before it were reported through ``progress``; the others were not."""


def safe_evaluate(function: EvaluateFunction, job: str, settings: SimulationSettings) -> Evaluation:
    """``function(job, settings)``, with an exception turned into a failed evaluation: one
    broken robot must not stop an experiment."""
    try:
        return function(job, settings)
    except Exception as exc:  # a broken robot is a failed evaluation, not a failed experiment
        return Evaluation(None, "failed", message=f"{type(exc).__name__}: {exc}")


class Evaluator(abc.ABC):
    """Base: ``evaluate_many(jobs, settings) -> evaluations`` (same order)."""

    @abc.abstractmethod
    def evaluate_many(
        self,
        jobs: Sequence[str],
        settings: SimulationSettings,
        progress: Callable[[int, Evaluation], None] | None = None,
    ) -> list[Evaluation]:
        """Evaluate every job; ``progress(index, evaluation)`` is called as each finishes."""

    def close(self) -> None:  # noqa: B027 (a no-op by default: not every evaluator has workers)
        """Stop any workers."""

    def __enter__(self) -> Evaluator:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class SerialEvaluator(Evaluator):
    """Evaluations one after the other in this process."""

    def __init__(self, function: EvaluateFunction = evaluate):
        self.function = function

    def evaluate_many(
        self,
        jobs: Sequence[str],
        settings: SimulationSettings,
        progress: Callable[[int, Evaluation], None] | None = None,
    ) -> list[Evaluation]:
        results = []
        for index, job in enumerate(jobs):
            result = safe_evaluate(self.function, job, settings)
            results.append(result)
            if progress is not None:
                progress(index, result)
        return results


_READY = "ready"
_STARTUP_TIMEOUT = 300.0  # seconds a new worker may take to import what it needs


def _worker_main(connection: Connection, function: EvaluateFunction) -> None:
    """A worker process: say it is ready (its imports done, so they do not count against an
    evaluation's timeout), then receive (job, settings) and send back the evaluation, until
    None."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the main process's to handle
    compiled_ticks.available()  # the compiled step loop loaded (numba) before any timeout runs
    connection.send(_READY)
    first = True
    while True:
        try:
            message = connection.recv()
        except EOFError:
            return
        if message is None:
            return
        job, settings = message
        connection.send(safe_evaluate(function, job, settings))
        if first:
            _freeze_long_lived()
            first = False


def _freeze_long_lived() -> None:
    """After a worker's first evaluation (its imports done, its caches started): collect the
    garbage, then leave everything alive out of the garbage collector's later passes. Its
    full passes otherwise walk the ~100,000 objects of the imported modules, about 1 ms of
    every evaluation on average; the objects an evaluation makes are collected as before."""
    gc.collect()
    gc.freeze()


@dataclass
class _Worker:
    process: multiprocessing.process.BaseProcess
    connection: Connection
    job: int | None = None
    started: float = 0.0
    ready: bool = False
    created: float = 0.0


class ProcessEvaluator(Evaluator):
    """Evaluations on ``workers`` processes (default: all cores), with per-evaluation timeouts
    and retries for crashed or hung workers."""

    def __init__(
        self,
        workers: int | None = None,
        *,
        timeout: float = 600.0,
        max_attempts: int = 3,
        function: EvaluateFunction = evaluate,
        start_method: str = "forkserver",
    ):
        if workers is not None and workers < 1:
            raise ValueError(f"workers must be at least 1, got {workers}")
        if not timeout > 0:
            raise ValueError(f"timeout must be positive, got {timeout}")
        self.size = workers or os.cpu_count() or 1
        self.timeout = timeout
        self.max_attempts = max_attempts
        self.function = function
        self.context = multiprocessing.get_context(start_method)
        self.workers: list[_Worker] = []
        self.replaced = 0  # workers killed or lost and started again
        self.startup_failures = 0  # in a row: reset when a worker gets ready

    def _start_worker(self) -> _Worker:
        try:
            parent, child = self.context.Pipe()
            process = self.context.Process(
                target=_worker_main, args=(child, self.function), daemon=True
            )
            process.start()
        except OSError as exc:  # no processes or file descriptors left, no forkserver
            raise ClusterUnavailable(
                f"cannot start evaluation worker processes: {exc.strerror or exc}"
            ) from None
        child.close()
        return _Worker(process, parent, created=time.monotonic())

    def _stop_worker(self, worker: _Worker) -> None:
        if worker.process.is_alive():
            worker.process.kill()
        worker.process.join(timeout=5)
        worker.connection.close()

    def evaluate_many(
        self,
        jobs: Sequence[str],
        settings: SimulationSettings,
        progress: Callable[[int, Evaluation], None] | None = None,
    ) -> list[Evaluation]:
        results: list[Evaluation | None] = [None] * len(jobs)
        attempts = [0] * len(jobs)
        pending = list(range(len(jobs)))[::-1]  # a stack: pop() gives the lowest index
        while len(self.workers) < min(self.size, max(1, len(jobs))):
            self.workers.append(self._start_worker())
        done = 0

        def finish(index: int, result: Evaluation) -> None:
            nonlocal done
            results[index] = result
            done += 1
            if progress is not None:
                progress(index, result)

        def fail(index: int, reason: str) -> None:
            attempts[index] += 1
            if attempts[index] >= self.max_attempts:
                finish(
                    index,
                    Evaluation(None, "failed", message=f"{reason} ({attempts[index]} attempts)"),
                )
            else:
                pending.append(index)

        while done < len(jobs):
            for worker in self.workers:
                if worker.ready and worker.job is None and pending:
                    index = pending.pop()
                    worker.job, worker.started = index, time.monotonic()
                    worker.connection.send((jobs[index], settings))
            watched = [w for w in self.workers if w.job is not None or not w.ready]
            deadline = min(
                w.started + self.timeout if w.ready else w.created + _STARTUP_TIMEOUT
                for w in watched
            )
            ready = wait(
                [w.connection for w in watched] + [w.process.sentinel for w in watched],
                timeout=max(0.0, deadline - time.monotonic()),
            )
            now = time.monotonic()
            for i, worker in enumerate(self.workers):
                if not worker.ready:
                    self.workers[i] = self._starting(worker, ready, now)
                    continue
                if worker.job is None:
                    continue
                index = worker.job
                if worker.connection in ready:
                    try:
                        result = worker.connection.recv()
                    except (EOFError, OSError):
                        result = None
                    if result is not None:
                        worker.job = None
                        finish(index, result)
                        continue
                if worker.process.sentinel in ready or not worker.process.is_alive():
                    reason = f"worker process died (exit code {worker.process.exitcode})"
                elif now - worker.started >= self.timeout:
                    reason = f"evaluation took longer than {self.timeout:g} s"
                else:
                    continue
                self._stop_worker(worker)
                self.workers[i] = self._start_worker()
                self.replaced += 1
                fail(index, reason)
        return [r for r in results if r is not None]

    def _starting(self, worker: _Worker, ready: list[Any], now: float) -> _Worker:
        """A worker not yet ready: marked ready when it says so; one that died or hangs while
        starting is replaced, and a pool whose workers keep failing to start gives up."""
        if worker.connection in ready:
            with contextlib.suppress(EOFError, OSError):
                if worker.connection.recv() == _READY:
                    worker.ready = True
                    self.startup_failures = 0
                    return worker
        elif worker.process.is_alive() and now - worker.created < _STARTUP_TIMEOUT:
            return worker
        self._stop_worker(worker)
        self.startup_failures += 1
        if self.startup_failures > 3 * self.size:
            # a pool that cannot start is not the individuals' failure: nothing is recorded
            # for the jobs not yet evaluated, and a rerun evaluates them
            raise ClusterUnavailable(
                f"evaluation worker processes keep failing to start (last exit code "
                f"{worker.process.exitcode}); see their output above"
            )
        return self._start_worker()

    def close(self) -> None:
        for worker in self.workers:
            with contextlib.suppress(OSError, BrokenPipeError):
                worker.connection.send(None)
        for worker in self.workers:
            worker.process.join(timeout=2)
            self._stop_worker(worker)
        self.workers = []


def make_evaluator(
    kind: str, *, workers: int | None = None, timeout: float = 600.0, **options: Any
) -> Evaluator:
    """``serial``, ``thread``, ``process`` or ``dask`` (``address=`` a scheduler, none: a
    local cluster; ``cluster_wait=`` seconds to wait for a lost cluster). ``serial`` and
    ``thread`` cannot stop an evaluation: they take no ``timeout`` nor ``max_attempts``."""
    if kind in ("serial", "thread"):
        options.pop("max_attempts", None)
        options.pop("address", None)
        options.pop("cluster_wait", None)
        if kind == "serial":
            return SerialEvaluator(**options)
        from .thread_evaluator import ThreadEvaluator

        return ThreadEvaluator(workers, **options)
    if kind == "process":
        options.pop("address", None)
        options.pop("cluster_wait", None)
        return ProcessEvaluator(workers, timeout=timeout, **options)
    if kind == "dask":
        from .dask_evaluator import DaskEvaluator

        return DaskEvaluator(
            options.pop("address", None), workers=workers, timeout=timeout, **options
        )
    raise ValueError(f"unknown evaluator {kind!r} (serial, thread, process, dask)")
