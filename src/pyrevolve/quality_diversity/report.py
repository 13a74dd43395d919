"""The report's quality-diversity part: ``archive.png`` (the heatmap) and ``qd.png`` (QD-score
and coverage over the generations) of a MAP-Elites run, and its archive in ``summary.json``;
a novelty run's novelty archive in ``summary.json``."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from sqlalchemy.orm import Session

from ..experiment.safe_io import atomic_path
from .records import read_archive, read_qd_generations

__all__ = ["write_qd_report"]


def write_qd_report(store: Any, folder: Path, files: dict[str, Path]) -> dict[str, Any]:
    """Write the figures into ``folder`` (their paths into ``files``); returns what the
    summary gets (nothing for a run without quality diversity)."""
    from .plots import archive_figure, qd_figure

    with Session(store.engine) as session:
        seed = store.config.get("seed", 0)
        archive = read_archive(session, store.experiment_id, store.config, seed)
        generations = read_qd_generations(session, store.experiment_id)
    if archive is None:
        if generations and generations[-1].novelty_archive:
            return {"novelty_archive": list(generations[-1].novelty_archive)}
        return {}
    for key, figure in (
        ("archive", archive_figure(store.name, archive)),
        ("qd", qd_figure(store.name, generations)),
    ):
        files[key] = folder / f"{key}.png"
        with atomic_path(files[key]) as partial:
            figure.savefig(partial, format="png")
    stats = archive.stats()
    return {
        "archive": {
            "qd_score": stats.qd_score,
            "coverage": stats.coverage,
            "elites": stats.elites,
            "cells": stats.cells,
            "best": stats.best,
            "elite_ids": [e.id for e in archive.elites()],
        }
    }
