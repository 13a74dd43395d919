"""A stored quality-diversity run read back (for the report, the dashboard and the bench):
the archive from its ``qd_elite`` rows, and each generation's ``qd_generation`` record."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from sqlalchemy import inspect, select
from sqlalchemy.orm import Session

from ..experiment.storage import CentroidsRow, EliteRow, QDGenerationRow
from .archive import Elite, EliteArchive
from .settings import ArchiveSettings

__all__ = ["QDGeneration", "archive_settings", "read_archive", "read_qd_generations"]


@dataclass(frozen=True)
class QDGeneration:
    """A generation's record: the archive's statistics (MAP-Elites) or the novelty archive."""

    number: int
    qd_score: float | None
    coverage: float | None
    elites: int | None
    cells: int | None
    best: float | None
    novelty_archive: tuple[int, ...]


def archive_settings(config: dict[str, Any]) -> ArchiveSettings | None:
    """The archive of a stored configuration (None: not a MAP-Elites run)."""
    population = config.get("population") or {}
    data = population.get("archive")
    if population.get("algorithm") != "map_elites" or not data:
        return None
    return ArchiveSettings(
        measures=tuple(data["measures"]),
        type=data["type"],
        bins=tuple(data["bins"]),
        ranges=tuple(tuple(r) for r in data["ranges"]),
        cells=data["cells"],
        samples=data["samples"],
        selection=data["selection"],
        qd_score_offset=data["qd_score_offset"],
    )


def _has_qd_tables(session: Session) -> bool:
    return inspect(session.connection()).has_table(QDGenerationRow.__tablename__)


def read_archive(
    session: Session, experiment_id: int, config: dict[str, Any], seed: int
) -> EliteArchive | None:
    """The stored archive (each cell's latest elite); None for a run without one."""
    settings = archive_settings(config)
    if settings is None or not _has_qd_tables(session):
        return None
    centroids = session.scalars(
        select(CentroidsRow.centroids).where(CentroidsRow.experiment_id == experiment_id)
    ).first()
    if settings.type == "cvt" and centroids is None:
        return None  # generation 0 is not stored yet
    rows = session.scalars(
        select(EliteRow).where(EliteRow.experiment_id == experiment_id).order_by(EliteRow.id)
    )
    latest = {row.cell: row for row in rows}
    archive = EliteArchive(settings, seed, centroids)
    archive.restore(
        [Elite(r.individual_id, r.cell, r.fitness, tuple(r.measures)) for r in latest.values()]
    )
    return archive


def read_qd_generations(session: Session, experiment_id: int) -> list[QDGeneration]:
    """Every stored generation's record, in order (none for other runs)."""
    if not _has_qd_tables(session):
        return []
    rows = session.scalars(
        select(QDGenerationRow)
        .where(QDGenerationRow.experiment_id == experiment_id)
        .order_by(QDGenerationRow.number)
    )
    return [
        QDGeneration(
            r.number, r.qd_score, r.coverage, r.elites, r.cells, r.best,
            tuple(r.novelty_archive or ()),
        )
        for r in rows
    ]  # fmt: skip
