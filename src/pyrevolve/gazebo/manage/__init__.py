"""``from pyrevolve.gazebo.manage import WorldManager``."""

from .world import WorldManager

__all__ = ["WorldManager"]
