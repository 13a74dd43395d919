"""The plasticoding genotype: hand-written grammars develop as their rules say, random ones
into valid robots, operators keep them valid, the text format, determinism."""

from __future__ import annotations

import random
import warnings
from pathlib import Path

import pytest

from pyrevolve.errors import InstabilityWarning, RobotWarning
from pyrevolve.evolution.individual import Individual
from pyrevolve.genotype import GenotypeError
from pyrevolve.genotype.plasticoding import (
    COLORS,
    IMU_NEURONS,
    Alphabet,
    CrossoverConfig,
    MutationConfig,
    Plasticoding,
    PlasticodingConfig,
    random_plasticoding,
    standard_crossover,
    standard_mutation,
)
from pyrevolve.revolve_bot import (
    ActiveHingeModule,
    BrainNN,
    BrickModule,
    RevolveBot,
    TouchSensorModule,
)
from pyrevolve.revolve_bot.analyzer import analyze
from pyrevolve.SDF.math import Vector3
from pyrevolve.simulation import World

ROOT = Path(__file__).resolve().parents[2]
A = Alphabet
J1 = (0.5, 2.0, 3.0, 4.0)
J2 = (-0.25, 5.0, 6.0, 7.0)


def grammar(core_rule: str, **rules: str) -> dict[str, list[tuple[str, tuple[float, ...]]]]:
    """A grammar from text rules (``Plasticoding.from_text`` syntax); unnamed letters: ``[]``."""
    lines = [f"C {core_rule}"] + [f"{k} {rules.get(k, '')}" for k in ("AJ1", "AJ2", "B", "ST")]
    return Plasticoding.from_text("\n".join(lines), 0).grammar


def assert_valid(robot: RevolveBot) -> None:
    reloaded = RevolveBot()
    reloaded.load_yaml(robot.to_yaml())
    assert reloaded == robot
    model = robot.to_sdf_model()
    assert len(model.joints) == len(robot.hinges())
    assert analyze(robot).intersections == 0
    assert robot.update_substrate(raise_for_intersections=True)
    brain = robot.brain
    assert isinstance(brain, BrainNN)
    oscillators = [n for n in brain.neurons.values() if n["type"] == "Oscillator"]
    assert sorted(n["part_id"] for n in oscillators) == sorted(h.id for h in robot.hinges())


def test_hand_written_grammar_develops_as_its_rules_say() -> None:
    core = (
        "C addf AJ2_{j1} AJ2_{j2} B moveb moveb moveb addl B addr ST_0.75 moveb addr AJ1_{j2}"
    ).format(j1="|".join(map(repr, J1)), j2="|".join(map(repr, J2)))
    genotype = Plasticoding(7, PlasticodingConfig(i_iterations=1), grammar(core))
    robot = genotype.develop()
    assert robot.id == "robot_7"
    body = robot.body
    assert body.id == "module0" and body.rgb == COLORS[A.CORE_COMPONENT]
    assert set(body.children) == {1, 2, 3}
    v1 = body.children[1]
    v2 = v1.children[1]
    brick = v2.children[1]
    assert isinstance(v1, ActiveHingeModule) and (v1.id, v1.orientation) == ("module1", 90.0)
    assert isinstance(v2, ActiveHingeModule) and (v2.id, v2.orientation) == ("module2", 0.0)
    assert isinstance(brick, BrickModule) and (brick.id, brick.orientation) == ("module3", 270.0)
    assert v1.rgb == COLORS[A.JOINT_VERTICAL] and brick.rgb == COLORS[A.BLOCK]
    left = body.children[3]
    assert isinstance(left, BrickModule) and left.id == "module4" and left.orientation == 0.0
    sensor = left.children[2]
    assert isinstance(sensor, TouchSensorModule) and sensor.id == "module5"
    right = body.children[2]
    assert isinstance(right, ActiveHingeModule) and right.id == "module6"
    assert right.orientation == 0.0 and right.rgb == COLORS[A.JOINT_HORIZONTAL]
    assert robot.size() == 7
    brain = robot.brain
    assert isinstance(brain, BrainNN)
    assert {k: v["part_id"] for k, v in brain.neurons.items() if v["layer"] == "output"} == {
        "node1": "module1",
        "node2": "module2",
        "node3": "module6",
    }
    assert brain.params["node1"] == {"period": 2.0, "phase_offset": 3.0, "amplitude": 4.0}
    assert brain.params["node3"] == {"period": 5.0, "phase_offset": 6.0, "amplitude": 7.0}
    assert brain.neurons["module4-sensor2"] == {
        "id": "module4-sensor2",
        "layer": "input",
        "part_id": "module5",
        "type": "Input",
    }
    for imu in IMU_NEURONS:
        assert brain.neurons[imu]["part_id"] == "module0"
    edges = {(c["src"], c["dst"]): c["weight"] for c in brain.connections}
    assert edges == {
        ("module4-sensor2", "node1"): 0.75,
        ("module4-sensor2", "node2"): 0.75,
        ("module4-sensor2", "node3"): -0.25,  # the later joint's weight
    }
    assert_valid(robot)


