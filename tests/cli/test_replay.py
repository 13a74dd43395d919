"""``revolve replay``: a stored individual simulated again ends where its evaluation ended; it
plays in the browser (``--web``) until ``--seconds`` or Ctrl-C, films to an MP4 (``--video``),
and refuses unknown or rejected individuals with one line."""

from __future__ import annotations

import importlib.util
import os
import shutil
import signal
import subprocess
import sys
import time
import urllib.request
from pathlib import Path
from typing import Any

import pytest

from pyrevolve.cli import main
from pyrevolve.errors import RenderingUnavailable
from pyrevolve.experiment.config import parse_experiment
from pyrevolve.experiment.evaluation import ROBOT_MODEL, evaluate
from pyrevolve.experiment.reader import ExperimentReader
from pyrevolve.experiment.replay import Replay, play, simulation_settings
from pyrevolve.experiment.runner import ExperimentRun
from pyrevolve.experiment.storage import ExperimentStore, StoredIndividual

ROOT = Path(__file__).resolve().parents[2]
EVALUATION = 1.0  # evaluation_time
GRACE = 0.5  # grace_time: the window is 1.5 s


def experiment_data(output: Path) -> dict[str, Any]:
    return {
        "name": "replayed",
        "seed": 3,
        "output": str(output),
        "genotype_config": {
            "min_parts": 4,
            "max_parts": 9,
            "init_n_parts_mu": 6,
            "init_n_parts_sigma": 2,
        },
        "population": {"size": 4, "offspring": 4, "generations": 2},
        "simulation": {
            "world": str(ROOT / "worlds" / "plane.world"),
            "model_path": [str(ROOT / "models")],
            "evaluation_time": EVALUATION,
            "grace_time": GRACE,
        },
        "evaluator": {"type": "serial", "timeout": 60},
    }


