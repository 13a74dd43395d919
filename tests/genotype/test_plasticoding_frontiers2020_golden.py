"""Plasticoding against Revolve's tag ``paper/frontiers2020_plasticoding`` (ae99a098): plastic
and baseline genotypes the tag drew, exported and developed in each environment, its
mutations, its crossovers (the tag's call form) and whole offspring as its population made
them (`tests/data/revolve_golden/plasticoding_frontiers2020/README.md` says how the cases
were made). Master's API is pinned by test_plasticoding_golden.py; both must hold."""

from __future__ import annotations

import hashlib
import json
import random
from functools import cache
from pathlib import Path
from typing import Any

import pytest
import yaml
from test_plasticoding_golden import assert_same  # structure exactly, numbers to 1e-9

from pyrevolve.genotype import GenotypeError
from pyrevolve.genotype import plasticoding as pc
from pyrevolve.genotype.plasticoding.plasticoding import grammar_repr

DATA = (
    Path(__file__).resolve().parents[1] / "data" / "revolve_golden" / "plasticoding_frontiers2020"
)
OPERATORS = ("mutation", "crossover", "generation")
CASES = sorted(p.stem for p in DATA.glob("*.json") if p.stem not in OPERATORS)
ENVIRONMENTS = ("plane", "tilted5", "lava", "lavatilted5")
Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


@cache
def case(name: str) -> dict[str, Any]:
    return json.loads((DATA / f"{name}.json").read_text())


@cache
def robot_yaml(name: str) -> dict[str, Any]:
    expected = yaml.load((DATA / name).read_text(), Loader=Loader)
    expected["brain"].setdefault("connections", [])  # Revolve leaves an empty list out
    return expected


def conf_of(name: str) -> pc.PlasticodingConfig:
    return pc.PlasticodingConfig(**case(name)["config"])


@cache
def _loaded(name: str) -> pc.Plasticoding:
    return pc.Plasticoding.from_text(
        (DATA / f"{name}.txt").read_text(), case(name)["robot_id"], conf_of(name)
    )


def load(name: str) -> pc.Plasticoding:
    return _loaded(name).clone()


def sha(genotype: pc.Plasticoding) -> str:
    return hashlib.sha256(genotype.to_text().encode()).hexdigest()


def rule_lengths(genotype: pc.Plasticoding) -> dict[str, Any]:
    if genotype.plastic:
        return {k.value: [len(f.rule) for f in v] for k, v in genotype.grammar.items()}
    return {k.value: len(v) for k, v in genotype.grammar.items()}


def changed_letters(before: pc.Plasticoding, after: pc.Plasticoding) -> dict[str, str]:
    return {
        k.value: grammar_repr({k: v}, after.plastic)
        for k, v in after.grammar.items()
        if before.grammar.get(k) != v
    }


def assert_robot(genotype: pc.Plasticoding, environment: str, spec: dict[str, Any]) -> None:
    """``genotype`` develops in ``environment`` into the tag's robot, measures as it did, and
    is left as the tag's development left its grammar."""
    before = sha(genotype)
    robot = genotype.develop(environment)
    actual = yaml.load(robot.to_yaml(), Loader=Loader)
    expected = robot_yaml(spec["yaml"])
    assert actual["id"] == expected["id"]
    assert list(actual["brain"]["neurons"]) == list(expected["brain"]["neurons"])
    assert_same(expected, actual, environment)
    assert robot.size() == spec["modules"]
    assert_same(spec["measure_body"], robot.measure_body().to_dict(), "measure_body")
    assert_same(spec["measure_brain"], robot.measure_brain().to_dict(), "measure_brain")
    after = spec["genotype_after"]
    if after is None:
        assert sha(genotype) == before
    else:
        assert rule_lengths(genotype) == after["rule_lengths"]
        assert sha(genotype) == after["sha256"]


def test_the_golden_set_is_complete() -> None:
    assert len(CASES) == 24
    configs = {json.dumps(case(n)["config"], sort_keys=True) for n in CASES}
    assert len(configs) == 7
    assert sum(case(n)["config"].get("plastic", False) for n in CASES) == 20
    # the tag's development changed some genotypes (several clauses held) and left others
    afters = [e["genotype_after"] for n in CASES for e in case(n)["environments"].values()]
    assert sum(a is None for a in afters) > 10 and sum(a is not None for a in afters) > 40


