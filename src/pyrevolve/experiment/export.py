"""Export a stored experiment: Revolve's folder layout, or one tidy CSV table.

``revolve`` format: Revolve's tutorial-era ``experiment_management`` folders, as described in
`pyrevolve.experiment.revolve_layout`.

``csv`` format: one row per individual with its id, generation, parents, fitness, status,
timing, flattened behaviour (``displacement.x``) and morphology, and ``survived_generations``;
a run with ``simulation.environments`` adds ``fitness.ENV`` after ``fitness`` (the consolidated
fitness), its fitness in each environment.
"""

from __future__ import annotations

import csv
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from sqlalchemy import create_engine, select
from sqlalchemy.orm import Session

from ..errors import RevolveError
from .report import open_store
from .revolve_layout import RevolveLayout, flatten, text
from .storage import ExperimentRow, ExperimentStore

__all__ = [
    "FORMATS",
    "csv_rows",
    "export",
    "export_csv",
    "export_revolve",
    "flatten",
    "open_experiment",
    "survivals",
]

FORMATS = ("revolve", "csv")
BASE_COLUMNS = ("id", "generation", "parents", "fitness", "status", "message", "seconds")
# an online run's robots (their generation is their birth's number; fitness the best of life)
ONLINE_COLUMNS = ("run", "birth_time", "death_time", "cause")


def open_experiment(
    output_dir: str | Path, database: str | None = None, name: str | None = None
) -> ExperimentStore:
    """The experiment named ``name`` (default: the only/first one) in the database."""
    if name is None:
        return open_store(Path(output_dir), database)
    url = database or f"sqlite:///{Path(output_dir) / 'experiment.sqlite'}"
    engine = create_engine(url)
    try:
        with Session(engine) as session:
            row = session.scalars(select(ExperimentRow).where(ExperimentRow.name == name)).first()
            if row is None:
                raise RevolveError(f"{url}: no experiment named '{name}'")
            seed, config = row.seed, row.config
    finally:
        engine.dispose()
    return ExperimentStore(url, name, seed=seed, config=config)


def survivals(store: ExperimentStore) -> dict[int, list[int]]:
    """For each individual id, the generations whose survivors it was among."""
    survived: dict[int, list[int]] = {}
    for generation in store.generations():
        for member in generation.members:
            survived.setdefault(member, []).append(generation.number)
    return survived


def export_revolve(store: ExperimentStore, dest: str | Path, *, images: bool = True) -> Path:
    """Write Revolve's experiment folder layout under ``dest``; returns ``dest``."""
    layout = RevolveLayout(dest)
    layout.create()
    individuals = store.individuals()
    layout.write_fitness((i.id, i.fitness) for i in individuals)
    layout.write_software(s.to_dict() for s in store.software_sessions())
    for ind in individuals:
        layout.write_phenotype(ind.id, ind.phenotype)
        layout.write_genotype(ind.id, ind.genotype)
        layout.write_measurements(ind.id, ind.morphology)
        layout.write_behaviour(ind.id, ind.behaviour)
        if ind.status == "failed":
            layout.write_failed(ind.id, ind.genotype, ind.phenotype, ind.message)
    by_id = {i.id: i for i in individuals}
    for generation in store.generations():
        layout.generation_folder(generation.number).mkdir(exist_ok=True)
        if not images:
            continue
        for member in generation.members:
            if member in by_id:
                layout.write_pictures(generation.number, member, by_id[member].phenotype)
    return layout.root


def _columns(rows: Iterable[dict[str, Any]]) -> list[str]:
    seen: dict[str, None] = {}
    for row in rows:
        seen.update(dict.fromkeys(row))
    return list(seen)


def csv_rows(store: ExperimentStore) -> tuple[list[str], list[dict[str, Any]]]:
    """The CSV table's header and rows (values as written: ``;``-joined lists, '' for None)."""
    survived = survivals(store)
    individuals = store.individuals()
    lives = _lives(store)
    online_columns = ONLINE_COLUMNS if lives else ()
    behaviour = [flatten(i.behaviour) for i in individuals]
    morphology = [flatten(i.morphology) for i in individuals]
    behaviour_columns = _columns(behaviour)
    taken = {*BASE_COLUMNS, *online_columns, *behaviour_columns, "survived_generations"}
    renamed = {k: (f"morphology.{k}" if k in taken else k) for k in _columns(morphology)}
    environments = store.environments  # a run with environments: fitness.ENV after fitness
    results = store.environment_results() if environments else {}
    environment_columns = [f"fitness.{e}" for e in environments]
    base = list(BASE_COLUMNS)
    base[base.index("fitness") + 1 : base.index("fitness") + 1] = environment_columns
    header = [
        *base, *online_columns, *behaviour_columns, *renamed.values(),
        "survived_generations",
    ]  # fmt: skip
    rows = []
    for ind, b, m in zip(individuals, behaviour, morphology, strict=True):
        row: dict[str, Any] = {
            "id": ind.id,
            "generation": ind.generation,
            "parents": ";".join(map(str, ind.parents)),
            "fitness": ind.fitness,
            **{
                f"fitness.{e}": getattr(results.get(ind.id, {}).get(e), "fitness", None)
                for e in environments
            },
            "status": ind.status,
            "message": ind.message,
            "seconds": ind.seconds,
            **_life_columns(lives.get(ind.id)),
            **b,
            **{renamed[k]: v for k, v in m.items()},
            "survived_generations": ";".join(map(str, survived.get(ind.id, []))),
        }
        rows.append({k: "" if v is None else text(v) for k, v in row.items()})
    return header, rows


def _lives(store: ExperimentStore) -> dict[int, Any]:
    """An online run's life of each robot, by individual id (none for an offline run)."""
    if not store.config.get("online"):
        return {}
    from ..online.store import lives

    return {life.individual_id: life for life in lives(store)}


def _life_columns(life: Any) -> dict[str, Any]:
    if life is None:
        return {}
    return {
        "run": life.run,
        "birth_time": life.birth_time,
        "death_time": life.death_time,
        "cause": life.cause,
    }


def export_csv(store: ExperimentStore, dest: str | Path) -> Path:
    """Write one row per individual to the CSV file ``dest``; returns ``dest``."""
    path = Path(dest)
    path.parent.mkdir(parents=True, exist_ok=True)
    header, rows = csv_rows(store)
    with path.open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=header, restval="")
        writer.writeheader()
        writer.writerows(rows)
    return path


def export(
    output_dir: str | Path,
    format: str = "revolve",
    *,
    database: str | None = None,
    dest: str | Path | None = None,
    name: str | None = None,
    images: bool = True,
) -> Path:
    """Export the experiment in ``output_dir`` (or at ``database``); returns what was written.

    ``dest`` defaults to ``output_dir/revolve`` (revolve) or ``output_dir/individuals.csv``.
    """
    if format not in FORMATS:
        raise RevolveError(f"unknown export format {format!r} (one of {', '.join(FORMATS)})")
    output = Path(output_dir)
    store = open_experiment(output, database, name)
    try:
        if format == "csv":
            return export_csv(store, dest or output / "individuals.csv")
        return export_revolve(store, dest or output / "revolve", images=images)
    finally:
        store.close()