@pytest.fixture(scope="module")
def stored(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A finished experiment (2 generations of 4)."""
    output = tmp_path_factory.mktemp("replayed")
    runner = ExperimentRun(
        parse_experiment(experiment_data(output)), report=lambda line: None, progress=False
    )
    try:
        runner.run()
    finally:
        runner.store.close()
    return output


def best_id(output: Path) -> int:
    with ExperimentReader(output) as reader:
        ranked = [i for i in reader.individuals() if i.fitness is not None]
    return max(ranked, key=lambda i: i.fitness or 0.0).id


def rendering_or_skip() -> None:
    from pyrevolve.simulation.render import require_rendering

    try:
        require_rendering()
    except RenderingUnavailable as exc:
        pytest.skip(str(exc))


def revolve(*args: str) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [sys.executable, "-m", "pyrevolve.cli", *args],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def first_line(process: subprocess.Popen[str]) -> str:
    assert process.stdout is not None
    return process.stdout.readline()


# --- where it ends ---------------------------------------------------------------------------


def test_the_replay_ends_where_the_evaluation_ended(stored: Path) -> None:
    with ExperimentReader(stored) as reader:
        individuals = [i for i in reader.individuals() if i.status == "ok"]
        replays = [Replay.load(reader, i.id) for i in individuals]
        settings = simulation_settings(reader.config)
    assert len(replays) >= 4
    assert settings.seed == 3 and settings.evaluation_time == EVALUATION
    for replay in replays:
        assert replay.window == GRACE + EVALUATION
        evaluation = evaluate(replay.individual.phenotype, settings)
        assert evaluation.fitness == replay.individual.fitness  # the settings are the run's
        world = replay.world()
        try:
            names = [g.name for g in world.spec.geoms]
            assert any(name.endswith("_visual") for name in names)  # shown with its visuals
            start = world.model_pose(ROBOT_MODEL).position
            assert abs(start.x) < 1e-9 and abs(start.y) < 1e-9  # placed as evaluations place it
            assert play(world, replay.window, seconds=replay.window, realtime=False) == (
                pytest.approx(replay.window)
            )
            end = world.model_pose(ROBOT_MODEL).position
            assert evaluation.final_position is not None
            assert (end.x, end.y, end.z) == pytest.approx(evaluation.final_position, abs=1e-9)
            moved = abs(end.x - start.x) + abs(end.y - start.y)
            assert moved > 1e-6  # it walked: the comparison is not between two resting robots
        finally:
            world.close()
        # played on, the second window starts over from the start and ends in the same place
        again = replay.world()
        try:
            play(again, replay.window, seconds=2 * replay.window, realtime=False)
            twice = again.model_pose(ROBOT_MODEL).position
            assert (twice.x, twice.y, twice.z) == pytest.approx((end.x, end.y, end.z), abs=1e-9)
        finally:
            again.close()


def test_a_live_replay_shows_every_frame_and_stops_when_the_viewer_closes(stored: Path) -> None:
    with ExperimentReader(stored) as reader:
        replay = Replay.load(reader, best_id(stored))
    world = replay.world()
    shown: list[float] = []

    def frame(w: Any) -> bool:
        shown.append(w.time)
        return len(shown) < 10  # the viewer was closed after 10 frames

    try:
        dt = world.model.opt.timestep
        per_frame = round((1 / 60) / dt) * dt  # whole steps, about 1/60 s
        assert play(world, replay.window, frame=frame, realtime=False) == pytest.approx(
            10 * per_frame
        )
    finally:
        world.close()
    assert shown == pytest.approx([per_frame * k for k in range(1, 11)])


# --- the command -----------------------------------------------------------------------------


def test_video_films_the_evaluation_window(
    stored: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    rendering_or_skip()
    import imageio.v2 as iio2

    video = tmp_path / "best.mp4"
    assert main(["replay", str(stored), str(best_id(stored)), "--video", str(video)]) == 0
    frames = 30 * (GRACE + EVALUATION) + 1  # one at the start, then 30 a second
    assert capsys.readouterr().err == f"video: {video} ({frames:.0f} frames at 30 fps)\n"
    reader = iio2.get_reader(str(video), format="FFMPEG")  # type: ignore[arg-type]
    try:
        first = reader.get_data(0)
        count = sum(1 for _ in reader)
    finally:
        reader.close()
    assert count == frames
    assert first.shape == (480, 640, 3)
    assert first.std() > 1  # not a blank image
    short = tmp_path / "short.mp4"
    assert main(["replay", str(stored), "1", "--video", str(short), "--seconds", "0.2"]) == 0
    assert "(7 frames at 30 fps)" in capsys.readouterr().err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["best.mp4", "short.mp4"]  # no partials


def test_video_without_headless_rendering_is_one_line(
    stored: Path,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    from pyrevolve.simulation import render

    def unavailable() -> None:
        raise RenderingUnavailable("headless rendering is unavailable (test)")

    monkeypatch.setattr(render, "require_rendering", unavailable)
    video = tmp_path / "out.mp4"
    assert main(["replay", str(stored), "1", "--video", str(video)]) == 2
    assert capsys.readouterr() == ("", "error: headless rendering is unavailable (test)\n")
    assert list(tmp_path.iterdir()) == []


def one_error(capsys: pytest.CaptureFixture[str]) -> str:
    out, err = capsys.readouterr()
    assert out == ""
    assert err.count("\n") == 1 and err.startswith("error: ")
    return err.removeprefix("error: ").rstrip("\n")


def test_errors_exit_2_with_one_line(
    stored: Path,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    monkeypatch.delenv("REVOLVE_DATABASE", raising=False)
    assert main(["replay", str(stored), "999"]) == 2
    assert one_error(capsys) == f"{stored}: no individual 999 in experiment 'replayed'"
    assert main(["replay", str(tmp_path / "none"), "1"]) == 2
    database = tmp_path / "none" / "experiment.sqlite"
    assert one_error(capsys) == f"{database}: no experiment database (no such file)"
    assert main(["replay", str(stored), "1", "--web", "--video", "x.mp4"]) == 2
    assert "choose one" in one_error(capsys)
    # no display and no --web: say how to watch it anyway
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert main(["replay", str(stored), "1"]) == 2
    message = one_error(capsys)
    assert "no display" in message and "--web" in message and "--video out.mp4" in message


def test_a_rejected_individual_is_refused(
    stored: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    folder = tmp_path / "rejected"
    folder.mkdir()
    shutil.copy(stored / "experiment.sqlite", folder / "experiment.sqlite")
    with ExperimentReader(folder) as reader:
        name, seed, config = reader.name, reader.seed, reader.config
        phenotype = reader.individual(1)
    assert phenotype is not None
    store = ExperimentStore(
        f"sqlite:///{folder / 'experiment.sqlite'}", name, seed=seed, config=config
    )
    rejected = StoredIndividual(
        500, 1, "", phenotype.phenotype, (1,), None, "rejected", "2 intersecting parts", {}, {}, 0.0
    )
    store.save_individual(rejected)
    store.close()
    assert main(["replay", str(folder), "500", "--video", str(tmp_path / "x.mp4")]) == 2
    assert one_error(capsys) == (
        f"{folder}: individual 500 of experiment 'replayed' was rejected (2 intersecting parts): "
        "it was never simulated, so there is nothing to replay"
    )
    assert not (tmp_path / "x.mp4").exists()


def test_the_database_comes_from_revolve_database(
    stored: Path,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    monkeypatch.setenv("REVOLVE_DATABASE", f"sqlite:///{stored / 'experiment.sqlite'}")
    assert main(["replay", str(tmp_path / "elsewhere"), "999"]) == 2  # read from the variable
    assert (
        one_error(capsys) == f"{tmp_path / 'elsewhere'}: no individual 999 in experiment 'replayed'"
    )
    missing = tmp_path / "missing.sqlite"
    assert main(["replay", str(stored), "1", "--database", f"sqlite:///{missing}"]) == 2
    assert one_error(capsys) == f"{missing}: no experiment database (no such file)"  # flag wins


# --- the web viewer --------------------------------------------------------------------------

needs_studio = pytest.mark.skipif(
    importlib.util.find_spec("mujoco.studio") is None,
    reason="the web viewer needs mujoco.studio (mujoco >= 4.1)",
)


@needs_studio
def test_web_prints_its_url_serves_the_page_and_stops_after_seconds(stored: Path) -> None:
    started = time.monotonic()
    process = revolve("replay", str(stored), str(best_id(stored)), "--web", "--seconds", "2")
    try:
        line = first_line(process)
        assert line.startswith("web viewer: http://127.0.0.1:"), line
        url = line.removeprefix("web viewer: ").strip()
        with urllib.request.urlopen(url, timeout=10) as response:
            assert response.status == 200
            assert b"<html" in response.read().lower()
        out, err = process.communicate(timeout=120)
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()
    assert process.returncode == 0, err
    assert out == ""  # the URL was the only line on stdout
    assert "Traceback" not in err
    assert time.monotonic() - started >= 2  # 2 simulated seconds in real time


@needs_studio
def test_ctrl_c_ends_a_web_replay_with_status_0(stored: Path) -> None:
    process = revolve("replay", str(stored), "1", "--web")
    try:
        assert first_line(process).startswith("web viewer: ")
        time.sleep(0.5)
        assert process.poll() is None  # plays until stopped
        os.kill(process.pid, signal.SIGINT)
        _, err = process.communicate(timeout=60)
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()
    assert process.returncode == 0, err
    assert "Traceback" not in err and "interrupted" not in err
