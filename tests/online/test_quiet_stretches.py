"""An arena runs the passes between its rules in one stretch of the world, whose compiled loop
takes the pose samples (`Arena._quiet_stretch`): its records are byte for byte those of the
same arena run pass by pass (`Arena.step`), also when a robot diverges inside a stretch."""

from __future__ import annotations

from pathlib import Path

import pytest
from arena_support import GENOTYPE, ROOT, SETTINGS

from pyrevolve.errors import InstabilityWarning
from pyrevolve.experiment.genotypes import genotype_operators
from pyrevolve.online.arena import Arena
from pyrevolve.online.records import RECORDS
from pyrevolve.simulation import World


def _arena(output: Path) -> Arena:
    operators = genotype_operators(
        "direct_tree", GENOTYPE, seed=5, crossover_probability=0.5, mutation_probability=0.8
    )
    world = ROOT / "worlds" / "plane.world"
    return Arena(
        SETTINGS, operators, output, seed=5, world=world, model_path=(str(ROOT / "models"),)
    )


def _run(output: Path, *, stretches: bool, explode_at: int | None = None) -> dict[str, object]:
    """Up to 40 s; ``explode_at``: the step (from 0) after which one robot is shot upwards
    past MuJoCo's bound, so that its physics diverges at that step's end."""
    quiet = []
    shot: list[tuple[float, int]] = []
    with _arena(output) as arena:
        if explode_at is not None:
            arena.run(max_time=8.0)  # (the same either way: compared below)

            def shoot(world: World) -> None:
                if not shot:
                    victim = sorted(arena.residents)[0]
                    world.data.qvel[world._model_dofs[victim][2]] = 1e11
                    shot.append((world.time, arena.residents[victim].id))

            dt = arena.world.model.opt.timestep
            arena.world.add_callback(shoot, (explode_at - arena.world.time / dt) * dt)
            arena.result = None
        real, real_end = arena._quiet_stretch, arena._pass_end
        inside: list[bool] = [False]

        def counted(limit: float | None) -> str | None:
            inside[0] = True
            reason = real(limit) if stretches else None
            inside[0] = False
            quiet.append(reason is not None)
            return reason

        def pass_end(limit: float | None) -> str:
            ended.append(inside[0])  # True: a stretch stopped where a robot diverged
            return real_end(limit)

        ended: list[bool] = []
        arena._quiet_stretch = counted  # type: ignore[method-assign]
        arena._pass_end = pass_end  # type: ignore[method-assign]
        with pytest.warns(InstabilityWarning) if explode_at is not None else _nothing():
            result = arena.run(max_time=40.0)
        assert arena.world.time == pytest.approx(40.0, abs=0.01) or result.reason != "time limit"
    records = {name: (output / name).read_bytes() for name in RECORDS}
    return {"records": records, "stretches": sum(quiet), "shot": shot, "stopped": sum(ended)}


class _nothing:
    def __enter__(self) -> None:
        pass

    def __exit__(self, *exc: object) -> None:
        pass


def test_stretches_write_the_records_pass_by_pass_writes(tmp_path: Path) -> None:
    by_pass = _run(tmp_path / "by_pass", stretches=False)
    stretched = _run(tmp_path / "stretched", stretches=True)
    assert by_pass["stretches"] == 0 and stretched["stretches"] > 5
    for name, data in by_pass["records"].items():  # type: ignore[union-attr]
        assert stretched["records"][name] == data, name  # type: ignore[index]
    assert len(by_pass["records"]["poses.csv"].splitlines()) > 1000  # type: ignore[index]


@pytest.mark.parametrize("before_pass_end", [1, 23], ids=["at a pass end", "inside a pass"])
def test_a_robot_that_diverges_inside_a_stretch_ends_it_as_a_pass_would(
    tmp_path: Path, before_pass_end: int
) -> None:
    """Passes are 40 steps (5 ms, 5 Hz); step 2400 is 12 s, inside the log rule's quiet 5 s."""
    explode_at = 2400 + 40 * 3 - before_pass_end
    by_pass = _run(tmp_path / "by_pass", stretches=False, explode_at=explode_at)
    stretched = _run(tmp_path / "stretched", stretches=True, explode_at=explode_at)
    for name, data in by_pass["records"].items():  # type: ignore[union-attr]
        assert stretched["records"][name] == data, name  # type: ignore[index]
    assert stretched["stretches"] > 5 and stretched["stopped"] == 1 and not by_pass["stopped"]
    ((when, victim),) = by_pass["shot"]  # type: ignore[misc]
    assert when == pytest.approx((explode_at + 1) * 0.005 - 0.005, abs=1e-9)
    deaths = by_pass["records"]["deaths.csv"].decode().splitlines()[1:]  # type: ignore[index]
    died = {int(row.split(",")[2]): float(row.split(",")[1]) for row in deaths}
    assert died[victim] == pytest.approx(12.6, abs=1e-6)  # at the end of its pass
