"""``from pyrevolve.tol.manage import World`` and ``from pyrevolve.tol.manage import measures``."""

from . import measures
from .world import World

__all__ = ["World", "measures"]
