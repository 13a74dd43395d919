"""A real evaluation that crashes its worker for robot_2 and hangs for robot_3."""

from __future__ import annotations

import os
import time

from pyrevolve.experiment.evaluation import Evaluation, SimulationSettings, evaluate


def crash_or_hang(job: str, settings: SimulationSettings) -> Evaluation:
    if job.startswith("id: robot_2\n"):
        os._exit(11)
    if job.startswith("id: robot_3\n"):
        time.sleep(3600)
    return evaluate(job, settings)
