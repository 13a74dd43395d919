"""The ``revolve`` command line, run in-process through ``main`` (plus one real subprocess)."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
import warnings
from pathlib import Path

import pytest

from pyrevolve import __version__
from pyrevolve.cli import main
from pyrevolve.cli._common import Insert, parse_insert
from pyrevolve.errors import RenderingUnavailable

UNSTABLE_WORLD = """<sdf version="1.6">
  <world name="boom">
    <gravity>0 0 -1e30</gravity>
    <model name="ground"><static>true</static><link name="l"><collision name="c">
      <geometry><plane><normal>0 0 1</normal></plane></geometry></collision></link></model>
    <model name="ball"><pose>0 0 0.5 0 0 0</pose>
      <link name="l">
        <inertial><mass>1</mass><inertia><ixx>1e-6</ixx><iyy>1e-6</iyy><izz>1e-6</izz></inertia>
        </inertial>
        <collision name="c"><geometry><sphere><radius>0.1</radius></sphere></geometry></collision>
      </link></model>
  </world>
</sdf>"""


def table(stdout: str) -> dict[str, list[str]]:
    """The simulate summary table: model name -> its other columns."""
    lines = stdout.splitlines()
    start = next(i for i, line in enumerate(lines) if line.split()[:2] == ["model", "x"])
    rows = {}
    for line in lines[start + 1 :]:
        if line.startswith("simulated "):
            break
        name, *cells = line.split(maxsplit=8)
        rows[name] = cells
    return rows


def rendering_or_skip() -> None:
    from pyrevolve.simulation.render import require_rendering

    try:
        require_rendering()
    except RenderingUnavailable as exc:
        pytest.skip(str(exc))


# --- top level -------------------------------------------------------------------------------


def test_version_and_help(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--version"]) == 0
    assert capsys.readouterr().out.strip() == f"revolve {__version__}"
    assert main(["--help"]) == 0
    out = capsys.readouterr().out
    assert all(command in out for command in ("simulate", "check", "view"))
    assert main(["simulate", "--help"]) == 0
    out = capsys.readouterr().out
    assert "exit status" in out and "3  the simulation ran but went unstable" in out


@pytest.mark.parametrize(
    "argv",
    [
        [],
        ["simulate"],
        ["simulate", "default", "--duration", "-1"],
        ["simulate", "default", "--fps", "0"],
        ["simulate", "default", "--insert", "cube@1,2"],
        ["frobnicate"],
    ],
)
def test_usage_errors_exit_2(argv: list[str], capsys: pytest.CaptureFixture[str]) -> None:
    assert main(argv) == 2
    assert "usage: revolve" in capsys.readouterr().err


def test_warning_hook_only_inside_main(corpus: Path, capsys: pytest.CaptureFixture[str]) -> None:
    before = warnings.showwarning
    assert main(["check", str(corpus / "wood_cube_10cm")]) == 0
    assert warnings.showwarning is before


def test_parse_insert() -> None:
    assert parse_insert("model://box") == Insert("model://box")
    assert parse_insert("a/b.sdf@1,2,3") == Insert("a/b.sdf", (1.0, 2.0, 3.0))
    assert parse_insert("b@1,2,3,0,0,1.5").pose == (1.0, 2.0, 3.0, 0.0, 0.0, 1.5)
    assert parse_insert("dir@home/model.sdf") == Insert("dir@home/model.sdf")  # not a pose


# --- simulate --------------------------------------------------------------------------------


def test_simulate_cube_on_default_ground(corpus: Path, capsys: pytest.CaptureFixture[str]) -> None:
    cube = corpus / "wood_cube_10cm" / "model.sdf"
    assert main(["simulate", "default", "--insert", str(cube), "--duration", "1"]) == 0
    out, err = capsys.readouterr()
    rows = table(out)
    assert list(rows) == ["ground_plane", "wood_cube_10cm"]
    x, y, z, roll, pitch, yaw, mass, status = rows["wood_cube_10cm"]
    # The model frame is at the cube's bottom face (its link sits 0.05 m above it): at rest
    # on the ground the model frame is at z = 0 and the cube's centre at 0.05.
    assert abs(float(z)) < 2e-3 and float(x) == 0 and float(y) == 0
    assert (roll, pitch, yaw) == ("0.000", "0.000", "0.000")
    assert mass == "0.517" and status == "stable"
    assert re.search(
        r"^simulated 1\.000 s in [\d.]+ s wall time \(real-time factor \S+\)$", out, re.M
    )
    progress = [line for line in err.splitlines() if "real-time factor" in line]
    assert len(progress) == 10 and progress[-1].startswith("[100%] t=1.000 s")


def test_simulate_insert_pose_names_and_model_path(
    corpus: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = [
        "simulate",
        "default",
        "--model-path",
        str(corpus),
        "--duration",
        "1",
        "-q",
        "--insert",
        "model://wood_cube_10cm@1,2,0.5",
        "--insert",
        "wood_cube_10cm@-1,0,0.05,0,0,1.5",
    ]  # a bare name, found on the path
    assert main(argv) == 0
    out, err = capsys.readouterr()
    assert err == ""
    rows = table(out)
    assert rows["wood_cube_10cm"][:2] == ["1.000", "2.000"]
    assert abs(float(rows["wood_cube_10cm"][2])) < 2e-3  # fell 0.5 m and landed
    x, y, _, _, _, yaw, _, _ = rows["wood_cube_10cm_2"]
    assert (x, y, yaw) == ("-1.000", "0.000", "1.500")


def test_simulate_world_file(corpus: Path, capsys: pytest.CaptureFixture[str]) -> None:
    world = corpus / "worlds" / "simple_arm.world"
    argv = [
        "simulate",
        str(world),
        "--model-path",
        str(corpus),
        "--duration",
        "0.5",
        "--timestep",
        "0.002",
        "-q",
    ]
    assert main(argv) == 0
    out, err = capsys.readouterr()
    rows = table(out)
    assert rows["simple_arm"][6:] == ["103.500", "stable"]
    warning_lines = err.splitlines()
    assert warning_lines and all(line.startswith("warning: ") for line in warning_lines)
    assert "inertia violates the triangle inequality" in err


def test_simulate_unstable_exits_3(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    world = tmp_path / "boom.world"
    world.write_text(UNSTABLE_WORLD)
    monkeypatch.chdir(tmp_path)
    assert main(["simulate", str(world), "--duration", "0.05", "-q"]) == 3
    out, err = capsys.readouterr()
    rows = table(out)
    assert rows["ground"][-1] == "stable"
    assert re.fullmatch(r"UNSTABLE \(\d+ events?\)", rows["ball"][-1])
    lines = err.splitlines()
    assert lines and all(re.match(r"warning: t=[\d.]+ s: physics diverged", x) for x in lines)
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists()


def test_simulate_ctrl_c_prints_summary_so_far(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    from pyrevolve.simulation.world import World

    real_run_for = World.run_for
    calls: list[float] = []

    def run_for(self: World, seconds: float, *, realtime: bool = False) -> int:
        calls.append(seconds)
        if len(calls) == 4:
            raise KeyboardInterrupt
        return real_run_for(self, seconds, realtime=realtime)

    monkeypatch.setattr(World, "run_for", run_for)
    assert main(["simulate", "default", "--duration", "1", "-q"]) == 130
    out, err = capsys.readouterr()
    assert "ground_plane" in out and "simulated 0.300 s" in out
    assert err == "interrupted\n"


def test_model_path_that_is_not_a_folder_warns(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    missing = tmp_path / "nowhere"
    assert main(["simulate", "default", "--duration", "0", "--model-path", str(missing)]) == 0
    assert capsys.readouterr().err == f"warning: --model-path {missing} is not a folder\n"


def test_simulate_video(corpus: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    rendering_or_skip()
    import imageio.v2 as iio2
    import numpy as np

    video = tmp_path / "out.mp4"
    argv = [
        "simulate",
        "default",
        "--insert",
        str(corpus / "wood_cube_10cm@0,0,0.3"),
        "--duration",
        "0.5",
        "--fps",
        "20",
        "--video",
        str(video),
        "-q",
    ]
    assert main(argv) == 0
    assert "video: " in capsys.readouterr().err
    reader = iio2.get_reader(str(video), format="FFMPEG")  # type: ignore[arg-type]
    try:
        frames = np.stack([frame for frame in reader])
    finally:
        reader.close()
    assert frames.shape[1:] == (480, 640, 3)
    assert 10 <= len(frames) <= 12  # 20 fps x 0.5 s, plus the first frame
    assert frames.std() > 1  # not a blank image


def test_simulate_video_without_rendering(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    from pyrevolve.simulation import render

    def unavailable() -> None:
        raise RenderingUnavailable("headless rendering is unavailable (test)")

    monkeypatch.setattr(render, "require_rendering", unavailable)
    video = tmp_path / "out.mp4"
    assert main(["simulate", "default", "--video", str(video), "--duration", "1"]) == 2
    out, err = capsys.readouterr()
    assert out == ""  # nothing simulated
    assert err == "error: headless rendering is unavailable (test)\n"
    assert not video.exists()


@pytest.mark.parametrize("command", ["simulate", "check"])
def test_missing_file_exits_2(
    command: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main([command, str(tmp_path / "nope.world")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "nope.world" in err and err.count("\n") == 1


def test_unknown_model_uri_lists_search_path(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = ["simulate", "default", "--insert", "model://nope", "--model-path", str(tmp_path)]
    assert main(argv) == 2
    out, err = capsys.readouterr()
    assert out == ""
    assert err.startswith("error: model://nope not found") and str(tmp_path) in err
    assert err.count("\n") == 1


# --- check -----------------------------------------------------------------------------------


def test_check_world(corpus: Path, capsys: pytest.CaptureFixture[str]) -> None:
    world = corpus / "worlds" / "simple_arm.world"
    assert main(["check", str(world), "--model-path", str(corpus)]) == 0
    out = capsys.readouterr().out
    lines = out.splitlines()
    assert lines[0].endswith("simple_arm.world: SDF 1.4")
    assert "world 'default': timestep 0.001 s, real-time factor 1, gravity 0 0 -9.8 m/s²" in out
    assert "  light 'sun': directional" in out
    assert "  model 'ground_plane' (static)" in out
    assert "    joint 'arm_shoulder_pan_joint': revolute, arm_base -> arm_shoulder_pan" in out
    assert "    joint 'arm_wrist_lift_joint': prismatic, arm_elbow_pan -> arm_wrist_lift" in out
    assert "    link 'arm_base': mass 101 kg, 2 collisions, 2 visuals" in out
    assert "    total mass 103.5 kg" in out
    assert "  compiled: 2 models" in out
    # warnings come after the summary, one line each
    assert lines[-2].startswith("warning: model 'simple_arm' link 'arm_base': inertia")
    assert lines[-1] == "ok (1 warning)"


def test_check_model_folder_with_nested_models(
    corpus: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # model://simple_arm is found without --model-path: the folder's parent is searched
    assert main(["check", str(corpus / "simple_arm_gripper")]) == 0
    out = capsys.readouterr().out
    assert "model 'simple_arm_gripper': pose 0 0 0 0 0 0\n" in out
    assert "  model 'simple_gripper': pose 1.8 0 1 0 0 0, from model://simple_gripper" in out
    assert "    joint 'palm_riser': prismatic, riser -> palm" in out
    assert (
        "  joint 'arm_gripper_joint': revolute, simple_arm::arm_wrist_roll -> "
        "simple_gripper::riser" in out
    )
    assert "    total mass 11.3 kg" in out and "\n  total mass 114.8 kg" in out
    assert "compiled into the default world:" in out


def test_check_malformed_xml(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.sdf"
    bad.write_text('<sdf version="1.6">\n<model name="a">\n  <link name="l">\n</model></sdf>\n')
    assert main(["check", str(bad)]) == 2
    out, err = capsys.readouterr()
    assert out == ""
    assert re.fullmatch(rf"error: {re.escape(str(bad))}:4:\d+: malformed XML: .*\n", err)


def test_check_lists_every_frame_problem(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """As libsdformat: the whole frame graph of every model is resolved; one error line per
    problem, each naming the file, line and element; exit 2; nothing on stdout."""
    bad = tmp_path / "bad.sdf"
    bad.write_text("""<sdf version="1.8">
