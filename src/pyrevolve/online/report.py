"""The report of an online run (``revolve report OUTPUT`` on an experiment with ``online:``).

``OUTPUT/report/`` gets:

* ``fitness_births.png``: fitness against births, per run (best and mean of the living robots
  at each log, and each robot's best at its birth number);
* ``population.png``: living robots, births and deaths over simulated time, per run;
* ``best_individuals.txt``: the ten robots with the best fitness of their lives (run, birth,
  life span and how it ended);
* the best robot as YAML, SDF and pictures, as offline;
* ``summary.json``;
* ``arena.mp4``: the arena of run 0 from its last snapshot on, every robot alive then still
  moving (when headless rendering works; else ``video_unavailable.txt``).

Every file is written whole or not at all (`pyrevolve.experiment.safe_io.atomic_path`).

What it shows is read as aggregates and streams (`pyrevolve.online.store`): the ten best, the
counts of births and deaths, and the logs, the population rows and each robot's birth number
and best fitness streamed into arrays (8 bytes a value), never every individual at once.
"""

from __future__ import annotations

import gc
import json
from pathlib import Path
from typing import Any

from ..errors import RenderingUnavailable, RevolveError
from ..experiment import aggregates
from ..experiment.report import write_best_robot, write_best_table
from ..experiment.safe_io import atomic_path, write_text_atomically
from ..experiment.storage import ExperimentStore
from .store import best_dots, life_counts, lives_of, log_columns, summary_columns

__all__ = ["arena_video", "write_online_report"]


def write_online_report(
    store: ExperimentStore, output: Path, folder: Path, video: bool, video_seconds: float
) -> dict[str, Path]:
    from .plots import fitness_births_figure, population_figure

    ranked = store.query(aggregates.ranked, 10)  # the ten fittest, fittest first
    if not ranked:
        raise RevolveError(f"{output}: the online run has logged no fitness yet")
    files: dict[str, Path] = {}
    counts = store.query(life_counts)
    figures = {  # drawn one at a time
        "fitness": (
            "fitness_births.png",
            lambda: fitness_births_figure(
                store.name, store.query(log_columns), dots=store.query(best_dots)
            ),
        ),
        "population": (
            "population.png",
            lambda: population_figure(store.name, store.query(summary_columns)),
        ),
    }
    for kind, (name, draw) in figures.items():
        files[kind] = folder / name
        figure = draw()
        with atomic_path(files[kind]) as partial:
            figure.savefig(partial, format="png")
        figure.clear()  # its artists hold every log's and robot's point: gone before the next
        del figure
        gc.collect()
    life_of = store.query(lives_of, [i.id for i in ranked])
    lines = [
        f"{'rank':>4} {'id':>8} {'run':>3} {'birth':>5} {'born (s)':>9} {'died (s)':>9} "
        f"{'how':>9} {'fitness':>10} {'modules':>7}  parents"
    ]
    for rank, ind in enumerate(ranked, start=1):
        life = life_of.get(ind.id)
        died = "-" if life is None or life.death_time is None else f"{life.death_time:.1f}"
        lines.append(
            f"{rank:>4} {ind.id:>8} {life.run if life else '?':>3} {ind.generation:>5} "
            f"{life.birth_time if life else float('nan'):>9.1f} {died:>9} "
            f"{(life.cause if life and life.cause else 'alive'):>9} {ind.fitness:>10.5f} "
            f"{ind.morphology.get('absolute_size', '?'):>7}  "
            f"{','.join(map(str, ind.parents)) or '-'}"
        )
    sessions = store.software_sessions()
    write_best_table(folder, sessions, lines, files)
    best = ranked[0]
    write_best_robot(folder, best.phenotype, files)
    summary = {
        "experiment": store.name,
        "online": True,
        "runs": counts.runs,
        "births": counts.births,
        "deaths": counts.deaths,
        "best_id": best.id,
        "best_fitness": best.fitness,
        "individuals": store.query(aggregates.count_individuals),
        "software": [s.to_dict() for s in sessions],
    }
    files["summary"] = folder / "summary.json"
    write_text_atomically(files["summary"], json.dumps(summary, indent=2))
    if video and counts.runs:
        path = folder / "arena.mp4"
        try:
            with atomic_path(path) as partial:
                arena_video(store.config, output, counts.runs[0], partial, video_seconds)
            files["video"] = path
        except RenderingUnavailable as exc:
            write_text_atomically(folder / "video_unavailable.txt", f"{exc}\n")
    return files


def arena_video(
    config: dict[str, Any],
    output: Path,
    run: int,
    path: str | Path,
    seconds: float,
    *,
    fps: float = 30.0,
    width: int = 960,
    height: int = 540,
) -> int:
    """Film ``seconds`` of run ``run``'s arena from its latest snapshot on (nothing in
    ``output`` is changed) to the MP4 ``path``, looking down on every living robot; the
    frame count (`pyrevolve.online.viewer.film_arena`)."""
    from ..simulation.render import require_rendering
    from .viewer import film_arena, open_arena

    require_rendering()  # before anything is built
    arena = open_arena(output, run, config)
    try:
        return film_arena(arena, path, seconds, fps=fps, width=width, height=height)
    finally:
        arena.close()
