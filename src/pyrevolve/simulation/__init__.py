"""Simulation on MuJoCo: the SDF compiler, the embedded World, rendering and the viewer."""

from .compiler import CompiledModel
from .world import Contact, Instability, World

__all__ = ["CompiledModel", "Contact", "Instability", "World"]
