"""The plasticoding genotype: Revolve's development rules one by one on hand-written
grammars, Revolve's API, the operators' rules and probabilities, the text format and
determinism (`test_plasticoding_golden.py` compares with Revolve's own output)."""

from __future__ import annotations

import collections
import importlib
import random
import warnings
from pathlib import Path
from typing import Any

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
    Param,
    Plasticoding,
    PlasticodingConfig,
    generate_symbol,
    random_initialization,
    random_plasticoding,
    standard_crossover,
    standard_mutation,
)
from pyrevolve.genotype.plasticoding.mutation.standard_mutation import (
    handle_addition,
    handle_deletion,
    handle_swap,
)
from pyrevolve.genotype.random_streams import using_rng
from pyrevolve.revolve_bot import (
    ActiveHingeModule,
    BrainNN,
    BrickModule,
    CoreModule,
    RevolveBot,
    TouchSensorModule,
)
from pyrevolve.revolve_bot.analyzer import analyze
from pyrevolve.SDF.math import Vector3
from pyrevolve.simulation import World

ROOT = Path(__file__).resolve().parents[2]
GOLDEN = ROOT / "tests" / "data" / "revolve_golden" / "plasticoding"
A = Alphabet
J1 = "AJ1_0.5|2.0|3.0|4.0"
J2 = "AJ1_-0.25|5.0|6.0|7.0"
ONCE = PlasticodingConfig(i_iterations=1)


def develop(core_rule: str, conf: PlasticodingConfig = ONCE, **rules: str) -> RevolveBot:
    """The robot of a grammar given as text rules (unnamed letters: empty rules)."""
    lines = [f"C C {core_rule}"] + [f"{k} {rules.get(k, '')}" for k in ("AJ1", "AJ2", "B", "ST")]
    return Plasticoding.from_text("\n".join(lines), 7, conf).develop()


def brain_of(robot: RevolveBot) -> BrainNN:
    assert isinstance(robot.brain, BrainNN)
    return robot.brain


def edges(robot: RevolveBot) -> list[tuple[str, str, float]]:
    return [(c["src"], c["dst"], c["weight"]) for c in brain_of(robot).connections]


def structural_cells(robot: RevolveBot) -> list[tuple[int, int]]:
    robot.update_substrate()
    return [
        m.substrate_coordinates
        for m in robot.body.walk()
        if not isinstance(m, TouchSensorModule) and m.substrate_coordinates is not None
    ]


def assert_valid(robot: RevolveBot) -> None:
    """Loads back from its YAML, builds an SDF model, one module per grid cell (touch
    sensors take none), one oscillator per hinge."""
    reloaded = RevolveBot()
    reloaded.load_yaml(robot.to_yaml())
    assert reloaded == robot
    model = robot.to_sdf_model()
    assert len(model.joints) == len(robot.hinges())
    cells = structural_cells(robot)
    assert len(cells) == len(set(cells))
    oscillators = [n for n in brain_of(robot).neurons.values() if n["type"] == "Oscillator"]
    assert sorted(n["part_id"] for n in oscillators) == sorted(h.id for h in robot.hinges())


# --- development: Revolve's rules --------------------------------------------------------
def test_module_ids_colours_and_orientations() -> None:
    robot = develop(f"addf AJ2_{J1[4:]} addf AJ2_{J2[4:]} addf B addf AJ1_{J1[4:]}")
    assert robot.id == "robot_7"
    core = robot.body
    assert (core.id, core.rgb, core.orientation) == ("1", COLORS[A.CORE_COMPONENT], 0.0)
    v1 = core.children[1]
    v2 = v1.children[1]
    brick = v2.children[1]
    h = brick.children[1]
    assert isinstance(v1, ActiveHingeModule) and (v1.id, v1.orientation) == ("2", 90.0)
    assert isinstance(v2, ActiveHingeModule) and (v2.id, v2.orientation) == ("3", 0.0)
    assert isinstance(brick, BrickModule) and (brick.id, brick.orientation) == ("4", 270.0)
    assert isinstance(h, ActiveHingeModule) and (h.id, h.orientation) == ("5", 0.0)
    assert (v1.rgb, brick.rgb, h.rgb) == (
        COLORS[A.JOINT_VERTICAL],
        COLORS[A.BLOCK],
        COLORS[A.JOINT_HORIZONTAL],
    )
    assert_valid(robot)


