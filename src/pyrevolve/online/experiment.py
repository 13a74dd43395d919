"""``revolve evolve`` for an experiment file with an ``online:`` section.

The experiment's repetitions are independent arenas (`pyrevolve.online.arena.Arena`), each in
``OUTPUT/run_<r>/`` (Revolve's CSV records and the snapshot) with its own seed (run 0 the
experiment's seed, run r > 0 one drawn from it). Everything is stored in the experiment
database as it happens (`pyrevolve.online.store`). The offline run's machinery is shared: the
run lock (one run per experiment), Ctrl-C (the first stops the run and says how to resume, a
second exits at once), full-disk errors as one line, the record of the software each session
ran, and the evaluators.

Where the repetitions run: one repetition, or ``evaluator: {type: serial}``, runs in this
process; several run as tasks on the experiment's evaluator (``process``: a pool of worker
processes, ``dask``: a cluster), each task one whole arena. A task whose worker is lost is
run again and goes on from the arena's last snapshot; after ``evaluator.max_attempts`` lost
attempts the experiment stops with nothing recorded as failed, and running it again resumes.
``evaluator.timeout`` does not apply: an arena is one long task.

Running the same command again after a kill or a Ctrl-C goes on from each arena's last
snapshot: the records and the database end as those of a run never stopped.
"""

from __future__ import annotations

import contextlib
import json
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from ..errors import RevolveError
from ..experiment.evaluation import Evaluation, SimulationSettings
from ..experiment.runner import ExperimentRun, _abandon, _make_evaluator_deaf_to_sigint
from ..genotype.random_streams import seed_for
from .arena import Arena, ArenaResult, arena_for
from .settings import OnlineSection
from .store import OnlineRecorder

__all__ = [
    "OnlineExperimentRun",
    "Repetitions",
    "repetition_folder",
    "repetition_job",
    "repetition_seed",
]


_NO_TIMEOUT = 1e6  # s: an arena is one long task (selectors take at most ~24 days)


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


@dataclass(frozen=True)
class Repetitions:
    """What it takes to run (or resume) any repetition of an online experiment, in this
    process or on a worker: plain values, sent to workers as JSON."""

    name: str
    seed: int
    database: str
    config: dict[str, Any]  # as stored with the experiment (`ExperimentConfig.to_dict`)
    genotype: str
    genotype_config: dict[str, Any]
    crossover_probability: float
    mutation_probability: float
    world: str
    model_path: tuple[str, ...]
    online: dict[str, Any]  # `OnlineSection.to_dict`
    output: str

    @classmethod
    def of(cls, config: Any) -> Repetitions:
        return cls(
            config.name, config.seed, config.database_url, config.to_dict(), config.genotype,
            dict(config.genotype_config), config.population.crossover_probability,
            config.population.mutation_probability, config.simulation.world,
            tuple(config.simulation.model_path), config.online.to_dict(),
            str(config.output_dir),
        )  # fmt: skip

    def operators(self) -> Any:
        from ..experiment.genotypes import genotype_operators

        return genotype_operators(
            self.genotype,
            self.genotype_config,
            seed=self.seed,
            crossover_probability=self.crossover_probability,
            mutation_probability=self.mutation_probability,
        )

    def arena(self, run: int, operators: Any, recorder: Any, on_arena: Any = None) -> ArenaResult:
        """Run (or resume) repetition ``run`` to its end; ``on_arena(arena | None)`` is told
        the arena while it runs (for the Ctrl-C line)."""
        settings = OnlineSection.from_dict(self.online).settings
        arena = arena_for(settings)(
            settings,
            operators,
            repetition_folder(Path(self.output), run),
            seed=repetition_seed(self.seed, run),
            world=self.world,
            model_path=self.model_path,
            run=run,
            recorder=recorder,
        )
        if on_arena is not None:
            on_arena(arena)
        try:
            if arena.result is None and arena.resumed_from is not None:
                recorder.report(
                    f"run {run}: resuming from its snapshot at t = {arena.resumed_from:.0f} s "
                    f"({arena.births} births)"
                )
            return arena.run()
        finally:
            arena.close()
            if on_arena is not None:
                on_arena(None)


def _print_line(line: str) -> None:
    """A worker's progress: its standard output (the terminal, for a process pool)."""
    print(line, flush=True)


