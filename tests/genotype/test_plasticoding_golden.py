"""Plasticoding against Revolve itself: genotypes Revolve (71d7dc12) made and exported load
here, develop into Revolve's body and brain and measure as Revolve measured them; seeded
streams draw Revolve's genotypes, mutations and crossovers
(`tests/data/revolve_golden/plasticoding/README.md` says how the cases were made)."""

from __future__ import annotations

import json
import math
import random
from pathlib import Path
from typing import Any

import pytest
import yaml

from pyrevolve.genotype.plasticoding import (
    CrossoverConfig,
    MutationConfig,
    Plasticoding,
    PlasticodingConfig,
    random_initialization,
    standard_crossover,
    standard_mutation,
)
from pyrevolve.revolve_bot import RevolveBot

DATA = Path(__file__).resolve().parents[1] / "data" / "revolve_golden" / "plasticoding"
CASES = sorted(p.stem for p in DATA.glob("*.json") if p.stem not in ("mutation", "crossover"))
TOLERANCE = 1e-9


def case(name: str) -> dict[str, Any]:
    return json.loads((DATA / f"{name}.json").read_text())


def load(name: str) -> Plasticoding:
    info = case(name)
    return Plasticoding.from_file(
        DATA / f"{name}.txt", info["robot_id"], PlasticodingConfig(**info["config"])
    )


def assert_same(expected: Any, actual: Any, path: str) -> None:
    """Structure, ids, types and texts exactly; numbers to TOLERANCE."""
    if isinstance(expected, dict):
        assert isinstance(actual, dict), path
        assert sorted(map(str, actual)) == sorted(map(str, expected)), path
        by_text = {str(k): v for k, v in actual.items()}
        for key, value in expected.items():
            assert_same(value, by_text[str(key)], f"{path}.{key}")
    elif isinstance(expected, list):
        assert isinstance(actual, list) and len(actual) == len(expected), path
        for i, (e, a) in enumerate(zip(expected, actual, strict=True)):
            assert_same(e, a, f"{path}[{i}]")
    elif isinstance(expected, bool) or not isinstance(expected, int | float):
        assert actual == expected, f"{path}: {actual!r} != {expected!r}"
    else:
        assert isinstance(actual, int | float) and not isinstance(actual, bool), path
        assert math.isclose(actual, expected, rel_tol=0, abs_tol=TOLERANCE), (
            f"{path}: {actual!r} != {expected!r}"
        )


def test_the_golden_set_is_complete() -> None:
    assert len(CASES) == 40
    assert {"genotype_176", "genotype_180", "genotype_176_revolve"} <= set(CASES)
    configs = {json.dumps(case(n)["config"], sort_keys=True) for n in CASES}
    assert len(configs) == 10


@pytest.mark.parametrize("name", CASES)
def test_revolve_genotype_develops_into_revolves_robot(name: str) -> None:
    robot = load(name).develop()
    expected = yaml.safe_load((DATA / f"{name}.yaml").read_text())
    expected["brain"].setdefault("connections", [])  # Revolve leaves an empty list out
    actual = yaml.safe_load(robot.to_yaml())
    assert actual["id"] == expected["id"]
    assert_same(expected["body"], actual["body"], "body")
    # neurons, connections (in Revolve's order) and params
    assert list(actual["brain"]["neurons"]) == list(expected["brain"]["neurons"])
    assert_same(expected["brain"], actual["brain"], "brain")
    assert robot.size() == case(name)["modules"]
    # the YAML loads back into the same robot
    reloaded = RevolveBot()
    reloaded.load_yaml((DATA / f"{name}.yaml").read_text())
    assert reloaded.body == robot.body


@pytest.mark.parametrize("name", CASES)
def test_measures_are_revolves(name: str) -> None:
    robot = load(name).develop()
    info = case(name)
    assert_same(info["measure_body"], robot.measure_body().to_dict(), "measure_body")
    assert_same(info["measure_brain"], robot.measure_brain().to_dict(), "measure_brain")


