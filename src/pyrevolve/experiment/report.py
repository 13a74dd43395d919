"""Experiment reports: fitness over generations (PNG), the best individuals (table), the best
robot as YAML, SDF and pictures, the best robots' paths over the ground they walked on (PNG),
and a video of the best walking when headless rendering works.

Every file is written whole or not at all (`pyrevolve.experiment.safe_io.atomic_path`): on a
full disk the report stops with an OSError naming the file, and no empty or cut-off file is
left (a file from an earlier report stays as it was).

What it shows is read as aggregates (`pyrevolve.experiment.aggregates`): the ten best, the
counts, each generation's statistics and its survivors' fitness per environment, one
generation at a time, so its time and memory hardly grow with the run's length."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from sqlalchemy import create_engine, select
from sqlalchemy.orm import Session

from ..errors import RenderingUnavailable, RevolveError
from ..software import describe, differences
from . import aggregates
from .safe_io import atomic_path, remove_partials, storage_errors, write_text_atomically
from .storage import ExperimentRow, ExperimentStore, SoftwareSession

__all__ = [
    "TRAJECTORIES",
    "open_store",
    "software_lines",
    "write_best_robot",
    "write_best_table",
    "write_report",
]


TRAJECTORIES = 3  # the best robots whose paths the report draws (each simulated again)


def open_store(output_dir: Path, database: str | None = None) -> ExperimentStore:
    """The experiment stored in ``output_dir`` (or at ``database``)."""
    url = database or f"sqlite:///{Path(output_dir) / 'experiment.sqlite'}"
    if url.startswith("sqlite:///") and not Path(url.removeprefix("sqlite:///")).is_file():
        raise RevolveError(f"{output_dir}: no experiment database (experiment.sqlite) here")
    with storage_errors(url, resume=False):
        engine = create_engine(url)
        try:
            with Session(engine) as session:
                row = session.scalars(select(ExperimentRow)).first()
                if row is None:
                    raise RevolveError(f"{url}: the database holds no experiment")
                name, seed, config = row.name, row.seed, row.config
        finally:
            engine.dispose()
        return ExperimentStore(url, name, seed=seed, config=config)


def _fitness_plot(store: ExperimentStore, generations: list[Any], path: Path) -> None:
    from .plots import fitness_figure

    figure = fitness_figure(store.name, generations)
    with atomic_path(path) as partial:
        figure.savefig(partial, format="png")


def software_lines(sessions: list[SoftwareSession]) -> list[str]:
    """``# software: ...`` for each session whose software differs from the one before."""
    if not sessions:
        return ["# software: not recorded (the experiment was started by an older pyrevolve)"]
    lines = []
    for i, session in enumerate(sessions):
        if i == 0 or differences(sessions[i - 1].versions, session.versions):
            since = f" (from generation {session.from_generation})" if i else ""
            lines.append(f"# software{since}: {describe(session.versions)}")
    return lines


def _best_per_environment(store: ExperimentStore) -> dict[str, dict[str, Any] | None]:
    """Each environment's fittest individual there (ties: the lower id), or None."""
    best = store.query(aggregates.best_per_environment, store.environments)
    return {e: None if b is None else {"id": b[0], "fitness": b[1]} for e, b in best.items()}


def _environment_lines(
    store: ExperimentStore, folder: Path, files: dict[str, Path], ranked: list[Any], lines: list
) -> list[str]:
    """A run with environments: ``environments.png`` (fitness per environment over the
    generations), the table's lines with each one's fitness there, and the best per
    environment."""
    from .plots import environments_figure

    environments = store.environments
    ids = [individual.id for individual in ranked]
    fitnesses = store.query(aggregates.environment_fitnesses, ids, environments)
    files["environments"] = folder / "environments.png"
    numbers, series = store.query(aggregates.environment_series, environments)
    figure = environments_figure(store.name, numbers, environments, series)
    with atomic_path(files["environments"]) as partial:
        figure.savefig(partial, format="png")

    def value(individual_id: int, environment: str) -> str:
        fitness = fitnesses.get(individual_id, {}).get(environment)
        return f"{'-' if fitness is None else f'{fitness:.5f}':>12}"

    front = store.config.get("front")
    out = [f"# fitness: consolidated over the environments (front {front})"]
    head, parents = lines[0].rsplit("  ", 1)  # the columns go before the parents
    out.append(head + "".join(f" {e[:12]:>12}" for e in environments) + "  " + parents)
    for line, individual in zip(lines[1:], ranked, strict=False):
        head, parents = line.rsplit("  ", 1)
        out.append(
            head + "".join(f" {value(individual.id, e)}" for e in environments) + "  " + parents
        )
    out.append("")
    out.append("# best per environment")
    for environment, best in _best_per_environment(store).items():
        shown = "-" if best is None else f"id {best['id']}  fitness {best['fitness']:.5f}"
        out.append(f"{environment:>12}: {shown}")
    return out


def write_report(
    output_dir: str | Path,
    *,
    database: str | None = None,
    video: bool = True,
    video_seconds: float = 10.0,
) -> dict[str, Path]:
    """Write the report files into ``output_dir/report``; returns them by kind. Each file is
    replaced whole (a failure leaves the earlier one, or none)."""
    output = Path(output_dir)
    store = open_store(output, database)
    try:
        with storage_errors(store.url, resume=False):
            return _write_report(store, output, video, video_seconds)
    finally:
        store.close()


