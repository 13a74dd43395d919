"""An experiment's terrain where its results are looked at: the report's trajectory plot draws
it under the best robots' paths (in the paths' x–y coordinates), a replay's world holds the
heightfield the evaluations used, ``revolve replay --trajectory`` writes the evaluated path,
and the dashboard serves the terrain and an individual's path over it."""

from __future__ import annotations

import sqlite3
import sys
from pathlib import Path
from typing import Any

import imageio.v3 as iio
import numpy as np
import pytest
from matplotlib.colors import rgb_to_hsv

from pyrevolve.cli import main
from pyrevolve.dashboard.data import DashboardData
from pyrevolve.experiment.config import parse_experiment
from pyrevolve.experiment.evaluation import ROBOT_MODEL, evaluate
from pyrevolve.experiment.plots import trajectory_figure
from pyrevolve.experiment.reader import ExperimentReader
from pyrevolve.experiment.replay import Replay, simulation_settings
from pyrevolve.experiment.report import write_report
from pyrevolve.experiment.runner import ExperimentRun
from pyrevolve.simulation.terrains import TerrainSpec, heightfield

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "simulation"))
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "dashboard"))
from heightfield_support import elevation
from test_dashboard_server import Dashboard

ROOT = Path(__file__).resolve().parents[2]
STEPS = {"type": "steps", "seed": 4, "size": [2, 2], "granularity": 0.25, "step_height": 0.06}


@pytest.fixture(scope="module", autouse=True)
def _terrain_cache(tmp_path_factory: pytest.TempPathFactory) -> Any:
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("PYREVOLVE_TERRAIN_CACHE", str(tmp_path_factory.getbasetemp()))
        yield


def experiment(output: Path) -> dict[str, Any]:
    return {
        "name": "on_steps",
        "seed": 2,
        "output": str(output),
        "genotype_config": {"min_parts": 4, "max_parts": 7, "init_n_parts_mu": 5},
        "population": {"size": 3, "offspring": 3, "generations": 1},
        "simulation": {
            "world": str(ROOT / "worlds" / "plane.world"),
            "model_path": [str(ROOT / "models")],
            "evaluation_time": 0.8,
            "grace_time": 0.2,
            "terrain": STEPS,
        },
        "evaluator": {"type": "serial", "timeout": 60},
    }