def test_a_hinge_mounts_on_its_front_whatever_the_command() -> None:
    for command in ("addf", "addl", "addr"):
        hinge = develop(f"addf {J1} {command} B").body.children[1]
        assert isinstance(hinge.children[1], BrickModule), command
    assert develop("addr B addl B").body.children[2].children[3].id == "3"  # bricks: as said


def test_side_moves_on_a_hinge_step_onto_its_front_child() -> None:
    for move in ("movel", "mover"):
        robot = develop(f"addf {J1} addf B moveb moveb movef {move} addr B")
        brick = robot.body.children[1].children[1]
        assert isinstance(brick.children[2], BrickModule), move
    # on a core or a brick they take the side slot; onto a missing child they do nothing
    robot = develop("addl B moveb movel addf B moveb moveb mover addf B")
    assert set(robot.body.children) == {1, 3} and 1 in robot.body.children[3].children


def test_the_core_back_slot_is_used_once_the_other_three_are_taken() -> None:
    robot = develop("addf B moveb addl B moveb addr B moveb addl B")
    core = robot.body
    assert set(core.children) == {0, 1, 2, 3}
    assert core.children[0].id == "5" and core.children[0].substrate_coordinates == (-1, 0)
    # with a slot of 1–3 free the back slot is never used
    assert set(develop("addf B moveb addl B moveb addf B").body.children) == {1, 3}


def test_a_touch_sensor_never_mounts_on_a_hinge_and_the_command_stays_armed() -> None:
    robot = develop(f"addf {J1} addl ST_0.5 B")
    hinge = robot.body.children[1]
    assert isinstance(hinge.children[1], BrickModule)  # the refused sensor left addl armed
    assert not any(isinstance(m, TouchSensorModule) for m in robot.body.walk())


def test_a_mount_disarms_the_command() -> None:
    assert develop("addf B B").size() == 2  # the second B finds nothing armed
    robot = develop("addf B moveb addr ST_0.5 movef B")
    assert robot.size() == 3 and robot.body.children[1].children == {}
    sensor = robot.body.children[2]
    assert isinstance(sensor, TouchSensorModule) and sensor.id == "1s2"
    assert (sensor.orientation, sensor.rgb) == (0.0, COLORS[A.SENSOR])


def test_sensors_take_no_grid_cell() -> None:
    # the core's east sensor sits in cell (0, 1); the third brick comes round into it
    robot = develop("addr ST_0.5 addf B addr B addr B")
    core = robot.body
    third = core.children[1].children[2].children[2]
    assert isinstance(third, BrickModule) and third.id == "4"
    robot.update_substrate()
    assert third.substrate_coordinates == core.children[2].substrate_coordinates == (0, 1)


def test_occupied_cells_and_the_module_limit_refuse_a_mount() -> None:
    # round the core: the 4th brick would be on the core's cell; the id is not used up
    robot = develop("addf B addr B addr B addr B addf B")
    ids = [m.id for m in robot.body.walk()]
    assert ids == ["1", "2", "3", "4", "5"]
    assert robot.body.children[1].children[2].children[2].children[1].id == "5"
    limit = PlasticodingConfig(i_iterations=5, max_structural_modules=4)
    assert develop("addf B", limit, B="addf B").size() == 4
    # once the limit is reached not even a sensor mounts
    small = PlasticodingConfig(i_iterations=1, max_structural_modules=2)
    assert develop("addf B moveb addl ST_0.5", small).size() == 2


def test_rewriting_repeats_the_rules() -> None:
    genotype = Plasticoding.from_text("C C addf AJ1_1|2|3|4 addf B\nAJ1 \nAJ2 \nB \nST \n", 1)
    # 3 iterations; the empty AJ1 and B rules erase the letters of earlier iterations
    string = [s for s, _ in genotype.early_development()]
    assert string.count(A.JOINT_HORIZONTAL) == 1 and string.count(A.BLOCK) == 1
    # C addf AJ1 B | addf AJ1 addf B | addf AJ1 addf addf B (a B read unarmed is skipped)
    robot = develop(
        "addf AJ1_1|2|3|4 B", PlasticodingConfig(i_iterations=3), AJ1="AJ1_1|2|3|4 addf", B="B"
    )
    chain = []
    module = robot.body
    while module.children:
        assert list(module.children) == [1]
        module = module.children[1]
        chain.append(type(module).__name__)
    hinge, brick = "ActiveHingeModule", "BrickModule"
    assert chain == [hinge, hinge, brick, hinge, brick]
    assert_valid(robot)


