"""``revolve robot simulate --scene``: companions and objects around the robot."""

from __future__ import annotations

from pathlib import Path

import pytest

from pyrevolve.cli import main

REPO = Path(__file__).resolve().parents[2]
SPIDER = REPO / "experiments" / "examples" / "yaml" / "spider.yaml"


def test_robot_simulate_with_a_scene(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    scene = tmp_path / "scene.yaml"
    scene.write_text(
        f"companions: {{from: [{SPIDER}], placement: [[1.5, 0]]}}\n"
        "objects: [{model: ball, pose: [0, 1, 0.5], radius: 0.05}]\n"
    )
    args = ["robot", "simulate", str(SPIDER), "--duration", "1", "-q", "--world", "default"]
    assert main([*args, "--scene", str(scene)]) == 0
    out = capsys.readouterr().out
    (twin,) = [line for line in out.splitlines() if line.startswith("companion_1 ")]
    assert f"companion_1 ({SPIDER}, robot 'example_spider'): fitness displacement " in twin
    (ball,) = [line for line in out.splitlines() if line.startswith("ball: ")]
    end = [float(v) for v in ball.split("end ")[1].split()[:3]]
    assert end == pytest.approx([0.0, 1.0, 0.05], abs=1e-3)  # dropped, at rest on the plane


def test_a_bad_scene_is_a_one_line_usage_error(capsys: pytest.CaptureFixture[str]) -> None:
    args = ["robot", "simulate", str(SPIDER), "--scene"]
    assert main([*args, "{companions: {from: population}}"]) == 2
    assert "--scene.companions.from: 'population' needs an experiment" in capsys.readouterr().err
    assert main([*args, "{objects: [{model: ball}]}"]) == 2
    assert "--scene.objects[0].pose: required" in capsys.readouterr().err
    assert main([*args, "{objects: [{model: 'model://none', pose: [0, 0, 1]}]}"]) == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert line.startswith("error: --scene.objects[0].model: model://none not found")
