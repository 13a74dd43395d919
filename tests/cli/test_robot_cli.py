"""``revolve robot check|simulate|export``, run in-process through ``main``."""

from __future__ import annotations

import re
from pathlib import Path

import mujoco
import pytest

from pyrevolve.cli import main
from pyrevolve.revolve_bot import RevolveBot

REPO = Path(__file__).resolve().parents[2]
SPIDER = REPO / "experiments" / "examples" / "yaml" / "spider.yaml"


def lines_with(prefix: str, text: str) -> list[str]:
    return [line for line in text.splitlines() if line.startswith(prefix)]


def value(prefix: str, text: str) -> str:
    (line,) = lines_with(prefix, text)
    return line[len(prefix) :].strip()


def test_help_lists_the_subcommands(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["robot", "--help"]) == 0
    out = capsys.readouterr().out
    assert all(word in out for word in ("check", "simulate", "export"))
    assert main(["robot"]) == 2
    assert "usage: revolve robot" in capsys.readouterr().err


def test_check_spider(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["robot", "check", str(SPIDER)]) == 0
    out = capsys.readouterr().out
    assert out.startswith("robot 'example_spider' (")
    assert value("modules:", out) == "17 (8 ActiveHinge, 8 FixedBrick, 1 CoreComponent)"
    assert value("hinges:", out) == "8"
    assert value("sensors:", out) == "1 (1 imu)"
    mass = re.fullmatch(r"([\d.]+) kg \(compiled: .*\)", value("total mass:", out))
    assert mass and abs(float(mass.group(1)) - 0.2572) < 1e-6
    assert value("brain:", out).startswith("cpg, 18 weights (8 hinges + 10 coupled pairs)")
    assert lines_with("measures:", out)  # the measures, or "measures: unavailable"
    assert lines_with("bounding box:", out) and lines_with("intersections:", out)
    assert out.splitlines()[-1] == "ok"


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("id: x\nbody: [a: b: c\n", r"bad\.yaml: line 2, column \d+: malformed YAML"),
        (
            "id: x\nbody:\n  id: C\n  type: Core\n  children:\n    1: {id: Foot7, type: Paw}\n",
            r"bad\.yaml: body\.children\.1 \(module 'Foot7'\): unknown module type 'Paw'",
        ),
    ],
)
@pytest.mark.parametrize("command", ["check", "simulate", "export"])
def test_bad_robot_files_exit_2(
    command: str,
    text: str,
    expected: str,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
) -> None:
    robot = tmp_path / "bad.yaml"
    robot.write_text(text)
    argv = ["robot", command, str(robot)] + (["--to", "sdf"] if command == "export" else [])
    assert main(argv) == 2
    out, err = capsys.readouterr()
    assert out == ""
    (line,) = err.splitlines()
    assert line.startswith("error: ") and re.search(expected, line)
    assert not list(tmp_path.glob("bad.yaml.*"))


