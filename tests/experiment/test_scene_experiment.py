"""Experiments with a scene (``simulation.scene``): each evaluation holds companions drawn from
the population and a ball; every robot's fitness is stored per robot (``individual_scene``),
a replay rebuilds the scene from those rows, and a killed run resumes to the uninterrupted
one."""

from __future__ import annotations

from pathlib import Path

import pytest
from faulty import Killed, killing_after

from pyrevolve.experiment.config import parse_experiment
from pyrevolve.experiment.evaluation import SceneJob, evaluate
from pyrevolve.experiment.reader import ExperimentReader
from pyrevolve.experiment.replay import Replay, drawn_companions
from pyrevolve.experiment.report import open_store
from pyrevolve.experiment.runner import ExperimentRun

ROOT = Path(__file__).resolve().parents[2]


def experiment(output: Path) -> dict:
    return {
        "name": "scene",
        "seed": 5,
        "output": str(output),
        "genotype_config": {"min_parts": 3, "max_parts": 7, "init_n_parts_mu": 5},
        "population": {"size": 3, "offspring": 2, "generations": 2},
        "simulation": {
            "world": str(ROOT / "worlds" / "plane.world"),
            "evaluation_time": 0.6,
            "scene": {
                "companions": {"from": "population", "count": 1, "area": 2.0},
                "objects": [{"model": "ball", "pose": [0.0, 0.9, 0.1]}],
            },
        },
        "evaluator": {"type": "serial"},
    }


def run(data: dict, **options: object) -> None:
    ExperimentRun(parse_experiment(data), report=lambda line: None, progress=False, **options).run()


def contents(output: Path) -> list:
    store = open_store(output)
    rows = [(i.id, i.generation, i.phenotype, i.fitness, i.status) for i in store.individuals()]
    scenes = store.scene_results()
    generations = [(g.number, tuple(g.members)) for g in store.generations()]
    store.close()
    return [rows, scenes, generations]


def test_scene_experiments_store_every_robot_and_resume_exactly(tmp_path: Path) -> None:
    run(experiment(tmp_path / "serial"))
    store = open_store(tmp_path / "serial")
    individuals = {i.id: i for i in store.individuals()}
    scenes = store.scene_results()
    assert sorted(scenes) == [(i, "") for i in range(1, 6)]
    survivors = set(store.generations()[0].members)
    for (own, _), rows in scenes.items():
        me, companion, ball = rows
        assert (me.slot, me.kind, me.source) == (0, "robot", "evaluated")
        assert me.fitness == individuals[own].fitness  # the individual's is its own robot's
        made = individuals[own].generation
        pool = {1, 2, 3} if made == 0 else {4, 5} | survivors  # its batch and its parents'
        assert companion.individual in pool - {own}
        assert companion.source == f"individual {companion.individual}"
        assert companion.name == "companion_1" and companion.fitness is not None
        assert companion.fitness != me.fitness  # another robot, scored on its own samples
        assert (ball.kind, ball.name, ball.start) == ("object", "ball", (0.0, 0.9, 0.1))
        assert ball.fitness is None
    store.close()
    with ExperimentReader(tmp_path / "serial") as reader:  # a replay: the scene from the rows
        (companion,) = drawn_companions(reader, 4)
        assert companion == (scenes[(4, "")][1].individual, individuals[companion[0]].phenotype)
        replay = Replay.load(reader, 4)
        world = replay.world()
        assert world.model_names()[-3:] == ["robot", "companion_1", "ball"]
        for row in scenes[(4, "")][1:]:  # where the evaluation put them, visuals and all
            assert tuple(world.model_pose(row.name).position) == pytest.approx(row.start)
        world.close()
    again = evaluate(SceneJob(individuals[4].phenotype, (companion,)), replay.settings)
    assert again.scene == scenes[(4, "")]  # what was stored, robot by robot, bit for bit

    killed = experiment(tmp_path / "killed")
    with pytest.raises(Killed):
        run(killed, evaluate_function=killing_after(4))  # in generation 1
    run(killed)
    assert contents(tmp_path / "killed") == contents(tmp_path / "serial")


def test_a_scene_job_reaches_a_worker_whole() -> None:
    """What the process and Dask evaluators do with a job: pickle it."""
    import pickle

    job = SceneJob("id: 1\n", ((4, "id: 4\n"), (2, "id: 2\n")))
    again = pickle.loads(pickle.dumps(job))
    assert type(again) is SceneJob and again == "id: 1\n"
    assert again.companions == ((4, "id: 4\n"), (2, "id: 2\n"))
    assert str(again) == "id: 1\n" and type(str(again)) is str
