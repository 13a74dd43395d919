"""The Dask evaluator: evaluations on a `dask.distributed` cluster.

Without an address it starts a `LocalCluster` (one single-threaded worker process per core);
with one (``tcp://host:8786``) it uses that scheduler, e.g. a SLURM cluster started with
``dask-jobqueue`` (README, "Evaluating on a cluster"). A worker that dies is handled by Dask,
which reruns its tasks elsewhere; a task that keeps killing workers, or that takes longer than
the timeout, is recorded as failed. Results equal those of the other evaluators because an
evaluation is a pure function of its inputs.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from typing import Any

from .evaluation import Evaluation, SimulationSettings, evaluate
from .evaluators import EvaluateFunction, Evaluator, safe_evaluate

__all__ = ["DaskEvaluator"]


class DaskEvaluator(Evaluator):
    """Evaluations as Dask tasks; ``address=None`` starts a local cluster of ``workers``."""

    def __init__(
        self,
        address: str | None = None,
        *,
        workers: int | None = None,
        timeout: float = 600.0,
        max_attempts: int = 3,
        function: EvaluateFunction = evaluate,
    ):
        from dask.distributed import Client, LocalCluster

        self.timeout = timeout
        self.function = function
        self.cluster = None
        if address is None:
            self.cluster = LocalCluster(
                n_workers=workers,
                threads_per_worker=1,
                processes=True,
                dashboard_address=None,
                host="127.0.0.1",
            )
            self.client = Client(self.cluster)
        else:
            self.client = Client(address)
        # a task that kills this many workers is given up on (Dask's KilledWorker)
        self.client.run_on_scheduler(_set_allowed_failures, max_attempts)

    def evaluate_many(
        self,
        jobs: Sequence[str],
        settings: SimulationSettings,
        progress: Callable[[int, Evaluation], None] | None = None,
    ) -> list[Evaluation]:
        from dask.distributed import as_completed

        futures = [
            self.client.submit(safe_evaluate, self.function, job, settings, pure=False)
            for job in jobs
        ]
        index = {f.key: i for i, f in enumerate(futures)}
        results: list[Evaluation | None] = [None] * len(jobs)
        deadline = time.monotonic() + self.timeout * max(1, len(jobs))
        try:
            for future in as_completed(futures, timeout=max(1.0, deadline - time.monotonic())):
                i = index[future.key]
                try:
                    result = future.result()
                except Exception as exc:
                    result = Evaluation(None, "failed", message=f"{type(exc).__name__}: {exc}")
                results[i] = result
                if progress is not None:
                    progress(i, result)
        except TimeoutError:
            pass
        for i, result in enumerate(results):
            if result is None:
                futures[i].cancel()
                results[i] = Evaluation(
                    None, "failed", message=f"no result within {self.timeout:g} s"
                )
                if progress is not None:
                    progress(i, results[i])
        return [r for r in results if r is not None]

    def close(self) -> None:
        self.client.close()
        if self.cluster is not None:
            self.cluster.close()


def _set_allowed_failures(n: int, dask_scheduler: Any = None) -> None:
    if dask_scheduler is not None:
        dask_scheduler.allowed_failures = n
