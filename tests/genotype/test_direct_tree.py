"""The direct-tree genotype: valid random robots, mutation and crossover that keep them valid,
the text format, and determinism."""

from __future__ import annotations

import os
import random
import subprocess
import sys
import warnings
from pathlib import Path

import pytest

from pyrevolve.errors import InstabilityWarning, RobotWarning
from pyrevolve.genotype import GenotypeError
from pyrevolve.genotype.direct_tree import (
    SPIDER_CPG_CONTROLLER,
    DirectTreeCrossoverConfig,
    DirectTreeGenotype,
    DirectTreeGenotypeConfig,
    TreeNode,
    direct_tree_crossover,
    direct_tree_mutation,
    pair_key,
    random_tree,
    structural_problem,
)
from pyrevolve.genotype.direct_tree.tree import BRICK, CORE, HINGE, grid_cells
from pyrevolve.revolve_bot import BrainCPG, RevolveBot
from pyrevolve.revolve_bot.analyzer import analyze
from pyrevolve.revolve_bot.cpg_topology import cpg_topology
from pyrevolve.SDF.math import Vector3
from pyrevolve.simulation import World

ROOT = Path(__file__).resolve().parents[2]

# frequent mutations, so that 200 operations exercise every change
BUSY = DirectTreeGenotypeConfig(
    max_parts=20,
    min_parts=6,
    init_n_parts_mu=12,
    mutation_p_duplicate_subtree=0.7,
    mutation_p_delete_subtree=0.5,
    mutation_p_swap_subtree=0.7,
    mutation_p_mutate_oscillators=0.8,
    mutation_p_mutate_oscillator=0.5,
)


@pytest.fixture(scope="module")
def genotypes() -> list[DirectTreeGenotype]:
    conf = DirectTreeGenotypeConfig()
    return [random_tree(conf, i) for i in range(1, 51)]


def assert_valid(genotype: DirectTreeGenotype, conf: DirectTreeGenotypeConfig) -> None:
    """Valid structure and complete weights (the caller tests self-intersection)."""
    assert structural_problem(genotype.tree, conf, intersections=False) is None
    hinges = set(genotype.hinge_ids())
    needed = hinges | set(genotype.coupled_pairs())
    assert needed <= set(genotype.weights)  # every weight the robot uses is stored...
    for key, value in genotype.weights.items():  # ...none of a hinge it lost, all in [0, 1]
        assert (key in hinges) if isinstance(key, str) else set(key) <= hinges
        assert 0.0 <= value <= 1.0


# --- configuration ------------------------------------------------------------------------------
def test_config_has_revolves_defaults() -> None:
    conf = DirectTreeGenotypeConfig()
    assert (conf.max_parts, conf.min_parts, conf.max_oscillation) == (50, 10, 5)
    assert (conf.init_n_parts_mu, conf.init_n_parts_sigma) == (10, 4)
    assert (conf.init_prob_no_child, conf.init_prob_child_active_joint) == (0.1, 0.4)
    assert conf.init_prob_child_block == 0.5
    for name in ("duplicate_subtree", "delete_subtree", "swap_subtree"):
        assert getattr(conf, f"mutation_p_{name}") == 0.05
    assert conf.mutation_p_mutate_oscillators == conf.mutation_p_mutate_oscillator == 0.05
    for name in ("amplitude", "period", "phase"):
        assert getattr(conf, f"mutate_oscillator_{name}_sigma") == 0.1
    assert conf.seed == 0


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"min_parts": 20, "max_parts": 10}, "must not exceed max_parts"),
        ({"min_parts": 0}, "at least 1"),
        ({"max_parts": 1, "min_parts": 1}, "at least 2"),
        ({"init_prob_no_child": 0.3}, "must sum to 1"),
        ({"mutation_p_swap_subtree": 1.5}, r"probability in \[0, 1\]"),
        ({"mutate_oscillator_phase_sigma": 0.0}, "must be positive"),
        ({"init_n_parts_sigma": -1}, "must not be negative"),
        ({"max_parts": 2.5}, "must be an integer"),
        ({"init_n_parts_mu": float("nan")}, "finite number"),
    ],
)
def test_config_rejects_bad_values(changes: dict[str, object], message: str) -> None:
    with pytest.raises(GenotypeError, match=message):
        DirectTreeGenotypeConfig(**changes)  # type: ignore[arg-type]
    with pytest.raises(GenotypeError, match=r"crossover_prob"):
        DirectTreeCrossoverConfig(crossover_prob=2.0)


