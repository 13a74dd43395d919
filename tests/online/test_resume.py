"""Exact resume: an arena stopped after a snapshot and opened again ends with records
identical, byte for byte, to those of a run never stopped (``test_online_experiment`` kills
whole runs with SIGKILL at random moments); a diverging robot leaves the arena."""

from __future__ import annotations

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
            if len(taken) == 3:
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