def test_simulate_spider(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.chdir(REPO)  # worlds/plane.world is the default world here
    assert main(["robot", "simulate", str(SPIDER), "--duration", "5"]) == 0
    out, err = capsys.readouterr()
    assert re.match(r"robot 'example_spider' in worlds/plane\.world: simulated 5\.000 s", out)
    displacement = float(value("fitness displacement:", out))
    speed = float(value("fitness displacement_velocity:", out))
    assert displacement > 0.01  # the CPG makes it walk
    assert speed == pytest.approx(displacement / 4.8, rel=1e-3)  # the window spans 0.2–5 s
    assert value("start xy:", out) == "0.0000 0.0000 m"
    assert value("path length:", out).endswith("(26 samples at 5 Hz)")
    # ground contacts, recorded with the 25 samples of the window (spider: 17 modules)
    per_module, rest = value("contacts:", out).split(" per module (")
    points, reports = (int(rest.split()[i]) for i in (0, 5))
    assert reports == 25 and points >= reports  # always a foot (or more) on the ground
    assert float(per_module) == pytest.approx(points / 17, abs=1e-4)
    assert 0.0 < float(value("final height:", out).split()[0]) < 0.1
    assert value("status:", out) == "stable"
    progress = [line for line in err.splitlines() if "real-time factor" in line]
    assert len(progress) == 10 and progress[-1].startswith("[100%] t=5.000 s")


def test_simulate_fitness_choice_and_default_world(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.chdir(tmp_path)  # no worlds/plane.world: the default ground plane
    argv = ["robot", "simulate", str(SPIDER), "--duration", "1", "-q", "--z", "0.1"]
    assert main([*argv, "--fitness", "stupid", "--fitness", "displacement-velocity"]) == 0
    out, err = capsys.readouterr()
    assert " in default: simulated 1.000 s" in out and err == ""
    assert [line.split(":")[0] for line in lines_with("fitness ", out)] == [
        "fitness stupid",
        "fitness displacement-velocity",
    ]
    assert value("fitness stupid:", out) == "1"
    assert main([*argv, "--fitness", "fastest"]) == 2
    (line,) = capsys.readouterr().err.splitlines()
    assert line.startswith("error: Unknown fitness function 'fastest'")


def test_simulate_unstable_exits_3(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    from pyrevolve.simulation.world import Instability, World

    real_run_for = World.run_for

    def run_for(self: World, seconds: float, *, realtime: bool = False) -> int:
        steps = real_run_for(self, seconds, realtime=realtime)
        self.instabilities.append(Instability(self.time, "physics diverged", ()))
        return steps

    monkeypatch.setattr(World, "run_for", run_for)
    assert main(["robot", "simulate", str(SPIDER), "--duration", "0.5", "-q"]) == 3
    assert value("status:", capsys.readouterr().out) == "UNSTABLE (10 events)"


def test_export_urdf_loads_in_mujoco(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "spider.urdf"
    assert main(["robot", "export", str(SPIDER), "--to", "urdf", "-o", str(out)]) == 0
    assert capsys.readouterr().out == f"wrote {out} (urdf)\n"
    model = mujoco.MjModel.from_xml_path(str(out))
    assert model.njnt == 8 and abs(model.body_mass.sum() - 0.2572) < 1e-9


def test_export_default_names_and_formats(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    robot = tmp_path / "spider.yaml"
    robot.write_text(SPIDER.read_text())
    for fmt in ("sdf", "mjcf", "yaml"):
        assert main(["robot", "export", str(robot), "--to", fmt]) == 0
        assert (tmp_path / f"spider.yaml.{fmt}").is_file()
    capsys.readouterr()
    assert main(["check", str(tmp_path / "spider.yaml.sdf")]) == 0
    assert "total mass 0.2572 kg" in capsys.readouterr().out
    mjcf = mujoco.MjModel.from_xml_path(str(tmp_path / "spider.yaml.mjcf"))
    assert (mjcf.nu, mjcf.njnt) == (8, 9)
    again = RevolveBot()
    again.load_file(tmp_path / "spider.yaml.yaml")
    original = RevolveBot()
    original.load_file(robot)
    assert again == original
    # never over the robot file itself
    assert main(["robot", "export", str(robot), "--to", "yaml", "-o", str(robot)]) == 2
    assert "refusing to overwrite" in capsys.readouterr().err


def test_export_png(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """A PNG of the body and of the brain, or one error line while rendering is missing."""
    body, brain = tmp_path / "body.png", tmp_path / "brain.png"
    argv = [
        "robot",
        "export",
        str(SPIDER),
        "--to",
        "png",
        "-o",
        str(body),
        "--brain-png",
        str(brain),
    ]
    code = main(argv)
    out, err = capsys.readouterr()
    if code == 0:
        assert body.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert brain.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    else:
        assert code == 2 and out == ""
        (line,) = err.splitlines()
        assert line.startswith("error: cannot draw the body picture")
