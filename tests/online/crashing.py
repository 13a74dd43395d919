"""A repetition task whose worker dies right after the arena's first snapshot, once per run;
the retried task notes the time its arena resumed from (importable by worker processes)."""

from __future__ import annotations

import json
import os
from pathlib import Path

from pyrevolve.experiment.evaluation import Evaluation, SimulationSettings
from pyrevolve.online import experiment
from pyrevolve.online.arena import Arena


def crash_after_first_snapshot(job: str, settings: SimulationSettings) -> Evaluation:
    task = json.loads(job)
    marker = Path(task["plan"]["output"]) / f"crashed_{task['run']}"
    if not marker.exists():
        real = Arena.snapshot

        def snapshot(self: Arena, reason: str = "") -> None:
            real(self, reason)
            if not reason and self.world.time > 0:  # the first periodic snapshot, mid-run
                marker.write_text(f"{self.world.time}")
                os._exit(9)

        Arena.snapshot = snapshot  # type: ignore[method-assign]
    else:  # the retried task: note where its arena starts from
        real_run = Arena.run

        def run(self: Arena, **options: object) -> object:
            resumed = Path(task["plan"]["output"]) / f"resumed_{task['run']}"
            resumed.write_text(f"{self.resumed_from}")
            return real_run(self, **options)

        Arena.run = run  # type: ignore[method-assign]
    return experiment.repetition_job(job, settings)