def test_brain_neurons_are_wired_through_the_stacks() -> None:
    rule = (
        f"addl ST_0.1 addr ST_0.2 addf {J1} addf {J2} "  # node1, node2, node3, node4
        "brainloop_0.7 brainedge_0.9 brainperturb_2.0 "  # loop; edge exists; clamped to 1
        "brainmoveTTS_1|1 brainampperturb_100.0 "  # oscillator node4 -> node3; amplitude 10
        "brainmoveFTS_1|1 brainmoveTTS_5|2 brainedge_0.3 "  # sensor node1, oscillator node4
        "brainperperturb_-100.0 brainoffperturb_0.5"  # node4: period 1, phase 6.5
    )
    robot = develop(rule)
    brain = brain_of(robot)
    assert list(brain.neurons) == ["node1", "node2", "node3", "node4", *IMU_NEURONS]
    assert {k: (v["part_id"], v["type"], v["layer"]) for k, v in brain.neurons.items()} == {
        "node1": ("1s3", "Input", "input"),
        "node2": ("1s2", "Input", "input"),
        "node3": ("2", "Oscillator", "output"),
        "node4": ("3", "Oscillator", "output"),
        **{imu: ("1", "Input", "input") for imu in IMU_NEURONS},
    }
    assert edges(robot) == [
        ("node1", "node3", 0.1),  # the older stacked sensor: its own weight
        ("node2", "node3", 0.5),  # the newest: the oscillator's weight
        ("node2", "node4", 1.0),  # the current sensor only; -0.25 + 2 clamped
        ("node4", "node4", 0.7),
        ("node1", "node4", 0.3),
    ]
    assert brain.params == {
        "node3": {"period": 2.0, "phase_offset": 3.0, "amplitude": 10.0},
        "node4": {"period": 1.0, "phase_offset": 6.5, "amplitude": 7.0},
    }
    assert_valid(robot)


def test_oscillators_first_then_a_sensor() -> None:
    robot = develop(f"addf {J1} addf {J2} moveb moveb addl B addf ST_0.75 brainedge_0.2")
    # both oscillators were stacked: the older one its own weight, the newer the sensor's
    assert edges(robot) == [("node3", "node1", 0.5), ("node3", "node2", 0.75)]
    assert brain_of(robot).neurons["node3"]["part_id"] == "4s1"


def test_brain_commands_need_their_neurons() -> None:
    # no sensor: edge commands do nothing, oscillator perturbs still apply
    robot = develop(f"addf {J1} brainloop_0.5 brainedge_0.5 brainmoveTTS_1|1 brainperperturb_1.5")
    assert edges(robot) == []
    assert brain_of(robot).params["node1"]["period"] == 3.5
    # no oscillator: nothing at all
    assert edges(develop("addf ST_0.3 brainloop_0.5 brainampperturb_1.0")) == []


def test_a_default_genotype_is_a_core() -> None:
    robot = Plasticoding(PlasticodingConfig(), 3).develop()
    assert isinstance(robot.body, CoreModule) and robot.size() == 1
    assert list(brain_of(robot).neurons) == list(IMU_NEURONS)
    named = Plasticoding(PlasticodingConfig(), "robot_x").develop()
    assert named.id == "robot_x"


# --- Revolve's test_py/plasticonding/test_development.py ----------------------------------
@pytest.fixture(scope="module")
def genotype_176() -> Plasticoding:
    import pyrevolve.genotype.plasticoding.plasticoding as revolve_module

    conf = revolve_module.PlasticodingConfig()
    return revolve_module.initialization.random_initialization(conf, 176)


def test_revolves_random_genotype_176(genotype_176: Plasticoding, tmp_path: Path) -> None:
    robot = genotype_176.develop()
    assert robot.id == "robot_176"
    cells = structural_cells(robot)
    assert len(cells) == len(set(cells))
    assert robot.measure_body().absolute_size >= 1
    assert robot.measure_brain().supported
    genotype_176.export_genotype(tmp_path / "g1.txt")
    again = Plasticoding(genotype_176.conf, genotype_176.id)
    again.load_genotype(tmp_path / "g1.txt")
    again.export_genotype(tmp_path / "g2.txt")
    assert (tmp_path / "g1.txt").read_text() == (tmp_path / "g2.txt").read_text()
    assert genotype_176.develop() == robot  # developing again gives the same robot