def test_rewriting_repeats_the_rules() -> None:
    genotype = Plasticoding(1, PlasticodingConfig(), grammar("C addf AJ1_1|2|3|4 addf B"))
    # 3 iterations: C addf AJ1 addf B addf AJ1 addf B addf AJ1 addf B (empty AJ1/B rules
    # erase the letters of earlier iterations)
    string = [s for s, _ in genotype.early_development()]
    assert string.count(A.JOINT_HORIZONTAL) == 1 and string.count(A.BLOCK) == 1
    keep = grammar("C addf AJ1_1|2|3|4 addf B", AJ1="AJ1_1|2|3|4", B="B")
    robot = Plasticoding(1, PlasticodingConfig(), keep).develop()
    chain = []
    module = robot.body
    while module.children:
        assert list(module.children) == [1]
        module = module.children[1]
        chain.append(type(module).__name__)
    assert chain == ["ActiveHingeModule", "BrickModule"] * 3
    assert_valid(robot)


def test_occupied_cells_limits_and_intersections_are_refused() -> None:
    # a ring of bricks around the core: the 4th would be on the core's cell (refused); the 3rd
    # sits in the core's east cell, which the real core overlaps, so it is removed
    ring = grammar("C addf B addr B B B B")
    robot = Plasticoding(2, PlasticodingConfig(i_iterations=1), ring).develop()
    assert robot.size() == 3
    assert_valid(robot)
    line = grammar("C addf B B B B B B")
    small = Plasticoding(3, PlasticodingConfig(i_iterations=1, max_structural_modules=4), line)
    assert small.develop().size() == 4
    hinge = grammar("C addf AJ1_1|2|3|4 addl B addf B")  # a hinge only takes front
    body = Plasticoding(4, PlasticodingConfig(i_iterations=1), hinge).develop().body
    assert list(body.children[1].children) == [1]


def test_brain_commands_clamp_to_the_limits() -> None:
    rule = "C addf AJ1_1|2|3|4 brainloop_0.5 brainperturb_2.0 brainampperturb_100.0"
    rule += " brainperperturb_-100.0"
    robot = Plasticoding(5, PlasticodingConfig(i_iterations=1), grammar(rule)).develop()
    brain = robot.brain
    assert isinstance(brain, BrainNN)
    assert brain.connections == [{"src": "node1", "dst": "node1", "weight": 1.0}]
    assert brain.params["node1"] == {"period": 1.0, "phase_offset": 3.0, "amplitude": 10.0}


@pytest.fixture(scope="module")
def genotypes() -> list[Plasticoding]:
    conf = PlasticodingConfig(seed=3)
    return [random_plasticoding(conf, i) for i in range(1, 31)]


def test_random_genotypes_develop_into_valid_robots(genotypes: list[Plasticoding]) -> None:
    sizes = set()
    for genotype in genotypes:
        c_rule = genotype.grammar[A.CORE_COMPONENT]
        assert c_rule[0] == (A.CORE_COMPONENT, ())
        assert len(c_rule) - 1 == len(genotype.grammar[A.BLOCK]) and len(c_rule) % 5 == 1
        robot = genotype.develop()
        assert robot.id == f"robot_{genotype.id}"
        assert_valid(robot)
        sizes.add(robot.size())
    assert len(sizes) > 3


def test_random_genotypes_simulate_stably(genotypes: list[Plasticoding]) -> None:
    world = World(ROOT / "worlds" / "plane.world", model_path=[ROOT / "models"])
    robots = sorted((g.develop() for g in genotypes), key=lambda r: -len(r.hinges()))[:2]
    for robot in robots:
        bottom = analyze(robot).bounding_box.min.z
        with warnings.catch_warnings():
            warnings.simplefilter("error", InstabilityWarning)
            warnings.simplefilter("ignore", RobotWarning)
            name = world.insert_model(robot.to_sdf_model(Vector3(0, 0, 0.01 - bottom)))
            start = world.model_pose(name).position
            world.run_for(2.0)
        assert world.stable
        end = world.model_pose(name).position
        assert abs(end.z) < 0.5 and (end - start).norm() < 1.0
        world.delete_model(name)


