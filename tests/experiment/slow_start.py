"""Evaluation functions whose module is slow, or fatal, to import in a worker process."""

from __future__ import annotations

import os
import time

from pyrevolve.experiment.evaluation import Evaluation, SimulationSettings

# the test sets SLOW_START_PARENT to its own pid; a worker imports this module while it starts
IN_WORKER = os.environ.get("SLOW_START_PARENT", str(os.getpid())) != str(os.getpid())
if IN_WORKER and os.environ.get("SLOW_START") == "exit":
    os._exit(3)
if IN_WORKER:
    time.sleep(float(os.environ.get("SLOW_START", "0")))


def quick(job: str, settings: SimulationSettings) -> Evaluation:
    return Evaluation(float(len(job)), "ok")
