"""Export a stored experiment: Revolve's folder layout, or one tidy CSV table.

``revolve`` format: Revolve's tutorial-era ``experiment_management`` folders, as described in
`pyrevolve.experiment.revolve_layout`.

``csv`` format: one row per individual with its id, generation, parents, fitness, status,
timing, flattened behaviour (``displacement.x``) and morphology, and ``survived_generations``;
a run with ``simulation.environments`` adds ``fitness.ENV`` after ``fitness`` (the consolidated
fitness), its fitness in each environment. A run with a scene (``simulation.scene``) also gets
``NAME_scene.csv`` beside it (`scene_path`): one row per robot and object of each scene
evaluation (`SCENE_COLUMNS`, then the robot's flattened behaviour).

Both read the database as streams, `PAGE` rows at a time, from one snapshot of it (a run
writing meanwhile adds nothing halfway), and write as they read: the CSV's rows are merge-joined
by id with each individual's survivals (the generations' member lists unnested and sorted in
the database), its fitness per environment and its online life, so memory does not grow with
the number of individuals.
"""

from __future__ import annotations

import contextlib
import csv
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from sqlalchemy import Integer, Select, cast, create_engine, exists, func, select, true
from sqlalchemy.orm import Session

from ..errors import RevolveError
from .aggregates import _SUMMARY_COLUMNS
from .report import open_store
from .revolve_layout import RevolveLayout, flatten, text
from .safe_io import atomic_path
from .storage import (
    EnvironmentRow,
    ExperimentRow,
    ExperimentStore,
    GenerationRow,
    IndividualRow,
    LifeRow,
    SceneRow,
    _individuals_of,
)

