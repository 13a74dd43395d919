"""``--terrain`` of ``revolve simulate`` and ``revolve robot simulate``."""

from __future__ import annotations

from pathlib import Path

import pytest

from pyrevolve.cli import main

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
