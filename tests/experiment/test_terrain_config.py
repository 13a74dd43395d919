"""``simulation: {terrain: ...}`` in experiment files, and evaluations on that terrain."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from pyrevolve.experiment.config import ExperimentError, parse_experiment
from pyrevolve.experiment.evaluation import SimulationSettings, evaluate_robot, evaluation_world
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.simulation.terrains import TerrainSpec, heightfield

ROOT = Path(__file__).resolve().parents[2]
WORLD = str(ROOT / "worlds" / "plane.world")
SPIDER = ROOT / "experiments" / "examples" / "yaml" / "spider.yaml"
STEPS = {"type": "steps", "seed": 3, "size": [2, 2], "granularity": 0.5, "step_height": 0.08}


@pytest.fixture(autouse=True)
def _terrain_cache(tmp_path_factory: pytest.TempPathFactory, monkeypatch: pytest.MonkeyPatch):
    monkeypatch.setenv("PYREVOLVE_TERRAIN_CACHE", str(tmp_path_factory.getbasetemp()))


def test_terrain_key_parses_and_is_stored() -> None:
    config = parse_experiment({"simulation": {"world": WORLD, "terrain": STEPS}})
    spec = config.simulation.terrain
    assert spec == TerrainSpec("steps", seed=3, size=(2.0, 2.0), granularity=0.5, step_height=0.08)
    assert config.to_dict()["simulation"]["terrain"]["seed"] == 3
    text = parse_experiment({"simulation": {"world": WORLD, "terrain": "crater,seed=2"}})
    assert text.simulation.terrain == TerrainSpec("crater", seed=2)
    plain = parse_experiment({"simulation": {"world": WORLD}})
    assert plain.simulation.terrain is None
    assert "terrain" not in plain.to_dict()["simulation"]  # as runs stored before it existed


@pytest.mark.parametrize(
    ("terrain", "message"),
    [
        ({"type": "hills"}, r"simulation\.terrain\.type: unknown 'hills'"),
        ({"type": "crater", "bumps": 1}, r"simulation\.terrain\.bumps: unknown key"),
        ({"type": "crater", "seed": 1.5}, r"simulation\.terrain\.seed: expected an integer"),
        ([1, 2], r"simulation\.terrain: expected a mapping or text"),
    ],
)
def test_bad_terrains_name_the_key(terrain: object, message: str) -> None:
    with pytest.raises(ExperimentError, match=message):
        parse_experiment({"simulation": {"world": WORLD, "terrain": terrain}})


def test_evaluations_run_on_the_terrain() -> None:
    robot = RevolveBot()
    robot.load_file(str(SPIDER))
    settings = replace(
        SimulationSettings(world=WORLD, evaluation_time=1.0),
        terrain=TerrainSpec("steps", seed=3, size=(2.0, 2.0), granularity=0.5, step_height=0.08),
    )
    analysis, world, _ = evaluation_world(robot, settings)
    assert world is not None and world.model.nhfield == 2  # collision and visual
    field = heightfield(settings.terrain)
    box = analysis.bounding_box
    lowest = world.model_pose("robot").position.z + box.min.z
    top = max(
        field.height_at(x, y) for x in (box.min.x, 0, box.max.x) for y in (box.min.y, 0, box.max.y)
    )
    assert lowest == pytest.approx(top + settings.z_start, abs=1e-3)  # clear of every block
    world.close()
    on_steps = evaluate_robot(robot, settings)
    on_plane = evaluate_robot(robot, replace(settings, terrain=None))
    assert on_steps.status == "ok" and on_plane.status == "ok"
    assert on_steps.final_position != on_plane.final_position
