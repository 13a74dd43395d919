"""Revolve on MuJoCo: evolutionary robotics with SDF worlds and robots simulated in Python."""

from . import _gl  # noqa: F401  (chooses a headless OpenGL backend before mujoco is imported)

__version__ = "0.1.0"