# --- random genotypes develop into valid robots -------------------------------------------------
def test_fifty_random_genotypes_develop_into_valid_robots(
    genotypes: list[DirectTreeGenotype],
) -> None:
    conf = DirectTreeGenotypeConfig()
    for genotype in genotypes:
        assert_valid(genotype, conf)
        robot = genotype.develop()
        assert robot.id == f"robot_{genotype.id}" and not str(robot.id).isdigit()
        assert conf.min_parts <= robot.size() == genotype.size() <= conf.max_parts
        assert robot.hinges()
        robot.update_substrate(raise_for_intersections=True)  # one module per grid cell
        cells = grid_cells(genotype.tree)
        assert cells == {m.id: m.substrate_coordinates for m in robot.body.walk()}
        hinges, pairs = cpg_topology(robot)
        brain = robot.brain
        assert isinstance(brain, BrainCPG)
        assert len(brain.weights) == len(hinges) + len(pairs)
        assert all(0.0 <= w <= 1.0 for w in brain.weights)
        assert brain.controller == SPIDER_CPG_CONTROLLER
        reloaded = RevolveBot()
        reloaded.load_yaml(robot.to_yaml())  # validates the weight count against the body
        assert reloaded == robot
        model = robot.to_sdf_model()
        assert len(model.joints) == len(hinges)
        assert analyze(robot).intersections == 0
    assert len({g.size() for g in genotypes}) > 3  # the sizes vary


def test_random_genotypes_simulate_stably(genotypes: list[DirectTreeGenotype]) -> None:
    world = World(ROOT / "worlds" / "plane.world", model_path=[ROOT / "models"])
    for genotype in sorted(genotypes, key=lambda g: -len(g.hinge_ids()))[:3]:
        robot = genotype.develop()
        bottom = analyze(robot).bounding_box.min.z
        with warnings.catch_warnings():
            warnings.simplefilter("error", InstabilityWarning)
            warnings.simplefilter("ignore", RobotWarning)
            model = robot.to_sdf_model(Vector3(0, 0, 0.01 - bottom))
            name = world.insert_model(model)
            start = world.model_pose(name).position
            world.run_for(2.0)
        assert world.stable
        end = world.model_pose(name).position
        assert abs(end.z) < 0.5 and (end - start).norm() < 1.0  # nothing flew off
        angles = [abs(float(world.joint_position(name, j.name)[0])) for j in model.joints]
        assert max(angles) > 0.05  # the CPG drives the hinges
        world.delete_model(name)


def test_develop_orders_weights_as_the_cpg_does() -> None:
    # core with hinges left and right (2 cells apart: coupled) and one two cells ahead
    tree = TreeNode(
        CORE,
        "core",
        0,
        {
            1: TreeNode(BRICK, "b", 0, {1: TreeNode(HINGE, "f")}),
            2: TreeNode(HINGE, "l"),
            3: TreeNode(HINGE, "r", 90),
        },
    )
    weights = {"f": 0.1, "l": 0.2, "r": 0.3, ("l", "f"): 0.4, ("r", "f"): 0.5, ("l", "r"): 0.9}
    genotype = DirectTreeGenotype(3, tree, weights)
    robot = genotype.develop()
    hinges, pairs = cpg_topology(robot)
    expected = [weights[h.id] for h in hinges]
    expected += [weights[pair_key(hinges[a].id, hinges[b].id)] for a, b in pairs]
    assert robot.brain.weights == expected  # type: ignore[union-attr]
    assert [(hinges[a].id, hinges[b].id) for a, b in pairs] == [("r", "l")]  # 2 cells apart
    # missing weights are drawn from the genotype's stream; stored ones are clipped
    sparse = DirectTreeGenotype(3, tree.copy(), {"f": 1.7})
    again = DirectTreeGenotype(3, tree.copy(), {"f": 1.7})
    assert sparse.develop().brain.weights == again.develop().brain.weights  # type: ignore[union-attr]
    assert sparse.weight("f") == 1.0
    assert sparse.weight("l") == sparse.default_weight("l")
    assert DirectTreeGenotype(4, tree.copy()).weight("l") != sparse.weight("l")


