"""Revolve on MuJoCo: evolutionary robotics with SDF worlds and robots simulated in Python."""

from typing import TYPE_CHECKING, Any

from . import _gl  # noqa: F401  (chooses a headless OpenGL backend before mujoco is imported)

__version__ = "0.1.0"

# Revolve's scripts import `pygazebo` for its DisconnectError; serve that name when no real
# pygazebo is installed (a real one always wins: see pyrevolve.gazebo.pygazebo_names).
from .gazebo.pygazebo_names import install as _install_pygazebo_names

_install_pygazebo_names()

# Revolve's `from pyrevolve import parser, str_to_address, make_revolve_config`, loaded on
# first use (PEP 562) so that `import pyrevolve` stays cheap.
_CONFIG_NAMES = ("CustomParser", "make_revolve_config", "parser", "str_to_address", "str_to_bool")

__all__ = [
    "CustomParser",
    "__version__",
    "make_revolve_config",
    "parser",
    "str_to_address",
    "str_to_bool",
]

if TYPE_CHECKING:
    from .config import CustomParser, make_revolve_config, parser, str_to_address, str_to_bool


def __getattr__(name: str) -> Any:
    if name in _CONFIG_NAMES:
        from . import config

        return getattr(config, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_CONFIG_NAMES))
