"""``simulation: {scene: ...}`` in experiment files: what it reads, how it is stored and read
back, and one-line errors naming the key for bad input."""

from __future__ import annotations

from pathlib import Path

import pytest

from pyrevolve.experiment.config import ExperimentError, parse_experiment
from pyrevolve.experiment.replay import simulation_settings
from pyrevolve.scenes import Companions, SceneObject, SceneSpec

ROOT = Path(__file__).resolve().parents[2]
WORLD = str(ROOT / "worlds" / "plane.world")
SPIDER = str(ROOT / "experiments" / "examples" / "yaml" / "spider.yaml")
GECKO = str(ROOT / "experiments" / "examples" / "yaml" / "gecko.yaml")


def config(scene: object, **extra: object):
    return parse_experiment(
        {"simulation": {"world": WORLD, "model_path": [str(ROOT / "models")], "scene": scene}}
        | extra
    )


def test_a_scene_is_read_stored_and_read_back_as_it_was() -> None:
    scene = {
        "companions": {"from": [SPIDER, GECKO], "placement": [[1, 0], [0, 1, 0.1]]},
        "objects": [
            {"model": "ball", "pose": [0.5, 0, 0.2], "radius": 0.05},
            {"model": "model://wood_cube_10cm", "pose": [-1, 0, 0.05, 0, 0, 0.3], "static": True},
            {"model": "ball", "pose": [2, 2, 1]},
        ],
    }
    parsed = config(scene)
    assert parsed.simulation.scene == SceneSpec(
        Companions((SPIDER, GECKO), 2, ((1.0, 0.0), (0.0, 1.0, 0.1))),
        (
            SceneObject("ball", (0.5, 0.0, 0.2, 0.0, 0.0, 0.0), "ball", 0.05, 0.1),
            SceneObject(
                "model://wood_cube_10cm", (-1.0, 0.0, 0.05, 0.0, 0.0, 0.3), "wood_cube_10cm",
                static=True,
            ),
            SceneObject("ball", (2.0, 2.0, 1.0, 0.0, 0.0, 0.0), "ball_2", 0.1, 0.1),
        ),
    )  # fmt: skip
    stored = parsed.to_dict()  # what the database keeps and a replay reads back
    assert stored["simulation"]["scene"]["companions"]["from"] == [SPIDER, GECKO]
    assert simulation_settings(stored) == parsed.simulation
    drawn = config({"companions": {"from": "population", "count": 3}})
    assert drawn.simulation.scene.companions == Companions("population", 3)
    assert simulation_settings(drawn.to_dict()) == drawn.simulation
    assert "scene" not in config(None).to_dict()["simulation"]  # as runs stored before it


@pytest.mark.parametrize(
    ("scene", "message"),
    [
        ([1], r"simulation\.scene: expected a mapping, got list$"),
        ({"robots": 2}, r"simulation\.scene\.robots: unknown key \(known: companions, objects\)"),
        ({}, r"simulation\.scene: holds neither companions nor objects"),
        ({"companions": {"count": 2}}, r"simulation\.scene\.companions\.from: required"),
        (
            {"companions": {"from": "population", "count": 0}},
            r"simulation\.scene\.companions\.count: expected a whole number of at least 1, got 0",
        ),
        (
            {"companions": {"from": [SPIDER], "count": 2}},
            r"simulation\.scene\.companions\.count: only with from: population",
        ),
        (
            {"companions": {"from": ["nowhere.yaml"]}},
            r"simulation\.scene\.companions\.from\[0\]: no such robot file 'nowhere\.yaml'",
        ),
        (
            {"companions": {"from": [SPIDER, GECKO], "placement": [[1, 0]]}},
            r"simulation\.scene\.companions\.placement: expected 'random' or one \[x, y\] or "
            r"\[x, y, z\] per companion \(2\)",
        ),
        (
            {"companions": {"from": [SPIDER], "placement": [[1, "a"]]}},
            r"simulation\.scene\.companions\.placement\[0\]\[1\]: expected a number, got 'a'",
        ),
        (
            {"companions": {"from": "population", "area": -1}},
            r"simulation\.scene\.companions\.area: must be positive, got -1",
        ),
        ({"objects": {"model": "ball"}}, r"simulation\.scene\.objects: expected a list of objects"),
        ({"objects": [{"model": "ball"}]}, r"simulation\.scene\.objects\[0\]\.pose: required"),
        (
            {"objects": [{"model": "ball", "pose": [0, 0]}]},
            r"simulation\.scene\.objects\[0\]\.pose: expected \[x, y, z\] or \[x, y, z, roll, "
            r"pitch, yaw\], got \[0, 0\]",
        ),
        (
            {"objects": [{"model": "ball", "pose": [0, 0, 1], "radius": 0}]},
            r"simulation\.scene\.objects\[0\]\.radius: must be positive, got 0",
        ),
        (
            {"objects": [{"model": "model://wood_cube_10cm", "pose": [0, 0, 1], "mass": 1}]},
            r"simulation\.scene\.objects\[0\]\.mass: only for model: ball",
        ),
        (
            {"objects": [{"model": "ball", "pose": [0, 0, 1], "name": "robot"}]},
            r"simulation\.scene\.objects\[0\]\.name: 'robot' is taken",
        ),
        (
            {"objects": [{"model": "ball", "pose": [0, 0, 1], "name": "tol_ground"}]},
            r"simulation\.scene\.objects\[0\]\.name: .*plane\.world has a model named "
            r"'tol_ground' already",
        ),
        (
            {"objects": [{"model": "model://no_such_model", "pose": [0, 0, 1]}]},
            r"simulation\.scene\.objects\[0\]\.model: model://no_such_model not found on the "
            r"model path",
        ),
    ],
)
def test_bad_scenes_are_one_line_errors_naming_the_key(scene: object, message: str) -> None:
    with pytest.raises(ExperimentError, match=message) as caught:
        config(scene)
    assert "\n" not in str(caught.value)


def test_a_scene_is_refused_with_learning_and_online() -> None:
    scene = {"objects": [{"model": "ball", "pose": [1, 0, 0.1]}]}
    with pytest.raises(
        ExperimentError, match=r"simulation\.scene: not with learning\.type 'cmaes'"
    ):
        config(scene, learning={"type": "cmaes"})
    with pytest.raises(ExperimentError, match=r"simulation\.scene: not used by an online"):
        config(scene, online={"scheme": "managed"})
    from pyrevolve.experiment.learning import evaluate_weights_batch

    settings = config(scene).simulation  # and through the API: refused, not learned alone
    with pytest.raises(ValueError, match="evaluates a robot alone"):
        evaluate_weights_batch(Path(SPIDER).read_text(), settings, [[0.5] * 8])


def test_the_example_experiment_reads(monkeypatch: pytest.MonkeyPatch) -> None:
    from pyrevolve.experiment.config import load_experiment

    monkeypatch.chdir(ROOT)
    scene = load_experiment("experiments/scene.yaml").simulation.scene
    assert scene.companions == Companions("population", 2)
    assert [o.model for o in scene.objects] == ["ball"]