@pytest.fixture(scope="module")
def on_steps(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A finished experiment evaluated on a small steps terrain."""
    output = tmp_path_factory.mktemp("terrain") / "run"
    ExperimentRun(parse_experiment(experiment(output)), report=lambda _: None, progress=False).run()
    return output


def flat_copy(source: Path, folder: Path, **simulation: Any) -> Path:
    """The experiment stored in ``source`` with the terrain taken out of its configuration
    (its robots replayed on the world's plane), and the ``simulation`` keys given changed."""
    import json

    folder.mkdir()
    with (
        sqlite3.connect(source / "experiment.sqlite") as db,
        sqlite3.connect(folder / "experiment.sqlite") as copy,
    ):
        db.backup(copy)
    with sqlite3.connect(folder / "experiment.sqlite") as db:
        (config,) = db.execute("select config from experiment").fetchone()
        data = json.loads(config)
        del data["simulation"]["terrain"]
        data["simulation"].update(simulation)
        db.execute("update experiment set config = ?", (json.dumps(data),))
    return folder


def ok_ids(output: Path) -> list[int]:
    with ExperimentReader(output) as reader:
        return [i.id for i in reader.individuals() if i.status == "ok"]


# --- the replay ------------------------------------------------------------------------------


def test_the_replay_world_holds_the_evaluations_heightfield(on_steps: Path) -> None:
    spec = TerrainSpec(**{**STEPS, "size": (2.0, 2.0)})
    with ExperimentReader(on_steps) as reader:
        replay = Replay.load(reader, ok_ids(on_steps)[0])
    assert replay.settings.terrain == spec  # regenerated from the stored spec
    world = replay.world()
    try:
        assert world.model.nhfield == 2  # the terrain's collision and visual
        ground = next(n for n in world.model_names() if n != ROBOT_MODEL)
        got = elevation(world, f"{ground}::link::collision")
        assert np.abs(got - heightfield(spec).elevation).max() < 1e-6
        assert np.abs(elevation(world, f"{ground}::link::visual") - got).max() < 1e-12
    finally:
        world.close()


def test_replay_trajectory_writes_the_evaluated_path(
    on_steps: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    individual = ok_ids(on_steps)[-1]
    out = tmp_path / "path.csv"
    assert main(["replay", str(on_steps), str(individual), "--trajectory", str(out)]) == 0
    assert capsys.readouterr().err == f"trajectory: {out} (6 samples)\n"  # 0, 0.2 ... 1.0 s
    lines = out.read_text().splitlines()
    assert lines[0] == "time,x,y,z"
    rows = np.loadtxt(out, delimiter=",", skiprows=1)
    assert rows[:, 0] == pytest.approx([0.0, 0.2, 0.4, 0.6, 0.8, 1.0])  # at 5 Hz, to the end
    assert rows[0, 1:3] == pytest.approx([0.0, 0.0], abs=1e-12)  # placed at the origin
    with ExperimentReader(on_steps) as reader:
        stored = reader.individual(individual)
        settings = simulation_settings(reader.config)
    assert stored is not None
    evaluation = evaluate(stored.phenotype, settings)
    assert tuple(rows[-1, 1:]) == pytest.approx(evaluation.final_position, abs=1e-12)
    assert main(["replay", str(on_steps), "1", "--trajectory", str(out), "--web"]) == 2
    assert "--web and --trajectory: choose one" in capsys.readouterr().err


# --- the plots -------------------------------------------------------------------------------


def pixel(figure: Any, x: float, y: float) -> np.ndarray:
    """The drawn figure's RGB at data point (x, y) of its first axes."""
    canvas = figure.canvas
    canvas.draw()
    image = np.asarray(canvas.buffer_rgba())[..., :3].astype(float) / 255
    px, py = figure.axes[0].transData.transform((x, y))
    return image[image.shape[0] - round(float(py)), round(float(px))]


def test_the_terrain_is_drawn_in_the_paths_coordinates() -> None:
    rising = TerrainSpec("tilted", size=(3.0, 3.0), granularity=0.2, angle=10.0, direction=90.0)
    field = heightfield(rising)  # rising towards +y: the same height along each x line
    path = np.array([[0.0, -0.3, -0.3, 0.0], [1.0, 0.3, 0.3, 0.0]])
    figure = trajectory_figure("a path", [("robot", path)], field)

    def value(x: float, y: float) -> float:  # brightness: gist_earth gets lighter upwards
        return float(rgb_to_hsv(pixel(figure, x, y))[2])

    low, high = value(0.13, -0.45), value(0.13, 0.45)  # off the grid lines and the legend
    assert high > low + 0.1  # higher ground, lighter: the image is not flipped or transposed
    assert value(-0.37, -0.45) == pytest.approx(low, abs=0.01)
    assert value(-0.37, 0.45) == pytest.approx(high, abs=0.01)
    bar = figure.axes[1]  # the colour bar spans the heights drawn
    lowest, highest = bar.get_ylim()
    assert lowest == pytest.approx(field.height_at(0, -0.5), abs=0.02)
    assert highest == pytest.approx(field.height_at(0, 0.5), abs=0.02)
    flat = trajectory_figure("a path", [("robot", path)], None)
    assert len(flat.axes) == 1 and np.allclose(pixel(flat, 0.13, -0.45), 1.0)  # white
    away = trajectory_figure("far", [("robot", path + np.array([0, 10, 0, 0]))], field)
    assert len(away.axes) == 1  # off the terrain: nothing under the path


def test_the_report_draws_the_terrain_under_the_best_paths(on_steps: Path, tmp_path: Path) -> None:
    files = write_report(on_steps, video=False)
    flat = flat_copy(on_steps, tmp_path / "flat")
    flat_files = write_report(flat, video=False)
    on_terrain = iio.imread(files["trajectories"])[..., :3].astype(int)
    on_plane = iio.imread(flat_files["trajectories"])[..., :3].astype(int)
    assert on_terrain.shape == on_plane.shape
    white = (on_plane == 255).all(axis=2)
    changed = (np.abs(on_terrain - on_plane).sum(axis=2) > 30) & white
    # the plot's area, white on the plane, is the terrain's colours: most of the picture
    assert changed.mean() > 0.4, changed.mean()
    assert white.mean() > 0.8  # the flat one is white there
    assert not (on_steps / "report" / "trajectories_unavailable.txt").exists()
    elsewhere = flat_copy(on_steps, tmp_path / "elsewhere", world="worlds/gone.world")
    files = write_report(elsewhere, video=False)  # the rest of the report is still written
    assert "trajectories" not in files and "fitness" in files
    note = (elsewhere / "report" / "trajectories_unavailable.txt").read_text()
    assert note.startswith("the experiment's world file worlds/gone.world is not here")


# --- the dashboard ---------------------------------------------------------------------------


def test_the_dashboard_serves_the_terrain_and_paths_over_it(on_steps: Path, tmp_path: Path) -> None:
    spec = TerrainSpec(**{**STEPS, "size": (2.0, 2.0)})
    field = heightfield(spec)
    served = Dashboard(on_steps)
    try:
        terrain = served.json("/api/terrain")
        individual = ok_ids(on_steps)[0]
        status, svg = served.get(f"/plot/trajectory/{individual}.svg")
        missing, _ = served.get("/plot/trajectory/999.svg")
    finally:
        code, err = served.stop()
    assert code == 0 and "Traceback" not in err, err
    assert terrain["terrain"] == _as_json(spec)
    assert terrain["label"] == "steps terrain (seed 4, 2 × 2 m)"
    xs, ys, heights = (np.array(terrain[k]) for k in ("x", "y", "heights"))
    assert heights.shape == (xs.size, ys.size) == field.elevation.shape  # 50 x 50: all of it
    assert xs[0] == -1.0 and xs[-1] == 1.0 and ys[0] == -1.0 and ys[-1] == 1.0
    assert np.allclose(heights, field.elevation, atol=1e-6)
    assert terrain["high"] == pytest.approx(field.elevation.max())
    assert status == 200 and svg.startswith(b"<?xml") and b"<image" in svg  # the terrain
    assert b"ground height (m)" in svg and f"#{individual}".encode() in svg
    assert missing == 404
    flat = flat_copy(on_steps, tmp_path / "flat")
    with ExperimentReader(flat) as reader:
        plain = DashboardData(reader, tmp_path).terrain()
    assert plain == {"terrain": None, "label": "the ground of plane.world", "world": _world()}


def _as_json(spec: TerrainSpec) -> dict[str, Any]:
    from dataclasses import asdict

    return {k: list(v) if isinstance(v, tuple) else v for k, v in asdict(spec).items()}


def _world() -> str:
    return str(ROOT / "worlds" / "plane.world")
