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

from collections.abc import Iterator
from typing import Any

import yaml

__all__ = ["YamlSet", "load_robot_yaml"]

# libyaml's C parser when PyYAML has it: the pure-Python one costs ~15 ms per robot
_BASE_LOADER: Any = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_NULL = "tag:yaml.org,2002:null"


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
    return yaml.load(text, Loader=_RobotLoader)
