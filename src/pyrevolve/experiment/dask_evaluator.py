"""The Dask evaluator: evaluations on a `dask.distributed` cluster.

Without an address it starts a `LocalCluster` (one single-threaded worker process per core);
with one (``tcp://host:8786``) it uses that scheduler, e.g. a SLURM cluster started with
``dask-jobqueue`` (README, "Evaluating on a cluster"). Results equal those of the other
evaluators because an evaluation is a pure function of its inputs.

Each Dask worker thread evaluates in a process of its own, a one-worker `ProcessEvaluator`
kept for the whole run (so a body's compiled world is cached there as usual). That keeps the
two kinds of failure apart:

* The individual's, returned as ``status="failed"`` evaluations exactly as the process
  evaluator gives them: the robot does not build or its simulation diverges; the evaluation
  crashes its process, or runs longer than ``timeout``, ``max_attempts`` times. The timeout
  counts from when the evaluation starts in that process on the worker: time in the
  scheduler's queue, a worker's start-up, a lost cluster do not count. A crashing robot kills
  only that process, never the Dask worker, so it cannot take other evaluations with it.
* The infrastructure's, never returned as an evaluation: a Dask worker lost (Dask reruns its
  tasks on the others), the scheduler lost or the client disconnected (the unfinished
  evaluations are submitted again once it is back), a cluster without workers. While there is
  no scheduler or no worker the evaluator waits; after ``cluster_wait`` seconds without one it
  raises `ClusterUnavailable`. Workers that cannot evaluate at all (pyrevolve missing, their
  evaluation processes cannot start) or that keep dying under one evaluation raise it at once.
"""

from __future__ import annotations

import concurrent.futures
import contextlib
import logging
import multiprocessing
import threading
import time
import uuid
from collections import OrderedDict
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from .evaluation import Evaluation, SimulationSettings, evaluate
from .evaluators import ClusterUnavailable, EvaluateFunction, Evaluator, ProcessEvaluator

__all__ = ["DaskEvaluator"]

_HEALTH_INTERVAL = 1.0  # seconds between asking the scheduler how many workers it has
_RESULT_TIMEOUT = 30.0  # seconds to fetch a finished evaluation from its worker
_FETCH_CANCEL_WAIT = 2.0  # seconds a stopping run waits for its cancelled fetches to end
_PENDING = object()  # a fetch still under way

_local = threading.local()  # on a worker: each task thread's evaluation processes, by run
_POOLS_PER_THREAD = 2


def _evaluate_on_worker(
    run: str,
    function: EvaluateFunction,
    job: str,
    settings: SimulationSettings,
    timeout: float,
    max_attempts: int,
) -> Evaluation:
    """The Dask task: ``job`` evaluated by this worker thread's evaluation process for the
    run ``run`` (started by its first task here; a few runs may share a cluster)."""
    pools: OrderedDict[str, ProcessEvaluator] = _local.__dict__.setdefault("pools", OrderedDict())
    pool = pools.get(run)
    if pool is None:
        while len(pools) >= _POOLS_PER_THREAD:
            pools.popitem(last=False)[1].close()
        # Dask's worker processes are daemons, which multiprocessing does not let have
        # children; the evaluation process is a daemon itself and ends with the worker
        process = multiprocessing.current_process()
        if process.daemon:
            process._config["daemon"] = False  # type: ignore[attr-defined]
        pool = pools[run] = ProcessEvaluator(
            1, timeout=timeout, max_attempts=max_attempts, function=function
        )
    pools.move_to_end(run)
    return pool.evaluate_many([job], settings)[0]


@dataclass
class _Fetch:
    """A finished future's evaluation on its way here: the gather, running on the client's
    event loop, and when to stop waiting for it (the evaluation is then computed again)."""

    future: Any
    task: concurrent.futures.Future
    deadline: float

    def outcome(self) -> Any:
        """The evaluation; None when it was lost or took too long; `_PENDING` meanwhile."""
        if not self.task.done():
            if time.monotonic() < self.deadline:
                return _PENDING
            with contextlib.suppress(Exception):
                self.future.cancel()  # ends the gather with nothing (errors="skip")
            return None
        try:
            gathered = self.task.result()
        except BaseException:  # the connection was lost on the way
            return None
        return gathered[0] if len(gathered) == 1 else None