def test_revolves_genotype_180_has_no_collision() -> None:
    genotype = Plasticoding(PlasticodingConfig(), 180)
    genotype.load_genotype(GOLDEN / "genotype_180.txt")
    cells = structural_cells(genotype.develop())
    assert len(cells) == len(set(cells)) == 15


# --- API --------------------------------------------------------------------------------------
def test_revolves_module_layout() -> None:
    base = "pyrevolve.genotype.plasticoding"
    names = {
        "plasticoding": ("Plasticoding", "PlasticodingConfig", "Alphabet", "initialization"),
        "initialization": ("random_initialization",),
        "mutation.mutation": ("MutationConfig",),
        "mutation.standard_mutation": (
            "standard_mutation",
            "handle_deletion",
            "handle_swap",
            "handle_addition",
            "generate_symbol",
        ),
        "crossover.crossover": ("CrossoverConfig",),
        "crossover.standard_crossover": ("standard_crossover", "generate_child_genotype"),
    }
    for module, attributes in names.items():
        loaded = importlib.import_module(f"{base}.{module}")
        for attribute in attributes:
            assert hasattr(loaded, attribute), f"{module}.{attribute}"
    # one implementation each, re-exported
    package = importlib.import_module(base)
    assert package.random_plasticoding is package.random_initialization
    assert (
        package.MutationConfig
        is importlib.import_module(f"{base}.mutation.mutation").MutationConfig
    )


def test_plasticoding_takes_revolves_argument_order() -> None:
    conf = PlasticodingConfig()
    genotype = Plasticoding(conf, 12)
    assert (genotype.conf, genotype.id) == (conf, 12)
    with pytest.raises(TypeError, match="Revolve's order"):
        Plasticoding(12, conf)  # type: ignore[arg-type]


# --- operators ------------------------------------------------------------------------------
class _Pick(random.Random):
    """A stream whose ``choice`` from a rule returns the element at ``index``."""

    def __init__(self, index: int):
        super().__init__(0)
        self.index = index

    def choice(self, seq: Any) -> Any:
        return seq[self.index] if isinstance(seq[0], tuple) else seq[0]


def test_deletion_removes_the_first_equal_symbol_as_revolve() -> None:
    genotype = Plasticoding.from_text("C C movef addf movef B\nAJ1 \nAJ2 \nB \nST \n", 1)
    handle_deletion(genotype, _Pick(3))  # picks the second movef: the first one goes
    assert genotype.to_text().splitlines()[0] == "C C addf movef B "
    handle_deletion(genotype, _Pick(0))  # C is never deleted
    assert genotype.to_text().splitlines()[0] == "C C addf movef B "


def test_swap_and_addition_keep_c_first() -> None:
    rng = random.Random(4)
    genotype = random_initialization(PlasticodingConfig(), 1, rng=rng)
    for _ in range(300):
        handle_swap(genotype, rng)
        handle_addition(genotype, genotype.conf, rng)
        core = genotype.grammar[A.CORE_COMPONENT]
        assert core[0] == (A.CORE_COMPONENT, ()) and A.CORE_COMPONENT not in [
            s for s, _ in core[1:]
        ]
    # addition never appends (Revolve's randint bound); a C rule of only C gets it at the end
    lonely = Plasticoding(PlasticodingConfig(), 2)
    handle_addition(lonely, lonely.conf, _Pick(0))
    assert len(lonely.grammar[A.CORE_COMPONENT]) == 2
    for seed in range(50):
        genotype = Plasticoding.from_text("C C addf\nAJ1 B movef\nAJ2 B\nB B\nST B\n", 1)
        handle_addition(genotype, genotype.conf, random.Random(seed))
        for rule in genotype.grammar.values():
            assert rule[-1][0] in (A.BLOCK, A.ADD_FRONT, A.MOVE_FRONT)


