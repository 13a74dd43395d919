"""Export a stored experiment: Revolve's folder layout, or one tidy CSV table.

``revolve`` format (Revolve's tutorial-era ``experiment_management`` layout)::

    DEST/data_fullevolution/fitness.csv                       id,fitness (None: no fitness)
    DEST/data_fullevolution/phenotypes/{id}.yaml
    DEST/data_fullevolution/genotypes/genotype_{id}.txt
    DEST/data_fullevolution/descriptors/phenotype_measurements_{id}.txt   key value lines
    DEST/data_fullevolution/descriptors/behavioural/behavior_desc_{id}.txt  key value lines
    DEST/data_fullevolution/failed_eval_robots/               genotype + phenotype of failed ones
    DEST/selectedpop_{gen}/body_{id}.png, brain_{id}.png      per survivor of generation gen

``csv`` format: one row per individual with its id, generation, parents, fitness, status,
timing, flattened behaviour (``displacement.x``) and morphology, and ``survived_generations``.
"""

from __future__ import annotations

import csv
import shutil
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

from sqlalchemy import create_engine, select
from sqlalchemy.orm import Session

from ..errors import RevolveError
from .report import open_store
from .storage import ExperimentRow, ExperimentStore, StoredIndividual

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


def flatten(values: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    """Nested mappings become dotted keys: ``{"d": {"x": 1}}`` → ``{"d.x": 1}``."""
    flat: dict[str, Any] = {}
    for key, value in values.items():
        name = f"{prefix}{key}"
        if isinstance(value, Mapping):
            flat.update(flatten(value, f"{name}."))
        else:
            flat[name] = value
    return flat


def survivals(store: ExperimentStore) -> dict[int, list[int]]:
    """For each individual id, the generations whose survivors it was among."""
    survived: dict[int, list[int]] = {}
    for generation in store.generations():
        for member in generation.members:
            survived.setdefault(member, []).append(generation.number)
    return survived


def _text(value: Any) -> str:
    """Python's own spelling (``repr`` for floats: exact), ``None`` for missing values."""
    return repr(value) if isinstance(value, float) else str(value)


def _key_value_lines(values: Mapping[str, Any]) -> str:
    return "".join(f"{key} {_text(value)}\n" for key, value in flatten(values).items())


def export_revolve(store: ExperimentStore, dest: str | Path, *, images: bool = True) -> Path:
    """Write Revolve's experiment folder layout under ``dest``; returns ``dest``."""
    root = Path(dest)
    data = root / "data_fullevolution"
    folders = {
        "phenotypes": data / "phenotypes",
        "genotypes": data / "genotypes",
        "descriptors": data / "descriptors",
        "behavioural": data / "descriptors" / "behavioural",
        "failed": data / "failed_eval_robots",
    }
    for folder in folders.values():
        folder.mkdir(parents=True, exist_ok=True)
    individuals = store.individuals()
    lines = [f"{i.id},{_text(i.fitness)}\n" for i in individuals]
    (data / "fitness.csv").write_text("".join(lines))
    for ind in individuals:
        (folders["phenotypes"] / f"{ind.id}.yaml").write_text(ind.phenotype)
        (folders["genotypes"] / f"genotype_{ind.id}.txt").write_text(ind.genotype)
        (folders["descriptors"] / f"phenotype_measurements_{ind.id}.txt").write_text(
            _key_value_lines(ind.morphology)
        )
        (folders["behavioural"] / f"behavior_desc_{ind.id}.txt").write_text(
            _key_value_lines(ind.behaviour)
        )
        if ind.status == "failed":
            (folders["failed"] / f"genotype_{ind.id}.txt").write_text(ind.genotype)
            (folders["failed"] / f"{ind.id}.yaml").write_text(ind.phenotype)
            (folders["failed"] / f"{ind.id}.txt").write_text(f"{ind.message}\n")
    by_id = {i.id: i for i in individuals}
    rendered: dict[int, Path] = {}  # member id -> the folder its pictures were first drawn in
    for generation in store.generations():
        folder = root / f"selectedpop_{generation.number}"
        folder.mkdir(exist_ok=True)
        if not images:
            continue
        for member in generation.members:
            if member in rendered:  # drawn once, copied for later generations
                for name in _picture_names(member):
                    shutil.copyfile(rendered[member] / name, folder / name)
            elif member in by_id:
                _render_pictures(by_id[member], folder)
                rendered[member] = folder
    return root


def _picture_names(member: int) -> tuple[str, str]:
    return f"body_{member}.png", f"brain_{member}.png"


def _render_pictures(individual: StoredIndividual, folder: Path) -> None:
    """Draw the body and the brain of a stored individual, as Revolve's selectedpop folders hold."""
    from ..revolve_bot import RevolveBot

    robot = RevolveBot()
    robot.load_yaml(individual.phenotype)
    body, brain = _picture_names(individual.id)
    robot.render2d(folder / body)
    robot.render_brain(folder / brain)


def _columns(rows: Iterable[dict[str, Any]]) -> list[str]:
    seen: dict[str, None] = {}
    for row in rows:
        seen.update(dict.fromkeys(row))
    return list(seen)


def csv_rows(store: ExperimentStore) -> tuple[list[str], list[dict[str, Any]]]:
    """The CSV table's header and rows (values as written: ``;``-joined lists, '' for None)."""
    survived = survivals(store)
    individuals = store.individuals()
    behaviour = [flatten(i.behaviour) for i in individuals]
    morphology = [flatten(i.morphology) for i in individuals]
    behaviour_columns = _columns(behaviour)
    taken = {*BASE_COLUMNS, *behaviour_columns, "survived_generations"}
    renamed = {k: (f"morphology.{k}" if k in taken else k) for k in _columns(morphology)}
    header = [*BASE_COLUMNS, *behaviour_columns, *renamed.values(), "survived_generations"]
    rows = []
    for ind, b, m in zip(individuals, behaviour, morphology, strict=True):
        row: dict[str, Any] = {
            "id": ind.id,
            "generation": ind.generation,
            "parents": ";".join(map(str, ind.parents)),
            "fitness": ind.fitness,
            "status": ind.status,
            "message": ind.message,
            "seconds": ind.seconds,
            **b,
            **{renamed[k]: v for k, v in m.items()},
            "survived_generations": ";".join(map(str, survived.get(ind.id, []))),
        }
        rows.append({k: "" if v is None else _text(v) for k, v in row.items()})
    return header, rows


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
