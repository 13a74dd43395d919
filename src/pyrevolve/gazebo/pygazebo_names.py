"""The names Revolve's scripts import from the Gazebo transport client, when it is not installed.

Revolve's manager scripts import ``pygazebo`` only to catch its disconnect error (``from
pygazebo.pygazebo import DisconnectError``; ``pygazebo.connection.DisconnectError``). There is
no Gazebo here, so `install` puts a finder at the *end* of ``sys.meta_path`` that serves
``pygazebo``, ``pygazebo.pygazebo`` and ``pygazebo.connection`` with one name,
``DisconnectError`` (`pyrevolve.errors.DisconnectError`, which our simulator clients raise).
Every other finder comes first, so a real pygazebo a user has installed is the one imported,
whole; the stand-in is used only when none is found, and it holds nothing else.
"""

from __future__ import annotations

import importlib.abc
import importlib.machinery
import sys
from types import ModuleType

from ..errors import DisconnectError

__all__ = ["MODULES", "install"]

MODULES = ("pygazebo", "pygazebo.pygazebo", "pygazebo.connection")
_MARK = "__revolve_stand_in__"


class _StandIn(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    def find_spec(
        self, fullname: str, path: object = None, target: object = None
    ) -> importlib.machinery.ModuleSpec | None:
        if fullname not in MODULES:
            return None
        if fullname != "pygazebo" and not getattr(sys.modules.get("pygazebo"), _MARK, False):
            return None  # a real pygazebo package: its submodules are its own business
        return importlib.machinery.ModuleSpec(fullname, self, is_package=fullname == "pygazebo")

    def create_module(self, spec: importlib.machinery.ModuleSpec) -> ModuleType | None:
        return None  # the default module object

    def exec_module(self, module: ModuleType) -> None:
        module.__doc__ = (
            "Stand-in for the Gazebo transport client (not installed): only DisconnectError, "
            "for Revolve's scripts. See pyrevolve.gazebo.pygazebo_names."
        )
        module.DisconnectError = DisconnectError  # type: ignore[attr-defined]
        setattr(module, _MARK, True)
        if module.__name__ == "pygazebo":
            module.__path__ = []  # a package, so that its two submodules can be imported


def install() -> None:
    """Add the stand-in finder (once) at the end of ``sys.meta_path``."""
    if not any(isinstance(finder, _StandIn) for finder in sys.meta_path):
        sys.meta_path.append(_StandIn())