__all__ = [
    "FORMATS",
    "PAGE",
    "SCENE_COLUMNS",
    "csv_rows",
    "export",
    "export_csv",
    "export_revolve",
    "flatten",
    "open_experiment",
    "scene_path",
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


PAGE = 1000  # rows fetched at a time from each of the export's streams


@contextlib.contextmanager
def _snapshot(store: ExperimentStore) -> Iterator[Session]:
    """A session whose reads all see one state of the database (a run writing meanwhile adds
    nothing halfway): SQLite's read transaction begun at once, PostgreSQL's REPEATABLE READ."""
    with Session(store.engine) as session:
        dialect = store.engine.dialect.name
        if dialect == "sqlite":  # the driver itself begins transactions only to write
            session.connection().exec_driver_sql("BEGIN")
        elif dialect == "postgresql":
            session.connection(execution_options={"isolation_level": "REPEATABLE READ"})
        yield session


def _stream(session: Session, query: Select[Any], page: int) -> Iterator[Any]:
    """``query``'s rows, ``page`` at a time (a server-side cursor where the driver has one)."""
    yield from session.execute(query, execution_options={"yield_per": page})


class _Merged:
    """Rows of a stream ordered by their first value (an individual's id), handed out for
    ascending ids: a merge join with the individuals' stream, holding one row at a time."""

    def __init__(self, rows: Iterable[Any]):
        self._rows = iter(rows)
        self._next = next(self._rows, None)

    def take(self, key: int) -> list[Any]:
        """The rows of id ``key`` (ids below it are passed over)."""
        out = []
        while self._next is not None and self._next[0] <= key:
            if self._next[0] == key:
                out.append(self._next)
            self._next = next(self._rows, None)
        return out


def _survivals_stream(session: Session, experiment_id: int, page: int) -> Iterator[Any]:
    """(individual id, generation number) for each generation whose survivors it was among,
    by id, then generation: the member lists unnested and sorted in the database (SQLite,
    PostgreSQL); elsewhere gathered here."""
    dialect = session.get_bind().dialect.name
    mine = GenerationRow.experiment_id == experiment_id
    if dialect in ("sqlite", "postgresql"):
        unnest = "json_each" if dialect == "sqlite" else "json_array_elements_text"
        each = getattr(func, unnest)(GenerationRow.members).table_valued("value")
        member = cast(each.c.value, Integer)
        query = (
            select(member, GenerationRow.number)
            .select_from(GenerationRow)
            .join(each, true())
            .where(mine)
            .order_by(member, GenerationRow.number)
        )
        yield from _stream(session, query, page)
    else:
        yield from _survivals_gathered(session, experiment_id, page)


def _survivals_gathered(session: Session, experiment_id: int, page: int) -> Iterator[Any]:
    """`_survivals_stream` where the database cannot unnest JSON: the member lists read
    here, one generation at a time, and sorted by id (a list of ints per individual)."""
    survived: dict[int, list[int]] = {}
    query = select(GenerationRow.number, GenerationRow.members).where(
        GenerationRow.experiment_id == experiment_id
    )
    for number, members in _stream(session, query.order_by(GenerationRow.number), page):
        for member in members:
            survived.setdefault(member, []).append(number)
    for member in sorted(survived):
        for number in survived[member]:
            yield member, number


def survivals(store: ExperimentStore) -> dict[int, list[int]]:
    """For each individual id, the generations whose survivors it was among."""
    survived: dict[int, list[int]] = {}
    with Session(store.engine) as session:
        for member, number in _survivals_stream(session, store.experiment_id, PAGE):
            survived.setdefault(member, []).append(number)
    return survived


def _individual_rows(
    session: Session, experiment_id: int, page: int, *columns: Any
) -> Iterator[Any]:
    """The experiment's individuals, by id: ``columns`` of each, ``page`` rows at a time."""
    query = (
        select(*columns)
        .where(IndividualRow.experiment_id == experiment_id)
        .order_by(IndividualRow.individual_id)
    )
    return _stream(session, query, page)


def export_revolve(
    store: ExperimentStore, dest: str | Path, *, images: bool = True, page: int = PAGE
) -> Path:
    """Write Revolve's experiment folder layout under ``dest``; returns ``dest``. The
    individuals are read ``page`` at a time and written as they come."""
    layout = RevolveLayout(dest)
    layout.create()
    layout.write_software(s.to_dict() for s in store.software_sessions())
    mine = store.experiment_id
    with _snapshot(store) as session:

        def written() -> Iterator[tuple[int, float | None]]:
            for ind in session.scalars(
                _individuals_of(mine), execution_options={"yield_per": page}
            ):
                layout.write_phenotype(ind.individual_id, ind.phenotype)
                layout.write_genotype(ind.individual_id, ind.genotype)
                layout.write_measurements(ind.individual_id, dict(ind.morphology))
                layout.write_behaviour(ind.individual_id, dict(ind.behaviour))
                if ind.status == "failed":
                    layout.write_failed(ind.individual_id, ind.genotype, ind.phenotype, ind.message)
                yield ind.individual_id, ind.fitness
                session.expunge(ind)  # the session keeps no individual it has written

        layout.write_fitness(written())
        generations = select(GenerationRow.number, GenerationRow.members).where(
            GenerationRow.experiment_id == mine
        )
        for number, members in _stream(session, generations.order_by(GenerationRow.number), page):
            layout.generation_folder(number).mkdir(exist_ok=True)
            if not images or not members:
                continue
            phenotypes = dict(
                session.execute(
                    select(IndividualRow.individual_id, IndividualRow.phenotype).where(
                        IndividualRow.experiment_id == mine,
                        IndividualRow.individual_id.in_(sorted(set(members))),
                    )
                ).all()
            )
            for member in members:
                if member in phenotypes:
                    layout.write_pictures(number, member, phenotypes[member])
    return layout.root


def _is_online(store: ExperimentStore, session: Session) -> bool:
    """An online run with at least one robot's life stored (its rows get `ONLINE_COLUMNS`)."""
    if not store.config.get("online"):
        return False
    return session.scalar(select(exists().where(LifeRow.experiment_id == store.experiment_id)))


@dataclass(frozen=True)
class _Table:
    """The CSV table's columns, and what a row needs to fill them."""

    header: list[str]
    online: bool  # the rows have `ONLINE_COLUMNS`
    renamed: dict[str, str]  # a morphological measure's column (``morphology.KEY`` if taken)


def _table(store: ExperimentStore, session: Session, page: int) -> _Table:
    """The fixed columns, then every behavioural and morphological measure that some
    individual has, in the order they first appear: one pass over the individuals' measures,
    ``page`` rows at a time."""
    online = _is_online(store, session)
    online_columns = ONLINE_COLUMNS if online else ()
    behaviour: dict[str, None] = {}
    morphology: dict[str, None] = {}
    measures = (IndividualRow.behaviour, IndividualRow.morphology)
    for done, measured in _individual_rows(session, store.experiment_id, page, *measures):
        behaviour.update(dict.fromkeys(flatten(done or {})))
        morphology.update(dict.fromkeys(flatten(measured or {})))
    taken = {*BASE_COLUMNS, *online_columns, *behaviour, "survived_generations"}
    renamed = {k: (f"morphology.{k}" if k in taken else k) for k in morphology}
    base = list(BASE_COLUMNS)
    at = base.index("fitness") + 1
    base[at:at] = [f"fitness.{e}" for e in store.environments]
    header = [*base, *online_columns, *behaviour, *renamed.values(), "survived_generations"]
    return _Table(header, online, renamed)


_ROW_COLUMNS = (*_SUMMARY_COLUMNS, IndividualRow.behaviour)  # a table row and behaviour


def _table_rows(
    store: ExperimentStore, session: Session, table: _Table, page: int
) -> Iterator[dict[str, Any]]:
    """The table's rows by id, each made from the individual's row merged with its
    survivals, its environments' fitness and (online) its life, all streamed by id."""
    mine = store.experiment_id
    environments = store.environments
    survived = _Merged(_survivals_stream(session, mine, page))
    results = _Merged(())
    if environments:
        results = _Merged(
            _stream(
                session,
                select(
                    EnvironmentRow.individual_id, EnvironmentRow.environment, EnvironmentRow.fitness
                )
                .where(EnvironmentRow.experiment_id == mine)
                .order_by(EnvironmentRow.individual_id, EnvironmentRow.id),
                page,
            )
        )
    lives = _Merged(())
    if table.online:
        life = (LifeRow.run, LifeRow.birth_time, LifeRow.death_time, LifeRow.cause)
        lives = _Merged(
            _stream(
                session,
                select(LifeRow.individual_id, *life)
                .where(LifeRow.experiment_id == mine)
                .order_by(LifeRow.individual_id, LifeRow.id),
                page,
            )
        )
    for ind in _individual_rows(session, mine, page, *_ROW_COLUMNS):
        fitness = {environment: value for _, environment, value in results.take(ind.individual_id)}
        life = lives.take(ind.individual_id)
        row: dict[str, Any] = {
            "id": ind.individual_id,
            "generation": ind.generation,
            "parents": ";".join(map(str, ind.parents)),
            "fitness": ind.fitness,
            **{f"fitness.{e}": fitness.get(e) for e in environments},
            "status": ind.status,
            "message": ind.message,
            "seconds": ind.seconds,
            **_life_columns(life[-1] if life else None),
            **flatten(ind.behaviour or {}),
            **{table.renamed[k]: v for k, v in flatten(ind.morphology or {}).items()},
            "survived_generations": ";".join(
                str(number) for _, number in survived.take(ind.individual_id)
            ),
        }
        yield {k: "" if v is None else text(v) for k, v in row.items()}


def csv_rows(store: ExperimentStore, page: int = PAGE) -> tuple[list[str], list[dict[str, Any]]]:
    """The CSV table's header and rows (values as written: ``;``-joined lists, '' for None),
    all in memory: `export_csv` streams them instead."""
    with _snapshot(store) as session:
        table = _table(store, session, page)
        return table.header, list(_table_rows(store, session, table, page))


def _life_columns(life: Any) -> dict[str, Any]:
    if life is None:
        return {}
    return {
        "run": life.run,
        "birth_time": life.birth_time,
        "death_time": life.death_time,
        "cause": life.cause,
    }


SCENE_COLUMNS = (
    "id", "environment", "slot", "name", "kind", "source", "companion_id", "fitness",
    "start.x", "start.y", "start.z", "end.x", "end.y", "end.z",
)  # fmt: skip


def scene_path(dest: str | Path) -> Path:
    """Where the scene rows go beside the CSV table ``dest``: ``NAME_scene.csv``."""
    path = Path(dest)
    return path.with_name(f"{path.stem}_scene{path.suffix or '.csv'}")


def _scene_rows(
    store: ExperimentStore, session: Session, page: int
) -> tuple[list[str], Iterator[dict[str, Any]]] | None:
    """The scene table's header and rows (one per robot and object of each scene evaluation,
    by individual, environment and slot; a robot's behavioural measures flattened), or None
    for a run without scene rows."""
    mine = SceneRow.experiment_id == store.experiment_id
    if not session.scalar(select(exists().where(mine))):
        return None
    behaviour: dict[str, None] = {}
    for (measured,) in _stream(session, select(SceneRow.behaviour).where(mine), page):
        behaviour.update(dict.fromkeys(flatten(measured or {})))
    header = [*SCENE_COLUMNS, *(k for k in behaviour if k not in SCENE_COLUMNS)]
    query = (
        select(SceneRow)
        .where(mine)
        .order_by(SceneRow.individual_id, SceneRow.environment, SceneRow.slot)
    )

    def rows() -> Iterator[dict[str, Any]]:
        for scene in session.scalars(query, execution_options={"yield_per": page}):
            row: dict[str, Any] = {
                **flatten(scene.behaviour or {}),
                "id": scene.individual_id,
                "environment": scene.environment,
                "slot": scene.slot,
                "name": scene.name,
                "kind": scene.kind,
                "source": scene.source,
                "companion_id": scene.companion_id,
                "fitness": scene.fitness,
                **dict(zip(("start.x", "start.y", "start.z"), scene.start or (), strict=False)),
                **dict(zip(("end.x", "end.y", "end.z"), scene.end or (), strict=False)),
            }
            session.expunge(scene)
            yield {k: "" if v is None else text(v) for k, v in row.items()}

    return header, rows()


def _write_csv(path: Path, header: list[str], rows: Iterable[dict[str, Any]]) -> None:
    """``rows`` written to ``path`` as they come (the file appears whole, or not at all)."""
    with atomic_path(path) as partial, partial.open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=header, restval="")
        writer.writeheader()
        for row in rows:
            writer.writerow(row)


def export_csv(store: ExperimentStore, dest: str | Path, *, page: int = PAGE) -> Path:
    """Write one row per individual to the CSV file ``dest``, and a run's scene rows (one per
    robot and object of each scene evaluation) to `scene_path` of it; returns ``dest``. Rows
    are read ``page`` at a time from one snapshot of the database and written as they come,
    so memory does not grow with the number of individuals."""
    path = Path(dest)
    path.parent.mkdir(parents=True, exist_ok=True)
    with _snapshot(store) as session:
        table = _table(store, session, page)
        _write_csv(path, table.header, _table_rows(store, session, table, page))
        scene = _scene_rows(store, session, page)
        if scene is not None:
            _write_csv(scene_path(path), *scene)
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
