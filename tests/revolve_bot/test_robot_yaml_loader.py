"""The robot YAML reader builds plain documents itself; what it builds is what PyYAML's general
constructor builds (values, their types, the same object for an alias), and documents it
leaves to PyYAML give PyYAML's values and errors."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import yaml

from pyrevolve.revolve_bot import yaml_loader
from pyrevolve.revolve_bot.yaml_loader import YamlSet, load_robot_yaml

ROOT = Path(__file__).resolve().parents[2]


def by_pyyaml(text: str) -> Any:
    loader = yaml_loader._RobotLoader(text)
    try:
        return loader.get_single_data()
    finally:
        loader.dispose()


def same(a: Any, b: Any) -> bool:
    """Equal, with the same types throughout (1 is not 1.0 nor True) and a YamlSet's keys as
    written."""
    if type(a) is not type(b):
        return False
    if isinstance(a, YamlSet) and not same(a.written, b.written):
        return False
    if isinstance(a, dict):
        keys = list(a) == list(b) and all(same(x, y) for x, y in zip(a, b, strict=True))
        return keys and all(same(a[k], b[k]) for k in a)
    if isinstance(a, list):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b, strict=True))
    if isinstance(a, float):
        return a.hex() == b.hex()
    return bool(a == b)


def test_every_robot_file_reads_as_pyyaml_reads_it() -> None:
    files = [
        *(ROOT / "tests" / "data" / "revolve_yamls").rglob("*.yaml"),
        *(ROOT / "experiments").rglob("*.yaml"),
        *(ROOT / "robots").rglob("*.yaml"),
    ]
    assert len(files) > 250
    for path in files:
        text = path.read_text()
        assert same(load_robot_yaml(text), by_pyyaml(text)), path


@pytest.mark.parametrize(
    "text",
    [
        "o: 010\nh: 0x1f\ns: 1:30\nf: 1_000.5\ni: -.inf\ne: 1e3\n",  # YAML 1.1's numbers
        "b: [yes, On, false]\nn: ~\nq: '1'\nu: null\n",
        "weights: {0.5, 0.25, 0.5}\n",  # a set with a repeat: as written
        "a: &x {k: [1, 2]}\nb: *x\n",
        "--- !tol/robot\nid: a\n",
        "a: &m {k: 1}\nb:\n  <<: *m\n  c: 2\n",  # a merge key: PyYAML's constructor
        "t: 2001-12-14\nx: !!binary aGk=\ns: !!set {a}\n",
        "= : 3\n",
        "",
    ],
)
def test_documents_read_as_pyyaml_reads_them(text: str) -> None:
    assert same(load_robot_yaml(text), by_pyyaml(text))


def test_an_alias_is_the_same_object_and_a_recursive_document_is_pyyamls() -> None:
    data = load_robot_yaml("a: &x [1, 2]\nb: *x\n")
    assert data["a"] is data["b"]
    loop = load_robot_yaml("&r [1, *r]")
    assert loop[1] is loop


@pytest.mark.parametrize("text", ["? [1, 2]\n: x\n", "x: !foo 1\n", "a: [1\n"])
def test_what_pyyaml_refuses_is_refused_with_its_error(text: str) -> None:
    with pytest.raises(yaml.YAMLError) as ours:
        load_robot_yaml(text)
    with pytest.raises(yaml.YAMLError) as theirs:
        by_pyyaml(text)
    assert str(ours.value) == str(theirs.value)


def test_a_body_key_is_the_same_exactly_when_the_body_documents_are() -> None:
    from pyrevolve.revolve_bot import RevolveBot
    from pyrevolve.revolve_bot.yaml_format import body_key, body_to_yaml

    def body(orientation: str, red: str = "0.5") -> RevolveBot:
        robot = RevolveBot()
        robot.load_yaml(
            "body: {id: Core, type: Core, children: {0: {id: h, type: ActiveHinge,"
            f" orientation: {orientation}, params: {{red: {red}, green: 0, blue: 1}}}}}}}}\n"
        )
        return robot

    robots = [body("90"), body("90.0"), body("0.0"), body("-0.0"), body("90", "0.25")]
    keys = [body_key(r.body) for r in robots]
    documents = [repr(body_to_yaml(r.body)) for r in robots]
    for i, key in enumerate(keys):  # the same key exactly for the same document
        assert [k == key for k in keys] == [d == documents[i] for d in documents]
    assert len(set(keys)) == 4  # 90 and 90.0 read as one orientation; 0.0 and -0.0 do not


def test_a_plugin_built_in_code_has_the_canonical_text_of_its_pretty_printed_self() -> None:
    from lxml import etree

    from pyrevolve.revolve_bot import RevolveBot
    from pyrevolve.SDF.parser import canonical_xml

    robot = RevolveBot()
    robot.load_file(ROOT / "experiments" / "examples" / "yaml" / "spider.yaml")
    built = robot.to_sdf_model().plugins[0].element  # no whitespace: its text as it is
    pretty = etree.fromstring(etree.tostring(built, pretty_print=True))
    pretty.insert(0, etree.Comment("a comment"))
    assert canonical_xml(built) == canonical_xml(pretty)
    assert canonical_xml(built) == etree.tostring(built, encoding="unicode")
