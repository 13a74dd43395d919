"""Evaluation functions for the evaluator tests (importable by worker processes)."""

from __future__ import annotations

import os
import time
from pathlib import Path

from pyrevolve.experiment.evaluation import Evaluation, SimulationSettings, evaluate


def fake(job: str, settings: SimulationSettings) -> Evaluation:
    """Fitness = the job's length; 'crash' kills the worker, 'hang' never returns, and
    'flaky:<file>' crashes the first time only (the file marks that it already crashed)."""
    if job == "crash":
        os._exit(13)
    if job == "hang":
        time.sleep(3600)
    if job.startswith("flaky:"):
        marker = Path(job.split(":", 1)[1])
        if not marker.exists():
            marker.write_text("crashed once")
            os._exit(7)
    if job == "raise":
        raise RuntimeError("broken robot")
    return Evaluation(float(len(job)), "ok")


class Killed(BaseException):
    """The process dies (not an evaluation's failure: nothing records it)."""


def killing_after(evaluations: int):
    """`evaluate` that lets ``evaluations`` evaluations through, then dies (`Killed`)."""
    count = 0

    def function(job: str, settings: SimulationSettings) -> Evaluation:
        nonlocal count
        if count == evaluations:
            raise Killed
        count += 1
        return evaluate(job, settings)

    return function
