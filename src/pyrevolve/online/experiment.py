"""``revolve evolve`` for an experiment file with an ``online:`` section.

The experiment's repetitions are independent arenas (`pyrevolve.online.arena.Arena`), run one
after another in ``OUTPUT/run_<r>/`` (Revolve's CSV records and the snapshot), each with its
own seed (run 0 the experiment's seed, run r > 0 one drawn from it). Everything is stored in
the experiment database as it happens (`pyrevolve.online.store`). The offline run's
machinery is shared: the run lock (one run per experiment), Ctrl-C (the first stops the run
and says how to resume, a second exits at once), full-disk errors as one line, the record of
the software each session ran.

Running the same command again after a kill or a Ctrl-C goes on from each arena's last
snapshot: the records and the database end as those of a run never stopped.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from ..experiment.runner import ExperimentRun
from ..genotype.random_streams import seed_for
from .arena import Arena
from .store import OnlineRecorder

__all__ = ["OnlineExperimentRun", "repetition_folder", "repetition_seed"]


def repetition_seed(seed: int, run: int) -> int:
    """Run 0 runs with the experiment's seed; every other run with its own, drawn from it."""
    return seed if run == 0 else seed_for(seed, "repetition", run)


def repetition_folder(output: Path, run: int) -> Path:
    return Path(output) / f"run_{run}"


class _ReportingRecorder(OnlineRecorder):
    """The database recorder, also printing a line every ``every`` simulated seconds."""

    def __init__(self, *args: Any, report: Any, every: float):
        super().__init__(*args)
        self.report = report
        self.every = every
        self.next = every

    def logged(self, arena: Arena, rows: list) -> None:
        super().logged(arena, rows)
        now = arena.world.time
        if now >= self.next - 1e-9:
            self.next = (now // self.every + 1) * self.every
            best = max((value for _, value in rows), default=0.0)
            self.report(
                f"run {self.run}: t = {now:.0f} s, {len(arena.residents)} robots, "
                f"{arena.births} births, {arena.deaths} deaths, best fitness now {best:.4f}"
            )


class OnlineExperimentRun(ExperimentRun):
    """An online-evolution experiment being run (or resumed); see the module docstring."""

    def __init__(self, config: Any, **options: Any):
        super().__init__(config, **options)
        self.repetition = 0
        self.arena: Arena | None = None

    def _run_to_the_end(self) -> bool:
        c = self.config
        if self.store.finished:
            self.report(
                f"experiment '{c.name}' has already finished ({c.database_url}); "
                f"`revolve report {c.output_dir}` shows its results"
            )
            return False
        self._record_software()
        for run in range(c.online.repetitions):
            self.repetition = run
            self._run_arena(run)
        self.store.mark_finished()
        return True

    def _run_arena(self, run: int) -> None:
        c = self.config
        online = c.online
        recorder = _ReportingRecorder(
            self.store,
            run,
            self.interrupts.deferred,
            report=self.report,
            every=online.snapshot_interval,
        )
        arena = Arena(
            online.arena(),
            self.operators,
            repetition_folder(c.output_dir, run),
            seed=repetition_seed(c.seed, run),
            world=c.simulation.world,
            model_path=c.simulation.model_path,
            run=run,
            recorder=recorder,
        )
        self.arena = arena
        try:
            if arena.result is None and arena.resumed_from is not None:
                self.report(
                    f"run {run}: resuming from its snapshot at t = {arena.resumed_from:.0f} s "
                    f"({arena.births} births)"
                )
            result = arena.run()
        finally:
            arena.close()
            self.arena = None
        self.report(
            f"run {run}: ended ({result.reason}) at t = {result.time:.0f} s after "
            f"{result.births} births and {result.deaths} deaths"
        )

    def _where(self) -> str:
        arena = self.arena
        at = f" at t = {arena.world.time:.0f} s" if arena is not None else ""
        return f"in run {self.repetition}{at}"

    def _stopped(self) -> str:
        import contextlib

        with contextlib.suppress(Exception):  # a full disk, a lost server: the line still comes
            self.store.set_status("interrupted")
        return (
            f"interrupted: experiment '{self.config.name}' stopped {self._where()}; it goes on "
            f"from the run's last snapshot: {self.resume_hint}"
        )

    def _stopped_at_once(self) -> str:
        return (
            f"interrupted: experiment '{self.config.name}' stopped at once {self._where()}; "
            f"{self.resume_hint}"
        )
