"""``from pyrevolve.tol.manage import World``."""

from .world import World

__all__ = ["World"]
