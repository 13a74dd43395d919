"""``revolve simulate --insert model://sun``: a light-only file inserts as a world light."""

from __future__ import annotations

from pathlib import Path

import pytest

from pyrevolve.cli import main

DARK_WORLD = """<sdf version="1.6"><world name="dark">
  <model name="ground"><static>true</static><link name="l"><collision name="c">
    <geometry><plane><normal>0 0 1</normal></plane></geometry></collision></link></model>
</world></sdf>"""


def test_simulate_inserts_the_sun_and_prints_it(
    corpus: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = ["simulate", "default", "--model-path", str(corpus), "--duration", "0.1", "-q"]
    argv += ["--insert", "model://sun", "--insert", "sun@1,2,3"]  # the world has a `sun`
    assert main(argv) == 0
    out, err = capsys.readouterr()
    assert err == ""
    lines = out.splitlines()
    assert lines[:2] == [
        "light sun_2: directional at 0 0 10, direction -0.5 0.1 -0.9, shadows",
        "light sun_3: directional at 1 2 3, direction -0.5 0.1 -0.9, shadows",
    ]
    assert lines[2].split()[:2] == ["model", "x"]  # then the model table, without lights
    assert lines[3].split()[0] == "ground_plane" and lines[4].startswith("simulated 0.100 s")


def test_simulate_a_world_file_with_the_sun_file(
    corpus: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    world = tmp_path / "dark.world"
    world.write_text(DARK_WORLD)
    sun = corpus / "sun" / "model.sdf"
    assert main(["simulate", str(world), "--insert", str(sun), "--duration", "0", "-q"]) == 0
    out = capsys.readouterr().out
    assert out.splitlines()[0] == (
        "light sun: directional at 0 0 10, direction -0.5 0.1 -0.9, shadows"
    )


def test_a_file_with_neither_model_nor_light_exits_2_with_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    empty = tmp_path / "empty.sdf"
    empty.write_text('<sdf version="1.6"></sdf>')
    assert main(["simulate", "default", "--insert", str(empty), "--duration", "0.1"]) == 2
    out, err = capsys.readouterr()
    assert out == ""
    assert err == (
        f"error: {empty}: expected one <model> or one <light>, "
        "found 0 <model> and 0 <light> elements\n"
    )