def write_best_table(
    folder: Path, sessions: list[SoftwareSession], lines: list[str], files: dict[str, Path]
) -> None:
    """``best_individuals.txt``: the software each session ran, then the table's ``lines``."""
    files["best_table"] = folder / "best_individuals.txt"
    write_text_atomically(
        files["best_table"], "\n".join([*software_lines(sessions), *lines]) + "\n"
    )


def write_best_robot(folder: Path, phenotype: str, files: dict[str, Path]) -> Any:
    """The best robot as YAML, SDF and pictures of its body and brain; the robot."""
    from ..revolve_bot import RevolveBot

    robot = RevolveBot()
    robot.load_yaml(phenotype)
    files["best_yaml"] = folder / "best_robot.yaml"
    write_text_atomically(files["best_yaml"], phenotype)
    files["best_sdf"] = folder / "best_robot.sdf"
    with atomic_path(files["best_sdf"]) as partial:
        robot.save_file(partial, conf_type="sdf")
    files["best_body"] = folder / "best_body.png"
    with atomic_path(files["best_body"]) as partial:
        robot.render_body(partial)
    files["best_brain"] = folder / "best_brain.png"
    with atomic_path(files["best_brain"]) as partial:
        robot.render_brain(partial)
    return robot


def _trajectories_plot(
    store: ExperimentStore, ranked: list[Any], folder: Path, files: dict[str, Path]
) -> None:
    """``trajectories.png``: the `TRAJECTORIES` best robots' paths over their evaluation
    window, simulated again as evaluated, over the experiment's terrain. Where that cannot be
    simulated (the world file is not here), ``trajectories_unavailable.txt`` says why."""
    from ..revolve_bot import RevolveBot
    from .replay import drawn_companions, simulation_settings, trajectory_plot, walk_trajectory

    settings = simulation_settings(store.config)
    paths = []
    try:
        for individual in ranked[:TRAJECTORIES]:
            robot = RevolveBot()
            robot.load_yaml(individual.phenotype)
            label = f"#{individual.id} (fitness {individual.fitness:.4g})"
            drawn = drawn_companions(store, individual.id)  # its scene's companions, if any
            paths.append((label, walk_trajectory(robot, settings, drawn=drawn)))
    except RevolveError as exc:
        write_text_atomically(folder / "trajectories_unavailable.txt", f"{exc}\n")
        return
    window = settings.grace_time + settings.evaluation_time
    title = f"{store.name}: the {len(paths)} best robots' paths over {window:g} s"
    figure = trajectory_plot(title, paths, settings)
    files["trajectories"] = folder / "trajectories.png"
    with atomic_path(files["trajectories"]) as partial:
        figure.savefig(partial, format="png")
    (folder / "trajectories_unavailable.txt").unlink(missing_ok=True)  # an earlier report's


def _write_report(
    store: ExperimentStore, output: Path, video: bool, video_seconds: float
) -> dict[str, Path]:
    folder = output / "report"
    folder.mkdir(parents=True, exist_ok=True)
    remove_partials(folder)  # of a report killed mid-write
    if store.config.get("online"):
        from ..online.report import write_online_report

        return write_online_report(store, output, folder, video, video_seconds)
    files: dict[str, Path] = {}
    ranked = store.query(aggregates.ranked, 10)  # the ten fittest, fittest first
    generations = store.query(aggregates.fitness_series)
    if not generations or not ranked:
        raise RevolveError(f"{output}: the experiment has no evaluated generation yet")
    files["fitness"] = folder / "fitness.png"
    _fitness_plot(store, generations, files["fitness"])
    lines = [
        f"{'rank':>4} {'id':>6} {'gen':>4} {'fitness':>12} {'modules':>7} {'hinges':>6}  parents"
    ]
    for rank, ind in enumerate(ranked, start=1):
        morphology = ind.morphology
        lines.append(
            f"{rank:>4} {ind.id:>6} {ind.generation:>4} {ind.fitness:>12.5f} "
            f"{morphology.get('absolute_size', '?'):>7} {morphology.get('hinge_count', '?'):>6}  "
            f"{','.join(map(str, ind.parents)) or '-'}"
        )
    environments = store.environments
    if environments:  # a run with environments: its fitnesses there, and the best in each
        lines = _environment_lines(store, folder, files, ranked, lines)
    sessions = store.software_sessions()
    write_best_table(folder, sessions, lines, files)
    best = ranked[0]
    robot = write_best_robot(folder, best.phenotype, files)
    _trajectories_plot(store, ranked, folder, files)
    summary = {
        "experiment": store.name,
        "best_id": best.id,
        "best_fitness": best.fitness,
        "generations": len(generations),
        "individuals": store.query(aggregates.count_individuals),
        "software": [s.to_dict() for s in sessions],
    }
    if environments:
        summary["front"] = store.config.get("front")
        summary["best_per_environment"] = _best_per_environment(store)
    from ..quality_diversity.report import write_qd_report

    summary.update(write_qd_report(store, folder, files))  # archive.png, qd.png
    files["summary"] = folder / "summary.json"
    write_text_atomically(files["summary"], json.dumps(summary, indent=2))
    if video:
        from .replay import drawn_companions, record_walk, simulation_settings

        path = folder / "best_robot.mp4"
        drawn = drawn_companions(store, best.id)  # its scene's companions, if any
        try:
            with atomic_path(path) as partial:
                settings = simulation_settings(store.config)
                record_walk(robot, settings, partial, video_seconds, drawn=drawn)
            files["video"] = path
        except RenderingUnavailable as exc:
            write_text_atomically(folder / "video_unavailable.txt", f"{exc}\n")
    return files
