"""Reading robot YAML documents as Revolve's own files are written.

Two things in Revolve's example robots are not plain YAML data, and both are read here with
the meaning their authors gave them:

* ``--- !tol/robot``: the 2016 examples (``experiments/examples/yaml/simple_robot.yaml`` up
  to v1.0) tag the document. No Revolve loader registered the tag (PyYAML refused the file);
  it only names the format, so the document is read as the mapping it is.
* ``weights: {0.48, 0.56, ...}``: a YAML flow *set* (a mapping of keys without values), as in
  ``experiments/examples/yaml/spider.yaml`` at a58c5bcf (the next commit made it a list of the
  same numbers). A mapping whose every value is empty comes back as a `YamlSet`: a dict, as
  YAML defines it, that also keeps its keys as written, in order and with repeats
  (``written``), since a set of CPG weights that drops a repeated number loses a weight.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Any

import yaml
from yaml.constructor import SafeConstructor
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

__all__ = ["YamlSet", "load_robot_yaml"]

# libyaml's C parser when PyYAML has it: the pure-Python one costs ~15 ms per robot
_BASE_LOADER: Any = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_NULL = "tag:yaml.org,2002:null"
_SEQUENCE = "tag:yaml.org,2002:seq"
_MAPPINGS = ("tag:yaml.org,2002:map", "!tol/robot")
_MERGE = "tag:yaml.org,2002:merge"


class YamlSet(dict):  # type: ignore[type-arg]
    """A mapping whose values are all empty (YAML's set notation); ``written`` holds its keys
    as the file lists them, repeats included."""

    written: list[Any]


class _RobotLoader(_BASE_LOADER):  # type: ignore[misc]
    """The safe loader, with the two readings above."""


def _mapping(loader: Any, node: yaml.MappingNode) -> Iterator[dict[str, Any]]:
    keys_only = bool(node.value) and all(value.tag == _NULL for _, value in node.value)
    data: dict[str, Any] = YamlSet() if keys_only else {}
    yield data  # first the empty container, as PyYAML does (documents may refer to it)
    if keys_only:
        data.written = [loader.construct_object(key, deep=True) for key, _ in node.value]  # type: ignore[attr-defined]
    data.update(loader.construct_mapping(node))


_RobotLoader.add_constructor("tag:yaml.org,2002:map", _mapping)
_RobotLoader.add_constructor("!tol/robot", _mapping)


def load_robot_yaml(text: str) -> Any:
    """The YAML document in ``text`` (raises `yaml.YAMLError` when it is not YAML)."""
    loader = _RobotLoader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            return None
        try:
            return _plain(loader, node, {}, set())
        except _NotPlain:
            return loader.construct_document(node)
    finally:
        loader.dispose()


class _NotPlain(Exception):
    """A node `_plain` leaves to PyYAML's constructor."""


_SCALARS: dict[str, Callable[[Any, ScalarNode], Any]] = {
    "tag:yaml.org,2002:str": lambda loader, node: node.value,
    "tag:yaml.org,2002:int": SafeConstructor.construct_yaml_int,
    "tag:yaml.org,2002:float": SafeConstructor.construct_yaml_float,
    "tag:yaml.org,2002:bool": SafeConstructor.construct_yaml_bool,
    _NULL: lambda loader, node: None,
}


def _plain(loader: Any, node: Node, built: dict[int, Any], busy: set[int]) -> Any:
    """What ``loader`` constructs from ``node``, built directly for documents of plain
    scalars, lists and mappings (robot files): the same values, an alias the same object,
    at a third of the cost of PyYAML's general constructor. Other tags, merge keys,
    recursive documents and unhashable keys raise `_NotPlain` (the general constructor
    builds those, or raises its error)."""
    key = id(node)
    if key in built:
        return built[key]
    if key in busy:
        raise _NotPlain
    tag = node.tag
    if isinstance(node, ScalarNode):
        make = _SCALARS.get(tag)
        if make is None:
            raise _NotPlain
        value = make(loader, node)
    elif isinstance(node, SequenceNode) and tag == _SEQUENCE:
        busy.add(key)
        value = [_plain(loader, item, built, busy) for item in node.value]
    elif isinstance(node, MappingNode) and tag in _MAPPINGS:
        busy.add(key)
        pairs = node.value
        if any(k.tag == _MERGE for k, _ in pairs):
            raise _NotPlain
        value = YamlSet() if pairs and all(v.tag == _NULL for _, v in pairs) else {}
        if isinstance(value, YamlSet):
            value.written = [_plain(loader, k, built, busy) for k, _ in pairs]
        for k, v in pairs:
            item = _plain(loader, k, built, busy)
            try:
                value[item] = _plain(loader, v, built, busy)
            except TypeError:  # an unhashable key
                raise _NotPlain from None
    else:
        raise _NotPlain
    built[key] = value
    return value
