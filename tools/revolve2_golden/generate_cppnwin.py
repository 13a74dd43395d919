"""Dev tool: write the Revolve2 CPPNWIN golden cases under tests/data/revolve2_golden/cppnwin/.

Not part of the package and not imported by the tests. It runs in a separate virtual
environment that has Revolve2 itself (not this project's venv)::

    python3 -m venv /work/scratch/venv-r2
    /work/scratch/venv-r2/bin/pip install revolve2-standards==1.2.4 \
        revolve2-experimentation==1.2.4 greenlet
    /work/scratch/venv-r2/bin/python tools/revolve2_golden/generate_cppnwin.py

For each seed it does what a Revolve2 body+brain experiment does with
``make_rng(seed)`` and one fresh ``multineat.InnovationDatabase`` for bodies and one for
brains: two random genotypes (V1 body, then CPG brain, each as ``random_body`` /
``random_brain``), a chain of mutations of the first (``mutate_body`` then ``mutate_brain``,
same rng and databases), and a crossover (``crossover_body`` then ``crossover_brain``) of the
last mutant with the second genotype, mutated once more. Every genotype is stored in a real
Revolve2 SQLite database through Revolve2's ORM mixins and its row read back; the case
records that row (the serialised multineat genomes, as Revolve2 stores them), the body
Revolve2 develops (every module in development order: type, parent, attachment index,
rotation, grid position, orientation) and the CPG brain (hinges, internal weights, the
coupled pairs and their weights, the initial state).
"""

from __future__ import annotations

import json
import math
import sqlite3
import sys
import tempfile
from importlib.metadata import version
from pathlib import Path
from typing import Any

import multineat
import numpy as np
import sqlalchemy.orm as orm
from pyrr import Quaternion, Vector3
from revolve2.experimentation.database import HasId
from revolve2.experimentation.rng import make_rng
from revolve2.modular_robot.body.base import ActiveHinge, Brick, Core
from revolve2.modular_robot.brain.cpg._make_cpg_network_structure_neighbor import (
    active_hinges_to_cpg_network_structure_neighbor,
)
from revolve2.standards.genotypes.cppnwin.modular_robot import BrainGenotypeCpgOrm
from revolve2.standards.genotypes.cppnwin.modular_robot.v1 import BodyGenotypeOrmV1
from sqlalchemy import create_engine

OUT = Path(__file__).resolve().parents[2] / "tests" / "data" / "revolve2_golden" / "cppnwin"
SEEDS = list(range(6))  # full chains: random, mutations, crossover
MUTATION_STEPS = 40  # mutations in each chain
RECORDED_STEPS = (1, 10, 40)  # the chain members recorded
# extra random genotypes (random_0 of a seed only), the first seeds from this range whose
# body mixes bricks and hinges or grows out of the plane
EXTRA_SEED_RANGE = range(100, 1000)
EXTRA_SEEDS = 12


class Base(orm.MappedAsDataclass, orm.DeclarativeBase):
    pass


class Genotype(Base, HasId, BodyGenotypeOrmV1, BrainGenotypeCpgOrm):
    """A body+brain genotype row, as Revolve2's examples declare one."""

    __tablename__ = "genotype"


def make_random(db_body: Any, db_brain: Any, rng: np.random.Generator) -> Genotype:
    body = Genotype.random_body(db_body, rng)
    brain = Genotype.random_brain(db_brain, rng)
    return Genotype(body=body.body, brain=brain.brain)


def mutate(g: Genotype, db_body: Any, db_brain: Any, rng: np.random.Generator) -> Genotype:
    body = g.mutate_body(db_body, rng)
    brain = g.mutate_brain(db_brain, rng)
    return Genotype(body=body.body, brain=brain.brain)


def crossover(a: Genotype, b: Genotype, rng: np.random.Generator) -> Genotype:
    body = Genotype.crossover_body(a, b, rng)
    brain = Genotype.crossover_brain(a, b, rng)
    return Genotype(body=body.body, brain=brain.brain)


def _kind(module: Any) -> str:
    if isinstance(module, Core):
        return "core"
    if isinstance(module, Brick):
        return "brick"
    if isinstance(module, ActiveHinge):
        return "active_hinge"
    raise TypeError(type(module))


def _ints(v: Any) -> list[int]:
    return [round(float(x)) + 0 for x in v]


def describe_body(body: Any) -> tuple[list[dict[str, Any]], dict[int, int]]:
    """Modules in development (breadth-first, attachment order) order."""
    modules: list[dict[str, Any]] = []
    index: dict[int, int] = {}
    queue = [(body.core, None, None, Quaternion())]
    while queue:
        module, parent, slot, rotation = queue.pop(0)
        index[id(module)] = len(modules)
        rot = float(module.orientation.angle)
        modules.append(
            {
                "index": len(modules),
                "type": _kind(module),
                "parent": parent,
                "attachment": slot,
                "rotation": rot,
                "rotation_quarters": round(rot / (math.pi / 2)) % 4,
                "grid_position": _ints(body.grid_position(module)),
                "forward": _ints(rotation * Vector3([1.0, 0.0, 0.0])),
                "up": _ints(rotation * Vector3([0.0, 0.0, 1.0])),
            }
        )
        for child_index, point in module.attachment_points.items():
            child = module.children.get(child_index)
            if child is not None:
                queue.append(
                    (
                        child,
                        index[id(module)],
                        child_index,
                        rotation * point.orientation * child.orientation,
                    )
                )
    return modules, index