def test_mutation_probabilities_are_revolves() -> None:
    genotype = random_initialization(PlasticodingConfig(), 5, rng=random.Random(5))
    draws = 3000
    kinds: collections.Counter[str] = collections.Counter()
    for seed in range(draws):
        rng = random.Random(seed)
        attempt = rng.uniform(0.0, 1.0)
        kinds["none" if attempt > 0.6 else rng.randint(1, 3)] += 1
        child = standard_mutation(
            genotype, MutationConfig(0.6, genotype.conf), rng=random.Random(seed)
        )
        assert (child.to_text() != genotype.to_text()) <= (attempt <= 0.6)
    assert abs(kinds["none"] / draws - 0.4) < 0.03
    for kind in (1, 2, 3):
        assert abs(kinds[kind] / draws - 0.2) < 0.025
    never = standard_mutation(genotype, MutationConfig(0.0, genotype.conf), rng=random.Random(1))
    assert never.same_genes(genotype) and never is not genotype


def test_new_symbols_are_drawn_as_revolve_draws_them() -> None:
    conf = PlasticodingConfig()
    rng = random.Random(8)
    categories: collections.Counter[int] = collections.Counter()
    letters: collections.Counter[Alphabet] = collections.Counter()
    groups = {
        A.JOINT_HORIZONTAL: 1,
        A.JOINT_VERTICAL: 1,
        A.BLOCK: 1,
        A.SENSOR: 1,
        **{c: 2 for c in A.morphology_mounting_commands()},
        **{c: 3 for c in A.morphology_moving_commands()},
        **{c: 4 for c in A.controller_moving_commands()},
        **{c: 5 for c in A.controller_changing_commands()},
    }
    n = 10000
    for _ in range(n):
        letter, params = generate_symbol(conf, rng)
        categories[groups[letter]] += 1
        letters[letter] += 1
        if letter.is_joint:
            assert -1 <= params[0] <= 1 and all(1 <= p <= 10 for p in params[1:])
        if letter in A.controller_moving_commands():
            assert all(float(p).is_integer() and p >= 0 for p in params)
    assert A.CORE_COMPONENT not in letters
    for category in range(1, 6):
        assert abs(categories[category] / n - 0.2) < 0.02
    # within the modules: AJ1, AJ2, B, ST alike (Revolve's randint(1, 4))
    for module in (A.JOINT_HORIZONTAL, A.JOINT_VERTICAL, A.BLOCK, A.SENSOR):
        assert abs(letters[module] / categories[1] - 0.25) < 0.04


def test_crossover_probabilities_are_revolves() -> None:
    conf = PlasticodingConfig()
    a = random_initialization(conf, 1, rng=random.Random(1))
    b = random_initialization(conf, 2, rng=random.Random(2))
    from_b: collections.Counter[Alphabet] = collections.Counter()
    copies = 0
    n = 2000
    for seed in range(n):
        child = standard_crossover(
            [Individual(a), b], conf, CrossoverConfig(0.7), rng=random.Random(seed)
        )
        assert child.id == "tmp" and list(child.grammar) == A.modules()
        copies += child.same_genes(a)
        for letter, rule in child.grammar.items():
            assert rule in (a.grammar[letter], b.grammar[letter])
            from_b[letter] += rule == b.grammar[letter]
    # a copy of parent 0: 30 % plus the 1/32 of mixes that take every rule from it
    assert abs(copies / n - (0.3 + 0.7 / 32)) < 0.03
    for letter in A.modules():
        assert abs(from_b[letter] / n - 0.35) < 0.04
    named = standard_crossover([a, b], conf, CrossoverConfig(1.0), child_id=99)
    assert named.id == 99


def test_initialization_draws_revolves_group_counts() -> None:
    conf = PlasticodingConfig(e_max_groups=4)
    counts: collections.Counter[int] = collections.Counter()
    for seed in range(800):
        genotype = random_initialization(conf, seed, rng=random.Random(seed))
        rules = genotype.grammar
        assert list(rules) == A.modules()
        groups = len(rules[A.BLOCK]) // 5
        assert all(len(rule) == 5 * groups + (k is A.CORE_COMPONENT) for k, rule in rules.items())
        counts[groups] += 1
        for rule in rules.values():
            body = [s for s, _ in rule if s is not A.CORE_COMPONENT]
            for g in range(groups):
                five = body[5 * g : 5 * g + 5]
                assert five[0] in A.controller_moving_commands()
                assert five[1] in A.controller_changing_commands()
                assert five[2] in A.morphology_mounting_commands()
                assert five[3].is_module and five[3] is not A.CORE_COMPONENT
                assert five[4] in A.morphology_moving_commands()
    assert set(counts) == {1, 2, 3, 4} and min(counts.values()) > 150


