"""What the arena tests share: a small, quick arena and a function that runs one."""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Any

from pyrevolve.experiment.genotypes import genotype_operators
from pyrevolve.online.arena import Arena, ArenaSettings

ROOT = Path(__file__).resolve().parents[2]
# small and quick: 6 robots, at most 10, 16 births; evaluated at 5 s, births every 5 s
SETTINGS = ArenaSettings(
    population_size=6,
    population_limit=10,
    birth_limit=16,
    tournament_size=2,
    evaluation_time=4.0,
    warmup_time=1.0,
    timestep=0.005,
)
GENOTYPE = {
    "min_parts": 4,
    "max_parts": 10,
    "init_n_parts_mu": 7,
    "mutation_p_mutate_oscillators": 0.8,
    "mutation_p_duplicate_subtree": 0.2,
}


def run_arena(output: Path, seed: int = 3, settings: ArenaSettings = SETTINGS) -> dict:
    operators = genotype_operators(
        "direct_tree", GENOTYPE, seed=seed, crossover_probability=0.5, mutation_probability=0.8
    )
    world = ROOT / "worlds" / "plane.world"
    with Arena(
        settings, operators, output, seed=seed, world=world, model_path=(str(ROOT / "models"),)
    ) as arena:
        result = arena.run(max_time=600)
    tables = {}
    for name in ("robots", "poses", "fitness", "summary", "deaths"):
        with open(output / f"{name}.csv", newline="") as handle:
            tables[name] = list(csv.reader(handle))
    return {"result": result, **tables}


class CauseRecorder:
    """An arena recorder that keeps each death: (robot id, cause, age, drawn lifespan)."""

    def __init__(self) -> None:
        self.deaths: list[tuple[int, str, float, float | None]] = []

    def rewind(self, arena: Arena) -> None:
        pass

    def born(self, arena: Arena, resident: object) -> None:
        pass

    def logged(self, arena: Arena, rows: list) -> None:
        pass

    def died(self, arena: Arena, resident: Any, cause: str) -> None:
        self.deaths.append((resident.id, cause, resident.manager.age(), resident.lifespan))
