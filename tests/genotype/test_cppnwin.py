"""The CPPNWIN genotype here: text and pickle round trips, seeded operators that are
deterministic and give valid bodies within max_parts, its configuration, and a short
``revolve evolve`` run with ``genotype: cppnwin`` that resumes to the same result."""

from __future__ import annotations

import json
import pickle
import random
import sqlite3
from pathlib import Path

import pytest
import yaml

from pyrevolve.experiment.config import ExperimentError, parse_experiment
from pyrevolve.experiment.genotypes import genotype_operators
from pyrevolve.genotype.cppnwin import (
    CppnwinConfig,
    CppnwinCrossoverConfig,
    CppnwinGenotype,
    CppnwinMutationConfig,
    cppnwin_crossover,
    cppnwin_mutation,
    random_cppnwin,
)
from pyrevolve.genotype.genotype import GenotypeError
from pyrevolve.genotype.random_streams import rng_for
from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.revolve_bot.cpg_topology import cpg_topology

ROOT = Path(__file__).resolve().parents[2]
CONF = CppnwinConfig(seed=5)


def population(conf: CppnwinConfig, n: int = 12) -> list[CppnwinGenotype]:
    return [random_cppnwin(conf, i, rng=rng_for(conf.seed, "genotype", i)) for i in range(n)]


def check_robot(g: CppnwinGenotype, max_parts: int) -> RevolveBot:
    robot = g.develop()
    assert 1 <= robot.size() <= max_parts
    assert robot.body.id == "m0" and robot.id == f"robot_{g.id}"
    hinges, pairs = cpg_topology(robot)
    assert len(robot.brain.weights) == len(hinges) + len(pairs)
    assert all(0.0 <= w <= 1.0 for w in robot.brain.weights)
    robot.brain.validate(robot)
    # the robot survives Revolve's own YAML round trip
    again = RevolveBot()
    again.load_yaml(robot.to_yaml())
    assert again == robot
    return robot


def test_text_round_trip_gives_the_same_genotype_and_robot() -> None:
    for g in population(CONF, 4):
        text = g.to_text()
        data = json.loads(text)
        assert data["genotype"] == "cppnwin" and data["serialized_body"] == g.serialized_body
        back = CppnwinGenotype.from_text(text, conf=CONF)
        assert back == g and back.to_text() == text
        assert back.develop() == g.develop()
        assert CppnwinGenotype.from_text(text, 99).id == 99


def test_file_and_pickle_round_trips(tmp_path: Path) -> None:
    g = population(CONF, 1)[0]
    g.export_genotype(tmp_path / "g.txt")
    assert CppnwinGenotype.from_file(tmp_path / "g.txt") == g
    other = population(CppnwinConfig(seed=6), 1)[0]
    other.load_genotype(tmp_path / "g.txt")
    assert other.same_genes(g)
    copy = pickle.loads(pickle.dumps(g))
    assert copy == g and copy.develop() == g.develop()


@pytest.mark.parametrize(
    "text",
    [
        "not json",
        json.dumps({"genotype": "direct_tree"}),
        json.dumps({"genotype": "cppnwin", "version": 2}),
        json.dumps({"genotype": "cppnwin", "version": 1, "serialized_body": "x"}),
    ],
)
def test_malformed_texts_raise_genotype_errors(text: str) -> None:
    with pytest.raises(GenotypeError):
        CppnwinGenotype.from_text(text)


def test_a_body_genome_is_not_accepted_as_a_brain() -> None:
    g = population(CONF, 1)[0]
    with pytest.raises(GenotypeError, match="7 and 1"):
        CppnwinGenotype(CONF, 1, g.serialized_body, g.serialized_body)


def test_random_genotypes_are_deterministic_per_stream() -> None:
    first, again = population(CONF), population(CONF)
    assert [g.to_text() for g in first] == [g.to_text() for g in again]
    assert len({g.serialized_body for g in first}) == len(first)  # every id its own genome
    other = population(CppnwinConfig(seed=6))
    assert {g.serialized_body for g in first}.isdisjoint(g.serialized_body for g in other)
    # without an rng: the genotype stream of the config's seed
    assert random_cppnwin(CONF, 3).same_genes(first[3])


@pytest.mark.parametrize("max_parts", [1, 3, 10, 25])
def test_operators_are_deterministic_and_give_valid_bodies_within_max_parts(
    max_parts: int,
) -> None:
    conf = CppnwinConfig(max_parts=max_parts, seed=2)
    mutation = CppnwinMutationConfig(1.0, conf)
    crossover = CppnwinCrossoverConfig(1.0)
    genotypes = population(conf)
    sizes = set()
    for child_id in range(100, 130):
        parents = [genotypes[child_id % 12], genotypes[(child_id * 7 + 3) % 12]]

        def offspring(child_id: int = child_id, parents: list = parents) -> CppnwinGenotype:
            child = cppnwin_crossover(
                parents, conf, crossover, rng=rng_for(2, "crossover", child_id), child_id=child_id
            )
            return cppnwin_mutation(child, mutation, rng=rng_for(2, "mutation", child_id))

        child = offspring()
        assert child.to_text() == offspring().to_text()  # same streams, same child
        assert child.id == child_id and child.conf is conf
        sizes.add(check_robot(child, max_parts).size())
        genotypes[child_id % 12] = child
    if max_parts > 1:
        assert len(sizes) > 1  # evolution does change bodies