def describe(g: Genotype) -> dict[str, Any]:
    body = g.develop_body()
    modules, index = describe_body(body)
    brain = g.develop_brain(body)
    hinges = body.find_modules_of_type(ActiveHinge)
    structure, _ = active_hinges_to_cpg_network_structure_neighbor(hinges)
    n = len(hinges)
    matrix = brain._weight_matrix
    internal = [float(matrix[i][n + i]) for i in range(n)]
    pairs = sorted(
        (p.cpg_index_lowest.index, p.cpg_index_highest.index) for p in structure.connections
    )
    for i, j in pairs:
        assert matrix[j][i] == -matrix[i][j]
    return {
        "body": modules,
        "brain": {
            "hinges": [index[id(h)] for h in hinges],
            "internal_weights": internal,
            "connections": [[i, j, float(matrix[i][j])] for i, j in pairs],
            "initial_state": [float(x) for x in brain._initial_state],
        },
    }


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "revolve2.sqlite"
        engine = create_engine(f"sqlite:///{path}")
        Base.metadata.create_all(engine)
        session = orm.Session(engine)
        cases: list[dict[str, Any]] = []

        def record(seed: int, name: str, g: Genotype, step: int | None = None) -> None:
            session.add(g)
            session.commit()
            cases.append({"seed": seed, "name": name, "step": step, "row_id": g.id, **describe(g)})

        for seed in SEEDS:
            rng = make_rng(seed)
            db_body, db_brain = multineat.InnovationDatabase(), multineat.InnovationDatabase()
            first = make_random(db_body, db_brain, rng)
            record(seed, "random_0", first)
            second = make_random(db_body, db_brain, rng)
            record(seed, "random_1", second)
            g = first
            for step in range(1, MUTATION_STEPS + 1):
                g = mutate(g, db_body, db_brain, rng)
                if step in RECORDED_STEPS:
                    record(seed, "mutation", g, step)
            child = crossover(g, second, rng)
            record(seed, "crossover", child)
            record(seed, "crossover_mutation", mutate(child, db_body, db_brain, rng))
        extra: list[int] = []
        for seed in EXTRA_SEED_RANGE:
            rng = make_rng(seed)
            g = make_random(multineat.InnovationDatabase(), multineat.InnovationDatabase(), rng)
            info = describe(g)
            kinds = {m["type"] for m in info["body"]}
            mixed = {"brick", "active_hinge"} <= kinds and info["brain"]["connections"]
            lifted = any(m["grid_position"][2] != 0 for m in info["body"])
            if mixed or (lifted and "active_hinge" in kinds):
                record(seed, "random_0", g)
                extra.append(seed)
                if len(extra) == EXTRA_SEEDS:
                    break
        session.close()
        connection = sqlite3.connect(path)
        schema = connection.execute(
            "SELECT sql FROM sqlite_master WHERE name = 'genotype'"
        ).fetchone()[0]
        rows = {
            r[0]: (r[1], r[2])
            for r in connection.execute(
                "SELECT id, serialized_body, serialized_brain FROM genotype"
            )
        }
        connection.close()
    for case in cases:
        body, brain = rows[case.pop("row_id")]
        case["serialized_body"], case["serialized_brain"] = body, brain
    manifest = {
        "generator": "tools/revolve2_golden/generate_cppnwin.py",
        "python": sys.version.split()[0],
        "versions": {
            p: version(p)
            for p in (
                "revolve2-standards",
                "revolve2-modular-robot",
                "revolve2-experimentation",
                "multineat",
                "numpy",
                "pyrr",
                "sqlalchemy",
            )
        },
        "seeds": SEEDS,
        "extra_seeds": extra,
        "mutation_steps": MUTATION_STEPS,
        "recorded_steps": list(RECORDED_STEPS),
        "database_schema": schema,
        "procedure": (
            "per seed: rng = make_rng(seed); fresh InnovationDatabase for bodies and for "
            "brains; random_0, random_1 = random genotypes (body then brain); mutation = "
            "random_0 mutated step times in a chain (body then brain each time); crossover = "
            "crossover(last mutant, random_1) (body then brain); crossover_mutation = it "
            "mutated once. All draws from the one rng, in this order. extra_seeds: "
            "random_0 only (the first seeds of 100..999 with a mixed or non-planar body)."
        ),
    }
    (OUT / "cases.json").write_text(json.dumps({"manifest": manifest, "cases": cases}, indent=1))
    print(f"{len(cases)} cases -> {OUT / 'cases.json'}")


if __name__ == "__main__":
    main()