@pytest.mark.parametrize("name", CASES)
def test_the_tags_genotype_is_drawn_exported_and_read_back(name: str) -> None:
    info = case(name)
    text = (DATA / f"{name}.txt").read_text()
    drawn = pc.random_initialization(
        conf_of(name), info["robot_id"], rng=random.Random(info["seed"])
    )
    assert drawn.plastic == info["config"].get("plastic", False)
    assert drawn.to_text() == text  # the tag's str(grammar)
    loaded = load(name)
    assert loaded == drawn and loaded.to_text() == text
    # without a config, the text says it is the tag's (and whether it is plastic)
    bare = pc.Plasticoding.from_text(text, info["robot_id"])
    assert bare.conf.frontiers2020 and bare.plastic == drawn.plastic and bare == drawn


@pytest.mark.parametrize("name", CASES)
def test_the_tags_genotype_develops_per_environment(name: str) -> None:
    # as the tag's population: each environment develops its own copy
    genotype = load(name)
    for environment in ENVIRONMENTS:
        assert_robot(genotype.clone(), environment, case(name)["environments"][environment])


MUTATIONS = json.loads((DATA / "mutation.json").read_text())["cases"]
CROSSOVERS = json.loads((DATA / "crossover.json").read_text())["cases"]
OFFSPRING = json.loads((DATA / "generation.json").read_text())["cases"]


def test_operator_cases_cover_every_kind() -> None:
    kinds = {c["operation"] for c in MUTATIONS}
    assert kinds == {
        "none",
        "deletion",
        "swap",
        "addition",
        "clause_flipping_value",
        "clause_flipping_operator",
        "clause_addition",
        "clause_deletion",
    }
    assert len(MUTATIONS) == 126 and len(CROSSOVERS) == 50 and len(OFFSPRING) == 9
    assert len({"".join(c["letters_from"].values()) for c in CROSSOVERS}) > 15


@pytest.mark.parametrize("spec", MUTATIONS, ids=[f"{c['source']}-{c['seed']}" for c in MUTATIONS])
def test_mutation_is_the_tags(spec: dict[str, Any]) -> None:
    parent = load(spec["source"])
    before = parent.to_text()
    child = pc.standard_mutation(
        parent,
        pc.MutationConfig(spec["mutation_prob"], parent.conf),
        rng=random.Random(spec["seed"]),
    )
    assert changed_letters(parent, child) == spec["changed"]
    assert sha(child) == spec["sha256"]
    assert str(child.id) == str(spec["child_id"]) and child is not parent
    assert parent.to_text() == before


def parents_of(spec: dict[str, Any]) -> list[dict[str, pc.Plasticoding]]:
    return _parents(tuple(spec["parents"]), tuple(spec["environments"]))


@cache
def _parents(names: tuple[str, ...], environments: tuple[str, ...]) -> list[dict[str, Any]]:
    """The tag population's individuals: per environment a copy, developed there (crossover
    leaves them as they are)."""
    parents = []
    for name in names:
        genotype = load(name)
        copies = {env: genotype.clone() for env in environments}
        for env, copy in copies.items():
            copy.develop(env)
        parents.append(copies)
    return parents


@pytest.mark.parametrize(
    "spec",
    CROSSOVERS,
    ids=[f"{'+'.join(c['parents'])}-{c['seed']}" for c in CROSSOVERS],
)
def test_crossover_in_the_tags_form_is_the_tags(spec: dict[str, Any]) -> None:
    conf = pc.PlasticodingConfig(**spec["config"])
    parents = parents_of(spec)
    child = pc.standard_crossover(
        spec["environments"],
        parents,
        conf,
        pc.CrossoverConfig(spec["crossover_prob"]),
        rng=random.Random(spec["seed"]),
    )
    assert child.id == spec["child_id"] == "tmp"
    last = list(spec["environments"])[-1]
    a, b = (p[last].grammar for p in parents)
    origin = {
        k.value: "".join(n for n, g in (("a", a), ("b", b)) if g[k] == v)
        for k, v in child.grammar.items()
    }
    assert origin == spec["letters_from"]
    assert sha(child) == spec["sha256"]


@pytest.mark.parametrize(
    "spec", OFFSPRING, ids=[f"{'+'.join(c['parents'])}-{c['seed']}" for c in OFFSPRING]
)
def test_an_offspring_is_the_tags(spec: dict[str, Any]) -> None:
    # Population.next_gen at the tag: crossover, the child's id, mutation, then per
    # environment a copy developed there; one global stream for both operators
    conf = pc.PlasticodingConfig(**spec["config"])
    rng = random.Random(spec["seed"])
    child = pc.standard_crossover(
        spec["environments"], parents_of(spec), conf, pc.CrossoverConfig(0.8), rng=rng
    )
    assert sha(child) == spec["crossover_sha256"]
    child.id = spec["child_id"]
    mutant = pc.standard_mutation(child, pc.MutationConfig(0.8, conf), rng=rng)
    assert changed_letters(child, mutant) == spec["mutant_changed"]
    assert sha(mutant) == spec["mutant_sha256"]
    for environment, robot in spec["robots"].items():
        assert_robot(mutant.clone(), environment, robot)