def repetition_job(job: str, settings: SimulationSettings) -> Evaluation:
    """A worker's task: one whole repetition, resumed from its snapshot if it has one; the
    result's ``message`` is the `ArenaResult` as JSON. (The evaluators' job signature.)"""
    from ..experiment.storage import ExperimentStore

    task = json.loads(job)
    plan = Repetitions(**{**task["plan"], "model_path": tuple(task["plan"]["model_path"])})
    run = int(task["run"])
    store = ExperimentStore(plan.database, plan.name, seed=plan.seed, config=plan.config)
    try:
        every = OnlineSection.from_dict(plan.online).settings.snapshot_interval
        recorder = _ReportingRecorder(
            store, run, contextlib.nullcontext, report=_print_line, every=every
        )
        result = plan.arena(run, plan.operators(), recorder)
    finally:
        store.close()
    return Evaluation(None, "ok", message=json.dumps(asdict(result)))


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
        plan = Repetitions.of(c)
        if c.online.repetitions == 1 or c.evaluator.type == "serial":
            operators = self.operators
            for run in range(c.online.repetitions):
                self.repetition = run
                self._ended(run, plan.arena(run, operators, self._recorder(run), self._watch))
        else:
            self._on_workers(plan)
        self.store.mark_finished()
        return True

    def _watch(self, arena: Arena | None) -> None:
        self.arena = arena

    def _recorder(self, run: int) -> _ReportingRecorder:
        return _ReportingRecorder(
            self.store,
            run,
            self.interrupts.deferred,
            report=self.report,
            every=self.config.online.settings.snapshot_interval,
        )

    def _ended(self, run: int, result: ArenaResult) -> None:
        if result.reason == "extinction":
            self.report(
                f"run {run}: the population died out at t = {result.time:.0f} s after "
                f"{result.births} births and {result.deaths} deaths"
            )
            return
        self.report(
            f"run {run}: ended ({result.reason}) at t = {result.time:.0f} s after "
            f"{result.births} births and {result.deaths} deaths"
        )

    def _on_workers(self, plan: Repetitions) -> None:
        """Every repetition as one task on the experiment's evaluator."""
        e = self.config.evaluator
        count = self.config.online.repetitions
        self.repetition = -1
        workers = min(count, e.workers) if e.workers else None
        function = self.evaluate_function or repetition_job  # tests inject faults here
        options: dict[str, Any] = {"max_attempts": e.max_attempts, "function": function}
        if e.type == "dask":
            options["address"] = e.address
            options["cluster_wait"] = e.cluster_wait
        evaluator = _make_evaluator_deaf_to_sigint(
            e.type, workers=workers, timeout=_NO_TIMEOUT, **options
        )
        jobs = [json.dumps({"plan": asdict(plan), "run": run}) for run in range(count)]
        failed: list[str] = []

        def done(index: int, evaluation: Evaluation) -> None:
            if evaluation.status != "ok":
                failed.append(f"run {index}: {evaluation.message}")
                return
            self._ended(index, ArenaResult(**json.loads(evaluation.message)))

        try:
            evaluator.evaluate_many(jobs, SimulationSettings(), done)
        except BaseException:
            _abandon(evaluator)
            raise
        finally:
            evaluator.close()
        if failed:
            raise RevolveError(
                f"experiment '{self.config.name}': {'; '.join(failed)}; what the runs did up "
                "to their last snapshots is kept: run the same command again to resume them"
            )

    def _where(self) -> str:
        if self.repetition < 0:
            return "with its runs on the workers"
        arena = self.arena
        at = f" at t = {arena.world.time:.0f} s" if arena is not None else ""
        return f"in run {self.repetition}{at}"

    def _stopped(self) -> str:
        with contextlib.suppress(Exception):  # a full disk, a lost server: the line still comes
            self.store.set_status("interrupted")
        return (
            f"interrupted: experiment '{self.config.name}' stopped {self._where()}; each run "
            f"goes on from its last snapshot: {self.resume_hint}"
        )

    def _stopped_at_once(self) -> str:
        return (
            f"interrupted: experiment '{self.config.name}' stopped at once {self._where()}; "
            f"{self.resume_hint}"
        )
