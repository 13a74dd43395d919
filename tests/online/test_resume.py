"""Exact resume: an arena stopped after a snapshot and opened again ends with records
identical, byte for byte, to those of a run never stopped (``test_online_experiment`` kills
whole runs with SIGKILL at random moments); a diverging robot leaves the arena."""

from __future__ import annotations

import csv
import dataclasses
from pathlib import Path

import pytest
from arena_support import GENOTYPE, ROOT, SETTINGS, CauseRecorder, run_arena

from pyrevolve.errors import InstabilityWarning
from pyrevolve.online.arena import Arena, ArenaSettings
from pyrevolve.online.records import RECORDS

SNAPSHOTTING = dataclasses.replace(SETTINGS, snapshot_interval=7.0, birth_limit=24)


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory: pytest.TempPathFactory) -> Path:
    output = tmp_path_factory.mktemp("uninterrupted")
    run_arena(output, settings=SNAPSHOTTING)
    return output


def _arena(output: Path, settings: ArenaSettings = SNAPSHOTTING, seed: int = 3) -> Arena:
    from pyrevolve.experiment.genotypes import genotype_operators

    operators = genotype_operators(
        "direct_tree", GENOTYPE, seed=seed, crossover_probability=0.5, mutation_probability=0.8
    )
    return Arena(
        settings,
        operators,
        output,
        seed=seed,
        world=ROOT / "worlds" / "plane.world",
        model_path=(str(ROOT / "models"),),
    )


def test_a_stopped_run_resumes_from_its_snapshot_in_process(
    tmp_path: Path, uninterrupted: Path
) -> None:
    with _arena(tmp_path) as arena:
        real = arena.snapshot
        taken = []

        def snapshot_then_crash(reason: str = "") -> None:
            real(reason)
            taken.append(arena.world.time)
            if len(taken) == 4:  # the start, 7, 14 and 21 s
                raise KeyboardInterrupt

        arena.snapshot = snapshot_then_crash  # type: ignore[method-assign]
        with pytest.raises(KeyboardInterrupt):
            arena.run()
        arena.world.run_for(1.0)  # work after the snapshot, with rows written: lost
        arena._sample()
    with _arena(tmp_path) as arena:
        assert arena.resumed_from == taken[-1] == pytest.approx(21.0)
        result = arena.run()
    assert result.reason == "birth limit"
    for name in RECORDS:
        assert (tmp_path / name).read_bytes() == (uninterrupted / name).read_bytes(), name
    with _arena(tmp_path) as arena:  # a finished run says how it ended, and runs nothing
        assert arena.run() == result
    assert (tmp_path / "poses.csv").read_bytes() == (uninterrupted / "poses.csv").read_bytes()


def test_a_folder_of_another_run_is_refused_untouched(uninterrupted: Path, tmp_path: Path) -> None:
    before = {name: (uninterrupted / name).read_bytes() for name in RECORDS}
    with pytest.raises(FileExistsError, match="holds an arena run with other settings or seed"):
        _arena(uninterrupted, seed=4)
    other = dataclasses.replace(SNAPSHOTTING, kill_fraction=0.5)
    with pytest.raises(FileExistsError, match="holds an arena run with other settings or seed"):
        _arena(uninterrupted, settings=other)
    assert before == {name: (uninterrupted / name).read_bytes() for name in RECORDS}


def test_a_diverging_robot_is_removed_with_its_cause_and_the_world_goes_on(
    tmp_path: Path,
) -> None:
    recorder = CauseRecorder()
    with _arena(tmp_path) as arena:
        arena.recorder = recorder
        result = arena.run(max_time=3.0)
        victim = next(iter(arena.residents))
        victim_id = arena.residents[victim].id
        arena.result = None  # go on past the time limit
        dofs = arena.world._model_dofs[victim]
        arena.world.data.qvel[dofs[2]] = 1e11  # shot upwards past MuJoCo's bound: it explodes
        with pytest.warns(InstabilityWarning, match="physics diverged"):
            arena.run(max_time=6.0)
        assert victim not in arena.residents
        assert [death[:2] for death in recorder.deaths] == [(victim_id, "diverged")]
        assert arena.world.time == pytest.approx(6.0)
        assert arena.births > result.births and arena.deaths == 1  # births went on
        assert len(arena.residents) == arena.births - 1


def test_a_replay_from_a_kept_snapshot_shows_what_happened(uninterrupted: Path) -> None:
    """Every snapshot is kept; a replay from the one before t = 30 s reaches 30 s with every
    robot where poses.csv has it then, and the births and deaths of the run."""
    from pyrevolve.online.replay import replay_from
    from pyrevolve.online.snapshots import history

    before = {p.name: p.read_bytes() for p in uninterrupted.iterdir() if p.is_file()}
    kept = [t for t, _ in history(uninterrupted)]
    assert kept[:4] == pytest.approx([0.0, 7.0, 14.0, 21.0], abs=0.2)  # the start too
    config = {
        "genotype": "direct_tree",
        "genotype_config": GENOTYPE,
        "seed": 3,
        "population": {"crossover_probability": 0.5, "mutation_probability": 0.8},
        "simulation": {"world": str(ROOT / "worlds" / "plane.world"),
                       "model_path": [str(ROOT / "models")]},
    }  # fmt: skip
    arena = replay_from(uninterrupted, 30.0, config)
    try:
        now = arena.world.time
        assert now == pytest.approx(30.0, abs=1e-6)
        with open(uninterrupted / "poses.csv", newline="") as handle:
            rows = [r for r in csv.DictReader(handle)
                    if abs(int(r["sec"]) + int(r["nsec"]) * 1e-9 - now) < 1e-6]  # fmt: skip
        recorded = {int(r["id"]): (float(r["x"]), float(r["y"]), float(r["z"])) for r in rows}
        shown = {
            resident.id: tuple(arena.world.model_pose(name).position.to_array())
            for name, resident in arena.residents.items()
        }
        assert shown == recorded and len(shown) >= 4
        with open(uninterrupted / "robots.csv", newline="") as handle:
            born = [r for r in csv.DictReader(handle) if float(r["t_birth"]) <= now]
        assert arena.births == len(born)
        for _ in range(25):  # and on: the births and deaths of the next 5 s
            arena.step()
        with open(uninterrupted / "robots.csv", newline="") as handle:
            born = [r for r in csv.DictReader(handle) if float(r["t_birth"]) <= 35.0 + 1e-6]
        assert arena.births == len(born)
    finally:
        arena.close()
    after = {p.name: p.read_bytes() for p in uninterrupted.iterdir() if p.is_file()}
    assert after == before  # a replay writes nothing


def test_a_folder_another_arena_is_writing_is_refused(tmp_path: Path) -> None:
    from pyrevolve.experiment.run_lock import ExperimentLocked

    with _arena(tmp_path) as first:
        first.run(max_time=2.0)
        with pytest.raises(ExperimentLocked, match=r"arena .* is already being run by PID"):
            _arena(tmp_path)
    with _arena(tmp_path) as again:  # the first has let go: the folder is free
        assert again.result is not None and again.result.reason == "time limit"