# --- the two APIs -------------------------------------------------------------------------------
def test_a_config_with_any_of_the_tags_options_is_the_tags() -> None:
    master = pc.PlasticodingConfig(max_structural_modules=15)
    assert not master.frontiers2020 and master.e_max_groups == 3 and master.move_to_new
    assert not master.plastic
    for options in ({"plastic": False}, {"plastic": True}, {"max_clauses": 3}):
        tag = pc.PlasticodingConfig(max_structural_modules=15, **options)  # type: ignore[arg-type]
        assert tag.frontiers2020 and tag.e_max_groups == 4 and not tag.move_to_new
        assert (tag.max_terms_clause, tag.environmental_conditions) == (2, ("hill",))
        assert tag.logic_operators == ("and", "or")
    explicit = pc.PlasticodingConfig(frontiers2020=True, e_max_groups=3, move_to_new=True)
    assert explicit.frontiers2020 and (explicit.e_max_groups, explicit.move_to_new) == (3, True)
    for bad in (
        {"plastic": True, "frontiers2020": False},
        {"environmental_conditions": ["wind"]},
        {"logic_operators": ["xor"]},
        {"max_clauses": 0},
        {"plastic": 1},
    ):
        with pytest.raises(GenotypeError):
            pc.PlasticodingConfig(**bad)  # type: ignore[arg-type]


def test_a_plastic_genotype_needs_an_environment_the_tag_knows() -> None:
    genotype = load("paper_plastic_0")
    for environment in (None, "tilted10", "lava_tilted5"):
        with pytest.raises(GenotypeError, match="plane, tilted5, lava, lavatilted5"):
            genotype.clone().develop(environment)
    # one without clauses develops the same anywhere, and without an environment
    baseline = load("paper_baseline_1")
    assert baseline.develop().to_yaml() == baseline.develop("tilted10").to_yaml()


def test_masters_crossover_form_takes_plastic_parents_too() -> None:
    a, b = load("paper_plastic_0"), load("paper_plastic_1")
    conf = a.conf
    master_form = pc.standard_crossover([a, b], conf, pc.CrossoverConfig(0.8), rng=random.Random(5))
    tag_form = pc.standard_crossover(
        {"plane": 0.03}, [a, b], conf, pc.CrossoverConfig(0.8), rng=random.Random(5)
    )
    assert master_form == tag_form and master_form.plastic
    with pytest.raises(GenotypeError, match="plastic"):
        pc.standard_crossover([a, b], pc.PlasticodingConfig(), pc.CrossoverConfig(0.8))
    with pytest.raises(GenotypeError, match="plastic"):
        pc.standard_mutation(a, pc.MutationConfig(0.8, pc.PlasticodingConfig()))
    with pytest.raises(TypeError):
        pc.standard_crossover({"plane": 0.03}, [a, b], conf)


def test_several_true_clauses_grow_the_first_rule_as_the_tag_did() -> None:
    conf = pc.PlasticodingConfig(plastic=True, i_iterations=1)
    always = [("hill", True), "or", ("hill", False)]
    flavours = {letter: [] for letter in pc.Alphabet.modules()}
    c = pc.Alphabet.CORE_COMPONENT
    core, block, front = (c, ()), (pc.Alphabet.BLOCK, ()), (pc.Alphabet.ADD_FRONT, ())
    flavours[c] = [(always, [core, front, block]), ([("hill", True)], [core, front, block])]
    genotype = pc.Plasticoding(conf, 1, flavours)
    assert genotype.clone().develop("plane").size() == 2
    hill = genotype.clone()
    assert [s for s, _ in hill.early_development("tilted5")] == [c, *[front[0], block[0]] * 2]
    assert len(hill.grammar[c][0].rule) == 5  # the second rule, less its C, joined the first
    assert len(hill.grammar[c][1].rule) == 3
    hill.early_development("tilted5")
    assert len(hill.grammar[c][0].rule) == 7
    # the other letters have no flavour: nothing expressed, a letter left as it is
    text = "C C addf AJ1_1|2|3|4 \nAJ1 \nAJ2 \nB \nST \n"
    kept = pc.Plasticoding.from_text(
        text, 2, pc.PlasticodingConfig(frontiers2020=True, i_iterations=2)
    )
    assert [s for s, _ in kept.early_development()][-1] is pc.Alphabet.JOINT_HORIZONTAL
    assert genotype.to_text().startswith("{<Alphabet.CORE_COMPONENT: 'C'>: [[[['hill', '==', True]")