@pytest.mark.parametrize(
    ("tree", "message"),
    [
        (TreeNode(BRICK, "core"), "root of a direct tree must be a Core"),
        (
            TreeNode(CORE, "core", 0, {1: TreeNode(HINGE, "h", 0, {2: TreeNode(BRICK, "b")})}),
            "no child slot 2",
        ),
        (TreeNode(CORE, "core", 0, {1: TreeNode(HINGE, "h", 45)}), "orientation must be one of"),
        (
            TreeNode(CORE, "core", 0, {1: TreeNode(HINGE, "h"), 2: TreeNode(HINGE, "h")}),
            "duplicate node id",
        ),
        (TreeNode(CORE, "core", 0, {1: TreeNode(CORE, "c2")}), "only the root"),
        (TreeNode(CORE, "core", 0, {1: TreeNode("Wheel", "w")}), "unknown type"),
    ],
)
def test_malformed_trees_are_rejected(tree: TreeNode, message: str) -> None:
    with pytest.raises(GenotypeError, match=message):
        DirectTreeGenotype(1, tree)


def test_intersecting_and_crowded_trees_are_invalid() -> None:
    conf = DirectTreeGenotypeConfig(min_parts=2)
    # front brick, left, left again: the last brick lands beside the core and overlaps it
    folded = TreeNode(
        CORE,
        "core",
        0,
        {1: TreeNode(BRICK, "a", 0, {2: TreeNode(BRICK, "b", 0, {2: TreeNode(HINGE, "c")})})},
    )
    assert "self-intersecting" in (structural_problem(folded, conf) or "")
    assert structural_problem(TreeNode(CORE, "core", 0, {1: TreeNode(BRICK, "a")}), conf) == (
        "no active hinge"
    )


# --- mutation and crossover ---------------------------------------------------------------------
def test_mutation_and_crossover_keep_validity_over_200_operations() -> None:
    rng = random.Random(11)
    pool = [random_tree(BUSY, i) for i in range(1, 9)]
    changed = 0
    for n in range(200):
        parent = pool[rng.randrange(len(pool))]
        before = parent.to_text()
        if n % 2:
            child = direct_tree_mutation(parent, BUSY, rng=rng)
            assert child.id == parent.id
        else:
            other = pool[rng.randrange(len(pool))]
            child = direct_tree_crossover([parent, other], BUSY, None, rng=rng, child_id=100 + n)
            assert child.id == 100 + n
        assert parent.to_text() == before  # the parent is never changed
        assert_valid(child, BUSY)
        robot = child.develop()
        robot.update_substrate(raise_for_intersections=True)
        assert analyze(robot).intersections == 0
        changed += child.tree != parent.tree
        child.id = 100 + n
        pool.append(child)
    assert changed > 100  # the operators do change structures


def test_weights_follow_their_hinges_through_structural_mutation() -> None:
    conf = DirectTreeGenotypeConfig(
        max_parts=24,
        min_parts=6,
        mutation_p_duplicate_subtree=1.0,
        mutation_p_swap_subtree=1.0,
        mutation_p_delete_subtree=0.0,
        mutation_p_mutate_oscillators=0.0,
    )
    rng = random.Random(2)
    duplicated = 0
    for i in range(1, 11):
        parent = random_tree(conf, i)
        child = direct_tree_mutation(parent, conf, rng=rng)
        for key, value in parent.weights.items():
            if key in child.weights:
                assert child.weights[key] == value  # kept hinges keep their weights
        new = set(child.hinge_ids()) - set(parent.hinge_ids())
        duplicated += bool(new)
        parent_values = {v for k, v in parent.weights.items() if isinstance(k, str)}
        assert all(child.weights[h] in parent_values for h in new)  # copies inherit
    assert duplicated


