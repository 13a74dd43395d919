"""Survivor selection after a generation (Revolve's ``pyrevolve/evolution/pop_management``,
plus the truncation `revolve evolve` uses and tol-revolve's random-survivor baseline)."""

from .generational import generational_population_management
from .random_survivors import random_population_management
from .steady_state import steady_state_population_management
from .truncation import truncation_population_management

__all__ = [
    "generational_population_management",
    "random_population_management",
    "steady_state_population_management",
    "truncation_population_management",
]
