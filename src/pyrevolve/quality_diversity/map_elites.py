"""MAP-Elites as an experiment algorithm (``population.algorithm: map_elites``), on the
experiment runner's population, evaluators and database.

Generation 0 is ``population.size`` random individuals; each later generation is
``population.offspring`` children of elites (`ArchiveEmitter`). Each generation's evaluations
are read back from the database and added to the archive as one batch, then the generation is
stored in one transaction: its members are the archive's elites (so the fitness plot and the
table's survivors show the archive), with the individuals that entered the archive
(``qd_elite``) and the archive's statistics (``qd_generation``).

Resume is exact: the archive (and the emitter's curiosity) is rebuilt by adding the stored
generations' evaluations again in order, checked against the stored elites, and the next
generation's children then come out as they did, their evaluations read from the database.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from sqlalchemy import select
from sqlalchemy.orm import Session

from ..errors import RevolveError
from ..experiment.storage import CentroidsRow, EliteRow, QDGenerationRow, StoredIndividual
from .archive import Elite, EliteArchive
from .emitter import ArchiveEmitter

__all__ = ["MapElites", "stored_elites"]


def stored_elites(session: Session, experiment_id: int) -> dict[int, EliteRow]:
    """Each cell's elite as stored (the cell's latest ``qd_elite`` row), by cell."""
    rows = session.scalars(
        select(EliteRow).where(EliteRow.experiment_id == experiment_id).order_by(EliteRow.id)
    )
    return {row.cell: row for row in rows}


class MapElites:
    """One MAP-Elites run of ``run`` (an `ExperimentRun`): ``population`` makes and evaluates
    individuals through ``batch`` (its `StoredEvaluator`), ``counter`` counts them."""

    def __init__(self, run: Any, population: Any, batch: Any, counter: Any) -> None:
        self.run = run
        self.population = population
        self.batch = batch
        self.counter = counter
        self.store = run.store
        config = run.config
        self.settings = config.population.archive
        self.archive = EliteArchive(self.settings, config.seed, self._stored_centroids())
        self.emitter = ArchiveEmitter(self.archive, self.settings.selection, self._load)

    async def run_to_the_end(self) -> None:
        c = self.run.config
        done = self._replay()
        if done:
            self.population.next_robot_id = 1 + c.population.size + (done - 1) * c.offspring_size
            self.run.report(
                f"resuming experiment '{c.name}' after generation {done - 1} "
                f"({len(self.store.individuals())} individuals stored, "
                f"{len(self.archive.elites())} elites)"
            )
        for number in range(done, c.population.generations):
            self.batch.generation = self.run.generation = number
            count = c.population.size if number == 0 else c.offspring_size
            self.counter.start(number, count)
            try:
                new = self.emitter.ask(self.population, count)
                await self.population.evaluate(new, number)
            finally:
                self.counter.stop()
            rows = [r for i in new if (r := self.store.individual(i.id)) is not None]
            entered = self.archive.add(rows)
            self.emitter.tell(rows, entered)
            self._finish(number, entered)

    def _replay(self) -> int:
        """Add the stored generations' evaluations to the archive again, in order; returns
        how many generations are stored. The result must be the stored archive."""
        generations = self.store.generations()
        if not generations:
            return 0
        by_generation: dict[int, list[StoredIndividual]] = {}
        for individual in self.store.individuals():
            by_generation.setdefault(individual.generation, []).append(individual)
        for generation in generations:
            rows = by_generation.get(generation.number, [])
            self.emitter.tell(rows, self.archive.add(rows))
        with Session(self.store.engine) as session:
            stored = stored_elites(session, self.store.experiment_id)
        rebuilt = {e.cell: e for e in self.archive.elites()}
        if {c: r.individual_id for c, r in stored.items()} != {c: e.id for c, e in rebuilt.items()}:
            raise RevolveError(
                f"experiment '{self.run.config.name}': the archive rebuilt from its stored "
                f"evaluations is not the stored archive; the measures or the archive are "
                f"computed differently by this software, so the run cannot be resumed exactly"
            )
        return len(generations)

    def _stored_centroids(self) -> list[list[float]] | None:
        if self.settings.type != "cvt":
            return None
        with Session(self.store.engine) as session:
            row = session.scalars(
                select(CentroidsRow).where(CentroidsRow.experiment_id == self.store.experiment_id)
            ).first()
            return None if row is None else row.centroids

    def _load(self, individual_id: int) -> Any:
        """An elite as an `Individual`: its stored genotype, developed, and its fitness."""
        from ..evolution.individual import Individual

        stored = self.store.individual(individual_id)
        individual = Individual(self.run.operators.from_text(stored.genotype, individual_id))
        individual.fitness = stored.fitness
        individual.parents = list(stored.parents)
        individual.develop()
        return individual

    def _finish(self, number: int, entered: Sequence[Elite]) -> None:
        """Store the generation (its members: the elites) with its archive records."""
        elites = self.archive.elites()
        stats = self.archive.stats()
        experiment = self.store.experiment_id
        records: list[Any] = [
            EliteRow(
                experiment_id=experiment,
                generation=number,
                cell=e.cell,
                individual_id=e.id,
                fitness=e.fitness,
                measures=list(e.measures),
            )
            for e in entered
        ]
        records.append(
            QDGenerationRow(
                experiment_id=experiment,
                number=number,
                qd_score=stats.qd_score,
                coverage=stats.coverage,
                elites=stats.elites,
                cells=stats.cells,
                best=stats.best,
            )
        )
        if number == 0 and self.archive.centroids is not None:
            records.append(
                CentroidsRow(experiment_id=experiment, centroids=self.archive.centroids.tolist())
            )
        counter = self.counter
        seconds = counter.stop()
        with self.run.interrupts.deferred():
            self.store.save_generation(
                number,
                [e.id for e in elites],
                [e.fitness for e in elites],
                counter.evaluated,
                seconds,
                records=records,
            )
        rate = counter.evaluated / seconds if seconds > 0 else 0.0
        best = "-" if stats.best is None else f"{stats.best:.4f}"
        self.run.report(
            f"generation {number}: qd-score {stats.qd_score:.4f}  coverage "
            f"{stats.coverage:.1%} ({stats.elites}/{stats.cells} cells)  best {best}  "
            f"{counter.evaluated} evaluated ({rate:.1f}/s), {counter.reused} resumed, "
            f"{counter.failed} failed, {counter.rejected} rejected"
        )