class DaskEvaluator(Evaluator):
    """Evaluations as Dask tasks; ``address=None`` starts a local cluster of ``workers``."""

    def __init__(
        self,
        address: str | None = None,
        *,
        workers: int | None = None,
        timeout: float = 600.0,
        max_attempts: int = 3,
        cluster_wait: float = 180.0,
        function: EvaluateFunction = evaluate,
    ):
        from dask.distributed import LocalCluster

        if not timeout > 0:
            raise ValueError(f"timeout must be positive, got {timeout}")
        if not cluster_wait > 0:
            raise ValueError(f"cluster_wait must be positive, got {cluster_wait}")
        self.timeout = timeout
        self.max_attempts = max_attempts
        self.cluster_wait = cluster_wait
        self.function = function
        self.run = uuid.uuid4().hex  # workers start a new evaluation process for a new run
        self._lost_since: float | None = None  # when the cluster was first seen gone
        self.cluster = None
        if address is None:
            self.cluster = LocalCluster(
                n_workers=workers,
                threads_per_worker=1,
                processes=True,
                dashboard_address=None,
                host="127.0.0.1",
            )
            address = self.cluster.scheduler_address
        self.address = address
        with _quiet_dask_client():
            self.client = self._connect(cluster_wait)
        if self.client is None:
            if self.cluster is not None:
                self.cluster.close()
            raise ClusterUnavailable(
                f"cannot reach the Dask scheduler at {address} within {cluster_wait:g} s "
                f"(evaluator.cluster_wait)"
            )

    def _connect(self, wait: float) -> Any:
        """A client of the scheduler, or None if it cannot be reached within ``wait`` s."""
        from dask.distributed import Client

        try:
            return Client(self.address, timeout=max(1.0, wait), set_as_default=False)
        except (OSError, TimeoutError):
            return None

    def _workers(self) -> int | None:
        """The scheduler's number of workers; None when no scheduler is connected (a client
        Dask closed after failing to reconnect is replaced by a new one if it can be)."""
        if self.client is None or self.client.status in ("closing", "closed", "failed"):
            if self.client is not None:
                with contextlib.suppress(Exception):
                    self.client.close(timeout=2)
            self.client = self._connect(2.0)
            if self.client is None:
                return None
        if self.client.status != "running":  # "connecting": Dask reconnects by itself
            return None
        try:
            return int(self.client.scheduler_info(n_workers=0).get("n_workers", 0))
        except Exception:
            return None

    def evaluate_many(
        self,
        jobs: Sequence[str],
        settings: SimulationSettings,
        progress: Callable[[int, Evaluation], None] | None = None,
    ) -> list[Evaluation]:
        results: list[Evaluation | None] = [None] * len(jobs)
        todo = list(range(len(jobs)))  # to submit (again)
        futures: dict[int, Any] = {}  # submitted, not done
        fetches: dict[int, _Fetch] = {}  # done, their evaluation on its way from the worker
        killed = [0] * len(jobs)  # Dask's KilledWorker for this job
        self._lost_since = None
        next_check = 0.0
        wake = threading.Event()  # set when a future is done or a fetch ends

        with _quiet_dask_client():
            try:
                while any(r is None for r in results):
                    if time.monotonic() >= next_check:
                        next_check = time.monotonic() + _HEALTH_INTERVAL
                        self._check_cluster()
                    while todo and self.client is not None and self.client.status == "running":
                        try:
                            future = self.client.submit(
                                _evaluate_on_worker,
                                self.run,
                                self.function,
                                jobs[todo[0]],
                                settings,
                                self.timeout,
                                self.max_attempts,
                                pure=False,
                            )
                        except Exception:  # the client closed meanwhile: later
                            break
                        future.add_done_callback(lambda _: wake.set())
                        futures[todo.pop(0)] = future
                    wake.clear()
                    for i, future in list(futures.items()):
                        if future.client is not self.client:  # Dask closed that client
                            del futures[i]
                            todo.append(i)
                        elif future.status == "finished":
                            del futures[i]
                            fetches[i] = self._fetch(future, wake)
                        elif future.status not in ("pending", "lost"):  # lost: recomputed
                            del futures[i]
                            self._failed(i, future, killed, todo)
                    for i, fetch in list(fetches.items()):
                        evaluation = fetch.outcome()
                        if evaluation is _PENDING:
                            continue
                        del fetches[i]
                        if evaluation is None:  # lost on the way: the cluster's problem
                            todo.append(i)
                            continue
                        results[i] = evaluation  # type: ignore[assignment]
                        if progress is not None:
                            progress(i, evaluation)  # type: ignore[arg-type]
                    wake.wait(max(0.0, min(next_check - time.monotonic(), 0.25)))
            finally:
                for future in [*futures.values(), *(f.future for f in fetches.values())]:
                    with contextlib.suppress(Exception):
                        future.cancel()
                # a cancelled future ends its fetch at once (see _Fetch); wait for those, so
                # that none is left running in the client's event loop when it closes
                deadline = time.monotonic() + _FETCH_CANCEL_WAIT
                for fetch in fetches.values():
                    with contextlib.suppress(Exception):
                        fetch.task.result(timeout=max(0.0, deadline - time.monotonic()))
        return [r for r in results if r is not None]

    def _fetch(self, future: Any, wake: threading.Event) -> _Fetch:
        """Start bringing a finished future's evaluation here, without waiting for it."""
        import asyncio

        # Client.gather with asynchronous=True gives the coroutine, run here on the client's
        # own event loop. errors="skip": a future that is cancelled or lost meanwhile ends the
        # gather with nothing, and Dask's helper tasks end quietly. (Future.result(timeout)
        # cancels the gather when its time is up, and leaves Dask's helper task to raise an
        # AllExit that nobody retrieves: "Task exception was never retrieved" on stderr.)
        coroutine = self.client.gather([future], errors="skip", asynchronous=True)
        task = asyncio.run_coroutine_threadsafe(coroutine, self.client.loop.asyncio_loop)
        task.add_done_callback(lambda _: wake.set())
        return _Fetch(future, task, time.monotonic() + _RESULT_TIMEOUT)

    def _failed(self, i: int, future: Any, killed: list[int], todo: list[int]) -> None:
        """Take a future that did not finish: ``i`` is queued again (a lost scheduler, worker
        or result, a worker killed under it a few times) or `ClusterUnavailable` is raised
        (workers that cannot evaluate)."""
        from dask.distributed import KilledWorker

        if future.status != "error":  # cancelled: the scheduler or the connection was lost
            todo.append(i)
            return
        try:
            exc = future.exception(timeout=_RESULT_TIMEOUT)  # it is there: an erred future
        except Exception:
            todo.append(i)
            return
        if isinstance(exc, KilledWorker):
            # Dask workers died while this evaluation was on them; the robot cannot have done
            # it (it runs in a process of its own), so it is tried again, within limits
            killed[i] += 1
            if killed[i] < self.max_attempts:
                todo.append(i)
                return
            raise ClusterUnavailable(
                f"Dask workers at {self.address} keep dying while they evaluate job {i} "
                f"({killed[i]} times {type(exc).__name__}: {exc})"
            )
        raise ClusterUnavailable(  # safe_evaluate catches everything an evaluation raises
            f"the Dask workers at {self.address} cannot evaluate: {type(exc).__name__}: {exc}"
        )

    def _check_cluster(self) -> None:
        """Note whether the cluster has a scheduler and workers; raise `ClusterUnavailable`
        once it has been without them for ``cluster_wait`` seconds."""
        workers = self._workers()
        now = time.monotonic()
        if workers:
            self._lost_since = None
            return
        if self._lost_since is None:
            self._lost_since = now
        if now - self._lost_since >= self.cluster_wait:
            what = (
                f"cluster at {self.address} has had no workers"
                if workers == 0
                else f"scheduler at {self.address} has been unreachable"
            )
            raise ClusterUnavailable(
                f"the Dask {what} for {self.cluster_wait:g} s (evaluator.cluster_wait)"
            )

    def close(self) -> None:
        with _quiet_dask_client():
            if self.client is not None:
                with contextlib.suppress(Exception):
                    self.client.close(timeout=5)
            if self.cluster is not None:
                with contextlib.suppress(Exception):
                    self.cluster.close(timeout=10)


@contextlib.contextmanager
def _quiet_dask_client() -> Any:
    """Keep Dask's client-side messages about a lost scheduler (reconnecting, connection
    refused, closed comms) off the terminal: the evaluator handles those itself and reports
    the one that matters as `ClusterUnavailable`."""
    names = ("distributed.client", "distributed.comm", "distributed.core", "distributed.batched")
    loggers = [logging.getLogger(name) for name in names]
    levels = [logger.level for logger in loggers]
    for logger in loggers:
        logger.setLevel(logging.CRITICAL)
    try:
        yield
    finally:
        for logger, level in zip(loggers, levels, strict=True):
            logger.setLevel(level)
