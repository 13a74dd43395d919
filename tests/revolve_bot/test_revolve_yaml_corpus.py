"""Every version of every robot YAML in Revolve's tree loads, builds and re-emits itself, with
the meaning Revolve gave its values (tests/data/revolve_yamls/SOURCES.md says where each
comes from)."""

from __future__ import annotations

import warnings
from pathlib import Path

import pytest

from pyrevolve.revolve_bot import BrainCPG, RevolveBot, RobotError
from pyrevolve.revolve_bot.brain.bo_cpg import BrainCPGBO
from pyrevolve.revolve_bot.yaml_format import body_to_yaml
from pyrevolve.simulation import World

CORPUS = Path(__file__).resolve().parents[1] / "data" / "revolve_yamls"
FILES = sorted(p.relative_to(CORPUS).as_posix() for p in CORPUS.rglob("*.yaml"))


def load(name: str | Path) -> RevolveBot:
    robot = RevolveBot()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # e.g. brains this implementation only holds still
        robot.load_file(CORPUS / name)
    return robot


def test_the_corpus_holds_every_version_sources_lists() -> None:
    listed = {
        line.split("`")[1]
        for line in (CORPUS / "SOURCES.md").read_text().splitlines()
        if line.startswith("| `")
    }
    assert listed == set(FILES)
    assert len(FILES) == 224


@pytest.mark.parametrize("name", FILES)
def test_revolve_robot_yaml_loads_builds_and_re_emits_itself(name: str) -> None:
    robot = load(name)
    sdf = robot.to_sdf()
    again = RevolveBot()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        again.load_yaml(robot.to_yaml())
    assert again.to_sdf() == sdf
    assert again.to_yaml() == robot.to_yaml()


def test_every_distinct_body_in_the_corpus_compiles_and_steps() -> None:
    bodies: dict[str, RevolveBot] = {}
    for name in FILES:
        robot = load(name)
        bodies.setdefault(str(body_to_yaml(robot.body)), robot)
    assert len(bodies) >= 40
    world = World()
    for i, robot in enumerate(bodies.values()):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # brains without a controller hold still
            world.insert_model(robot.to_sdf_model(), name=f"robot{i}")
        world.step(5)
        world.delete_model(f"robot{i}")
    assert world.stable


def test_a_boolean_verbose_means_one_as_revolves_if_verbose_did() -> None:
    robot = load("experiments/bo_learner/yaml/spider9/1df00f74.yaml")  # verbose: true
    assert isinstance(robot.brain, BrainCPGBO)
    assert robot.brain.parameter("verbose") == 1
    quiet = load("experiments/bo_learner/yaml/spider9/01c516a7.yaml")
    assert isinstance(quiet.brain, BrainCPGBO)
    assert quiet.brain.parameter("verbose") in (0, 1)


def test_weights_written_as_a_yaml_set_are_the_numbers_as_written() -> None:
    as_set = load("experiments/examples/yaml/spider/0b995e14.yaml")  # {0.48, 0.56, ...}
    as_list = load("experiments/examples/yaml/spider/5ca19438.yaml")  # the next commit's list
    assert isinstance(as_set.brain, BrainCPG) and isinstance(as_list.brain, BrainCPG)
    assert len(as_set.brain.weights) == 18  # 0.667353 three times: a set would keep it once
    assert as_set.brain.weights == as_list.brain.weights


def test_the_2016_tol_robot_tag_names_the_format_and_the_body_is_read() -> None:
    tagged = load("experiments/examples/yaml/simple_robot/78fc4671.yaml")  # --- !tol/robot
    text = (CORPUS / "experiments/examples/yaml/simple_robot/78fc4671.yaml").read_text()
    plain = RevolveBot()
    plain.load_yaml(text.replace("--- !tol/robot", "---", 1))
    assert tagged.size() == plain.size() == 9
    assert tagged.to_sdf() == plain.to_sdf()


def test_a_cpg_whose_weights_bo_learns_needs_none_in_the_file() -> None:
    robot = load("experiments/examples/yaml/spider_cpg_bo/cfcc1333.yaml")  # learner: bo
    assert isinstance(robot.brain, BrainCPG)
    assert robot.brain.weights == [] and robot.brain.learner["type"] == "bo"
    assert 'type="bo"' in robot.to_sdf()


def test_values_revolve_could_not_read_either_stay_one_line_errors() -> None:
    text = (CORPUS / "experiments/bo_learner/yaml/spider9/1df00f74.yaml").read_text()
    for wrong, message in [
        ("verbose: true", "verbose: yes-please"),  # not a flag's value
        ("kernel_l: 0.55", "kernel_l: true"),  # a real number Revolve's std::stod refused
    ]:
        assert wrong in text
        robot = RevolveBot()
        with pytest.raises(RobotError) as error:
            robot.load_yaml(text.replace(wrong, message, 1))
        assert "\n" not in str(error.value)
        assert message.split(":")[0] in str(error.value)
    cpg = (CORPUS / "experiments/examples/yaml/spider/5ca19438.yaml").read_text()
    with pytest.raises(RobotError, match="weights: 17 weights"):
        RevolveBot().load_yaml(cpg.replace("0.287837]", "]", 1).replace(", ]", "]"))
    with pytest.raises(RobotError, match="tag"):
        RevolveBot().load_yaml("--- !other/robot\nbody: {id: Core, type: Core}\n")