<model name="m" canonical_link="ghost">
  <link name="a"><collision name="c"/><collision name="c"/></link>
  <frame name="f" attached_to="nothing"/>
  <frame name="g"><pose relative_to="h"/></frame><frame name="h"><pose relative_to="g"/></frame>
  <joint name="j" type="fixed"><parent>a</parent><child>a</child></joint>
  <link name="world"/>
</model></sdf>
""")
    assert main(["check", str(bad)]) == 2
    out, err = capsys.readouterr()
    assert out == ""
    lines = err.splitlines()
    where = re.escape(str(bad))
    expected = [
        rf"{where}:3: /sdf/model\[m\]/link\[a\]/collision\[c\]: collision name 'c' is not unique",
        rf"{where}:7: /sdf/model\[m\]/link\[world\]: link name 'world' is reserved",
        rf"{where}:2: /sdf/model\[m\]: canonical_link 'ghost' names no link",
        rf"{where}:4: /sdf/model\[m\]/frame\[f\]: frame 'f' is attached to unknown frame 'nothing'",
        rf"{where}:5: /sdf/model\[m\]/frame\[[gh]\]: relative_to cycle: ",
        rf"{where}:6: /sdf/model\[m\]/joint\[j\]: parent and child are both 'a'",
    ]
    assert len(lines) == len(expected), lines
    for pattern in expected:
        assert sum(bool(re.match("error: " + pattern, line)) for line in lines) == 1, (
            pattern,
            lines,
        )


def test_check_poses(corpus: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["check", "--poses", str(corpus / "simple_arm_gripper")]) == 0
    out = capsys.readouterr().out
    assert "pose model /simple_arm_gripper: 0 0 0 0 0 0\n" in out
    assert "pose model /simple_arm_gripper::simple_gripper: 1.8 0 1 0 0 0\n" in out
    # the joint sits at its child link, simple_gripper::riser (-0.15 0 0.5 in the gripper)
    assert "pose joint /simple_arm_gripper::arm_gripper_joint: 1.65 0 1.5 0 0 0\n" in out


def test_check_catches_compile_errors(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    model = tmp_path / "model.sdf"
    model.write_text("""<sdf version="1.6"><model name="m"><link name="l">
      <collision name="c"><geometry><mesh><uri>missing.stl</uri></mesh></geometry></collision>
    </link></model></sdf>""")
    assert main(["check", str(model)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "missing.stl" in err and "Traceback" not in err


# --- view ------------------------------------------------------------------------------------


def test_view_without_display(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    from pyrevolve.simulation import viewer

    monkeypatch.setattr(viewer, "display_available", lambda: False)
    assert main(["view", "default", "--insert", "model://cube@0,0,1"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("error: no display")
    assert "use 'revolve view default --insert model://cube@0,0,1 --web'" in err
    assert "'revolve simulate default --insert model://cube@0,0,1 --video out.mp4'" in err


def test_view_loop_syncs_until_closed(
    corpus: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    from pyrevolve.simulation import viewer

    synced: list[float] = []

    class FakeViewer:
        def __init__(self, model: object, data: object) -> None:
            self.closed = False

        def sync(self, model: object, data: object) -> None:
            synced.append(float(data.time))  # type: ignore[attr-defined]

        def is_running(self) -> bool:
            return len(synced) < 3

        def close(self) -> None:
            synced.append(-1.0)

    monkeypatch.setattr(viewer, "display_available", lambda: True)
    monkeypatch.setattr(viewer, "LiveViewer", FakeViewer)
    cube = corpus / "wood_cube_10cm"
    assert main(["view", "default", "--insert", str(cube)]) == 0
    assert synced[-1] == -1.0 and len(synced) == 4
    assert synced[0] == pytest.approx(1 / 60, abs=1e-3) and synced[2] > synced[1] > synced[0]


# --- the installed console script --------------------------------------------------------------


def test_console_script_exit_codes(corpus: Path, tmp_path: Path) -> None:
    exe = shutil.which("revolve") or str(Path(sys.executable).with_name("revolve"))
    assert Path(exe).exists(), "the revolve console script is not installed"
    world = tmp_path / "boom.world"
    world.write_text(UNSTABLE_WORLD)
    cube = str(corpus / "wood_cube_10cm")
    cases = [
        (["simulate", "default", "--insert", cube, "--duration", "0.2", "-q"], 0),
        (["simulate", str(world), "--duration", "0.01", "-q"], 3),
        (["check", str(tmp_path / "missing.sdf")], 2),
    ]
    for argv, expected in cases:
        done = subprocess.run(
            [exe, *argv], capture_output=True, text=True, timeout=60, cwd=tmp_path
        )
        assert done.returncode == expected, (argv, done.stdout, done.stderr)
        assert "Traceback" not in done.stderr
        if expected == 0:
            assert re.search(r"^wood_cube_10cm .* stable$", done.stdout, re.M)
        if expected == 2:
            assert done.stderr.startswith("error: ") and done.stdout == ""
