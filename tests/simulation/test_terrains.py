"""Generated terrains (`pyrevolve.simulation.terrains`): Revolve2 1.2.4's heights bit for bit,
seeded, at rest on as MuJoCo heightfields, and written out as SDF worlds that load back."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from heightfield_support import elevation

from pyrevolve.SDF.math import Vector3
from pyrevolve.SDF.parser import parse_string
from pyrevolve.simulation.terrains import (
    TerrainSpec,
    bowl_heightmap,
    heightfield,
    parse_terrain,
    rugged_heightmap,
    with_terrain,
    write_world,
)
from pyrevolve.simulation.terrains.perlin import pnoise2
from pyrevolve.simulation.world import DEFAULT_WORLD_SDF, World

GOLDEN = Path(__file__).resolve().parents[1] / "data" / "revolve2_golden" / "terrains"
CASES = json.loads((GOLDEN / "cases.json").read_text())["cases"]


@pytest.fixture(scope="module")
def golden() -> dict[str, np.ndarray]:
    with np.load(GOLDEN / "heights.npz") as data:
        return {k: data[k] for k in data.files}


@pytest.fixture(autouse=True)
def _terrain_cache(tmp_path_factory: pytest.TempPathFactory, monkeypatch: pytest.MonkeyPatch):
    monkeypatch.setenv("PYREVOLVE_TERRAIN_CACHE", str(tmp_path_factory.getbasetemp()))


@pytest.mark.parametrize("case", CASES, ids=[c["key"] for c in CASES])
def test_heights_equal_revolve2_bit_for_bit(case: dict, golden: dict[str, np.ndarray]) -> None:
    expected = golden[case["key"]]
    if case["function"] == "crater":
        spec = TerrainSpec(
            "crater",
            size=tuple(case["size"]),
            ruggedness=case["ruggedness"],
            curviness=case["curviness"],
            granularity=case["granularity_multiplier"],
        )
        field = heightfield(spec)
        assert field is not None
        assert field.size == pytest.approx(tuple(case["hm_size"]), abs=0)
        assert field.base_thickness == case["base_thickness"]
        got = field.heights
    elif case["function"] == "rugged_heightmap":
        got = rugged_heightmap(tuple(case["size"]), tuple(case["num_edges"]), case["density"])
    else:
        got = bowl_heightmap(tuple(case["num_edges"]))
    assert got.shape == expected.shape
    assert np.array_equal(got, expected)  # exact: the same float32 arithmetic as noise's C


def test_rugged_and_bowl_are_craters_without_bowl_or_noise(golden) -> None:
    rugged = heightfield(TerrainSpec("rugged", size=(3.0, 2.0), ruggedness=0.3, granularity=0.5))
    assert rugged is not None and np.array_equal(rugged.heights, golden["crater_1"])
    bowl = heightfield(TerrainSpec("bowl", size=(2.0, 2.0), curviness=0.5, granularity=0.2))
    assert bowl is not None and np.array_equal(bowl.heights, bowl_heightmap((40, 40)))


def test_the_seed_changes_the_terrain_and_the_same_seed_repeats_it() -> None:
    x, y = np.meshgrid(np.linspace(0, 30, 40), np.linspace(0, 20, 30))
    assert np.array_equal(pnoise2(x, y, 10, seed=7), pnoise2(x, y, 10, seed=7))
    assert not np.allclose(pnoise2(x, y, 10, seed=7), pnoise2(x, y, 10, seed=8))
    for kind in ("crater", "rugged", "steps"):
        spec = TerrainSpec(kind, size=(1.0, 1.0), granularity=0.5)
        one, again = heightfield(spec), heightfield(spec)
        other = heightfield(TerrainSpec(kind, seed=1, size=(1.0, 1.0), granularity=0.5))
        assert np.array_equal(one.heights, again.heights)
        assert not np.array_equal(one.heights, other.heights), kind
    tilted = heightfield(TerrainSpec("tilted", size=(2.0, 2.0), granularity=0.1, angle=10))
    assert tilted.height_at(0.5, 0.3) == pytest.approx(0.5 * np.tan(np.radians(10)))


def test_parse_terrain_text_and_mappings() -> None:
    spec = parse_terrain("crater,seed=3,size=10x8,ruggedness=0.2")
    assert spec == TerrainSpec("crater", seed=3, size=(10.0, 8.0), ruggedness=0.2)
    assert parse_terrain("{type: steps, seed: 2, step_height: 0.1}") == TerrainSpec(
        "steps", seed=2, step_height=0.1
    )
    assert parse_terrain({"type": "bowl", "size": 4}) == TerrainSpec("bowl", size=(4.0, 4.0))
    assert parse_terrain("none") is None
    for bad, message in [
        ("hills", "terrain.type: unknown 'hills'"),
        ("crater,bumps=2", "terrain.bumps: unknown key"),
        ("crater,seed=x", "terrain.seed: expected an integer"),
        ({"type": "crater", "size": [1, -1]}, "terrain.size: must be positive"),
    ]:
        with pytest.raises(ValueError, match=message):
            parse_terrain(bad)


BALL = """<sdf version="1.6"><model name="ball"><link name="link">
  <inertial><mass>0.1</mass></inertial>
  <collision name="c"><geometry><sphere><radius>0.05</radius></sphere></geometry></collision>
</link></model></sdf>"""


def _default_world() -> object:
    return parse_string(DEFAULT_WORLD_SDF).worlds[0]


def test_a_ball_rests_on_the_terrain_at_the_height_it_says() -> None:
    steps = TerrainSpec("steps", seed=5, size=(2.0, 2.0), granularity=0.5, step_height=0.1)
    bowl = TerrainSpec("bowl", size=(2.0, 2.0), granularity=0.4, curviness=0.3)
    for spec, start in [(steps, (0.25, 0.25)), (steps, (-0.75, 0.25)), (bowl, (0.0, 0.0))]:
        field = heightfield(spec)
        world = World(with_terrain(_default_world(), spec))
        ground = next(n for n in world.model_names())
        assert np.allclose(elevation(world, f"{ground}::link::collision"), field.elevation)
        name = world.insert_model(
            parse_string(BALL).models[0], Vector3(*start, field.height_at(*start) + 0.1)
        )
        world.run_for(1.5)
        p = world.model_pose(name).position
        assert (p.x, p.y) == pytest.approx(start, abs=2e-3)
        assert p.z == pytest.approx(field.height_at(p.x, p.y) + 0.05, abs=2e-3)
        world.close()


def test_sdf_world_round_trip(tmp_path: Path) -> None:
    spec = TerrainSpec("crater", seed=4, size=(2.0, 1.5), granularity=0.3, curviness=0.4)
    field = heightfield(spec)
    path = write_world(spec, tmp_path / "crater.world")
    text = path.read_text()
    assert "<heightmap>" in text and "<uri>crater.png</uri>" in text
    world = World(path)
    got = elevation(world, "terrain::link::collision")
    span = float(np.ptp(field.elevation))
    assert got.shape == field.elevation.shape
    assert np.abs(got - field.elevation).max() <= span / 65535 + 1e-6  # the PNG's 16 bits
    exact = World(with_terrain(_default_world(), spec))
    ground = exact.model_names()[0]
    assert np.abs(elevation(exact, f"{ground}::link::collision") - field.elevation).max() < 1e-6
    world.close()
    exact.close()