def test_crossover_transplants_a_subtree_of_the_second_parent() -> None:
    conf = DirectTreeGenotypeConfig(max_parts=30, min_parts=4)
    rng = random.Random(4)
    a, b = random_tree(conf, 1), random_tree(conf, 2)
    b_nodes = {n.id for n in b.tree.walk()}
    for _ in range(10):
        child = direct_tree_crossover(
            [a, b], conf, DirectTreeCrossoverConfig(1.0), rng=rng, child_id=9
        )
        from_b = [node.id for node in child.tree.walk() if node.id in b_nodes]
        if child.tree != a.tree:
            assert from_b  # the new part comes from parent 1, ids kept
        for h in child.hinge_ids():
            source = a if h in a.weights else b if h in b.weights else None
            assert source is not None and child.weights[h] == source.weights[h]
    # crossover_prob 0: a copy of parent 0
    copy = direct_tree_crossover([a, b], conf, DirectTreeCrossoverConfig(0.0), rng=rng, child_id=9)
    assert copy.same_genes(a) and copy.id == 9


# --- text format and determinism ----------------------------------------------------------------
def test_text_round_trip(genotypes: list[DirectTreeGenotype], tmp_path: Path) -> None:
    for genotype in [*genotypes[:10], direct_tree_mutation(genotypes[0], BUSY)]:
        text = genotype.to_text()
        assert DirectTreeGenotype.from_text(text) == genotype
        assert DirectTreeGenotype.from_text(text).to_text() == text
    other = DirectTreeGenotype.from_text(genotypes[0].to_text(), id=77)
    assert other.id == 77 and other.same_genes(genotypes[0])
    path = tmp_path / "genotype_1.txt"
    genotypes[0].export_genotype(path)
    loaded = genotypes[1].clone()
    loaded.load_genotype(path)
    assert loaded == genotypes[0]
    with pytest.raises(GenotypeError, match="not a direct-tree genotype"):
        DirectTreeGenotype.from_text("id: 3\n")
    with pytest.raises(GenotypeError, match="malformed"):
        DirectTreeGenotype.from_text("tree: [")


def test_same_seed_and_id_give_the_same_genotype() -> None:
    conf = DirectTreeGenotypeConfig()
    assert random_tree(conf, 5) == random_tree(conf, 5)
    assert not random_tree(conf, 5).same_genes(random_tree(conf, 6))
    assert not random_tree(conf, 5).same_genes(random_tree(DirectTreeGenotypeConfig(seed=1), 5))
    # without an rng the operators derive one from the ids they see
    g = random_tree(BUSY, 5)
    assert direct_tree_mutation(g, BUSY) == direct_tree_mutation(g, BUSY)
    h = random_tree(BUSY, 6)
    assert direct_tree_crossover([g, h], BUSY, None) == direct_tree_crossover([g, h], BUSY, None)


def test_genotypes_do_not_depend_on_the_hash_seed() -> None:
    code = (
        "from pyrevolve.genotype.direct_tree import *\n"
        "c = DirectTreeGenotypeConfig(mutation_p_swap_subtree=1.0,"
        " mutation_p_duplicate_subtree=1.0)\n"
        "g = random_tree(c, 'x7')\n"
        "print(direct_tree_mutation(g, c).to_text())\n"
    )
    env = {**os.environ, "PYTHONHASHSEED": "12345"}
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True
    ).stdout
    c = DirectTreeGenotypeConfig(mutation_p_swap_subtree=1.0, mutation_p_duplicate_subtree=1.0)
    assert out == direct_tree_mutation(random_tree(c, "x7"), c).to_text() + "\n"
