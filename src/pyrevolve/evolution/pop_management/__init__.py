"""Survivor selection after a generation (Revolve's ``pyrevolve/evolution/pop_management``)."""

from .generational import generational_population_management
from .steady_state import steady_state_population_management

__all__ = ["generational_population_management", "steady_state_population_management"]
