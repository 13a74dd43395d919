"""Replaying any stretch of an online run from its kept snapshots.

Every snapshot of a run is kept in ``run_<r>/history/`` (`pyrevolve.online.snapshots`). A
replay restores the last one at or before the wanted time and runs the arena on from it,
rules and all (births, matings, deaths), writing nothing: since a run is a function of its
seed and its snapshot, the replay shows what happened, bit for bit (`replay_from`).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from .arena import Arena, arena_for
from .settings import SCHEMES, ArenaSettings, MeetSettings
from .snapshots import history, load_snapshot_file, read_identity

__all__ = ["replay_from"]

_SETTINGS = {"Arena": ArenaSettings, "MeetArena": MeetSettings}


def replay_from(folder: str | Path, time: float, config: dict[str, Any]) -> Arena:
    """The arena of the run in ``folder`` as it was at simulated ``time`` (the first pose
    sample at or after it), after that moment's rules, ready to `Arena.step` on. ``config`` is
    the experiment's stored configuration (its genotype and variation settings make the same
    children). If the run ended on the way, ``arena.result`` says how. Close it when done; it
    writes nothing."""
    from ..experiment.genotypes import genotype_operators

    folder = Path(folder)
    identity = read_identity(folder)
    kept = history(folder)
    if identity is None or not kept:
        raise ValueError(f"{folder}: no online run with kept snapshots here")
    settings_class = _SETTINGS.get(identity.get("scheme", "Arena"))
    if settings_class is None or settings_class not in SCHEMES.values():
        raise ValueError(f"{folder}: an arena of an unknown scheme {identity.get('scheme')!r}")
    settings = settings_class(**identity["settings"])
    before = [path for t, path in kept if t <= time + 1e-9] or [kept[0][1]]
    population = config.get("population", {})
    operators = genotype_operators(
        config.get("genotype", "direct_tree"),
        config.get("genotype_config", {}),
        seed=config.get("seed", 0),
        crossover_probability=population.get("crossover_probability", 0.8),
        mutation_probability=population.get("mutation_probability", 0.8),
    )
    simulation = config.get("simulation", {})
    arena = arena_for(settings)(
        settings,
        operators,
        folder,
        seed=identity["seed"],
        world=simulation.get("world"),
        model_path=tuple(simulation.get("model_path", ())),
        run=identity["run"],
        replay=load_snapshot_file(before[-1]),
    )
    try:  # every pass with its rules, the one at ``time`` too, as the run did
        while arena.world.time < time - 1e-9 and not arena.step():
            pass
    except BaseException:
        arena.close()
        raise
    return arena