@pytest.fixture(scope="module")
def genotypes() -> list[Plasticoding]:
    conf = PlasticodingConfig(seed=3)
    return [random_plasticoding(conf, i) for i in range(1, 31)]


def test_random_genotypes_develop_into_valid_robots(genotypes: list[Plasticoding]) -> None:
    sizes = set()
    for genotype in genotypes:
        robot = genotype.develop()
        assert robot.id == f"robot_{genotype.id}"
        assert_valid(robot)
        sizes.add(robot.size())
    assert len(sizes) > 3


def test_random_genotypes_simulate_stably(genotypes: list[Plasticoding]) -> None:
    world = World(ROOT / "worlds" / "plane.world", model_path=[ROOT / "models"])
    candidates = [g.develop() for g in genotypes]
    # Revolve's grid lets a few bodies overlap themselves (the core is wider than a cell)
    whole = [r for r in candidates if not analyze(r).intersections]
    robots = sorted(whole, key=lambda r: -len(r.hinges()))[:2]
    assert len(robots) == 2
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
            before = parent.to_text()
            child = standard_mutation(parent, mutation, rng=rng)
            changed += not child.same_genes(parent)
            assert child is not parent and child.id == parent.id
            assert parent.to_text() == before
        assert_valid(child.develop())
        pool[rng.randrange(len(pool))] = child
    assert changed > 20


# --- text, streams, config -------------------------------------------------------------------
def test_text_format(genotypes: list[Plasticoding], tmp_path: Path) -> None:
    for genotype in genotypes[:10]:
        text = genotype.to_text()
        assert text.splitlines()[0].startswith("C C ") and text.endswith(" \n")
        assert Plasticoding.from_text(text, genotype.id, genotype.conf) == genotype
    path = tmp_path / "genotype_1.txt"
    genotypes[0].export_genotype(path)
    assert Plasticoding.from_file(path, genotypes[0].id) == genotypes[0]
    # parameters keep their text; letters keep the file's order
    text = "ST ST_1.000000 \nC C brainmoveFTS_2|0.0 \nAJ1 \nAJ2 \nB \n"
    genotype = Plasticoding.from_text(text, 1)
    assert genotype.to_text() == text
    param = genotype.grammar[A.SENSOR][0][1][0]
    assert isinstance(param, Param) and param == 1.0 and str(param) == "1.000000"
    for bad in (
        "C addf B C\nAJ1\nAJ2\nB\nST\n",  # C elsewhere
        "C C addf_1.0\nAJ1\nAJ2\nB\nST\n",  # a parameter where none belongs
        "C C\nAJ1\nB\nST\n",  # no AJ2 rule
        "C C ST_x\nAJ1\nAJ2\nB\nST\n",
        "C C ST_nan\nAJ1\nAJ2\nB\nST\n",
        "C C brainmoveTTS_-1|1\nAJ1\nAJ2\nB\nST\n",  # Revolve never draws a negative position
        "C C\nC C\nAJ1\nAJ2\nB\nST\n",
    ):
        with pytest.raises(GenotypeError):
            Plasticoding.from_text(bad, 1)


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
    with using_rng(random.Random(3)):
        ambient = random_initialization(conf, 4)
    assert ambient.same_genes(random_initialization(conf, 4, rng=random.Random(3)))
    assert g.develop() == g.develop()


def test_a_callable_initialization_genome_makes_the_genotype() -> None:
    def single_brick(conf: PlasticodingConfig, robot_id: Any, rng: random.Random) -> Plasticoding:
        return Plasticoding.from_text("C C addf B\nAJ1 \nAJ2 \nB \nST \n", robot_id, conf)

    conf = PlasticodingConfig(initialization_genome=single_brick, i_iterations=1)
    assert random_initialization(conf, 3).develop().size() == 2
    itself = PlasticodingConfig(initialization_genome=random_initialization)
    assert random_initialization(itself, 3, rng=random.Random(1)).same_genes(
        random_initialization(PlasticodingConfig(), 3, rng=random.Random(1))
    )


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


def test_a_malformed_genotype_file_names_the_file_and_the_rule(tmp_path: Path) -> None:
    path = tmp_path / "genotype_9.txt"
    path.write_text("C addf C\nB addf\n")  # a second core inside the C rule
    genotype = Plasticoding(PlasticodingConfig(), 9)
    with pytest.raises(GenotypeError, match=r"genotype_9\.txt: rule C\[1\]: C may only open"):
        genotype.load_genotype(path)
