"""``--terrain`` of ``revolve simulate`` and ``revolve robot simulate``, and ``revolve terrain
export``: a terrain as an SDF world that loads back to the evaluations' heightfield."""

from __future__ import annotations

import sys
from pathlib import Path

import imageio.v3 as iio
import numpy as np
import pytest

from pyrevolve.cli import main

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "simulation"))
from heightfield_support import hfield_of

REPO = Path(__file__).resolve().parents[2]
SPIDER = REPO / "experiments" / "examples" / "yaml" / "spider.yaml"
STEPS = "steps,seed=2,size=2x2,granularity=0.5,step_height=0.05"


@pytest.fixture(autouse=True)
def _terrain_cache(tmp_path_factory: pytest.TempPathFactory, monkeypatch: pytest.MonkeyPatch):
    monkeypatch.setenv("PYREVOLVE_TERRAIN_CACHE", str(tmp_path_factory.getbasetemp()))


def _final(out: str, name: str) -> list[float]:
    (line,) = [line for line in out.splitlines() if line.split()[:1] == [name]]
    return [float(v) for v in line.split()[1:4]]


BALL = """<sdf version="1.6"><model name="ball"><link name="link">
  <inertial><mass>0.1</mass></inertial>
  <collision name="c"><geometry><sphere><radius>0.05</radius></sphere></geometry></collision>
</link></model></sdf>"""


def test_simulate_on_a_terrain(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from pyrevolve.simulation.terrains import heightfield, parse_terrain

    ball = tmp_path / "ball.sdf"
    ball.write_text(BALL)
    args = ["simulate", "default", "--insert", f"{ball}@0.25,0.25,0.3", "--duration", "1", "-q"]
    assert main([*args, "--terrain", STEPS]) == 0
    *_, z = _final(capsys.readouterr().out, "ball")
    ground = heightfield(parse_terrain(STEPS)).height_at(0.25, 0.25)
    assert ground > 0.0 and z == pytest.approx(ground + 0.05, abs=2e-3)
    tilted = "{type: tilted, angle: 4, size: [2, 2], granularity: 0.1}"
    assert main([*args, "--terrain", tilted]) == 0
    assert "ball" in capsys.readouterr().out


def test_robot_simulate_on_a_terrain(capsys: pytest.CaptureFixture[str]) -> None:
    common = ["robot", "simulate", str(SPIDER), "--duration", "0.5", "-q", "--world", "default"]
    assert main([*common, "--terrain", STEPS]) == 0
    on_steps = capsys.readouterr().out
    assert main(common) == 0
    on_plane = capsys.readouterr().out
    assert "fitness displacement:" in on_steps
    assert on_steps.splitlines()[1:] != on_plane.splitlines()[1:]


def test_a_bad_terrain_is_a_usage_error(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["simulate", "default", "--terrain", "hills"]) == 2
    assert "--terrain.type: unknown 'hills'" in capsys.readouterr().err
    assert main(["robot", "simulate", str(SPIDER), "--terrain", "crater,seed=-1"]) == 2
    assert "--terrain.seed: must not be negative" in capsys.readouterr().err


def test_terrain_export_loads_back_to_the_evaluations_heightfield(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from pyrevolve.SDF.parser import parse_string
    from pyrevolve.simulation.terrains import heightfield, parse_terrain, with_terrain
    from pyrevolve.simulation.world import DEFAULT_WORLD_SDF, World

    spec = "crater,seed=3,size=3x2,granularity=0.2,ruggedness=0.1,curviness=0.3"
    heights = heightfield(parse_terrain(spec)).elevation
    out = tmp_path / "crater.world"
    assert main(["terrain", "export", "--terrain", spec, str(out)]) == 0
    written = capsys.readouterr()
    assert written.out == (
        f"wrote {out} and {tmp_path / 'crater.png'}: crater terrain (seed 3, 3 × 2 m), "
        f"60 x 40 points, heights {heights.min():.6g} to {heights.max():.6g} m\n"
    )
    assert written.err == (  # and what Gazebo takes, which this is not
        f"warning: {out}: Gazebo loads only square heightmaps of 2^n+1 points a side, not "
        "60 x 40 (our SDF reader loads any); size=3x3,granularity=0.218333 gives 65 x 65\n"
    )
    hint = "crater,size=3x3,granularity=0.218333"
    assert main(["terrain", "export", "--terrain", hint, str(tmp_path / "gz.world")]) == 0
    square = capsys.readouterr()
    assert "65 x 65 points" in square.out and square.err == ""
    assert iio.imread(tmp_path / "gz.png").shape == (65, 65)
    exported = World(out)  # through our SDF reader, the PNG as Gazebo reads it
    evaluated = World(with_terrain(parse_string(DEFAULT_WORLD_SDF).worlds[0], parse_terrain(spec)))
    try:
        data, size, z = hfield_of(exported, "terrain::link::collision")
        ground = evaluated.model_names()[0]
        exact, exact_size, exact_z = hfield_of(evaluated, f"{ground}::link::collision")
        assert data.shape == exact.shape == (40, 60)  # rows along y, columns along x
        assert np.abs(data - exact).max() <= 0.5 / 65535 + 1e-7  # the PNG's 16 bits
        assert np.abs(data - exact).max() > 0  # ... which it went through
        assert size == pytest.approx(exact_size, abs=1e-12)  # 1.5, 1, span, base
        assert z == pytest.approx(exact_z, abs=1e-12)
    finally:
        exported.close()
        evaluated.close()
    again = tmp_path / "again.world"
    assert main(["terrain", "export", "--terrain", spec, "--name", "hills", str(again)]) == 0
    assert (tmp_path / "again.png").read_bytes() == (tmp_path / "crater.png").read_bytes()
    assert "<world name='hills'>" in again.read_text().replace('"', "'")


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--terrain", "flat", "out.world"], "--terrain: a flat ground needs no heightmap"),
        (["--terrain", "crater", "out.png"], "out.png: name the world .world or .sdf"),
        (["--terrain", "crater", "nowhere/out.world"], "nowhere: no such folder for the output"),
        (["--terrain", "steps,height=2", "out.world"], "--terrain.height: unknown key"),
        (["out.world"], "the following arguments are required: --terrain"),
    ],
)
def test_terrain_export_refuses_with_one_line(
    args: list[str],
    message: str,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    monkeypatch.chdir(tmp_path)
    assert main(["terrain", "export", *args]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
    assert list(tmp_path.iterdir()) == []
