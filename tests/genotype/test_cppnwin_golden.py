"""CPPNWIN against Revolve2 itself: genomes Revolve2 1.2.4 made and stored in its database
load here, develop into Revolve2's body and CPG weights, map onto Revolve's modules and
DifferentialCPG, and Revolve2's random genomes, mutations and crossovers replay exactly
(`tools/revolve2_golden/generate_cppnwin.py` made the cases; the JSON's manifest says how)."""

from __future__ import annotations

import json
import sqlite3
from functools import cache
from pathlib import Path
from typing import Any

import multineat
import numpy as np
import pytest

from pyrevolve.genotype.cppnwin import (
    CppnwinConfig,
    CppnwinGenotype,
    read_revolve2_database,
    revolve2_crossover,
    revolve2_mutate,
    revolve2_random,
)
from pyrevolve.genotype.cppnwin.develop import REVOLVE_SLOT, module_id
from pyrevolve.revolve_bot.controllers.brains import CPGBrain
from pyrevolve.revolve_bot.cpg_topology import cpg_topology
from pyrevolve.revolve_bot.modules import (
    SLOT_LETTERS,
    ActiveHingeModule,
    BrickModule,
    CoreModule,
)
from pyrevolve.revolve_bot.sdf_builder import collision_boxes
from pyrevolve.SDF.math import Vector3

DATA = Path(__file__).resolve().parents[1] / "data" / "revolve2_golden" / "cppnwin" / "cases.json"
CLASSES = {"core": CoreModule, "brick": BrickModule, "active_hinge": ActiveHingeModule}


@cache
def golden() -> dict[str, Any]:
    return json.loads(DATA.read_text())


def cases() -> list[dict[str, Any]]:
    return golden()["cases"]


def case_id(c: dict[str, Any]) -> str:
    return f"seed{c['seed']}-{c['name']}" + (f"-{c['step']}" if c["step"] else "")


CASES = cases()
IDS = [case_id(c) for c in CASES]


def genotype(c: dict[str, Any]) -> CppnwinGenotype:
    return CppnwinGenotype.from_revolve2(c["serialized_body"], c["serialized_brain"], 1)


def test_the_golden_cases_cover_what_matters() -> None:
    bodies = [c["body"] for c in CASES]
    assert golden()["manifest"]["versions"]["revolve2-standards"] == "1.2.4"
    assert any(len(b) == 10 for b in bodies) and any(len(b) == 1 for b in bodies)
    assert any(any(m["rotation_quarters"] == 1 for m in b) for b in bodies)
    assert any(any(m["grid_position"][2] != 0 for m in b) for b in bodies)  # out of plane
    assert any({m["type"] for m in b} == {"core", "brick", "active_hinge"} for b in bodies)
    assert sum(len(c["brain"]["connections"]) for c in CASES) > 50


@pytest.mark.parametrize("c", CASES, ids=IDS)
def test_a_revolve2_genome_loads_and_serialises_as_revolve2_stored_it(c: dict[str, Any]) -> None:
    g = genotype(c)
    assert g.serialized_body == c["serialized_body"]
    assert g.serialized_brain == c["serialized_brain"]
    # Revolve2's pickle wrapper strips the spaces; that form loads to the same genomes
    stripped = CppnwinGenotype.from_revolve2(
        c["serialized_body"].replace(" ", ""), c["serialized_brain"].replace(" ", "")
    )
    assert stripped.same_genes(g)


@pytest.mark.parametrize("c", CASES, ids=IDS)
def test_the_body_is_revolve2s(c: dict[str, Any]) -> None:
    mine = [
        {
            "index": m.index,
            "type": m.type,
            "parent": m.parent,
            "attachment": m.attachment,
            "rotation_quarters": m.rotation,
            "grid_position": list(m.grid_position),
            "forward": list(m.forward),
            "up": list(m.up),
        }
        for m in genotype(c).revolve2_body()
    ]
    keys = mine[0].keys()
    assert mine == [{k: m[k] for k in keys} for m in c["body"]]