def test_mutation_changes_the_genomes_and_keeps_neuron_ids_unique() -> None:
    conf = CppnwinConfig(multineat_params={"MutateAddNeuronProb": 0.5}, seed=1)
    g = population(conf, 1)[0]
    mutation = CppnwinMutationConfig(1.0, conf)
    start = g
    for i in range(30):
        g = cppnwin_mutation(g, mutation, rng=rng_for(1, "mutation", i))
    assert not g.same_genes(start)
    for text, inputs_and_outputs in ((g.serialized_body, 10), (g.serialized_brain, 8)):
        neurons = [n["value1"] for n in json.loads(text)["value0"]["value1"]]
        assert len(neurons) > inputs_and_outputs  # hidden neurons were added
        assert len(set(neurons)) == len(neurons)
    # and the override did matter: Revolve2's own rate adds far fewer neurons
    plain = population(CppnwinConfig(seed=1), 1)[0]
    for i in range(30):
        plain = cppnwin_mutation(
            plain, CppnwinMutationConfig(1.0, CppnwinConfig(seed=1)), rng=rng_for(1, "mutation", i)
        )
    assert len(json.loads(plain.serialized_body)["value0"]["value1"]) < len(
        json.loads(g.serialized_body)["value0"]["value1"]
    )


def test_probabilities_zero_copy_the_parent() -> None:
    a, b = population(CONF, 2)
    child = cppnwin_mutation(a, CppnwinMutationConfig(0.0, CONF), rng=random.Random(1))
    assert child.same_genes(a) and child is not a
    child = cppnwin_crossover(
        [a, b], CONF, CppnwinCrossoverConfig(0.0), rng=random.Random(1), child_id=7
    )
    assert child.same_genes(a) and child.id == 7
    mated = cppnwin_crossover(
        [b, a], CONF, CppnwinCrossoverConfig(1.0), rng=random.Random(1), child_id=7
    )
    assert not mated.same_genes(a)


@pytest.mark.parametrize(
    "values",
    [
        {"max_parts": 0},
        {"max_parts": 2.5},
        {"num_initial_mutations": -1},
        {"multineat_params": {"NoSuchParameter": 1}},
        {"multineat_params": {"AllowLoops": 1}},
        {"multineat_params": {"MutateAddLinkProb": "a lot"}},
        {"multineat_params": [1, 2]},
    ],
)
def test_bad_configurations_raise(values: dict) -> None:
    with pytest.raises(GenotypeError):
        CppnwinConfig(**values)
    with pytest.raises(ExperimentError):
        genotype_operators(
            "cppnwin", values, seed=0, crossover_probability=1.0, mutation_probability=1.0
        )


def test_unknown_genotype_config_keys_are_experiment_errors() -> None:
    with pytest.raises(ExperimentError, match="max_parts"):
        genotype_operators(
            "cppnwin", {"max_part": 5}, seed=0, crossover_probability=1.0, mutation_probability=1.0
        )


def experiment(tmp: Path) -> dict:
    return {
        "name": "cppnwin",
        "seed": 4,
        "output": str(tmp),
        "genotype": "cppnwin",
        "genotype_config": {"max_parts": 8, "multineat_params": {"MutateAddLinkProb": 0.1}},
        "population": {
            "size": 4,
            "offspring": 4,
            "generations": 2,
            "crossover_probability": 1.0,
            "mutation_probability": 1.0,
        },
        "simulation": {
            "world": str(ROOT / "worlds" / "plane.world"),
            "model_path": [str(ROOT / "models")],
            "evaluation_time": 1.0,
            "grace_time": 0.25,
        },
        "evaluator": {"type": "serial", "timeout": 60},
    }


def contents(output: Path) -> list[tuple]:
    from pyrevolve.experiment.report import open_store

    store = open_store(output)
    rows = [
        (i.id, i.generation, i.genotype, i.parents, i.fitness, i.status)
        for i in store.individuals()
    ]
    generations = [(g.number, tuple(g.members), g.best) for g in store.generations()]
    store.close()
    return [*rows, *generations]


def test_revolve_evolve_runs_a_cppnwin_experiment_and_resumes_it(tmp_path: Path) -> None:
    from pyrevolve.cli import main

    data = experiment(tmp_path / "run")
    path = tmp_path / "cppnwin.yaml"
    path.write_text(yaml.safe_dump(data))
    assert parse_experiment(data).genotype == "cppnwin"
    assert main(["evolve", str(path), "-q", "--no-report"]) == 0
    reference = contents(tmp_path / "run")
    individuals = [r for r in reference if len(r) == 6]
    assert len(individuals) == 8 and all(r[5] == "ok" for r in individuals)
    assert all(len(r[3]) == 2 for r in individuals if r[1] == 1)  # children of two parents
    for r in individuals:  # stored as Revolve2 stores genomes, and they load back
        g = CppnwinGenotype.from_text(r[2])
        assert g.id == r[0] and json.loads(g.serialized_body)["value0"]["value3"] == 5
    assert [r[0] for r in reference if len(r) == 3] == [0, 1]
    # as if killed during generation 1: the resumed run ends where the uninterrupted one did
    with sqlite3.connect(tmp_path / "run" / "experiment.sqlite") as db:
        db.execute("update experiment set status = 'running', finished = null")
        db.execute("delete from generation where number = 1")
        db.execute("delete from individual where generation = 1 and individual_id > 6")
    assert main(["evolve", str(path), "-q", "--no-report"]) == 0
    assert contents(tmp_path / "run") == reference
    # and the seed fixes the experiment
    data["output"] = str(tmp_path / "again")
    path.write_text(yaml.safe_dump(data))
    assert main(["evolve", str(path), "-q", "--no-report"]) == 0
    assert contents(tmp_path / "again") == reference
