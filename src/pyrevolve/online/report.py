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
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from ..errors import RenderingUnavailable, RevolveError
from ..experiment.report import write_best_robot, write_best_table
from ..experiment.safe_io import atomic_path, write_text_atomically
from ..experiment.storage import ExperimentStore
from .store import fitness_by_log, lives, summaries

__all__ = ["arena_video", "write_online_report"]


def write_online_report(
    store: ExperimentStore, output: Path, folder: Path, video: bool, video_seconds: float
) -> dict[str, Path]:
    from .plots import fitness_births_figure, population_figure

    individuals = {i.id: i for i in store.individuals()}
    scored = [i for i in individuals.values() if i.fitness is not None]
    if not scored:
        raise RevolveError(f"{output}: the online run has logged no fitness yet")
    files: dict[str, Path] = {}
    life_rows = lives(store)
    best_of_life = {i.id: i.fitness for i in individuals.values()}
    figures = {
        "fitness": (
            "fitness_births.png",
            fitness_births_figure(store.name, fitness_by_log(store), life_rows, best_of_life),
        ),
        "population": ("population.png", population_figure(store.name, summaries(store))),
    }
    for kind, (name, figure) in figures.items():
        files[kind] = folder / name
        with atomic_path(files[kind]) as partial:
            figure.savefig(partial, format="png")
    ranked = sorted(scored, key=lambda i: (-i.fitness, i.id))
    life_of = {life.individual_id: life for life in life_rows}
    lines = [
        f"{'rank':>4} {'id':>8} {'run':>3} {'birth':>5} {'born (s)':>9} {'died (s)':>9} "
        f"{'how':>9} {'fitness':>10} {'modules':>7}  parents"
    ]
    for rank, ind in enumerate(ranked[:10], start=1):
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
    runs = sorted({life.run for life in life_rows})
    summary = {
        "experiment": store.name,
        "online": True,
        "runs": runs,
        "births": len(life_rows),
        "deaths": sum(life.death_time is not None for life in life_rows),
        "best_id": best.id,
        "best_fitness": best.fitness,
        "individuals": len(individuals),
        "software": [s.to_dict() for s in sessions],
    }
    files["summary"] = folder / "summary.json"
    write_text_atomically(files["summary"], json.dumps(summary, indent=2))
    if video and runs:
        path = folder / "arena.mp4"
        try:
            with atomic_path(path) as partial:
                arena_video(store.config, output, runs[0], partial, video_seconds)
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