def _revolve_frame(v: list[int]) -> Vector3:
    """A Revolve2 core-frame direction in Revolve's core frame (front +y, left −x)."""
    x, y, z = v
    return Vector3(-y, x, z)


@pytest.mark.parametrize("c", CASES, ids=IDS)
def test_the_revolve_body_has_revolve2s_tree_and_directions(c: dict[str, Any]) -> None:
    robot = genotype(c).develop()
    modules = {m.id: m for m in robot.body.walk()}
    assert len(modules) == len(c["body"])
    chains = {robot.body.id: ""}
    for m in robot.body.walk():
        for slot, child in m.iter_children():
            chains[child.id] = chains[m.id] + SLOT_LETTERS[slot]
    boxes = {b.name: b for b in collision_boxes(robot)}
    for g in c["body"]:
        module = modules[module_id(g["index"])]
        assert type(module) is CLASSES[g["type"]]
        assert module.orientation == 90.0 * g["rotation_quarters"]
        if g["parent"] is not None:
            parent = modules[module_id(g["parent"])]
            parent_type = c["body"][g["parent"]]["type"]
            assert parent.children[REVOLVE_SLOT[parent_type][g["attachment"]]] is module
        # the laid-out part faces where Revolve2's module faces, with the same up
        chain = chains[module.id]
        if isinstance(module, ActiveHingeModule):
            box, forward = boxes[f"component_{chain}_ActiveHinge__frame"], Vector3(1, 0, 0)
        else:
            box, forward = boxes[f"component_{chain}_{module.TYPE}__box"], Vector3(0, 1, 0)
        got_forward = box.pose.rotation.rotate(forward)
        got_up = box.pose.rotation.rotate(Vector3(0, 0, 1))
        assert (got_forward - _revolve_frame(g["forward"])).norm() < 1e-9, (module.id, chain)
        assert (got_up - _revolve_frame(g["up"])).norm() < 1e-9, (module.id, chain)


@pytest.mark.parametrize("c", CASES, ids=IDS)
def test_the_cpg_weights_are_revolve2s(c: dict[str, Any]) -> None:
    cpg = genotype(c).revolve2_cpg()
    brain = c["brain"]
    assert list(cpg.hinges) == brain["hinges"]
    assert list(cpg.internal_weights) == brain["internal_weights"]  # bit for bit
    assert cpg.connections == {(i, j): w for i, j, w in brain["connections"]}


def _revolve2_matrix(brain: dict[str, Any]) -> np.ndarray:
    """Revolve2's weight matrix (state x_0..x_n-1, y_0..y_n-1)."""
    n = len(brain["hinges"])
    w = np.zeros((2 * n, 2 * n))
    for i, weight in enumerate(brain["internal_weights"]):
        w[i, n + i], w[n + i, i] = weight, -weight
    for i, j, weight in brain["connections"]:
        w[i, j], w[j, i] = weight, -weight
    return w