def test_genotype_176_has_revolves_eleven_modules() -> None:
    robot = load("genotype_176").develop()
    body = robot.measure_body()
    assert body.absolute_size == 11 and body.hinge_count == 6 and body.touch_sensor_count == 2
    # Revolve's test_py/plasticonding/test_development.py::Test176 values
    assert body.branching == pytest.approx(0.333, abs=1e-3)
    assert body.symmetry == pytest.approx(0.667, abs=1e-3)
    assert body.coverage == pytest.approx(0.44)
    brain = robot.measure_brain()
    assert brain.avg_amplitude == pytest.approx(0.551664, abs=1e-6)
    assert brain.sensors_reach == pytest.approx(0.583333, abs=1e-6)
    assert brain.recurrence == 0.5


@pytest.mark.parametrize("name", [n for n in CASES if n != "genotype_176"])
def test_exported_files_round_trip(name: str, tmp_path: Path) -> None:
    genotype = load(name)
    text = (DATA / f"{name}.txt").read_text()
    assert genotype.to_text() == text
    genotype.export_genotype(tmp_path / "g.txt")
    again = Plasticoding(genotype.conf, genotype.id)
    again.load_genotype(tmp_path / "g.txt")
    assert (tmp_path / "g.txt").read_text() == text and again == genotype


def test_genotype_176_keeps_the_symbol_revolves_loader_dropped() -> None:
    # its last line has no trailing space: Revolve's loader lost the final `mover`; here the
    # line is read whole (and written back with the exporter's trailing space)
    raw = (DATA / "genotype_176.txt").read_text()
    genotype = load("genotype_176")
    assert genotype.to_text() == raw.rstrip("\n") + " \n"
    revolve = load("genotype_176_revolve")
    rules, revolve_rules = genotype.grammar, revolve.grammar
    assert list(rules) == list(revolve_rules)  # the file's letter order (AJ1, AJ2, B, C, ST)
    st = next(letter for letter in rules if letter.value == "ST")
    assert rules[st][:-1] == revolve_rules[st] and rules[st][-1][0].value == "mover"
    assert all(rules[k] == revolve_rules[k] for k in rules if k is not st)


@pytest.mark.parametrize("name", [n for n in CASES if case(n)["seed"] is not None])
def test_seeded_stream_draws_revolves_genotype(name: str) -> None:
    info = case(name)
    conf = PlasticodingConfig(**info["config"])
    genotype = random_initialization(conf, info["robot_id"], rng=random.Random(info["seed"]))
    assert genotype.to_text() == (DATA / f"{name}.txt").read_text()
    assert genotype.id == info["robot_id"]


MUTATIONS = json.loads((DATA / "mutation.json").read_text())["cases"]
CROSSOVERS = json.loads((DATA / "crossover.json").read_text())["cases"]


def test_operator_cases_cover_every_kind() -> None:
    kinds = {c["operation"] for c in MUTATIONS}
    assert kinds == {"none", "deletion", "swap", "addition"}
    assert len(MUTATIONS) >= 100 and len(CROSSOVERS) >= 50
    parents = {p for c in CROSSOVERS for p in c["parents"]}
    changed = sum(
        c["genotype"] != (DATA / f"{c['parents'][0]}.txt").read_text() for c in CROSSOVERS
    )
    assert len(parents) >= 8 and changed > 10


@pytest.mark.parametrize(
    "index", range(len(MUTATIONS)), ids=[f"{c['source']}-{c['seed']}" for c in MUTATIONS]
)
def test_mutation_is_revolves(index: int) -> None:
    spec = MUTATIONS[index]
    parent = load(spec["source"])
    before = parent.to_text()
    conf = MutationConfig(spec["mutation_prob"], parent.conf)
    child = standard_mutation(parent, conf, rng=random.Random(spec["seed"]))
    assert child.to_text() == spec["genotype"]
    assert str(child.id) == str(spec["child_id"]) and child is not parent
    assert parent.to_text() == before  # the parent is left alone
    child.develop()  # a mutant still develops


@pytest.mark.parametrize(
    "index",
    range(len(CROSSOVERS)),
    ids=[f"{'+'.join(c['parents'])}-{c['seed']}" for c in CROSSOVERS],
)
def test_crossover_is_revolves(index: int) -> None:
    spec = CROSSOVERS[index]
    a, b = (load(name) for name in spec["parents"])
    conf = PlasticodingConfig(**spec["config"])
    child = standard_crossover(
        [a, b], conf, CrossoverConfig(spec["crossover_prob"]), rng=random.Random(spec["seed"])
    )
    assert child.id == spec["child_id"] == "tmp"
    assert child.to_text() == spec["genotype"]
    child.develop()
