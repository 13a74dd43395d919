"""Companion robots read from files, once per process and file."""

from __future__ import annotations

import functools
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from ..revolve_bot import RevolveBot

__all__ = ["robot_file_yaml", "robot_from_file", "robot_from_yaml"]


@functools.lru_cache(maxsize=64)
def robot_file_yaml(path: str) -> str:
    """The robot in the YAML file ``path`` as this implementation writes it (its id, when the
    file has none, named after the file); `RevolveError` names the file."""
    from ..revolve_bot import RevolveBot

    robot = RevolveBot()
    robot.load_file(path)
    return robot.to_yaml()


def robot_from_yaml(text: str) -> RevolveBot:
    """A fresh robot from its YAML text (each evaluation measures and drives its own)."""
    from ..revolve_bot import RevolveBot

    robot = RevolveBot()
    robot.load_yaml(text)
    return robot


def robot_from_file(path: str) -> RevolveBot:
    """A fresh robot from the YAML file ``path`` (read once per process)."""
    return robot_from_yaml(robot_file_yaml(path))