def test_operators_keep_robots_valid(genotypes: list[Plasticoding]) -> None:
    conf = PlasticodingConfig(seed=3)
    mutation = MutationConfig(0.8, conf)
    crossover = CrossoverConfig(0.8)
    rng = random.Random(11)
    pool = list(genotypes[:10])
    changed = 0
    for step in range(100):
        if step % 2:
            child = standard_crossover(rng.sample(pool, 2), conf, crossover, rng=rng)
        else:
            parent = rng.choice(pool)
            child = standard_mutation(parent, mutation, rng=rng)
            changed += not child.same_genes(parent)
            assert child is not parent and child.id == parent.id
        assert_valid(child.develop())
        pool[rng.randrange(len(pool))] = child
    assert changed > 20


def test_mutation_leaves_the_parent_and_the_core_symbol() -> None:
    parent = random_plasticoding(PlasticodingConfig(), 9)
    text = parent.to_text()
    child = parent
    for i in range(200):
        child = standard_mutation(child, MutationConfig(1.0, parent.conf), rng=random.Random(i))
        assert child.grammar[A.CORE_COMPONENT][0] == (A.CORE_COMPONENT, ())
    assert parent.to_text() == text and not child.same_genes(parent)


def test_crossover_takes_each_rule_from_a_parent(genotypes: list[Plasticoding]) -> None:
    a, b = genotypes[0], genotypes[1]
    conf = PlasticodingConfig(seed=3)
    child = standard_crossover([Individual(a), b], conf, CrossoverConfig(1.0), child_id=99)
    assert child.id == 99
    for letter, rule in child.grammar.items():
        assert rule in (a.grammar[letter], b.grammar[letter])
    copy = standard_crossover([a, b], conf, CrossoverConfig(0.0))
    assert copy.id == a.id and copy.same_genes(a)


def test_text_round_trip(genotypes: list[Plasticoding], tmp_path: Path) -> None:
    for genotype in genotypes[:10]:
        text = genotype.to_text()
        assert text.splitlines()[0].startswith("C C ")
        assert Plasticoding.from_text(text, genotype.id, genotype.conf) == genotype
    path = tmp_path / "genotype_1.txt"
    genotypes[0].export_genotype(path)
    assert Plasticoding.from_file(path, genotypes[0].id) == genotypes[0]
    with pytest.raises(GenotypeError):
        Plasticoding.from_text("C addf B C\nAJ1\nAJ2\nB\nST\n", 1)
    with pytest.raises(GenotypeError):
        Plasticoding.from_text("C C addf_1.0\nAJ1\nAJ2\nB\nST\n", 1)
    with pytest.raises(GenotypeError):
        Plasticoding.from_text("C C\nAJ1\nB\nST\n", 1)


def test_determinism() -> None:
    conf = PlasticodingConfig(seed=5)
    assert random_plasticoding(conf, 4) == random_plasticoding(PlasticodingConfig(seed=5), 4)
    assert not random_plasticoding(conf, 4).same_genes(random_plasticoding(conf, 5))
    assert not random_plasticoding(conf, 4).same_genes(
        random_plasticoding(PlasticodingConfig(seed=6), 4)
    )
    g = random_plasticoding(conf, 4)
    mutation = MutationConfig(1.0, conf)
    assert standard_mutation(g, mutation) == standard_mutation(g, mutation)
    assert g.develop() == g.develop()


def test_config_is_validated() -> None:
    conf = PlasticodingConfig()
    assert (conf.e_max_groups, conf.i_iterations, conf.max_structural_modules) == (3, 3, 100)
    assert conf.axiom_w is A.CORE_COMPONENT and conf.initialization_genome == "random"
    for bad in (
        {"e_max_groups": 0},
        {"i_iterations": -1},
        {"oscillator_param_min": 11},
        {"weight_min": float("nan")},
        {"axiom_w": "B"},
        {"initialization_genome": "cppn"},
        {"max_structural_modules": 0},
    ):
        with pytest.raises(GenotypeError):
            PlasticodingConfig(**bad)
    with pytest.raises(GenotypeError):
        MutationConfig(1.5, conf)
    with pytest.raises(GenotypeError):
        CrossoverConfig(-0.1)