@pytest.mark.parametrize("c", CASES, ids=IDS)
def test_the_revolve_cpg_is_revolve2s_on_the_couplings_both_have(c: dict[str, Any]) -> None:
    g = genotype(c)
    robot, _, _, mapping = g.develop_all()
    brain = c["brain"]
    hinges, pairs = cpg_topology(robot)
    assert len(robot.brain.weights) == len(hinges) + len(pairs)
    coordinates = [h.substrate_coordinates for h in hinges]
    # the controller the simulation runs, from the SDF element the robot writes
    runtime = CPGBrain.from_element(robot.brain.controller_element(robot), coordinates)
    # Revolve's state [B_0, A_0, B_1, A_1, ...] (its CPG order) as Revolve2's x and y
    n = len(hinges)
    r2 = {module_id(h): i for i, h in enumerate(brain["hinges"])}
    to_r2 = np.zeros(2 * n, dtype=int)
    for k, hinge in enumerate(hinges):
        to_r2[2 * k + 1] = r2[hinge.id]  # A -> x
        to_r2[2 * k] = n + r2[hinge.id]  # B -> y
    expected = _revolve2_matrix(brain)
    dropped = {tuple(sorted((r2[a], r2[b]))) for a, b in mapping.dropped}
    for i, j in dropped:  # couplings Revolve's topology cannot hold
        expected[i, j] = expected[j, i] = 0.0
    got = np.zeros((2 * n, 2 * n))
    got[np.ix_(to_r2, to_r2)] = runtime.jacobian
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-12)
    # the initial state too: Revolve2 starts every x at +sqrt(1/2), every y at -sqrt(1/2)
    state = np.zeros(2 * n)
    state[to_r2] = runtime.state
    np.testing.assert_allclose(state, brain["initial_state"], rtol=0, atol=1e-15)
    # what is dropped is exactly Revolve2's parent-child hinge couplings (adjacent cells)
    parent = {module_id(m["index"]): m["parent"] for m in c["body"]}
    for a, b in mapping.dropped:
        assert module_id(parent[a]) == b or module_id(parent[b]) == a
    kept = {tuple(sorted(p)) for p in ((i, j) for i, j, _ in brain["connections"])} - dropped
    revolve_pairs = {tuple(sorted((r2[hinges[a].id], r2[hinges[b].id]))) for a, b in pairs}
    assert kept <= revolve_pairs


def _replay(seed: int, n: int) -> list[tuple[str, int | None, CppnwinGenotype]]:
    """The generator's operations for ``seed``, with Revolve2's rng and databases."""
    conf = CppnwinConfig()
    rng = np.random.Generator(np.random.PCG64(seed))
    db_body, db_brain = multineat.InnovationDatabase(), multineat.InnovationDatabase()
    out: list[tuple[str, int | None, CppnwinGenotype]] = []
    first = revolve2_random(conf, rng, db_body, db_brain)
    out.append(("random_0", None, first))
    if n == 1:
        return out
    second = revolve2_random(conf, rng, db_body, db_brain)
    out.append(("random_1", None, second))
    manifest = golden()["manifest"]
    g = first
    for step in range(1, manifest["mutation_steps"] + 1):
        g = revolve2_mutate(g, rng, db_body, db_brain)
        if step in manifest["recorded_steps"]:
            out.append(("mutation", step, g))
    child = revolve2_crossover(g, second, rng)
    out.append(("crossover", None, child))
    out.append(("crossover_mutation", None, revolve2_mutate(child, rng, db_body, db_brain)))
    return out


SEEDS = sorted({c["seed"] for c in CASES})


@pytest.mark.parametrize("seed", SEEDS)
def test_revolve2s_random_genomes_mutations_and_crossovers_replay_exactly(seed: int) -> None:
    expected = [c for c in CASES if c["seed"] == seed]
    replayed = _replay(seed, len(expected))
    assert [(name, step) for name, step, _ in replayed] == [
        (c["name"], c["step"]) for c in expected
    ]
    for (name, step, g), c in zip(replayed, expected, strict=True):
        assert g.serialized_body == c["serialized_body"], (name, step)
        assert g.serialized_brain == c["serialized_brain"], (name, step)


def test_a_revolve2_database_loads(tmp_path: Path) -> None:
    path = tmp_path / "revolve2.sqlite"
    with sqlite3.connect(path) as db:
        db.execute(golden()["manifest"]["database_schema"])  # Revolve2's genotype table
        for i, c in enumerate(CASES[:8], 1):
            db.execute(
                "INSERT INTO genotype (id, serialized_body, serialized_brain) VALUES (?, ?, ?)",
                (i, c["serialized_body"], c["serialized_brain"]),
            )
    loaded = read_revolve2_database(path)
    assert [g.id for g in loaded] == list(range(1, 9))
    for g, c in zip(loaded, CASES[:8], strict=True):
        assert [m.type for m in g.revolve2_body()] == [m["type"] for m in c["body"]]
        assert g.develop().size() == len(c["body"])
